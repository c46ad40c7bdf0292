// Cost of the danger monitor (docs/danger.md "Monitor"): one danger_step (indicators, conditions,
// latches) at a leaning state with IMU sample; requirement <= 2 us per sample, no allocation. Two
// vehicles: the nominal one (thin-disc tyres, crown_ss = 0: the steady-turn lean's asin term is
// asin(0)) and the Kalman filters' (data/danger/kalman.toml: crowns 0.06 / 0.09 m, the round-tyre
// steady-turn lean the benchmark's Kalman columns run, docs/danger.md "Indicators").
#include <benchmark/benchmark.h>

#include <string>

#include "moto/estimator/danger/monitor.hpp"
#include "moto/estimator/equilibrium.hpp"
#include "moto/estimator/observer/weights.hpp"
#include "moto/io/vehicle_loader.hpp"
#include "moto/io/weights_loader.hpp"

namespace {

moto::VehicleParams nominal() {
  return moto::io::load_vehicle(std::string(MOTO_SOURCE_DIR) + "/data/vehicles/gsxr1000.toml");
}

/// One sample at 25 m/s, 0.4 rad lean with side slip and tyre forces, on the monitor of vehicle p.
void danger_monitor_on(benchmark::State& st, const moto::VehicleParams& p) {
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

/// BM_DangerMonitor: the nominal vehicle (thin discs).
void BM_DangerMonitor(benchmark::State& st) { danger_monitor_on(st, nominal()); }
BENCHMARK(BM_DangerMonitor);

/// BM_DangerMonitorKalman: the Kalman filters' vehicle (round tyres, crown_ss = 0.075 m).
void BM_DangerMonitorKalman(benchmark::State& st) {
  danger_monitor_on(st, moto::obs::kalman_vehicle(nominal(), moto::io::load_weights(std::string(MOTO_SOURCE_DIR) +
                                                                                      "/data/danger/kalman.toml")));
}
BENCHMARK(BM_DangerMonitorKalman);

}  // namespace
