// Scenario files (TOML, format in docs/scenario_file.md): vehicle, initial speed, manoeuvre,
// duration, sample rate, integrator accuracy, optional rider tuning. Plant-independent: the same
// file drives every plant of the runs layer (moto/runs/plant.hpp) through make_policy below.
#pragma once

#include "moto/estimator/model_config.hpp"
#include "moto/estimator/simulate.hpp"
#include "moto/estimator/units.hpp"
#include "moto/estimator/vehicle_params.hpp"
#include "moto/rider/danger_spec.hpp"
#include "moto/rider/input_events.hpp"
#include "moto/rider/path.hpp"
#include "moto/rider/road_spec.hpp"
#include "moto/rider/replay.hpp"
#include "moto/rider/rider.hpp"

#include <string>
#include <vector>

namespace moto::rider {

enum class ManoeuvreType { straight, lane_change, turn, replay };
const char* to_string(ManoeuvreType);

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
};

/// Open-loop replay of a recorded input series (replay.hpp).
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

struct Scenario {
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
  ReplaySpec replay;           ///< when type == replay
  RiderOptions rider;          ///< sample_rate copied from the scenario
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

/// Load and validate a scenario. Relative paths (vehicle, replay file) are looked up in the
/// scenario's directory, then in each parent directory in turn (so "data/vehicles/x.toml" works
/// from anywhere below the repository root). Throws moto::InputError naming the file and key on the
/// first problem (unknown/missing key, wrong type, out of range, bad manoeuvre type, file not found,
/// implausible manoeuvre); errors inside the vehicle or replay file name that file.
Scenario load_scenario(const std::string& path);
/// As load_scenario from text; relative paths are resolved from base_dir.
Scenario load_scenario_from_string(const std::string& text, const std::string& source_name,
                                   const std::string& base_dir);

/// Straight-running equilibrium at the scenario speed (docs/model.md sec. 11), x = y = 0, in cfg's formulation.
FullState initial_state(const Scenario& s, const ModelConfig& cfg);
/// The rider's target for a closed-loop manoeuvre (throws std::invalid_argument for replay).
RiderTarget rider_target(const Scenario& s);
/// The input policy of the scenario: a fresh Rider (design model design_cfg, reading Z in
/// design_cfg.formulation) or the replay. Engine-agnostic: (t, Z) -> u.
InputPolicy make_policy(const Scenario& s, const ModelConfig& design_cfg = {});

}  // namespace moto::rider
