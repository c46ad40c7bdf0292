// Tests of estimator/io/src/augmentation_loader.cpp and augmented_gain_io.cpp: the versioned
// augmentation file (unknown keys and kinds refused) and the augmented gains JSON round trip.
#define BOOST_TEST_MODULE augmentation_io_test
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "moto/estimator/observer/augmented_observer.hpp"
#include "moto/estimator/observer/augmented_tv_observer.hpp"
#include "moto/io/augmentation_loader.hpp"
#include "moto/io/augmented_gain_io.hpp"
#include "moto/io/gain_header.hpp"
#include "moto/io/sensor_loader.hpp"
#include "test_paths.hpp"
#include "vehicles.hpp"

using namespace moto;

namespace {

const std::string kGood = R"(
[augmentation]
version = 1
name = "t"
[[disturbance]]
kind = "resistance_total"
process_weight = 10.0
[[disturbance]]
kind = "gyro_bias_z"
process_weight = 1e-8
time_constant = 100.0
)";

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

void expect_refusal(const std::string& text, const std::string& key) {
  try {
    (void)io::load_augmentation_from_string(text, "bad.toml");
    BOOST_ERROR("accepted a bad augmentation file (expected a refusal naming " << key << ")");
  } catch (const InputError& e) {
    const std::string what = e.what();
    BOOST_TEST_MESSAGE("refusal: " << what);
    BOOST_CHECK_MESSAGE(contains(what, "bad.toml") && contains(what, key), "message lacks file or key: " << what);
    BOOST_CHECK_MESSAGE(!contains(what, "\n"), "message is not one line: " << what);
  }
}

/// The gains JSON `bad` (serialized) must be refused as "bad.json: <key>: ..." on one line; with
/// `found` non-empty, the message must also print the value found ("found <found>").
void expect_gain_refusal(const nlohmann::json& bad, const std::string& key, const std::string& found = "") {
  try {
    (void)io::parse_augmented_gain_json(bad.dump(2), "bad.json");
    BOOST_ERROR("a bad " << key << " must be refused");
  } catch (const InputError& e) {
    BOOST_TEST_MESSAGE("refusal: " << e.what());
    BOOST_TEST(contains(e.what(), "bad.json: " + key + ": "), e.what());
    BOOST_TEST(!contains(e.what(), "\n"));
    if (!found.empty()) BOOST_TEST(contains(e.what(), "found " + found), e.what());
  }
}

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto pos = s.find(from);
  BOOST_REQUIRE(pos != std::string::npos);
  return s.replace(pos, from.size(), to);
}

}  // namespace

BOOST_AUTO_TEST_CASE(loads_kinds_weights_and_time_constants) {
  const obs::Augmentation a = io::load_augmentation_from_string(kGood, "good.toml");
  BOOST_TEST(a.name == "t");
  BOOST_REQUIRE(a.size() == 2);
  BOOST_TEST(std::string(obs::to_string(a.states[0].kind)) == "resistance_total");
  BOOST_TEST(a.states[0].time_constant == 0.0);  // absent: random walk
  BOOST_TEST(a.states[0].process_weight == 10.0);
  BOOST_TEST(std::string(obs::to_string(a.states[1].kind)) == "gyro_bias_z");
  BOOST_TEST(a.states[1].time_constant == 100.0);
}

BOOST_AUTO_TEST_CASE(refuses_unknown_keys_kinds_versions_and_bad_values) {
  expect_refusal(kGood + "colour = 1\n", "colour");
  expect_refusal(replace(kGood, "time_constant = 100.0", "tau = 100.0"), "tau");
  expect_refusal(replace(kGood, "version = 1", "version = 2"), "augmentation.version");
  expect_refusal(replace(kGood, "\"gyro_bias_z\"", "\"gyro_bias_w\""), "kind");
  expect_refusal(replace(kGood, "\"gyro_bias_z\"", "\"resistance_total\""), "kind");
  expect_refusal(replace(kGood, "process_weight = 10.0", "process_weight = 0.0"), "process_weight");
  expect_refusal(replace(kGood, "time_constant = 100.0", "time_constant = -1.0"), "time_constant");
  // prior_std: > 0, and on every disturbance or on none.
  expect_refusal(replace(kGood, "time_constant = 100.0", "prior_std = 0.01"), "prior_std");
  expect_refusal(replace(replace(kGood, "process_weight = 10.0", "process_weight = 10.0\nprior_std = 0.0"),
                         "time_constant = 100.0", "prior_std = 0.01"), "prior_std");
}

BOOST_AUTO_TEST_CASE(prior_std_is_read_on_every_disturbance) {
  const obs::Augmentation none = io::load_augmentation_from_string(kGood, "good.toml");
  BOOST_TEST(!none.has_prior());  // absent: the steady gain
  const obs::Augmentation a = io::load_augmentation_from_string(
      replace(replace(kGood, "process_weight = 10.0", "process_weight = 10.0\nprior_std = 30.0"), "time_constant = 100.0",
              "prior_std = 0.01"),
      "prior.toml");
  BOOST_TEST(a.has_prior());
  BOOST_TEST(a.states[0].prior_std == 30.0);
  BOOST_TEST(a.states[1].prior_std == 0.01);
}

BOOST_AUTO_TEST_CASE(every_data_file_loads) {
  for (const char* f : {"paper_aug.toml", "imu_aug.toml", "imu_aug_adaptive.toml"}) {
    const obs::Augmentation a = io::load_augmentation(test::source_path(std::string("data/augmentation/") + f));
    BOOST_TEST(a.size() > 0);
  }
}

BOOST_AUTO_TEST_CASE(gains_json_round_trip_is_bit_exact) {
  // load(write(d)) must reproduce every matrix bit for bit (shortest round-trip doubles), so the
  // discrete runtime built from the file steps exactly as the one built from the design.
  const VehicleParams& p = test::gsxr1000();
  const SensorSet set = io::load_sensor_set(test::source_path("data/sensors/imu.toml"));
  const obs::Augmentation aug = io::load_augmentation(test::source_path("data/augmentation/imu_aug.toml"));
  const obs::AugmentedDesign d = obs::design_augmented(p, obs::design_observer(p, ModelConfig{}, set, 80 / 3.6), aug);
  const std::string text = io::augmented_gain_json(d);
  const obs::AugmentedDesign r = io::parse_augmented_gain_json(text, "round.json");
  // (The text is not compared: the base design's full observability report is not restored.)
  BOOST_TEST((r.base.G.array() == d.base.G.array()).all());
  BOOST_TEST((r.base.y_star.array() == d.base.y_star.array()).all());
  BOOST_TEST((r.model.A.array() == d.model.A.array()).all());
  BOOST_TEST((r.model.C.array() == d.model.C.array()).all());
  BOOST_TEST((r.G.array() == d.G.array()).all());
  BOOST_TEST((r.L.array() == d.L.array()).all());
  BOOST_TEST((r.Ad.array() == d.Ad.array()).all());
  // The time-varying runtime's data (augmented_tv_observer.hpp): Qd, Rd, P, the decoupled states, prior_std.
  BOOST_TEST((r.Qd.array() == d.Qd.array()).all());
  BOOST_TEST((r.Rd.array() == d.Rd.array()).all());
  BOOST_TEST((r.P.array() == d.P.array()).all());
  BOOST_TEST(r.observability.decoupled == d.observability.decoupled);
  BOOST_TEST(r.augmentation.has_prior());  // imu_aug.toml gives prior_std
  for (int i = 0; i < aug.size(); ++i)
    BOOST_TEST(r.augmentation.states[static_cast<std::size_t>(i)].prior_std == aug.states[static_cast<std::size_t>(i)].prior_std);
  BOOST_REQUIRE(r.augmentation.size() == aug.size());
  for (int i = 0; i < aug.size(); ++i) BOOST_TEST(std::string(obs::to_string(r.augmentation.states[static_cast<std::size_t>(i)].kind)) == obs::to_string(aug.states[static_cast<std::size_t>(i)].kind));
  obs::AugmentedDiscreteObserver a(d), b(r);
  Eigen::VectorXd y = d.base.y_star;
  y(0) += 0.1;
  a.reset(d.base.X_star);
  b.reset(r.base.X_star);
  for (int k = 0; k < 10; ++k) {
    const obs::SensorSample smp{k * d.dt, d.base.u_star, y};
    const State& xa = a.update(smp);
    const State& xb = b.update(smp);
    BOOST_TEST((xa.array() == xb.array()).all());
  }
  BOOST_TEST((a.disturbances().array() == b.disturbances().array()).all());
  obs::AugmentedTimeVaryingObserver ta({d}), tb({r});  // the time-varying runtime from the file
  ta.reset(d.base.X_star);
  tb.reset(r.base.X_star);
  for (int k = 0; k < 10; ++k) {
    const obs::SensorSample smp{k * d.dt, d.base.u_star, y};
    const State& xa = ta.update(smp);
    const State& xb = tb.update(smp);
    BOOST_TEST((xa.array() == xb.array()).all());
  }
  BOOST_TEST((ta.gain().array() == tb.gain().array()).all());
  // A wrong shape is refused naming the key.
  std::string bad = text;
  bad.replace(bad.find("\"format\": \"moto.augmented_gain\""), 31, "\"format\": \"moto.observer_gainX\"");
  BOOST_CHECK_THROW(io::parse_augmented_gain_json(bad, "bad.json"), InputError);
}

// The gains JSON refuses what the augmentation file refuses (augmentation_loader.cpp): an empty
// disturbance list and a kind listed twice, each naming the file and the key.
BOOST_AUTO_TEST_CASE(gains_json_refuses_empty_and_repeated_disturbances) {
  const VehicleParams& p = test::gsxr1000();
  const SensorSet set = io::load_sensor_set(test::source_path("data/sensors/imu.toml"));
  const obs::Augmentation aug = io::load_augmentation(test::source_path("data/augmentation/imu_aug.toml"));
  BOOST_REQUIRE(aug.size() >= 2);  // a second disturbance to overwrite with the first
  const obs::AugmentedDesign d = obs::design_augmented(p, obs::design_observer(p, ModelConfig{}, set, 80 / 3.6), aug);
  const nlohmann::json good = nlohmann::json::parse(io::augmented_gain_json(d));
  BOOST_REQUIRE_NO_THROW((void)io::parse_augmented_gain_json(good.dump(2), "good.json"));  // only the edit is refused
  nlohmann::json bad = good;
  bad["augmentation"]["disturbances"] = nlohmann::json::array();
  expect_gain_refusal(bad, "augmentation.disturbances");
  bad = good;
  bad["augmentation"]["disturbances"][1] = bad["augmentation"]["disturbances"][0];
  expect_gain_refusal(bad, "augmentation.disturbances[1].kind");
  try {
    (void)io::parse_augmented_gain_json(bad.dump(2), "bad.json");
  } catch (const InputError& e) {
    BOOST_TEST(contains(e.what(), "listed twice; allowed: each kind once"), e.what());
  }
}

// Files written before the time-varying runtime carry no prior_std, Qd, Rd, P or decoupled_states:
// such a file (a gains JSON with those keys removed) still loads, has no prior, and its discrete
// runtime AugmentedDiscreteObserver steps bit for bit as the one built from the design (it uses only
// Ad, Bd, C_a, D, L and the operating point, all kept). With prior_std left in but Qd removed the
// file is refused naming discrete.Qd (no silent fall-back to the steady gain), and a prior_std on
// one disturbance only is refused naming it (all or none, as the augmentation file).
BOOST_AUTO_TEST_CASE(gains_json_without_the_time_varying_data_runs_the_steady_gain_bit_for_bit) {
  const VehicleParams& p = test::gsxr1000();
  const SensorSet set = io::load_sensor_set(test::source_path("data/sensors/imu.toml"));
  const obs::Augmentation aug = io::load_augmentation(test::source_path("data/augmentation/imu_aug.toml"));
  const obs::AugmentedDesign d = obs::design_augmented(p, obs::design_observer(p, ModelConfig{}, set, 80 / 3.6), aug);
  BOOST_REQUIRE(d.augmentation.has_prior());
  const nlohmann::json full = nlohmann::json::parse(io::augmented_gain_json(d));
  nlohmann::json old = full;
  for (auto& ds : old["augmentation"]["disturbances"]) ds.erase("prior_std");
  old["augmentation"].erase("adaptation");  // needs prior_std (and is newer than the time-varying data)
  for (const char* k : {"Qd", "Rd", "P"}) old["discrete"].erase(k);
  old["observability"].erase("decoupled_states");
  const obs::AugmentedDesign r = io::parse_augmented_gain_json(old.dump(2), "old.json");
  BOOST_TEST(!r.augmentation.has_prior());
  BOOST_TEST(r.Qd.size() == 0);
  obs::AugmentedDiscreteObserver a(d), b(r);
  Eigen::VectorXd y = d.base.y_star;
  a.reset(d.base.X_star);
  b.reset(r.base.X_star);
  bool same = true;
  for (int k = 0; k < 200; ++k) {
    y(0) = d.base.y_star(0) + 0.1 * std::sin(0.1 * k);  // a moving longitudinal specific force [m/s^2]
    const obs::SensorSample smp{k * d.dt, d.base.u_star, y};
    same = same && (a.update(smp).array() == b.update(smp).array()).all() &&
           (a.disturbances().array() == b.disturbances().array()).all();
  }
  BOOST_TEST(same);
  BOOST_CHECK_THROW(obs::AugmentedTimeVaryingObserver({r}), std::invalid_argument);  // no prior: steady only
  nlohmann::json no_qd = full;
  for (const char* k : {"Qd", "Rd", "P"}) no_qd["discrete"].erase(k);
  try {
    (void)io::parse_augmented_gain_json(no_qd.dump(2), "no_qd.json");
    BOOST_ERROR("a file with prior_std but no Qd must be refused");
  } catch (const InputError& e) {
    BOOST_TEST_MESSAGE("refusal: " << e.what());
    BOOST_TEST(contains(e.what(), "no_qd.json"));
    BOOST_TEST(contains(e.what(), "discrete.Qd"));
  }
  nlohmann::json some = full;
  some["augmentation"]["disturbances"][1].erase("prior_std");
  try {
    (void)io::parse_augmented_gain_json(some.dump(2), "some.json");
    BOOST_ERROR("prior_std on some disturbances only must be refused");
  } catch (const InputError& e) {
    BOOST_TEST_MESSAGE("refusal: " << e.what());
    BOOST_TEST(contains(e.what(), "some.json"));
    BOOST_TEST(contains(e.what(), "augmentation.disturbances[1].prior_std"));
  }
}

namespace {
/// kGood with prior_std on both disturbances (the time-varying gain, which [adaptation] needs).
std::string with_prior() {
  return replace(replace(kGood, "process_weight = 10.0", "process_weight = 10.0\nprior_std = 30.0"), "time_constant = 100.0",
                 "prior_std = 0.01");
}
const std::string kAdaptation = "\n[adaptation]\nfloor = 0.01\nwindow = 0.5\nfall_time = 2.0\n";
}  // namespace

// [adaptation] (the adaptive process noise, docs/observer.md sec. 11.2): read with prior_std, off
// when absent; refused without prior_std (naming the table, `adaptation`), with a floor outside
// (0, 1), a window <= 0 or beyond kMaxNisWindow = 60 s (1e300 would overflow the runtime's
// N = window / dt), a fall time <= 0, a key missing or unknown, each in one line naming the file and
// the key; a window below the design's dt is refused once dt is known (require_adaptation_window).
// The shipped imu_aug.toml has none (the suite's fixed Qd); the opt-in imu_aug_adaptive.toml has one.
BOOST_AUTO_TEST_CASE(adaptation_is_read_and_bad_values_are_refused) {
  const obs::Augmentation a = io::load_augmentation_from_string(with_prior() + kAdaptation, "good.toml");
  BOOST_TEST(a.adaptation.on());
  BOOST_TEST(a.adaptation.floor == 0.01);
  BOOST_TEST(a.adaptation.window == 0.5);
  BOOST_TEST(a.adaptation.fall_time == 2.0);
  BOOST_TEST(!io::load_augmentation_from_string(with_prior(), "good.toml").adaptation.on());
  expect_refusal(kGood + kAdaptation, "bad.toml: adaptation: ");  // no prior_std: the steady gain has no Q_k
  for (const char* floor : {"floor = 1.0", "floor = 0.0", "floor = -0.1", "floor = \"low\""})
    expect_refusal(replace(with_prior() + kAdaptation, "floor = 0.01", floor), "adaptation.floor");
  for (const char* window : {"window = 0.0", "window = 1e300", "window = 60.001"})
    expect_refusal(replace(with_prior() + kAdaptation, "window = 0.5", window), "adaptation.window");
  BOOST_TEST(io::load_augmentation_from_string(replace(with_prior() + kAdaptation, "window = 0.5", "window = 60.0"), "cap.toml")
                 .adaptation.window == obs::kMaxNisWindow);  // the cap itself is allowed
  const obs::Augmentation shipped = io::load_augmentation(test::source_path("data/augmentation/imu_aug.toml"));
  const obs::Augmentation opt_in = io::load_augmentation(test::source_path("data/augmentation/imu_aug_adaptive.toml"));
  BOOST_TEST(!shipped.adaptation.on());
  BOOST_TEST(opt_in.adaptation.on());
  // window >= dt once the design's dt is known (moto design): 5 ms refused below 5 ms, one line.
  BOOST_CHECK_NO_THROW(io::require_adaptation_window(opt_in, 0.005, "opt_in.toml"));
  BOOST_CHECK_NO_THROW(io::require_adaptation_window(shipped, 1.0, "shipped.toml"));  // off: nothing to check
  obs::Augmentation short_window = opt_in;
  short_window.adaptation.window = 0.004;
  try {
    io::require_adaptation_window(short_window, 0.005, "short.toml");
    BOOST_ERROR("a window below dt must be refused");
  } catch (const InputError& e) {
    BOOST_TEST(contains(e.what(), "short.toml: adaptation.window: "));
  }
  expect_refusal(replace(with_prior() + kAdaptation, "fall_time = 2.0", "fall_time = -1.0"), "adaptation.fall_time");
  expect_refusal(replace(with_prior() + kAdaptation, "fall_time = 2.0\n", ""), "adaptation.fall_time");
  expect_refusal(with_prior() + kAdaptation + "rise_time = 1.0\n", "adaptation.rise_time");
  // The input trigger (docs/observer.md sec. 11.3): off without its keys, read with both, refused
  // with one of the two, a threshold <= 0 N m, or a hold outside [0, kMaxNisWindow] s.
  BOOST_TEST(!a.adaptation.input_trigger());
  const std::string trig = "input_threshold = 0.3\ninput_hold = 2.0\n";
  const obs::Augmentation t = io::load_augmentation_from_string(with_prior() + kAdaptation + trig, "good.toml");
  BOOST_TEST(t.adaptation.input_trigger());
  BOOST_TEST(t.adaptation.input_threshold == 0.3);
  BOOST_TEST(t.adaptation.input_hold == 2.0);
  BOOST_TEST(io::load_augmentation_from_string(with_prior() + kAdaptation + "input_threshold = 0.3\ninput_hold = 0\n",
                                               "good.toml").adaptation.input_hold == 0.0);  // no hold: allowed
  expect_refusal(with_prior() + kAdaptation + "input_threshold = 0.3\n", "adaptation.input_hold");
  expect_refusal(with_prior() + kAdaptation + "input_hold = 2.0\n", "adaptation.input_threshold");
  for (const char* th : {"input_threshold = 0.0", "input_threshold = -0.3", "input_threshold = nan"})
    expect_refusal(replace(with_prior() + kAdaptation + trig, "input_threshold = 0.3", th), "adaptation.input_threshold");
  for (const char* hold : {"input_hold = -1.0", "input_hold = 60.5"})
    expect_refusal(replace(with_prior() + kAdaptation + trig, "input_hold = 2.0", hold), "adaptation.input_hold");
  // The fall after an alarm (docs/observer.md sec. 11.6): absent = 0 (fall_time throughout), read when
  // given (with or without the trigger), refused unless > 0 s.
  BOOST_TEST(a.adaptation.alarm_fall_time == 0.0);
  BOOST_TEST(io::load_augmentation_from_string(with_prior() + kAdaptation + "alarm_fall_time = 1.93\n", "good.toml")
                 .adaptation.alarm_fall_time == 1.93);
  BOOST_TEST(io::load_augmentation_from_string(with_prior() + kAdaptation + trig + "alarm_fall_time = 3\n", "good.toml")
                 .adaptation.alarm_fall_time == 3.0);
  for (const char* t : {"alarm_fall_time = 0.0", "alarm_fall_time = -1.0", "alarm_fall_time = nan", "alarm_fall_time = \"slow\""})
    expect_refusal(with_prior() + kAdaptation + t + "\n", "adaptation.alarm_fall_time");
}

// The gains JSON carries the adaptation, so `moto estimate` runs the same filter from a file: the
// runtime from the file steps bit for bit as the one from the design (estimate and s_k), on a stream
// that moves s off 1 (so the adaptation ran); a file without the key (older, or the option off) runs
// the fixed Qd, bit for bit as the design without the option; a malformed one is refused naming the key.
BOOST_AUTO_TEST_CASE(gains_json_carries_the_adaptation) {
  const VehicleParams& p = test::gsxr1000();
  const SensorSet set = io::load_sensor_set(test::source_path("data/sensors/imu.toml"));
  obs::Augmentation aug = io::load_augmentation(test::source_path("data/augmentation/imu_aug.toml"));
  aug.adaptation = {0.01, 0.5, 1.0};
  const obs::AugmentedDesign d = obs::design_augmented(p, obs::design_observer(p, ModelConfig{}, set, 80 / 3.6), aug);
  obs::AugmentedDesign off = d;
  off.augmentation.adaptation = {};
  const std::string text = io::augmented_gain_json(d);
  const obs::AugmentedDesign r = io::parse_augmented_gain_json(text, "adaptive.json");
  BOOST_TEST(r.augmentation.adaptation.floor == 0.01);
  BOOST_TEST(r.augmentation.adaptation.window == 0.5);
  BOOST_TEST(r.augmentation.adaptation.fall_time == 1.0);
  nlohmann::json j = nlohmann::json::parse(text);
  j["augmentation"].erase("adaptation");
  const obs::AugmentedDesign r_off = io::parse_augmented_gain_json(j.dump(2), "fixed.json");
  BOOST_TEST(!r_off.augmentation.adaptation.on());
  obs::AugmentedTimeVaryingObserver ta({d}), tb({r}), fa({off}), fb({r_off});
  for (obs::AugmentedTimeVaryingObserver* o : {&ta, &tb, &fa, &fb}) o->reset(d.base.X_star);
  bool same = true, same_off = true;
  double s_min = 1.0;
  for (int k = 0; k < 400; ++k) {
    Eigen::VectorXd y = d.base.y_star;
    y(0) += 0.01 * std::sin(0.05 * k);  // a moving longitudinal specific force [m/s^2]
    const obs::SensorSample smp{k * d.dt, d.base.u_star, y};
    same = same && (ta.update(smp).array() == tb.update(smp).array()).all() && ta.noise_scale() == tb.noise_scale();
    same_off = same_off && (fa.update(smp).array() == fb.update(smp).array()).all() && fb.noise_scale() == 1.0;
    s_min = std::min(s_min, ta.noise_scale());
  }
  BOOST_TEST(same);
  BOOST_TEST(same_off);
  BOOST_TEST(s_min < 1.0);
  // Version 2 when the file carries the adaptation (a reader of version 1 refuses it instead of
  // running the fixed Qd), 1 without; both read, any other refused.
  BOOST_TEST(nlohmann::json::parse(text)["version"] == 2);
  BOOST_TEST(nlohmann::json::parse(io::augmented_gain_json(off))["version"] == 1);
  // window 1e300 (finite, beyond the 60 s cap) and 0.004 s (below discrete.dt = 5 ms: N = 0).
  for (const auto& [value, key] : std::vector<std::pair<double, std::string>>{
           {1.0, "floor"}, {0.0, "window"}, {1e300, "window"}, {0.004, "window"}, {-1.0, "fall_time"}}) {
    nlohmann::json bad = nlohmann::json::parse(text);
    bad["augmentation"]["adaptation"][key] = value;
    expect_gain_refusal(bad, "augmentation.adaptation." + key);
  }
  nlohmann::json bad = nlohmann::json::parse(text);
  bad["version"] = 5;
  expect_gain_refusal(bad, "version");
  bad = nlohmann::json::parse(text);
  bad["augmentation"]["adaptation"] = 0.5;  // not an object
  expect_gain_refusal(bad, "augmentation.adaptation");
  bad = nlohmann::json::parse(text);
  bad["augmentation"]["adaptation"].erase("fall_time");  // a key missing
  expect_gain_refusal(bad, "augmentation.adaptation.fall_time");
  bad = nlohmann::json::parse(text);
  bad["augmentation"]["adaptation"]["rise_time"] = 1.0;  // unknown keys refused, as in the TOML
  expect_gain_refusal(bad, "augmentation.adaptation.rise_time");
  bad = nlohmann::json::parse(text);
  for (auto& ds : bad["augmentation"]["disturbances"]) ds["prior_std"] = 0.0;  // no prior_std: no time-varying gain
  expect_gain_refusal(bad, "augmentation.adaptation");
  // 1e999 is beyond the double range: refused when the text is parsed, one line naming the file
  // (nlohmann has no infinite or NaN literal, so no non-finite number reaches a key's check).
  std::string huge = text;
  const std::size_t at = huge.find("\"window\": 0.5");
  BOOST_REQUIRE(at != std::string::npos);
  huge.replace(at, std::string("\"window\": 0.5").size(), "\"window\": 1e999");
  try {
    (void)io::parse_augmented_gain_json(huge, "huge.json");
    BOOST_ERROR("window 1e999 must be refused");
  } catch (const InputError& e) {
    BOOST_TEST(contains(e.what(), "huge.json: "), e.what());
  }
}

// The input trigger in the gains JSON (docs/observer.md sec. 11.3): format version 3, the two keys
// under augmentation.adaptation; the runtime from the file steps bit for bit as the one from the
// design on a stream whose steering torque steps (so the trigger fired, and s fell before it);
// version 1 or 2 with the keys, version 3 without them, a key missing or a bad value refused naming
// it (the value printed), one line.
BOOST_AUTO_TEST_CASE(gains_json_carries_the_input_trigger) {
  const VehicleParams& p = test::gsxr1000();
  const SensorSet set = io::load_sensor_set(test::source_path("data/sensors/imu.toml"));
  obs::Augmentation aug = io::load_augmentation(test::source_path("data/augmentation/imu_aug.toml"));
  aug.adaptation = {0.01, 0.5, 0.1, 0.3, 0.25};
  const obs::AugmentedDesign d = obs::design_augmented(p, obs::design_observer(p, ModelConfig{}, set, 80 / 3.6), aug);
  const std::string text = io::augmented_gain_json(d);
  BOOST_TEST(nlohmann::json::parse(text)["version"] == 3);
  const obs::AugmentedDesign r = io::parse_augmented_gain_json(text, "trigger.json");
  BOOST_TEST(r.augmentation.adaptation.input_threshold == 0.3);
  BOOST_TEST(r.augmentation.adaptation.input_hold == 0.25);
  obs::AugmentedTimeVaryingObserver ta({d}), tb({r});
  for (obs::AugmentedTimeVaryingObserver* o : {&ta, &tb}) o->reset(d.base.X_star);
  bool same = true, fired = false;
  double s_min = 1.0;
  for (int k = 0; k < 400; ++k) {
    Input u = d.base.u_star;
    if (k >= 200) u(iu::tau) += 1.0;  // a 1 N m steering-torque step at sample 200
    const obs::SensorSample smp{k * d.dt, u, d.base.y_star};
    same = same && (ta.update(smp).array() == tb.update(smp).array()).all() && ta.noise_scale() == tb.noise_scale() &&
           ta.input_triggered() == tb.input_triggered();
    fired = fired || ta.input_triggered();
    s_min = std::min(s_min, ta.noise_scale());
  }
  BOOST_TEST(same);
  BOOST_TEST(fired);
  BOOST_TEST(s_min < 1.0);
  nlohmann::json bad = nlohmann::json::parse(text);
  for (const int v : {1, 2}) {  // a version-1 or -2 file cannot carry the trigger
    bad["version"] = v;
    expect_gain_refusal(bad, "version", std::to_string(v) + " with augmentation.adaptation.input_threshold; allowed: 3");
  }
  // Version 3 goes with the trigger: without its keys (or without the adaptation) it is refused too.
  bad = nlohmann::json::parse(text);
  bad["augmentation"]["adaptation"].erase("input_threshold");
  bad["augmentation"]["adaptation"].erase("input_hold");
  expect_gain_refusal(bad, "version", "3 without augmentation.adaptation.input_threshold; allowed: 1 or 2");
  bad["augmentation"].erase("adaptation");
  expect_gain_refusal(bad, "version", "3 without augmentation.adaptation.input_threshold; allowed: 1 or 2");
  // Each refused value is printed (as json's dump gives it: shortest round trip).
  for (const auto& [value, key, found] : std::vector<std::tuple<double, std::string, std::string>>{
           {0.0, "input_threshold", "0.0"}, {-0.3, "input_threshold", "-0.3"}, {-1.0, "input_hold", "-1.0"},
           {61.0, "input_hold", "61.0"}}) {
    bad = nlohmann::json::parse(text);
    bad["augmentation"]["adaptation"][key] = value;
    expect_gain_refusal(bad, "augmentation.adaptation." + key, found);
  }
  bad = nlohmann::json::parse(text);
  bad["augmentation"]["adaptation"].erase("input_hold");
  expect_gain_refusal(bad, "augmentation.adaptation.input_hold");
}

// alarm_fall_time in the gains JSON (docs/observer.md sec. 11.6): format version 4 (with or without the
// trigger); the runtime from the file steps bit for bit as the one from the design on a stream with a
// yaw-rate offset that alarms (so the slow fall after it ran); version 1..3 with the key, version 4
// without it, and a bad value refused naming the key (the value printed), one line.
BOOST_AUTO_TEST_CASE(gains_json_carries_the_alarm_fall_time) {
  const VehicleParams& p = test::gsxr1000();
  const SensorSet set = io::load_sensor_set(test::source_path("data/sensors/imu.toml"));
  obs::Augmentation aug = io::load_augmentation(test::source_path("data/augmentation/imu_aug.toml"));
  aug.adaptation = {1e-6, 0.5, 0.25, 0.0, 0.0, 0.963};
  const obs::AugmentedDesign d = obs::design_augmented(p, obs::design_observer(p, ModelConfig{}, set, 80 / 3.6), aug);
  const std::string text = io::augmented_gain_json(d);
  BOOST_TEST(nlohmann::json::parse(text)["version"] == 4);
  const obs::AugmentedDesign r = io::parse_augmented_gain_json(text, "alarm_fall.json");
  BOOST_TEST(r.augmentation.adaptation.alarm_fall_time == 0.963);
  BOOST_TEST(!r.augmentation.adaptation.input_trigger());
  obs::AugmentedTimeVaryingObserver ta({d}), tb({r});
  for (obs::AugmentedTimeVaryingObserver* o : {&ta, &tb}) o->reset(d.base.X_star);
  bool same = true;
  for (int k = 0; k < 600; ++k) {
    Eigen::VectorXd y = d.base.y_star;
    if (k >= 200 && k < 210) y(5) += 1.0;  // a yaw-rate offset [rad/s] the model does not have: alarms
    const obs::SensorSample smp{k * d.dt, d.base.u_star, y};
    same = same && (ta.update(smp).array() == tb.update(smp).array()).all() && ta.noise_scale() == tb.noise_scale();
  }
  BOOST_TEST(same);
  BOOST_TEST(ta.alarmed());
  BOOST_TEST(tb.alarmed());
  BOOST_TEST(ta.nis_resets() >= 1);
  // With the trigger too: still version 4, both read back.
  obs::AugmentedDesign dt = d;
  dt.augmentation.adaptation = {1e-6, 0.5, 0.25, 0.3, 2.0, 0.963};
  const std::string text_t = io::augmented_gain_json(dt);
  BOOST_TEST(nlohmann::json::parse(text_t)["version"] == 4);
  const obs::NoiseAdaptation rt = io::parse_augmented_gain_json(text_t, "both.json").augmentation.adaptation;
  BOOST_TEST((rt.input_threshold == 0.3 && rt.input_hold == 2.0 && rt.alarm_fall_time == 0.963));
  nlohmann::json bad = nlohmann::json::parse(text);
  for (const int v : {1, 2, 3}) {  // an older version cannot carry the key: the refusal names 4
    bad["version"] = v;
    expect_gain_refusal(bad, "version", std::to_string(v) + " with augmentation.adaptation.alarm_fall_time; allowed: 4");
  }
  nlohmann::json bad_t = nlohmann::json::parse(text_t);  // the same with the trigger: 3 is refused, 4 named
  bad_t["version"] = 3;
  expect_gain_refusal(bad_t, "version", "3 with augmentation.adaptation.alarm_fall_time; allowed: 4");
  bad_t = nlohmann::json::parse(text_t);  // version 4 without the key names what the remaining keys allow
  bad_t["augmentation"]["adaptation"].erase("alarm_fall_time");
  expect_gain_refusal(bad_t, "version", "4 without augmentation.adaptation.alarm_fall_time; allowed: 3");
  bad = nlohmann::json::parse(text);
  bad["augmentation"]["adaptation"].erase("alarm_fall_time");  // version 4 goes with the key
  expect_gain_refusal(bad, "version", "4 without augmentation.adaptation.alarm_fall_time; allowed: 1 or 2");
  for (const auto& [value, found] : std::vector<std::pair<double, std::string>>{{0.0, "0.0"}, {-1.0, "-1.0"}}) {
    bad = nlohmann::json::parse(text);
    bad["augmentation"]["adaptation"]["alarm_fall_time"] = value;
    expect_gain_refusal(bad, "augmentation.adaptation.alarm_fall_time", found);
  }
}

// The rolling-resistance prior (docs/observer.md sec. 11.7) of data/augmentation/paper_aug.toml is read,
// and every bad form refused on one line naming the file and the key: a coefficient or range end
// outside [0, 0.05], f_r0 outside its range, a range of another length, one key without the other,
// the keys on a kind other than resistance_total.
BOOST_AUTO_TEST_CASE(resistance_prior_is_read_and_bad_values_are_refused) {
  const obs::Augmentation shipped = io::load_augmentation(test::source_path("data/augmentation/paper_aug.toml"));
  BOOST_TEST(shipped.resistance_prior.on());
  BOOST_TEST(shipped.resistance_prior.rolling_resistance == 0.015);
  BOOST_TEST(shipped.resistance_prior.low == 0.010);
  BOOST_TEST(shipped.resistance_prior.high == 0.020);
  BOOST_TEST(!io::load_augmentation_from_string(kGood, "good.toml").resistance_prior.on());  // absent: d reverts to 0
  const std::string with = replace(kGood, "process_weight = 10.0",
                                   "process_weight = 10.0\nprior_rolling_resistance = 0.015\nprior_rolling_resistance_range = [0.01, 0.02]");
  const obs::ResistancePrior r = io::load_augmentation_from_string(with, "good.toml").resistance_prior;
  BOOST_TEST((r.on() && r.rolling_resistance == 0.015 && r.low == 0.01 && r.high == 0.02));
  expect_refusal(replace(with, "= 0.015", "= 0.06"), "disturbance[0].prior_rolling_resistance");
  expect_refusal(replace(with, "= 0.015", "= -0.001"), "disturbance[0].prior_rolling_resistance");
  expect_refusal(replace(with, "[0.01, 0.02]", "[0.01, 0.051]"), "disturbance[0].prior_rolling_resistance_range");
  expect_refusal(replace(with, "[0.01, 0.02]", "[0.016, 0.02]"), "disturbance[0].prior_rolling_resistance_range");
  expect_refusal(replace(with, "[0.01, 0.02]", "[0.01]"), "disturbance[0].prior_rolling_resistance_range");
  expect_refusal(replace(with, "\nprior_rolling_resistance_range = [0.01, 0.02]", ""), "disturbance[0].prior_rolling_resistance_range");
  expect_refusal(replace(with, "prior_rolling_resistance = 0.015\n", ""), "disturbance[0].prior_rolling_resistance");
  expect_refusal(replace(with, "\"resistance_total\"", "\"resistance_front\""), "disturbance[0].prior_rolling_resistance");
}

// The gains JSON and the C header carry the prior: version 5 with augmentation.resistance_prior, read
// back to the same prior and to matrices and equilibrium bit for bit (the design on the model vehicle
// obs::with_resistance_prior, as `moto design --augmentation` and the suite make it); a version 1..4
// file with the key and a version-5 file without it refused, and the prior's values checked as the
// augmentation file checks them. The header names f_r0 and its range.
BOOST_AUTO_TEST_CASE(gains_json_and_header_carry_the_resistance_prior) {
  const SensorSet set = io::load_sensor_set(test::source_path("data/sensors/paper.toml"));
  const obs::Augmentation aug = io::load_augmentation(test::source_path("data/augmentation/paper_aug.toml"));
  const VehicleParams p = obs::with_resistance_prior(test::gsxr1000(), aug);
  BOOST_TEST(p.front_wheel.rolling_resistance == 0.015);  // the paper's data set has none: f_r0 alone
  BOOST_TEST(p.rear_wheel.rolling_resistance == 0.015);
  const obs::AugmentedDesign d = obs::design_augmented(p, obs::design_observer(p, ModelConfig{}, set, 80 / 3.6), aug);
  const std::string text = io::augmented_gain_json(d);
  BOOST_TEST(nlohmann::json::parse(text)["version"] == 5);
  const obs::AugmentedDesign r = io::parse_augmented_gain_json(text, "prior.json");
  const obs::ResistancePrior& rp = r.augmentation.resistance_prior;
  BOOST_TEST((rp.on() && rp.rolling_resistance == 0.015 && rp.low == 0.010 && rp.high == 0.020));
  BOOST_TEST((r.base.X_star.array() == d.base.X_star.array()).all());
  BOOST_TEST((r.base.u_star.array() == d.base.u_star.array()).all());
  BOOST_TEST((r.base.y_star.array() == d.base.y_star.array()).all());
  BOOST_TEST((r.L.array() == d.L.array()).all());
  BOOST_TEST((r.Ad.array() == d.Ad.array()).all());
  nlohmann::json bad = nlohmann::json::parse(text);
  for (const int v : {1, 2, 3, 4}) {
    bad["version"] = v;
    expect_gain_refusal(bad, "version", std::to_string(v) + " with augmentation.resistance_prior; allowed: 5");
  }
  bad = nlohmann::json::parse(text);
  bad["augmentation"].erase("resistance_prior");
  expect_gain_refusal(bad, "version", "5 without augmentation.resistance_prior; allowed: 1..4");
  bad = nlohmann::json::parse(text);
  bad["augmentation"]["resistance_prior"]["rolling_resistance"] = 0.06;
  expect_gain_refusal(bad, "augmentation.resistance_prior.rolling_resistance", "0.06");
  bad = nlohmann::json::parse(text);
  bad["augmentation"]["resistance_prior"]["range"] = {0.016, 0.02};
  expect_gain_refusal(bad, "augmentation.resistance_prior.range");
  const std::string h = io::augmented_gain_header(d, "MOTO_OBS", "prior.h");
  BOOST_TEST(contains(h, "Rolling-resistance prior f_r0 = 0.015 (range 0.01..0.02)"), h.substr(0, 2000));
}

namespace {
const std::string kCalibration = "\n[calibration]\nstandstill_s = 10.0\n";
}  // namespace

// [calibration] (the standstill gyro calibration, docs/observer.md sec. 11.9): read with prior_std and a
// random-walk gyro bias, and without prior_std (the steady gain: the means only, sec. 11.12), off when
// absent (imu_aug_adaptive.toml), on in the shipped imu_aug.toml at 10 s; refused, one line naming the
// file and the key, without a gyro-bias state, with a Gauss-Markov gyro bias (with or without prior_std:
// the prior std is derived for a random walk, and the steady gain's bias model would pull the mean back
// to 0), with standstill_s <= 0, beyond 600 s, not a number, missing, and an unknown key.
BOOST_AUTO_TEST_CASE(calibration_is_read_and_bad_values_are_refused) {
  const obs::Augmentation a = io::load_augmentation_from_string(with_prior() + kCalibration, "good.toml");
  BOOST_TEST(a.calibration.on());
  BOOST_TEST(a.calibration.standstill_s == 10.0);
  BOOST_TEST(!io::load_augmentation_from_string(with_prior(), "good.toml").calibration.on());
  const obs::Augmentation x = io::load_augmentation(test::source_path("data/augmentation/imu_aug.toml"));
  BOOST_TEST(x.calibration.standstill_s == 10.0);  // shipped by sec. 11.9's rule
  BOOST_TEST(!io::load_augmentation(test::source_path("data/augmentation/imu_aug_adaptive.toml")).calibration.on());
  BOOST_TEST(io::load_augmentation_from_string(replace(with_prior() + kCalibration, "standstill_s = 10.0", "standstill_s = 600.0"), "cap.toml")
                 .calibration.standstill_s == obs::kMaxStandstill);  // the cap itself is allowed
  const std::string steady = replace(kGood, "time_constant = 100.0\n", "");  // random walks, no prior_std
  const obs::Augmentation st = io::load_augmentation_from_string(steady + kCalibration, "steady.toml");
  BOOST_TEST(!st.has_prior());
  BOOST_TEST(st.calibration.standstill_s == 10.0);  // the steady gain with the calibration (sec. 11.12)
  expect_refusal(kGood + kCalibration, "bad.toml: calibration: ");  // no prior_std, a Gauss-Markov gyro bias
  expect_refusal(replace(with_prior(), "prior_std = 0.01", "prior_std = 0.01\ntime_constant = 100.0") + kCalibration,
                 "bad.toml: calibration: ");  // a Gauss-Markov gyro bias
  expect_refusal(replace(replace(with_prior(), "gyro_bias_z", "accel_bias_y"), "prior_std = 0.01", "prior_std = 0.1") +
                     kCalibration,
                 "bad.toml: calibration: ");  // no gyro bias to calibrate
  for (const char* t : {"standstill_s = 0.0", "standstill_s = -1.0", "standstill_s = 600.001", "standstill_s = 1e300",
                        "standstill_s = \"ten\""})
    expect_refusal(replace(with_prior() + kCalibration, "standstill_s = 10.0", t), "calibration.standstill_s");
  expect_refusal(replace(with_prior() + kCalibration, "standstill_s = 10.0\n", ""), "calibration.standstill_s");
  expect_refusal(with_prior() + kCalibration + "seconds = 3.0\n", "calibration.seconds");
}
