// Standstill gyro calibration (standstill_calibration.hpp, docs/observer.md sec. 11.9).
#include "moto/bridge/standstill_calibration.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "moto/bridge/sensor_noise.hpp"
#include "moto/estimator/observer/augmented_tv_observer.hpp"

namespace moto::bridge {

std::uint64_t standstill_seed(std::uint64_t ride_seed) { return seed_from_label("standstill", ride_seed); }

Eigen::VectorXd standstill_reading(const SensorSet& set, double g) {
  const Eigen::Vector3d f_S = set.R_GrS.transpose() * Eigen::Vector3d(0.0, 0.0, g);  // [m/s^2] specific force, sensor axes
  Eigen::VectorXd y = Eigen::VectorXd::Zero(set.size());                             // m [output units]
  for (std::size_t i = 0; i < set.channels.size(); ++i) {
    const Channel c = set.channels[i].channel;
    if (c >= Channel::f_x && c <= Channel::f_z) y(static_cast<Eigen::Index>(i)) = f_S(static_cast<int>(c) - static_cast<int>(Channel::f_x));
  }
  return y;
}

std::vector<Eigen::VectorXd> synthesise_standstill(const RideSensors& r, const Eigen::VectorXd& still, long n) {
  if (r.set == nullptr || !(r.rate_hz > 0.0) || !std::isfinite(r.rate_hz))
    throw std::invalid_argument("standstill calibration: needs the ride's sensor set and a positive rate");
  SensorNoise noise(*r.set, r.rate_hz, standstill_seed(r.seed));
  std::vector<Eigen::VectorXd> y;
  y.reserve(static_cast<std::size_t>(n > 0 ? n : 0));
  for (long j = 0; j < n; ++j) y.push_back(noise.apply(still));
  return y;
}

StandstillCalibration calibrate_standstill(const obs::Augmentation& a, const SensorSet& model, const SensorSet& samples_set,
                                           const std::vector<Eigen::VectorXd>& y, double rate_hz, double T) {
  if (y.empty()) throw std::invalid_argument("standstill calibration: no standstill sample");
  StandstillCalibration c;
  std::vector<int> channel;        // output row of each calibrated state in samples_set (the samples)
  std::vector<int> model_channel;  // its row in model (the prior std)
  for (int i = 0; i < a.size(); ++i) {
    if (!obs::is_gyro_bias(a.states[i].kind)) continue;
    const int ch = obs::disturbance_channel(samples_set, a.states[i].kind);
    const int mch = obs::disturbance_channel(model, a.states[i].kind);
    if (ch < 0 || mch < 0)
      throw std::invalid_argument(std::string("standstill calibration: ") + obs::to_string(a.states[i].kind) +
                                  " has no channel in sensor set '" + (ch < 0 ? samples_set.name : model.name) + "'");
    c.states.push_back(i);
    channel.push_back(ch);
    model_channel.push_back(mch);
  }
  const Eigen::Index k = static_cast<Eigen::Index>(c.states.size());
  const long n = static_cast<long>(y.size());
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(k);  // k [rad/s]
  for (const Eigen::VectorXd& yj : y)
    for (Eigen::Index s = 0; s < k; ++s) sum(s) += yj(channel[s]);
  c.samples = static_cast<int>(n);
  c.mean = sum / static_cast<double>(n);
  c.std.resize(k);
  // The prior std is the estimator's own belief: its design sensor model's N (never the ride's, which a
  // campaign may draw), sampled at the rate it calibrates at: sigma^2 / n = N^2 f_s / n (= N^2 / T).
  for (Eigen::Index s = 0; s < k; ++s) {
    const double N = model.channels[static_cast<std::size_t>(model_channel[s])].noise_density;  // [(rad/s)/sqrt(Hz)]
    const double white = N * N * rate_hz / static_cast<double>(n);                                 // N^2 / T [rad^2/s^2]
    const double walk = a.states[c.states[s]].process_weight * T / 3.0;                           // q T / 3
    c.std(s) = std::sqrt(white + walk);
  }
  return c;
}

StandstillCalibration standstill_calibration(const obs::Augmentation& a, const SensorSet& model, const RideSensors& r) {
  if (!a.calibration.on()) throw std::invalid_argument("standstill calibration: the augmentation has none");
  if (r.set == nullptr || !(r.rate_hz > 0.0) || !std::isfinite(r.rate_hz))
    throw std::invalid_argument("standstill calibration: needs the ride's sensor set and a positive rate");
  const double T = a.calibration.standstill_s;  // [s]
  const long n = std::lround(T * r.rate_hz);
  if (n < 1)
    throw std::invalid_argument("standstill calibration: standstill_s = " + std::to_string(T) + " s is no sample at " +
                                std::to_string(r.rate_hz) + " Hz");
  // The machine still: the clean gyro reading is 0 (no earth rotation, as in the plant); the same
  // SensorNoise as the ride's adds each channel's bias and white noise. Only the gyro channels are read
  // here, so the accelerometers' gravity (standstill_reading) is left out: SensorNoise's draws do not
  // depend on the clean values.
  const std::vector<Eigen::VectorXd> y = synthesise_standstill(r, Eigen::VectorXd::Zero(r.set->size()), n);
  return calibrate_standstill(a, model, *r.set, y, r.rate_hz, T);
}

Eigen::VectorXd calibrated_disturbances(const StandstillCalibration& c, int k) {
  Eigen::VectorXd d0 = Eigen::VectorXd::Zero(k);  // k [unit_of(kind)]
  for (std::size_t s = 0; s < c.states.size(); ++s) {
    if (c.states[s] < 0 || c.states[s] >= k) throw std::invalid_argument("standstill calibration: a state outside the augmentation");
    d0(c.states[s]) = c.mean(static_cast<Eigen::Index>(s));
  }
  return d0;
}

Eigen::MatrixXd calibrated_prior(const StandstillCalibration& c, const Eigen::MatrixXd& P0) {
  std::vector<int> z(c.states.size());  // augmented index of each state
  for (std::size_t s = 0; s < c.states.size(); ++s) z[s] = ix::n + c.states[s];
  return obs::prior_with(P0, z, c.std);  // P0, these rows at std^2
}

void apply_standstill_calibration(const obs::AugmentedDesign& d, const StandstillCalibration& c,
                                  obs::AugmentedTimeVaryingObserver& ob) {
  ob.set_prior(calibrated_prior(c, obs::time_varying_prior(d)));
  ob.set_disturbances(calibrated_disturbances(c, d.augmentation.size()));
}

KalmanPrior kalman_augmented_prior(const obs::Augmentation& a, const SensorSet& model, const State& X0,
                                   const Eigen::MatrixXd& P0, const RideSensors* r) {
  const int k = a.size();
  if (P0.rows() != ix::n + k || P0.cols() != ix::n + k)
    throw std::invalid_argument("Kalman prior: P0 is not (14 + k) x (14 + k) for augmentation '" + a.name + "'");
  KalmanPrior p{Eigen::VectorXd::Zero(ix::n + k), P0};
  p.x0.head<ix::n>() = X0;
  if (!a.calibration.on()) return p;
  if (r == nullptr) throw std::invalid_argument("Kalman prior: the standstill calibration needs the ride's sensor model");
  const StandstillCalibration c = standstill_calibration(a, model, *r);  // docs/observer.md sec. 11.9, 10.8
  p.x0.tail(k) = calibrated_disturbances(c, k);
  p.P0 = calibrated_prior(c, P0);
  return p;
}

}  // namespace moto::bridge
