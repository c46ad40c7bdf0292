// Observer design at one straight-running speed (paper sec. 4, docs/observer.md sec. 2): equilibrium X*, u*,
// exact A, B, C, D, observability report, gain G from the dual LQR CARE (steady-state Kalman
// form) on the detectable part, and the sampled form (exact ZOH + DARE). A design is constant
// data: the runtime observers (observer.hpp) only read it. Details: docs/observer.md.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "moto/estimator/equilibrium.hpp"
#include "moto/estimator/linear/care.hpp"
#include "moto/estimator/observer/observability_report.hpp"
#include "moto/estimator/observer/weights.hpp"
#include "moto/estimator/sensors.hpp"

namespace moto::obs {

struct DesignOptions {
  /// Sample rate of the discrete design [Hz]: < 0 (default) takes set.rate_hz, 0 designs the
  /// continuous observer only, > 0 that rate.
  double rate_hz = -1.0;
  ObservabilityOptions observability;
  /// Passed to linear::solve_care / solve_dare (residual_limit 1e-9: docs/observer.md sec. 2).
  linear::RiccatiOptions riccati;
};

/// Sampled observer at dt = 1/rate_hz, for x = X - X*, du = u - u*, dy = y - y*:
///   x_{k+1} = Ad x_k + Bd du_k (exact ZOH of (A, B): du held over [t_k, t_k+1)),
///   dy_k = C x_k + D du_k,
/// Kalman DARE on (Ad, C, Qd, Rd) with Qd = int_0^dt e^{As} Q e^{A^T s} ds (Van Loan) and
/// Rd = R / dt (sampled continuous white noise of intensity R). Gain in CURRENT-ESTIMATE (filter)
/// form: x_{k|k} = x_{k|k-1} + L (dy_k - C x_{k|k-1} - D du_k); the equivalent predictor gain is
/// L_predictor = Ad L. Rows of undetectable states are exactly zero in L and L_predictor.
struct DiscreteDesign {
  double rate_hz = 0.0;     ///< [Hz]
  double dt = 0.0;          ///< [s]
  Eigen::MatrixXd Ad;       ///< 14 x 14 [-]
  Eigen::MatrixXd Bd;       ///< 14 x 4 [state unit / (N m)]
  Eigen::MatrixXd Qd;       ///< 14 x 14 [state unit^2] (zero rows/cols on undetectable states)
  Eigen::MatrixXd Rd;       ///< m x m [output unit^2]
  Eigen::MatrixXd L;        ///< 14 x m, current-estimate (filter) gain
  Eigen::MatrixXd L_predictor;  ///< 14 x m, Ad L
  Eigen::MatrixXd P;        ///< 14 x 14 a-priori error covariance (zero on undetectable states)
  /// Eigenvalues z of (I - L C) Ad on the detectable part (|z| < 1), slowest (largest |z|) first.
  Eigen::VectorXcd eigenvalues;
  double riccati_residual = 0.0;  ///< relative DARE residual (linear::dare_residual)
  /// Discrete-time PBH detectability (every unobservable |z| < 1) of (Ad, C), scaled as the
  /// continuous report: false with psi (z = 1 exactly); and with the undetectable states removed.
  bool detectable = false;
  bool detectable_reduced = false;
};

struct ObserverDesign {
  // --- provenance ---
  std::string vehicle_name;
  ModelConfig cfg;
  SensorSet sensors;
  std::string weights_name;
  // --- operating point (docs/model.md sec. 11): straight running at `speed` ---
  double speed = 0.0;        ///< [m/s] v_x*
  State X_star;              ///< X*
  Input u_star;              ///< u* [N m]
  Eigen::VectorXd y_star;    ///< y* = g(X*, h(X*, u*), u*), m entries, channel order of `sensors`
  double equilibrium_residual = 0.0;
  int equilibrium_iterations = 0;
  // --- exact linearization (docs/model.md sec. 12): x_dot = A x + B du, dy = C x + D du ---
  Eigen::MatrixXd A;  ///< 14 x 14
  Eigen::MatrixXd B;  ///< 14 x 4
  Eigen::MatrixXd C;  ///< m x 14
  Eigen::MatrixXd D;  ///< m x 4
  // --- weights and gain ---
  Eigen::MatrixXd Q;  ///< 14 x 14 [state^2/s]
  Eigen::MatrixXd R;  ///< m x m [output^2 s]
  /// 14 x m observer gain of eq. (50a), G = P C^T R^-1 on the detectable part; the rows of
  /// undetectable states are exactly zero (they are propagated open loop).
  Eigen::MatrixXd G;
  Eigen::MatrixXd P;  ///< 14 x 14 CARE solution (zero rows/cols on undetectable states)
  std::vector<int> undetectable_states;  ///< X indices left out of the design (psi in `body`)
  /// Eigenvalues of A - G C on the detectable part [1/s], all Re < 0, slowest (largest Re) first.
  Eigen::VectorXcd observer_eigenvalues;
  /// Open-loop eigenvalues A(j, j) of the undetectable states [1/s] (0 for psi).
  Eigen::VectorXd undetectable_eigenvalues;
  double riccati_residual = 0.0;  ///< relative CARE residual (linear::care_residual), <= 1e-9
  ObservabilityReport observability;
  std::optional<DiscreteDesign> discrete;

  int outputs() const { return static_cast<int>(C.rows()); }
  /// max Re of observer_eigenvalues [1/s]: the slowest error decay rate is -slowest_pole().
  double slowest_pole() const;
};

/// Throws std::invalid_argument ("speed X km/h is out of range; allowed: 10 to 250 km/h") unless
/// speed [m/s] is finite and within [kMinEquilibriumSpeed, kMaxEquilibriumSpeed].
void check_design_speed(double speed);

/// Full design chain at forward speed `speed` [m/s] (10..250 km/h). Throws std::invalid_argument
/// (speed out of range, bad sensor set, singular R, bad weights) or std::runtime_error (no
/// equilibrium, detectable part not detectable, Riccati residual above the limit).
ObserverDesign design_observer(const VehicleParams& p, const ModelConfig& cfg, const SensorSet& set,
                               double speed, const DesignWeights& weights = {},
                               const DesignOptions& opt = {});

/// The same at a given equilibrium (skips the Newton solve).
ObserverDesign design_observer_at(const VehicleParams& p, const ModelConfig& cfg, const SensorSet& set,
                                  const Equilibrium& eq, const DesignWeights& weights = {},
                                  const DesignOptions& opt = {});

/// `set` with wheel_speed_front and wheel_speed_rear channels added (noise density [rad/s/sqrt(Hz)])
/// if it lacks them: the comparison of docs/observer.md sec. 4 ("wheel-speed sensors remove that weakness").
SensorSet with_wheel_speeds(const SensorSet& set, double noise_density = 0.01);

/// The reference slowest observer pole of docs/observer.md sec. 3: identity process weights, R = diag(nd^2), continuous.
double reference_slowest_pole(const VehicleParams& p, const ModelConfig& cfg, const SensorSet& set,
                              double speed);

/// The paper's initial estimate (sec. 5): no slip, v_x = V = theta_f_dot R_f = theta_r_dot R_r,
/// every other state zero (including the tyre forces).
State paper_initial_estimate(const VehicleParams& p, double speed);

}  // namespace moto::obs
