// Augmentation files (data/augmentation/*.toml) -> moto::obs::Augmentation (docs/observer.md sec. 11).
// Format, version 1:
//   [augmentation]  version = 1 (required; other versions refused), name = "..." (required)
//   [[disturbance]] kind = "<name of obs::Disturbance>" (required)
//                   process_weight = q     [unit^2/s], > 0 (required)
//                   time_constant = tau    [s], >= 0, 0 = random walk (optional, default 0)
//                   prior_std = sigma_0    [unit], > 0 (optional; on every disturbance or on none):
//                                          the time-varying Kalman gain from this prior
//                                          (obs::AugmentedTimeVaryingObserver); absent: the steady gain
//                   prior_rolling_resistance = f_r0 [-], prior_rolling_resistance_range = [low, high] [-]
//                                          (optional, together, on resistance_total only; each in
//                                          [0, 0.05], low <= f_r0 <= high): d reverts to f_r0 (F_fz + F_rz)
//                                          (obs::ResistancePrior, docs/observer.md sec. 11.7)
//   [adaptation]    (optional; only with prior_std) the adaptive process-noise scale of the
//                   time-varying gain (obs::NoiseAdaptation, docs/observer.md sec. 11.2):
//                   floor = s_min in (0, 1), window = T_w [s] > 0, fall_time = T_f [s] > 0 (all required);
//                   input_threshold = tau_th [N m] > 0, input_hold = T_h [s] in [0, 60] (optional, both or
//                   neither): the steering-torque trigger (docs/observer.md sec. 11.3); absent: none;
//                   alarm_fall_time = T_a [s] > 0 (optional): the fall's time constant once an NIS
//                   alarm has fired (docs/observer.md sec. 11.6); absent: fall_time throughout;
//                   [adaptation] absent: the fixed Qd
//   [calibration]   (optional; only with at least one gyro-bias state, each a random walk)
//                   standstill_s = T [s] in (0, 600] (required): the run starts the gyro-bias states at the
//                   mean of T s of standstill gyro samples, with prior_std (the time-varying gain) with prior
//                   std sqrt(N^2 / T + q T / 3), without it (the steady gain) the means only
//                   (obs::GyroCalibration, bridge/standstill_calibration.hpp, docs/observer.md sec. 11.9, 11.12);
//                   absent: the file's start (d_0 = 0, and prior_std if given)
// Unknown keys, unknown kinds, a kind listed twice, bad values: moto::InputError naming file and key.
#pragma once

#include <vector>

#include <string>

#include "moto/estimator/observer/augmentation.hpp"
#include "moto/io/input_error.hpp"

namespace moto::io {

/// The only format version this build reads.
constexpr int kAugmentationVersion = 1;

obs::Augmentation load_augmentation(const std::string& path);
obs::Augmentation load_augmentation_from_string(const std::string& text, const std::string& source_name);
/// The [adaptation] window against the design's sample time dt [s] (the loader does not know dt):
/// window >= dt (N = window / dt >= 1 samples), else InputError(file, "adaptation.window", ...).
/// Nothing to check when the adaptation is off.
void require_adaptation_window(const obs::Augmentation& a, double dt, const std::string& file);

/// Every bias and wheel-speed scale factor of `a` against the sensor set it is designed for (the loader
/// does not know the set): each needs its channel in `set` (obs::disturbance_channel), else
/// InputError(file, "disturbance[i].kind", ...) naming the set and the kinds allowed with it (the
/// resistances and the biases and scale factors with a channel).
void require_channels(const obs::Augmentation& a, const SensorSet& set, const std::string& file);

/// The augmentation file `path` without its top-level tables `tables` (each from its header line to the
/// next header), written to `out`: the file as before those tables were added (e.g. {"calibration"}:
/// imu_aug.toml before docs/observer.md sec. 11.9), for comparisons against it. Returns `out`.
/// InputError(path, "", ...) if `path` cannot be read, InputError(out, "", ...) if `out` cannot be written.
std::string write_augmentation_without(const std::string& path, const std::vector<std::string>& tables,
                                       const std::string& out);

}  // namespace moto::io
