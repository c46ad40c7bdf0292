// The `realistic` plant (needs MOTO_WITH_SIMBODY; docs/realistic_plant.md): free rear body,
// suspension, compliant tyres, from sim::realistic_straight_start at the scenario speed, the
// scenario's rider (design model ModelConfig{}) or replay at its sample rate, the realistic
// simulator's end conditions (|phi| > the scenario's fall_roll, ground touch of the rear body:
// status `fall`; Simbody failure). Engine name "simbody-realistic". Extras: the contact columns
// (dynamic penetration loads) and pitch [rad], heave [m] (height of G_r), fork_travel [m],
// swing_arm_angle [rad], swing_arm_travel [m], road_mu_f, road_mu_r [-] (road friction under each tyre).
#pragma once

#include <string>

#include "moto/reference_sim/realistic_config.hpp"
#include "moto/reference_sim/realistic_integration.hpp"  // kRealisticAccuracy, kDangerTruthAccuracy, the settling's
#include "moto/reference_sim/realistic_params.hpp"
#include "moto/reference_sim/realistic_types.hpp"  // RealisticRun
#include "moto/runs/plant.hpp"

namespace moto::runs {

/// [s] Settling of the registry's realistic plant and of the danger truth before its log
/// (make_plant, danger_truth_settings): the load transfer of the start (70-80 N, docs/paper_suite.md)
/// settles within it, the rider's speed loop does not. Its PI (bandwidth 1 rad/s, zero at a quarter
/// of it) winds up the ~13 N m of drive torque the realistic plant needs beyond the matched
/// feed-forward on the slowest mode, time constant 2.2 s (10 km/h) to 2.7 s (145 km/h): after 3 s
/// the speed is 0.09 m/s low, kappa_r ~1e-4 off, and a manoeuvre placed by distance comes 0.31 m
/// earlier in the log than after a full settling; labels, causes and sides are those of a 20 s
/// settling, samples and event times are not within the integration budget of it (docs/benchmarks.md,
/// "The danger truth's settling against a settled start (2026-12-17)").
constexpr double kRealisticSettleTime = 3.0;

struct RealisticSettings {
  /// [-] Simbody integrator accuracy of the logged run (RK-Merson, step capped by the rule of
  /// moto/reference_sim/realistic_integration.hpp): the bound derived there.
  double accuracy = sim::kRealisticAccuracy;
  /// [s] Cap on the internal step of the logged run (SimulatorOptions::max_step); 0 (default): the
  /// rule of sim::realistic_integrator_options.
  double max_step = 0.0;
  /// [-] Accuracy during the settling (settle_time > 0); 0: `accuracy`. With a settling setting
  /// that differs from the logged one, the plant switches to the logged setting at the log's start
  /// (RealisticSimulation::switch_integration, right after the sample at t_0).
  double settle_accuracy = sim::kRealisticSettleAccuracy;
  /// [s] Step cap during the settling; 0: `max_step`.
  double settle_max_step = sim::kRealisticSettleMaxStep;
  /// Realistic data completing the scenario's vehicle (load_realistic_params). Empty (default):
  /// the vehicle file's own companion, its [realistic] file key (VehicleParams::realistic_file);
  /// a vehicle without one is refused (moto::InputError naming the vehicle file and the key).
  /// Non-empty: this file instead (an override for studies and tests); a relative path that does
  /// not exist from the working directory is looked up from the scenario's vehicle file directory
  /// upwards (moto::io::find_upwards).
  std::string realistic_params_file;
  /// When set, used instead of the file (studies and tests that change the data, e.g. the stiff-
  /// tyre convergence configuration); its fall_roll is replaced by the scenario's. Not owned.
  const sim::RealisticParams* params = nullptr;
  sim::RealisticConfig config;  ///< plant switches (default: full model)
  /// [s] Settling before the log starts (>= 0; not with a replay, which is time-indexed). The
  /// realistic start (matched equilibrium on the settled pose) is not the realistic plant's own
  /// steady state: drag and drive pitch moments move load between the tyres, rolling resistance
  /// needs drive torque. With settle_time > 0 the plant first runs straight with the scenario's
  /// rider for settle_time, starting at x = -V settle_time so that a manoeuvre (placed by
  /// distance) is where it would be; the log then starts at t_0 = 0 at the end of the settling,
  /// the rider's state carried over. 0 (default): log from the realistic start.
  double settle_time = 0.0;
  /// The rider's speed integral starts at the drive torque this plant needs at the scenario's speed
  /// beyond the rider's feed-forward (realistic_speed_integral_start, closed form from the plant's
  /// resistance laws; replaces the scenario's RiderOptions::speed_integral_start), so that the
  /// settling starts with the speed loop wound up. false (default): the scenario's own start.
  bool solved_speed_integral = false;
};

class RealisticPlant final : public Plant {
 public:
  explicit RealisticPlant(const RealisticSettings& settings = {}) : settings_(settings) {}
  PlantKind kind() const override { return PlantKind::realistic; }
  /// y_k = sim::measure(plant, make_state(X_k, u_k, pose_k)), pose_k the simulator's pose at t_k
  /// (the state rebuilt from (X, pose) is the integrator's to round-off: attitude through
  /// asin/atan2 and back). Throws std::invalid_argument for a negative settle_time or
  /// settle_time > 0 with a replay scenario.
  RunRecord run(const rider::Scenario& s, const RunOptions& opt) const override;
  const RealisticSettings& settings() const { return settings_; }

 private:
  RealisticSettings settings_;
};

/// The danger truth's plant settings (`moto danger`, docs/danger.md "Event truth"): settle_time
/// kRealisticSettleTime, the logged run at sim::kDangerTruthAccuracy with steps up to
/// sim::kDangerTruthMaxStep, the rest default.
RealisticSettings danger_truth_settings();

/// The realistic parameters of a run: the vehicle's [realistic] companion, or
/// settings.realistic_params_file when set (resolved as documented above), merged with the
/// scenario's vehicle. Throws moto::InputError when missing, not found or invalid, or when the vehicle has a crown radius (key and value).
sim::RealisticParams realistic_params_for(const rider::Scenario& s, const RealisticSettings& settings = {});

/// The road friction field of the scenario's [road] (docs/danger.md): stations by projection onto
/// the scenario's path.
sim::RoadFriction road_friction_for(const rider::Scenario& s);

/// The extra columns of the realistic plant: contact_columns() + pitch, heave, fork_travel,
/// swing_arm_angle, swing_arm_travel, road_mu_f, road_mu_r (lambda_mu under each tyre).
const std::vector<Column>& realistic_columns();

/// A record of samples taken directly from a RealisticSimulator (tests and studies that drive the
/// simulator themselves): t, Z, the extras, and u as the simulator sampled it (the input in force
/// at t_k before the rider's call there), no measurements; status and t_end of the run.
RunRecord realistic_record(const sim::RealisticRun& run);

}  // namespace moto::runs
