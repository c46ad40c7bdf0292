// Cost of the Simbody `matched` plant: one realization to Acceleration at a random state, and the
// whole 8 s, 100 km/h lane change (rider at 100 Hz) at integrator accuracy 1e-6.
#include <benchmark/benchmark.h>

#include <random>

#include "moto/io/vehicle_loader.hpp"
#include "moto/reference_sim/crosscheck.hpp"
#include "moto/simbody/plant.hpp"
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
