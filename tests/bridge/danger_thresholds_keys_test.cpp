// The thresholds reader and the candidate keys FS (`fall_needs_stops_beyond_impact`, [roll]) and H
// (`class_hold`, [timing]), RL (`rear_lock_lean_deg`, [roll]), LO (`rear_lock_onset_lean_deg`, [roll]), SC
// (`slow_capsize_speed`, [roll]; `slow_capsize_latency`, [timing]), FL (`fall_lean_follow`, [roll]) and LS
// (`rear_lock_onset_imbalance_deg`, [roll]), CL (`highside_hold`, [timing]) (docs/danger.md, "Thresholds file"): absent
// from the shipped file (all but SC's, adopted at the ninth look, and FL's, LO's and LS's, adopted at the tenth),
// they read as off; present, each lands in its field with its value. The refusals are the cli_danger_thresholds_*
// tests'; the monitor's use of the fields is monitor_test's. The candidate files of data/danger/exploratory/ are
// checked to be the shipped file (as judged) plus their keys, FW2's (FS alone) among them.
#define BOOST_TEST_MODULE danger_thresholds_keys_test
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "moto/danger/thresholds_loader.hpp"
#include "test_paths.hpp"

using namespace moto;

namespace {
std::string shipped_text() {
  std::ifstream in(test::source_path("data/danger/thresholds.toml"));
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
// The shipped text with `line` inserted right after the header of `table` (e.g. "[timing]").
std::string with_line(std::string text, const std::string& table, const std::string& line) {
  const std::size_t at = text.find("\n" + table + "\n");
  BOOST_REQUIRE(at != std::string::npos);
  return text.insert(at + table.size() + 2, line + "\n");
}
// The text without the line that sets `key` (a key the shipped file sets, to be set again by with_line).
std::string without_key(std::string text, const std::string& key) {
  const std::size_t at = text.find("\n" + key + " ");
  BOOST_REQUIRE(at != std::string::npos);
  return text.erase(at + 1, text.find('\n', at + 1) - at);
}
// The shipped text as the candidates FW2 and CL were judged against it at the eleventh look: without FS's key,
// adopted at that look (docs/danger_history.md, "The eleventh fresh set's look").
std::string shipped_text_before_eleventh() { return without_key(shipped_text(), "fall_needs_stops_beyond_impact"); }
// The shipped text as the candidates FL and LS were judged against it at the tenth look: also without FL's, LO's and
// LS's keys, adopted at that look (docs/danger_history.md, "The tenth fresh set's look").
std::string shipped_text_before_tenth() {
  return without_key(without_key(without_key(shipped_text_before_eleventh(), "rear_lock_onset_lean_deg"),
                                 "rear_lock_onset_imbalance_deg"),
                     "fall_lean_follow");
}
// The shipped text as the candidates LO and SG were judged against it at the ninth look: also without SC's two
// keys, adopted at that look (docs/danger_history.md, "The ninth fresh set's look").
std::string shipped_text_before_sc() {
  return without_key(without_key(shipped_text_before_tenth(), "slow_capsize_speed"), "slow_capsize_latency");
}
danger::DangerThresholds load_text(const std::string& text, const std::string& name) {
  const std::filesystem::path p = std::filesystem::temp_directory_path() / name;
  std::ofstream(p) << text;
  const danger::DangerThresholds t = danger::load_thresholds(p.string());
  std::filesystem::remove(p);
  return t;
}
}  // namespace

BOOST_AUTO_TEST_CASE(absent_keys_read_as_off) {
  const danger::DangerThresholds t = danger::load_thresholds(test::source_path("data/danger/thresholds.toml"));
  BOOST_TEST(t.class_hold == 0.0);  // 0: off (the monitor's H needs class_hold > 0)
  BOOST_TEST(t.rear_lock_lean == 0.0);  // 0: off (RL needs rear_lock_lean > 0)
  // FL's, LO's and LS's keys taken out of the shipped file (as before the tenth look): off
  const danger::DangerThresholds b = load_text(shipped_text_before_tenth(), "moto_danger_thresholds_off_test.toml");
  BOOST_TEST(b.rear_lock_onset_lean == 0.0);  // 0: off (LO needs rear_lock_onset_lean > 0)
  BOOST_TEST(b.fall_lean_follow == 0.0);  // 0: off (FL needs fall_lean_follow > 0)
  BOOST_TEST(b.rear_lock_onset_imbalance == -90.0 * 3.14159265358979323846 / 180.0, boost::test_tools::tolerance(1e-15));  // -90 deg: off (LS)
  BOOST_TEST(!b.fall_needs_stops_beyond_impact);  // FS's key out too (as before the eleventh look): false, off

  // SC, adopted at the ninth look (docs/danger_history.md, "The ninth fresh set's look"): on in the shipped file.
  BOOST_TEST(t.slow_capsize_speed == 6.7);  // m/s
  BOOST_TEST(t.slow_capsize_latency == 0.25);  // s
  // FL, LO and LS, adopted at the tenth look (docs/danger_history.md, "The tenth fresh set's look"): on.
  BOOST_TEST(t.fall_lean_follow == 0.5);  // a fraction
  BOOST_TEST(t.rear_lock_onset_lean == 36.0 * 3.14159265358979323846 / 180.0, boost::test_tools::tolerance(1e-15));  // deg -> rad
  BOOST_TEST(t.rear_lock_onset_imbalance == 0.0);  // 0 deg: on (off is -90)
  // FS, adopted at the eleventh look (docs/danger_history.md, "The eleventh fresh set's look"): on.
  BOOST_TEST(t.fall_needs_stops_beyond_impact);
}

// The tenth look's union file (data/danger/exploratory/thresholds_fl_ls.toml, judged at the look and adopted) is
// the shipped file as judged there with FL's, LO's and LS's keys: its text without its three header lines and
// the keys' lines is that text, and its three keys read as the shipped file's.
BOOST_AUTO_TEST_CASE(the_union_file_is_the_shipped_file_as_adopted) {
  const std::string path = test::source_path("data/danger/exploratory/thresholds_fl_ls.toml");
  std::ifstream in(path);
  std::string line, rest;
  int header = 0, keys = 0;
  while (std::getline(in, line)) {
    if (header < 3) {
      BOOST_TEST(line.rfind("#", 0) == 0);  // the union's own header: comment lines
      ++header;
      continue;
    }
    if (line.rfind("rear_lock_onset_lean_deg = ", 0) == 0 || line.rfind("rear_lock_onset_imbalance_deg = ", 0) == 0 ||
        line.rfind("fall_lean_follow = ", 0) == 0) {
      ++keys;
      continue;
    }
    rest += line + "\n";
  }
  BOOST_TEST(keys == 3);
  BOOST_TEST(rest == shipped_text_before_tenth());
  const danger::DangerThresholds u = danger::load_thresholds(path);
  const danger::DangerThresholds s = danger::load_thresholds(test::source_path("data/danger/thresholds.toml"));
  BOOST_TEST(u.fall_lean_follow == s.fall_lean_follow);
  BOOST_TEST(u.rear_lock_onset_lean == s.rear_lock_onset_lean);
  BOOST_TEST(u.rear_lock_onset_imbalance == s.rear_lock_onset_imbalance);
}

// SC's two keys, each in its own table, land in their fields (SI units: no conversion); the candidate
// file data/danger/exploratory/thresholds_slow_fall.toml, judged at the ninth look and adopted, holds the
// shipped file's values.
BOOST_AUTO_TEST_CASE(slow_capsize_keys_land_in_their_fields) {
  std::string text = with_line(shipped_text_before_sc(), "[roll]", "slow_capsize_speed = 7.5");
  text = with_line(text, "[timing]", "slow_capsize_latency = 0.35");
  const danger::DangerThresholds t = load_text(text, "moto_danger_thresholds_sc_test.toml");
  BOOST_TEST(t.slow_capsize_speed == 7.5);
  BOOST_TEST(t.slow_capsize_latency == 0.35);
  const danger::DangerThresholds c =
      danger::load_thresholds(test::source_path("data/danger/exploratory/thresholds_slow_fall.toml"));
  const danger::DangerThresholds s = danger::load_thresholds(test::source_path("data/danger/thresholds.toml"));
  BOOST_TEST(c.slow_capsize_speed == 6.7);  // the candidate's values (docs/danger.md, "Warnings", SC)
  BOOST_TEST(c.slow_capsize_latency == 0.25);
  BOOST_TEST(c.fall_turn_latency == s.fall_turn_latency);  // the shipped values otherwise
  BOOST_TEST(c.fall_stop_imbalance == s.fall_stop_imbalance);
  BOOST_TEST(c.rear_lock_lean == 0.0);
  BOOST_TEST(s.slow_capsize_speed == c.slow_capsize_speed);  // adopted: the shipped file holds the candidate's keys
  BOOST_TEST(s.slow_capsize_latency == c.slow_capsize_latency);
}

BOOST_AUTO_TEST_CASE(present_keys_land_in_their_fields) {
  std::string text = with_line(shipped_text_before_tenth(), "[roll]", "fall_needs_stops_beyond_impact = true");
  text = with_line(text, "[timing]", "class_hold = 1.5");
  text = with_line(text, "[roll]", "rear_lock_lean_deg = 50.0");
  text = with_line(text, "[roll]", "rear_lock_onset_lean_deg = 36.0");
  text = with_line(text, "[roll]", "fall_lean_follow = 0.35");

  text = with_line(text, "[roll]", "rear_lock_onset_imbalance_deg = -5.0");
  const danger::DangerThresholds t = load_text(text, "moto_danger_thresholds_keys_test.toml");
  BOOST_TEST(t.fall_lean_follow == 0.35);  // a fraction: no conversion
  BOOST_TEST(t.fall_needs_stops_beyond_impact);
  BOOST_TEST(t.class_hold == 1.5);
  BOOST_TEST(t.rear_lock_lean == 50.0 * 3.14159265358979323846 / 180.0, boost::test_tools::tolerance(1e-15));  // deg -> rad
  BOOST_TEST(t.rear_lock_onset_lean == 36.0 * 3.14159265358979323846 / 180.0, boost::test_tools::tolerance(1e-15));  // deg -> rad
  BOOST_TEST(t.rear_lock_onset_imbalance == -5.0 * 3.14159265358979323846 / 180.0, boost::test_tools::tolerance(1e-15));  // deg -> rad
  // The other fields as the shipped file's: the keys add, they move nothing else.
  const danger::DangerThresholds s = danger::load_thresholds(test::source_path("data/danger/thresholds.toml"));
  BOOST_TEST(t.front_slide_roll_rate == s.front_slide_roll_rate);
  BOOST_TEST(t.release == s.release);
}

// The ranges' closed ends are read, not refused (docs/danger.md, "Warnings"): LS at -90 deg (off) with LO
// and alone, LS at 60 deg with LO, FL at 1. An open range at either end would refuse a documented value.
BOOST_AUTO_TEST_CASE(the_candidate_ranges_closed_ends_are_accepted) {
  const double deg = 3.14159265358979323846 / 180.0;  // [rad/deg]
  struct Case {
    const char* lean;       // rear_lock_onset_lean_deg's line, "" for absent
    const char* imbalance;  // rear_lock_onset_imbalance_deg's line
    double want;            // [deg] the imbalance read
  };
  const Case cases[] = {{"rear_lock_onset_lean_deg = 36.0", "rear_lock_onset_imbalance_deg = -90.0", -90.0},
                        {"", "rear_lock_onset_imbalance_deg = -90.0", -90.0},
                        {"rear_lock_onset_lean_deg = 36.0", "rear_lock_onset_imbalance_deg = 60.0", 60.0}};
  for (const Case& cs : cases) {
    std::string text = shipped_text_before_tenth();
    if (*cs.lean) text = with_line(text, "[roll]", cs.lean);
    text = with_line(text, "[roll]", cs.imbalance);
    const danger::DangerThresholds t = load_text(text, "moto_danger_thresholds_ends_test.toml");
    BOOST_TEST(t.rear_lock_onset_imbalance == cs.want * deg, boost::test_tools::tolerance(1e-15));  // deg -> rad
  }
  const danger::DangerThresholds f =
      load_text(with_line(shipped_text_before_tenth(), "[roll]", "fall_lean_follow = 1.0"), "moto_danger_thresholds_ends_test.toml");
  BOOST_TEST(f.fall_lean_follow == 1.0);  // a fraction: no conversion
}

// The LO candidate file (data/danger/exploratory/thresholds_lock_onset.toml, docs/danger.md "Warnings") is the
// shipped file as judged at the ninth look (without SC's keys, adopted there) with one key added: its text
// without its header's comment lines and the key's line is that text, and the key reads 36 deg.
BOOST_AUTO_TEST_CASE(the_lo_candidate_file_is_the_shipped_file_plus_its_key) {
  const std::string path = test::source_path("data/danger/exploratory/thresholds_lock_onset.toml");
  std::ifstream in(path);
  std::string line, rest;
  bool header = true;
  int keys = 0;
  while (std::getline(in, line)) {
    if (header && line.rfind("# The candidate LO", 0) == 0) continue;
    if (header && (line.rfind("# onset lean", 0) == 0 || line.rfind("# not adopted", 0) == 0 || line == "#")) continue;
    header = false;
    if (line.rfind("rear_lock_onset_lean_deg = ", 0) == 0) {
      ++keys;
      continue;
    }
    rest += line + "\n";
  }
  BOOST_TEST(keys == 1);
  BOOST_TEST(rest == shipped_text_before_sc());
  const danger::DangerThresholds t = danger::load_thresholds(path);
  BOOST_TEST(t.rear_lock_onset_lean == 36.0 * 3.14159265358979323846 / 180.0, boost::test_tools::tolerance(1e-15));  // deg -> rad
}

// The LS candidate file (data/danger/exploratory/thresholds_steep_lock.toml, docs/danger.md "Warnings") is the
// shipped file as judged at the tenth look with two keys added (LO's and LS's): its text without its header's five
// comment lines and the keys' lines is that text, LO reads 36 deg and LS 0 deg.
BOOST_AUTO_TEST_CASE(the_ls_candidate_file_is_the_shipped_file_plus_its_keys) {
  const std::string path = test::source_path("data/danger/exploratory/thresholds_steep_lock.toml");
  std::ifstream in(path);
  std::string line, rest;
  int header = 0, keys = 0;
  while (std::getline(in, line)) {
    if (header < 5 && line.rfind("#", 0) == 0) {
      ++header;
      continue;
    }
    header = 5;
    if (line.rfind("rear_lock_onset_lean_deg = ", 0) == 0 || line.rfind("rear_lock_onset_imbalance_deg = ", 0) == 0) {
      ++keys;
      continue;
    }
    rest += line + "\n";
  }
  BOOST_TEST(keys == 2);
  BOOST_TEST(rest == shipped_text_before_tenth());
  const danger::DangerThresholds t = danger::load_thresholds(path);
  BOOST_TEST(t.rear_lock_onset_lean == 36.0 * 3.14159265358979323846 / 180.0, boost::test_tools::tolerance(1e-15));  // deg -> rad
  BOOST_TEST(t.rear_lock_onset_imbalance == 0.0);
}

// The SG candidate file (data/danger/exploratory/thresholds_slip_gate.toml, docs/danger.md "Warnings") is the
// shipped file as judged at the ninth look (without SC's keys) with one value changed and no key added: its
// text without its header's comment lines and with the slip_min_speed line replaced by the shipped one is that
// text, and the gate reads 2.5 m/s (the shipped 1.26 m/s).
BOOST_AUTO_TEST_CASE(the_sg_candidate_file_is_the_shipped_file_with_its_gate) {
  const std::string path = test::source_path("data/danger/exploratory/thresholds_slip_gate.toml");
  const std::string shipped = shipped_text_before_sc();
  const std::size_t at = shipped.find("\nslip_min_speed = ");
  BOOST_REQUIRE(at != std::string::npos);
  const std::string shipped_line = shipped.substr(at + 1, shipped.find('\n', at + 1) - at - 1);
  const std::string first = shipped.substr(0, shipped.find('\n'));  // the shipped file's first line
  std::ifstream in(path);
  std::string line, rest;
  bool header = true;  // the candidate's own comment lines before the shipped text
  int gates = 0;
  while (std::getline(in, line)) {
    if (header && line != first) continue;
    header = false;
    if (line.rfind("slip_min_speed = ", 0) == 0) {
      ++gates;
      line = shipped_line;
    }
    rest += line + "\n";
  }
  BOOST_TEST(gates == 1);
  BOOST_TEST(rest == shipped);
  const danger::DangerThresholds t = danger::load_thresholds(path);
  const danger::DangerThresholds s = danger::load_thresholds(test::source_path("data/danger/thresholds.toml"));
  BOOST_TEST(t.slip_min_speed == 2.5);
  BOOST_TEST(s.slip_min_speed == 1.26);
}

// The FL candidate file (data/danger/exploratory/thresholds_false_warnings.toml, docs/danger.md "Warnings") is
// the shipped file as judged at the tenth look with one key added after the existing ones of [roll]: its text
// without its header's comment lines (before the shipped file's first line) and the key's line is that text, and
// the key reads its value.
BOOST_AUTO_TEST_CASE(the_fl_candidate_file_is_the_shipped_file_plus_its_key) {
  const std::string path = test::source_path("data/danger/exploratory/thresholds_false_warnings.toml");
  const std::string shipped = shipped_text_before_tenth();
  const std::string first = shipped.substr(0, shipped.find('\n'));
  std::ifstream in(path);
  std::string line, rest;
  bool header = true;
  int keys = 0;
  double value = -1.0;
  while (std::getline(in, line)) {
    if (header && line != first) continue;
    header = false;
    if (line.rfind("fall_lean_follow = ", 0) == 0) {
      ++keys;
      value = std::stod(line.substr(19));
      continue;
    }
    rest += line + "\n";
  }
  BOOST_TEST(keys == 1);
  BOOST_TEST(rest == shipped);
  const danger::DangerThresholds t = danger::load_thresholds(path);
  BOOST_TEST(t.fall_lean_follow == value);
  BOOST_TEST(value > 0.0);
}

namespace {
/// A candidate file read against the shipped one: its lines from the shipped file's first line on (its own header
/// of comment lines before that skipped), those starting with one of keys (each "name = ") set apart.
struct CandidateText {
  std::string rest;                          // the other lines, each with its '\n'
  std::map<std::string, std::string> lines;  // key -> its whole line
  std::map<std::string, int> count;          // key -> how many lines start with it
};
CandidateText candidate_text(const std::string& path, const std::vector<std::string>& keys) {
  const std::string shipped = shipped_text_before_eleventh();
  const std::string first = shipped.substr(0, shipped.find('\n'));
  std::ifstream in(path);
  std::string line;
  bool header = true;
  CandidateText c;
  while (std::getline(in, line)) {
    if (header && line != first) continue;
    header = false;
    const auto k = std::find_if(keys.begin(), keys.end(), [&](const std::string& key) { return line.rfind(key, 0) == 0; });
    if (k == keys.end()) {
      c.rest += line + "\n";
    } else {
      ++c.count[*k];
      c.lines[*k] = line;
    }
  }
  return c;
}
}  // namespace

// The FW2 candidate file (data/danger/exploratory/thresholds_fw2.toml, docs/danger_history.md "The tuning runs' last
// false warnings"; adopted at the eleventh look) is the shipped file as judged there with FS's key added after the
// existing ones of [roll]: its text without its header's comment lines (before the shipped file's first line) and
// the key's line is that text, the key's value is `true`, and the file reads FS on, as the shipped file now does.
BOOST_AUTO_TEST_CASE(the_fw2_candidate_file_is_the_shipped_file_plus_fs) {
  const std::string path = test::source_path("data/danger/exploratory/thresholds_fw2.toml");
  const std::string key = "fall_needs_stops_beyond_impact = ";
  const CandidateText c = candidate_text(path, {key});
  BOOST_TEST(c.count.at(key) == 1);
  const std::string& line = c.lines.at(key);
  BOOST_TEST(line.substr(key.size(), line.find(' ', key.size()) - key.size()) == "true");
  BOOST_TEST(c.rest == shipped_text_before_eleventh());
  const danger::DangerThresholds t = danger::load_thresholds(path);
  BOOST_TEST(t.fall_needs_stops_beyond_impact);
  BOOST_TEST(danger::load_thresholds(test::source_path("data/danger/thresholds.toml")).fall_needs_stops_beyond_impact);
  BOOST_TEST(!load_text(shipped_text_before_eleventh(), "moto_danger_thresholds_fs_off_test.toml").fall_needs_stops_beyond_impact);
}

// The union of the candidates FW2 and CL (data/danger/exploratory/thresholds_fw2_cl.toml, for the eleventh look's rule:
// docs/danger_history.md, "How the eleventh look's candidates will be judged"): the shipped file with both keys, each
// line byte for byte its candidate file's, the rest the shipped text; it reads as the shipped file with FS on and
// highside_hold 0.5 s, nothing else moved.
BOOST_AUTO_TEST_CASE(the_fw2_cl_union_file_is_the_shipped_file_plus_both_candidates_lines) {
  const std::string fs = "fall_needs_stops_beyond_impact = ", cl = "highside_hold = ";
  const CandidateText u = candidate_text(test::source_path("data/danger/exploratory/thresholds_fw2_cl.toml"), {fs, cl});
  const CandidateText f = candidate_text(test::source_path("data/danger/exploratory/thresholds_fw2.toml"), {fs});
  const CandidateText h = candidate_text(test::source_path("data/danger/exploratory/thresholds_cl.toml"), {cl});
  BOOST_TEST(u.count.at(fs) == 1);
  BOOST_TEST(u.count.at(cl) == 1);
  BOOST_TEST(u.lines.at(fs) == f.lines.at(fs));
  BOOST_TEST(u.lines.at(cl) == h.lines.at(cl));
  BOOST_TEST(u.rest == shipped_text_before_eleventh());
  const danger::DangerThresholds t = danger::load_thresholds(test::source_path("data/danger/exploratory/thresholds_fw2_cl.toml"));
  BOOST_TEST(t.fall_needs_stops_beyond_impact);
  BOOST_TEST(t.highside_hold == 0.5);  // s
}

// CL (`highside_hold`, [timing]; docs/danger.md "Warnings", a candidate): absent from the shipped file, it reads
// as 0 (off); present, it lands in its field in seconds, the range's closed ends (0, 10 s) read, not refused.
// The candidate file data/danger/exploratory/thresholds_cl.toml is the shipped file with that one key added:
// its text without its header's four comment lines and the key's line is the shipped text, and the key reads
// 0.5 s.
BOOST_AUTO_TEST_CASE(cl_highside_hold_lands_in_its_field_and_the_cl_file_is_the_shipped_file_plus_it) {
  const danger::DangerThresholds s = danger::load_thresholds(test::source_path("data/danger/thresholds.toml"));
  BOOST_TEST(s.highside_hold == 0.0);  // 0: off (CL needs highside_hold > 0)
  for (double v : {0.0, 0.75, 10.0}) {
    const danger::DangerThresholds t = load_text(
        with_line(shipped_text(), "[timing]", "highside_hold = " + std::to_string(v)), "moto_danger_thresholds_cl_test.toml");
    BOOST_TEST(t.highside_hold == v);  // s: no conversion
    BOOST_TEST(t.release == s.release);  // the key adds, it moves nothing else
    BOOST_TEST(t.class_hold == s.class_hold);
  }
  const std::string path = test::source_path("data/danger/exploratory/thresholds_cl.toml");
  std::ifstream in(path);
  std::string line, rest;
  int header = 0, keys = 0;
  while (std::getline(in, line)) {
    if (header < 4) {
      BOOST_TEST(line.rfind("#", 0) == 0);  // the candidate's own header: comment lines
      ++header;
      continue;
    }
    if (line.rfind("highside_hold = ", 0) == 0) {
      ++keys;
      continue;
    }
    rest += line + "\n";
  }
  BOOST_TEST(keys == 1);
  BOOST_TEST(rest == shipped_text_before_eleventh());  // the shipped file as CL was judged against it
  const danger::DangerThresholds c = danger::load_thresholds(path);
  BOOST_TEST(c.highside_hold == 0.5);  // s
}
