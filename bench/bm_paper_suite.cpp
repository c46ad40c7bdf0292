// Wall time of the whole paper suite (moto paper; must <= 120 s, goal <= 20 s on the
// 2-core machine): every scenarios/paper/*.toml on the default plants, the five observer settings,
// all files and figures, into a temporary directory. One iteration is one full suite.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <unistd.h>

#include "moto/suite/paper_suite.hpp"

namespace {

void BM_PaperSuite(benchmark::State& st) {
  namespace fs = std::filesystem;
  moto::suite::SuiteOptions o;
  const std::string src = MOTO_SOURCE_DIR;
  o.scenario_dir = src + "/scenarios/paper";
  o.paper_sensors = src + "/data/sensors/paper.toml";
  o.imu_sensors = src + "/data/sensors/imu.toml";
  o.weights = src + "/data/weights/default.toml";
  o.kalman_weights = src + "/data/weights/kalman.toml";
  o.figures = st.range(0) != 0;
  const fs::path out = fs::temp_directory_path() / ("moto_bench_paper_" + std::to_string(::getpid()));
  o.out_dir = out.string();
  for (auto _ : st) {
    const moto::suite::SuiteResult r = moto::suite::run_paper_suite(o, nullptr);
    benchmark::DoNotOptimize(r.wall_seconds);
  }
  fs::remove_all(out);
}
// Arg 1: with figures (what `moto paper` does), 0: without (the simulation and estimation alone).
BENCHMARK(BM_PaperSuite)->Arg(1)->Arg(0)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

}  // namespace
