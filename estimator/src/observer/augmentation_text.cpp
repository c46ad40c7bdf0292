#include "moto/estimator/observer/augmentation_text.hpp"

#include <algorithm>
#include <iomanip>
#include <sstream>
#include <vector>

namespace moto::obs {
namespace {

bool has(const Augmentation& a, Disturbance k) {
  return std::any_of(a.states.begin(), a.states.end(), [k](const DisturbanceSpec& s) { return s.kind == k; });
}

/// "x", "x and y", "x, y and z".
std::string join_and(const std::vector<std::string>& parts) {
  std::string out;
  for (std::size_t i = 0; i < parts.size(); ++i)
    out += (i == 0 ? "" : i + 1 == parts.size() ? " and " : ", ") + parts[i];
  return out;
}

/// "front and rear <what>s", "a front <what>", "a rear <what>", or "" (neither).
std::string pair_text(bool front, bool rear, const std::string& what) {
  if (front && rear) return "front and rear " + what + "s";
  if (front) return "a front " + what;
  if (rear) return "a rear " + what;
  return "";
}

}  // namespace

AugmentationText describe(const Augmentation& a, const SensorSet& set) {
  // docs/observer.md sec. 11, table of kinds.
  std::vector<std::string> parts;
  const std::string res = pair_text(has(a, Disturbance::resistance_front), has(a, Disturbance::resistance_rear), "resistance");
  if (!res.empty()) parts.push_back(res);
  if (has(a, Disturbance::resistance_total)) {
    std::ostringstream t;  // the prior as the file gives it (docs/observer.md sec. 11.7)
    t << std::setprecision(6) << "a total resistance state";
    if (a.resistance_prior.on())
      t << " about a rolling-resistance prior f_r0 = " << a.resistance_prior.rolling_resistance << ", range "
        << a.resistance_prior.low << ".." << a.resistance_prior.high;
    parts.push_back(t.str());
  }
  // Each bias named by the channel it acts on in `set` (disturbance_channel: w_x or phi_dot, f_x or
  // v_x_dot, ...); an f_x bias apart below. A kind without a channel in the set keeps its own name.
  const auto channel_of = [&set](Disturbance k) -> std::string {
    const int i = disturbance_channel(set, k);
    return i < 0 ? to_string(k) : to_string(set.channels[static_cast<std::size_t>(i)].channel);
  };
  const bool fx_offset = has(a, Disturbance::accel_bias_x) && channel_of(Disturbance::accel_bias_x) == "f_x";
  const Disturbance biases[] = {Disturbance::gyro_bias_x,  Disturbance::gyro_bias_y,  Disturbance::gyro_bias_z,
                                Disturbance::accel_bias_x, Disturbance::accel_bias_y, Disturbance::accel_bias_z};
  std::vector<std::string> names;
  for (Disturbance b : biases)
    if (has(a, b) && !(b == Disturbance::accel_bias_x && fx_offset)) names.push_back(channel_of(b));
  if (!names.empty()) {
    std::string list;
    for (std::size_t i = 0; i < names.size(); ++i) list += (i == 0 ? "" : ", ") + names[i];
    parts.push_back("the " + list + (names.size() == 1 ? " bias" : " biases"));
  }
  // An f_x bias state also takes up g sin(theta_s) of a static pitch theta_s (docs/observer.md sec. 11);
  // the paper set's v_x_dot has no gravity term (docs/model.md sec. 12), so there it is a plain bias.
  if (fx_offset) parts.push_back("the longitudinal specific-force offset, f_x bias plus g times a static pitch");
  const std::string scale =
      pair_text(has(a, Disturbance::wheel_scale_front), has(a, Disturbance::wheel_scale_rear), "wheel-speed scale factor");
  if (!scale.empty()) parts.push_back(scale);

  AugmentationText t;
  t.states = join_and(parts);
  if (a.calibration.on()) {  // with prior_std or without (the steady gain: the means only, sec. 11.12)
    std::ostringstream c;
    c << ", gyro biases from a " << a.calibration.standstill_s << " s standstill calibration before the ride (sec. 11.9)";
    t.calibration = c.str();
  }
  if (a.has_prior()) {  // the file's prior_std: the Kalman gain from P_0 (augmented_tv_observer.hpp)
    t.runtime = ", time-varying gain (Riccati recursion from the augmentation's prior_std, docs/observer.md sec. 11.1)";
    if (a.adaptation.on()) t.runtime += ", adaptive process noise (NIS window, docs/observer.md sec. 11.2)";
    if (a.adaptation.input_trigger()) t.runtime += ", steering-torque trigger (sec. 11.3)";
    if (a.adaptation.alarm_fall_time > 0.0) t.runtime += ", a slower fall after the first NIS alarm (sec. 11.6)";
    t.runtime += t.calibration;
  }
  return t;
}

std::string unused_text(const Augmentation& a, const std::string& form) {
  if (!a.has_prior()) return "";
  return (a.adaptation.on() ? "; prior_std and adaptation not used (" : "; prior_std not used (") + form + ")";
}

}  // namespace moto::obs
