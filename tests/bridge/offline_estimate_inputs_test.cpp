// Tests of the real-log paths of offline estimation (bridge/core: sensor_log.cpp resampling and
// unmeasured inputs, offline_estimate.cpp held inputs and the gain-vehicle check,
// unmeasured_inputs.cpp the static-error figure). The CLI paths: tests/bridge/cli_estimate_test.sh.
#define BOOST_TEST_MODULE offline_estimate_inputs_test
#include <boost/test/unit_test.hpp>

#include <unistd.h>

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "check_close.hpp"
#include "moto/bridge/offline_estimate.hpp"
#include "moto/bridge/sensor_log.hpp"
#include "moto/bridge/unmeasured_inputs.hpp"
#include "moto/estimator/linear/discretize.hpp"
#include "moto/estimator/observer/observer.hpp"
#include "moto/estimator/units.hpp"
#include "moto/io/input_error.hpp"
#include "moto/io/sensor_loader.hpp"
#include "moto/io/vehicle_hash.hpp"
#include "test_paths.hpp"
#include "vehicles.hpp"

namespace fs = std::filesystem;
using namespace moto;
using namespace moto::bridge;
using moto::test::source_path;
using moto::test::Tol;

namespace {
const std::string kVehicle = source_path("data/vehicles/gsxr1000.toml");
const std::string kGain = source_path("data/logs/example_gain_80kph_imu.json");
const std::string kLog = source_path("data/logs/example_straight_80kph_imu.csv");

const obs::ObserverDesign& imu80() {
  static const obs::ObserverDesign d =
      obs::design_observer(test::gsxr1000(), ModelConfig{}, io::load_sensor_set(source_path("data/sensors/imu.toml")),
                           units::kph_to_mps(80.0));
  return d;
}

std::string temp_file(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("moto_offline_estimate_inputs_test_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return (d / name).string();
}

/// The shipped log with the column `cell` replaced by `value` in every row (value "" drops it).
std::string edited_log(const std::string& name, const std::string& cell, const std::string& value) {
  std::ifstream in(kLog);
  std::ostringstream out;
  std::string line;
  long col = -1;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    if (col < 0)
      for (std::size_t i = 0; i < cells.size(); ++i)
        if (cells[i] == cell) col = static_cast<long>(i);
    BOOST_REQUIRE(col >= 0);
    if (value.empty()) cells.erase(cells.begin() + col);
    else if (out.tellp() > 0) cells[static_cast<std::size_t>(col)] = value;
    for (std::size_t i = 0; i < cells.size(); ++i) out << (i ? "," : "") << cells[i];
    out << "\n";
  }
  const std::string path = temp_file(name);
  std::ofstream(path) << out.str();
  return path;
}
}  // namespace

// A log without tau_D, declared unmeasured, is the log whose tau_D column holds the gain's u*
// (sensor_log.hpp, offline_estimate.hpp): the two estimates are the same doubles.
BOOST_AUTO_TEST_CASE(unmeasured_input_is_held_at_u_star) {
  const GainFile g = load_gain_file(kGain);
  std::ostringstream u;
  u.precision(17);
  u << g.design.u_star(iu::tau_D);
  const std::string dropped = edited_log("dropped.csv", "tau_D [N m]", "");
  const std::string held = edited_log("held.csv", "tau_D [N m]", u.str());
  EstimateFiles f{kVehicle, kGain, dropped, temp_file("a.csv")};
  f.log_options.unmeasured[iu::tau_D] = true;
  const EstimateRun a = run_estimate_files(f);
  const EstimateRun b = run_estimate_files({kVehicle, kGain, held, temp_file("b.csv")});
  BOOST_CHECK(!a.log.input_measured[iu::tau_D] && !a.log.input_column_ignored[iu::tau_D]);
  BOOST_REQUIRE_EQUAL(a.series.X_hat.size(), b.series.X_hat.size());
  for (std::size_t k = 0; k < a.series.X_hat.size(); ++k) BOOST_REQUIRE(a.series.X_hat[k] == b.series.X_hat[k]);
}

// Resampling (sensor_log.hpp): linear interpolation reproduces a signal linear in t at every grid
// point (to the rounding of a + b t, a few ulp: 1e-12 relative), inputs are zero-order held (the
// value of the last logged sample at or before t_j), and a gap over kMaxResampleGap periods is refused.
BOOST_AUTO_TEST_CASE(resampling_interpolates_measurements_and_holds_inputs) {
  SensorLog raw;
  const double period = 0.01, jitter[] = {0.0, 0.3, -0.2, 0.4, 0.0, -0.4, 0.2, 0.1, -0.3, 0.0};  // of a period
  for (int k = 0; k < 10; ++k) {
    raw.t.push_back(period * (k + jitter[k]));
    Eigen::VectorXd y(2);
    y << 1.0 + 2.0 * raw.t.back(), -3.0 * raw.t.back();
    raw.y.push_back(y);
    raw.u.push_back(Input::Constant(static_cast<double>(k)));
  }
  raw.raw_dt = period;
  const SensorLog r = resample_sensor_log(raw, 250.0, "raw.csv");
  BOOST_CHECK_EQUAL(r.t.size(), static_cast<std::size_t>(std::floor(raw.t.back() * 250.0 * (1 + 1e-12))) + 1);
  for (std::size_t j = 0; j < r.t.size(); ++j) {
    MOTO_CHECK_CLOSE(r.t[j], j / 250.0, Tol{1e-15, 0.0}, "grid");
    MOTO_CHECK_CLOSE(r.y[j](0), 1.0 + 2.0 * r.t[j], Tol{1e-12, 1e-15}, "linear y0");
    MOTO_CHECK_CLOSE(r.y[j](1), -3.0 * r.t[j], Tol{1e-12, 1e-15}, "linear y1");
    std::size_t k = 0;
    while (k + 1 < raw.t.size() && raw.t[k + 1] <= r.t[j]) ++k;
    BOOST_CHECK_EQUAL(r.u[j](0), static_cast<double>(k));
  }
  SensorLog gap = raw;
  gap.t[5] += 3.5 * period;  // periods 4.2 and ... : beyond 3 median periods
  for (std::size_t k = 6; k < gap.t.size(); ++k) gap.t[k] += 3.5 * period;
  BOOST_CHECK_THROW(resample_sensor_log(gap, 100.0, "gap.csv"), InputError);
}

// The static-error figure (unmeasured_inputs.hpp) is the observer's offset:
//  (a) algebra: e_ss solves (A - G C)_rr e = (B_i - G D_i)_r on the detectable states r, to the
//      backward error of the LU solve (1e-10 of |F||e| + |b|, entry-wise: the matrix mixes 0.1 rad
//      and 100 N scales, so the bound is taken row by row);
//  (b) behaviour: the plant (the linear model) in the steady state of a constant offset w on tau,
//      x_ss = -A_r^-1 B_r w (heading psi ramps but enters neither dynamics nor outputs), has
//      constant outputs, so the held-sample LinearObserver fed u* integrates the continuous error
//      equation; from X* (e_0 = -x_ss) it must reach e_ss w after T with exp(p T) = 1e-9, p the
//      slowest observer pole. Bound 1 % of e_ss w: X_hat - X* - x_ss cancels |x_ss| ~ 3e3 N to a
//      few N, so the matrix exponential's rounding (~1e-10 of |x_ss| per step, ~1e3 steps) shows at
//      ~1e-4 of e_ss; 1 % is the report's 3 digits with that margin.
BOOST_AUTO_TEST_CASE(static_error_figure_is_the_observer_offset) {
  const obs::ObserverDesign& d = imu80();
  std::array<bool, iu::n> flags{};
  flags[iu::tau] = true;
  const InputConsequence c = analyze_unmeasured_inputs(test::gsxr1000(), d, flags).at(0);
  BOOST_CHECK(std::find(c.degraded.begin(), c.degraded.end(), ix::F_fy) != c.degraded.end());
  const double w = 2.0, dt = 0.005;  // [N m], [s]
  std::vector<int> r;
  for (int i = 0; i < ix::n; ++i)
    if (std::find(d.undetectable_states.begin(), d.undetectable_states.end(), i) == d.undetectable_states.end()) r.push_back(i);
  const auto nr = static_cast<Eigen::Index>(r.size());
  Eigen::MatrixXd Ar(nr, nr);
  Eigen::VectorXd br(nr);
  for (Eigen::Index a = 0; a < nr; ++a) {
    br(a) = d.B(r[a], iu::tau) * w;
    for (Eigen::Index k = 0; k < nr; ++k) Ar(a, k) = d.A(r[a], r[k]);
  }
  const Eigen::VectorXd xr = -Ar.partialPivLu().solve(br);
  State x = State::Zero();
  for (Eigen::Index a = 0; a < nr; ++a) x(r[a]) = xr(a);
  Input du = Input::Zero();
  du(iu::tau) = w;
  const Eigen::VectorXd y = d.y_star + d.C * x + d.D * du;  // constant: the plant is at rest
  const State x_dot = d.A * x + d.B * du;
  for (int i : r) BOOST_REQUIRE_SMALL(x_dot(i), 1e-9);  // steady on r (the psi row is psi_dot: heading ramps)
  const Eigen::MatrixXd F = d.A - d.G * d.C;
  const State bvec = d.B.col(iu::tau) - d.G * d.D.col(iu::tau);
  for (int i : r) {
    double res = -bvec(i), size = std::abs(bvec(i));
    for (int k : r) {
      res += F(i, k) * c.static_error(k);
      size += std::abs(F(i, k) * c.static_error(k));
    }
    BOOST_CHECK_SMALL(res, 1e-10 * size);
  }
  obs::LinearObserver o(d);
  o.reset(d.X_star);
  State e = State::Zero();
  const double T = std::log(1e-9) / d.slowest_pole();  // [s], slowest_pole < 0
  const long steps = static_cast<long>(std::ceil(T / dt));
  for (long k = 0; k <= steps; ++k) e = o.update({static_cast<double>(k) * dt, d.u_star, y}) - d.X_star - x;
  for (int i : c.degraded) MOTO_CHECK_CLOSE(e(i), c.static_error(i) * w, Tol{0.01, 0.0}, kStateNames[static_cast<std::size_t>(i)]);
}

// The vehicle check (offline_estimate.hpp): content mismatch refused naming both files, name-only
// mismatch warned, no hash: checked by name and warned.
BOOST_AUTO_TEST_CASE(gain_vehicle_check_by_content_hash) {
  GainFile g;
  g.path = "gain.json";
  g.design.vehicle_name = test::gsxr1000().name;
  g.vehicle_hash = io::vehicle_hash(test::gsxr1000());
  BOOST_CHECK_EQUAL(check_gain_vehicle(g, "v.toml", test::gsxr1000()), "");
  VehicleParams heavy = test::gsxr1000();
  heavy.rear_body.mass = 400.0;
  try {
    check_gain_vehicle(g, "heavy.toml", heavy);
    BOOST_ERROR("a 400 kg rear body under the same name was accepted");
  } catch (const InputError& e) {
    const std::string m = e.what();
    BOOST_CHECK(m.rfind("gain.json: vehicle_hash: ", 0) == 0);
    BOOST_CHECK(m.find("heavy.toml has " + io::vehicle_hash(heavy)) != std::string::npos);
  }
  VehicleParams renamed = test::gsxr1000();
  renamed.name = "renamed";
  BOOST_CHECK(check_gain_vehicle(g, "r.toml", renamed).find("the parameters are the same") != std::string::npos);
  g.vehicle_hash.clear();
  BOOST_CHECK(check_gain_vehicle(g, "v.toml", heavy).find("checked by name only") != std::string::npos);
  BOOST_CHECK_THROW(check_gain_vehicle(g, "r.toml", renamed), InputError);
}
