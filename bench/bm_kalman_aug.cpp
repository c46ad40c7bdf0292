// One sample (prediction over 5 ms + update) of the EKF and the square-root UKF with augmentation
// states (kalman_augmented_model.hpp), Jourdain model, IMU set (data/sensors/imu.toml), 80 km/h,
// as BM_EkfStep / BM_UkfStep of bm_observer.cpp (compare as ratios in one run):
//   BM_EkfAugStep / BM_UkfAugStep: the three IMU biases of data/augmentation/kalman_imu_bias.toml,
//     17 states, decoupled sampling (one Jacobian evaluation per step, as the 14-state model);
//   BM_EkfAugDenseStep: imu_aug.toml (two resistances and three biases, 19 states), the dense
//     sampling path (zoh and Van Loan on 19 x 19).
// docs/benchmarks.md, section "Kalman filters with augmentation states".
#include <benchmark/benchmark.h>

#include <memory>
#include <string>

#include "moto/estimator/observer/ekf.hpp"
#include "moto/estimator/observer/kalman_augmented_model.hpp"
#include "moto/estimator/observer/observability_report.hpp"
#include "moto/estimator/observer/ukf.hpp"
#include "moto/io/augmentation_loader.hpp"
#include "moto/io/sensor_loader.hpp"
#include "moto/io/vehicle_loader.hpp"
#include "moto/io/weights_loader.hpp"

namespace {

std::string source(const char* rel) { return std::string(MOTO_SOURCE_DIR) + "/" + rel; }
const moto::VehicleParams& vehicle() {
  static const moto::VehicleParams p = moto::io::load_vehicle(source("data/vehicles/gsxr1000.toml"));
  return p;
}

/// The suite's setup of ekf+aug: kalman.toml, prior diag(N^2) with the augmentation's bounds.
template <class Filter>
void run_augmented(benchmark::State& st, const char* augmentation) {
  const moto::SensorSet imu = moto::io::load_sensor_set(source("data/sensors/imu.toml"));
  const moto::obs::Augmentation aug = moto::io::load_augmentation(source(augmentation));
  const auto model = std::make_shared<const moto::obs::AugmentedJourdainKalmanModel>(
      vehicle(), moto::ModelConfig{}, imu, moto::io::load_weights(source("data/weights/kalman.toml")), aug);
  const moto::Equilibrium eq = moto::straight_running_equilibrium(vehicle(), moto::ModelConfig{}, 80.0 / 3.6);
  Eigen::VectorXd x0 = Eigen::VectorXd::Zero(model->states());
  x0.head<moto::ix::n>() = eq.X;
  const Eigen::MatrixXd P0 = moto::obs::augmented_prior_scale(vehicle(), aug).cwiseAbs2().asDiagonal();
  Filter f(model, x0, P0);
  const Eigen::VectorXd u = eq.u;
  Eigen::VectorXd y = model->measure(x0, u);
  for (auto _ : st) {
    y(0) += 1e-9;  // a changing measurement
    benchmark::DoNotOptimize(y.data());
    const Eigen::VectorXd& x = f.step(u, y);
    benchmark::DoNotOptimize(x.data());
  }
  st.SetLabel(std::to_string(model->states()) + " states" + (model->coupled() ? ", dense sampling" : ""));
}

void BM_EkfAugStep(benchmark::State& st) {
  run_augmented<moto::obs::ExtendedKalmanFilter>(st, "data/augmentation/kalman_imu_bias.toml");
}
BENCHMARK(BM_EkfAugStep)->Unit(benchmark::kMicrosecond);
void BM_UkfAugStep(benchmark::State& st) {
  run_augmented<moto::obs::UnscentedKalmanFilter>(st, "data/augmentation/kalman_imu_bias.toml");
}
BENCHMARK(BM_UkfAugStep)->Unit(benchmark::kMicrosecond);
void BM_EkfAugDenseStep(benchmark::State& st) {
  run_augmented<moto::obs::ExtendedKalmanFilter>(st, "data/augmentation/imu_aug.toml");
}
BENCHMARK(BM_EkfAugDenseStep)->Unit(benchmark::kMicrosecond);

}  // namespace
