// Generator for the C-header step tests: designs the IMU-set observer (GSX-R1000, default
// weights) and writes four C headers (io::write_gain_header, write_augmented_gain_header,
// write_schedule_gain_header) with, for each, a reference run of the C++ runtime on the same
// sample stream:
//   bike_gain.h       BIKE   fixed 14-state discrete observer at 80 km/h (obs::DiscreteObserver)
//   bike_aug.h        AUG    augmented (data/augmentation/imu_aug.toml, 20 states) at 80 km/h
//                            (obs::AugmentedDiscreteObserver)
//   bike_sched.h      SCHED  14-state schedule at 50, 80, 100 km/h (obs::AugmentedScheduledObserver,
//                            the C++ scheduled discrete runtime, on the designs without disturbances)
//   bike_aug_sched.h  ASCHED augmented schedule at 50, 80, 100 km/h (obs::AugmentedScheduledObserver)
// The fixed runs use deterministic inputs and measurements around the equilibrium; the scheduled
// runs a braking stream from 110 to 40 km/h, so the estimated v_x passes above, through and below
// the grid (clamping and both brackets).
// Usage: cheader_gen OUT_DIR  ->  OUT_DIR/<header>.h and OUT_DIR/<name>_reference.txt, each
//   line 1 "N NZ NU NY NE", line 2 the initial observer state (NZ: the deviation z for the fixed
//   forms, [X_hat; d] for the scheduled ones), line 3 the scale of each expected entry (NE: the
//   nominal_scales of the states at 80 km/h, obs::nominal_scale of the disturbances, 80 km/h for
//   the gain speed), then N lines u (NU) y (NY) expected (NE: X_hat (14), d (NA), and for the
//   scheduled forms the gain speed [m/s]), all %.17g.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <iostream>
#include <string>
#include <vector>

#include "moto/estimator/observer/augmented_observer.hpp"
#include "moto/estimator/observer/design.hpp"
#include "moto/estimator/observer/observer.hpp"
#include "moto/estimator/state_scales.hpp"
#include "moto/estimator/units.hpp"
#include "moto/io/augmentation_loader.hpp"
#include "moto/io/gain_header.hpp"
#include "moto/io/gain_io.hpp"
#include "moto/io/sensor_loader.hpp"
#include "moto/io/vehicle_loader.hpp"
#include "moto/io/weights_loader.hpp"

namespace {

using moto::units::kph_to_mps;
namespace obs = moto::obs;

/// Deterministic uniform numbers in [-1, 1) (64-bit LCG, Knuth's MMIX constants).
struct Lcg {
  std::uint64_t s = 0x9E3779B97F4A7C15ull;
  double next() {
    s = s * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(s >> 11) * (2.0 / 9007199254740992.0) - 1.0;
  }
};

struct Stream {
  std::vector<moto::Input> u;        ///< N x 4 [N m]
  std::vector<Eigen::VectorXd> y;    ///< N x m, channel units
};

/// Around the equilibrium of d: u* +- 2 N m, y* +- 5 % of max(1, |y*_j|).
Stream random_stream(const obs::ObserverDesign& d, int N, Lcg& r) {
  Stream s;
  for (int k = 0; k < N; ++k) {
    moto::Input u = d.u_star;
    for (int j = 0; j < moto::iu::n; ++j) u(j) += 2.0 * r.next();
    Eigen::VectorXd y = d.y_star;
    for (int j = 0; j < y.size(); ++j) y(j) += 0.05 * r.next() * std::max(1.0, std::abs(d.y_star(j)));
    s.u.push_back(u);
    s.y.push_back(y);
  }
  return s;
}

/// Braking from V0 to V1 [m/s] over N samples: the schedule's point at the true speed v (clamped
/// to the grid, obs::interpolate), the speed states scaled to v outside the grid, measured through
/// that point's C (dy = C dX); u = u*(v) +- 2 N m, y +- 1 % noise.
Stream braking_stream(const obs::GainSchedule& s, double V0, double V1, int N, Lcg& r) {
  Stream out;
  for (int k = 0; k < N; ++k) {
    const double v = V0 + (V1 - V0) * k / (N - 1);
    const obs::ScheduledPoint p = obs::interpolate(s, v);
    moto::State dX = moto::State::Zero();
    for (int i : {moto::ix::v_x, moto::ix::thf_dot, moto::ix::thr_dot}) dX(i) = p.X_star(i) * (v / p.speed - 1.0);
    moto::Input u = p.u_star;
    for (int j = 0; j < moto::iu::n; ++j) u(j) += 2.0 * r.next();
    Eigen::VectorXd y = p.y_star + p.C * dX;
    for (int j = 0; j < y.size(); ++j) y(j) += 0.01 * r.next() * std::max(1.0, std::abs(p.y_star(j)));
    out.u.push_back(u);
    out.y.push_back(y);
  }
  return out;
}

/// Runs `o` (already reset) over the stream at dt and writes the reference file. `extra` gives the
/// entries after X_hat (disturbances, gain speed).
bool write_reference(const std::string& path, obs::Observer& o, const Eigen::VectorXd& initial,
                     const Eigen::VectorXd& scales, const Stream& s, double dt,
                     const std::function<Eigen::VectorXd()>& extra) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) return false;
  const int N = static_cast<int>(s.u.size()), m = o.outputs();
  std::fprintf(f, "%d %d %d %d %d\n", N, static_cast<int>(initial.size()), moto::iu::n, m,
               static_cast<int>(scales.size()));
  for (const Eigen::VectorXd* v : {&initial, &scales}) {
    for (Eigen::Index i = 0; i < v->size(); ++i) std::fprintf(f, "%.17g ", (*v)(i));
    std::fprintf(f, "\n");
  }
  for (int k = 0; k < N; ++k) {
    // Sample k of the stream (sample.hpp): t_k = k dt, u_k, y_k read with u_k in force.
    const moto::State X_hat = o.update({k * dt, s.u[k], s.y[k]});
    const Eigen::VectorXd e = extra();
    for (int j = 0; j < moto::iu::n; ++j) std::fprintf(f, "%.17g ", s.u[k](j));
    for (int j = 0; j < m; ++j) std::fprintf(f, "%.17g ", s.y[k](j));
    for (int i = 0; i < moto::ix::n; ++i) std::fprintf(f, "%.17g ", X_hat(i));
    for (Eigen::Index i = 0; i < e.size(); ++i) std::fprintf(f, "%.17g ", e(i));
    std::fprintf(f, "\n");
  }
  return std::fclose(f) == 0;
}

/// A 14-state design as an augmented one without disturbance states (n_a = 0): the input of
/// obs::AugmentedScheduledObserver, which then steps the base designs' discrete observers blended.
obs::AugmentedDesign without_disturbances(const obs::ObserverDesign& d) {
  obs::AugmentedDesign a;
  a.base = d;
  a.augmentation.name = "none";
  a.model.A = d.A, a.model.B = d.B, a.model.C = d.C, a.model.D = d.D, a.model.Q = d.Q;
  a.G = d.G;
  a.dt = d.discrete->dt, a.Ad = d.discrete->Ad, a.Bd = d.discrete->Bd, a.L = d.discrete->L;
  return a;
}

/// Scales of the expected entries: the 14 states at V, the disturbances of `aug`, then V for the
/// gain speed if `with_speed`.
Eigen::VectorXd scales(const moto::VehicleParams& p, double V, const obs::Augmentation& aug, bool with_speed) {
  Eigen::VectorXd s(moto::ix::n + aug.size() + (with_speed ? 1 : 0));
  s.head<moto::ix::n>() = moto::nominal_scales(p, V);
  for (int i = 0; i < aug.size(); ++i) s(moto::ix::n + i) = obs::nominal_scale(aug.states[static_cast<std::size_t>(i)].kind);
  if (with_speed) s(s.size() - 1) = V;
  return s;
}

/// Prior deviation: 1 % of each state's equilibrium size, or 0.01 of its unit.
moto::State prior_deviation(const obs::ObserverDesign& d, Lcg& r) {
  moto::State x0;
  for (int i = 0; i < moto::ix::n; ++i) x0(i) = 0.01 * r.next() * std::max(1.0, std::abs(d.X_star(i)));
  return x0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: cheader_gen OUT_DIR\n";
    return 2;
  }
  const std::string out = argv[1];
  const moto::VehicleParams p = moto::io::load_vehicle(MOTO_SOURCE_DIR "/data/vehicles/gsxr1000.toml");
  const moto::SensorSet set = moto::io::load_sensor_set(MOTO_SOURCE_DIR "/data/sensors/imu.toml");
  const obs::DesignWeights w = moto::io::load_weights(MOTO_SOURCE_DIR "/data/weights/default.toml");
  const obs::Augmentation aug = moto::io::load_augmentation(MOTO_SOURCE_DIR "/data/augmentation/imu_aug.toml");
  const obs::GainSchedule sched =
      obs::design_schedule(p, moto::ModelConfig{}, set, {kph_to_mps(50.0), kph_to_mps(80.0), kph_to_mps(100.0)}, w);
  const obs::ObserverDesign& d = sched.designs[1];  // 80 km/h
  const double dt = d.discrete->dt;
  std::vector<obs::AugmentedDesign> plain, augmented;
  for (const obs::ObserverDesign& sd : sched.designs) {
    plain.push_back(without_disturbances(sd));
    augmented.push_back(obs::design_augmented(p, sd, aug));
  }
  moto::io::write_gain_header(out + "/bike_gain.h", d, "BIKE");
  moto::io::write_augmented_gain_header(out + "/bike_aug.h", augmented[1], "AUG");
  moto::io::write_schedule_gain_header(out + "/bike_sched.h", sched, "SCHED");
  moto::io::write_schedule_gain_header(out + "/bike_aug_sched.h", augmented, "ASCHED");

  Lcg r;
  bool ok = true;
  {  // fixed 14-state: 2 s at 200 Hz
    auto o = obs::make_discrete_observer(d);
    const moto::State x0 = prior_deviation(d, r);
    o->reset(d.X_star + x0);
    ok &= write_reference(out + "/fixed_reference.txt", *o, x0, scales(p, d.speed, {}, false), random_stream(d, 400, r),
                          dt, [] { return Eigen::VectorXd(); });
  }
  {  // fixed augmented, disturbance prior d0 != 0
    obs::AugmentedDiscreteObserver o(augmented[1]);
    Eigen::VectorXd z0(o.M().rows());
    z0 << prior_deviation(d, r), Eigen::VectorXd::Constant(aug.size(), 0.01);
    o.set_disturbances(z0.tail(aug.size()));
    o.reset(d.X_star + z0.head<moto::ix::n>());
    ok &= write_reference(out + "/aug_reference.txt", o, z0, scales(p, d.speed, aug, false), random_stream(d, 400, r),
                          dt, [&] { return o.disturbances(); });
  }
  // Scheduled: braking 110 -> 40 km/h in 4 s (4.9 m/s^2), prior X*(100 km/h) with v_x = 110 km/h.
  const Stream braking = braking_stream(sched, kph_to_mps(110.0), kph_to_mps(40.0), 800, r);
  for (const auto* designs : {&plain, &augmented}) {
    obs::AugmentedScheduledObserver o(*designs);
    const int na = designs->front().states() - moto::ix::n;
    Eigen::VectorXd xs0(moto::ix::n + na);
    xs0 << sched.designs.back().X_star, Eigen::VectorXd::Zero(na);
    xs0(moto::ix::v_x) = kph_to_mps(110.0);
    o.reset(xs0.head<moto::ix::n>());
    const std::string name = na == 0 ? "/sched_reference.txt" : "/aug_sched_reference.txt";
    ok &= write_reference(out + name, o, xs0, scales(p, d.speed, na == 0 ? obs::Augmentation{} : aug, true), braking, dt, [&] {
      Eigen::VectorXd e(na + 1);
      e << o.disturbances(), o.gain_speed();
      return e;
    });
  }
  return ok ? 0 : 1;
}
