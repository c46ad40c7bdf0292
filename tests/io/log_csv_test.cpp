// Tests of estimator/io/src/log_csv.cpp: a valid log loads; each refusal (README, "Refusals")
// names the file and the column (one test case each).
#define BOOST_TEST_MODULE log_csv_test
#include <boost/test/unit_test.hpp>

#include <filesystem>
#include <functional>
#include <fstream>

#include "check_close.hpp"
#include "moto/estimator/units.hpp"
#include "moto/io/log_csv.hpp"
#include "moto/io/input_error.hpp"

using namespace moto::io;
using moto::test::Tol;

namespace {
const std::vector<ColumnSpec> kCols = {{"tau", "N m"}, {"f_x", "m/s^2"}};

std::string write(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() / "moto_log_csv_test";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / name).string();
  std::ofstream(path) << text;
  return path;
}
const std::string kGood = "time [s],tau [N m],f_x [m/s^2],extra [-]\n0.000,1,2,9\n0.005,1.5,2.5,9\n0.010,2,3,9\n";

void expect_refusal(const std::string& name, const std::string& text, const std::string& must_contain) {
  const std::string path = write(name, text);
  try {
    read_log_csv(path, kCols);
  } catch (const moto::InputError& e) {
    const std::string m = e.what();
    BOOST_CHECK_MESSAGE(m.find(path) != std::string::npos, "message names the file: " + m);
    BOOST_CHECK_MESSAGE(m.find(must_contain) != std::string::npos, "message mentions '" + must_contain + "': " + m);
    return;
  }
  BOOST_ERROR("accepted " + name);
}
}  // namespace

BOOST_AUTO_TEST_CASE(valid_log_loads) {
  const LogTable t = read_log_csv(write("good.csv", kGood), kCols);
  BOOST_REQUIRE_EQUAL(t.time.size(), 3u);
  MOTO_CHECK_CLOSE(t.dt, 0.005, Tol{1e-12, 0.0}, "dt");
  MOTO_CHECK_CLOSE(t.columns[1][2], 3.0, Tol{0.0, 0.0}, "f_x");
}
BOOST_AUTO_TEST_CASE(missing_column) {
  expect_refusal("missing.csv", "time [s],tau [N m]\n0,1\n0.005,1\n", "f_x");
}
BOOST_AUTO_TEST_CASE(unit_mismatch) {
  // A known unit of another quantity, and an unknown unit: both name the units allowed.
  expect_refusal("units.csv", "time [s],tau [N m],f_x [deg]\n0,1,2\n0.005,1,2\n", "is not a unit of [m/s^2]; allowed: [m/s^2], [g]");
  expect_refusal("units2.csv", "time [s],tau [N m],f_x [ft/s^2]\n0,1,2\n0.005,1,2\n", "column 'f_x'");
  expect_refusal("units3.csv", "time [s],tau [N m],f_x [ft/s^2]\n0,1,2\n0.005,1,2\n", "[ft/s^2] in the header is unknown");
  expect_refusal("units4.csv", "time [ms],tau [N m],f_x [m/s^2]\n0,1,2\n5,1,2\n", "allowed: [s]");
}
// Each known unit converts with the factor of moto/estimator/units.hpp: one multiplication, so the
// value is exactly factor * the decimal read (compared bit for bit).
BOOST_AUTO_TEST_CASE(known_units_convert) {
  const std::vector<ColumnSpec> cols = {{"w", "rad/s"}, {"a", "rad"}, {"v", "m/s"}, {"f", "m/s^2"}, {"tau", "N m"}};
  const LogTable t = read_log_csv(
      write("convert.csv", "time [s],w [deg/s],a [deg],v [km/h],f [g],tau [N m]\n0,90,-45,72,1.5,3\n0.01,0,0,0,0,0\n"), cols);
  BOOST_CHECK_EQUAL(t.columns[0][0], 90.0 * moto::units::kDeg);
  BOOST_CHECK_EQUAL(t.columns[1][0], -45.0 * moto::units::kDeg);
  BOOST_CHECK_EQUAL(t.columns[2][0], 72.0 * moto::units::kKphToMps);
  BOOST_CHECK_EQUAL(t.columns[3][0], 1.5 * 9.80665);
  BOOST_CHECK_EQUAL(t.columns[4][0], 3.0);
  BOOST_CHECK_EQUAL(t.file_units[3], "g");
  BOOST_CHECK_EQUAL(log_unit_factor("m/s", "m/s"), 1.0);
  BOOST_CHECK_EQUAL(log_unit_factor("deg", "m/s"), 0.0);
  BOOST_CHECK_EQUAL(allowed_log_units("rad/s"), "[rad/s], [deg/s]");
}
BOOST_AUTO_TEST_CASE(optional_column_may_be_absent) {
  std::vector<ColumnSpec> cols = kCols;
  cols.push_back({"tau_D", "N m", /*optional=*/true});
  const LogTable t = read_log_csv(write("optional.csv", kGood), cols);
  BOOST_REQUIRE_EQUAL(t.present.size(), 3u);
  BOOST_CHECK(t.present[0] && t.present[1] && !t.present[2]);
  BOOST_CHECK(t.columns[2].empty());
}
// Without the uniformity requirement a jittered log is returned with its jitter figures: the
// periods are 5, 5, 6, 5 ms (median 5 ms), so the largest deviation is 1 ms / 5 ms = 20 %.
BOOST_AUTO_TEST_CASE(jitter_accepted_when_not_required) {
  LogReadOptions ro;
  ro.require_uniform = false;
  const LogTable t = read_log_csv(write("jitter_ok.csv", "time [s],tau [N m],f_x [m/s^2]\n0,1,2\n0.005,1,2\n0.010,1,2\n0.016,1,2\n0.021,1,2\n"),
                                  kCols, ro);
  MOTO_CHECK_CLOSE(t.max_relative_jitter, 0.2, Tol{1e-9, 0.0}, "jitter");  // decimal times: rounding 1e-16 s of 1e-3 s
  MOTO_CHECK_CLOSE(t.max_period, 0.006, Tol{1e-12, 0.0}, "max period");
}
BOOST_AUTO_TEST_CASE(non_monotonic_time) {
  expect_refusal("backwards.csv", "time [s],tau [N m],f_x [m/s^2]\n0,1,2\n0.010,1,2\n0.005,1,2\n", "strictly increasing");
}
BOOST_AUTO_TEST_CASE(duplicate_time) {
  expect_refusal("dup.csv", "time [s],tau [N m],f_x [m/s^2]\n0,1,2\n0.005,1,2\n0.005,1,2\n", "row 4");
}
BOOST_AUTO_TEST_CASE(nan_cell) {
  expect_refusal("nan.csv", "time [s],tau [N m],f_x [m/s^2]\n0,1,2\n0.005,nan,2\n", "tau");
}
BOOST_AUTO_TEST_CASE(jitter_beyond_bound) {
  expect_refusal("jitter.csv", "time [s],tau [N m],f_x [m/s^2]\n0,1,2\n0.005,1,2\n0.010,1,2\n0.0160,1,2\n0.021,1,2\n", "resample");
  // The late sample is t = 0.016 on file row 5 (header = row 1), also after a blank line (row 6).
  expect_refusal("jitter_row.csv", "time [s],tau [N m],f_x [m/s^2]\n0,1,2\n0.005,1,2\n0.010,1,2\n0.0160,1,2\n0.021,1,2\n",
                 "row 5, column 'time'");
  expect_refusal("jitter_blank.csv", "time [s],tau [N m],f_x [m/s^2]\n0,1,2\n0.005,1,2\n\n0.010,1,2\n0.0160,1,2\n0.021,1,2\n",
                 "row 6, column 'time'");
}
// A truth log of a run stopped by a budget or an integrator failure ends with a status line:
// refused as such, not as a row with the wrong number of cells.
BOOST_AUTO_TEST_CASE(failed_run_status_line) {
  expect_refusal("stopped.csv", "time [s],tau [N m],f_x [m/s^2]\n0,1,2\n0.005,1,2\n# status: integrator_failure: budget\n",
                 "row 4");
  expect_refusal("stopped2.csv", "time [s],tau [N m],f_x [m/s^2]\n0,1,2\n0.005,1,2\n# status: integrator_failure: budget\n",
                 "stopped early");
}
BOOST_AUTO_TEST_CASE(ragged_row) {
  expect_refusal("ragged.csv", "time [s],tau [N m],f_x [m/s^2]\n0,1,2\n0.005,1\n", "row 3");
}

// Decimal notation only: strtod alone would read hex, inf and nan.
BOOST_AUTO_TEST_CASE(hex_inf_nan_and_overflow_refused) {
  for (const char* cell : {"0x10", "inf", "nan", "1e400", "1e", "--1", "."})
    expect_refusal(std::string("cell_") + std::to_string(std::hash<std::string>{}(cell)) + ".csv",
                   std::string("time [s],tau [N m],f_x [m/s^2]\n0,1,2\n0.005,") + cell + ",2\n", "row 3, column 'tau'");
}
BOOST_AUTO_TEST_CASE(decimal_forms_accepted) {
  const LogTable t = read_log_csv(write("forms.csv", "time [s],tau [N m],f_x [m/s^2]\n0,+1.5,-2e-3\n0.005,.5,3E+2\n"), kCols);
  MOTO_CHECK_CLOSE(t.columns[0][1], 0.5, Tol{0.0, 0.0}, "tau");
  MOTO_CHECK_CLOSE(t.columns[1][1], 300.0, Tol{0.0, 0.0}, "f_x");
}
BOOST_AUTO_TEST_CASE(utf8_bom_skipped) {
  const LogTable t = read_log_csv(write("bom.csv", "\xEF\xBB\xBF" + kGood), kCols);
  BOOST_CHECK_EQUAL(t.time.size(), 3u);
}
BOOST_AUTO_TEST_CASE(directory_refused_as_such) {
  const auto dir = std::filesystem::temp_directory_path() / "moto_log_csv_test";
  std::filesystem::create_directories(dir);
  try {
    read_log_csv(dir.string(), kCols);
    BOOST_ERROR("directory accepted");
  } catch (const moto::InputError& e) {
    BOOST_CHECK_MESSAGE(std::string(e.what()).find("is a directory") != std::string::npos, e.what());
  }
}
