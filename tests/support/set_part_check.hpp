// The file checks every part of a fresh held-out danger set shares (docs/danger_history.md, the sets' protocols):
// where a part's runs live and their split, the part's table against its frozen list of names, a file's inputs
// inside the bands measured around them, the side a name states, the library's run time, and the numbers of the runs
// seen before a part, the frozen actions, and the per-file sequence and the numbers' checks the parts share. No plant
// run. Test-only: include it in a Boost.Test module. Used by the sixth to eleventh sets' part tests.
#pragma once

#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "moto/rider/scenario.hpp"
#include "scenario_inputs.hpp"
#include "set_numbers.hpp"
#include "test_paths.hpp"

namespace moto::test {

/// Where a part's files live and their split: a set seen at a look and retired from the library (the fifth to the
/// tenth: scenarios/danger_retired, tuning runs that `moto danger` runs only when asked, docs/danger.md, "Retired
/// runs"), a tuning run kept in the library (the first to fourth sets' and the runs before them: scenarios/danger),
/// or one still held out in it (the eleventh: scenarios/danger).
enum class Split { retired, tuning, held_out };

/// The path of the run called name of a part of split.
inline std::string part_run_path(Split split, const std::string& name) {
  const char* dir = split == Split::retired ? "scenarios/danger_retired/" : "scenarios/danger/";
  return test::source_path(dir + name + ".toml");
}
/// Loads the run called name of a part of split.
inline rider::Scenario load_part_run(Split split, const std::string& name) {
  return rider::load_scenario(part_run_path(split, name));
}
/// The text of the run's file (empty if unreadable: the caller's checks on it then fail).
inline std::string part_run_text(Split split, const std::string& name) {
  std::ifstream f(part_run_path(split, name));
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

/// The file's split and label: held out exactly when its part still is (a retired run was seen at its look), and the
/// label its part states (expect: "lowside", "fall", "highside", "safe"). name: the run's, for the messages.
inline void check_split(const std::string& name, const rider::Scenario& s, Split split, const char* expect) {
  BOOST_TEST(s.danger.held_out == (split == Split::held_out), name);
  BOOST_TEST(s.danger.expect == expect, name);
}

/// The names of a part's table: a map's keys, or a vector's rows' `name`.
template <class V>
std::set<std::string> table_names(const std::map<std::string, V>& table) {
  std::set<std::string> names;
  for (const auto& kv : table) names.insert(kv.first);
  return names;
}
template <class Row>
std::set<std::string> table_names(const std::vector<Row>& table) {
  std::set<std::string> names;
  for (const Row& r : table) names.insert(r.name);
  return names;
}

/// The table's names are the part's frozen list (its danger_*_set_*.hpp), and, when n is given, n of them.
constexpr std::size_t kAnyCount = static_cast<std::size_t>(-1);
inline void check_part_list(const std::set<std::string>& names, const std::set<std::string>& part, std::size_t n = kAnyCount) {
  BOOST_TEST((names == part));
  if (n != kAnyCount) BOOST_TEST(names.size() == n);
}

/// The file's value of b.key inside the band measured around it, [b.lo - slack, b.hi + slack]; returns the value.
/// slack: 0 where the band's ends are compared as written; 1e-9 where the file may sit at an end through the loader's
/// rounding (each caller says which).
inline double check_in_band(const std::string& name, const rider::Scenario& s, const InputBand& b, double slack = 0.0) {
  const double v = scenario_input(s, b.key);
  BOOST_TEST((v >= b.lo - slack && v <= b.hi + slack),
             name << ": " << input_key_name(b.key) << " " << v << " outside its measured band [" << b.lo << ", " << b.hi << "]");
  return v;
}
inline void check_in_bands(const std::string& name, const rider::Scenario& s, const std::vector<InputBand>& bands,
                           double slack = 0.0) {
  for (const InputBand& b : bands) check_in_band(name, s, b, slack);
}

/// Whether the name states the right side ("_right" at its end).
inline bool named_right(const std::string& name) {
  return name.size() > 6 && name.compare(name.size() - 6, 6, "_right") == 0;
}

/// The library's run time: 4..8 s a run (docs/danger_history.md, the sets' protocols).
inline void check_run_time(const std::string& name, const rider::Scenario& s) {
  BOOST_TEST((s.duration >= 4.0 && s.duration <= 8.0), name << ": duration " << s.duration << " s");
}

/// The file's frictions, the road's and each patch's, are 1 or written with `places` decimals, the last the part's
/// digit d (set_numbers.hpp).
inline void check_part_frictions(const std::string& name, const rider::Scenario& s, int places, int d) {
  std::vector<double> mus{s.road.friction};
  for (const auto& p : s.road.patches) mus.push_back(p.friction);
  for (double mu : mus) BOOST_TEST((mu == 1.0 || last_decimal_is(mu, places, d)), name << ": friction " << mu);
}

/// The file's actions on input i (iu index), in the order of their start stations.
inline std::vector<io::InputEvent> actions_on(const rider::Scenario& s, int i) {
  std::vector<io::InputEvent> out;
  for (const auto& a : s.input_events)
    if (a.input == i) out.push_back(a);
  std::stable_sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.station < b.station; });
  return out;
}

/// An [[input]] action as a file was frozen with: its input (iu index), at_time and duration [s], value [N m].
struct FrozenAction {
  int input;
  double at_s, duration_s;
  double value_Nm;
};
/// The file's actions are the frozen ones, in order: the same inputs, at_time and duration to 1e-9 s (the loader stores
/// the station v0 at_time; both are written to 0.05 s, so 1e-9 is rounding only), the value within torque_band of
/// |value| (the band each torque was measured at, a fraction) plus 1e-9. A file with another count ends the test case.
inline void check_frozen_actions(const std::string& name, const rider::Scenario& s, const std::vector<FrozenAction>& actions,
                                 double torque_band) {
  BOOST_TEST_REQUIRE(s.input_events.size() == actions.size(), name << ": the actions");
  for (std::size_t i = 0; i < actions.size(); ++i) {
    const io::InputEvent& a = s.input_events[i];
    const FrozenAction& x = actions[i];
    BOOST_TEST(a.input == x.input, name << ": action " << i);
    BOOST_TEST(std::abs(a.station - s.speed * x.at_s) < 1e-9, name << ": action " << i << " at " << a.station << " m");
    BOOST_TEST(std::abs(a.duration - x.duration_s) < 1e-9, name << ": action " << i << " lasts " << a.duration << " s");
    BOOST_TEST(std::abs(a.value - x.value_Nm) <= torque_band * std::abs(x.value_Nm) + 1e-9,
               name << ": action " << i << " = " << a.value << " N m, frozen " << x.value_Nm);
  }
}

/// A file's frictions other than 1: the road's and its patches'.
inline std::vector<double> frictions_other_than_1(const rider::Scenario& s) {
  std::vector<double> f;
  if (s.road.friction != 1.0) f.push_back(s.road.friction);
  for (const auto& p : s.road.patches)
    if (p.friction != 1.0) f.push_back(p.friction);
  return f;
}

/// The numbers of every run seen before a part: the files of scenarios/danger and scenarios/danger_retired outside
/// part. speeds: km/h times 1e5 (360000 v0; the eleventh set's speeds have five decimals); frictions: times 1e7 (the
/// eleventh set's have seven), each other than 1. Finer than every earlier set's numbers, so those stay distinct.
struct SeenNumbers {
  std::set<long> speeds, frictions;
  std::size_t runs = 0;
};
inline SeenNumbers seen_numbers(const std::set<std::string>& part) {
  SeenNumbers seen;
  for (const char* dir : {"scenarios/danger", "scenarios/danger_retired"})
    for (const auto& f : std::filesystem::directory_iterator(test::source_path(dir))) {
      if (f.path().extension() != ".toml" || part.count(f.path().stem().string())) continue;
      const rider::Scenario s = rider::load_scenario(f.path().string());
      ++seen.runs;
      seen.speeds.insert(std::lround(360000.0 * s.speed));
      for (const double mu : frictions_other_than_1(s)) seen.frictions.insert(std::lround(1e7 * mu));
    }
  return seen;
}

/// The run's speed and its frictions other than 1 are of the part (speed_ok on km/h, friction_ok: the part's formats)
/// and new: no seen run has them, and no other run of the part so far has its speed (part_speeds: 360000 v0 of those).
template <class SpeedOk, class FrictionOk>
void check_new_numbers(const std::string& name, const rider::Scenario& s, const SeenNumbers& seen, std::set<long>& part_speeds,
                       SpeedOk speed_ok, FrictionOk friction_ok) {
  const long v = std::lround(360000.0 * s.speed);
  BOOST_TEST(speed_ok(3.6 * s.speed), name << ": " << 3.6 * s.speed << " km/h");
  BOOST_TEST(!seen.speeds.count(v), name << ": a speed of a seen run");
  BOOST_TEST(part_speeds.insert(v).second, name << ": a speed of another run of the part");
  for (const double mu : frictions_other_than_1(s)) {
    BOOST_TEST(friction_ok(mu), name << ": friction " << mu);
    BOOST_TEST(!seen.frictions.count(std::lround(1e7 * mu)), name << ": friction " << mu << " of a seen run");
  }
}

/// The run's speed is of the part (speed_ok on km/h) and no other run of the part so far has it, compared at
/// 10^-places km/h (places: the part's speed decimals; speeds: the part's runs' so far, km/h times 10^places).
template <class SpeedOk>
void check_part_speed(const std::string& name, const rider::Scenario& s, int places, std::set<long>& speeds, SpeedOk speed_ok) {
  const double kph = s.speed * 3.6;
  BOOST_TEST(speed_ok(kph), name << ": " << kph << " km/h");
  BOOST_TEST(speeds.insert(std::lround(kph * std::pow(10.0, places))).second, name << ": a second run at " << kph << " km/h");
}
/// The same with the part's speeds written with `places` decimals, the last the part's digit d (set_numbers.hpp).
inline void check_part_speed(const std::string& name, const rider::Scenario& s, int places, int d, std::set<long>& speeds) {
  check_part_speed(name, s, places, speeds, [&](double kph) { return last_decimal_is(kph, places, d); });
}

/// The checks each file of a part starts with, on the run called name loaded from split: its split and label
/// (check_split; expect: the part's label), its speed with `places` decimals ending in the part's digit d and no other
/// run of the part at it (check_part_speed; speeds: the part's so far), and the library's run time (check_run_time).
/// The frictions' format differs between the parts: each caller checks it. Returns the run.
inline rider::Scenario check_part_file(const std::string& name, Split split, const char* expect, int places, int d,
                                       std::set<long>& speeds) {
  rider::Scenario s = load_part_run(split, name);
  check_split(name, s, split, expect);
  check_part_speed(name, s, places, d, speeds);
  check_run_time(name, s);
  return s;
}
/// The same with the part's speed format speed_ok on km/h (e.g. eighth_set_speed), compared at 10^-places km/h.
template <class SpeedOk>
rider::Scenario check_part_file(const std::string& name, Split split, const char* expect, int places, std::set<long>& speeds,
                                SpeedOk speed_ok) {
  rider::Scenario s = load_part_run(split, name);
  check_split(name, s, split, expect);
  check_part_speed(name, s, places, speeds, speed_ok);
  check_run_time(name, s);
  return s;
}

/// The run's numbers are the part's and new: its speed [km/h] with speed_places decimals and its frictions other than
/// 1 with friction_places, the last of each the part's digit d, none of them a seen run's and no other run of the part
/// so far at its speed (check_new_numbers; part_speeds: 360000 v0 of those), and its road's and patches' frictions 1
/// or in the part's digits (check_part_frictions).
inline void check_new_part_numbers(const std::string& name, const rider::Scenario& s, const SeenNumbers& seen, std::set<long>& part_speeds,
                                   int speed_places, int friction_places, int d) {
  check_new_numbers(
      name, s, seen, part_speeds, [&](double kph) { return last_decimal_is(kph, speed_places, d); },
      [&](double mu) { return last_decimal_is(mu, friction_places, d); });
  check_part_frictions(name, s, friction_places, d);
}

/// The checks each file of a part with new numbers starts with, on the run called name loaded from split: its split
/// and label (check_split; expect: the part's label), its numbers the part's and new (check_new_part_numbers), and the
/// library's run time (check_run_time). Returns the run.
inline rider::Scenario check_part_file_new(const std::string& name, Split split, const char* expect, const SeenNumbers& seen,
                                           std::set<long>& part_speeds, int speed_places, int friction_places, int d) {
  rider::Scenario s = load_part_run(split, name);
  check_split(name, s, split, expect);
  check_new_part_numbers(name, s, seen, part_speeds, speed_places, friction_places, d);
  check_run_time(name, s);
  return s;
}

/// A part's numbers are new (docs/danger_history.md, the sets' protocols): at least min_seen runs seen before the part
/// (seen_numbers(part): every file of scenarios/danger and scenarios/danger_retired outside it, at its resolutions), and
/// each run called in names, loaded from split, has a speed and frictions of the part and new (check_new_numbers with
/// speed_ok on km/h and friction_ok); when written_places > 0, its road's and patches' frictions are also 1 or written
/// with written_places decimals ending in written_digit (check_part_frictions).
template <class SpeedOk, class FrictionOk>
void check_numbers_are_new(const std::set<std::string>& names, const std::set<std::string>& part, Split split, std::size_t min_seen,
                           SpeedOk speed_ok, FrictionOk friction_ok, int written_places = 0, int written_digit = 0) {
  const SeenNumbers seen = seen_numbers(part);
  BOOST_TEST(seen.runs >= min_seen);
  std::set<long> part_speeds;
  for (const std::string& name : names) {
    const rider::Scenario s = load_part_run(split, name);
    check_new_numbers(name, s, seen, part_speeds, speed_ok, friction_ok);
    if (written_places > 0) check_part_frictions(name, s, written_places, written_digit);
  }
}
/// The same for a part whose speeds have speed_places decimals and frictions other than 1 friction_places, the last of
/// each its digit d, the road's and patches' frictions checked too (check_part_frictions with friction_places, d).
inline void check_numbers_are_new(const std::set<std::string>& names, const std::set<std::string>& part, Split split,
                                  std::size_t min_seen, int speed_places, int friction_places, int d) {
  check_numbers_are_new(
      names, part, split, min_seen, [&](double kph) { return last_decimal_is(kph, speed_places, d); },
      [&](double mu) { return last_decimal_is(mu, friction_places, d); }, friction_places, d);
}

/// No seen run has a number of the part (the part's runs, loaded from split, against seen_numbers(part), at its
/// resolutions: 1e-5 km/h and 1e-7), and at least min_seen runs were seen. The part's own formats are checked apart.
inline void check_numbers_unseen(const std::set<std::string>& part, Split split, std::size_t min_seen) {
  const SeenNumbers seen = seen_numbers(part);
  BOOST_TEST(seen.runs >= min_seen);
  for (const std::string& name : part) {
    const rider::Scenario s = load_part_run(split, name);
    BOOST_TEST(!seen.speeds.count(std::lround(360000.0 * s.speed)), name << ": a speed of a seen run");
    for (const double mu : frictions_other_than_1(s))
      BOOST_TEST(!seen.frictions.count(std::lround(1e7 * mu)), name << ": friction " << mu << " of a seen run");
  }
}

/// Each of the file's inputs that scenario_inputs.hpp has no key for (a part's own: b.key, read by read(s, b.key))
/// inside the band measured around it, [b.lo - slack, b.hi + slack] (slack as check_in_band's: each caller says which).
template <class OwnBand, class Read>
void check_own_bands(const std::string& name, const rider::Scenario& s, const std::vector<OwnBand>& own, Read read, double slack) {
  for (const OwnBand& b : own) {
    const double v = read(s, b.key);
    BOOST_TEST((v >= b.lo - slack && v <= b.hi + slack),
               name << ": own input " << static_cast<int>(b.key) << " = " << v << " outside [" << b.lo << ", " << b.hi << "]");
  }
}

/// The side the name states on a straight or a steady turn: side 0 a straight and no "_right"; side +1 (leaning right)
/// or -1 a turn to the name's side ("_right": direction -1 and side +1, docs/scenario_file.md; else direction +1, side -1).
inline void check_straight_or_turn_side(const std::string& name, const rider::Scenario& s, int side) {
  const bool right = named_right(name);
  if (side == 0)
    BOOST_TEST((s.type == io::ManoeuvreType::straight && !right), name << ": not a straight");
  else
    BOOST_TEST((s.type == io::ManoeuvreType::turn && s.turn.direction == (right ? -1 : 1) && side == (right ? 1 : -1)), name << ": the turn's side");
}

}  // namespace moto::test
