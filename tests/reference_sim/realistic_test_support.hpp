// Shared helpers of the realistic-plant tests: data set, start states, window averages.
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

/// Speed-holding rider: P on v_x about the feed-forward drive torque, steering torque zero.
inline sim::Rider speed_hold(double V, double tau_ff, double gain = 200.0) {
  return [=](double, const FullState& Z, const Input&) {
    Input u = Input::Zero();
    u[iu::tau_D] = std::max(0.0, tau_ff + gain * (V - Z[ix::v_x]));
    return u;
  };
}

}  // namespace moto::test
