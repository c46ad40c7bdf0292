// Scenario files (moto/io/scenario_loader.hpp): the shipped scenarios load with their values; each
// kind of bad input is refused with one InputError naming the file and the key. Bad files are a good
// file's text with one edit. The rider's side (options, target paths) is scenario_rider_test.
#define BOOST_TEST_MODULE scenario
#include <boost/test/unit_test.hpp>

#include "check_close.hpp"
#include "test_paths.hpp"

#include "moto/estimator/units.hpp"
#include "moto/io/input_error.hpp"
#include "moto/io/scenario_loader.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <unistd.h>

using namespace moto;
using namespace moto::io;
using moto::test::Tol;
namespace fs = std::filesystem;

namespace {

const Tol kExact{1e-15, 0.0};  // typed values: parsing round-off only

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  BOOST_REQUIRE_MESSAGE(in, "cannot read " << path);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

std::string lane_change_text() { return read_text(test::source_path("scenarios/lane_change_100kph.toml")); }

/// text with the first occurrence of `from` replaced by `to` (the edit must apply).
std::string edit(std::string text, const std::string& from, const std::string& to) {
  const auto pos = text.find(from);
  BOOST_REQUIRE_MESSAGE(pos != std::string::npos, "edit target not found: " << from);
  return text.replace(pos, from.size(), to);
}

ScenarioSpec load_text(const std::string& text) {
  return load_scenario_spec_from_string(text, "edited.toml", test::source_path("scenarios"));
}

/// Loading must fail with exactly this key, file "edited.toml", and a message containing `hint`.
void expect_refusal(const std::string& text, const std::string& key, const std::string& hint) {
  try {
    load_text(text);
    BOOST_ERROR("accepted a bad scenario; expected a refusal of " << key);
  } catch (const InputError& e) {
    BOOST_TEST_MESSAGE("refused: " << e.what());
    BOOST_CHECK_EQUAL(e.file(), "edited.toml");
    BOOST_CHECK_EQUAL(e.key(), key);
    BOOST_CHECK_MESSAGE(e.message().find(hint) != std::string::npos,
                        "message '" << e.message() << "' lacks '" << hint << "'");
    BOOST_CHECK(std::string(e.what()).find('\n') == std::string::npos);
  }
}

}  // namespace

BOOST_AUTO_TEST_CASE(shipped_lane_change) {
  const ScenarioSpec s = load_scenario_spec(test::source_path("scenarios/lane_change_100kph.toml"));
  MOTO_CHECK_CLOSE(s.speed, units::kph_to_mps(100.0), kExact, "speed [m/s]");
  MOTO_CHECK_CLOSE(s.duration, 8.0, kExact, "duration");
  MOTO_CHECK_CLOSE(s.sample_rate, 100.0, kExact, "sample rate");
  MOTO_CHECK_CLOSE(s.rel_tol, 1e-8, kExact, "rel_tol");
  MOTO_CHECK_CLOSE(s.abs_tol, 1e-10, kExact, "abs_tol");
  MOTO_CHECK_CLOSE(s.fall_roll, 60.0 * units::kPi / 180.0, kExact, "default fall roll");
  BOOST_CHECK(s.type == ManoeuvreType::lane_change);
  MOTO_CHECK_CLOSE(s.lane_change.offset, 3.5, kExact, "offset");
  MOTO_CHECK_CLOSE(s.lane_change.start_time, 1.0, kExact, "start");
  MOTO_CHECK_CLOSE(s.lane_change.duration, 3.0, kExact, "lane change duration");
  BOOST_CHECK(s.lane_change.shape == LaneChangeShape::quintic);
  BOOST_CHECK(fs::equivalent(s.vehicle_file, test::source_path("data/vehicles/gsxr1000.toml")));
  MOTO_CHECK_CLOSE(s.vehicle.l_f, 0.727, kExact, "vehicle loaded");
  const SimOptions o = s.sim_options();
  MOTO_CHECK_CLOSE(o.sample_dt, 0.01, kExact, "sample_dt");
  BOOST_CHECK(!s.rider_tuning.present);
}

BOOST_AUTO_TEST_CASE(shipped_straight_and_turn) {
  const ScenarioSpec a = load_scenario_spec(test::source_path("scenarios/straight_80kph.toml"));
  BOOST_CHECK(a.type == ManoeuvreType::straight);
  MOTO_CHECK_CLOSE(a.speed, units::kph_to_mps(80.0), kExact, "speed");
  const ScenarioSpec b = load_scenario_spec(test::source_path("scenarios/turn_50m.toml"));
  BOOST_CHECK(b.type == ManoeuvreType::turn);
  MOTO_CHECK_CLOSE(b.turn.radius, 50.0, kExact, "radius");
  BOOST_CHECK_EQUAL(b.turn.direction, 1);
}

// --- one refusal per kind --------------------------------------------------------------------

BOOST_AUTO_TEST_CASE(refuses_unknown_key) {
  expect_refusal(edit(lane_change_text(), "duration = 8.0", "duration = 8.0\ncolour = \"red\""), "scenario.colour",
                 "unknown key");
  // A parameter of another manoeuvre type is unknown for this one.
  expect_refusal(edit(lane_change_text(), "shape = \"quintic\"", "radius = 50.0"), "manoeuvre.radius", "unknown key");
}

BOOST_AUTO_TEST_CASE(refuses_missing_key) {
  expect_refusal(edit(lane_change_text(), "speed_kph = 100.0", ""), "scenario.speed_kph", "");
  expect_refusal(edit(lane_change_text(), "offset = 3.5", ""), "manoeuvre.offset", "");
}

BOOST_AUTO_TEST_CASE(refuses_out_of_range) {
  expect_refusal(edit(lane_change_text(), "speed_kph = 100.0", "speed_kph = 300.0"), "scenario.speed_kph", "250");
  expect_refusal(edit(lane_change_text(), "rel_tol = 1e-8", "rel_tol = 0.5"), "integrator.rel_tol", "");
  expect_refusal(edit(lane_change_text(), "sample_rate = 100.0", "sample_rate = -100.0"), "scenario.sample_rate", "");
}

BOOST_AUTO_TEST_CASE(refuses_bad_manoeuvre_type) {
  expect_refusal(edit(lane_change_text(), "type = \"lane_change\"", "type = \"wheelie\""), "manoeuvre.type",
                 "lane_change");
}

// --- manoeuvre plausibility and file references ----------------------------------------------

BOOST_AUTO_TEST_CASE(refuses_implausible_manoeuvres) {
  // 3.5 m in 0.5 s: peak 80.8 m/s^2, far beyond a 45 deg lean.
  expect_refusal(edit(lane_change_text(), "duration = 3.0", "duration = 0.5"), "manoeuvre.duration", "45 deg");
  // 50 m at 100 km/h: 15.4 m/s^2, lean 57 deg.
  const std::string turn = read_text(test::source_path("scenarios/turn_50m.toml"));
  expect_refusal(edit(turn, "speed_kph = 50.0", "speed_kph = 100.0"), "manoeuvre.radius", "45 deg");
  expect_refusal(edit(turn, "direction = \"left\"", "direction = \"up\""), "manoeuvre.direction", "left");
  expect_refusal(edit(lane_change_text(), "offset = 3.5", "offset = 0.0"), "manoeuvre.offset", "nonzero");
}

BOOST_AUTO_TEST_CASE(refuses_missing_vehicle_file) {
  expect_refusal(edit(lane_change_text(), "data/vehicles/gsxr1000.toml", "data/vehicles/nope.toml"),
                 "scenario.vehicle", "not found");
}

BOOST_AUTO_TEST_CASE(rider_table) {
  const ScenarioSpec s = load_text(lane_change_text() + "\n[rider]\npreview_time = 0.25\nheading_error_scale_deg = 10.0\n");
  BOOST_CHECK(s.rider_tuning.present);
  BOOST_CHECK(s.rider_tuning.preview_time == 0.25);              // exact: a typed value, as given
  BOOST_CHECK(s.rider_tuning.heading_error_scale_deg == 10.0);   // exact: kept in the file's deg
  BOOST_CHECK(!s.rider_tuning.roll_error_scale_deg.has_value()); // absent key: the rider's default
  expect_refusal(lane_change_text() + "\n[rider]\npreview_time = 9.0\n", "rider.preview_time", "");
  expect_refusal(lane_change_text() + "\n[rider]\npreveiw_time = 0.2\n", "rider.preveiw_time", "unknown key");
}

BOOST_AUTO_TEST_CASE(replay_records_checked) {
  const fs::path dir = fs::temp_directory_path() / ("moto_scenario_test_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string vehicle = test::source_path("data/vehicles/gsxr1000.toml");
  auto scenario = [&](double duration) {
    std::ostringstream os;
    os << "[scenario]\nvehicle = \"" << vehicle << "\"\nspeed_kph = 80.0\nduration = " << duration
       << "\nsample_rate = 100.0\n[manoeuvre]\ntype = \"replay\"\nfile = \"rec.csv\"\n";
    return os.str();
  };
  auto write_rec = [&](const std::string& body) {
    std::ofstream(dir / "rec.csv") << "time [s],tau [N m],tau_D [N m],tau_Bf [N m],tau_Br [N m]\n" << body;
  };
  auto load_in_dir = [&](const std::string& text) {
    return load_scenario_spec_from_string(text, "edited.toml", dir.string());
  };
  write_rec("0,0,27.6,0,0\n0.01,1,27.6,0,0\n0.02,0,27.6,0,0\n");
  const ScenarioSpec s = load_in_dir(scenario(0.02));
  BOOST_CHECK(s.type == ManoeuvreType::replay);
  BOOST_REQUIRE_EQUAL(s.replay.record.t.size(), 3u);
  MOTO_CHECK_CLOSE(s.replay.record.u[1](iu::tau), 1.0, kExact, "tau read");
  // Longer than the record.
  BOOST_CHECK_THROW(load_in_dir(scenario(1.0)), InputError);
  // Off the 100 Hz grid.
  write_rec("0,0,27.6,0,0\n0.015,1,27.6,0,0\n0.02,0,27.6,0,0\n");
  try {
    load_in_dir(scenario(0.02));
    BOOST_ERROR("accepted an off-grid record");
  } catch (const InputError& e) {
    BOOST_CHECK_EQUAL(e.key(), "manoeuvre.file");
  }
  // Errors inside the record name the record file and the line.
  write_rec("0,0,27.6,0,0\n0.01,abc,27.6,0,0\n");
  try {
    load_in_dir(scenario(0.01));
    BOOST_ERROR("accepted a malformed number");
  } catch (const InputError& e) {
    BOOST_CHECK(fs::equivalent(e.file(), dir / "rec.csv"));
    BOOST_CHECK_EQUAL(e.key(), "line 3, column tau");
  }
  // A [rider] table makes no sense for an open-loop replay.
  write_rec("0,0,27.6,0,0\n0.01,1,27.6,0,0\n");
  try {
    load_in_dir(scenario(0.01) + "[rider]\npreview_time = 0.3\n");
    BOOST_ERROR("accepted [rider] with replay");
  } catch (const InputError& e) {
    BOOST_CHECK_EQUAL(e.key(), "rider");
  }
  fs::remove_all(dir);
}

// --- [estimation] (the paper suite, docs/scenario_file.md) --------------------------------------------------

namespace {
std::string paper_text(const std::string& name) { return read_text(test::source_path("scenarios/paper/" + name + ".toml")); }
}  // namespace

BOOST_AUTO_TEST_CASE(shipped_paper_suite_scenarios) {
  const ScenarioSpec a = load_scenario_spec(test::source_path("scenarios/paper/gain80_at_50kph.toml"));
  BOOST_CHECK(a.estimation.present);
  MOTO_CHECK_CLOSE(a.speed, units::kph_to_mps(50.0), kExact, "plant speed");
  MOTO_CHECK_CLOSE(a.estimation.design_speed, units::kph_to_mps(80.0), kExact, "design speed");
  BOOST_CHECK(a.estimation.claim == PaperClaim::off_design);
  MOTO_CHECK_CLOSE(a.estimation.claim_value, 0.12, kExact, "paper's 12 %");
  MOTO_CHECK_CLOSE(a.vehicle.rear_body.mass, a.nominal_vehicle.rear_body.mass, kExact, "no mass change");

  // Rider mass +30 % of 75 kg: the PLANT's rear body gains 22.5 kg, the nominal vehicle does not.
  const ScenarioSpec m = load_scenario_spec(test::source_path("scenarios/paper/rider_mass_plus30_50kph.toml"));
  BOOST_CHECK(m.estimation.claim == PaperClaim::rider_mass);
  BOOST_CHECK_EQUAL(m.estimation.reference, "straight_50kph");
  MOTO_CHECK_CLOSE(m.vehicle.rear_body.mass - m.nominal_vehicle.rear_body.mass, 0.3 * 75.0, (Tol{1e-12, 1e-12}),
                   "plant rear-body mass change [kg]");
  // Default design speed: the scenario's own speed (a scenario without the key).
  const ScenarioSpec d = load_text(edit(paper_text("straight_80kph"), "design_speed_kph = 80.0", ""));
  MOTO_CHECK_CLOSE(d.estimation.design_speed, d.speed, kExact, "design speed defaults to the scenario speed");
  // A scenario without [estimation] has none.
  BOOST_CHECK(!load_scenario_spec(test::source_path("scenarios/straight_80kph.toml")).estimation.present);
}

BOOST_AUTO_TEST_CASE(refuses_bad_estimation_tables) {
  const std::string t = paper_text("rider_mass_plus30_50kph");
  expect_refusal(edit(t, "final_window = 3.0", "final_window = 20.0"), "estimation.final_window", "longer than the run");
  expect_refusal(edit(t, "reference = \"straight_50kph\"", ""), "estimation.reference", "nominal-mass scenario");
  expect_refusal(edit(t, "claim = \"rider_mass\"", "claim = \"fastest\""), "estimation.claim", "rider_mass");
  expect_refusal(edit(t, "claim_value = 0.001", ""), "estimation.claim_value", "");
  expect_refusal(edit(t, "rider_mass_change = 0.3", "rider_mass_change = 0.0"), "estimation.rider_mass_change",
                 "nonzero");
  expect_refusal(edit(t, "rider_mass_change = 0.3", "rider_mass_change = 0.3\ngain = 2.0"), "estimation.gain",
                 "unknown key");
  expect_refusal(edit(paper_text("straight_80kph"), "design_speed_kph = 80.0", "design_speed_kph = 5.0"),
                 "estimation.design_speed_kph", "250");
}

// --- every shipped scenario (top level, paper/, danger/, danger_retired/) ----------------------

BOOST_AUTO_TEST_CASE(every_shipped_scenario_loads) {
  int top = 0, paper = 0, danger = 0;  // files per directory; each directory must have some
  for (const auto& e : fs::recursive_directory_iterator(test::source_path("scenarios"))) {
    if (e.path().extension() != ".toml") continue;
    const std::string dir = e.path().parent_path().filename().string();
    const std::string stem = e.path().stem().string();
    BOOST_TEST_CONTEXT(e.path().string()) {
      const ScenarioSpec s = load_scenario_spec(e.path().string());
      BOOST_CHECK(!s.name.empty());
      BOOST_CHECK(fs::exists(s.vehicle_file));
      BOOST_CHECK(s.duration * s.sample_rate >= 1.0);          // at least one sample (loader's refusal)
      BOOST_CHECK(s.rider_tuning.present == false || s.type != ManoeuvreType::replay);
      if (s.estimation.rider_mass_change == 0.0)                // plant vehicle = nominal, bitwise
        BOOST_CHECK(s.vehicle.rear_body.mass == s.nominal_vehicle.rear_body.mass);
      if (dir == "paper") {
        ++paper;
        BOOST_CHECK(s.estimation.present);
      } else if (dir == "danger" || dir == "danger_retired") {  // the library, and the runs it retired
        ++danger;
        // The library's files are named after the event they expect: <expect>_<what>_<speed>.
        BOOST_CHECK(s.danger.present);
        BOOST_CHECK_EQUAL(s.danger.expect, stem.substr(0, stem.find('_')));
        // A friction patch in the name has patches in [road], disjoint and in order (loader's rule); a road with
        // patches says so in the name: "patch", or "strip" or "wet" where the patch is a grippy strip or the
        // stretch of road that turns wet (the eighth set's runs onto a wet road after a dry straight), or "line"
        // and "edge" where it is a painted line or a patch named for its gradual edge (the ninth set's).
        const auto named = [&](const char* w) { return stem.find(w) != std::string::npos; };
        if (named("patch")) BOOST_CHECK_MESSAGE(!s.road.patches.empty(), stem << ": 'patch' in the name, none in [road]");
        if (!s.road.patches.empty())
          BOOST_CHECK_MESSAGE(named("patch") || named("strip") || named("wet") || named("_line") || named("_edge"),
                              stem << ": patches the name does not say");
        for (std::size_t k = 1; k < s.road.patches.size(); ++k)
          BOOST_CHECK(s.road.patches[k].start >= s.road.patches[k - 1].end);
      } else {
        ++top;
        BOOST_CHECK(!s.danger.present);
        BOOST_CHECK(s.road.is_nominal());
        BOOST_CHECK(s.input_events.empty());
      }
    }
  }
  BOOST_CHECK_GT(top, 0);
  BOOST_CHECK_GT(paper, 0);
  BOOST_CHECK_GT(danger, 0);
}

BOOST_AUTO_TEST_CASE(danger_keys_of_shipped_scenarios) {
  // Typed values: exact (== ) except where the loader computes (station = v0 at_time, the same
  // product here, so exact too).
  const ScenarioSpec p = load_scenario_spec(test::source_path("scenarios/danger/lowside_patch_entry_60kph.toml"));
  BOOST_CHECK_EQUAL(p.danger.expect, "lowside");
  BOOST_CHECK(!p.danger.held_out);
  BOOST_CHECK(p.road.friction == 1.0);
  BOOST_CHECK(p.road.transition == 2.0);
  BOOST_REQUIRE_EQUAL(p.road.patches.size(), 1u);
  BOOST_CHECK(p.road.patches[0].start == 100.0);
  BOOST_CHECK(p.road.patches[0].end == 200.0);
  BOOST_CHECK(p.road.patches[0].friction == 0.35);
  BOOST_CHECK(p.input_events.empty());

  const ScenarioSpec b = load_scenario_spec(test::source_path("scenarios/danger/lowside_front_brake_72kph.toml"));
  BOOST_CHECK(b.road.is_nominal());
  BOOST_REQUIRE_EQUAL(b.input_events.size(), 2u);
  const InputEvent& brake = b.input_events[0];
  BOOST_CHECK_EQUAL(brake.input, static_cast<int>(iu::tau_Bf));
  BOOST_CHECK(brake.station == units::kph_to_mps(72.0) * 6.0);
  BOOST_CHECK(brake.duration == 3.0);
  BOOST_CHECK(brake.value == 1500.0);
  BOOST_CHECK(brake.ramp == 0.05);
  BOOST_CHECK(!brake.add);
  BOOST_CHECK_EQUAL(b.input_events[1].input, static_cast<int>(iu::tau_D));
  BOOST_CHECK(b.input_events[1].value == 0.0);
}
