// Export and import of observer designs (docs/observer.md sec. 2):
//  - gains JSON (format "moto.observer_gain", version 1; key list in docs/observer.md, "Gain file"):
//    A, B, C, D, G, Q, R, P, X*, u*, y*, speed, sensor set (name, channels, noise, mount, rate),
//    model configuration, riccati_residual, observer_eigenvalues as [re, im] pairs,
//    undetectable_states by name, and the discrete part (Ad, Bd, Qd, Rd, L, L_predictor, P,
//    eigenvalues, riccati_residual) when present. Doubles are written in shortest round-trip form,
//    so load(write(d)) reproduces every matrix bit for bit.
//  - gain schedule JSON ("moto.gain_schedule"): {"designs": [gain objects]}.
//  - C header: static const double arrays with dimensions and units in comments, for embedded use.
// Files are written atomically (moto/io/atomic_file.hpp).
// Provenance: every writer takes the content hash of the vehicle the gain was designed on
// (moto/io/vehicle_hash.hpp, written by `moto design`) as the top-level key "vehicle_hash" of the
// file (plain, schedule, augmented); an empty hash leaves the key out (files of older versions
// have none; gain_vehicle_hash reads "" for them).
#pragma once

#include <string>

#include "moto/estimator/observer/schedule.hpp"
#include "moto/io/input_error.hpp"

namespace moto::io {

/// JSON text of one design (pretty-printed, 2-space indent).
std::string gain_json(const obs::ObserverDesign& d, const std::string& vehicle_hash = "");
/// InputError(file, "<key>[i][j]", ...) for the first non-finite entry of the matrices and vectors
/// a gains file or header carries (X*, u*, y*, A, B, C, D, Q, R, G, P and the discrete part).
/// Every writer below calls it before writing: no NaN reaches a gains file.
void require_finite_design(const std::string& file, const obs::ObserverDesign& d);
void write_gain_json(const std::string& path, const obs::ObserverDesign& d, const std::string& vehicle_hash = "");

/// Reads a gains JSON. Throws moto::InputError("file: key: message") for unreadable files, JSON
/// syntax errors, a wrong format tag or version, missing keys and matrices of the wrong shape.
/// The observability report is not restored (the file keeps only its summary, for readers);
/// everything the runtime observers use is.
obs::ObserverDesign load_gain_json(const std::string& path);
obs::ObserverDesign parse_gain_json(const std::string& text, const std::string& source_name);

std::string schedule_json(const obs::GainSchedule& s, const std::string& vehicle_hash = "");
void write_schedule_json(const std::string& path, const obs::GainSchedule& s, const std::string& vehicle_hash = "");
obs::GainSchedule load_schedule_json(const std::string& path);

/// The "format" of a JSON gains file ("moto.observer_gain", "moto.gain_schedule",
/// "moto.augmented_gain", ...) and its "vehicle_hash" ("" when absent). Throws moto::InputError
/// for an unreadable file, a JSON syntax error, a non-object, or a non-string format or hash.
struct GainFileHeader {
  std::string format;
  std::string vehicle_hash;
};
GainFileHeader read_gain_file_header(const std::string& path);

/// C header text. `prefix` names every macro and array (default MOTO_OBS: MOTO_OBS_G, ...).
/// The augmented and scheduled headers, and what every header holds: gain_header.hpp.
/// Matrices are row-major `static const double NAME[rows][cols]`, rows and columns labelled
/// with state/input/output names and units in comments.
std::string gain_header(const obs::ObserverDesign& d, const std::string& prefix = "MOTO_OBS");
void write_gain_header(const std::string& path, const obs::ObserverDesign& d,
                       const std::string& prefix = "MOTO_OBS");

}  // namespace moto::io

namespace moto::io {
/// JSON text of an observability report (the "observability" object of the gains file).
std::string observability_json(const obs::ObservabilityReport& r);
}  // namespace moto::io
