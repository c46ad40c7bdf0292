// Tests of estimator/io/src/log_csv.cpp: a valid log loads; each refusal (README, "Refusals")
// names the file and the column (one test case each).
#define BOOST_TEST_MODULE log_csv_test
#include <boost/test/unit_test.hpp>

#include <filesystem>
#include <functional>
#include <fstream>

#include "check_close.hpp"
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
  expect_refusal("units.csv", "time [s],tau [N m],f_x [g]\n0,1,2\n0.005,1,2\n", "[m/s^2]");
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
