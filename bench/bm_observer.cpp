// Cost of the observer (docs/model.md sec. 12): one discrete observer step (14 states, paper sensors,
// fixed-size Eigen) through the Observer interface and through the fixed-size entry point; the
// design of one gain (equilibrium + exact linearization + CARE); the full design chain (plus the
// observability report and ZOH + DARE); one extended-observer step (nonlinear model, RK4).
#include <benchmark/benchmark.h>

#include <string>
#include <utility>

#include "moto/estimator/linear/care.hpp"
#include "moto/estimator/linear/observability.hpp"
#include "moto/estimator/observer/observer.hpp"
#include "moto/io/sensor_loader.hpp"
#include "moto/io/vehicle_loader.hpp"

namespace {

const moto::VehicleParams& vehicle() {
  static const moto::VehicleParams p = moto::io::load_vehicle(std::string(MOTO_SOURCE_DIR) + "/data/vehicles/gsxr1000.toml");
  return p;
}
const moto::SensorSet& paper_set() {
  static const moto::SensorSet s = moto::io::load_sensor_set(std::string(MOTO_SOURCE_DIR) + "/data/sensors/paper.toml");
  return s;
}
const moto::obs::ObserverDesign& design80() {
  static const moto::obs::ObserverDesign d = moto::obs::design_observer(vehicle(), moto::ModelConfig{}, paper_set(), 80.0 / 3.6);
  return d;
}

/// BM_ObserverStep: discrete current-estimate step through the virtual interface (the runtime
/// path of a caller holding std::unique_ptr<Observer>); requirement <= 1 us, goal <= 100 ns.
void BM_ObserverStep(benchmark::State& st) {
  const auto& d = design80();
  auto o = moto::obs::make_discrete_observer(d);  // DiscreteObserver<4>
  moto::obs::SensorSample s{0.0, d.u_star, d.y_star};
  const double dt = d.discrete->dt;
  for (auto _ : st) {
    s.y(0) += 1e-9;  // a changing measurement
    s.t += dt;
    benchmark::DoNotOptimize(s.y.data());
    const moto::State& X = o->update(s);
    benchmark::DoNotOptimize(X.data());
  }
}
BENCHMARK(BM_ObserverStep);

/// The same step without the virtual call and size checks (DiscreteObserver<4>::step_fixed).
void BM_ObserverStepFixed(benchmark::State& st) {
  const auto& d = design80();
  moto::obs::DiscreteObserver<4> o(d);
  Eigen::Vector4d y = d.y_star;
  const moto::Input u = d.u_star;
  for (auto _ : st) {
    y(0) += 1e-9;
    benchmark::DoNotOptimize(y.data());
    const moto::State& X = o.step_fixed(u, u, y);
    benchmark::DoNotOptimize(X.data());
  }
}
BENCHMARK(BM_ObserverStepFixed);

/// BM_DesignGain: equilibrium (Newton) + exact linearization of h and of the outputs (AD) +
/// removal of psi + CARE at 80 km/h, paper sensors; requirement <= 50 ms.
void BM_DesignGain(benchmark::State& st) {
  const moto::ModelConfig cfg;
  const moto::SensorSet& set = paper_set();
  Eigen::MatrixXd R = Eigen::MatrixXd::Zero(set.size(), set.size());
  for (int i = 0; i < set.size(); ++i) R(i, i) = set.channels[i].noise_density * set.channels[i].noise_density;
  for (auto _ : st) {
    const moto::Equilibrium eq = moto::straight_running_equilibrium(vehicle(), cfg, 80.0 / 3.6);
    const moto::Linearization lin = moto::linearize(vehicle(), cfg, eq.X, eq.u);
    const moto::OutputLinearization out = moto::linearize_outputs(vehicle(), cfg, set, eq.X, eq.u);
    const moto::linear::ReducedSystem red = moto::linear::remove_decoupled_states(lin.A, lin.B, out.C, out.D);
    const Eigen::MatrixXd Q = Eigen::MatrixXd::Identity(red.A.rows(), red.A.rows());
    const moto::linear::RiccatiResult r = moto::linear::solve_care(red.A, red.C, Q, R);
    benchmark::DoNotOptimize(r.G.data());
  }
  st.SetLabel("equilibrium + A, B, C, D + CARE");
}
BENCHMARK(BM_DesignGain)->Unit(benchmark::kMillisecond);

/// The whole chain of design_observer(): also the observability report (PBH, Gramian) and the
/// sampled design (ZOH, Van Loan, DARE) at 200 Hz.
void BM_DesignObserverFull(benchmark::State& st) {
  for (auto _ : st) {
    const moto::obs::ObserverDesign d = moto::obs::design_observer(vehicle(), moto::ModelConfig{}, paper_set(), 80.0 / 3.6);
    benchmark::DoNotOptimize(d.G.data());
  }
}
BENCHMARK(BM_DesignObserverFull)->Unit(benchmark::kMillisecond);

/// One 5 ms step of the extended observer (nonlinear h and output map, RK4 substeps).
void BM_ExtendedObserverStep(benchmark::State& st) {
  const auto& d = design80();
  moto::obs::ExtendedObserver o(vehicle(), moto::ModelConfig{}, d);
  o.reset(moto::obs::paper_initial_estimate(vehicle(), d.speed));
  moto::obs::SensorSample s{0.0, d.u_star, d.y_star};
  for (auto _ : st) {
    s.t += 0.005;
    const moto::State& X = o.update(s);
    benchmark::DoNotOptimize(X.data());
  }
  st.SetLabel(std::to_string(static_cast<int>(std::ceil(0.005 / o.max_substep()))) + " RK4 substeps");
}
BENCHMARK(BM_ExtendedObserverStep)->Unit(benchmark::kMicrosecond);

}  // namespace

// ---------------------------------------------------------------- Kalman filters
// One sample (prediction over 5 ms + update) of the EKF and the square-root UKF on the Jourdain
// model, 14 states, IMU set (data/sensors/imu.toml), 80 km/h, consistency-run weights
// q = (0.1 N)^2 (the cost does not depend on the weights). Requirement EKF <= 40 us, UKF <= 150 us
// (goals 10 / 50 us). The filters' f is the exact ZOH step of the linearization (one Jacobian
// evaluation and one h per step, per sigma point one h; kalman_model.hpp); BM_KalmanJacobians is
// the Jacobian work, BM_KalmanPieces the discretisation and, for comparison, the RK4 reference flow.
#include "moto/estimator/linear/discretize.hpp"
#include "moto/estimator/observer/ekf.hpp"
#include "moto/estimator/observer/kalman_heave_model.hpp"
#include "moto/estimator/observer/observability_report.hpp"
#include "moto/estimator/observer/ukf.hpp"
#include "moto/io/weights_loader.hpp"

namespace {

const moto::SensorSet& imu_set() {
  static const moto::SensorSet s = moto::io::load_sensor_set(std::string(MOTO_SOURCE_DIR) + "/data/sensors/imu.toml");
  return s;
}
const moto::Equilibrium& eq80() {
  static const moto::Equilibrium e = moto::straight_running_equilibrium(vehicle(), moto::ModelConfig{}, 80.0 / 3.6);
  return e;
}
/// load_transfer: ModelConfig::load_transfer (docs/observer.md sec. 12.1, as the danger filters run);
/// round: toroidal tyres of r_c 0.06 / 0.09 m (docs/model.md sec. 8.1, as the danger filters run).
std::shared_ptr<const moto::obs::JourdainKalmanModel> jourdain_model(bool load_transfer = false, bool round = false) {
  moto::obs::DesignWeights w;
  w.q = (0.1 * moto::obs::nominal_state_scale(vehicle())).cwiseAbs2();
  if (round) {
    w.crown_radius_front = 0.06;
    w.crown_radius_rear = 0.09;
  }
  moto::ModelConfig cfg;
  cfg.load_transfer = load_transfer;
  return std::make_shared<const moto::obs::JourdainKalmanModel>(vehicle(), cfg, imu_set(), w);
}
Eigen::MatrixXd prior() { return (0.1 * moto::obs::nominal_state_scale(vehicle())).cwiseAbs2().asDiagonal(); }

/// One filter step per iteration, started at X0 = eq80().X with covariance P0 (14 x 14) [state
/// units^2]; y = h_y(X0, u) (model->measure), y(0) moved by 1e-9 per step. eq80 is the thin-disc,
/// no-load-transfer equilibrium at 80 km/h: the start state of every model here, also of the
/// load-transfer, round-tyre and danger models, for which it is not an equilibrium (the label says so).
template <class Filter>
void run_filter(benchmark::State& st, std::shared_ptr<const moto::obs::KalmanModel> model, const Eigen::MatrixXd& P0,
                const std::string& what) {
  Eigen::VectorXd x0 = Eigen::VectorXd::Zero(model->states());  // eq80's X, then any extra states (heave) at 0
  x0.head<moto::ix::n>() = eq80().X;
  Filter f(model, x0, P0);
  const Eigen::VectorXd u = eq80().u;
  Eigen::VectorXd y = model->measure(x0, u);
  for (auto _ : st) {
    y(0) += 1e-9;  // a changing measurement
    benchmark::DoNotOptimize(y.data());
    const Eigen::VectorXd& x = f.step(u, y);
    benchmark::DoNotOptimize(x.data());
  }
  st.SetLabel(what + "; start: 80 km/h equilibrium of thin discs without load transfer");
}
template <class Filter>
void run_filter(benchmark::State& st, std::shared_ptr<const moto::obs::KalmanModel> model) {
  run_filter<Filter>(st, std::move(model), prior(), "exact ZOH of the linearization");
}

void BM_EkfStep(benchmark::State& st) { run_filter<moto::obs::ExtendedKalmanFilter>(st, jourdain_model()); }
BENCHMARK(BM_EkfStep)->Unit(benchmark::kMicrosecond);
void BM_UkfStep(benchmark::State& st) { run_filter<moto::obs::UnscentedKalmanFilter>(st, jourdain_model()); }
BENCHMARK(BM_UkfStep)->Unit(benchmark::kMicrosecond);
void BM_EkfStepLoadTransfer(benchmark::State& st) { run_filter<moto::obs::ExtendedKalmanFilter>(st, jourdain_model(true)); }
BENCHMARK(BM_EkfStepLoadTransfer)->Unit(benchmark::kMicrosecond);
void BM_UkfStepLoadTransfer(benchmark::State& st) { run_filter<moto::obs::UnscentedKalmanFilter>(st, jourdain_model(true)); }
BENCHMARK(BM_UkfStepLoadTransfer)->Unit(benchmark::kMicrosecond);
void BM_EkfStepRound(benchmark::State& st) { run_filter<moto::obs::ExtendedKalmanFilter>(st, jourdain_model(true, true)); }
BENCHMARK(BM_EkfStepRound)->Unit(benchmark::kMicrosecond);
void BM_UkfStepRound(benchmark::State& st) { run_filter<moto::obs::UnscentedKalmanFilter>(st, jourdain_model(true, true)); }
BENCHMARK(BM_UkfStepRound)->Unit(benchmark::kMicrosecond);

/// The filters as `moto danger` runs them (data/danger/kalman.toml: its Q, R and [model] table, i.e.
/// load transfer, the quasi-static suspension pitch in the IMU model and round tyres; P0 = diag(N^2)
/// of the nominal excursions, as bridge/suite's design_imu), started at eq80 (run_filter).
std::shared_ptr<const moto::obs::JourdainKalmanModel> danger_model() {
  const moto::obs::DesignWeights w = moto::io::load_weights(std::string(MOTO_SOURCE_DIR) + "/data/danger/kalman.toml");
  moto::ModelConfig cfg;
  cfg.load_transfer = w.load_transfer;
  cfg.pitch_compliance = w.pitch_compliance;
  return std::make_shared<const moto::obs::JourdainKalmanModel>(vehicle(), cfg, imu_set(), w);
}
template <class Filter>
void run_danger_filter(benchmark::State& st) {
  const Eigen::MatrixXd P0 = moto::obs::nominal_state_scale(vehicle()).cwiseAbs2().asDiagonal();
  run_filter<Filter>(st, danger_model(), P0, "danger filters (data/danger/kalman.toml)");
}
void BM_EkfStepDanger(benchmark::State& st) { run_danger_filter<moto::obs::ExtendedKalmanFilter>(st); }
BENCHMARK(BM_EkfStepDanger)->Unit(benchmark::kMicrosecond);
void BM_UkfStepDanger(benchmark::State& st) { run_danger_filter<moto::obs::UnscentedKalmanFilter>(st); }
BENCHMARK(BM_UkfStepDanger)->Unit(benchmark::kMicrosecond);

/// The danger filters with the suspension heave mode (HeaveKalmanModel, 16 states; the constants of
/// docs/observer.md sec. 12.4), prior P0 and heave_prior_scale; paired with BM_*StepDanger above.
template <class Filter>
void run_danger_heave_filter(benchmark::State& st) {
  moto::obs::DesignWeights w = moto::io::load_weights(std::string(MOTO_SOURCE_DIR) + "/data/danger/kalman.toml");
  w.heave = {true, 12.48, 0.494, 0.0630, 1.25e-5, 1.47e-3};  // docs/observer.md sec. 12.4
  moto::ModelConfig cfg;
  cfg.load_transfer = w.load_transfer;
  cfg.pitch_compliance = w.pitch_compliance;
  const auto m = std::make_shared<const moto::obs::HeaveKalmanModel>(vehicle(), cfg, imu_set(), w);
  Eigen::VectorXd sd(moto::obs::HeaveKalmanModel::kStates);
  sd << moto::obs::nominal_state_scale(vehicle()), moto::obs::heave_prior_scale(w.heave);
  run_filter<Filter>(st, m, Eigen::MatrixXd(sd.cwiseAbs2().asDiagonal()), "danger filters with the heave mode");
}
void BM_EkfStepDangerHeave(benchmark::State& st) { run_danger_heave_filter<moto::obs::ExtendedKalmanFilter>(st); }
BENCHMARK(BM_EkfStepDangerHeave)->Unit(benchmark::kMicrosecond);
void BM_UkfStepDangerHeave(benchmark::State& st) { run_danger_heave_filter<moto::obs::UnscentedKalmanFilter>(st); }
BENCHMARK(BM_UkfStepDangerHeave)->Unit(benchmark::kMicrosecond);

/// The Jacobians of one EKF step through detail::jacobians: arg 0 = A, B (prediction), arg 1 =
/// C, D of the IMU set (update).
void BM_KalmanJacobians(benchmark::State& st) {
  const auto m = jourdain_model();
  const bool outputs = st.range(0) == 1;
  for (auto _ : st) {
    const auto J = moto::obs::detail::jacobians(vehicle(), moto::ModelConfig{}, !outputs, outputs ? &m->sensors() : nullptr,
                                                eq80().X, eq80().u);
    benchmark::DoNotOptimize(J.lin.A.data());
    benchmark::DoNotOptimize(J.out.C.data());
  }
  st.SetLabel(outputs ? "C, D (linearize_outputs)" : "A, B (linearize)");
}
BENCHMARK(BM_KalmanJacobians)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

/// The other pieces: the RK4 reference flow over 5 ms (arg 0, 9 substeps: the filters' f before
/// the exact-ZOH step), linear::van_loan's dynamic 28 x 28 block exponential (arg 1, the former Phi,
/// Qd) and JourdainKalmanModel::transition (arg 2: one Jacobian pass and the fixed-size series).
void BM_KalmanPieces(benchmark::State& st) {
  const auto m = jourdain_model();
  const Eigen::VectorXd x = eq80().X, u = eq80().u;
  const Eigen::MatrixXd A = moto::linearize(vehicle(), moto::ModelConfig{}, eq80().X, eq80().u).A;
  for (auto _ : st) {
    if (st.range(0) == 0) {
      const Eigen::VectorXd x1 = m->flow(x, u);
      benchmark::DoNotOptimize(x1.data());
    } else if (st.range(0) == 1) {
      const moto::linear::VanLoanResult vl = moto::linear::van_loan(A, m->Q(), m->dt());
      benchmark::DoNotOptimize(vl.W.data());
    } else {
      const moto::obs::KalmanTransition tr = m->transition(x, u);
      benchmark::DoNotOptimize(tr.Qd.data());
    }
  }
  const char* labels[] = {"RK4 flow over dt", "van_loan(A, Q, dt)", "transition: A + fixed-size series"};
  st.SetLabel(labels[st.range(0)]);
}
BENCHMARK(BM_KalmanPieces)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond);

}  // namespace
