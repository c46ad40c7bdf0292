// Internal to moto::campaign: the danger scoring of a danger scenario's run (docs/campaigns.md,
// "Danger campaigns"), done by bridge/danger's own pieces: the event truth of the plant record
// (moto::danger::event_truth), the monitor stepped on an observer's estimates and noisy IMU
// (monitor_pass) and its warnings judged against the truth (judge). Needs the realistic plant:
// in a build without Simbody the constructor throws (make_setup refuses danger scenarios there).
#pragma once

#include <memory>

#include <nlohmann/json.hpp>

#include "moto/bridge/estimation_run.hpp"
#include "moto/campaign/setup.hpp"
#include "moto/runs/run_record.hpp"

namespace moto::campaign::detail {

class DangerScoring {
 public:
  /// The event truth of `rec`, the realistic-plant run of `drawn` (the plant's vehicle and road);
  /// the monitor will know the nominal vehicle of `nominal` and su's thresholds.
  DangerScoring(const Setup& su, const rider::Scenario& nominal, const rider::Scenario& drawn,
                const runs::RunRecord& rec);
  ~DangerScoring();
  /// {"expect": the file's [danger] expect, "label": the truth's class, "t_impact" [s] (< 0: safe),
  ///  "riding_time" [s]: logged time to the impact or the end}.
  nlohmann::json truth() const;
  /// The warnings of the monitor on e's estimates and IMU rows (e.y: the IMU set's channels) at
  /// e.t (the record on the sample grid: a fall's off-grid last sample dropped),
  /// judged: {"detected", "lead" [s], "first_warning" [s], "wrong_class", "onsets"} (Detection).
  nlohmann::json detection(const bridge::EstimationResult& e) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace moto::campaign::detail
