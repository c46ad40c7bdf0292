// Tyre force element of the matched plant (docs/model.md sec. 8, profile `corrected`, contact
// `exact`), private to reference_sim: thin-disc or crown contact point, eq. (10) normal loads, the shared
// slips, relaxation and Z states of RelaxedTyreElement (relaxed_tyre_element.hpp). Reported as
// ContactSample (moto/simbody/tyre_force_element.hpp).
#pragma once

#include <array>
#include <memory>

#include "moto/estimator/model_config.hpp"
#include "moto/estimator/vehicle_params.hpp"
#include "moto/simbody/tyre_force_element.hpp"  // ContactSample, PlantBodies, PlantStaticLoads
#include "relaxed_tyre_element.hpp"

namespace moto::sim {

/// Rigid thin disc or torus (WheelParams::crown_radius, docs/model.md sec. 8.1) on a rigid road:
/// contact point at the wheel's lowest point, slips with its lever R_P, normal loads fixed at the
/// eq. (10) values of `loads`, forces applied at the wheel's material point at P.
class TyreForceElement : public detail::RelaxedTyreElement {
 public:
  /// `forces` and `matter` must outlive the element (they are members of the Plant's system).
  /// `loads` is filled by the Plant after the topology is realized (it needs the mass centre).
  TyreForceElement(const SimTK::GeneralForceSubsystem& forces, const SimTK::SimbodyMatterSubsystem& matter,
                   const PlantBodies& bodies, const VehicleParams& p, const ModelConfig& cfg,
                   std::shared_ptr<const PlantStaticLoads> loads);

  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0.0; }  ///< no tyre springs

  /// Front [0] and rear [1] tyre at state s (realized to Velocity at least).
  std::array<ContactSample, 2> evaluate(const SimTK::State& s) const;

 private:
  SimTK::Vec4 relaxedForceRatesOf(const SimTK::State& s) const override;
  /// Each tyre's force at the wheel's material point coincident with P (profile `corrected`).
  void applyContactForces(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& body_forces) const override;
  ContactSample evaluate_one(const SimTK::State& s, int k, const SimTK::Vec4& F) const;

  WheelParams wheel_params_[2];  ///< front, rear
  ModelConfig cfg_;
  std::shared_ptr<const PlantStaticLoads> loads_;
};

}  // namespace moto::sim
