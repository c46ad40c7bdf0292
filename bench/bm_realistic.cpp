// Cost of the Simbody `realistic` plant (the 8 s lane change must run >= 20x faster than
// real time, goal >= 50x): the 100 km/h lane change of scenarios/lane_change_100kph.toml with the
// rider at 100 Hz, the default integration of runs::RealisticPlant (RK-Merson at
// sim::kRealisticAccuracy, step <= control period / 3: moto/reference_sim/realistic_integration.hpp),
// no settling. Counters: real-time factor, and the run's Simbody realizations and accepted steps
// (load-independent: the wall time of the shared machine varies, these do not).
#include <benchmark/benchmark.h>

#include "moto/runs/realistic_plant.hpp"

namespace {

void BM_RealisticLaneChange(benchmark::State& st) {
  const moto::rider::Scenario s =
      moto::rider::load_scenario(std::string(MOTO_SOURCE_DIR) + "/scenarios/lane_change_100kph.toml");
  moto::runs::RealisticSettings opt;
  opt.realistic_params_file = std::string(MOTO_SOURCE_DIR) + "/data/vehicles/gsxr1000_realistic.toml";
  const moto::runs::RealisticPlant plant(opt);
  for (auto _ : st) {
    auto r = plant.run(s, {});
    benchmark::DoNotOptimize(r);
    st.counters["realtime_factor"] = benchmark::Counter(s.duration, benchmark::Counter::kIsIterationInvariantRate);
    st.counters["realizations"] = static_cast<double>(r.realizations);
    st.counters["steps"] = static_cast<double>(r.steps_taken);
  }
}
BENCHMARK(BM_RealisticLaneChange)->Unit(benchmark::kMillisecond);

}  // namespace
