// Scenarios (TOML files, format in docs/scenario_file.md, read by moto/io/scenario_loader.hpp):
// vehicle, initial speed, manoeuvre, duration, sample rate, integrator accuracy, optional rider
// tuning. Plant-independent: the same file drives every plant of the runs layer
// (moto/runs/plant.hpp) through make_policy below.
#pragma once

#include "moto/estimator/model_config.hpp"
#include "moto/estimator/simulate.hpp"
#include "moto/io/scenario_spec.hpp"
#include "moto/rider/danger_spec.hpp"
#include "moto/rider/input_events.hpp"
#include "moto/rider/path.hpp"
#include "moto/rider/road_spec.hpp"
#include "moto/rider/replay.hpp"
#include "moto/rider/rider.hpp"

#include <memory>
#include <string>
#include <vector>

namespace moto::rider {

// The scenario file's plain data and its loader live on the io layer (moto/io/scenario_spec.hpp,
// moto/io/scenario_loader.hpp); the rider layer names them here and adds its own options.
using io::EstimationSpec;
using io::LaneChangeSpec;
using io::ManoeuvreType;
using io::PaperClaim;
using io::ReplaySpec;
using io::to_string;
using io::TurnSpec;

/// A loaded scenario: the file's data (io::ScenarioSpec) and the rider's options built from it.
struct Scenario : io::ScenarioSpec {
  RiderOptions rider;  ///< RiderOptions defaults, [rider] keys applied, sample_rate copied from the scenario
  /// Where make_policy's rider takes its steering schedule from (ScheduleCache); nullptr (what the
  /// loaders give): designed anew. Set by a caller running many scenarios (moto danger).
  std::shared_ptr<ScheduleCache> schedule_cache;
};

/// The scenario of a loaded file: the rider's options are its defaults with the [rider] keys
/// (spec.rider_tuning) applied and the scenario's sample rate.
Scenario make_scenario(io::ScenarioSpec spec);

/// Load and validate a scenario (io::load_scenario_spec, then make_scenario). Relative paths
/// (vehicle, replay file) are looked up in the scenario's directory, then in each parent directory in turn (so "data/vehicles/x.toml" works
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
