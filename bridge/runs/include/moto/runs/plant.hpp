// The plant interface of the runs layer, in the spirit of a Drake System: a plant is an object
// with its own (fixed) configuration and one operation, run(scenario, options) -> RunRecord. Every
// plant (jourdain, matched, realistic, any future one) implements it, drives the scenario's rider
// or replay (rider::make_policy) at the scenario's sample rate, and fills the RunRecord sample by
// sample in the convention of run_record.hpp. The registry below maps a PlantKind to its plant
// with default settings; a consumer that needs other settings (a study, a test) constructs the
// concrete plant (jourdain_plant.hpp, matched_plant.hpp, realistic_plant.hpp) itself.
//
// Adding a plant: docs/architecture.md, "Adding a plant".
#pragma once

#include <memory>

#include "moto/estimator/sensors.hpp"
#include "moto/estimator/simulate.hpp"
#include "moto/rider/scenario.hpp"
#include "moto/runs/plant_kind.hpp"
#include "moto/runs/run_record.hpp"

namespace moto::runs {

/// The budgets of a run on any plant (docs/reliability.md sec. 2): the Jourdain engine's three,
/// SimOptions, with an evaluation = one model evaluation on the jourdain plant and one Simbody
/// realization on the Simbody plants. Exceeding one ends the run as integrator_failure with a
/// message naming the budget and its `moto simulate` option.
struct RunBudgets {
  double max_evaluations_per_second = 1e6;  ///< stiffness guard: max(1000, this x sample period) per sample interval
  long max_evaluations = 100'000'000;       ///< step budget of the run (--max-evals)
  double max_wall_seconds = 600.0;          ///< [s] wall-clock budget of the run (--max-wall-seconds)
};

/// What a consumer asks of one run (the plant's own settings live in the plant object).
struct RunOptions {
  /// When set, every sample carries y_k, the clean measurements of this set at (X_k, u_k)
  /// (run_record.hpp), from the plant's own kinematics. Not owned; must outlive the call.
  const SensorSet* sensors = nullptr;
  /// Budgets of the run, on every plant (the scenario file sets none; defaults as SimOptions).
  RunBudgets budgets;
  /// Integrator of the jourdain plant (simulate.hpp; default: Dormand-Prince, as open-loop
  /// `moto simulate`). The Simbody plants integrate with Simbody's own method and refuse any
  /// other choice than the default (std::invalid_argument).
  Integrator integrator = Integrator::rk45;
};

class Plant {
 public:
  virtual ~Plant() = default;
  virtual PlantKind kind() const = 0;
  /// Runs the scenario from the plant's straight-running start at the scenario speed to the
  /// scenario's duration or the first end condition (fall |phi| > fall_roll, integrator failure:
  /// RunStatus, every sample up to it kept). Throws std::invalid_argument for a scenario the plant
  /// refuses, moto::InputError for bad plant data files.
  virtual RunRecord run(const rider::Scenario& s, const RunOptions& opt) const = 0;
};

/// The plant of `kind` with its default settings (the realistic plant settles
/// kRealisticSettleTime before its log, see realistic_plant.hpp). Throws std::invalid_argument
/// naming the allowed plants when `kind` is not available in this build.
std::unique_ptr<Plant> make_plant(PlantKind kind);

/// make_plant(kind)->run(s, opt).
RunRecord run_plant(PlantKind kind, const rider::Scenario& s, const RunOptions& opt = {});

}  // namespace moto::runs
