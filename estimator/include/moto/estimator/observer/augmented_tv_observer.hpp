// Time-varying (Riccati-recursion) runtime of the discrete augmented observer (docs/observer.md
// sec. 11.1): the Kalman filter of the design's own discrete augmented pair, whose gain K_k starts
// from a prior covariance P_0 and converges to the steady DARE gain L of AugmentedDiscreteObserver.
//
// Model (deviations z = [X - X*; d], n = 14 + k states, m outputs; AugmentedDesign at one speed,
// or Ad, Bd, C_a, D, Qd, Rd, X*, u*, y* interpolated at the estimated speed as
// AugmentedScheduledObserver interpolates):
//   z_{k+1} = Ad z_k + Bd du_k + w_k,  cov(w) = Qd = int_0^dt e^{A_a s} Q_a e^{A_a^T s} ds (Van Loan),
//   dy_k    = C_a z_k + D du_k + v_k,  cov(v) = Rd = R / dt,
// the pair whose DARE design_augmented solves. Recursion, current-estimate timing (SampleUse::current,
// as AugmentedDiscreteObserver; observer.hpp):
//   k >= 1:  z_{k|k-1} = Ad z_{k-1|k-1} + Bd du_{k-1},        P_{k|k-1} = Ad P_{k-1|k-1} Ad^T + Qd
//   k >= 0:  S_k = C_a P_{k|k-1} C_a^T + Rd,                  K_k = P_{k|k-1} C_a^T S_k^-1
//            z_{k|k} = z_{k|k-1} + K_k (dy_k - C_a z_{k|k-1} - D du_k)
//            P_{k|k} = (I - K_k C_a) P_{k|k-1} (I - K_k C_a)^T + K_k Rd K_k^T   (Joseph form), symmetrized
// with P_{0|-1} = P_0 and z_{0|-1} = [X_hat_0 - X*; d_0]. The covariance runs on the kept states
// (the decoupled ones, psi in `body`, removed as in the design: their gain rows are 0, open loop).
// For a fixed design and any P_0 >= 0, P_{k|k-1} -> the DARE's P and K_k -> L (the pair is detectable
// and Qd > 0 on the kept states); P_0 = the DARE's P gives K_k = L at every k. With the adaptive
// process noise below this holds only while s_k = 1: with s_k held at s_min, K_k tends to the DARE
// gain of the pair with s_min Qd, not L (the scale moves with the data, so in general no limit).
//
// Prior P_0 (time_varying_prior(), or set_prior()): diag(state_scale_i^2) on the 14 base states (the design's nominal magnitudes,
// 0.1 rad, 0.1 m/s lateral, 1 m/s forward, 100 N: the paper initial estimate's force error at about one
// standard deviation, as the EKF's prior, docs/observer.md sec. 10.7) and diag(prior_std_i^2) on the
// disturbances (the augmentation file's prior_std; required: Augmentation::has_prior()).
//
// reset(X_hat_0) sets the base prior and restarts P at P_0; the disturbance estimate d is 0 at
// construction (or set_disturbances) and is kept by reset, as the steady runtimes. t_k - t_{k-1} must
// equal the designs' dt (relative 1e-9). Copy semantics: a value (copies the designs' data); a copy forks
// the estimate, the covariance and the clock.
// Cost per step, r = kept states, m outputs: the interpolation (~6 n^2 + 2 m^2 flops, skipped for one
// design), Ad P Ad^T (4 r^3), S and C P (2 m r^2 + 2 m^2 r), Cholesky of S and its solve (m^3/3 + 2 m^2 r),
// Joseph form ((I - K C): 2 m r^2; its two products with P: 4 r^3; K Rd K^T: 2 m^2 r + 2 m r^2):
// 4 r^3 + 4 m r^2 + 2 m^2 r; total ~ 8 r^3 + 6 m r^2 + 6 m^2 r ~ 7.9e4 flops at r = 19, m = 8
// (5.5e4 + 1.7e4 + 7.3e3; the m^3/3 term, 171, aside); measured ~10 us (one design)
// and ~13 us (11-point schedule) CPU, 57x the steady step, 0.24x the EKF's (docs/benchmarks.md).
// No allocation in update() (buffers and the LLT sized at construction; augmented_tv_observer_test).
//
// Adaptive process noise (optional: the augmentation's [adaptation], NoiseAdaptation; docs/observer.md
// sec. 11.2). The prediction uses Q_k = s_k Qd with s_k in [s_min, 1], s_0 = 1, driven by the normalised
// innovation squared e_k = nu_k^T S_k^-1 nu_k (nu_k the innovation, S_k = C_a P_{k|k-1} C_a^T + Rd; chi-square
// with m degrees of freedom for a consistent filter, independent over k):
//   E_k = sum of the last c = min(k + 1, N) values e_j, N = round(T_w / dt) (the window),
//   E_k > chi2_{1-alpha}(c m)  =>  s_{k+1} = 1   (the model does not explain the data),
//   otherwise                      s_{k+1} = max(s_min, s_k exp(-dt / T_f)),
// with alpha = 1e-3 fixed (kNisFalseAlarm) and the quantile by Wilson-Hilferty (chi_square_upper).
// alpha is a per-test level: the window is tested at every sample, so under a consistent filter the
// false resets of s to 1 come at a rate per unit time, not once per run (docs/observer.md sec. 11.2
// gives the rate at the opt-in file's values). The NIS is computed at every step (nis()); without the
// option s_k = 1 and the filter is the one above bit for bit (with floor = 1, s_k stays 1 and the
// adaptive branch multiplies Qd by exactly 1.0: the same filter bit for bit, augmented_tv_observer_test).
// Allowed: 0 < floor <= 1, dt <= window <= kMaxNisWindow, fall_time > 0, input_threshold 0 (off) or > 0 and
// finite with 0 <= input_hold <= kMaxNisWindow, alarm_fall_time 0 (off) or > 0 and finite (std::invalid_argument
// otherwise; the files refuse floor = 1 and name the key). The window buffer and the bounds are sized
// at construction (no allocation); reset restarts s at 1 and empties the window. Cost: the NIS, a triangular solve (m^2 flops), and the
// window sum (N adds): measured 1.00..1.06x the fixed-Qd step (docs/benchmarks.md). The C headers
// (gain_header.hpp) carry the steady gain L only, neither the recursion nor this adaptation.
//
// Input-activity trigger (optional: NoiseAdaptation::input_threshold, input_hold; docs/observer.md
// sec. 11.3). The rider's steering torque tau_k = u_k(iu::tau) is known to the observer; its recent
// level is the exponential mean with the window's time constant T_w,
//   l_{-1} = tau_0,   l_k = l_{k-1} + (1 - exp(-dt / T_w)) (tau_k - l_{k-1}),
// and the trigger fires at sample k when |tau_k - l_{k-1}| > tau_th (input_threshold [N m]). Then
//   s_{k+1} = 1 and h_{k+1} = H = round(T_h / dt) (input_hold T_h [s]);
// otherwise, if h_k > 0: s_{k+1} = 1, h_{k+1} = h_k - 1 (the hold, whatever the NIS); otherwise the NIS rule
// above. So s_{k+1} = 1 for the prediction that carries the departed input B_d du_k, and stays 1
// for H more samples after the last trigger before it falls. A constant torque never fires (l stays
// tau_0 exactly). Without the trigger h stays 0 and the rule is the one above bit for bit.
//
// Fall after an alarm (optional: NoiseAdaptation::alarm_fall_time T_a [s] > 0; docs/observer.md sec. 11.6).
// a_k = 1 once E_j > chi2_{1-alpha}(c m) at some update j <= k since construction or reset (an NIS
// alarm; the input trigger does not set it), else 0; the fall of the rule above becomes
//   s_{k+1} = max(s_min, s_k f_k),   f_k = exp(-dt / T_f) while a_k = 0,   exp(-dt / T_a) once a_k = 1,
// so s falls at fall_time from the run's start and at alarm_fall_time after the first alarm. Without the
// key f_k = exp(-dt / T_f) at every k (the same double): the rule above bit for bit. reset clears a.
#pragma once

#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include "moto/estimator/observer/augmentation.hpp"
#include "moto/estimator/observer/observer.hpp"

namespace moto::obs {

/// P_0 of the recursion, n x n [state unit^2] (header): diag(state_scale(0..13)^2, prior_std_i^2).
/// Throws std::invalid_argument if the augmentation has no prior_std (Augmentation::has_prior()).
Eigen::MatrixXd time_varying_prior(const AugmentedDesign& d);

/// P0 (n x n [state unit^2], an augmented estimator's prior) with the states `states` (augmented indices in
/// [14, n)) given the variances std^2 (std: states.size() [state unit]) and no covariance to any other
/// state: the prior a standstill calibration sets (docs/observer.md sec. 11.9), for the time-varying gain
/// (time_varying_prior_with) and the Kalman filters (sec. 10.8) alike. Throws std::invalid_argument for a
/// size mismatch or an index outside [14, n).
Eigen::MatrixXd prior_with(Eigen::MatrixXd P0, const std::vector<int>& states, const Eigen::VectorXd& std);

/// prior_with(time_varying_prior(d), states, std).
Eigen::MatrixXd time_varying_prior_with(const AugmentedDesign& d, const std::vector<int>& states, const Eigen::VectorXd& std);

/// Kept (not decoupled, d.observability.decoupled) state indices of d, ascending: r entries in [0, n),
/// the states the recursion's covariance runs on.
std::vector<Eigen::Index> kept_states(const AugmentedDesign& d);

/// One-sided false-alarm probability of each NIS window test (header): a per-test (per-sample) level.
inline constexpr double kNisFalseAlarm = 1e-3;
/// The standard-normal quantile z of 1 - kNisFalseAlarm [-] (the Wilson-Hilferty input of the bound).
inline constexpr double kNisFalseAlarmZ = 3.090232306167813;
/// Longest NIS window [s] (the files refuse more): the window is the horizon over which the model is
/// taken as right, far beyond any manoeuvre at 60 s, and N = window / dt stays bounded (12000 samples,
/// 96 kB, at 200 Hz) so the buffer and the bound loop cannot blow up on a bad value.
inline constexpr double kMaxNisWindow = 60.0;
/// Upper quantile chi2_p(dof) of a chi-square variable with dof > 0 degrees of freedom at the
/// standard-normal quantile z of p (Wilson-Hilferty, as chi_square_band_95:
/// dof (1 - a + z sqrt(a))^3, a = 2 / (9 dof); at z = 3.09 against the exact quantile the relative
/// error is < 1 % for dof >= 8 (0.74 % at 8, 0.22 % at 24) and < 1e-3 only from dof >= 48; it lies
/// above the exact quantile, so the test is conservative).
double chi_square_upper(double dof, double z);

class AugmentedTimeVaryingObserver final : public Observer, public DisturbanceStates {
 public:
  /// designs: one or more discrete augmented designs at ascending speeds with one sample time, one
  /// augmentation with prior_std (has_prior()), the same decoupled states and their Qd, Rd (designed
  /// or read from a gains file that carries them). Throws std::invalid_argument otherwise.
  explicit AugmentedTimeVaryingObserver(const std::vector<AugmentedDesign>& designs);
  const State& estimate() const override { return X_hat_; }
  double gain_speed() const override { return speed_; }
  int outputs() const override { return static_cast<int>(y_star_.size()); }
  SampleUse sample_use() const override { return SampleUse::current; }
  const DisturbanceStates* disturbance_states() const override { return this; }
  /// Replaces P_0 (n x n symmetric PSD [state unit^2]; its kept block is used) and restarts P at it
  /// (e.g. the DARE's P: then K_k = L at every k).
  void set_prior(const Eigen::MatrixXd& P0);
  // covariance() stays null (Observer): P_{k|k} has no entry for the decoupled psi, whose error the
  // design leaves open loop, so it is not a 14-state covariance for a NEES.
  /// P_{k|k} on all n states [state unit^2] (zero on the decoupled states; allocates: tests, export).
  Eigen::MatrixXd full_covariance() const;
  /// K_k of the last update, n x m (zero rows on the decoupled states).
  const Eigen::MatrixXd& gain() const { return K_; }
  /// Disturbance estimates d (k entries, units of unit_of(kind)).
  Eigen::VectorXd disturbances() const override { return d_; }
  /// Sets d (k entries, units of unit_of(kind)) into the fixed storage; throws std::invalid_argument
  /// if d has not k entries (a resize would reallocate and break the z = [X - X*; d] layout).
  void set_disturbances(const Eigen::VectorXd& d);
  const Augmentation& augmentation() const override { return aug_; }
  double dt() const { return dt_; }
  /// s_k [-] of the last update's prediction (1 without the adaptation; header).
  double noise_scale() const override { return s_used_; }
  /// e_k = nu_k^T S_k^-1 nu_k [-] of the last update.
  double nis() const { return nis_; }
  /// Window sum E_k and its bound chi2_{1-alpha}(c m) of the last update (0, 0 without the adaptation).
  double nis_window_sum() const override { return nis_sum_; }
  double nis_window_bound() const override { return nis_count_ > 0 ? nis_bound_(nis_count_ - 1) : 0.0; }
  /// N [samples] of the window (0 without the adaptation).
  int nis_window() const override { return static_cast<int>(nis_buf_.size()); }
  /// True when the last update's steering torque fired the input trigger (header; false without it).
  bool input_triggered() const { return triggered_; }
  /// l_k [N m], the steering torque's recent level after the last update (0 before the first, or without the trigger).
  double input_level() const { return u_level_; }
  /// h [samples] of the hold left after the last update (H = round(input_hold / dt) after a trigger).
  int input_hold_left() const { return hold_left_; }
  /// Resets of s to 1 from below since construction or reset(), by cause: counted at update k >= 1
  /// when s_k = 1 and s_{k-1} < 1 (the scales noise_scale() returned), as an NIS alarm's
  /// (nis_resets) or as the input trigger's (input_resets; the trigger or its hold set s_k, also when an
  /// NIS alarm fired at the same update).
  int nis_resets() const override { return nis_resets_; }
  int input_resets() const override { return input_resets_; }
  /// a_k (header, "Fall after an alarm"): an NIS alarm has fired since construction or reset().
  bool alarmed() const { return alarmed_; }

 private:
  struct Point {
    double speed;
    State X_star;
    Input u_star;
    Eigen::VectorXd y_star;
    Eigen::MatrixXd Ad, Bd, C, D;  ///< n x n, n x 4, m x n, m x 4
    Eigen::MatrixXd Adr, Cr, Qdr, Rd;  ///< the kept-state blocks: r x r, m x r, r x r, m x m
  };
  void start(const SensorSample& s) override;
  void advance(const SensorSample& prev, const SensorSample& s, double dt) override;
  void restart(const State& X_hat_0) override;
  void interpolate();  ///< the work matrices at the speed of X_hat_ (clamped to the grid)
  void step(const SensorSample* prev, const SensorSample& s);
  void covariance_update();  ///< S, K_k and the Joseph form from Pp_ into P_
  std::vector<Point> points_;       ///< the designs, ascending speed [m/s]
  std::vector<Eigen::Index> kept_;  ///< kept[i] = full index of kept state i (r entries)
  Augmentation aug_;
  double dt_;                       ///< [s] the designs' sample time
  double speed_;                    ///< [m/s] speed of the last interpolation (clamped to the grid)
  Eigen::MatrixXd P0_;              ///< r x r prior on the kept states [state unit^2]
  // Interpolated data of the step (preallocated; n = 14 + k states, m outputs, r kept states).
  State X_star_;                    ///< 14 operating point [state units]
  Input u_star_;                    ///< 4 operating input [input units]
  Eigen::VectorXd y_star_;          ///< m operating outputs [output units]
  Eigen::MatrixXd Ad_, Bd_, C_, D_;  ///< n x n [-], n x 4, m x n, m x 4 [output unit / state or input unit]
  Eigen::MatrixXd Adr_, Cr_;        ///< r x r, m x r: Ad, C_a on the kept states
  Eigen::MatrixXd Qdr_, Rd_;        ///< r x r [state unit^2], m x m [output unit^2]: Qd kept block, Rd
  // Recursion state and buffers (preallocated).
  Eigen::MatrixXd P_, Pp_;          ///< r x r [state unit^2]: P_{k|k}, P_{k|k-1}
  Eigen::MatrixXd T_, IKC_;         ///< r x r work: products, I - K C_a
  Eigen::MatrixXd CP_;              ///< m x r work: C_a P, then S^-1 C_a P, then Rd K^T
  Eigen::MatrixXd S_;               ///< m x m [output unit^2] innovation covariance
  Eigen::MatrixXd Kr_, K_;          ///< r x m, n x m [state unit / output unit]: K_k kept rows, full (0 on decoupled)
  Eigen::LLT<Eigen::MatrixXd> llt_;  ///< Cholesky of S (m x m)
  Eigen::VectorXd z_, zp_;          ///< n [state units]: z_{k|k} (and z_{k-1|k-1} before the step), z_{k|k-1}
  Eigen::VectorXd innov_;           ///< m [output units] innovation
  Eigen::VectorXd d_;               ///< k disturbance estimates [unit_of(kind)]
  State X_hat_;                     ///< 14 estimate [state units]
  // Adaptive process noise (header; sizes fixed at construction).
  void adapt(double tau);           ///< the NIS window, the input trigger (tau [N m], u_k(iu::tau)) and s_{k+1}
  Eigen::VectorXd w_;               ///< m work: L^-1 nu (S = L L^T)
  double nis_ = 0.0;                ///< e_k [-]
  double s_ = 1.0, s_used_ = 1.0;   ///< [-] s_{k+1} (next prediction), s_k (last one)
  double fall_ = 1.0;               ///< [-] exp(-dt / T_f)
  double alarm_fall_ = 1.0;         ///< [-] exp(-dt / T_a) (fall_ without alarm_fall_time)
  bool alarmed_ = false;            ///< a_k: an NIS alarm has fired (header, "Fall after an alarm")
  Eigen::VectorXd nis_buf_;         ///< N last e_j (ring), empty without the adaptation
  Eigen::VectorXd nis_bound_;       ///< N bounds chi2_{1-alpha}(c m), c = 1..N
  int nis_head_ = 0, nis_count_ = 0;  ///< next ring slot; values held (<= N)
  double nis_sum_ = 0.0;            ///< E_k [-]
  double level_gain_ = 0.0;         ///< [-] 1 - exp(-dt / T_w) (input trigger)
  double u_level_ = 0.0;            ///< [N m] l_k
  bool level_set_ = false;          ///< l_{-1} = tau_0 taken at the first update
  bool triggered_ = false;          ///< the last update fired the input trigger
  int hold_n_ = 0, hold_left_ = 0;  ///< H and h [samples]
  bool s_from_input_ = false;       ///< s_{k+1} = 1 was set by the input trigger or its hold
  int nis_resets_ = 0, input_resets_ = 0;  ///< resets of s to 1 from below, by cause (nis_resets())
};

}  // namespace moto::obs
