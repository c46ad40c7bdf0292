#include "moto/estimator/observer/augmentation_text.hpp"

#include <algorithm>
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

AugmentationText describe(const Augmentation& a) {
  // docs/observer.md sec. 11, table of kinds.
  std::vector<std::string> parts;
  const std::string res = pair_text(has(a, Disturbance::resistance_front), has(a, Disturbance::resistance_rear), "resistance");
  if (!res.empty()) parts.push_back(res);
  if (has(a, Disturbance::resistance_total)) parts.push_back("a total resistance state");
  // Biases on the sensor channels (w: gyroscope, f: accelerometer); f_x apart below.
  const std::pair<Disturbance, const char*> biases[] = {
      {Disturbance::gyro_bias_x, "w_x"},  {Disturbance::gyro_bias_y, "w_y"},  {Disturbance::gyro_bias_z, "w_z"},
      {Disturbance::accel_bias_y, "f_y"}, {Disturbance::accel_bias_z, "f_z"}};
  std::vector<std::string> names;
  for (const auto& b : biases)
    if (has(a, b.first)) names.push_back(b.second);
  if (!names.empty()) {
    std::string list;
    for (std::size_t i = 0; i < names.size(); ++i) list += (i == 0 ? "" : ", ") + names[i];
    parts.push_back("the " + list + (names.size() == 1 ? " bias" : " biases"));
  }
  // An f_x bias state also takes up g sin(theta_s) of a static pitch theta_s (docs/observer.md sec. 11).
  if (has(a, Disturbance::accel_bias_x))
    parts.push_back("the longitudinal specific-force offset, f_x bias plus g times a static pitch");
  const std::string scale =
      pair_text(has(a, Disturbance::wheel_scale_front), has(a, Disturbance::wheel_scale_rear), "wheel-speed scale factor");
  if (!scale.empty()) parts.push_back(scale);

  AugmentationText t;
  t.states = join_and(parts);
  if (a.has_prior()) {  // the file's prior_std: the Kalman gain from P_0 (augmented_tv_observer.hpp)
    t.runtime = ", time-varying gain (Riccati recursion from the prior_std of the augmentation file, docs/observer.md sec. 11.1)";
    if (a.adaptation.on()) t.runtime += ", adaptive process noise (NIS window, docs/observer.md sec. 11.2)";
    if (a.adaptation.input_trigger()) t.runtime += ", steering-torque trigger (sec. 11.3)";
  }
  return t;
}

}  // namespace moto::obs
