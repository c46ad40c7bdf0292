// Augmented observers (docs/observer.md sec. 11): disturbance states appended to the 14 states of
// the linearized model for design and runtime. Each disturbance d_i is a random walk
// (d_i' = w_i) or a first-order Gauss-Markov process (d_i' = -d_i / tau_i + w_i) with its own
// process weight q_i = E[w_i^2] per second, and enters the model through a column e_i of the
// state equation and a column f_i of the output equation:
//
//   [x; d]' = [A E; 0 A_d] [x; d] + [B; 0] du,      dy = [C F] [x; d] + D du.
//
// Kinds: longitudinal resistance per wheel, a moment -d R_k about its axle (or one total split by
// the static loads), IMU biases (gyro and accelerometer, per sensor axis) and wheel-speed scale
// factors.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "moto/estimator/observer/design.hpp"

namespace moto {
struct Model;  // dynamics/model.hpp
}  // namespace moto

namespace moto::obs {

enum class Disturbance {
  resistance_front,   ///< [N] d: a moment -d R_f on the front wheel about its axle, reaction on the ground (docs/model.md sec. 8.6)
  resistance_rear,    ///< [N] the same on the rear wheel, -d R_r
  resistance_total,   ///< [N] one d split between the wheels as the static loads: -w_k d R_k on each
  gyro_bias_x, gyro_bias_y, gyro_bias_z,     ///< [rad/s] added to w_x, w_y, w_z (paper set: phi_dot, -, psi_dot)
  accel_bias_x, accel_bias_y, accel_bias_z,  ///< [m/s^2] added to f_x, f_y, f_z (paper set: v_x_dot, v_y_dot, -)
  wheel_scale_front,  ///< [-] relative error s of the front wheel speed: y = (1 + s) theta_f_dot
  wheel_scale_rear,   ///< [-] the same, rear
};
const char* to_string(Disturbance);
const char* unit_of(Disturbance);
/// Throws std::invalid_argument listing the allowed names.
Disturbance parse_disturbance(const std::string& name);
/// Nominal magnitude of a disturbance for the scaled observability report (100 N like the tyre
/// forces; gyro 0.01 rad/s; accelerometer 0.1 m/s^2; scale factor 0.01).
double nominal_scale(Disturbance);

struct DisturbanceSpec {
  Disturbance kind = Disturbance::resistance_total;
  double time_constant = 0.0;   ///< [s] tau of the Gauss-Markov process; 0 = random walk
  double process_weight = 0.0;  ///< [unit^2/s] q, intensity of w (> 0)
  /// [unit] standard deviation of d at the first sample for the time-varying (Kalman) runtime
  /// (augmented_tv_observer.hpp); 0 = not given: the steady-state gain (docs/observer.md sec. 11.1). The
  /// Kalman filters' prior takes it too when given (augmented_prior_scale, sec. 10.8).
  double prior_std = 0.0;
};

/// Adaptive process-noise scale of the time-varying runtime (augmented_tv_observer.hpp,
/// docs/observer.md sec. 11.2, 11.3): Q_k = s_k Qd, s_k in [floor, 1], s back to 1 when the windowed NIS
/// exceeds its chi-square bound or the steering torque departs from its recent level by more than
/// input_threshold (then held at 1 for input_hold), else falling towards the floor (with fall_time, or with
/// alarm_fall_time once an NIS alarm has fired, sec. 11.6). floor = 0: off.
struct NoiseAdaptation {
  double floor = 0.0;      ///< [-] s_min in (0, 1); 0 = off
  double window = 0.0;     ///< [s] length of the NIS window (> 0 when on)
  double fall_time = 0.0;  ///< [s] time constant of the fall of s towards the floor (> 0 when on)
  double input_threshold = 0.0;  ///< [N m] steering-torque departure that sets s to 1 (sec. 11.3); 0 = no trigger
  double input_hold = 0.0;       ///< [s] s held at 1 after the last input trigger (>= 0; with input_threshold)
  double alarm_fall_time = 0.0;  ///< [s] T_a, the fall time once an NIS alarm has fired (sec. 11.6, > 0); 0 = fall_time throughout
  bool on() const { return floor > 0.0; }
  bool input_trigger() const { return input_threshold > 0.0; }
};

/// An engineer's prior on the rolling resistance the model's data lack (docs/observer.md sec. 11.7), on
/// a `resistance_total` state: d reverts to d0 = f_r0 (F_fz + F_rz) at the static loads instead of 0,
/// i.e. the state is d - d0, Gauss-Markov about 0. Carried by the model as a rolling resistance
/// f_r0 on both wheels of a file without f_r (with_resistance_prior): moments -f_r0 F_kz R_k tanh(Omega_k R_k / v_s)
/// are the split -w_k d0 R_k of the total (w_k = F_kz / (F_fz + F_rz), eq. (10)) wherever the rim speed
/// exceeds a few v_s (tanh = 1 to double precision above 4 m/s with v_s = 0.1 m/s).
struct ResistancePrior {
  bool given = false;               ///< the file gave a prior (else d reverts to 0, as before)
  double rolling_resistance = 0.0;  ///< [-] f_r0, the prior's coefficient, in [0, kMaxRollingResistancePrior]
  double low = 0.0, high = 0.0;     ///< [-] the published range f_r0 stands for (low <= f_r0 <= high), the claim's worst case
  bool on() const { return given; }
};
/// [-] Largest prior coefficient or range end a file may give (io::load_augmentation refuses more).
constexpr double kMaxRollingResistancePrior = 0.05;

/// A zero-rate gyro calibration at standstill before the ride (docs/observer.md sec. 11.9): the run starts
/// the gyro-bias states at the mean of standstill_s seconds of standstill gyro samples of the ride's own
/// sensor model (bridge/standstill_calibration.hpp); with prior_std the time-varying gain's prior on them
/// too, without it (the steady gain) the means only (sec. 11.12). standstill_s = 0: off (the file's start).
struct GyroCalibration {
  double standstill_s = 0.0;  ///< [s] T, the standstill time averaged, in (0, kMaxStandstill]; 0 = off
  bool on() const { return standstill_s > 0.0; }
};
/// [s] Longest standstill a file may give (io::load_augmentation refuses more): ten minutes, far beyond
/// an ignition-on wait, so the sample count T f_s stays bounded.
constexpr double kMaxStandstill = 600.0;
/// True for gyro_bias_x, gyro_bias_y, gyro_bias_z (the states a standstill calibration sets).
bool is_gyro_bias(Disturbance kind);

/// A selection of disturbance states (loaded from data/augmentation/*.toml, io/augmentation_loader.hpp).
struct Augmentation {
  std::string name;
  std::vector<DisturbanceSpec> states;
  NoiseAdaptation adaptation;  ///< the file's [adaptation] (needs prior_std); off by default
  ResistancePrior resistance_prior;  ///< on the resistance_total state; off by default
  GyroCalibration calibration;       ///< the file's [calibration]; off by default
  int size() const { return static_cast<int>(states.size()); }
  /// True when every state has a prior_std > 0: the file asks for the time-varying gain (the loader
  /// refuses a partial set).
  bool has_prior() const;
};

/// Columns of one design's augmentation. n = 14 + k.
struct AugmentedModel {
  Eigen::MatrixXd A;  ///< n x n [[A E]; [0 A_d]], A_d = diag(-1/tau_i or 0)
  Eigen::MatrixXd B;  ///< n x 4, zero rows for d
  Eigen::MatrixXd C;  ///< m x n [C F]
  Eigen::MatrixXd D;  ///< m x 4
  Eigen::MatrixXd Q;  ///< n x n blkdiag(Q, diag(q_i))
  Eigen::VectorXd state_scale;  ///< n, nominal magnitudes (14 states then nominal_scale(d_i))
};

/// The effect of one unit of a disturbance on the model, at any point (X, X_dot = h(X, u)):
/// THE definition of what each kind does (table of docs/observer.md sec. 11), used by augment() at
/// the design's equilibrium and by the augmented Kalman model (kalman_augmented_model.hpp) at every
/// estimate.
///  - disturbance_state_column: e (14) with X_dot = h(X, u) + e d. Resistance d at tyre k: the moment
///    -R_k d on wheel k about its axle with its reaction on the ground, as the rolling resistance of
///    docs/model.md sec. 8.1 (a force at the contact point would be cancelled by the free wheel's slip
///    force and retard nothing): M^-1 G_M(:, k) (-R_k) on the speed rows, 0 on the angle and force-rate
///    rows (h is affine in the moment, so this is exact for any d; the total one split as the static
///    loads, eq. (10)); every other kind 0. cfg: the model's configuration (its mass matrix at X).
///  - disturbance_output_column: f (m) of the output channels. Resistance: dg/dX_dot e through the
///    output map at X (outputs_from_linearization, X_dot entering as X_dot* + e d: g is affine in
///    X_dot); bias: 1 on its channel (y + b); wheel-speed scale factor: y_i on its channel, with
///    y the channel values at the point (y = (1 + s) y_i, exact in s). Throws std::invalid_argument
///    if a bias or scale factor has no channel in `set`.
/// X: 14 [state units]; y: m [output units]; e: 14 [state unit/s per unit d]; f: m [output unit per unit d].
Eigen::Matrix<double, ix::n, 1> disturbance_state_column(const VehicleParams& p, const ModelConfig& cfg,
                                                         Disturbance kind, const State& X);
/// The columns e_i of every state of `aug` at X (14 x aug.size(), zero for biases and scale
/// factors) on a held Model m of (p, cfg): disturbance_state_column's, from one model pass.
Eigen::Matrix<double, ix::n, Eigen::Dynamic> disturbance_state_columns(const VehicleParams& p, const Model& m,
                                                                       const Augmentation& aug, const State& X);
Eigen::VectorXd disturbance_output_column(const VehicleParams& p, const ModelConfig& cfg, const SensorSet& set,
                                          const State& X, Disturbance kind,
                                          const Eigen::VectorXd& y);
/// Output row of the channel a bias or scale factor acts on in `set`, -1 if the set has none or
/// the kind is a resistance.
int disturbance_channel(const SensorSet& set, Disturbance kind);
/// True for resistance_front, resistance_rear, resistance_total (a state column e != 0).
bool is_resistance(Disturbance kind);
/// sum_i d_i sum_k w_ik R_k [N m] over the resistance states of d (a.size() [their units],
/// Augmentation order; w_ik the state's shares, 1 on one wheel or the static-load split, R_k the
/// wheel radii): the resistances' moments on the wheels, -d_i w_ik R_k, total its negative. The
/// couple they put on the machine (obs::estimate_normal_loads).
double resistance_moment(const VehicleParams& p, const Augmentation& a, const Eigen::VectorXd& d);

/// The model vehicle of a design with augmentation a (docs/observer.md sec. 11.7): p with a.resistance_prior's
/// f_r0 as both wheels' rolling_resistance [-] when p has none (both 0), else p itself (resistance_prior.hpp).
/// Both the base design (equilibrium, linearization) and the normal-load estimate
/// (obs::estimate_normal_loads) of that augmentation run on it.
VehicleParams with_resistance_prior(const VehicleParams& p, const Augmentation& a);

/// Builds the augmented pair from a design's exact linearization. The resistance columns are
/// exact: the wheel moment enters the speed rows through the mass matrix at the design point and no
/// force-rate row, and the outputs through the output map's X_dot dependence (recomputed here by
/// outputs_from_linearization). Throws std::invalid_argument if a bias or scale factor has no
/// channel in the design's sensor set, or a weight or time constant is invalid.
AugmentedModel augment(const VehicleParams& p, const ObserverDesign& d, const Augmentation& aug);

/// Observability/detectability of the augmented pair (PBH and scaled Gramian, as for the base pair;
/// docs/observer.md sec. 11, "Observability of the augmented pair"). States scaled by
/// AugmentedModel::state_scale, outputs by sqrt(R_ii); the decoupled states removed first.
struct AugmentedObservability {
  bool detectable = false;            ///< (A_a, C_a) detectable with the decoupled states removed
  /// Indices into Augmentation::states with a share >= 1 % of a scaled unobservable direction of any
  /// PBH-unobservable mode, stable or not (a Gauss-Markov state's own mode -1/tau may be unobservable
  /// and the pair still detectable).
  std::vector<int> unobservable_disturbances;
  /// The subset of unobservable_disturbances named by an unobservable mode that is not stable
  /// (linear::PbhMode::detectable false): the disturbances that make the pair undetectable. A random
  /// walk's eigenvalue 0 is never stable, so a random-walk state here needs observability; a
  /// Gauss-Markov state is listed only when it shares an unstable or marginal unobservable mode.
  std::vector<int> undetectable_disturbances;
  /// Augmented-state indices dominant (share > ObservabilityOptions::dominant_share) in the scaled
  /// directions of the PBH-unobservable modes, as ObservabilityReport::unobservable_states (first
  /// seen first): what an unobservable mode is made of, also when it carries < 1 % on every disturbance.
  std::vector<int> unobservable_states;
  std::vector<int> decoupled;         ///< augmented-state indices removed (psi in `body`)
  double horizon = 0.0;               ///< [s] Gramian horizon (ObservabilityOptions::horizon)
  double gramian_lambda_min = 0.0;    ///< [s] scaled Gramian of the reduced pair over the horizon
  double gramian_lambda_max = 0.0;    ///< [s]
  double gramian_condition = 0.0;     ///< lambda_max / lambda_min
  /// n = 14 + k: the Gramian's weakest direction in scaled coordinates, unit norm, 0 on removed states.
  Eigen::VectorXd gramian_weakest_direction;
  /// Augmented-state indices with a share > ObservabilityOptions::dominant_share of that direction,
  /// descending share (augmented_state_name names them).
  std::vector<int> gramian_weakest_states;
  /// Gramian eigenvalue share of each disturbance: W~_ii of the scaled Gramian [s] (a small value
  /// means the sensors see that disturbance weakly over the horizon).
  Eigen::VectorXd disturbance_information;
};
/// m: the augmented pair (n = n_base + k), R: m x m diagonal positive [output unit^2 s].
AugmentedObservability analyze_augmented(const AugmentedModel& m, const Eigen::MatrixXd& R, int n_base = ix::n,
                                         const ObservabilityOptions& opt = {});
/// Name of augmented state i of `aug`: kStateNames[i] for i < 14, else the disturbance's kind
/// (to_string). Throws std::out_of_range for i outside [0, 14 + aug.size()).
std::string augmented_state_name(const Augmentation& aug, int i);
/// "psi, resistance_front" for a list of augmented-state indices ("none" for an empty list, as state_list).
std::string augmented_state_list(const Augmentation& aug, const std::vector<int>& states);

/// Design of an augmented observer at one speed: the base design and the augmented gains.
struct AugmentedDesign {
  ObserverDesign base;     ///< the 14-state design (operating point, linearization, weights)
  Augmentation augmentation;
  AugmentedModel model;    ///< n = 14 + k
  AugmentedObservability observability;
  Eigen::MatrixXd G;       ///< n x m continuous gain (CARE), zero rows on decoupled states
  Eigen::VectorXcd observer_eigenvalues;  ///< of A_a - G C_a on the detectable part, slowest first
  double riccati_residual = 0.0;
  // Discrete form (exact ZOH + DARE, current-estimate gain), when base.discrete is set.
  double dt = 0.0;          ///< [s]
  Eigen::MatrixXd Ad, Bd;   ///< n x n, n x 4
  Eigen::MatrixXd L;        ///< n x m filter gain
  /// The DARE's data and solution, expanded to n with zero rows and columns on the decoupled states
  /// (observability.decoupled): Qd = int_0^dt e^{A_a s} Q_a e^{A_a^T s} ds (Van Loan) on the kept
  /// states, Rd = R / dt, P the steady a-priori covariance P_{k|k-1} (L = P C_a^T (C_a P C_a^T + Rd)^-1).
  Eigen::MatrixXd Qd;       ///< n x n [state unit^2]
  Eigen::MatrixXd Rd;       ///< m x m [output unit^2]
  Eigen::MatrixXd P;        ///< n x n [state unit^2]
  Eigen::VectorXcd discrete_eigenvalues;  ///< of (I - L C_a) A_d on the detectable part, largest |z| first
  double discrete_riccati_residual = 0.0;

  int states() const { return static_cast<int>(model.A.rows()); }
  double slowest_pole() const;  ///< max Re of observer_eigenvalues [1/s]
};

/// Augments a finished base design and solves the CARE (and the DARE at base.discrete's rate).
/// Throws std::runtime_error if the augmented pair is not detectable (naming the disturbances).
AugmentedDesign design_augmented(const VehicleParams& p, const ObserverDesign& base, const Augmentation& aug,
                                 const DesignOptions& opt = {});

}  // namespace moto::obs
