// Observer design weights files (data/weights/*.toml) -> moto::obs::DesignWeights (docs/observer.md sec. 3).
// Format (docs/observer.md, "Weights"):
//   [weights]      name = "default"            (required)
//   [process]      default = 1.0               Q_ii for states not listed [state^2/s], >= 0
//                  <state name> = q            e.g. v_x = 10.0 (names of moto::kStateNames)
//   [measurement]  scale = 1.0                 R_ii = scale * noise_density^2 for channels not listed, > 0
//                  <channel name> = r          e.g. psi_dot = 1e-6 [unit^2 s], > 0
//   [model]        load_transfer = false       Kalman filters only: tyre loads with load transfer (docs/observer.md sec. 12.1)
//                  pitch_compliance = 0.0      Kalman filters only: c_theta [rad/N] of the IMU's quasi-static pitch, [0, 1e-3] (sec. 12.2)
//                  crown_radius_front = r_c    Kalman filters only: the model's toroidal tyres [m], >= 0 (absent: the vehicle's own;
//                  crown_radius_rear = r_c     below the wheel radius, checked by obs::kalman_vehicle; docs/model.md sec. 8.1)
//                  heave_frequency = omega     Kalman filters only: the suspension heave mode (docs/observer.md sec. 12.4),
//                  heave_damping_ratio = zeta  all five keys or none: omega (0, 100] rad/s, zeta (0, 5], s_0 (0, 0.5] m
//                  heave_travel = s_0          per unit load factor, the intensities q_s (0, 1] m^2/s and
//                  heave_q_travel = q_s        q_s_dot (0, 100] (m/s)^2/s on ds/dt and ds_dot/dt
//                  heave_q_rate = q_s_dot
// Unknown keys, unknown state or channel names, negative values: moto::InputError naming file and key.
#pragma once

#include <string>

#include "moto/estimator/observer/weights.hpp"
#include "moto/io/input_error.hpp"

namespace moto::io {

obs::DesignWeights load_weights(const std::string& path);
obs::DesignWeights load_weights_from_string(const std::string& text, const std::string& source_name);

}  // namespace moto::io
