// A logged standstill record for `moto estimate --standstill FILE` (docs/observer.md sec. 11.9, README
// "Offline estimation"): the gyro calibration of the suite (standstill_calibration.hpp) on samples a
// data logger recorded with ignition on and the machine still, before the ride.
//
// The file is a sensor log of the gains' sensor set (sensor_log.hpp: `time [s]` and one column per
// channel, the same names and units; input columns are not read). It is refused (moto::InputError
// "file: column: message") unless it is a standstill the calibration's numbers describe. With n samples
// at the median rate f_s (T = n / f_s), N a channel's design noise density (the gains file's sensor
// set, the observer's own model), sigma^2 = N^2 f_s its white-noise variance and q the random walk of
// its bias state (0 for a channel without one):
//  - samples: n >= kMinStandstillSamples (the spread test below must tell a variance well above the
//    design's: its upper edge at n = 201 is 1.58 sigma^2) and T <= obs::kMaxStandstill (the key's range);
//  - every value finite, times uniform (read_sensor_log's own refusals);
//  - each gyro (w_x, w_y, w_z; the paper set's psi_dot, phi_dot): the sample variance s^2 at most the
//    white noise's one-sided 5 sigma chi-square quantile with n - 1 degrees of freedom
//    (obs::chi_square_upper(n - 1, 5) / (n - 1): 1.58 at n = 201, 1.166 at 2000, 1.021 at 120000; false
//    refusal 2.7e-7..2.9e-7 by the exact tail), allowing on top the walk's mean spread about its mean
//    over [0, T], q T / 6 (the walk's intensity is a bound: a bias that holds still adds nothing): s^2 <= (sigma^2 + q T / 6)
//    chi2 / (n - 1); a machine that moves or an engine that shakes reads more. There is no lower
//    band: a part quieter than its data sheet is a better part, and the calibration's prior std (from the
//    design's N) is then conservative. Only a channel that does not vary is refused, s^2 <= (kDeadGyroFraction
//    N)^2 f_s (a dead or disconnected sensor, or a logger writing a constant);
//  - each gyro: the means of the record's two halves (n1 = n / 2 and n2 = n - n1 samples) within 5
//    standard deviations of each other, |m2 - m1| <= 5 sqrt(sigma^2 (1 / n1 + 1 / n2) + q T / 3) (the
//    walk: the difference of a Brownian motion's means over the two halves of [0, T]): a slow roll or a
//    turn of the machine (a rate that changes) is refused;
//  - with all three accelerometers: the norm of the mean specific force within
//    5 sigma_b + kAccelScaleTolerance g + 5 max(N) sqrt(f_s / n) of the vehicle's g (a still machine reads
//    gravity at any tilt of the stand). To first order the norm moves by the offset along g, u . b, whose
//    variance sum u_i^2 sigma_i^2 is at most max sigma_i^2 = sigma_b^2 at any tilt u: sigma_b is the largest
//    prior_std of the design's accelerometer-bias states (imu_aug.toml: accel_bias_x's 0.11 m/s^2), or
//    kAccelOffsetBound for a design without one; a sensitivity error s moves it by s g, bounded by the
//    tolerance; the last term is 5 sigma of the mean's white noise (imu set, 10 s at 200 Hz: 0.55 + 0.294 +
//    0.003 = 0.847 m/s^2). A wrong unit (a record in g: 9.81 m/s^2 off) is refused; a machine pushed is not
//    told by the norm (a horizontal push of a moves it by about a^2 / 2g, 0.05 m/s^2 at 1 m/s^2) but by the
//    gyros' spread and drift and the wheel speeds below;
//  - each wheel speed: |mean| <= 5 N sqrt(f_s / n) (a still wheel reads 0 plus noise).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "moto/bridge/sensor_log.hpp"
#include "moto/bridge/standstill_calibration.hpp"
#include "moto/estimator/observer/augmentation.hpp"

namespace moto::bridge {

/// Fewest samples of a standstill record (header: 5 sqrt(2 / 200) = 0.5).
constexpr long kMinStandstillSamples = 201;
/// [-] A gyro whose sample std is at most this fraction of the design's white-noise std N sqrt(f_s) does
/// not vary: no working part is a thousand times quieter than its data sheet (MEMS gyros of one family
/// spread by a few times at most), while a constant channel's computed variance is the mean's rounding,
/// below (n eps |mean|)^2 = (6e5 2.2e-16 1 rad/s)^2 = 1.8e-20 (rad/s)^2 for any record the key allows
/// at up to 1 kHz and 1 rad/s, far under (1e-3 2e-4 sqrt(200))^2 = 8e-12 (rad/s)^2 of the imu set.
constexpr double kDeadGyroFraction = 1e-3;
/// [m/s^2] one sigma of the zero-g offset of an automotive MEMS accelerometer per axis, ~10 mg (as the
/// accelerometer-bias prior_std of data/augmentation/imu_aug.toml), for a design without an
/// accelerometer-bias prior (header).
constexpr double kAccelOffsetBound = 0.1;
/// [-] Sensitivity (scale-factor) tolerance of an automotive MEMS accelerometer, a bound, not a sigma: the
/// sensor files carry none, so this is a data-sheet-typical value, +-3 % (initial tolerance of 1..2 % plus its
/// drift over temperature and life).
constexpr double kAccelScaleTolerance = 0.03;

/// A checked standstill record and its calibration.
struct StandstillRecord {
  std::string path;
  long samples = 0;       ///< n
  double rate_hz = 0.0;   ///< [Hz] f_s, 1 / the median logged period
  double duration = 0.0;  ///< [s] T = n / f_s
  StandstillCalibration calibration;  ///< the gyro-bias states of d's augmentation (calibrate_standstill)
};

/// Reads the record at path for the augmented design d (its base sensor set, its gyro-bias states), checks
/// it by the header's rules against the vehicle's g [m/s^2] and calibrates. Throws moto::InputError
/// "path: column: message" on a refusal, "--standstill: observer: ..." when d has no gyro-bias state.
StandstillRecord read_standstill_record(const std::string& path, const obs::AugmentedDesign& d, double g);
/// The checks and calibration of read_standstill_record on a log already read for d.base.sensors
/// (`path` names it in the refusals).
StandstillRecord standstill_record(const std::string& path, const obs::AugmentedDesign& d, double g, const SensorLog& log);

/// One line naming the calibration for the run's report and summary: the record, T, n, f_s, and per
/// calibrated state its mean and prior std (with_prior false: the steady gain, which has no prior).
std::string describe(const StandstillRecord& r, const obs::Augmentation& a, bool with_prior);

}  // namespace moto::bridge
