// The `matched` Simbody plant: the four-body motorcycle of docs/model.md sec. 1 built from Simbody
// mobilizers, with the `corrected` force profile and `exact` contact geometry (docs/model.md sec. 6, 7, 8).
//
// Topology (docs/model.md sec. 1, Table 0):
//   Ground -Planar(psi, x, y)-> V (massless carriage, origin on the ground below G_r)
//          -Pin(phi about x_V through K = [0, 0, r_c,r], the rear crown line; K = V for thin discs)-> G_r
//               (rear body; frame = V rolled by R1(phi) about that line, CoM [0, 0, h]; docs/model.md sec. 3)
//               -Pin(theta_r about y)-> R_r at [-l_r, 0, R_r]
//               -Pin(delta about the steering axis)-> G_f, joint frame at R2(eps)[a, 0, 0] with
//                    orientation R2(eps); G_f frame = R2(eps) R3(delta); CoM [e, 0, f]
//                    -Pin(theta_f about y)-> R_f at [c, 0, -s] of the G_f frame
// Signs: positive phi leans right, positive delta steers left, positive theta rolls forward.
//
// Speeds: Simbody's own mobilities are u_s = [psi_dot, x_dot, y_dot] (Planar, ground axes) plus
// one per Pin. The project's `body` speeds are v = [v_x, v_y, psi_dot, phi_dot, delta_dot,
// theta_f_dot, theta_r_dot] with (v_x, v_y) the velocity of V in V axes (docs/model.md sec. 2). They are related
// by u_s = T(psi) v:
//   x_dot = cos(psi) v_x - sin(psi) v_y,  y_dot = sin(psi) v_x + cos(psi) v_y,  others identity,
// hence M_body = T^T M_s T (same kinetic energy) and, differentiating v = T^T u_s (T orthogonal),
//   v_x_dot = cos(psi) x_ddot + sin(psi) y_ddot + psi_dot v_y,
//   v_y_dot = -sin(psi) x_ddot + cos(psi) y_ddot - psi_dot v_x.
#pragma once

#include <array>
#include <memory>

#include "Simbody.h"
#include "moto/estimator/model_config.hpp"
#include "moto/estimator/state.hpp"
#include "moto/estimator/vehicle_params.hpp"
#include "moto/reference_sim/sim_types.hpp"  // PlantPose
#include "moto/simbody/actuator_force_element.hpp"  // ActuatorSample
#include "moto/simbody/tyre_force_element.hpp"      // ContactSample, PlantBodies, PlantStaticLoads

namespace moto::sim {

class Plant {
 public:
  /// Builds the Simbody system; the wheels' crown radii are honoured (docs/model.md sec. 3, 8.1; 0: thin
  /// discs). Throws std::runtime_error (before Simbody sees the data) when an
  /// inertia is not a rigid-body inertia (the `paper` data set, docs/model.md sec. 16), and std::invalid_argument
  /// when cfg asks for something the plant does not model (profile `paper` or contact `paper`) or a crown radius is outside [0, R).
  /// cfg.tyre_law, cfg.combined_slip, cfg.v_min and cfg.brake_sign_speed are honoured;
  /// cfg.formulation only concerns the Jourdain model (the plant reports `body` speeds).
  explicit Plant(const VehicleParams& p, const ModelConfig& cfg = ModelConfig{});
  ~Plant();
  Plant(Plant&&) noexcept;
  Plant& operator=(Plant&&) noexcept;
  Plant(const Plant&) = delete;
  Plant& operator=(const Plant&) = delete;

  const VehicleParams& params() const;
  const ModelConfig& config() const;
  const PlantStaticLoads& static_loads() const;  ///< eq. (10) from Simbody's mass centre (docs/model.md sec. 7)
  const SimTK::MultibodySystem& system() const;
  const SimTK::SimbodyMatterSubsystem& matter() const;
  const PlantBodies& bodies() const;

  // ---- state mapping (docs/model.md sec. 1) -------------------------------------------------------------
  /// A fresh Simbody state (realized to Model) holding X, the pose and the inputs u.
  SimTK::State make_state(const State& X, const Input& u = Input::Zero(), const PlantPose& pose = {}) const;
  /// Writes X (angles, body speeds, tyre forces) and the pose into s (s realized to Model).
  void set_state(SimTK::State& s, const State& X, const PlantPose& pose = {}) const;
  State get_X(const SimTK::State& s) const;         ///< the 14 states of eq. (3e)
  FullState get_full(const SimTK::State& s) const;  ///< [X; x; y]
  PlantPose get_pose(const SimTK::State& s) const;
  Vec7<double> get_q(const SimTK::State& s) const;       ///< [x, y, psi, phi, delta, theta_f, theta_r]
  Vec7<double> get_v_body(const SimTK::State& s) const;  ///< `body` speeds v (docs/model.md sec. 2)
  void set_inputs(SimTK::State& s, const Input& u) const;  ///< u = [tau, tau_D, tau_Bf, tau_Br] [N m]
  Input get_inputs(const SimTK::State& s) const;

  // ---- instantaneous quantities (each realizes s as far as it needs) ----------------------
  /// T with u_s = T v: rows in Simbody mobility order, columns in project v order (docs/model.md sec. 2).
  Eigen::Matrix<double, 7, 7> speed_map(const SimTK::State& s) const;
  Eigen::Matrix<double, 7, 7> simbody_mass_matrix(const SimTK::State& s) const;  ///< M_s (calcM)
  Mat7<double> mass_matrix(const SimTK::State& s) const;  ///< M in `body` speeds: T^T M_s T
  Vec7<double> v_dot(const SimTK::State& s) const;        ///< d/dt of the `body` speeds
  Eigen::Vector4d tyre_force_rates(const SimTK::State& s) const;  ///< [N/s] [F_fx, F_rx, F_fy, F_ry]
  std::array<ContactSample, 2> contacts(const SimTK::State& s) const;  ///< front, rear
  ActuatorSample actuators(const SimTK::State& s) const;
  State x_dot(const SimTK::State& s) const;  ///< dX/dt of eq. (40c) as the plant computes it
  double kinetic_energy(const SimTK::State& s) const;    ///< [J]
  double potential_energy(const SimTK::State& s) const;  ///< [J] gravity, zero at z = 0

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace moto::sim
