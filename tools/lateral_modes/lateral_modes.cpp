// Exploratory eigen-analysis of imu+aug's lateral offset modes (docs/observer.md sec. 11.8). Not part of
// ctest. For the discrete 200 Hz design the suite runs (data/weights/imu_aug.toml,
// data/augmentation/imu_aug.toml, GSX-R1000) at the schedule speeds: the modes of the filter's closed
// loop (I - K C_a) A_d (psi removed: decoupled) in which the lean phi or a lateral bias (gyro_bias_x,
// gyro_bias_z, accel_bias_y) takes part with a share >= 10 % (scaled eigenvector component against
// the mode's largest), for K = the steady gain L and for K_k of the time-varying gain at 13.5 s (the
// centre of the suite's final window, docs/observer.md sec. 11.1, from its prior P_0 at a fixed
// speed); then the slowest such rate against each process weight and each bias weight.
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

struct Mode {
  double rate = 0;           ///< [1/s] ln|z| / dt
  double im = 0;             ///< [rad/s] arg(z) / dt
  Eigen::VectorXd share;     ///< r [-]: |v_j| / max |v| in scaled states
};

/// Indices of phi and the lateral biases in the augmented state (n), and of b_x.
struct Tracked {
  std::vector<int> lateral;  ///< phi, then gyro_bias_x, gyro_bias_z, accel_bias_y as present
  std::vector<std::string> names;
  int bx = -1;
};

/// The lateral biases: the gyro x, z and accelerometer y biases (the lean's modes, docs/observer.md sec. 11.8).
bool is_lateral_bias(Disturbance k) {
  return k == Disturbance::gyro_bias_x || k == Disturbance::gyro_bias_z || k == Disturbance::accel_bias_y;
}
/// The eight lateral base states whose process weights the sweeps scale together ("lateral 8").
constexpr int kLateral8[8] = {ix::phi, ix::delta, ix::v_y, ix::psi_dot, ix::phi_dot, ix::delta_dot, ix::F_fy, ix::F_ry};
void scale_lateral(DesignWeights& w, double f) {
  for (int s : kLateral8) w.q(s) *= f;
}
/// The lateral biases' process weights times f.
void scale_lateral_biases(Augmentation& a, double f) {
  for (DisturbanceSpec& st : a.states)
    if (is_lateral_bias(st.kind)) st.process_weight *= f;
}

Tracked tracked(const AugmentedDesign& d) {
  Tracked t;
  t.lateral.push_back(ix::phi);
  t.names.push_back("phi");
  for (int i = 0; i < d.augmentation.size(); ++i) {
    const Disturbance k = d.augmentation.states[static_cast<std::size_t>(i)].kind;
    if (is_lateral_bias(k)) {
      t.lateral.push_back(ix::n + i);
      t.names.push_back(to_string(k));
    }
    if (k == Disturbance::accel_bias_x) t.bx = ix::n + i;
  }
  return t;
}

/// Modes of (I - K C_a) A_d on the kept states, scaled by the nominal state scales. K: n x m.
std::vector<Mode> modes(const AugmentedDesign& d, const Eigen::MatrixXd& K, const std::vector<Eigen::Index>& keep) {
  const int n = d.states(), r = static_cast<int>(keep.size());
  const Eigen::MatrixXd M = (Eigen::MatrixXd::Identity(n, n) - K * d.model.C) * d.Ad;  // n x n [-]
  Eigen::MatrixXd Ms(r, r);  // r x r [-]: S^-1 M S
  for (int i = 0; i < r; ++i)
    for (int j = 0; j < r; ++j) Ms(i, j) = M(keep[i], keep[j]) * d.model.state_scale(keep[j]) / d.model.state_scale(keep[i]);
  const Eigen::EigenSolver<Eigen::MatrixXd> es(Ms);
  std::vector<Mode> out;
  for (int k = 0; k < r; ++k) {
    const Eigen::VectorXd mag = es.eigenvectors().col(k).cwiseAbs();
    out.push_back({std::log(std::abs(es.eigenvalues()(k))) / d.dt, std::arg(es.eigenvalues()(k)) / d.dt, mag / mag.maxCoeff()});
  }
  std::sort(out.begin(), out.end(), [](const Mode& a, const Mode& b) { return a.rate > b.rate; });
  return out;
}

int position(const std::vector<Eigen::Index>& keep, int state) {
  return static_cast<int>(std::find(keep.begin(), keep.end(), state) - keep.begin());
}

/// Slowest rate [1/s] over the modes a state of `states` takes part in (share >= kShare).
double slowest(const std::vector<Mode>& ms, const std::vector<Eigen::Index>& keep, const std::vector<int>& states) {
  double s = -1e300;
  for (const Mode& m : ms)
    for (int st : states)
      if (m.share(position(keep, st)) >= kShare) s = std::max(s, m.rate);
  return s;
}

/// K_k of the time-varying gain after t [s] at a fixed speed, from time_varying_prior (docs/observer.md
/// sec. 11.1), on the kept states, expanded to n x m with zero rows on the decoupled ones.
Eigen::MatrixXd tv_gain(const AugmentedDesign& d, const std::vector<Eigen::Index>& keep, double t) {
  const int r = static_cast<int>(keep.size()), m = static_cast<int>(d.model.C.rows());
  Eigen::MatrixXd A(r, r), Q(r, r), C(m, r), P(r, r);  // kept-state blocks of A_d, Q_d, C_a, P_0
  const Eigen::MatrixXd P0 = time_varying_prior(d);
  for (int i = 0; i < r; ++i) {
    for (int j = 0; j < r; ++j) {
      A(i, j) = d.Ad(keep[i], keep[j]);
      Q(i, j) = d.Qd(keep[i], keep[j]);
      P(i, j) = P0(keep[i], keep[j]);
    }
    C.col(i) = d.model.C.col(keep[i]);
  }
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(r, r);
  const int N = static_cast<int>(std::lround(t / d.dt));
  Eigen::MatrixXd K(r, m);
  for (int k = 0; k <= N; ++k) {  // P is P_{k|k-1}
    if (k > 0) P = A * P * A.transpose() + Q;
    K = P * C.transpose() * (C * P * C.transpose() + d.Rd).inverse();
    const Eigen::MatrixXd IKC = I - K * C;
    P = IKC * P * IKC.transpose() + K * d.Rd * K.transpose();
    P = 0.5 * (P + P.transpose());
  }
  Eigen::MatrixXd Kn = Eigen::MatrixXd::Zero(d.states(), m);
  for (int i = 0; i < r; ++i) Kn.row(keep[i]) = K.row(i);
  return Kn;
}

void print_modes(const char* what, const AugmentedDesign& d, const std::vector<Mode>& ms,
                 const std::vector<Eigen::Index>& keep, const Tracked& t) {
  std::printf("  %s: modes with a lateral share >= 10 %% (rate [1/s], freq [rad/s], shares", what);
  for (const std::string& s : t.names) std::printf(" %s", s.c_str());
  std::printf(" b_x; largest other states)\n");
  for (const Mode& m : ms) {
    bool in = false;
    for (int st : t.lateral) in = in || m.share(position(keep, st)) >= kShare;
    if (!in) continue;
    std::printf("    %10.4g %8.3g |", m.rate, m.im);
    for (int st : t.lateral) std::printf(" %5.3f", m.share(position(keep, st)));
    std::printf(" %5.3f |", t.bx >= 0 ? m.share(position(keep, t.bx)) : 0.0);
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
    const std::vector<Mode> ms = modes(d, d.L, keep);
    print_modes("steady L", d, ms, keep, t);
    const std::vector<Mode> mt = modes(d, tv_gain(d, keep, 13.5), keep);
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
          const std::vector<Mode> ms = modes(d, d.L, keep);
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
  row("lateral 8", [](DesignWeights& w, Augmentation&, double f) {
    scale_lateral(w, f);
  });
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
    DesignWeights w = w0;
    Augmentation a = a0;
    scale_lateral(w, 1e-8);
    scale_lateral_biases(a, 100.0);
    const AugmentedDesign d = design(kph, w, a);
    const std::vector<Eigen::Index> keep = kept_states(d);
    const int r = static_cast<int>(keep.size());
    Eigen::MatrixXd As(r, r);  // r x r [1/s], scaled
    for (int i = 0; i < r; ++i)
      for (int j = 0; j < r; ++j) As(i, j) = d.model.A(keep[i], keep[j]) * d.model.state_scale(keep[j]) / d.model.state_scale(keep[i]);
    const Eigen::EigenSolver<Eigen::MatrixXd> es(As);
    std::printf("%g km/h open loop:", kph);
    for (int k = 0; k < r; ++k) {
      const Eigen::VectorXd mag = es.eigenvectors().col(k).cwiseAbs();
      const std::complex<double> l = es.eigenvalues()(k);
      if (mag(position(keep, ix::phi)) >= kShare * mag.maxCoeff() && std::abs(l.real()) < 1.0)
        std::printf(" %.4g%+.3gi (phi %.2f)", l.real(), l.imag(), mag(position(keep, ix::phi)) / mag.maxCoeff());
    }
    std::printf("\n");
    print_modes("design", d, modes(d, d.L, keep), keep, tracked(d));
  }
  // Joint: the eight lateral base weights times s_lat and the three lateral bias weights times f_b;
  // slowest lateral and slowest b_x mode at every schedule speed (steady L).
  std::printf("\njoint: lateral 8 x s_lat, lateral bias weights x f_b: slowest lateral / b_x rate [1/s] at 30 / 50 / 80 / 100 / 130 km/h\n");
  for (double f_b : {1.0, 1e2, 1e4})
    for (double s_lat : {1e-2, 1e-4, 1e-6, 1e-8, 1e-10}) {
      DesignWeights w = w0;
      Augmentation a = a0;
      scale_lateral(w, s_lat);
      scale_lateral_biases(a, f_b);
      std::printf("f_b %-6g s_lat %-6g", f_b, s_lat);
      for (double kph : speeds) {
        try {
          const AugmentedDesign d = design(kph, w, a);
          const std::vector<Eigen::Index> keep = kept_states(d);
          const std::vector<Mode> ms = modes(d, d.L, keep);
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
