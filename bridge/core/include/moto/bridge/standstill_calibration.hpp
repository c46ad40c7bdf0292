// A zero-rate gyro calibration at standstill before the ride (docs/observer.md sec. 11.9; the
// augmentation file's [calibration] standstill_s = T, obs::GyroCalibration).
//
// With ignition on and the machine still, each gyro reads its bias plus white noise (the earth's
// rotation is absent from the plant and from this calibration alike). The calibration synthesises
// n = round(T f_s) such samples with the ride's own sensor model (SensorNoise on the ride's sensor set:
// its biases, its noise densities, at the ride's rate) from a noise stream of its own, seeded by
// standstill_seed(ride seed), and takes each gyro channel's mean:
//   b_hat_i = (1 / n) sum_j y_ij,   y_ij = b_i + sigma_i n_ij,   sigma_i = N_i sqrt(f_s),
//   var(b_hat_i - b_i) = sigma_i^2 / n = N_i^2 / T   (n = T f_s).
// The observer's bias state is a random walk of intensity q_i (the file's process_weight); the ride starts
// at the end of the standstill, where the walk has moved from its mean over [0, T] by
//   b(T) - (1 / T) int_0^T b(t) dt,   variance q_i T / 3   (the integral of a Brownian motion over [0, T], / T).
// The two are independent, so the prior std of the calibrated state is
//   sigma_0,i = sqrt(N_i^2 / T + q_i T / 3)   (sampled: N_i^2 f_s / n in the first term),
// where N_i is the estimator's own (design) sensor model's noise density, never the ride's: the samples
// are the world (a campaign may draw the ride's noise densities), the prior is what the filter believes.
// with zero covariance to every other state (independent channels). Nothing of the plant's truth is
// read: only synthesised sensor readings, as a real calibration sees.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "moto/estimator/observer/augmentation.hpp"
#include "moto/estimator/sensors.hpp"
#include "moto/estimator/state.hpp"

namespace moto::obs {
class AugmentedTimeVaryingObserver;
}  // namespace moto::obs

namespace moto::bridge {

/// The sensor model of a ride's samples, as the run synthesises them (SensorNoise's arguments).
struct RideSensors {
  const SensorSet* set = nullptr;  ///< the ride's sensor set (its biases and noise densities)
  double rate_hz = 0.0;            ///< [Hz] the ride's sample rate
  std::uint64_t seed = 0;          ///< the ride's noise seed
};

/// The calibration's result: one entry per calibrated (gyro-bias) state of the augmentation.
struct StandstillCalibration {
  std::vector<int> states;  ///< indices into Augmentation::states (its gyro biases, file order)
  Eigen::VectorXd mean;     ///< states.size() [rad/s] b_hat, the standstill mean
  Eigen::VectorXd std;      ///< states.size() [rad/s] sigma_0, the prior std (header; the design set's N)
  int samples = 0;          ///< n = round(T f_s)
};

/// The calibration's own noise stream, from the ride's seed (deterministic, apart from the ride's).
std::uint64_t standstill_seed(std::uint64_t ride_seed);

/// The clean reading of `set` on a still, upright machine on level ground: each accelerometer the
/// specific force of gravity in sensor axes, R_GrS^T (0, 0, g) (estimator/src/sensors.cpp with a = 0 and
/// the rear body level), every other channel 0 (rates, wheel speeds, accelerations). g [m/s^2].
Eigen::VectorXd standstill_reading(const SensorSet& set, double g);

/// n standstill samples of r's sensor model: `still` (set.size() [output units]) through SensorNoise on
/// r.set at r.rate_hz seeded by standstill_seed(r.seed), in sample order. The suite's calibration and
/// `moto_make_example_log`'s standstill record are this one stream.
std::vector<Eigen::VectorXd> synthesise_standstill(const RideSensors& r, const Eigen::VectorXd& still, long n);

/// The calibration's numbers from standstill samples y (each samples_set.size() [output units], read at
/// rate_hz [Hz] over T [s]): the mean of every gyro-bias state's channel of samples_set, and the prior std
/// sqrt(N^2 rate_hz / n + q T / 3) with N from `model` (the design set) and q the state's process_weight.
/// Shared by the suite (synthesised samples) and `moto estimate --standstill` (a logged record). Throws
/// std::invalid_argument if y is empty or a gyro-bias state has no channel in either set.
StandstillCalibration calibrate_standstill(const obs::Augmentation& a, const SensorSet& model, const SensorSet& samples_set,
                                           const std::vector<Eigen::VectorXd>& y, double rate_hz, double T);

/// The calibration of `a` (a.calibration on): its samples from the ride's sensor model r, its prior std
/// from `model`, the estimator's design sensor set (header). Throws std::invalid_argument if the
/// calibration is off, r has no set or a rate <= 0, T f_s rounds to no sample, or a gyro-bias state has
/// no channel in either set.
StandstillCalibration standstill_calibration(const obs::Augmentation& a, const SensorSet& model, const RideSensors& r);

/// The calibration's disturbance start of an augmentation of k states: d0 (k [unit_of(kind)]) b_hat on
/// the calibrated states, 0 on the others. Every start below takes its means from here. Throws
/// std::invalid_argument if a calibrated state is not below k.
Eigen::VectorXd calibrated_disturbances(const StandstillCalibration& c, int k);

/// The calibration applied to an augmented estimator's prior P0 ((14 + k) x (14 + k) [state unit^2]):
/// the calibrated states' rows and columns zero but their variances sigma_0^2 (obs::prior_with).
Eigen::MatrixXd calibrated_prior(const StandstillCalibration& c, const Eigen::MatrixXd& P0);

/// Starts ob at the calibration: its disturbance estimates d (calibrated_disturbances) and its prior
/// calibrated_prior(time_varying_prior(d)). d is the first of ob's designs.
void apply_standstill_calibration(const obs::AugmentedDesign& d, const StandstillCalibration& c,
                                  obs::AugmentedTimeVaryingObserver& ob);

/// The prior of a Kalman filter on the augmented model of `a` (ekf+aug, ukf+aug; docs/observer.md sec.
/// 10.8): x0 = [X0; 0] and P0 ((14 + k) x (14 + k) [state unit^2], the filters' augmented_prior_scale
/// squared), and, when a.calibration is on, the calibration's start on them (calibrated_disturbances,
/// calibrated_prior): samples from the ride's sensor model r, the prior std from `model`, the filters'
/// own sensor set (standstill_calibration). Throws std::invalid_argument for a P0 of another size than
/// 14 + k, or, with the calibration on, for a null r or as standstill_calibration.
struct KalmanPrior {
  Eigen::VectorXd x0;  ///< 14 + k [state units]
  Eigen::MatrixXd P0;  ///< (14 + k) x (14 + k) [state unit^2]
};
KalmanPrior kalman_augmented_prior(const obs::Augmentation& a, const SensorSet& model, const State& X0,
                                   const Eigen::MatrixXd& P0, const RideSensors* r);

}  // namespace moto::bridge
