// Cost of the Jourdain model (full MF-MC, corrected, body formulation): one h(X, u) through the
// Model/Data pipeline and through the (VehicleParams, ModelConfig) wrapper, the exact Jacobians
// A, B, C, D (paper sensor set) with reused workspaces, the linearize() wrapper, and the
// straight-running equilibrium. docs/benchmarks.md, section "Model/Data core".
#include <benchmark/benchmark.h>

#include "moto/estimator/dynamics/jacobian.hpp"
#include "moto/estimator/dynamics/output_jacobian.hpp"
#include "moto/estimator/equilibrium.hpp"
#include "moto/estimator/units.hpp"
#include "moto/io/vehicle_loader.hpp"

namespace {

const moto::VehicleParams& vehicle() {
  static const moto::VehicleParams p = moto::io::load_vehicle(std::string(MOTO_SOURCE_DIR) + "/data/vehicles/gsxr1000.toml");
  return p;
}

/// A fixed, generic state (leaning, steering, slipping) so no branch is trivially skipped.
moto::State generic_state() {
  moto::State X;
  X << 0.1, 0.3, 0.05, 25.0, 0.4, 0.2, 0.3, 0.5, 89.0, 85.0, 50.0, 300.0, 400.0, 600.0;
  return X;
}
const moto::Input kInput(1.0, 30.0, 0.0, 0.0);

/// h(X, u) through the Model/Data pipeline of p's model, workspace reused.
void run_derivative(benchmark::State& st, const moto::VehicleParams& p) {
  const moto::Model model(p, moto::ModelConfig{});  // body, corrected, exact, mfmc, combined slip
  moto::Data<double> data;
  moto::State X = generic_state();
  for (auto _ : st) {
    benchmark::DoNotOptimize(X);
    const moto::State& dX = moto::h<double>(model, data, X, kInput);
    benchmark::DoNotOptimize(dX);
  }
}

void BM_Derivative(benchmark::State& st) { run_derivative(st, vehicle()); }
BENCHMARK(BM_Derivative);

void BM_DerivativeRound(benchmark::State& st) {  // toroidal tyres, r_c 0.06 / 0.09 m (docs/model.md sec. 8.1)
  moto::VehicleParams p = vehicle();
  p.front_wheel.crown_radius = 0.06;
  p.rear_wheel.crown_radius = 0.09;
  run_derivative(st, p);
}
BENCHMARK(BM_DerivativeRound);

void BM_DerivativeWrapper(benchmark::State& st) {  // builds the Model on every call
  const moto::ModelConfig cfg;
  moto::State X = generic_state();
  for (auto _ : st) {
    benchmark::DoNotOptimize(X);
    moto::State dX = moto::h<double>(vehicle(), cfg, X, kInput);
    benchmark::DoNotOptimize(dX);
  }
}
BENCHMARK(BM_DerivativeWrapper);

void BM_Jacobian(benchmark::State& st) {  // A, B, C, D at one state, workspaces reused
  const moto::ModelConfig cfg;
  const moto::Model model(vehicle(), cfg);
  const moto::SensorSet set = moto::paper_sensor_set();
  moto::JacobianData jd;
  moto::Linearization L;
  const moto::State X = generic_state();
  for (auto _ : st) {
    moto::compute_jacobians(model, jd, X, kInput, L);
    moto::OutputLinearization O = moto::outputs_from_linearization(vehicle(), cfg, set, X, L);
    benchmark::DoNotOptimize(L);
    benchmark::DoNotOptimize(O);
  }
}
BENCHMARK(BM_Jacobian)->Unit(benchmark::kMicrosecond);

void BM_Linearize(benchmark::State& st) {  // A, B through the (VehicleParams, ModelConfig) wrapper
  const moto::ModelConfig cfg;
  const moto::State X = generic_state();
  for (auto _ : st) {
    auto L = moto::linearize(vehicle(), cfg, X, kInput);
    benchmark::DoNotOptimize(L);
  }
}
BENCHMARK(BM_Linearize)->Unit(benchmark::kMicrosecond);

void BM_Equilibrium(benchmark::State& st) {
  for (auto _ : st) {
    auto eq = moto::straight_running_equilibrium(vehicle(), moto::ModelConfig{}, moto::units::kph_to_mps(80));
    benchmark::DoNotOptimize(eq);
  }
}
BENCHMARK(BM_Equilibrium)->Unit(benchmark::kMillisecond);

}  // namespace
