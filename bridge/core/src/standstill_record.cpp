// A logged standstill record (standstill_record.hpp, docs/observer.md sec. 11.9).
#include "moto/bridge/standstill_record.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "moto/bridge/sensor_log.hpp"
#include "moto/estimator/observer/augmented_tv_observer.hpp"
#include "moto/io/input_error.hpp"
#include "moto/io/number_format.hpp"

namespace moto::bridge {

namespace {
std::string num(double v) { return io::format_short(v, 4); }  // a value quoted in a message
std::string fixed(double v, int decimals) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(decimals) << v;
  return os.str();
}
/// A refused value v and its bounds as text with one number of decimals: 6 significant digits of the
/// largest bound, more until |v| prints unlike every |bound| (the message must show the value outside
/// them, never rounded onto one); [0] is v, [1..] the bounds in order.
std::vector<std::string> apart(double v, const std::vector<double>& bounds) {
  double big = 0.0;
  for (double b : bounds) big = std::max(big, std::abs(b));
  int d = std::max(0, 5 - static_cast<int>(std::floor(std::log10(big > 0.0 ? big : 1.0))));
  const auto differs = [&](int dd) {
    return std::all_of(bounds.begin(), bounds.end(), [&](double b) { return fixed(std::abs(v), dd) != fixed(std::abs(b), dd); });
  };
  while (d < 20 && !differs(d)) ++d;
  std::vector<std::string> out{fixed(v, d)};
  for (double b : bounds) out.push_back(fixed(b, d));
  return out;
}
std::string column_of(const ChannelSpec& c) { return std::string(to_string(c.channel)) + " [" + unit_of(c.channel) + "]"; }

/// The angular-rate channels a still machine reads as 0 plus bias and noise (IMU gyros, the paper set's rates).
bool is_rate(Channel c) {
  return (c >= Channel::w_x && c <= Channel::w_z) || c == Channel::psi_dot || c == Channel::phi_dot;
}

/// [m/s^2] one sigma of an accelerometer's zero-g offset along g (header): the largest prior_std of a's
/// accelerometer-bias states, kAccelOffsetBound when it has none with a prior.
double accel_offset_std(const obs::Augmentation& a) {
  double sb = 0.0;
  for (const obs::DisturbanceSpec& s : a.states)
    if (s.kind >= obs::Disturbance::accel_bias_x && s.kind <= obs::Disturbance::accel_bias_z) sb = std::max(sb, s.prior_std);
  return sb > 0.0 ? sb : kAccelOffsetBound;
}

/// q of the random walk of the bias state on channel ch of set (0 when d has none).
double walk_of(const obs::Augmentation& a, const SensorSet& set, int ch) {
  for (const obs::DisturbanceSpec& s : a.states)
    if (obs::is_gyro_bias(s.kind) && obs::disturbance_channel(set, s.kind) == ch) return s.process_weight;
  return 0.0;
}
}  // namespace

namespace {
void require_gyro_bias(const obs::Augmentation& a) {
  if (std::none_of(a.states.begin(), a.states.end(), [](const obs::DisturbanceSpec& s) { return obs::is_gyro_bias(s.kind); }))
    throw InputError("--standstill", "observer",
                     "augmentation '" + a.name + "' has no gyro-bias state; allowed: a gains file with gyro_bias_x, gyro_bias_y or gyro_bias_z");
}
}  // namespace

StandstillRecord read_standstill_record(const std::string& path, const obs::AugmentedDesign& d, double g) {
  require_gyro_bias(d.augmentation);  // before the file is read
  SensorLogOptions opt;
  opt.unmeasured.fill(true);  // a standstill record's inputs are not read
  opt.uniform_hint = "the standstill record's times must be uniform (--resample-hz applies to --log only)";
  return standstill_record(path, d, g, read_sensor_log(path, d.base.sensors, opt));
}

StandstillRecord standstill_record(const std::string& path, const obs::AugmentedDesign& d, double g, const SensorLog& log) {
  const SensorSet& set = d.base.sensors;
  const obs::Augmentation& a = d.augmentation;
  require_gyro_bias(a);
  if (log.t.empty() || log.y.size() != log.t.size() || !(log.dt > 0.0))
    throw InputError(path, "time [s]", "no uniform samples; allowed: at least " + std::to_string(kMinStandstillSamples));
  for (const Eigen::VectorXd& yj : log.y)
    if (yj.size() != set.size() || !yj.allFinite())
      throw InputError(path, "", "a row that is not " + std::to_string(set.size()) + " finite channel values");
  StandstillRecord r;
  r.path = path;
  r.samples = static_cast<long>(log.t.size());
  r.rate_hz = 1.0 / log.dt;
  r.duration = static_cast<double>(r.samples) / r.rate_hz;
  const long n = r.samples;
  if (n < kMinStandstillSamples || !(r.duration <= obs::kMaxStandstill))
    throw InputError(path, "time [s]",
                     std::to_string(n) + " samples over " + num(r.duration) + " s; allowed: at least " +
                         std::to_string(kMinStandstillSamples) + " samples and at most " + num(obs::kMaxStandstill) + " s");
  const double fs = r.rate_hz, T = r.duration;
  const long n1 = n / 2, n2 = n - n1;
  double accel_noise = 0.0;  // [(m/s^2)/sqrt(Hz)] the largest accelerometer noise density
  int accels = 0;
  Eigen::Vector3d f_mean = Eigen::Vector3d::Zero();  // [m/s^2] mean specific force, sensor axes
  for (std::size_t i = 0; i < set.channels.size(); ++i) {
    const ChannelSpec& c = set.channels[i];
    const Eigen::Index row = static_cast<Eigen::Index>(i);
    double sum = 0.0, sum1 = 0.0;
    for (long j = 0; j < n; ++j) {
      sum += log.y[static_cast<std::size_t>(j)](row);
      if (j < n1) sum1 += log.y[static_cast<std::size_t>(j)](row);
    }
    const double mean = sum / static_cast<double>(n);
    const double sigma2 = c.noise_density * c.noise_density * fs;  // [unit^2] white-noise variance per sample
    if (is_rate(c.channel)) {
      double ss = 0.0;  // sum of squared deviations (two-pass: the mean is ~1e3 sigma away from 0 at most)
      for (long j = 0; j < n; ++j) ss += std::pow(log.y[static_cast<std::size_t>(j)](row) - mean, 2);
      const double s2 = ss / static_cast<double>(n - 1);
      const double q = walk_of(a, set, static_cast<int>(i));
      // The walk may add up to q T / 6 (its model intensity is a bound: a part whose bias holds still adds none).
      // Upper: the white noise's chi-square 5 sigma quantile (one-sided, Wilson-Hilferty); lower: only a channel
      // that does not vary (header: a part quieter than its data sheet is calibrated, not refused).
      const double k = static_cast<double>(n - 1);
      const double lo = kDeadGyroFraction * kDeadGyroFraction * sigma2;
      const double hi = (sigma2 + q * T / 6.0) * obs::chi_square_upper(k, 5.0) / k;
      if (!(s2 > lo && s2 <= hi)) {
        const std::vector<std::string> t = apart(std::sqrt(s2), {std::sqrt(lo), std::sqrt(hi)});
        throw InputError(path, column_of(c),
                         "sample std " + t[0] + " rad/s is not a still machine's; allowed: above " + t[1] +
                             " (a channel that varies: less is a dead or disconnected sensor) and at most " + t[2] + " rad/s (the design noise density " + num(c.noise_density) +
                             " (rad/s)/sqrt(Hz) at " + num(fs) + " Hz and the bias walk, chi-square 5 sigma: more is a machine that moves or an engine that shakes)");
      }
      const double m1 = sum1 / static_cast<double>(n1), m2 = (sum - sum1) / static_cast<double>(n2);
      const double drift = 5.0 * std::sqrt(sigma2 * (1.0 / static_cast<double>(n1) + 1.0 / static_cast<double>(n2)) + q * T / 3.0);
      if (!(std::abs(m2 - m1) <= drift)) {
        const std::vector<std::string> t = apart(m2 - m1, {drift});
        throw InputError(path, column_of(c),
                         "the mean moves by " + t[0] + " rad/s from the first half to the second; allowed: |change| <= " + t[1] +
                             " rad/s (5 sigma of the design noise and bias walk)");
      }
    } else if (c.channel >= Channel::f_x && c.channel <= Channel::f_z) {
      f_mean(static_cast<int>(c.channel) - static_cast<int>(Channel::f_x)) = mean;
      accel_noise = std::max(accel_noise, c.noise_density);
      ++accels;
    } else if (c.channel == Channel::wheel_speed_front || c.channel == Channel::wheel_speed_rear) {
      const double bound = 5.0 * std::sqrt(sigma2 / static_cast<double>(n));
      if (!(std::abs(mean) <= bound)) {
        const std::vector<std::string> t = apart(mean, {bound});
        throw InputError(path, column_of(c),
                         "mean " + t[0] + " rad/s: the wheel turns; allowed: |mean| <= " + t[1] +
                             " rad/s (a still wheel, 5 sigma of the design noise)");
      }
    }
  }
  if (accels == 3) {
    const double sb = accel_offset_std(a);
    const double bound = 5.0 * sb + kAccelScaleTolerance * g + 5.0 * accel_noise * std::sqrt(fs / static_cast<double>(n));
    const double norm = f_mean.norm();
    if (!(std::abs(norm - g) <= bound)) {
      const std::vector<std::string> t = apart(norm, {g - bound, g + bound});
      throw InputError(path, "f_x [m/s^2], f_y [m/s^2], f_z [m/s^2]",
                       "mean specific force " + t[0] + " m/s^2 is not gravity; allowed: " + t[1] + " to " + t[2] + " m/s^2 (the vehicle's g " + num(g) + ", 5 sigma of the zero-g offset " + num(sb) +
                           " m/s^2, a " + num(100.0 * kAccelScaleTolerance) + " % sensitivity tolerance and 5 sigma of the mean's noise)");
    }
  }
  r.calibration = calibrate_standstill(a, set, set, log.y, fs, T);
  return r;
}

std::string describe(const StandstillRecord& r, const obs::Augmentation& a, bool with_prior) {
  std::ostringstream os;
  os.precision(6);
  os << "gyro biases from a " << r.duration << " s standstill record " << r.path << " (" << r.samples << " samples at "
     << r.rate_hz << " Hz):";
  const StandstillCalibration& c = r.calibration;
  for (std::size_t i = 0; i < c.states.size(); ++i) {
    const auto s = static_cast<Eigen::Index>(i);
    os << (i == 0 ? " " : ", ") << obs::to_string(a.states[static_cast<std::size_t>(c.states[i])].kind) << " " << c.mean(s)
       << " rad/s";
    if (with_prior) os << " (prior std " << c.std(s) << ")";
  }
  if (!with_prior) os << "; the steady gain has no prior, so only the means start the states";
  return os.str();
}

}  // namespace moto::bridge
