// The `realistic` Simbody plant: rear body on a free (6-dof) mobilizer, the wheels and
// steering of `matched`, optional telescopic fork and swing arm, compliant toroidal tyres with
// dynamic loads, rolling resistance, drag and lift. Same inputs u (4) and the same X (14) as
// `Plant`; extra outputs (pitch, heave, suspension travel, normal loads) in RealisticExtras.
//
// Topology (docs/realistic_plant.md):
//   Ground -Free-> G_r  rear body; frame Gr with origin Gro on the ground below G_r at the nominal pose,
//                       CoM [0, 0, h] (the matched V/G_r frame with pitch and heave freed)
//     G_r -Pin(delta, steering axis at R2(eps)[a, 0, 0])-> G_f (upper front assembly)
//       G_f -Slider(q_fork along +z of the steering frame, 0 at the nominal axle [c, 0, -s])-> L_f
//         L_f -Pin(theta_f about y)-> R_f
//     G_r -Pin(alpha about y at the pivot; + = wheel up)-> S (swing arm) -Pin(theta_r)-> R_r at
//         the arm end, nominal axle [-l_r, 0, R_r]
// With RealisticConfig::suspension = false, the Slider and the arm Pin are Welds at 0.
// The masses of L_f and S are taken out of the Table 1 front assembly and rear body so that the
// welded machine has exactly the Table 1 mass distribution (eq. (10) loads unchanged).
//
// Attitude of G_r (defines psi, phi, pitch mu): R_OGr = Rz(psi) Rx(phi) Ry(mu) (body-fixed z-x-y),
//   phi = asin(R_21), psi = atan2(-R_01, R_11), mu = atan2(-R_20, R_22); positive phi leans right,
//   positive mu is nose down. Heading axes x_h = (cos psi, sin psi, 0), y_h = (-sin psi, cos psi, 0).
//   Euler rates from omega in heading axes (w1, w2, w3): phi' = w1, mu' = w2/cos(phi),
//   psi' = w3 - mu' sin(phi).
// V is the ground projection of Gro (in `matched` V = Gro; docs/notation.md sec. 7); v_x, v_y are the
// horizontal velocity of Gro in heading axes. delta, theta dots are the Pin speeds; F are the relaxed slip forces.
#pragma once

#include <array>
#include <memory>

#include "Simbody.h"
#include "moto/estimator/state.hpp"
#include "moto/reference_sim/realistic_types.hpp"  // RealisticPose, RealisticExtras
#include "moto/simbody/realistic_actuator_element.hpp"
#include "moto/simbody/realistic_bodies.hpp"
#include "moto/reference_sim/realistic_params.hpp"
#include "moto/simbody/realistic_suspension_element.hpp"
#include "moto/simbody/realistic_tyre_element.hpp"
#include "moto/simbody/tyre_force_element.hpp"  // PlantStaticLoads

namespace moto::sim {

class RealisticPlant {
 public:
  /// Throws std::runtime_error for non-rigid-body inertias (docs/model.md sec. 16, docs/simbody.md, also after the mass split)
  /// or a crown radius on p.vehicle (its tyres come from p), and std::invalid_argument for an unsupported ModelConfig or a static sag outside the stroke.
  explicit RealisticPlant(const RealisticParams& p, const RealisticConfig& cfg = RealisticConfig{});
  ~RealisticPlant();
  RealisticPlant(RealisticPlant&&) noexcept;
  RealisticPlant& operator=(RealisticPlant&&) noexcept;

  const RealisticParams& params() const;
  const RealisticConfig& config() const;
  const PlantStaticLoads& static_loads() const;      ///< eq. (10) from Simbody's mass centre at the nominal pose
  const SuspensionGeometry& suspension_geometry() const;
  const SimTK::MultibodySystem& system() const;
  const SimTK::SimbodyMatterSubsystem& matter() const;
  const RealisticBodies& bodies() const;

  /// Pose of the machine at rest on the ground at the eq. (10) loads: tyres compressed by F_z/k,
  /// suspension at the static sag (heave, pitch from the two deflections; x, y, wheel angles 0).
  RealisticPose settled_pose() const;

  SimTK::State make_state(const State& X, const Input& u, const RealisticPose& pose) const;
  void set_state(SimTK::State& s, const State& X, const RealisticPose& pose) const;
  /// X with psi in (-pi, pi] (the simulator unwraps it).
  State get_X(const SimTK::State& s) const;
  /// [rad] The roll phi of get_X alone (the fall check after every step). s: a State of this plant's system (realized to Position here).
  double roll(const SimTK::State& s) const;
  FullState get_full(const SimTK::State& s) const;  ///< [X; x; y]
  RealisticPose get_pose(const SimTK::State& s) const;
  RealisticExtras get_extras(const SimTK::State& s) const;
  void set_inputs(SimTK::State& s, const Input& u) const;
  Input get_inputs(const SimTK::State& s) const;

  std::array<RealisticContact, 2> contacts(const SimTK::State& s) const;  ///< front, rear
  SuspensionSample suspension(const SimTK::State& s) const;
  RealisticActuatorSample actuators(const SimTK::State& s) const;
  double kinetic_energy(const SimTK::State& s) const;    ///< [J]
  double potential_energy(const SimTK::State& s) const;  ///< [J] gravity (zero at z = 0) + tyre and suspension springs
  SimTK::Vec3 mass_centre(const SimTK::State& s) const;  ///< [m] whole machine, ground
  SimTK::Vec3 mass_centre_acceleration(const SimTK::State& s) const;  ///< [m/s^2]
  /// Lowest ground-touch point of the rear body: (height [m], index into params().touch_points).
  std::pair<double, int> lowest_touch_point(const SimTK::State& s) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace moto::sim
