// Exploratory eigen-analysis of imu+aug's lateral offset modes (docs/observer.md sec. 11.8). Not part of
// ctest. For the discrete 200 Hz design the suite runs (data/weights/imu_aug.toml,
// data/augmentation/imu_aug.toml, GSX-R1000) at the schedule speeds: the modes of the filter's closed
// loop (I - K C_a) A_d (psi removed: decoupled) in which the lean phi or a lateral bias (gyro_bias_x,
// gyro_bias_z, accel_bias_y) takes part with a share >= 10 % (scaled eigenvector component against
// the mode's largest), for K = the steady gain L and for K_k of the time-varying gain at 13.5 s (the
// centre of the suite's final window, docs/observer.md sec. 11.1, from its prior P_0 at a fixed
// speed); then the slowest such rate against each process weight and each bias weight. The modes and
// the sweeps' weights: moto/estimator/observer/lateral_modes.hpp; K_k: AugmentedTimeVaryingObserver's own
// recursion.
//
// Usage (from anywhere): moto_lateral_modes [WEIGHTS_FILE]   (default data/weights/imu_aug.toml)
#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include <Eigen/Eigenvalues>

#include "moto/estimator/observer/augmentation.hpp"
#include "moto/estimator/observer/augmented_tv_observer.hpp"
#include "moto/estimator/observer/design.hpp"
#include "moto/estimator/observer/lateral_modes.hpp"
#include "moto/estimator/state.hpp"
#include "moto/estimator/units.hpp"
#include "moto/io/augmentation_loader.hpp"
#include "moto/io/sensor_loader.hpp"
#include "moto/io/vehicle_loader.hpp"
#include "moto/io/weights_loader.hpp"

using namespace moto;
using namespace moto::obs;

namespace {

const std::string kSource = MOTO_SOURCE_DIR;
constexpr double kShare = 0.1;             // [-] a state takes part in a mode at >= 10 % of its largest component
constexpr double kRequired = -3.0 / 13.5;  // [1/s] e^-3 at the centre of the final window (imu_aug.toml)

/// Indices of phi and the lateral biases in the augmented state (n), and of b_x.
struct Tracked {
  std::vector<int> lateral;  ///< lateral_offset_states: phi, then gyro_bias_x, gyro_bias_z, accel_bias_y as present
  std::vector<std::string> names;
  int bx = -1;
};

Tracked tracked(const AugmentedDesign& d) {
  Tracked t;
  t.lateral = lateral_offset_states(d);
  for (int st : t.lateral)
    t.names.push_back(st < ix::n ? kStateNames[static_cast<std::size_t>(st)]
                                 : to_string(d.augmentation.states[static_cast<std::size_t>(st - ix::n)].kind));
  for (int i = 0; i < d.augmentation.size(); ++i)
    if (d.augmentation.states[static_cast<std::size_t>(i)].kind == Disturbance::accel_bias_x) t.bx = ix::n + i;
  return t;
}

/// Slowest rate [1/s] over the modes a state of `states` takes part in (share >= kShare).
double slowest(const std::vector<ClosedLoopMode>& ms, const std::vector<Eigen::Index>& keep, const std::vector<int>& states) {
  return slowest_rate(ms, keep, states, kShare);
}

/// K_k of the time-varying gain after t [s] at a fixed speed (docs/observer.md sec. 11.1): the
/// observer's own recursion from its prior P_0 = time_varying_prior(d), fed the operating point's
/// samples (y*, u*: the covariance recursion does not depend on the data without [adaptation], which
/// is switched off here), n x m with zero rows on the decoupled states.
Eigen::MatrixXd tv_gain(const AugmentedDesign& d, double t) {
  AugmentedDesign fixed = d;
  fixed.augmentation.adaptation = NoiseAdaptation{};  // s_k = 1: the plain recursion
  AugmentedTimeVaryingObserver ob({fixed});
  SensorSample s;
  s.u = d.base.u_star;
  s.y = d.base.y_star;
  const int N = static_cast<int>(std::lround(t / d.dt));
  for (int k = 0; k <= N; ++k) {  // K_N after N + 1 updates (sample 0: the prior)
    s.t = k * d.dt;
    ob.update(s);
  }
  return ob.gain();
}

void print_modes(const char* what, const AugmentedDesign& d, const std::vector<ClosedLoopMode>& ms,
                 const std::vector<Eigen::Index>& keep, const Tracked& t) {
  std::printf("  %s: modes with a lateral share >= 10 %% (rate [1/s], freq [rad/s], shares", what);
  for (const std::string& s : t.names) std::printf(" %s", s.c_str());
  std::printf(" b_x; largest other states)\n");
  for (const ClosedLoopMode& m : ms) {
    bool in = false;
    for (int st : t.lateral) in = in || m.share(position_in(keep, st)) >= kShare;
    if (!in) continue;
    std::printf("    %10.4g %8.3g |", m.rate, m.frequency);
    for (int st : t.lateral) std::printf(" %5.3f", m.share(position_in(keep, st)));
    std::printf(" %5.3f |", t.bx >= 0 ? m.share(position_in(keep, t.bx)) : 0.0);
    for (int j = 0; j < static_cast<int>(keep.size()); ++j) {
      const int st = static_cast<int>(keep[j]);
      if (m.share(j) >= 0.3 && std::find(t.lateral.begin(), t.lateral.end(), st) == t.lateral.end())
        std::printf(" %s %.2f", st < ix::n ? kStateNames[static_cast<std::size_t>(st)]
                                           : to_string(d.augmentation.states[static_cast<std::size_t>(st - ix::n)].kind),
                    m.share(j));
    }
    std::printf("\n");
  }
}

}  // namespace

namespace {
/// The analysis of WEIGHTS (main's argument; the shipped file by default).
int run(const std::string& weights) {
  const VehicleParams p = io::load_vehicle(kSource + "/data/vehicles/gsxr1000.toml");
  const SensorSet set = io::load_sensor_set(kSource + "/data/sensors/imu.toml");
  const Augmentation a0 = io::load_augmentation(kSource + "/data/augmentation/imu_aug.toml");
  const DesignWeights w0 = io::load_weights(weights);
  const std::vector<double> speeds{30.0, 50.0, 80.0, 100.0, 130.0};  // [km/h] the suite's schedule
  const auto design = [&](double kph, const DesignWeights& w, const Augmentation& a) {
    return design_augmented(p, design_observer(p, ModelConfig{}, set, units::kph_to_mps(kph), w), a);
  };
  std::printf("weights %s; requirement: rate <= %.4f 1/s\n", w0.name.c_str(), kRequired);
  for (double kph : speeds) {
    const AugmentedDesign d = design(kph, w0, a0);
    const std::vector<Eigen::Index> keep = kept_states(d);
    const Tracked t = tracked(d);
    std::printf("\n%g km/h\n", kph);
    const std::vector<ClosedLoopMode> ms = closed_loop_modes(d, d.L, keep);
    print_modes("steady L", d, ms, keep, t);
    const std::vector<ClosedLoopMode> mt = closed_loop_modes(d, tv_gain(d, 13.5), keep);
    print_modes("time-varying K at 13.5 s", d, mt, keep, t);
    std::printf("  slowest lateral: steady %.4g, time-varying %.4g; slowest b_x: steady %.4g 1/s\n",
                slowest(ms, keep, t.lateral), slowest(mt, keep, t.lateral), slowest(ms, keep, {t.bx}));
  }
  // Sweeps: one weight times a factor, the rest as w0 / a0; slowest lateral and b_x rates (steady L).
  const std::vector<double> factors{1e-4, 1e-3, 1e-2, 1e-1, 10.0, 100.0};
  std::printf("\nsweep: slowest lateral mode [1/s] (steady L) at 30 / 80 / 130 km/h, one weight x factor\n");
  const auto row = [&](const std::string& name, const auto& apply) {
    std::printf("%-14s", name.c_str());
    for (double f : factors) {
      DesignWeights w = w0;
      Augmentation a = a0;
      apply(w, a, f);
      std::printf(" | x%-6g", f);
      for (double kph : {30.0, 80.0, 130.0}) {
        try {
          const AugmentedDesign d = design(kph, w, a);
          const std::vector<Eigen::Index> keep = kept_states(d);
          const std::vector<ClosedLoopMode> ms = closed_loop_modes(d, d.L, keep);
          std::printf(" %9.3g", slowest(ms, keep, tracked(d).lateral));
        } catch (const std::exception&) {
          std::printf(" %9s", "refused");
        }
      }
    }
    std::printf("\n");
    std::fflush(stdout);
  };
  for (int s : {ix::phi, ix::delta, ix::v_x, ix::v_y, ix::psi_dot, ix::phi_dot, ix::delta_dot, ix::thf_dot, ix::thr_dot,
                ix::F_fx, ix::F_rx, ix::F_fy, ix::F_ry})
    row(kStateNames[static_cast<std::size_t>(s)], [s](DesignWeights& w, Augmentation&, double f) { w.q(s) *= f; });
  row("all 14", [](DesignWeights& w, Augmentation&, double f) { w.q *= f; });
  row("lateral 8", [](DesignWeights& w, Augmentation&, double f) { w = lateral_weights_scaled(w, f); });
  for (std::size_t i = 0; i < a0.states.size(); ++i)
    row(std::string("q ") + to_string(a0.states[i].kind),
        [i](DesignWeights&, Augmentation& a, double f) { a.states[i].process_weight *= f; });
  // The measurement weights: R's scale, and each channel's R_ii alone (r_override = factor * noise_density^2).
  row("R scale", [](DesignWeights& w, Augmentation&, double f) { w.r_scale *= f; });
  for (const ChannelSpec& c : set.channels)
    row(std::string("R ") + to_string(c.channel), [&c, &w0](DesignWeights& w, Augmentation&, double f) {
      w.r_override.emplace_back(c.channel, f * w0.r_scale * c.noise_density * c.noise_density);
    });
  // The model's own modes (continuous A_a on the kept states) the lean takes part in, slower than 1 1/s:
  // what a filter that trusts the model (process weights -> 0) is left with.
  std::printf("\nopen loop: eigenvalues of A_a [1/s] with a lean share >= 10 %% and |Re| < 1 1/s, and the discrete design's\n"
              "lateral modes at lateral 8 x 1e-8, lateral bias weights x 100 (steady L)\n");
  for (double kph : speeds) {
    const AugmentedDesign d = design(kph, lateral_weights_scaled(w0, 1e-8), lateral_bias_weights_scaled(a0, 100.0));
    const std::vector<Eigen::Index> keep = kept_states(d);
    std::printf("%g km/h open loop:", kph);
    const int jp = position_in(keep, ix::phi);
    for (const ScaledEigen& e : scaled_eigen(d, d.model.A, keep)) {  // A_a [1/s], scaled
      const std::complex<double> l = e.value;
      if (e.share(jp) >= kShare && std::abs(l.real()) < 1.0)
        std::printf(" %.4g%+.3gi (phi %.2f)", l.real(), l.imag(), e.share(jp));
    }
    std::printf("\n");
    print_modes("design", d, closed_loop_modes(d, d.L, keep), keep, tracked(d));
  }
  // Joint: the eight lateral base weights times s_lat and the three lateral bias weights times f_b;
  // slowest lateral and slowest b_x mode at every schedule speed (steady L).
  std::printf("\njoint: lateral 8 x s_lat, lateral bias weights x f_b: slowest lateral / b_x rate [1/s] at 30 / 50 / 80 / 100 / 130 km/h\n");
  for (double f_b : {1.0, 1e2, 1e4})
    for (double s_lat : {1e-2, 1e-4, 1e-6, 1e-8, 1e-10}) {
      const DesignWeights w = lateral_weights_scaled(w0, s_lat);
      const Augmentation a = lateral_bias_weights_scaled(a0, f_b);
      std::printf("f_b %-6g s_lat %-6g", f_b, s_lat);
      for (double kph : speeds) {
        try {
          const AugmentedDesign d = design(kph, w, a);
          const std::vector<Eigen::Index> keep = kept_states(d);
          const std::vector<ClosedLoopMode> ms = closed_loop_modes(d, d.L, keep);
          const Tracked t = tracked(d);
          std::printf(" | %9.3g %8.3g", slowest(ms, keep, t.lateral), slowest(ms, keep, {t.bx}));
        } catch (const std::exception& e) {
          std::printf(" | %18s", "refused");
        }
      }
      std::printf("\n");
      std::fflush(stdout);
    }
  return 0;
}
}  // namespace

int main(int argc, char** argv) {
  if (argc > 2) {
    std::fprintf(stderr, "moto_lateral_modes: at most one argument (WEIGHTS_FILE), got %d\n", argc - 1);
    return 2;
  }
  try {
    return run(argc > 1 ? argv[1] : kSource + "/data/weights/imu_aug.toml");
  } catch (const std::exception& e) {  // the loaders' one line names the file, the key and what is allowed
    std::fprintf(stderr, "moto_lateral_modes: %s\n", e.what());
    return 2;
  }
}
