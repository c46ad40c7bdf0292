// Event truth of a run on the realistic plant (docs/danger.md, "Event truth"): which danger the
// plant's truth shows (lowside, highside, fall, or safe) and when the impact is. Judged from the
// truth only (states, the contact columns and the road friction under each tyre of the realistic
// truth log), never from an estimate.
#pragma once

#include <string>
#include <vector>

#include "moto/estimator/vehicle_params.hpp"
#include "moto/runs/run_record.hpp"

namespace moto::danger {

enum class EventClass { safe, lowside, highside, fall };
const char* to_string(EventClass c);
/// "safe", "lowside", "highside", "fall"; throws std::invalid_argument naming the allowed names.
EventClass parse_event_class(const std::string& name);

struct EventTruth {
  EventClass label = EventClass::safe;
  double t_impact = -1.0;      ///< [s] first |phi| >= impact_roll, or the plant's fall end; < 0 when safe
  double t_saturation = -1.0;  ///< [s] first tyre saturation within the window before the impact (< 0: none)
  int saturated_tyre = -1;     ///< 0 front, 1 rear, -1 none (the tyre whose saturation counted)
  int lean_side = 0;           ///< sign of phi when the saturation began (+1 right, -1 left)
  int fall_side = 0;           ///< sign of phi at the impact
  std::vector<double> utilisation_f, utilisation_r;  ///< [-] combined utilisation per sample (truth)
  std::vector<bool> saturated_f, saturated_r;        ///< per sample: at or past the peak of the law
};

struct EventTruthOptions {
  double impact_roll = 60.0 * 3.14159265358979323846 / 180.0;  ///< [rad] |phi| of the impact
  double saturation_window = 2.0;  ///< [s] a saturation counts when it began at most this long before the impact
  /// [rad] a saturation counts as the cause only when it begins below this lean: atan(mu_y) of the
  /// dry tyre (pdy1 = 1.3 of the data), beyond which no steady turn exists and the machine is already falling.
  double max_cause_roll = 0.915;
  double slip_step = 1e-3;         ///< [-, rad] slip increase of the peak test (docs/danger.md)
};

/// Labels a realistic-plant record (extras: realistic_columns(), with road_mu_f and road_mu_r);
/// p: the plant's vehicle (tyre data). Throws std::invalid_argument when a column is missing.
EventTruth event_truth(const runs::RunRecord& rec, const VehicleParams& p, const EventTruthOptions& opt = {});

}  // namespace moto::danger
