// Tests of the C header writers' refusals and labels (estimator/io/src/gain_header.cpp,
// schedule_header.cpp, c_header_emit.cpp; docs/observer.md sec. 7). The step arithmetic is
// tested against the C++ runtimes by cheader_step_test (C99).
#define BOOST_TEST_MODULE cheader_writer_test
#include <boost/test/unit_test.hpp>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <limits>

#include "moto/estimator/observer/augmentation.hpp"
#include "moto/estimator/units.hpp"
#include "moto/io/augmentation_loader.hpp"
#include "moto/io/gain_header.hpp"
#include "moto/io/sensor_loader.hpp"
#include "vehicles.hpp"

using namespace moto;
namespace fs = std::filesystem;

namespace {

const obs::GainSchedule& schedule() {  // IMU set at 50, 80, 100 km/h, 200 Hz
  static const obs::GainSchedule s = obs::design_schedule(
      test::gsxr1000(), ModelConfig{}, io::load_sensor_set(MOTO_SOURCE_DIR "/data/sensors/imu.toml"),
      {units::kph_to_mps(50.0), units::kph_to_mps(80.0), units::kph_to_mps(100.0)});
  return s;
}

const obs::AugmentedDesign& augmented80() {
  static const obs::AugmentedDesign a = obs::design_augmented(
      test::gsxr1000(), schedule().designs[1], io::load_augmentation(MOTO_SOURCE_DIR "/data/augmentation/imu_aug.toml"));
  return a;
}

fs::path temp_file(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("moto_cheader_writer_test_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d / name;
}

/// The InputError of `f`, which must throw one.
template <class F> InputError input_error(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e;
  }
  BOOST_FAIL("no InputError");
  return InputError("", "", "");
}

}  // namespace

BOOST_AUTO_TEST_CASE(augmented_header_labels_the_disturbance_states) {
  const std::string h = io::augmented_gain_header(augmented80(), "AUG");
  for (const char* s : {"#define AUG_NX 14", "#define AUG_NA 6", "#define AUG_NZ 20", "#define AUG_NY 8",
                        "static const double AUG_PHI[20][20]", "static const double AUG_L[20][8]",
                        "static const double AUG_X_STAR[14]", "/* d_resistance_front [N] */",
                        "/* d_accel_bias_y [m/s^2] */", "19664 bytes", "720 multiply-adds"})
    BOOST_CHECK_MESSAGE(h.find(s) != std::string::npos, "header lacks '" << s << "'");
}

BOOST_AUTO_TEST_CASE(schedule_header_holds_every_grid_speed) {
  const std::string h = io::schedule_gain_header(schedule(), "S");
  for (const char* s : {"#define S_NS 3", "#define S_NZ 14", "#define S_IX_VX 3", "static const double S_SPEEDS[3]",
                        "static const double S_X_STAR[3][14]", "static const double S_PHI[3][14][14]",
                        "static const double S_LD[3][14][4]", "/* [2] 100 km/h */", "15432 bytes, all read by the step"})
    BOOST_CHECK_MESSAGE(h.find(s) != std::string::npos, "header lacks '" << s << "'");
  // The augmented schedule: 20 states at the same grid.
  std::vector<obs::AugmentedDesign> aug;
  const obs::Augmentation a = augmented80().augmentation;
  for (const obs::ObserverDesign& d : schedule().designs) aug.push_back(obs::design_augmented(test::gsxr1000(), d, a));
  BOOST_CHECK(io::schedule_gain_header(aug, "S").find("static const double S_PHI[3][20][20]") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(schedule_header_refuses_designs_it_cannot_step) {
  obs::GainSchedule s = schedule();
  s.designs[2].discrete->dt *= 1.0 + 1e-9;  // another sample time
  BOOST_CHECK_THROW(io::schedule_gain_header(s), std::invalid_argument);
  s = schedule();
  s.designs[0].discrete.reset();  // continuous only
  BOOST_CHECK_THROW(io::schedule_gain_header(s), std::invalid_argument);
  BOOST_CHECK_THROW(io::schedule_gain_header(schedule(), "1BAD"), std::invalid_argument);
  BOOST_CHECK_THROW(io::schedule_gain_header(std::vector<obs::AugmentedDesign>{}), std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(a_non_finite_entry_names_the_array_and_nothing_is_written) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  obs::AugmentedDesign a = augmented80();
  a.L(3, 2) = nan;  // the first array carrying it: L (X*, u*, y*, A, B, C, D, G, AD, BD come first)
  const fs::path f = temp_file("aug.h");
  const InputError e = input_error([&] { io::write_augmented_gain_header(f.string(), a, "AUG"); });
  BOOST_CHECK_EQUAL(e.file(), f.string());
  BOOST_CHECK_EQUAL(e.key(), "AUG_L[3][2]");
  BOOST_CHECK(!fs::exists(f));
  obs::GainSchedule s = schedule();
  s.designs[2].discrete->L(0, 0) = nan;  // ILC row 0 and so PHI row 0 of the third grid point
  const fs::path g = temp_file("sched.h");
  const InputError es = input_error([&] { io::write_schedule_gain_header(g.string(), s, "S"); });
  BOOST_CHECK_EQUAL(es.key(), "S_PHI[2][0][0]");
  BOOST_CHECK(!fs::exists(g));
  fs::remove_all(f.parent_path());
}
