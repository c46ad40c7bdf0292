// Process and measurement models of the Kalman filters (ekf.hpp, ukf.hpp), and the mapping of the
// observer design weights (weights.hpp) to discrete-time noise covariances. Details:
// docs/observer.md, section "Kalman filters".
//
// A filter sees a sampled model with additive Gaussian noise, sample time dt:
//
//   x_{k+1} = f(x_k, u_k) + w_k,   w_k ~ N(0, Qd(x_k, u_k))     u_k held over [t_k, t_k+1)
//   y_k     = g(x_k, u_k) + v_k,   v_k ~ N(0, Rd)               y_k read at t_k, with u_k
//
// f is the flow of x' = a(x, u) over dt with u held, Phi = df/dx its transition matrix,
// Qd = int_0^dt e^{A s} Q e^{A^T s} ds (Van Loan) for a continuous white process noise of
// intensity Q [state unit^2 / s] on x', Rd = R / dt for a continuous white measurement noise of
// spectral density R [output unit^2 s] sampled at 1/dt (sigma_i^2 = noise_density_i^2 f_s).
// KalmanModel is that model as an interface: LinearKalmanModel (an LTI plant, exact ZOH) and
// JourdainKalmanModel (eq. (40c) with the sensor map y = g(X, h(X, u))) implement it.
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include "moto/estimator/dynamics/model.hpp"
#include "moto/estimator/equilibrium.hpp"
#include "moto/estimator/observer/weights.hpp"
#include "moto/estimator/sensors.hpp"

namespace moto {
struct HWorkspace;  // dynamics/h_workspace.hpp
}

namespace moto::obs {

/// Discrete transition of the linearization over one sample period.
struct KalmanTransition {
  Eigen::MatrixXd Phi;  ///< n x n [-], df/dx (e^{A dt} for a held input)
  Eigen::MatrixXd Qd;   ///< n x n [state unit^2], Van Loan integral of Q over dt
};

/// Linearization of the measurement at (x, u): y ~ y0 + C dx + D du.
struct KalmanOutput {
  Eigen::VectorXd y0;  ///< m, g(x, u) [output units]
  Eigen::MatrixXd C;   ///< m x n
  Eigen::MatrixXd D;   ///< m x p (informational: u_k is known, it enters through y0)
};

/// What the EKF takes from the model at one point (x, u), from one Jacobian evaluation there: the
/// prediction from (x, u) and the output Jacobian that the update after it uses (ekf.hpp).
struct KalmanLinearization {
  Eigen::VectorXd x_next;  ///< n, f(x, u) [state units]
  Eigen::MatrixXd Phi;     ///< n x n [-], df/dx
  Eigen::MatrixXd Qd;      ///< n x n [state unit^2]
  Eigen::MatrixXd C;       ///< m x n, dg/dx at (x, u)
  Eigen::MatrixXd D;       ///< m x p, dg/du at (x, u) (informational)
};

/// The sampled model of the header comment. Constant data; every call is const and thread-safe.
class KalmanModel {
 public:
  virtual ~KalmanModel() = default;
  virtual int states() const = 0;   ///< n
  virtual int inputs() const = 0;   ///< p
  virtual int outputs() const = 0;  ///< m
  virtual double dt() const = 0;    ///< sample time [s]
  /// x_{k+1} = f(x_k, u_k): x n [state units], u p [input units].
  virtual Eigen::VectorXd propagate(const Eigen::VectorXd& x, const Eigen::VectorXd& u) const = 0;
  /// Phi and Qd of f at (x, u) (EKF covariance prediction).
  virtual KalmanTransition transition(const Eigen::VectorXd& x, const Eigen::VectorXd& u) const = 0;
  /// y = g(x, u), m [output units].
  virtual Eigen::VectorXd measure(const Eigen::VectorXd& x, const Eigen::VectorXd& u) const = 0;
  /// g(x, u) with its Jacobians C, D (EKF measurement update).
  virtual KalmanOutput output(const Eigen::VectorXd& x, const Eigen::VectorXd& u) const = 0;
  /// Qd at (x, u) alone (UKF: no Phi needed).
  virtual Eigen::MatrixXd process_covariance(const Eigen::VectorXd& x, const Eigen::VectorXd& u) const = 0;
  /// Rd, m x m [output unit^2] (constant).
  virtual const Eigen::MatrixXd& measurement_covariance() const = 0;
  /// propagate, transition and output at one (x, u) into `out` (reused: no allocation once sized).
  /// The default calls the three; a model with a shared Jacobian evaluation overrides it.
  virtual void linearize(const Eigen::VectorXd& x, const Eigen::VectorXd& u, KalmanLinearization& out) const;
  /// Sigma-point prediction around x (n): Y.col(i) = f_x(X.col(i), u) for the columns of X (n x N),
  /// and Qd at (x, u). The default is f_x = propagate and Qd = process_covariance(x, u); a model may
  /// use the linearization at x for every point (JourdainKalmanModel). Y and Qd are resized.
  virtual void propagate_points(const Eigen::MatrixXd& X, const Eigen::VectorXd& x, const Eigen::VectorXd& u,
                                Eigen::MatrixXd& Y, Eigen::MatrixXd& Qd) const;
  /// Sigma-point measurement: Z.col(i) = g(X.col(i), u) for the columns of X (n x N); Z (m x N) is
  /// resized. The default calls measure per column; JourdainKalmanModel shares one workspace.
  virtual void measure_points(const Eigen::MatrixXd& X, const Eigen::VectorXd& u, Eigen::MatrixXd& Z) const;
};

/// Rd = R / dt: covariance of the sample of a continuous white noise of spectral density R
/// [output unit^2 s] at rate 1/dt (R: m x m, dt > 0 [s]). Throws std::invalid_argument on dt <= 0.
Eigen::MatrixXd sampled_measurement_covariance(const Eigen::MatrixXd& R, double dt);

/// LTI plant x' = A x + B u + noise (intensity Q), y = C x + D u + noise (density R), sampled by
/// exact ZOH at dt: f(x, u) = Ad x + Bd u, Phi = Ad, Qd = Van Loan (constant, precomputed).
class LinearKalmanModel final : public KalmanModel {
 public:
  /// A n x n [1/s], B n x p, C m x n, D m x p, Q n x n [state^2/s], R m x m [output^2 s], dt [s].
  LinearKalmanModel(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& C,
                    const Eigen::MatrixXd& D, const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R, double dt);
  int states() const override { return static_cast<int>(Ad_.rows()); }
  int inputs() const override { return static_cast<int>(Bd_.cols()); }
  int outputs() const override { return static_cast<int>(C_.rows()); }
  double dt() const override { return dt_; }
  Eigen::VectorXd propagate(const Eigen::VectorXd& x, const Eigen::VectorXd& u) const override;
  KalmanTransition transition(const Eigen::VectorXd& x, const Eigen::VectorXd& u) const override;
  Eigen::VectorXd measure(const Eigen::VectorXd& x, const Eigen::VectorXd& u) const override;
  KalmanOutput output(const Eigen::VectorXd& x, const Eigen::VectorXd& u) const override;
  Eigen::MatrixXd process_covariance(const Eigen::VectorXd&, const Eigen::VectorXd&) const override { return Qd_; }
  const Eigen::MatrixXd& measurement_covariance() const override { return Rd_; }
  const Eigen::MatrixXd& Ad() const { return Ad_; }
  const Eigen::MatrixXd& Qd() const { return Qd_; }

 private:
  double dt_;
  Eigen::MatrixXd Ad_, Bd_, C_, D_, Qd_, Rd_;
};

namespace detail {
/// Jacobians of the Jourdain model at (X, u): with `state`, A = dh/dX, B = dh/du (eq. (40c)); when
/// `set` is not null, C, D of y = g(X, h(X, u)), by moto::linearize and moto::linearize_outputs
/// (exact forward AD; a fresh Model per call). JourdainKalmanModel evaluates the same Jacobians on
/// its held Model instead (equal C bitwise, kalman_model_test).
struct Jacobians {
  Linearization lin;         ///< A 14 x 14, B 14 x 4, h0 (unset without `state`)
  OutputLinearization out;   ///< y0, C m x 14, D m x 4 (empty when set is null)
};
Jacobians jacobians(const VehicleParams& p, const ModelConfig& cfg, bool state, const SensorSet* set,
                    const State& X, const Input& u);
}  // namespace detail

/// The Jourdain model, eq. (40c), with the sensor set's output map, as a KalmanModel on the 14
/// states of eq. (3e) (psi included) and the 4 inputs [N m]. docs/observer.md sec. 10.1 and 10.6.
///  - f: the exact zero-order-hold step of the linearization at (x, u) (exponential Euler,
///    exponential Rosenbrock-Euler): f(x, u) = x + Gamma h(x, u), Gamma = int_0^dt e^{A s} ds,
///    A = dh/dX at (x, u); one evaluation of h and of A per step, exact for a linear h, local error
///    O(dt^3) (second derivatives of h), stable for every decaying mode however stiff;
///  - Phi = e^{A dt}, Qd = int_0^dt e^{A s} Q e^{A^T s} ds and Gamma from one fixed-size series
///    (exp_discretize.hpp in the sources), so Phi is exactly df/dx of the linearization;
///  - sigma points (propagate_points): f_x(chi, u) = chi + Gamma(x) h(chi, u) with the Gamma of the
///    mean x: one h per point;
///  - flow(): the reference flow, classical RK4 over dt with u held, n_sub = ceil(dt lambda_fast /
///    kRk4HLambda) equal substeps, lambda_fast = max(|v_x|, v_min) / min(sigma_x, sigma_y) of both
///    tyres [1/s] (the fastest tyre-relaxation eigenvalue V/sigma, eq. (9) as corrected), at the
///    state propagated: the plant of the consistency tests and the yardstick of f;
///  - Q = process_weights(weights), R = measurement_weights(weights, set), Rd = R / dt.
/// Every call evaluates on one Model held by the object with workspaces on the stack, the Jacobian
/// workspace one per thread (const and thread-safe).
class JourdainKalmanModel final : public KalmanModel {
 public:
  /// h lambda_fast per substep: at z = h lambda = -0.5 RK4's amplification R(z) is within 2.8e-4
  /// of e^z, and the real-axis stability limit 2.785 is far away. V / sigma_x bounds the spectral
  /// radius of A = dh/dX from above at straight running (measured h rho(A) = 0.29..0.48 at 50..250
  /// km/h, tested in ekf_test): 6 / 9 / 12 substeps per 5 ms at 50 / 80 / 100 km/h.
  static constexpr double kRk4HLambda = 0.5;

  /// dt > 0 [s] (default: 1 / set.rate_hz when dt <= 0).
  JourdainKalmanModel(const VehicleParams& p, const ModelConfig& cfg, const SensorSet& set,
                      const DesignWeights& weights, double dt = -1.0);
  int states() const override { return ix::n; }
  int inputs() const override { return iu::n; }
  int outputs() const override { return set_.size(); }
  double dt() const override { return dt_; }
  Eigen::VectorXd propagate(const Eigen::VectorXd& x, const Eigen::VectorXd& u) const override;
  KalmanTransition transition(const Eigen::VectorXd& x, const Eigen::VectorXd& u) const override;
  Eigen::VectorXd measure(const Eigen::VectorXd& x, const Eigen::VectorXd& u) const override;
  KalmanOutput output(const Eigen::VectorXd& x, const Eigen::VectorXd& u) const override;
  Eigen::MatrixXd process_covariance(const Eigen::VectorXd& x, const Eigen::VectorXd& u) const override;
  const Eigen::MatrixXd& measurement_covariance() const override { return Rd_; }
  /// One Jacobian evaluation at (x, u): f, Phi, Qd and C, D.
  void linearize(const Eigen::VectorXd& x, const Eigen::VectorXd& u, KalmanLinearization& out) const override;
  /// One Jacobian evaluation at x and one h per column of X (n x N).
  void propagate_points(const Eigen::MatrixXd& X, const Eigen::VectorXd& x, const Eigen::VectorXd& u,
                        Eigen::MatrixXd& Y, Eigen::MatrixXd& Qd) const override;
  /// measure per column of X (n x N) on one Data workspace.
  void measure_points(const Eigen::MatrixXd& X, const Eigen::VectorXd& u, Eigen::MatrixXd& Z) const override;
  /// The reference flow of eq. (40c) over dt with u held (RK4, substeps(x) substeps), n [state units].
  Eigen::VectorXd flow(const Eigen::VectorXd& x, const Eigen::VectorXd& u) const;
  /// RK4 substeps used by flow() at state x.
  int substeps(const Eigen::VectorXd& x) const;
  const Eigen::MatrixXd& Q() const { return Q_; }
  const SensorSet& sensors() const { return set_; }
  const ModelConfig& config() const { return cfg_; }

 private:
  VehicleParams p_;
  ModelConfig cfg_;
  SensorSet set_;
  double dt_;
  double sigma_min_;  ///< [m] smallest relaxation length of both tyres
  Model model_;       ///< the model constants of (p_, cfg_), derived once for every evaluation of h and its Jacobian
  Eigen::MatrixXd Q_, Rd_;

  friend class AugmentedJourdainKalmanModel;  // evaluates h, its Jacobian and Q on this model (kalman_augmented_model.hpp)
  friend class HeaveKalmanModel;              // the same, and the linearization and measurement below (kalman_heave_model.hpp)

  /// A, B, h0 at (x, u) on model_; with `out`, also y0, C, D of the sensor set.
  void jacobian_pass(const State& x, const Input& u, Linearization& lin, OutputLinearization* out) const;
  /// linearize() at (x, u), also returning the Jacobian pass's A, B, h0 in lin.
  void linearize_at(const State& x, const Input& u, KalmanLinearization& out, Linearization& lin) const;
  /// g(X, h(X, u)) on model_ with the workspace w; Xd receives X_dot = h(X, u) (zero when the set
  /// does not need it).
  Eigen::VectorXd measure_on(HWorkspace& w, const State& X, const Input& u, State& Xd) const;
  /// propagate_points on the first 14 rows of the points X (n x N, n >= 14, evaluated in
  /// sigma_column order of n) and of the mean x (n): writes Y's first 14 rows (Y sized n x N) and Qd (14 x 14).
  void propagate_points_at(const Eigen::MatrixXd& X, const Eigen::VectorXd& x, const Input& u, Eigen::MatrixXd& Y,
                           Eigen::MatrixXd& Qd) const;
};

}  // namespace moto::obs

namespace moto::obs::detail {
/// (P + P^T) / 2, checked positive definite by LLT. Throws std::runtime_error
/// "<filter>: <step>: covariance is not positive definite (...)" otherwise, or on a non-finite entry.
Eigen::MatrixXd symmetric_pd(const Eigen::MatrixXd& P, const char* filter, const char* step);
/// P <- (P + P^T) / 2 in place (P: r x r); throws std::runtime_error "<filter>: <step>: covariance is
/// not positive definite (...)" unless every entry is finite and the diagonal positive (necessary
/// conditions of PD, O(r^2)).
void symmetrize_checked(Eigen::MatrixXd& P, const char* filter, const char* step);
/// llt <- LLT of the symmetric P (r x r); throws as symmetric_pd if it fails (P not PD).
void factor_pd(const Eigen::MatrixXd& P, Eigen::LLT<Eigen::MatrixXd>& llt, const char* filter, const char* step);
/// Checks the sizes of x0 (n), P0 (n x n), u (p) or y (m) against the model; throws std::invalid_argument.
void check_size(Eigen::Index got, Eigen::Index want, const char* filter, const char* what);
/// check_size of a prior x0 (n), P0 (n x n); returns P0 through symmetric_pd.
Eigen::MatrixXd checked_prior(const KalmanModel& m, const Eigen::VectorXd& x0, const Eigen::MatrixXd& P0,
                              const char* filter);
/// Sample bookkeeping shared by the filters: the input u_{k-1} of the previous sample and the count.
struct SampleClock {
  Eigen::VectorXd u_prev;  ///< p, u_{k-1}
  bool have_prev = false;  ///< a previous update exists: predict before the next one
  long k = 0;              ///< updates done
  /// Checks u (p) and y (m); returns have_prev (whether a prediction is due).
  bool begin(const KalmanModel& m, const Eigen::VectorXd& u, const Eigen::VectorXd& y, const char* filter) const;
  void end(const Eigen::VectorXd& u) {
    u_prev = u;
    have_prev = true;
    ++k;
  }
};
}  // namespace moto::obs::detail
