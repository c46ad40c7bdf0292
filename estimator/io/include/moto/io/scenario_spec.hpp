// The plain data of a scenario file (TOML, format in docs/scenario_file.md and docs/danger.md,
// "Scenario keys"), as read by moto/io/scenario_loader.hpp. The rider layer
// (moto/rider/scenario.hpp) adds the rider's own options and builds the input policy from it.
#pragma once

#include "moto/estimator/simulate.hpp"
#include "moto/estimator/units.hpp"
#include "moto/estimator/vehicle_params.hpp"
#include "moto/io/input_record.hpp"

#include <optional>
#include <string>
#include <vector>

namespace moto::io {

enum class ManoeuvreType { straight, lane_change, turn, replay, slalom };
const char* to_string(ManoeuvreType);

/// Lateral-offset shapes S(s), s in [0, 1], S(0) = 0, S(1) = 1 (moto/rider/path.hpp draws them).
enum class LaneChangeShape {
  quintic,  ///< 10 s^3 - 15 s^4 + 6 s^5: slope and curvature continuous (default)
  cosine    ///< (1 - cos(pi s))/2: slope continuous, curvature jumps at both ends
};

/// Lateral offset along a smooth shape; start and length in time, mapped to distance at the
/// scenario speed (x_start = v0 start_time, length = v0 duration).
struct LaneChangeSpec {
  double offset = 0.0;      ///< [m] > 0 to the left
  double start_time = 0.0;  ///< [s]
  double duration = 0.0;    ///< [s]
  LaneChangeShape shape = LaneChangeShape::quintic;
};

/// Straight until the entry (x_entry = v0 entry_time), then a circle of the given radius.
struct TurnSpec {
  double entry_time = 0.0;  ///< [s]
  double radius = 0.0;      ///< [m]
  int direction = 1;        ///< +1 left, -1 right
  /// [s] entry through a clothoid of length v0 entry_duration (curvature ramped linearly from 0 to
  /// 1/radius; docs/danger.md, "Scenario keys"); 0: a curvature step at the entry
  double entry_duration = 0.0;
};

/// An endless slalom from x_start = v0 start_time: quintic lane changes of `offset` to the left
/// (offset > 0) and back, one full cycle (left and back) per `period` at the scenario speed, i.e. a
/// wavelength v0 period (moto/rider/path.hpp make_slalom_path; docs/danger.md, "Scenario keys").
struct SlalomSpec {
  double offset = 0.0;      ///< [m] lateral swing, > 0 first to the left
  double start_time = 0.0;  ///< [s]
  double period = 0.0;      ///< [s] time of one cycle (two gates)
};

/// Open-loop replay of a recorded input series (moto/rider/replay.hpp).
struct ReplaySpec {
  std::string file;     ///< resolved path of the CSV
  InputRecord record;
};

/// What the paper's section 5 claims for a scenario (docs/scenario_file.md, `[estimation] claim`).
enum class PaperClaim {
  none,
  design_speed,  ///< longitudinal tyre forces within claim_value [N] static error (5 N)
  off_design,    ///< static velocity error claim_value [-] (0.02 at 100 km/h, 0.12 at 50 km/h)
  rider_mass     ///< estimates change by less than claim_value [-] (0.001) against `reference`
};
const char* to_string(PaperClaim);

/// Observer benchmark settings of a scenario (table `[estimation]`, optional).
struct EstimationSpec {
  bool present = false;          ///< the file has an [estimation] table
  double design_speed = 0.0;     ///< [m/s] speed of the fixed observer gain (default: scenario speed)
  double rider_mass_change = 0.0;  ///< [-] relative change of the rider mass in the PLANT only
  double rider_mass = 75.0;      ///< [kg] nominal rider mass the change is relative to
  double rider_height = 0.45;    ///< [m] height of the added point mass above G_r (vehicle_params.hpp)
  double final_window = 3.0;     ///< [s] window at the end of the run for the static error
  PaperClaim claim = PaperClaim::none;
  double claim_value = 0.0;      ///< unit depends on the claim (see PaperClaim)
  std::string reference;         ///< scenario name the rider-mass claim compares with
  std::string description;       ///< one line for the report
};

/// The `[rider]` table as given: each key present or not (moto::rider::RiderOptions holds the
/// defaults; the rider layer applies these over them). Units as in the file.
struct RiderTuning {
  bool present = false;  ///< the file has a [rider] table
  std::optional<double> preview_time;             ///< [s]
  std::optional<double> lateral_error_scale;      ///< [m]
  std::optional<double> heading_error_scale_deg;  ///< [deg]
  std::optional<double> roll_error_scale_deg;     ///< [deg]
  std::optional<double> lateral_integral_scale;   ///< [m s]
  std::optional<double> steer_torque_scale;       ///< [N m]
  std::optional<double> steer_torque_limit;       ///< [N m]
  std::optional<double> speed_bandwidth;          ///< [rad/s]
  std::optional<double> speed_integral_ratio;     ///< [-]
  std::optional<double> drive_torque_limit;       ///< [N m]
  std::optional<double> brake_torque_limit;       ///< [N m]
};

/// `[[road.patch]]`: a stretch of other friction (docs/danger.md).
struct RoadPatchSpec {
  double start = 0.0;     ///< [m] path station where the transition into the patch begins
  double end = 0.0;       ///< [m] path station where the transition out of it ends
  double friction = 1.0;  ///< [-] lambda_mu on the patch
};

/// `[road]`: the road's friction factor lambda_mu, constant or in patches along the path with a
/// smooth transition at each edge. The realistic plant turns it into its friction field (the
/// Jourdain and matched plants have the tyre data's own road, lambda_mu = 1, and refuse another).
struct RoadSpec {
  double friction = 1.0;    ///< [-] lambda_mu of the road outside the patches
  double transition = 1.0;  ///< [m] length of each edge's smooth transition
  std::vector<RoadPatchSpec> patches;  ///< sorted by start, disjoint, each >= 2 transitions long

  bool is_nominal() const { return friction == 1.0 && patches.empty(); }
};

/// `[[input]]`: a timed action on top of the rider (docs/danger.md, "Scenario keys"), starting
/// when the machine has travelled to the road station v0 at_time.
struct InputEvent {
  int input = 0;          ///< iu index (tau, tau_D, tau_Bf, tau_Br)
  double station = 0.0;   ///< [m] the action starts when the travelled station reaches this (v0 at_time)
  double duration = 0.0;  ///< [s] how long it lasts from its start
  double value = 0.0;     ///< [N m] the input's value (or increment with add)
  double ramp = 0.0;      ///< [s] linear ramp from the rider's value to `value` (0: a step)
  bool add = false;       ///< true: value is added to the rider's input
};

/// `[danger]`: the event the plant's truth is expected to show and the library split the scenario
/// belongs to (thresholds are set on the tuning set only; the held-out set judges them).
struct DangerSpec {
  bool present = false;       ///< the file has a [danger] table
  std::string expect;         ///< "lowside", "highside", "fall" or "safe"
  bool held_out = false;      ///< split = "held_out" (else "tuning")
  std::string description;    ///< one line for the report
};

/// Everything a scenario file says, validated.
struct ScenarioSpec {
  std::string file;          ///< scenario file as given
  std::string name;          ///< [scenario] name (file stem if absent)
  std::string vehicle_file;  ///< resolved vehicle path
  VehicleParams vehicle;
  double speed = 0.0;        ///< [m/s] initial (and target) forward speed
  double duration = 0.0;     ///< [s]
  double sample_rate = 100.0;  ///< [Hz] input sample-and-hold and log rate
  double rel_tol = 1e-8;     ///< [-] integrator relative tolerance
  double abs_tol = 1e-10;    ///< [state units] integrator absolute tolerance
  double fall_roll = 60.0 * units::kPi / 180.0;  ///< [rad] |phi| beyond this is a fall
  ManoeuvreType type = ManoeuvreType::straight;
  LaneChangeSpec lane_change;  ///< when type == lane_change
  TurnSpec turn;               ///< when type == turn
  SlalomSpec slalom;           ///< when type == slalom
  ReplaySpec replay;           ///< when type == replay
  RiderTuning rider_tuning;    ///< [rider] as given
  /// The vehicle as loaded from vehicle_file. `vehicle` above is the PLANT's vehicle: the same,
  /// unless [estimation] rider_mass_change is set (then the rider mass is changed in `vehicle`
  /// only; observers are designed on `nominal_vehicle`).
  VehicleParams nominal_vehicle;
  EstimationSpec estimation;
  RoadSpec road;                        ///< [road]: friction factor along the path (docs/danger.md)
  std::vector<InputEvent> input_events; ///< [[input]]: timed actions on top of the rider (docs/danger.md)
  DangerSpec danger;                    ///< [danger]: expected event and library split (docs/danger.md)

  SimOptions sim_options() const;
};

}  // namespace moto::io
