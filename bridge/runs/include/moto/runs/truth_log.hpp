// Truth log of a RunRecord: one CSV row per sample with time, X (14), x, y, u (4) and the plant's
// extras (the eight contact columns of every plant, then the plant's own: the realistic plant's
// pitch, heave, fork_travel, swing_arm_angle, swing_arm_travel), a header row naming each column
// with its unit ("psi [rad]"). Every plant's log starts with the same 29 columns (Jourdain and
// matched logs have exactly these; the realistic log has 36). Readers select columns by name
// (moto::io::read_log_csv, rider::read_input_record) and ignore the extras. Numbers have 17
// significant digits (moto::io::format_number): they read back bit-exactly, so a recorded input
// series replays exactly (rider/replay.hpp). Log and status sidecar are each written atomically
// (moto::io::write_file_atomic), whatever the status (a fall keeps every sample up to it).
#pragma once

#include <cstddef>
#include <ostream>
#include <string>
#include <vector>

#include "moto/runs/run_record.hpp"

namespace moto::runs {

/// The 21 columns every log starts with, "name [unit]": time, X (kStateNames/kStateUnits), x, y,
/// u (kInputNames, N m).
const std::vector<std::string>& state_input_columns();
/// The header of r's log: state_input_columns() + r.extra_columns ("name [unit]").
std::vector<std::string> truth_log_columns(const RunRecord& r);
/// Columns of a Jourdain or matched log (21 + 8 contact columns).
constexpr std::size_t kTruthLogColumns = 1 + ix::n + 2 + iu::n + icontact::n;

/// The CSV text of r's log (header and one row per sample) onto `os`; a run that ended as
/// integrator_failure (a Simbody or Jourdain failure, or a budget exceeded) ends with one more
/// line, status_line(r.status). A completed run or a fall is the plain table (a fall keeps every
/// sample up to it and is readable as a log or replay; its status is in the sidecar).
void write_truth_csv(std::ostream& os, const RunRecord& r);

/// "# status: <status>: <message>" (the message on one line), the last line of a failed run's log.
std::string status_line(const RunStatus& s);

/// Writes the log to log_path and its status (r.status) to status_path(log_path), both atomically.
/// Throws std::runtime_error naming the file on an I/O failure (the previous file stays).
void write_truth_log(const std::string& log_path, const RunRecord& r);

std::string status_path(const std::string& log_path);  ///< log_path + ".status"
/// "<log>.status" (TOML: status, message, samples, t_end, engine), atomically.
void write_run_status(const std::string& log_path, const RunStatus& s);

}  // namespace moto::runs
