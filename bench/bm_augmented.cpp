// Cost of the augmented observers (docs/observer.md sec. 11) on the largest augmentation of the
// suite, imu+aug (data/augmentation/imu_aug.toml on data/sensors/imu.toml: 14 + 6 states, 8
// outputs): one discrete step through the Observer interface (fixed gain at 80 km/h), one step of
// the scheduled form the suite runs (30..130 km/h every 10 km/h), and the design of the augmented
// gain (CARE + ZOH + DARE on the augmented pair), alone and with its base design.
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "moto/estimator/observer/augmented_observer.hpp"
#include "moto/estimator/observer/augmented_tv_observer.hpp"
#include "moto/estimator/observer/design.hpp"
#include "moto/estimator/units.hpp"
#include "moto/io/augmentation_loader.hpp"
#include "moto/io/sensor_loader.hpp"
#include "moto/io/vehicle_loader.hpp"
#include "moto/io/weights_loader.hpp"

namespace {

std::string source(const char* rel) { return std::string(MOTO_SOURCE_DIR) + "/" + rel; }

struct Inputs {
  moto::VehicleParams p = moto::io::load_vehicle(source("data/vehicles/gsxr1000.toml"));
  moto::SensorSet imu = moto::io::load_sensor_set(source("data/sensors/imu.toml"));
  moto::obs::DesignWeights w = moto::io::load_weights(source("data/weights/default.toml"));
  moto::obs::Augmentation aug = moto::io::load_augmentation(source("data/augmentation/imu_aug.toml"));
};
const Inputs& inputs() {
  static const Inputs in;
  return in;
}

/// Base design (discrete at the sensor rate, DesignOptions default) at speed V [m/s].
moto::obs::ObserverDesign base_design(double V) {
  const Inputs& in = inputs();
  return moto::obs::design_observer(in.p, moto::ModelConfig{}, in.imu, V, in.w);
}
const moto::obs::AugmentedDesign& design80() {
  static const moto::obs::AugmentedDesign d =
      moto::obs::design_augmented(inputs().p, base_design(moto::units::kph_to_mps(80.0)), inputs().aug);
  return d;
}

/// Steps `o` on a slowly changing measurement at the operating point of `d`, sample time d.dt.
void run_steps(benchmark::State& st, moto::obs::Observer& o, const moto::obs::AugmentedDesign& d) {
  moto::obs::SensorSample s{0.0, d.base.u_star, d.base.y_star};
  for (auto _ : st) {
    s.y(0) += 1e-9;  // a changing measurement
    s.t += d.dt;
    benchmark::DoNotOptimize(s.y.data());
    const moto::State& X = o.update(s);
    benchmark::DoNotOptimize(X.data());
  }
  st.SetLabel(std::to_string(d.states()) + " states, " + std::to_string(d.base.y_star.size()) + " outputs");
}

/// BM_AugmentedObserverStep: AugmentedDiscreteObserver::update through the Observer interface;
/// requirement <= 200 ns, goal 100 ns.
void BM_AugmentedObserverStep(benchmark::State& st) {
  moto::obs::AugmentedDiscreteObserver o(design80());
  run_steps(st, o, design80());
}
BENCHMARK(BM_AugmentedObserverStep);

/// The scheduled form of the suite's imu+aug setting (11 points, interpolation every step).
void BM_AugmentedScheduledStep(benchmark::State& st) {
  std::vector<moto::obs::AugmentedDesign> ds;
  for (double v = 30.0; v <= 130.0; v += 10.0)
    ds.push_back(moto::obs::design_augmented(inputs().p, base_design(moto::units::kph_to_mps(v)), inputs().aug));
  moto::obs::AugmentedScheduledObserver o(ds);
  run_steps(st, o, ds[5]);  // 80 km/h
}
BENCHMARK(BM_AugmentedScheduledStep);

/// The time-varying observer on `aug`'s disturbances: the 80 km/h design (scheduled false) or the
/// 11-point schedule 30..130 km/h, stepped at 80 km/h.
void run_time_varying(benchmark::State& st, const moto::obs::Augmentation& aug, bool scheduled) {
  std::vector<moto::obs::AugmentedDesign> ds;
  for (double v = scheduled ? 30.0 : 80.0; v <= (scheduled ? 130.0 : 80.0); v += 10.0)
    ds.push_back(moto::obs::design_augmented(inputs().p, base_design(moto::units::kph_to_mps(v)), aug));
  moto::obs::AugmentedTimeVaryingObserver o(ds);
  run_steps(st, o, ds[scheduled ? 5 : 0]);  // 80 km/h
}

/// BM_AugmentedTimeVaryingStep/0: AugmentedTimeVaryingObserver::update at the 80 km/h design (the
/// Riccati recursion on 19 kept states, 8 outputs: ~7.9e4 flops, augmented_tv_observer.hpp);
/// /1: its scheduled form, the suite's imu+aug with prior_std (11 points, interpolation every step).
/// The fixed Qd (imu_aug.toml has no [adaptation]; switched off in case a file has one).
void BM_AugmentedTimeVaryingStep(benchmark::State& st) {
  moto::obs::Augmentation aug = inputs().aug;
  aug.adaptation = {};
  run_time_varying(st, aug, st.range(0) != 0);
}
BENCHMARK(BM_AugmentedTimeVaryingStep)->Arg(0)->Arg(1);

/// BM_AugmentedAdaptiveStep/0, /1: the same with the opt-in adaptive process noise of
/// data/augmentation/imu_aug_adaptive.toml's [adaptation] (docs/observer.md sec. 11.2: the NIS, its
/// window sum, the scaled Qd); the ratio to BM_AugmentedTimeVaryingStep of the same run is
/// docs/benchmarks.md's figure.
void BM_AugmentedAdaptiveStep(benchmark::State& st) {
  moto::obs::Augmentation aug = inputs().aug;
  aug.adaptation = moto::io::load_augmentation(source("data/augmentation/imu_aug_adaptive.toml")).adaptation;
  if (!aug.adaptation.on()) {
    st.SkipWithError("data/augmentation/imu_aug_adaptive.toml has no [adaptation]");
    return;
  }
  run_time_varying(st, aug, st.range(0) != 0);
}
BENCHMARK(BM_AugmentedAdaptiveStep)->Arg(0)->Arg(1);

/// BM_AugmentedDesign/0: design_augmented on a finished base design at 80 km/h (augmentation,
/// detectability report, CARE, ZOH, DARE); requirement <= 20 ms. /1: with the base design.
void BM_AugmentedDesign(benchmark::State& st) {
  const double V = moto::units::kph_to_mps(80.0);
  const moto::obs::ObserverDesign base = base_design(V);
  for (auto _ : st) {
    const moto::obs::AugmentedDesign d =
        moto::obs::design_augmented(inputs().p, st.range(0) ? base_design(V) : base, inputs().aug);
    benchmark::DoNotOptimize(d.L.data());
  }
  st.SetLabel(st.range(0) ? "base + augmented design" : "augmented design on a finished base");
}
BENCHMARK(BM_AugmentedDesign)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace
