// Tests of bridge/core/src/estimation_run.cpp and channel_sets.cpp: a short paper scenario end to
// end (Jourdain plant + synthesized sensors + observer) with the convergence of the estimate
// asserted against the linear error theory, the IMU setting's noise path, and the record helpers.
#define BOOST_TEST_MODULE estimation_run_test
#include <boost/test/unit_test.hpp>

#include <Eigen/Eigenvalues>
#include <cmath>

#include "check_close.hpp"
#include "moto/bridge/estimation_run.hpp"
#include "moto/estimator/observer/design.hpp"
#include "moto/estimator/observer/observer.hpp"
#include "moto/estimator/observer/schedule.hpp"
#include "moto/estimator/units.hpp"
#include "moto/io/sensor_loader.hpp"
#include "moto/runs/jourdain_plant.hpp"
#include "test_paths.hpp"

using namespace moto;
using namespace moto::bridge;
using moto::test::Tol;

namespace {

SensorSet paper_set() { return io::load_sensor_set(test::source_path("data/sensors/paper.toml")); }
SensorSet imu_set() { return io::load_sensor_set(test::source_path("data/sensors/imu.toml")); }

/// The 80 km/h straight run of the suite, shortened to 8 s (the observer decays as e^{-0.6 t}).
rider::Scenario straight80() {
  rider::Scenario s = rider::load_scenario(test::source_path("scenarios/paper/straight_80kph.toml"));
  s.duration = 8.0;
  return s;
}

const runs::RunRecord& record() {
  static const SensorSet merged = merged_sensor_set(paper_set(), imu_set());
  static const runs::RunRecord r = [] {
    runs::RunOptions o;
    o.sensors = &merged;
    return runs::JourdainPlant().run(straight80(), o);
  }();
  return r;
}

/// The clean measurements of the record (all channels of the merged set).
const std::vector<Eigen::VectorXd>& y_all() {
  static const std::vector<Eigen::VectorXd> y = runs::measurements(record());
  return y;
}

double scaled_norm(const State& e, const State& scale, bool skip_psi = true) {
  double s = 0.0;
  for (int i = 0; i < ix::n; ++i)
    if (!(skip_psi && i == ix::psi)) s += (e(i) / scale(i)) * (e(i) / scale(i));
  return std::sqrt(s);
}

}  // namespace

BOOST_AUTO_TEST_CASE(record_measures_the_merged_set_at_every_row) {
  const runs::RunRecord& r = record();
  BOOST_CHECK(r.status.status == SimStatus::completed);
  BOOST_REQUIRE_EQUAL(r.samples.size(), 1601u);  // 8 s at 200 Hz, both ends
  BOOST_REQUIRE_EQUAL(y_all().size(), r.samples.size());
  BOOST_REQUIRE_EQUAL(r.sensors.size(), paper_set().size() + imu_set().size());
  // The merged set's slices are each set's own measurement (paper channels ignore the mount).
  const rider::Scenario s = straight80();
  for (std::size_t k : {std::size_t(0), std::size_t(800), r.samples.size() - 1}) {
    const Eigen::VectorXd yp = measure(s.vehicle, ModelConfig{}, paper_set(), r.samples[k].X(), r.samples[k].u);
    const Eigen::VectorXd yi = measure(s.vehicle, ModelConfig{}, imu_set(), r.samples[k].X(), r.samples[k].u);
    const Eigen::VectorXd sp = channel_slice(y_all(), 0, 4)[k], si = channel_slice(y_all(), 4, 8)[k];
    MOTO_CHECK_CLOSE_MAT(sp, yp, (Tol{0.0, 0.0}), "paper slice");
    MOTO_CHECK_CLOSE_MAT(si, yi, (Tol{0.0, 0.0}), "imu slice");
  }
  BOOST_CHECK_THROW(merged_sensor_set(paper_set(), paper_set()), std::invalid_argument);
  BOOST_CHECK_THROW(channel_slice(y_all(), 10, 5), std::invalid_argument);
}

namespace {
/// kappa(V) and the slowest decay rate of the scaled, reduced (psi removed) error matrix A - G C:
/// in z = W e (W = diag(1 / scale)), ||e^{F t} z|| <= kappa(V) e^{-lambda t} ||z||.
struct Decay {
  double kappa = 0.0, lambda = 0.0;
};
/// The error matrix F (14 x 14) scaled by W = diag(1 / scale) with psi removed (13 x 13), and the
/// condition number of its eigenvector matrix.
struct ScaledModes {
  Eigen::VectorXcd eigenvalues;
  double kappa = 0.0;
};
ScaledModes scaled_modes(const Eigen::MatrixXd& F14, const State& scale) {
  std::vector<int> keep;
  for (int i = 0; i < ix::n; ++i)
    if (i != ix::psi) keep.push_back(i);
  Eigen::MatrixXd F(13, 13);
  for (int i = 0; i < 13; ++i)
    for (int j = 0; j < 13; ++j) F(i, j) = F14(keep[i], keep[j]) * scale(keep[j]) / scale(keep[i]);
  Eigen::EigenSolver<Eigen::MatrixXd> es(F);
  const Eigen::JacobiSVD<Eigen::MatrixXcd> svd(es.eigenvectors());
  return {es.eigenvalues(), svd.singularValues()(0) / svd.singularValues()(12)};
}
Decay decay_of(const obs::ObserverDesign& d, const State& scale) {
  return {scaled_modes(d.A - d.G * d.C, scale).kappa, -d.slowest_pole()};
}
/// The same for the discrete current-estimate map M = (I - L C) Ad: ||M^k z|| <= kappa rho^k ||z||,
/// returned as lambda = -ln(rho) / dt so that rho^k = e^{-lambda t_k}.
Decay discrete_decay_of(const obs::ObserverDesign& d, const State& scale) {
  const Eigen::MatrixXd M = (Eigen::MatrixXd::Identity(ix::n, ix::n) - d.discrete->L * d.C) * d.discrete->Ad;
  const ScaledModes m = scaled_modes(M, scale);
  return {m.kappa, -std::log(m.eigenvalues.cwiseAbs().maxCoeff()) / d.discrete->dt};
}
}  // namespace

BOOST_AUTO_TEST_CASE(fixed_gain_estimate_converges_as_the_linear_error_theory_says) {
  // Plant (Jourdain, corrected) at its 80 km/h straight-running equilibrium, observer designed at
  // that equilibrium with the same model: the error obeys e' = (A - G C) e exactly (the linear
  // observer is exact at X*, and ZOH is exact for held u, y), so ||z(t)|| <= kappa e^{-lambda t}
  // ||z(0)|| (decay_of). kappa is computed, not assumed. The plant is at X* to its Newton
  // residual (<= 1e-10 relative, equilibrium.hpp): the 1e-9 floor.
  const rider::Scenario s = straight80();
  const runs::RunRecord& r = record();
  obs::DesignOptions opt;
  opt.rate_hz = 0.0;
  const obs::ObserverDesign d = obs::design_observer(s.nominal_vehicle, ModelConfig{}, paper_set(), s.speed, {}, opt);
  obs::LinearObserver ob(d);
  SensorNoise none(paper_set(), s.sample_rate, 1, /*enabled=*/false);
  const State scale = nominal_scales(s.nominal_vehicle, s.speed);
  const State X0 = obs::paper_initial_estimate(s.nominal_vehicle, s.speed);
  const EstimationResult e = run_estimation(r, channel_slice(y_all(), 0, 4), ob, none, X0, 2.0, scale);
  const Decay dec = decay_of(d, scale);
  BOOST_TEST_MESSAGE("kappa(V) = " << dec.kappa << ", lambda_min = " << dec.lambda << " 1/s");
  BOOST_REQUIRE_GT(dec.lambda, 0.3);  // docs/observer.md: ~0.6 1/s at 80 km/h

  const double z0 = scaled_norm(X0 - r.samples[0].X(), scale);
  BOOST_REQUIRE_GT(z0, 0.05);  // the paper's initial estimate is well off (tyre forces at zero)
  for (std::size_t k = 0; k < e.t.size(); k += 200) {
    const double zk = scaled_norm(e.X_hat[k] - r.samples[k].X(), scale);
    const double bound = dec.kappa * std::exp(-dec.lambda * e.t[k]) * z0 + 1e-9;
    BOOST_CHECK_MESSAGE(zk <= bound, "t = " << e.t[k] << " s: ||z|| = " << zk << " > bound " << bound);
  }
  const double z_end = scaled_norm(e.X_hat.back() - r.samples.back().X(), scale);
  BOOST_TEST_MESSAGE("||z(0)|| = " << z0 << ", ||z(8 s)|| = " << z_end);
  BOOST_CHECK_LT(z_end, 1e-2 * z0);  // it does converge, not just stay bounded
  // Longitudinal tyre forces: the paper's 5 N claim holds against the matched model.
  BOOST_CHECK_LT(std::abs(e.metrics[ix::F_fx].static_error), 5.0);
  BOOST_CHECK_LT(std::abs(e.metrics[ix::F_rx].static_error), 5.0);
  // Metrics are those of the series: static error = mean estimate - mean truth over the window.
  for (int i = 0; i < ix::n; ++i)
    MOTO_CHECK_CLOSE(e.metrics[i].static_error, e.static_estimate(i) - e.static_truth(i),
                     (Tol{1e-9, 1e-12 * scale(i)}), std::string("static error of ") + kStateNames[i]);
}

BOOST_AUTO_TEST_CASE(imu_bias_gives_the_static_error_of_the_linear_theory) {
  // IMU biases b (not estimated) with the noise switched off: the error converges to the DC
  // response e_ss = -(A - G C)^-1 G b of the detectable part (psi, open loop, integrates the
  // gyro bias and is left out). Over the window [6, 8] s the transient left is at most
  // kappa e^{-6 lambda} ||z(0) - z_ss|| (decay_of) in scaled units.
  const rider::Scenario s = straight80();
  const runs::RunRecord& r = record();
  SensorSet biased = imu_set();
  for (auto& c : biased.channels) c.noise_density = 0.0;
  obs::DesignOptions opt;
  opt.rate_hz = 0.0;
  const obs::ObserverDesign d = obs::design_observer(s.nominal_vehicle, ModelConfig{}, imu_set(), s.speed, {}, opt);
  obs::LinearObserver ob(d);
  SensorNoise bias_only(biased, s.sample_rate, 1);
  const State scale = nominal_scales(s.nominal_vehicle, s.speed);
  const State X0 = obs::paper_initial_estimate(s.nominal_vehicle, s.speed);
  const EstimationResult e = run_estimation(r, channel_slice(y_all(), 4, 8), ob, bias_only, X0, 2.0, scale);

  std::vector<int> keep;
  for (int i = 0; i < ix::n; ++i)
    if (i != ix::psi) keep.push_back(i);
  const Eigen::MatrixXd AGC = d.A - d.G * d.C;
  Eigen::MatrixXd F(13, 13), Gr(13, d.outputs());
  for (int i = 0; i < 13; ++i) {
    Gr.row(i) = d.G.row(keep[i]);
    for (int j = 0; j < 13; ++j) F(i, j) = AGC(keep[i], keep[j]);
  }
  const Eigen::VectorXd e_ss = -F.partialPivLu().solve(Gr * bias_only.bias());
  State z_ss = State::Zero();
  for (int i = 0; i < 13; ++i) z_ss(keep[i]) = e_ss(i);
  const Decay dec = decay_of(d, scale);
  const double transient = dec.kappa * std::exp(-dec.lambda * 6.0) * scaled_norm(X0 - r.samples[0].X() - z_ss, scale);
  BOOST_TEST_MESSAGE("imu bias: kappa " << dec.kappa << ", lambda " << dec.lambda << ", transient bound " << transient);
  int nonzero = 0;
  for (int i : keep) {
    MOTO_CHECK_CLOSE(e.metrics[i].static_error, z_ss(i), (Tol{0.0, transient * scale(i) + 1e-9 * scale(i)}),
                     std::string("bias-induced static error of ") + kStateNames[i]);
    nonzero += std::abs(z_ss(i)) > 10.0 * (transient + 1e-9) * scale(i);
  }
  BOOST_CHECK_GT(nonzero, 0);  // the bias does leave a visible static error: the check has teeth
}

BOOST_AUTO_TEST_CASE(imu_noise_is_applied_and_reproducible) {
  // The scheduled observer with IMU noise: the measurements fed differ from the clean ones by
  // noise + bias, and the same seed gives bit-identical estimates (determinism of the suite).
  const rider::Scenario s = straight80();
  const runs::RunRecord& r = record();
  obs::DesignOptions opt;
  opt.rate_hz = 0.0;
  std::vector<double> grid;
  for (double kph = 60.0; kph <= 100.0; kph += 10.0) grid.push_back(units::kph_to_mps(kph));
  const obs::GainSchedule sched = obs::design_schedule(s.nominal_vehicle, ModelConfig{}, imu_set(), grid, {}, opt);
  const State scale = nominal_scales(s.nominal_vehicle, s.speed);
  const State X0 = obs::paper_initial_estimate(s.nominal_vehicle, s.speed);
  auto run = [&](std::uint64_t seed) {
    obs::ScheduledObserver ob(s.nominal_vehicle, ModelConfig{}, sched);
    SensorNoise noise(imu_set(), s.sample_rate, seed);
    return run_estimation(r, channel_slice(y_all(), 4, 8), ob, noise, X0, 2.0, scale);
  };
  const EstimationResult a = run(11), b = run(11), c = run(12);
  BOOST_CHECK(a.X_hat.back() == b.X_hat.back());
  BOOST_CHECK(a.X_hat.back() != c.X_hat.back());
  const Eigen::VectorXd clean = channel_slice(y_all(), 4, 8)[100];
  BOOST_CHECK(a.y[100] != clean);
  for (std::size_t k = 0; k < a.X_hat.size(); ++k) BOOST_REQUIRE(a.X_hat[k].allFinite());
}

BOOST_AUTO_TEST_CASE(refuses_mismatched_inputs) {
  const runs::RunRecord& r = record();
  const rider::Scenario s = straight80();
  obs::DesignOptions opt;
  opt.rate_hz = 0.0;
  obs::LinearObserver ob(obs::design_observer(s.nominal_vehicle, ModelConfig{}, paper_set(), s.speed, {}, opt));
  SensorNoise none(paper_set(), 200.0, 1, false);
  const State scale = State::Ones();
  std::vector<Eigen::VectorXd> short_y(r.samples.size() - 1, Eigen::VectorXd::Zero(4));
  BOOST_CHECK_THROW(run_estimation(r, short_y, ob, none, State::Zero(), 1.0, scale), std::invalid_argument);
  runs::RunRecord one = r;
  one.samples.resize(1);
  BOOST_CHECK_THROW(run_estimation(one, {Eigen::VectorXd::Zero(4)}, ob, none, State::Zero(), 1.0, scale),
                    std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(discrete_and_continuous_observers_on_one_sample_stream_both_match_the_truth) {
  // One design (paper set, 80 km/h) with its continuous gain G and its 200 Hz discrete gain L; ONE
  // sample stream (the record's samples: t_k, u_k, y_k read at t_k with u_k) through the same loop
  // and interface. The plant sits at X* (Newton residual <= 1e-10 relative), so both error
  // dynamics are exactly linear: continuous e(t) = e^{(A - G C) t} e(0) (ZOH exact for held y = y*),
  // discrete e_{k|k} = ((I - L C) Ad)^k e_{0|0}. Design bounds: ||z(t)|| <= kappa e^{-lambda t}
  // ||z(0)|| + floor with kappa the condition number of the scaled modal matrix of each map and
  // lambda its slowest rate (decay_of, discrete_decay_of); floor: the residual 1e-9 (continuous,
  // as above) and 1e-9 kappa / (1 - rho) for the discrete map (the residual summed geometrically).
  const rider::Scenario s = straight80();
  const runs::RunRecord& r = record();
  const obs::ObserverDesign d = obs::design_observer(s.nominal_vehicle, ModelConfig{}, paper_set(), s.speed);
  BOOST_REQUIRE(d.discrete);
  obs::LinearObserver cont(d);
  const std::unique_ptr<obs::Observer> disc = obs::make_discrete_observer(d);
  BOOST_CHECK(cont.sample_use() == obs::SampleUse::held);
  BOOST_CHECK(disc->sample_use() == obs::SampleUse::current);
  const State scale = nominal_scales(s.nominal_vehicle, s.speed);
  const State X0 = obs::paper_initial_estimate(s.nominal_vehicle, s.speed);
  for (obs::Observer* ob : {static_cast<obs::Observer*>(&cont), disc.get()}) {
    SensorNoise none(paper_set(), s.sample_rate, 1, /*enabled=*/false);
    const EstimationResult e = run_estimation(r, channel_slice(y_all(), 0, 4), *ob, none, X0, 2.0, scale);
    const bool discrete = ob->sample_use() == obs::SampleUse::current;
    const Decay dec = discrete ? discrete_decay_of(d, scale) : decay_of(d, scale);
    const double rho = std::exp(-dec.lambda * d.discrete->dt);
    const double floor = discrete ? 1e-9 * dec.kappa / (1.0 - rho) : 1e-9;
    // X_hat_0: the prior (continuous) or the prior updated with y_0 (discrete): the bound runs from it.
    const double z0 = scaled_norm(e.X_hat[0] - r.samples[0].X(), scale);
    BOOST_TEST_MESSAGE(to_string(ob->sample_use()) << ": kappa " << dec.kappa << ", lambda " << dec.lambda
                                                   << " 1/s, ||z_0|| " << z0);
    BOOST_REQUIRE_GT(dec.lambda, 0.3);  // ~0.6 1/s at 80 km/h for both maps
    for (std::size_t k = 0; k < e.t.size(); k += 100) {
      const double zk = scaled_norm(e.X_hat[k] - r.samples[k].X(), scale);
      const double bound = dec.kappa * std::exp(-dec.lambda * e.t[k]) * z0 + floor;
      BOOST_CHECK_MESSAGE(zk <= bound, to_string(ob->sample_use()) << " t = " << e.t[k] << " s: ||z|| = " << zk
                                                                   << " > bound " << bound);
    }
    // And they do converge (8 s = 4.8 time constants: e^{-4.8} = 8e-3 of the start).
    BOOST_CHECK_LT(scaled_norm(e.X_hat.back() - r.samples.back().X(), scale), 2e-2 * z0);
  }
}
