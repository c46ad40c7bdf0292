// Augmentation file -> Augmentation (format: augmentation_loader.hpp, docs/observer.md sec. 11).
#include "moto/io/augmentation_loader.hpp"

#include <fstream>
#include <optional>
#include <stdexcept>
#include <vector>

#include "moto/estimator/observer/augmented_tv_observer.hpp"
#include "moto/io/input_error.hpp"
#include "moto/io/toml_reader.hpp"

namespace moto::io {

namespace {
/// The prior on the rolling resistance (docs/observer.md sec. 11.7) of one [[disturbance]] t of kind k:
/// prior_rolling_resistance f_r0 [-] and prior_rolling_resistance_range [low, high] [-], together or
/// neither, on resistance_total only, every value in [0, kMaxRollingResistancePrior] (0.05, 2.5 times
/// the top of the published 0.01..0.02 for road tyres: a larger coefficient is no tyre on a road), low <=
/// f_r0 <= high.
void read_resistance_prior(const TomlReader& t, obs::Disturbance k, obs::Augmentation& a) {
  const bool coef = t.has("prior_rolling_resistance"), range = t.has("prior_rolling_resistance_range");
  if (!coef && !range) return;
  if (k != obs::Disturbance::resistance_total)
    t.fail(coef ? "prior_rolling_resistance" : "prior_rolling_resistance_range",
           "allowed only on kind = \"resistance_total\" (a prior mean f_r0 (F_fz + F_rz) of the total resistance)");
  if (coef != range)
    t.fail(coef ? "prior_rolling_resistance_range" : "prior_rolling_resistance",
           "missing; allowed: prior_rolling_resistance and prior_rolling_resistance_range together or neither");
  const Range allowed = Range::closed(0.0, obs::kMaxRollingResistancePrior);
  obs::ResistancePrior& p = a.resistance_prior;
  p.given = true;
  p.rolling_resistance = t.number("prior_rolling_resistance", allowed);
  const std::vector<double> lh = t.numbers("prior_rolling_resistance_range", allowed, "", 2, 2);
  p.low = lh[0], p.high = lh[1];
  if (!(p.low <= p.rolling_resistance && p.rolling_resistance <= p.high))
    t.fail("prior_rolling_resistance_range", "allowed: [low, high] with low <= prior_rolling_resistance <= high");
}

obs::Augmentation read(const TomlReader& root) {
  obs::Augmentation a;
  const TomlReader head = root.table("augmentation");
  head.integer("version", kAugmentationVersion, kAugmentationVersion);
  a.name = head.string("name");
  for (const TomlReader& t : root.table_array("disturbance", 1)) {
    obs::DisturbanceSpec s;
    const std::string kind = t.string("kind");
    try {
      s.kind = obs::parse_disturbance(kind);
    } catch (const std::invalid_argument& e) {
      t.fail("kind", e.what());
    }
    for (const obs::DisturbanceSpec& o : a.states)
      if (o.kind == s.kind) t.fail("kind", "'" + kind + "' is listed twice; allowed: each kind once");
    const std::string unit = obs::unit_of(s.kind);
    s.process_weight = t.number("process_weight", Range::positive(), unit + "^2/s");
    s.time_constant = t.number_or("time_constant", 0.0, Range::non_negative(), "s");
    s.prior_std = t.number_or("prior_std", 0.0, Range::positive(), unit);
    if ((s.prior_std > 0.0) != (a.states.empty() ? s.prior_std > 0.0 : a.states.front().prior_std > 0.0))
      t.fail("prior_std", "given for some disturbances only; allowed: on every [[disturbance]] or on none");
    read_resistance_prior(t, s.kind, a);
    a.states.push_back(s);
  }
  if (const std::optional<TomlReader> t = root.optional_table("adaptation")) {  // augmented_tv_observer.hpp
    if (!a.has_prior())
      root.fail("adaptation", "the adaptation runs on the time-varying gain; allowed only with prior_std on every [[disturbance]]");
    a.adaptation.floor = t->number("floor", Range::open(0.0, 1.0));
    // (0, kMaxNisWindow]: the runtime sizes its buffer by window / dt (augmented_tv_observer.hpp).
    a.adaptation.window = t->number("window", Range{0.0, obs::kMaxNisWindow, false, true}, "s");
    a.adaptation.fall_time = t->number("fall_time", Range::positive(), "s");
    // The input-activity trigger (docs/observer.md sec. 11.3): both keys or neither.
    const std::optional<double> th = t->optional_number("input_threshold", Range::positive(), "N m");
    const std::optional<double> hold = t->optional_number("input_hold", Range::closed(0.0, obs::kMaxNisWindow), "s");
    if (th.has_value() != hold.has_value())
      t->fail(th ? "input_hold" : "input_threshold",
              "missing; allowed: input_threshold and input_hold together (the input trigger) or neither");
    if (th) a.adaptation.input_threshold = *th, a.adaptation.input_hold = *hold;
    // The fall after an alarm (docs/observer.md sec. 11.6): optional; absent = fall_time throughout.
    a.adaptation.alarm_fall_time = t->number_or("alarm_fall_time", 0.0, Range::positive(), "s");
  }
  if (const std::optional<TomlReader> t = root.optional_table("calibration")) {  // docs/observer.md sec. 11.9
    // The calibrated states start at the standstill means; with prior_std (the time-varying gain) also
    // from a prior std N / sqrt(T) combined with the walk over T in P_0; without it (the steady gain,
    // which has no prior) from the means only (sec. 11.12).
    bool gyro = false;
    for (const obs::DisturbanceSpec& s : a.states) {
      if (!obs::is_gyro_bias(s.kind)) continue;
      gyro = true;
      // The prior std of sec. 11.9 is derived for a random walk (a Gauss-Markov bias would revert over T),
      // and a Gauss-Markov state would pull the steady gain's start back to 0.
      if (s.time_constant != 0.0)
        root.fail("calibration", std::string("the calibration is derived for random-walk gyro biases; ") +
                                     obs::to_string(s.kind) + " has time_constant > 0");
    }
    if (!gyro)
      root.fail("calibration", "calibrates the gyro biases; allowed only with a gyro_bias_x, gyro_bias_y or gyro_bias_z [[disturbance]]");
    a.calibration.standstill_s = t->number("standstill_s", Range{0.0, obs::kMaxStandstill, false, true}, "s");
  }
  root.reject_unknown_keys();
  return a;
}
}  // namespace

obs::Augmentation load_augmentation(const std::string& path) { return read(TomlReader::from_file(path)); }
void require_adaptation_window(const obs::Augmentation& a, double dt, const std::string& file) {
  if (a.adaptation.on() && !(a.adaptation.window >= dt))
    throw InputError(file, "adaptation.window",
                     "found " + std::to_string(a.adaptation.window) + " s; allowed: at least the design's sample time " +
                         std::to_string(dt) + " s (one NIS sample)");
}
void require_channels(const obs::Augmentation& a, const SensorSet& set, const std::string& file) {
  for (std::size_t i = 0; i < a.states.size(); ++i) {
    const obs::Disturbance kind = a.states[i].kind;
    if (obs::is_resistance(kind) || obs::disturbance_channel(set, kind) >= 0) continue;
    std::string allowed;
    for (int k = 0; k <= static_cast<int>(obs::Disturbance::wheel_scale_rear); ++k) {  // the last kind
      const auto d = static_cast<obs::Disturbance>(k);
      if (obs::is_resistance(d) || obs::disturbance_channel(set, d) >= 0)
        allowed += (allowed.empty() ? "" : ", ") + std::string(obs::to_string(d));
    }
    throw InputError(file, "disturbance[" + std::to_string(i) + "].kind",
                     "'" + std::string(obs::to_string(kind)) + "' has no channel in sensor set '" + set.name +
                         "'; allowed with this set: " + allowed);
  }
}
obs::Augmentation load_augmentation_from_string(const std::string& text, const std::string& source_name) {
  return read(TomlReader::from_string(text, source_name));
}
std::string write_augmentation_without(const std::string& path, const std::vector<std::string>& tables,
                                       const std::string& out) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "", "cannot be read");
  std::ofstream o(out);
  if (!o) throw InputError(out, "", "cannot be written");
  bool skip = false;  // inside one of the tables, up to the next table header
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line[0] == '[') {
      skip = false;
      for (const std::string& t : tables) skip = skip || line.rfind("[" + t + "]", 0) == 0;
    }
    if (!skip) o << line << "\n";
  }
  if (!o) throw InputError(out, "", "cannot be written");
  return out;
}

}  // namespace moto::io
