// Generator for the C-header step test: designs the IMU-set observer at 80 km/h, writes its C
// header (prefix BIKE, io::write_gain_header) and a reference run of the C++ runtime observer
// (obs::make_discrete_observer) on deterministic inputs and measurements around the equilibrium.
// Usage: cheader_gen OUT_DIR  ->  OUT_DIR/bike_gain.h, OUT_DIR/bike_reference.txt
//   reference file: line 1 "N NX NU NY", line 2 the initial deviation x0 (NX), then N lines of
//   u (NU) y (NY) X_hat (NX), all %.17g.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <iostream>
#include <string>

#include "moto/estimator/observer/design.hpp"
#include "moto/estimator/observer/observer.hpp"
#include "moto/estimator/units.hpp"
#include "moto/io/gain_io.hpp"
#include "moto/io/sensor_loader.hpp"
#include "moto/io/vehicle_loader.hpp"

namespace {

/// Deterministic uniform numbers in [-1, 1) (64-bit LCG, Knuth's MMIX constants).
struct Lcg {
  std::uint64_t s = 0x9E3779B97F4A7C15ull;
  double next() {
    s = s * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(s >> 11) * (2.0 / 9007199254740992.0) - 1.0;
  }
};

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: cheader_gen OUT_DIR\n";
    return 2;
  }
  const std::string out = argv[1];
  const moto::VehicleParams p = moto::io::load_vehicle(MOTO_SOURCE_DIR "/data/vehicles/gsxr1000.toml");
  const moto::SensorSet s = moto::io::load_sensor_set(MOTO_SOURCE_DIR "/data/sensors/imu.toml");
  const moto::obs::ObserverDesign d = moto::obs::design_observer(p, moto::ModelConfig{}, s, moto::units::kph_to_mps(80.0));
  moto::io::write_gain_header(out + "/bike_gain.h", d, "BIKE");

  auto o = moto::obs::make_discrete_observer(d);
  Lcg r;
  moto::State x0;  // initial deviation: 1 % of each state's equilibrium size, or 0.01 of its unit
  for (int i = 0; i < moto::ix::n; ++i) x0(i) = 0.01 * r.next() * std::max(1.0, std::abs(d.X_star(i)));
  o->reset(d.X_star + x0);
  const int N = 400, m = d.outputs();  // 2 s at 200 Hz
  std::FILE* f = std::fopen((out + "/bike_reference.txt").c_str(), "w");
  if (!f) return 1;
  std::fprintf(f, "%d %d %d %d\n", N, moto::ix::n, moto::iu::n, m);
  for (int i = 0; i < moto::ix::n; ++i) std::fprintf(f, "%.17g ", x0(i));
  std::fprintf(f, "\n");
  for (int k = 0; k < N; ++k) {
    moto::Input u = d.u_star;
    for (int j = 0; j < moto::iu::n; ++j) u(j) += 2.0 * r.next();  // +-2 N m
    Eigen::VectorXd y = d.y_star;
    for (int j = 0; j < m; ++j) y(j) += 0.05 * r.next() * std::max(1.0, std::abs(d.y_star(j)));
    // Sample k of the stream (sample.hpp): t_k = k dt, u_k, y_k read with u_k in force.
    const moto::State& X_hat = o->update({k * d.discrete->dt, u, y});
    for (int j = 0; j < moto::iu::n; ++j) std::fprintf(f, "%.17g ", u(j));
    for (int j = 0; j < m; ++j) std::fprintf(f, "%.17g ", y(j));
    for (int i = 0; i < moto::ix::n; ++i) std::fprintf(f, "%.17g ", X_hat(i));
    std::fprintf(f, "\n");
  }
  return std::fclose(f) == 0 ? 0 : 1;
}
