// Tests of bridge/core/src/standstill_record.cpp (`moto estimate --standstill`, docs/observer.md sec. 11.9):
// a record of the suite's own standstill stream is accepted and gives the suite's calibration; every
// check refuses what is not a standstill, naming the file and the column; a genuine record is not refused
// at the checks' 5 sigma.
#define BOOST_TEST_MODULE standstill_record_test
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <filesystem>
#include <string>
#include <tuple>
#include <vector>
#include <unistd.h>

#include "moto/bridge/sensor_log.hpp"
#include "moto/bridge/standstill_calibration.hpp"
#include "moto/bridge/standstill_record.hpp"
#include "moto/io/augmentation_loader.hpp"
#include "moto/io/input_error.hpp"
#include "moto/io/sensor_loader.hpp"
#include "test_paths.hpp"

using namespace moto;
namespace fs = std::filesystem;

namespace {
constexpr double kG = 9.81;  // [m/s^2] the vehicle's g (gsxr1000.toml)
const obs::AugmentedDesign& design() {
  static const obs::AugmentedDesign d = [] {
    obs::AugmentedDesign x;
    x.base.sensors = io::load_sensor_set(test::source_path("data/sensors/imu.toml"));
    x.augmentation = io::load_augmentation(test::source_path("data/augmentation/imu_aug.toml"));
    return x;
  }();
  return d;
}
const SensorSet& imu() { return design().base.sensors; }
int row(Channel c) {
  for (std::size_t i = 0; i < imu().channels.size(); ++i)
    if (imu().channels[i].channel == c) return static_cast<int>(i);
  return -1;
}
/// n samples of the suite's standstill stream for ride seed `seed` on `set` (default the design's),
/// gravity on the accelerometers, as a SensorLog at 200 Hz.
bridge::SensorLog record(std::uint64_t seed, long n = 2000, const SensorSet* set = nullptr) {
  const SensorSet& s = set != nullptr ? *set : imu();
  bridge::SensorLog log;
  log.y = bridge::synthesise_standstill({&s, 200.0, seed}, bridge::standstill_reading(s, kG), n);
  for (long j = 0; j < n; ++j) log.t.push_back(static_cast<double>(j) / 200.0);
  log.u.assign(static_cast<std::size_t>(n), Input::Zero());
  log.dt = 1.0 / 200.0;
  return log;
}
/// The key of the refusal of log, "" when it is accepted; `message` (if given) receives its message.
std::string refusal(const bridge::SensorLog& log, std::string* message = nullptr) {
  try {
    bridge::standstill_record("still.csv", design(), kG, log);
  } catch (const InputError& e) {
    BOOST_TEST_MESSAGE(e.what());
    BOOST_TEST(e.file() == "still.csv");
    if (message != nullptr) *message = e.message();
    return e.key();
  }
  return "";
}
}  // namespace

// The suite's calibration (standstill_calibration on the ride seed) and a record of the same stream give
// the same means bit for bit (one implementation, calibrate_standstill, the same sums in the same order)
// and the same prior std (relative 1e-12: T = n / f_s against the key's T).
BOOST_AUTO_TEST_CASE(record_of_the_suite_stream_gives_the_suites_calibration) {
  const bridge::StandstillRecord r = bridge::standstill_record("still.csv", design(), kG, record(4242));
  const bridge::StandstillCalibration c = bridge::standstill_calibration(design().augmentation, imu(), {&imu(), 200.0, 4242});
  BOOST_TEST(r.samples == 2000);
  BOOST_TEST(std::abs(r.duration - 10.0) < 1e-12);
  BOOST_REQUIRE(r.calibration.states == c.states);
  BOOST_TEST((r.calibration.mean.array() == c.mean.array()).all());
  for (Eigen::Index s = 0; s < c.std.size(); ++s) BOOST_TEST(std::abs(r.calibration.std(s) - c.std(s)) < 1e-12 * c.std(s));
}

// The same through the file: write_sensor_log's 17 digits read back bit for bit, so the means are equal.
BOOST_AUTO_TEST_CASE(file_round_trip_and_determinism) {
  const fs::path dir = fs::temp_directory_path() / ("standstill_record_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const bridge::SensorLog log = record(99);
  const std::string path = (dir / "still.csv").string();
  bridge::write_sensor_log(path, imu(), log.t, log.y, log.u);
  const bridge::StandstillRecord a = bridge::read_standstill_record(path, design(), kG);
  const bridge::StandstillRecord b = bridge::read_standstill_record(path, design(), kG);
  const bridge::StandstillRecord m = bridge::standstill_record(path, design(), kG, log);
  BOOST_TEST((a.calibration.mean.array() == m.calibration.mean.array()).all());
  BOOST_TEST((a.calibration.mean.array() == b.calibration.mean.array()).all());
  BOOST_TEST((a.calibration.std.array() == b.calibration.std.array()).all());
  fs::remove_all(dir);
}

// A genuine record passes every check: each is 5 sigma (header: the spread test one-sided, its exact
// chi-square tail 2.9e-7; the drift, wheel and norm tests two-sided normal, 5.7e-7 at most; 3 + 3 + 2 + 1
// tests per record of the imu set, 100 records: < 5.2e-4 in all).
BOOST_AUTO_TEST_CASE(genuine_records_are_accepted) {
  int refused = 0;
  for (std::uint64_t k = 0; k < 100; ++k) refused += refusal(record(5000 + k)) != "";
  BOOST_TEST(refused == 0);
}

// Too short: kMinStandstillSamples = 201 passes, 200 is refused; longer than the key's 600 s is refused,
// 600 s itself passes (the spread test's band is then 2 %, and the walk's allowance q T / 6 = 1e-6 rad^2/s^2,
// 12 % of sigma^2, must not be required of a bias that holds still, as the stream's does).
BOOST_AUTO_TEST_CASE(too_short_or_too_long_is_refused) {
  BOOST_TEST(refusal(record(7, 201)) == "");
  BOOST_TEST(refusal(record(7, 200)) == "time [s]");
  BOOST_TEST(refusal(record(7, 600 * 200)) == "");
  BOOST_TEST(refusal(record(7, 600 * 200 + 1)) == "time [s]");
}

// NaN: refused naming the file.
BOOST_AUTO_TEST_CASE(non_finite_is_refused) {
  bridge::SensorLog log = record(8);
  log.y[1000](row(Channel::w_z)) = std::nan("");
  BOOST_CHECK_THROW(bridge::standstill_record("still.csv", design(), kG, log), InputError);
}

// The gyro spread against the design's noise density (header): only the upper side is a band, the white
// noise's chi-square 5 sigma quantile times sigma^2 + q T / 6 (q = 1e-8 (rad/s)^2/s, sigma^2 = 8e-6 (rad/s)^2):
// 1.166 (1 + 0.002) sigma^2 = 1.168 sigma^2 at n = 2000 (10 s), 1.021 (1 + 0.125) sigma^2 = 1.148 sigma^2 at
// n = 120000 (600 s); a part quieter than its data sheet is accepted at any length. At 10 s: 1.5x the design's
// density (variance 2.25x) and 1.15x (1.32x) are refused by the spread test, 1.02x (1.04x, 1.3 sigma of
// sqrt(2 / 1999) = 0.0316) accepted; at 600 s 1.1x (1.21x, 15 sigma of 0.0041 above the edge) is refused.
// 0.5x and 0.9x are accepted at both lengths.
BOOST_AUTO_TEST_CASE(gyro_spread_is_checked_against_the_design) {
  for (const auto& [n, factor, key] : std::vector<std::tuple<long, double, std::string>>{
           {2000, 1.5, "w_x [rad/s]"}, {2000, 1.15, "w_x [rad/s]"}, {2000, 1.02, ""}, {2000, 0.9, ""}, {2000, 0.5, ""},
           {120000, 1.1, "w_x [rad/s]"}, {120000, 0.9, ""}, {120000, 0.5, ""}}) {
    SensorSet s = imu();
    s.channels[static_cast<std::size_t>(row(Channel::w_x))].noise_density *= factor;
    std::string message;
    BOOST_TEST(refusal(record(9, n, &s), &message) == key, "n " << n << ", noise density x " << factor);
    if (!key.empty()) BOOST_TEST(message.find("sample std") == 0u, message);
  }
}

// A channel that does not vary (a dead or disconnected gyro) is refused: a constant w_x, and one whose
// noise is 5e-4 of the design's density, below the floor kDeadGyroFraction = 1e-3; 2e-3 of it (a part 500x
// quieter than its data sheet, twice the floor) is accepted, so the floor is where the header puts it.
BOOST_AUTO_TEST_CASE(a_channel_that_does_not_vary_is_refused) {
  bridge::SensorLog constant = record(14);
  for (Eigen::VectorXd& y : constant.y) y(row(Channel::w_x)) = 0.002;
  std::string message;
  BOOST_TEST(refusal(constant, &message) == "w_x [rad/s]");
  BOOST_TEST(message.find("dead or disconnected") != std::string::npos, message);
  for (const auto& [factor, key] : std::vector<std::pair<double, std::string>>{{5e-4, "w_x [rad/s]"}, {2e-3, ""}}) {
    SensorSet s = imu();
    s.channels[static_cast<std::size_t>(row(Channel::w_x))].noise_density *= factor;
    BOOST_TEST(refusal(record(14, 2000, &s)) == key, "noise density x " << factor);
  }
}

// A rate that changes: a step of 8 sigma of the halves' difference on w_z at T / 2 is refused by the
// drift test, sigma = sqrt(sigma_w^2 (1 / n1 + 1 / n2) + q T / 3) = sqrt(8e-6 * 1e-3 + 3.3e-8) = 2.03e-4
// rad/s (the step h adds h^2 / 4 = 6.6e-7 to the variance, 8 % of sigma_w^2 = 8e-6: inside the spread
// test's 15.8 %, so this is the drift test's refusal, as its message says).
BOOST_AUTO_TEST_CASE(a_changing_rate_is_refused) {
  bridge::SensorLog log = record(10);
  const double sigma = std::sqrt(0.0002 * 0.0002 * 200.0 * (2.0 / 1000.0) + 1e-8 * 10.0 / 3.0);  // [rad/s]
  for (std::size_t j = log.y.size() / 2; j < log.y.size(); ++j) log.y[j](row(Channel::w_z)) += 8.0 * sigma;
  std::string message;
  BOOST_TEST(refusal(log, &message) == "w_z [rad/s]");
  BOOST_TEST(message.find("the mean moves by") == 0u, message);
}

// The accelerometers' norm against g (header): bound 5 0.11 (imu_aug.toml's largest accelerometer-bias
// prior_std, accel_bias_x) + 0.03 9.81 (kAccelScaleTolerance g) + 5 0.002 sqrt(200 / 2000) = 0.8475 m/s^2. A
// stand tilted 10 deg keeps the norm (accepted); the three axes scaled so that the norm lies 0.005 m/s^2 inside
// either edge are accepted, 0.005 outside refused (the mean is the record's, so the edge is exact to rounding);
// a 2 % sensitivity error is accepted; a record in g instead of m/s^2 and 1 m/s^2 more on f_z (an offset
// beyond the bound) are refused, while a steady horizontal push of 1 m/s^2 on f_x moves the norm by only about
// a^2 / 2g = 0.05 m/s^2 and passes the norm (the gyros and wheel speeds tell a push, not this test); 1e-4 m/s^2 outside, the message shows the value above its upper bound. A design without an
// accelerometer-bias prior takes kAccelOffsetBound = 0.1: bound 0.7975 m/s^2,
// so g + 0.82 m/s^2 is refused there and accepted with the imu design.
BOOST_AUTO_TEST_CASE(accelerometer_norm_is_checked_against_g) {
  const std::string key = "f_x [m/s^2], f_y [m/s^2], f_z [m/s^2]";
  bridge::SensorLog tilted = record(11);
  const double a = 10.0 * M_PI / 180.0;
  for (Eigen::VectorXd& y : tilted.y) {  // rotate f about x: the norm is kept
    const double fy = y(row(Channel::f_y)), fz = y(row(Channel::f_z));
    y(row(Channel::f_y)) = std::cos(a) * fy - std::sin(a) * fz;
    y(row(Channel::f_z)) = std::sin(a) * fy + std::cos(a) * fz;
  }
  BOOST_TEST(refusal(tilted) == "");
  const std::vector<int> f{row(Channel::f_x), row(Channel::f_y), row(Channel::f_z)};
  const auto scaled = [&](double k) {  // the three accelerometers times k
    bridge::SensorLog log = record(11);
    for (Eigen::VectorXd& y : log.y)
      for (int i : f) y(i) *= k;
    return log;
  };
  const bridge::SensorLog base = record(11);
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();  // [m/s^2] the record's mean specific force
  for (const Eigen::VectorXd& y : base.y) mean += Eigen::Vector3d(y(f[0]), y(f[1]), y(f[2])) / static_cast<double>(base.y.size());
  const double bound = 5.0 * 0.11 + 0.03 * kG + 5.0 * 0.002 * std::sqrt(200.0 / 2000.0);  // [m/s^2]
  const auto to_norm = [&](double target) { return scaled(target / mean.norm()); };
  BOOST_TEST(refusal(to_norm(kG + bound - 0.005)) == "");
  BOOST_TEST(refusal(to_norm(kG + bound + 0.005)) == key);
  BOOST_TEST(refusal(to_norm(kG - bound + 0.005)) == "");
  BOOST_TEST(refusal(to_norm(kG - bound - 0.005)) == key);
  // Just outside (1e-4 m/s^2): the message prints the value and the bounds with the digits that tell them apart.
  std::string message;
  BOOST_TEST(refusal(to_norm(kG + bound + 1e-4), &message) == key);
  const std::size_t at = message.find("force "), to = message.find(" to ");
  BOOST_REQUIRE(at != std::string::npos && to != std::string::npos);
  const double shown = std::stod(message.substr(at + 6)), upper = std::stod(message.substr(to + 4));
  BOOST_TEST(shown > upper, message);
  BOOST_TEST(std::abs(upper - (kG + bound)) < 1e-4, message);
  BOOST_TEST(refusal(scaled(1.02)) == "");
  BOOST_TEST(refusal(scaled(1.0 / kG)) == key);
  bridge::SensorLog offset = record(11);
  for (Eigen::VectorXd& y : offset.y) y(row(Channel::f_z)) += 1.0;
  BOOST_TEST(refusal(offset) == key);
  bridge::SensorLog pushed = record(11);
  for (Eigen::VectorXd& y : pushed.y) y(row(Channel::f_x)) += 1.0;
  BOOST_TEST(refusal(pushed) == "");
  obs::AugmentedDesign d = design();
  std::vector<obs::DisturbanceSpec> kept;
  for (const obs::DisturbanceSpec& s : d.augmentation.states)
    if (!(s.kind >= obs::Disturbance::accel_bias_x && s.kind <= obs::Disturbance::accel_bias_z)) kept.push_back(s);
  d.augmentation.states = kept;
  const bridge::SensorLog far = to_norm(kG + 0.82);
  BOOST_TEST(refusal(far) == "");
  BOOST_CHECK_THROW(bridge::standstill_record("still.csv", d, kG, far), InputError);
}

// A wheel that turns: bound 5 0.01 sqrt(200 / 2000) = 0.0158 rad/s; 0.05 rad/s on the rear wheel (a walk
// pace would be ~10 rad/s) is refused.
BOOST_AUTO_TEST_CASE(a_turning_wheel_is_refused) {
  bridge::SensorLog log = record(12);
  for (Eigen::VectorXd& y : log.y) y(row(Channel::wheel_speed_rear)) += 0.05;
  BOOST_TEST(refusal(log) == "wheel_speed_rear [rad/s]");
}

// An augmentation without a gyro-bias state has nothing to calibrate: refused on the option.
BOOST_AUTO_TEST_CASE(no_gyro_bias_state_is_refused) {
  obs::AugmentedDesign d = design();
  std::vector<obs::DisturbanceSpec> kept;
  for (const obs::DisturbanceSpec& s : d.augmentation.states)
    if (!obs::is_gyro_bias(s.kind)) kept.push_back(s);
  d.augmentation.states = kept;
  try {
    bridge::standstill_record("still.csv", d, kG, record(13));
    BOOST_FAIL("accepted");
  } catch (const InputError& e) {
    BOOST_TEST(e.file() == "--standstill");
    BOOST_TEST(e.key() == "observer");
  }
}
