// Shared helpers of the realistic-plant tests: data set, start states, perturbed states, window averages.
#pragma once

#include <cmath>
#include <functional>
#include <vector>

#include "moto/estimator/units.hpp"
#include "moto/io/realistic_params_loader.hpp"
#include "moto/reference_sim/initial_state.hpp"
#include "moto/reference_sim/realistic_params.hpp"
#include "moto/simbody/realistic_plant.hpp"
#include "moto/simbody/realistic_simulator.hpp"
#include "moto/simbody/realistic_start.hpp"
#include "test_paths.hpp"
#include "vehicles.hpp"

namespace moto::test {

inline const sim::RealisticParams& gsxr1000_realistic() {
  static const sim::RealisticParams p =
      sim::load_realistic_params(source_path("data/vehicles/gsxr1000_realistic.toml"), gsxr1000());
  return p;
}

/// Mean of f over the samples with t in [t0, t1].
inline double window_mean(const std::vector<sim::RealisticSample>& s, double t0, double t1,
                          const std::function<double(const sim::RealisticSample&)>& f) {
  double sum = 0;
  int n = 0;
  for (const auto& x : s)
    if (x.t >= t0 - 1e-9 && x.t <= t1 + 1e-9) {
      sum += f(x);
      ++n;
    }
  return n ? sum / n : NAN;
}

/// A realistic state: the 14 states X, the inputs u and the pose (what make_state and measure take).
struct PerturbedState {
  State X;
  Input u;
  sim::RealisticPose pose;
};

/// The straight start `st` (realistic_straight_start at some V [m/s]) moved by `sign` (+1 or -1) times offsets,
/// distinct per field, so that two calls with different V and opposite signs differ in every field of X, u and the
/// pose: a few degrees, centimetres, tenths of rad/s, tyre forces of a few hundred N (the relaxed-force states, all
/// non-zero), inputs of tens of N m. dphi [rad]: the lean offset (times sign); dheave [m] > 0: the heave lowered by
/// dheave + 0.002 sign below the settled pose (tyres compressed).
inline PerturbedState perturbed_state(const sim::RealisticStart& st, double sign, double dphi, double dheave) {
  PerturbedState x{st.Z.head<ix::n>(), st.u, st.pose};
  x.X[ix::psi] += 0.3 * sign;
  x.X[ix::phi] += dphi * sign;
  x.X[ix::delta] += 0.02 * sign;
  x.X[ix::v_y] += 0.3 * sign;
  x.X[ix::psi_dot] += 0.2 * sign;
  x.X[ix::phi_dot] += 0.15 * sign;
  x.X[ix::delta_dot] += 0.5 * sign;
  x.X[ix::thf_dot] += 0.7 * sign;
  x.X[ix::thr_dot] -= 0.9 * sign;
  x.X[ix::F_fx] = -150.0 * sign;
  x.X[ix::F_rx] = 300.0 + 100.0 * sign;
  x.X[ix::F_fy] = 400.0 * sign;
  x.X[ix::F_ry] = -250.0 * sign;
  x.u[iu::tau] = 5.0 * sign;
  x.u[iu::tau_D] += 100.0 + 40.0 * sign;
  x.u[iu::tau_Bf] = 30.0 + 10.0 * sign;
  x.u[iu::tau_Br] = 20.0 - 8.0 * sign;
  x.pose.x += 3.0 * sign;
  x.pose.y -= 1.5 * sign;
  x.pose.theta_f += 0.4 * sign;
  x.pose.theta_r -= 0.6 * sign;
  x.pose.heave_Gro -= dheave + 0.002 * sign;
  x.pose.pitch += 0.003 * sign;
  x.pose.fork += 0.006 * sign;
  x.pose.arm -= 0.01 * sign;
  x.pose.heave_Gro_rate += 0.05 * sign;
  x.pose.pitch_rate -= 0.04 * sign;
  x.pose.fork_rate += 0.08 * sign;
  x.pose.arm_rate -= 0.12 * sign;
  return x;
}

/// Speed-holding rider: P on v_x about the feed-forward drive torque, steering torque zero.
inline sim::Rider speed_hold(double V, double tau_ff, double gain = 200.0) {
  return [=](double, const FullState& Z, const Input&) {
    Input u = Input::Zero();
    u[iu::tau_D] = std::max(0.0, tau_ff + gain * (V - Z[ix::v_x]));
    return u;
  };
}

}  // namespace moto::test
