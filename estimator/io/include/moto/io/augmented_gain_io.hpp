// Gains JSON of an augmented observer (format "moto.augmented_gain", version 1; 2 when it carries
// the adaptation, so that readers of version 1 only refuse it; 3 when the adaptation carries the
// input trigger, so that readers of version 2 refuse it; a version-3 file without the
// trigger and a version-1 or -2 file with it refused; 4 when it carries alarm_fall_time [s],
// sec. 11.6, with or without the trigger, a version 1..3 file with it and a version-4 file without it
// refused; 5 when the augmentation carries a rolling-resistance prior, "resistance_prior"
// {rolling_resistance, range} (sec. 11.7), a version 1..4 file with it and a version-5 file without it
// refused; versions 1..5 read; docs/observer.md sec. 11): the base design's
// gain object under "base", the augmentation (kinds, units, time constants, process weights,
// prior_std; "adaptation" {floor, window, fall_time} when on, sec. 11.2, absent in older files: the
// fixed Qd; with input_threshold [N m], input_hold [s] in version 3, sec. 11.3), the augmented A, B,
// C, D, Q, the continuous gain G and, when
// designed, the discrete Ad, Bd, L. Doubles in shortest round-trip form: load(write(d))
// reproduces every matrix bit for bit, so the runtimes built from either are identical.
#pragma once

#include <string>

#include "moto/estimator/observer/augmentation.hpp"
#include "moto/io/input_error.hpp"

namespace moto::io {

/// vehicle_hash: the top-level "vehicle_hash" key (moto/io/vehicle_hash.hpp; gain_io.hpp, "Provenance").
std::string augmented_gain_json(const obs::AugmentedDesign& d, const std::string& vehicle_hash = "");
void write_augmented_gain_json(const std::string& path, const obs::AugmentedDesign& d, const std::string& vehicle_hash = "");
/// JSON text of the observability report of the augmented pair (`moto observability --augmentation`,
/// docs/observer.md sec. 4 and 11): the gains file's "observability" keys (detectable,
/// unobservable_disturbances [kinds], decoupled_states [augmented-state indices], gramian_lambda_min
/// [s], disturbance_information [s]) and undetectable_disturbances [kinds], decoupled_state_names,
/// gramian (the object of observability_json's, gain_io.hpp: horizon_s, lambda_min, lambda_max,
/// condition, weakest_direction_scaled [n = 14 + k], weakest_states [names]) and disturbances, one
/// per state of `a` in order: kind, unit, process ("random_walk" or "gauss_markov"), time_constant
/// [s], eigenvalue [1/s] (its own mode, 0 or -1/tau), in_unobservable_mode, in_undetectable_mode (in
/// unobservable_disturbances, undetectable_disturbances), information [s]; unobservable_states [names]
/// (obs::AugmentedObservability's definitions).
std::string augmented_observability_json(const obs::AugmentedObservability& o, const obs::Augmentation& a);
/// Throws moto::InputError naming file and key (format, version, shapes, unknown kinds).
/// The observability summary is restored; the base design's full report is not (as load_gain_json).
obs::AugmentedDesign parse_augmented_gain_json(const std::string& text, const std::string& source_name);
obs::AugmentedDesign load_augmented_gain_json(const std::string& path);

}  // namespace moto::io
