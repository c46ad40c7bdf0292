// C99 headers of discrete observers for microcontrollers (docs/observer.md sec. 7, "C header"):
// constant arrays (dimensions, labels and units in comments), the observer's step in C99 (no
// allocation, no library calls) and the header's memory and per-step cost in its first comment.
//  - one design (io::gain_header in gain_io.hpp): the 14-state observer at its design speed;
//  - an augmented design: the same step on z = [X - X*; d], 14 + n_a states (docs/observer.md
//    sec. 11), the arithmetic of obs::AugmentedDiscreteObserver;
//  - a gain schedule (14-state or augmented designs at ascending speeds, one sample time): the
//    discrete gains and operating points at every grid speed and a step that blends them at the
//    estimated v_x, clamped to the grid, the arithmetic of obs::AugmentedScheduledObserver
//    (docs/observer.md sec. 6 and 11).
// Every array is checked finite first: a non-finite entry throws moto::InputError(source,
// "NAME[i][j]", ...), nothing is written.
#pragma once

#include <string>
#include <vector>

#include "moto/estimator/observer/augmentation.hpp"
#include "moto/estimator/observer/schedule.hpp"
#include "moto/io/input_error.hpp"

namespace moto::io {

/// Augmented observer header: `PREFIX_NZ = 14 + n_a` states, `PREFIX_start(z, u, y, X_hat)` and
/// `PREFIX_step(z, u_prev, u, y, X_hat)` as the 14-state header with z = [X - X*; d].
/// `source` names the header in error messages (the path when writing).
std::string augmented_gain_header(const obs::AugmentedDesign& d, const std::string& prefix = "MOTO_OBS",
                                  const std::string& source = "C header");
void write_augmented_gain_header(const std::string& path, const obs::AugmentedDesign& d,
                                 const std::string& prefix = "MOTO_OBS");

/// Scheduled observer header from a gain schedule whose designs all have a discrete part of one
/// sample time: `PREFIX_NS` grid speeds, `PREFIX_start(xs, u, y)` and `PREFIX_step(xs, u_prev, u,
/// y)` on xs = [X_hat; d] (the estimate itself, not its deviation: X* moves with the speed),
/// returning the clamped speed the blend used [m/s]. Throws std::invalid_argument for a design
/// without a discrete part or with another sample time.
std::string schedule_gain_header(const obs::GainSchedule& s, const std::string& prefix = "MOTO_SCHED",
                                 const std::string& source = "C header");
/// The same for augmented designs at ascending speeds (one augmentation, one sample time).
std::string schedule_gain_header(const std::vector<obs::AugmentedDesign>& s, const std::string& prefix = "MOTO_SCHED",
                                 const std::string& source = "C header");
void write_schedule_gain_header(const std::string& path, const obs::GainSchedule& s,
                                const std::string& prefix = "MOTO_SCHED");
void write_schedule_gain_header(const std::string& path, const std::vector<obs::AugmentedDesign>& s,
                                const std::string& prefix = "MOTO_SCHED");

}  // namespace moto::io
