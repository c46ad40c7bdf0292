// Runtime observers (paper eq. (50a); docs/observer.md sec. 5). They read a design (constant data,
// design.hpp / schedule.hpp, or a Kalman model, kalman_observer.hpp) and keep only their estimate
// (and its clock) as state. ONE interface for every variant, fed one sample record
// (sample.hpp: t_k, u_k over [t_k, t_k+1), y_k read at t_k with u_k):
//
//   obs.reset(X_hat_0);                          // prior at the first sample
//   for each sample k:  const State& X_hat_k = obs.update(sample_k);   // estimate AT t_k
//
// so a caller never needs to know which form it holds (no branching on the concrete type).
//
// Timing, with X_hat_k the value update(sample_k) returns, the estimate of X(t_k):
//  - continuous forms (SampleUse::held: LinearObserver, ExtendedObserver, ScheduledObserver)
//    integrate their ODE over [t_{k-1}, t_k] with the previous sample's (u_{k-1}, y_{k-1}) held
//    (zero-order hold of the stream). X_hat_0 = the prior; X_hat_k depends on y_0 .. y_{k-1}.
//  - discrete forms (SampleUse::current: DiscreteObserver, the Kalman filters) predict from
//    t_{k-1} to t_k with u_{k-1} and update with y_k modelled with u_k (the right limit,
//    sample.hpp). X_hat_0 = the prior updated with y_0; X_hat_k depends on y_0 .. y_k.
//    t_k - t_{k-1} must equal the form's sample time (to its jitter tolerance).
// update() throws std::invalid_argument on a wrong y size, a non-finite t or t_k <= t_{k-1}.
//
// Deviation coordinates: x = X - X*, du = u - u*, dy = y - y*. Eq. (50a) writes s and u, which is
// the same only when u* = 0 and y* = 0; at straight running u* = [0, tau_D*, 0, 0] != 0 and
// y* != 0 (e.g. the IMU's f_z = g), so deviations are required.
//
// Copy semantics: every concrete observer is a value (it copies its design's constant data at
// construction); a copy forks the estimate and the sample clock.
#pragma once

#include <memory>

#include <Eigen/Core>

#include "moto/estimator/observer/held_zoh_step.hpp"
#include "moto/estimator/observer/sample.hpp"
#include "moto/estimator/observer/schedule.hpp"

namespace moto::obs {

/// How the estimate at t_k uses the sample stream (header).
enum class SampleUse {
  held,     ///< continuous form: X_hat_k from y_0 .. y_{k-1}, each held over its interval
  current,  ///< discrete form: X_hat_k = x_{k|k}, from y_0 .. y_k
};
const char* to_string(SampleUse);

struct Augmentation;  // augmentation.hpp

/// The disturbance states of a scheduled augmented Luenberger form (docs/observer.md sec. 11:
/// AugmentedScheduledObserver, AugmentedTimeVaryingObserver), read after an update through
/// Observer::disturbance_states(): the augmentation, d_hat_k (k entries, units of unit_of(kind)) and
/// the opt-in adaptive process noise of sec. 11.2: its window N [samples] (0 without it), s_k [-] of
/// the last prediction, the window sum E_k and its bound [-] of the last update (0, 0 without it),
/// and the resets of s to 1 since the reset by cause (an NIS alarm's, the input trigger's of sec.
/// 11.3; 0, 0 without the adaptation).
class DisturbanceStates {
 public:
  virtual Eigen::VectorXd disturbances() const = 0;
  virtual const Augmentation& augmentation() const = 0;
  virtual int nis_window() const { return 0; }
  virtual double noise_scale() const { return 1.0; }
  virtual double nis_window_sum() const { return 0.0; }
  virtual double nis_window_bound() const { return 0.0; }
  virtual int nis_resets() const { return 0; }
  virtual int input_resets() const { return 0; }

 protected:
  ~DisturbanceStates() = default;
};

class Observer {
 public:
  virtual ~Observer() = default;

  /// Consumes sample k (sample.hpp) and returns X_hat_k, the estimate at s.t [14 states, physical
  /// units] (reference valid until the next call). s.y: outputs() entries.
  const State& update(const SensorSample& s);
  /// Restarts the stream: the next update() is sample 0 with prior X_hat_0 (default prior: X*).
  void reset(const State& X_hat_0);
  /// Samples consumed since the last reset.
  long samples() const { return k_; }

  virtual const State& estimate() const = 0;  ///< X_hat_k of the last update (the prior before)
  /// Forward speed [m/s] of the gain in use (the design speed, the scheduled one, or for the
  /// Kalman filters the estimated v_x they are linearized at).
  virtual double gain_speed() const = 0;
  virtual int outputs() const = 0;            ///< m
  virtual SampleUse sample_use() const = 0;
  /// P_{k|k} [state units^2], 14 x 14, for the filters that carry a covariance (Kalman); null otherwise.
  virtual const Eigen::MatrixXd* covariance() const { return nullptr; }
  /// The disturbance states of the scheduled augmented forms (the observer itself: valid while it
  /// lives, values of its last update); null otherwise (Kalman bias states: kalman_augmented_model.hpp).
  virtual const DisturbanceStates* disturbance_states() const { return nullptr; }

 protected:
  /// Sample 0 after a reset (the prior is already set).
  virtual void start(const SensorSample& s) = 0;
  /// Sample k >= 1: from t_{k-1} (sample prev) to t_k = s.t, dt = t_k - t_{k-1} > 0 [s].
  virtual void advance(const SensorSample& prev, const SensorSample& s, double dt) = 0;
  /// Sets the prior.
  virtual void restart(const State& X_hat_0) = 0;

 private:
  SensorSample prev_;  ///< sample k - 1
  long k_ = 0;         ///< samples since the reset
};

/// Continuous linear observer, eq. (50a) in deviations:
///   x_hat' = (A - G C) x_hat + G dy + (B - G D) du.
/// Over [t_{k-1}, t_k] with w = [du_{k-1}; dy_{k-1}] held: x(t_k) = Phi x(t_{k-1}) + Gamma w,
/// (Phi, Gamma) = exact ZOH of (A - G C, [B - G D, G]) at dt (linear::zoh, cached for the last dt).
/// Any dt > 0. SampleUse::held.
class LinearObserver final : public Observer {
 public:
  explicit LinearObserver(const ObserverDesign& d);
  const State& estimate() const override { return X_hat_; }
  double gain_speed() const override { return speed_; }
  int outputs() const override { return static_cast<int>(y_star_.size()); }
  SampleUse sample_use() const override { return SampleUse::held; }

 private:
  void start(const SensorSample&) override {}
  void advance(const SensorSample& prev, const SensorSample& s, double dt) override;
  void restart(const State& X_hat_0) override { X_hat_ = X_hat_0; }
  // constant (from the design)
  double speed_;
  State X_star_;
  Input u_star_;
  Eigen::VectorXd y_star_;
  HeldZohStep step_;  ///< F = A - G C, Bw = [B - G D, G] and the cached step map
  // runtime state
  State X_hat_;
};

/// Discrete observer in current-estimate form (DiscreteDesign, docs/observer.md sec. 2 item 7),
/// with x = X - X*:
///   k >= 1:  x_{k|k-1} = Ad x_{k-1|k-1} + Bd du_{k-1}                (u_{k-1} held over [t_{k-1}, t_k))
///   k >= 0:  x_{k|k}   = x_{k|k-1} + L (dy_k - C x_{k|k-1} - D du_k)  (y_k with u_k, sample.hpp)
/// (x_{0|-1} = the prior), precomposed to x_{k|k} = M x_{k-1|k-1} + Nb du_{k-1} + L dy_k - LD du_k,
/// M = (I - L C) Ad, Nb = (I - L C) Bd, LD = L D. SampleUse::current; t_k - t_{k-1} must equal the
/// design's dt to the relative tolerance `rel_jitter` (a discrete gain is valid at its own rate only;
/// the step always uses the design's dt). Fixed-size Eigen for M outputs (Eigen::Dynamic for any
/// m): no allocation in update().
template <int M>
class DiscreteObserver final : public Observer {
 public:
  using MatX = Eigen::Matrix<double, ix::n, ix::n>;
  using MatU = Eigen::Matrix<double, ix::n, iu::n>;
  using MatY = Eigen::Matrix<double, ix::n, M>;
  using VecY = Eigen::Matrix<double, M, 1>;

  /// rel_jitter: accepted |t_k - t_{k-1} - dt| / dt (default 1e-9: the grid of a synthetic stream).
  explicit DiscreteObserver(const ObserverDesign& d, double rel_jitter = 1e-9);

  /// One step k >= 1 without the virtual call, clock and checks (sizes fixed at compile time):
  /// u_prev = u_{k-1}, u = u_k, y = y_k.
  const State& step_fixed(const Input& u_prev, const Input& u, const VecY& y) {
    State x;  // products into a fresh vector: x_ must not alias the result of Mx_ * x_
    x.noalias() = Mx_ * x_;
    x.noalias() += Nb_ * (u_prev - u_star_);
    x.noalias() += L_ * (y - y_star_);
    x.noalias() -= LD_ * (u - u_star_);
    x_ = x;
    X_hat_ = X_star_ + x_;
    return X_hat_;
  }
  const State& estimate() const override { return X_hat_; }
  double gain_speed() const override { return speed_; }
  int outputs() const override { return static_cast<int>(y_star_.size()); }
  SampleUse sample_use() const override { return SampleUse::current; }
  double dt() const { return dt_; }

 private:
  void start(const SensorSample& s) override;
  void advance(const SensorSample& prev, const SensorSample& s, double dt) override;
  void restart(const State& X_hat_0) override {
    X_hat_ = X_hat_0;
    x_ = X_hat_0 - X_star_;
  }
  // constant (from the design)
  double speed_, dt_, rel_jitter_;
  State X_star_;
  Input u_star_;
  VecY y_star_;
  MatX Mx_, ILC_;  ///< (I - L C) Ad, I - L C
  MatU Nb_, LD_;   ///< (I - L C) Bd, L D
  MatY L_;
  // runtime state
  State x_;      ///< deviation estimate x_{k|k}
  State X_hat_;  ///< X* + x
};

extern template class DiscreteObserver<4>;
extern template class DiscreteObserver<8>;
extern template class DiscreteObserver<Eigen::Dynamic>;

/// Fixed-size DiscreteObserver for m = 4 (paper) or 8 (imu), dynamic otherwise (rel_jitter as the
/// constructor). Throws std::invalid_argument if the design has no discrete part.
std::unique_ptr<Observer> make_discrete_observer(const ObserverDesign& d, double rel_jitter = 1e-9);

/// Extended observer with the design's (continuous) gain and the nonlinear model and output map:
///   X_hat' = h(X_hat, u) + G (y - g(X_hat, h(X_hat, u), u)),
/// over [t_{k-1}, t_k] with (u_{k-1}, y_{k-1}) held, classical RK4 in n = ceil(dt / h_max) equal
/// substeps; h_max = 2 / rho(A - G C) (RK4's real-axis stability limit is 2.785 / |lambda|).
/// SampleUse::held.
class ExtendedObserver final : public Observer {
 public:
  ExtendedObserver(const VehicleParams& p, const ModelConfig& cfg, const ObserverDesign& d);
  const State& estimate() const override { return X_hat_; }
  double gain_speed() const override { return speed_; }
  int outputs() const override { return set_.size(); }
  SampleUse sample_use() const override { return SampleUse::held; }
  double max_substep() const { return h_max_; }  ///< [s]

 private:
  void start(const SensorSample&) override {}
  void advance(const SensorSample& prev, const SensorSample& s, double dt) override;
  void restart(const State& X_hat_0) override { X_hat_ = X_hat_0; }
  State rhs(const State& X, const Input& u, const Eigen::VectorXd& y) const;
  VehicleParams p_;
  ModelConfig cfg_;
  SensorSet set_;
  double speed_;
  Eigen::MatrixXd G_;
  double h_max_;
  State X_hat_;
};

/// Scheduled observer: at t_{k-1} the schedule is interpolated at the estimated forward speed
/// X_hat_{k-1}(v_x) (clamped to the grid) and held over [t_{k-1}, t_k], with (u_{k-1}, y_{k-1}):
///  - Model::linear: X_hat' = A (X_hat - X*) + B du + G (dy - C (X_hat - X*) - D du) with the
///    interpolated A, B, C, D, G, X*, u*, y* (h(X*, u*) = 0, so A (X - X*) + B du approximates h);
///  - Model::extended: X_hat' = h(X_hat, u) + G (y - g(X_hat, h, u)), interpolated G only.
/// RK4 with substeps h_max = 2 / max over the grid of rho(A - G C). SampleUse::held.
class ScheduledObserver final : public Observer {
 public:
  enum class Model { linear, extended };
  ScheduledObserver(const VehicleParams& p, const ModelConfig& cfg, GainSchedule schedule,
                    Model model = Model::linear);
  const State& estimate() const override { return X_hat_; }
  double gain_speed() const override { return point_.speed; }
  int outputs() const override { return static_cast<int>(schedule_.designs.front().C.rows()); }
  SampleUse sample_use() const override { return SampleUse::held; }
  const ScheduledPoint& point() const { return point_; }  ///< interpolated data of the last step
  const GainSchedule& schedule() const { return schedule_; }
  double max_substep() const { return h_max_; }  ///< [s]

 private:
  void start(const SensorSample&) override {}
  void advance(const SensorSample& prev, const SensorSample& s, double dt) override;
  void restart(const State& X_hat_0) override { X_hat_ = X_hat_0; }
  State rhs(const State& X, const Input& u, const Eigen::VectorXd& y) const;
  VehicleParams p_;
  ModelConfig cfg_;
  GainSchedule schedule_;
  Model model_;
  double h_max_;
  ScheduledPoint point_;  ///< runtime: interpolated at the current speed estimate
  State X_hat_;
};

}  // namespace moto::obs
