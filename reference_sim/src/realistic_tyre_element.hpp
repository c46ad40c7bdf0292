// Tyre force element of the realistic plant, private to reference_sim: the toroidal compliant
// carcass (contact point on the crown, normal load from the radial penetration, rolling-resistance
// moment; geometry in moto/simbody/realistic_tyre_element.hpp) on the shared slips,
// relaxation and Z states of RelaxedTyreElement (relaxed_tyre_element.hpp).
#pragma once

#include <array>

#include "moto/estimator/vehicle_params.hpp"
#include "moto/simbody/realistic_bodies.hpp"
#include "moto/reference_sim/realistic_params.hpp"
#include "moto/simbody/realistic_tyre_element.hpp"  // RealisticContact
#include "relaxed_tyre_element.hpp"
#include "velocity_cache.hpp"

namespace moto::sim {

/// Torus on a compliant road contact (the geometry of the public header).
class RealisticTyreElement : public detail::RelaxedTyreElement {
 public:
  /// F_fz_static, F_rz_static [N]: the eq. (10) loads (the law's loads with cfg.static_law_loads).
  RealisticTyreElement(const SimTK::GeneralForceSubsystem& forces, const SimTK::SimbodyMatterSubsystem& matter,
                       const RealisticBodies& bodies, const RealisticParams& p, const RealisticConfig& cfg,
                       double F_fz_static, double F_rz_static);

  SimTK::Real calcPotentialEnergy(const SimTK::State& s) const override;  ///< [J] tyre springs
  void realizeTopology(SimTK::State& s) const override;  ///< the Z states and the kinematics cache

  std::array<RealisticContact, 2> evaluate(const SimTK::State& s) const;  ///< front, rear (Velocity stage)

 private:
  /// What depends on q and u only, once per state (kinematics_): the two records before relaxation and
  /// each wheel's pose, which applyContactForces needs again (a second getBodyTransform per wheel
  /// and realization otherwise, a checked cast each: docs/simbody.md sec. 6).
  struct Kinematics {
    std::array<RealisticContact, 2> contact;  ///< front, rear: contact_kinematics
    std::array<SimTK::Transform, 2> X_OW;     ///< [-, m] front, rear wheel pose in ground (getBodyTransform)
  };
  const Kinematics& kinematics(const SimTK::State& s) const;  ///< Velocity stage
  /// The records of kin completed with the relaxed forces of s (Z states: Stage::Dynamics, not cached).
  std::array<RealisticContact, 2> relaxed(const SimTK::State& s, const Kinematics& kin) const;
  SimTK::Vec4 relaxedForceRatesOf(const SimTK::State& s) const override;
  /// Each tyre's force at the wheel's material point at P, its rolling-resistance moment on the wheel.
  void applyContactForces(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& body_forces) const override;
  /// The part of tyre k's record that depends on q and u only (geometry, load, slips, steady-state
  /// forces), evaluated once per state through kinematics_; X_OW: the wheel's pose.
  RealisticContact contact_kinematics(const SimTK::State& s, const SimTK::Transform& X_OW, int k) const;
  /// Completes tyre k's record with the relaxed forces F [N] (X order): rates, rolling-resistance moment, F_O.
  void apply_relaxed(const SimTK::Vec4& F, int k, RealisticContact& c) const;
  /// Contact point on the crown, penetration and its rate, normal load and spring energy of tyre k from its
  /// wheel's centre C [m] and spatial velocity V_OW [rad/s, m/s] (ground) and the contact frame of c.
  void carcass_contact(const SimTK::Vec3& C, const SimTK::SpatialVec& V_OW, int k, RealisticContact& c) const;
  /// Steady-state slip forces of tyre k at the law's load (dynamic or eq. (10)); the law is specified in tyre.hpp.
  void slip_forces(int k, RealisticContact& c) const;

  WheelParams wheel_params_[2];   ///< front, rear
  TyreCarcassParams carcass_[2];  ///< front, rear
  double roll_sign_speed_;        ///< [m/s] smooth sign of Omega R_P in the rolling resistance
  double F_static_[2];            ///< [N] eq. (10) loads, used by the law when cfg.static_law_loads
  RealisticConfig cfg_;
  mutable detail::VelocityCache<Kinematics> kinematics_;
};

}  // namespace moto::sim
