// Scenario runs on the Simbody `realistic` plant (issue 6: free rear body, suspension, compliant
// tyres; docs/realistic_plant.md) with the same rider and the same truth-row format as the Jourdain
// and `matched` runs, and optional clean sensor signals from the plant's own kinematics (issue 5).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "moto/estimator/sensors.hpp"
#include "moto/reference_sim/realistic_config.hpp"
#include "moto/reference_sim/realistic_plant.hpp"
#include "moto/reference_sim/realistic_simulator.hpp"
#include "moto/reference_sim/realistic_start.hpp"
#include "moto/rider/scenario.hpp"

namespace moto::engines {

struct RealisticRunOptions {
  double accuracy = 1e-6;  ///< [-] Simbody integrator accuracy (RK-Merson); 1e-6 vs 1e-8 moves a lane change by ~1e-10 m (docs/realistic_plant.md)
  /// Realistic data completing the scenario's vehicle (load_realistic_params). A relative path
  /// that does not exist from the working directory is looked up from the scenario's vehicle file
  /// directory upwards (as the scenario loader resolves its paths).
  std::string realistic_params_file = "data/vehicles/gsxr1000_realistic.toml";
  /// When set, used instead of the file (studies and tests that change the data, e.g. the stiff-
  /// tyre convergence configuration); its fall_roll is replaced by the scenario's. Not owned.
  const sim::RealisticParams* params = nullptr;
  sim::RealisticConfig config;          ///< plant switches (default: full model)
  const SensorSet* sensors = nullptr;   ///< when set, RealisticScenarioRun::y is filled (not owned)
  /// [s] Settling before the log starts (>= 0; not with a replay, which is time-indexed). The
  /// realistic start (matched equilibrium on the settled pose) is not the realistic plant's own
  /// steady state: drag and drive pitch moments move load between the tyres, rolling resistance
  /// needs drive torque. With settle_time > 0 the plant first runs straight with the scenario's
  /// rider for settle_time, starting at x = -V settle_time so that a manoeuvre (placed by
  /// distance) is where it would be; the log then starts at t = 0 at the end of the settling,
  /// the rider's state carried over. 0 (default): log from the realistic start.
  double settle_time = 0.0;
};

struct RealisticScenarioRun {
  std::vector<rider::TruthRow> rows;   ///< one per sample, the standard 29-column truth rows (dynamic loads)
  std::vector<FullState> Z;            ///< [X; x; y] per row (psi unwrapped), RealisticPlant::get_X speeds
  std::vector<sim::RealisticExtras> extras;  ///< pitch, heave, fork/swing-arm travel, loads per row
  std::vector<sim::RealisticPose> pose;      ///< full pose per row (rebuilds the Simbody state with make_state)
  /// Clean measurements per row (empty unless options.sensors): sim::measure(plant,
  /// plant.make_state(X_k, u_k, pose_k), *sensors), u_k the row's input (applied from t_k on).
  std::vector<Eigen::VectorXd> y;
  /// samples in the moto::sim format with the applied inputs, for sim::write_realistic_run
  /// (34-column log with the extra columns, status sidecar).
  sim::RealisticRun run;
  rider::RunStatus status;             ///< engine "simbody-realistic"
  long steps_taken = 0;
  long realizations = 0;
};

/// The realistic parameters of a run: options.realistic_params_file (resolved as documented
/// above) merged with the scenario's vehicle. Throws moto::InputError when not found or invalid.
sim::RealisticParams realistic_params_for(const rider::Scenario& s, const RealisticRunOptions& opt = {});

/// Runs the scenario on the realistic plant from sim::realistic_straight_start at the scenario speed:
/// scenario rider (rider::make_policy, design model ModelConfig{}) or replay at the scenario's
/// sample rate, the realistic simulator's end conditions (|phi| > scenario fall_roll, ground touch
/// of the rear body: status `fall`; Simbody failure), every sample up to the end kept.
RealisticScenarioRun run_realistic(const rider::Scenario& s, const RealisticRunOptions& opt = {});

}  // namespace moto::engines
