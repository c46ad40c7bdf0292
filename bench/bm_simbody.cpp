// Cost of the Simbody `matched` plant: one realization to Acceleration at a random state, and the
// whole 8 s, 100 km/h lane change (rider at 100 Hz) at integrator accuracy 1e-6.
#include <benchmark/benchmark.h>

#include <random>

#include "moto/io/vehicle_loader.hpp"
#include "moto/reference_sim/crosscheck.hpp"
#include "moto/io/realistic_params_loader.hpp"
#include "moto/simbody/plant.hpp"
#include "moto/simbody/realistic_plant.hpp"
#include "moto/simbody/realistic_start.hpp"
#include "moto/runs/jourdain_plant.hpp"
#include "moto/runs/matched_plant.hpp"

namespace {

const moto::VehicleParams& vehicle() {
  static const moto::VehicleParams p = moto::io::load_vehicle(std::string(MOTO_SOURCE_DIR) + "/data/vehicles/gsxr1000.toml");
  return p;
}

void BM_SimbodyDerivative(benchmark::State& st) {
  const moto::sim::Plant plant(vehicle());
  std::mt19937_64 rng(20241010);
  const moto::StaticLoads L = moto::static_loads(vehicle());
  const moto::sim::RandomCase c = moto::sim::random_case(rng, vehicle(), L.F_fz, L.F_rz);
  SimTK::State s = plant.make_state(c.X, c.u);
  for (auto _ : st) {
    // Touch a coordinate so that Simbody must realize again from Position (no cached stages).
    s.updQ()[0] += 1e-12;
    moto::State dX = plant.x_dot(s);  // realizes to Acceleration
    benchmark::DoNotOptimize(dX);
  }
}
BENCHMARK(BM_SimbodyDerivative)->Unit(benchmark::kMicrosecond);

// One realization of the `realistic` plant to Acceleration (the unit of its cost: a danger run
// makes about 20 per 5 ms sample), from Position up, at the 20 m/s straight start leaned by 0.2
// rad and with relaxed tyre forces: Simbody's stages, the tyre, suspension, actuator and gravity
// elements (docs/benchmarks.md, "The realistic plant's cost (2026-12-17)").
void BM_RealisticDerivative(benchmark::State& st) {
  const moto::sim::RealisticParams p = moto::sim::load_realistic_params(
      std::string(MOTO_SOURCE_DIR) + "/data/vehicles/gsxr1000_realistic.toml", vehicle());
  const moto::sim::RealisticPlant plant(p, moto::sim::RealisticConfig{});
  const moto::sim::RealisticStart start = moto::sim::realistic_straight_start(plant, 20.0);
  moto::State X = start.Z.head<moto::ix::n>();
  X[moto::ix::phi] = 0.2;
  X[moto::ix::F_fy] = 300.0;
  X[moto::ix::F_ry] = 400.0;
  SimTK::State s = plant.make_state(X, start.u, start.pose);
  for (auto _ : st) {
    s.updQ()[0] += 1e-12;  // a new configuration: every stage from Position up
    plant.system().realize(s, SimTK::Stage::Acceleration);
    benchmark::DoNotOptimize(plant.matter().getMobilizedBody(plant.bodies().rear_body).getBodyAcceleration(s));
  }
}
BENCHMARK(BM_RealisticDerivative)->Unit(benchmark::kMicrosecond);

void BM_SimbodyLaneChange(benchmark::State& st) {
  moto::rider::Scenario s = moto::rider::load_scenario(std::string(MOTO_SOURCE_DIR) + "/scenarios/lane_change_100kph.toml");
  moto::runs::MatchedSettings opt;
  opt.accuracy = 1e-6;
  const moto::runs::MatchedPlant plant(opt);
  for (auto _ : st) {
    auto r = plant.run(s, {});
    benchmark::DoNotOptimize(r);
    st.counters["realtime_factor"] = benchmark::Counter(s.duration, benchmark::Counter::kIsIterationInvariantRate);
  }
}
BENCHMARK(BM_SimbodyLaneChange)->Unit(benchmark::kMillisecond);

void BM_JourdainLaneChange(benchmark::State& st) {
  moto::rider::Scenario s = moto::rider::load_scenario(std::string(MOTO_SOURCE_DIR) + "/scenarios/lane_change_100kph.toml");
  s.rel_tol = s.abs_tol = 1e-6;
  for (auto _ : st) {
    auto r = moto::runs::JourdainPlant().run(s, {});
    benchmark::DoNotOptimize(r);
    st.counters["realtime_factor"] = benchmark::Counter(s.duration, benchmark::Counter::kIsIterationInvariantRate);
  }
}
BENCHMARK(BM_JourdainLaneChange)->Unit(benchmark::kMillisecond);

}  // namespace
