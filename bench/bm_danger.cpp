// Cost of the danger monitor (docs/danger.md "Monitor"): one danger_step (indicators, conditions,
// latches) at a leaning state with IMU sample; requirement <= 2 us per sample, no allocation.
#include <benchmark/benchmark.h>

#include "moto/estimator/danger/monitor.hpp"
#include "moto/estimator/equilibrium.hpp"
#include "moto/io/vehicle_loader.hpp"

namespace {

/// BM_DangerMonitor: one sample at 25 m/s, 0.4 rad lean with side slip and tyre forces.
void BM_DangerMonitor(benchmark::State& st) {
  const moto::VehicleParams p = moto::io::load_vehicle(std::string(MOTO_SOURCE_DIR) + "/data/vehicles/gsxr1000.toml");
  const moto::danger::DangerModel m(p, moto::danger::DangerThresholds{}, 200.0);
  moto::danger::DangerData dd(m);
  moto::State X = moto::straight_running_equilibrium(p, moto::ModelConfig{}, 25.0).X;
  X(moto::ix::phi) = -0.4;
  X(moto::ix::v_y) = -0.2;
  X(moto::ix::psi_dot) = 0.2;
  X(moto::ix::F_fy) = -900.0;
  X(moto::ix::F_ry) = -1100.0;
  moto::danger::ImuSample imu;
  imu.f_S << -1.0, 0.3, 9.5;
  imu.w_S << -0.1, 0.05, 0.2;
  for (auto _ : st) {
    imu.w_S.x() += 1e-12;  // a changing sample
    moto::danger::danger_step(m, dd, X, imu);
    benchmark::DoNotOptimize(dd.warning.data());
    benchmark::DoNotOptimize(dd.ind.utilisation.data());
  }
}
BENCHMARK(BM_DangerMonitor);

}  // namespace
