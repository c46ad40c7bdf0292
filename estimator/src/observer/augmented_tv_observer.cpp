// Time-varying (Riccati-recursion) augmented observer (docs/observer.md sec. 11.1). See
// augmented_tv_observer.hpp.
#include "moto/estimator/observer/augmented_tv_observer.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "kept_states.hpp"
#include "nis_window.hpp"

namespace moto::obs {

std::vector<Eigen::Index> kept_states(const AugmentedDesign& d) {
  return detail::kept_indices(d.states(), d.observability.decoupled);
}

Eigen::MatrixXd time_varying_prior(const AugmentedDesign& d) {
  if (!d.augmentation.has_prior())
    throw std::invalid_argument("time-varying augmented observer: augmentation '" + d.augmentation.name +
                                "' gives no prior_std (the steady gain only)");
  Eigen::VectorXd sigma = d.model.state_scale;  // header: the base states' nominal magnitudes
  for (int i = 0; i < d.augmentation.size(); ++i)
    sigma(ix::n + i) = d.augmentation.states[static_cast<std::size_t>(i)].prior_std;
  return sigma.cwiseAbs2().asDiagonal();
}

Eigen::MatrixXd prior_with(Eigen::MatrixXd P0, const std::vector<int>& states, const Eigen::VectorXd& std) {
  if (static_cast<Eigen::Index>(states.size()) != std.size() || P0.rows() != P0.cols())
    throw std::invalid_argument("prior_with: one std per state and a square prior");
  for (std::size_t j = 0; j < states.size(); ++j) {
    const int s = states[j];
    if (s < ix::n || s >= P0.rows()) throw std::invalid_argument("prior_with: a disturbance state index");
    P0.row(s).setZero();
    P0.col(s).setZero();
    P0(s, s) = std(static_cast<Eigen::Index>(j)) * std(static_cast<Eigen::Index>(j));
  }
  return P0;
}

Eigen::MatrixXd time_varying_prior_with(const AugmentedDesign& d, const std::vector<int>& states, const Eigen::VectorXd& std) {
  return prior_with(time_varying_prior(d), states, std);
}

double chi_square_upper(double dof, double z) {
  if (!(dof > 0.0)) throw std::invalid_argument("chi_square_upper: degrees of freedom must be > 0");
  const double a = 2.0 / (9.0 * dof);  // Wilson-Hilferty (header)
  return dof * std::pow(1.0 - a + z * std::sqrt(a), 3);
}

AugmentedTimeVaryingObserver::AugmentedTimeVaryingObserver(const std::vector<AugmentedDesign>& designs) {
  if (designs.empty()) throw std::invalid_argument("time-varying augmented observer: no designs");
  const AugmentedDesign& f = designs.front();
  dt_ = f.dt;
  aug_ = f.augmentation;
  kept_ = kept_states(f);
  P0_ = detail::kept_block(time_varying_prior(f), kept_);
  for (const AugmentedDesign& d : designs) {
    if (d.L.size() == 0 || d.Qd.rows() != d.states() || d.Rd.rows() != d.L.cols())
      throw std::invalid_argument("time-varying augmented observer: a design lacks its discrete part or Qd, Rd");
    if (std::abs(d.dt - dt_) > 1e-12 * dt_ || d.states() != f.states() || d.L.cols() != f.L.cols() ||
        kept_states(d) != kept_)
      throw std::invalid_argument("time-varying augmented observer: all designs need the same sample time, states, "
                                  "outputs and decoupled states");
    if (!points_.empty() && !(d.base.speed > points_.back().speed))
      throw std::invalid_argument("time-varying augmented observer: speeds must ascend");
    points_.push_back(Point{d.base.speed, d.base.X_star, d.base.u_star, d.base.y_star, d.Ad, d.Bd, d.model.C,
                            d.model.D, detail::kept_block(d.Ad, kept_), detail::kept_columns(d.model.C, kept_),
                            detail::kept_block(d.Qd, kept_), d.Rd});
  }
  const Eigen::Index n = f.states(), m = f.L.cols(), r = static_cast<Eigen::Index>(kept_.size());
  const Point& a = points_.front();
  X_star_ = a.X_star;
  u_star_ = a.u_star;
  y_star_ = a.y_star;
  Ad_ = a.Ad; Bd_ = a.Bd; C_ = a.C; D_ = a.D; Adr_ = a.Adr; Cr_ = a.Cr; Qdr_ = a.Qdr; Rd_ = a.Rd;
  P_ = P0_;
  Pp_ = T_ = IKC_ = Eigen::MatrixXd::Zero(r, r);
  CP_ = Eigen::MatrixXd::Zero(m, r);
  S_ = Eigen::MatrixXd::Zero(m, m);
  Kr_ = Eigen::MatrixXd::Zero(r, m);
  K_ = Eigen::MatrixXd::Zero(n, m);
  // Sized by factorizing I (m x m), not by moving a sized LLT in: a sized LLT leaves its info
  // uninitialized, and moving it copies that (UBSan: invalid ComputationInfo).
  llt_.compute(Eigen::MatrixXd::Identity(m, m));
  z_ = zp_ = Eigen::VectorXd::Zero(n);
  innov_ = Eigen::VectorXd::Zero(m);
  d_ = Eigen::VectorXd::Zero(n - ix::n);
  X_hat_ = a.X_star;
  speed_ = a.speed;
  w_ = Eigen::VectorXd::Zero(m);
  if (aug_.adaptation.on()) {  // header, "Adaptive process noise"
    const NoiseAdaptation& ad = aug_.adaptation;
    // Checked before the cast: window / dt is then in [1, kMaxNisWindow / dt] (no overflowing lround).
    if (!(ad.floor > 0.0 && ad.floor <= 1.0 && ad.window >= dt_ && ad.window <= kMaxNisWindow && ad.fall_time > 0.0))
      throw std::invalid_argument("time-varying augmented observer: adaptation needs 0 < floor <= 1, dt = " +
                                  std::to_string(dt_) + " s <= window <= " + std::to_string(kMaxNisWindow) +
                                  " s, fall_time > 0");
    const Eigen::Index N = std::lround(ad.window / dt_);
    nis_buf_ = Eigen::VectorXd::Zero(N);
    nis_bound_ = detail::nis_bounds(static_cast<int>(N), static_cast<int>(m));  // N <= kMaxNisWindow / dt
    fall_ = std::exp(-dt_ / ad.fall_time);
    alarm_fall_ = fall_;  // header, "Fall after an alarm": without the key the same double
    if (ad.alarm_fall_time != 0.0) {
      if (!(ad.alarm_fall_time > 0.0 && std::isfinite(ad.alarm_fall_time)))
        throw std::invalid_argument("time-varying augmented observer: alarm_fall_time must be > 0 (finite) or 0 (off)");
      alarm_fall_ = std::exp(-dt_ / ad.alarm_fall_time);
    }
    if (ad.input_threshold != 0.0 || ad.input_hold != 0.0) {  // header, "Input-activity trigger"
      if (!(ad.input_threshold > 0.0 && std::isfinite(ad.input_threshold) && ad.input_hold >= 0.0 &&
            ad.input_hold <= kMaxNisWindow))
        throw std::invalid_argument("time-varying augmented observer: the input trigger needs input_threshold > 0 "
                                    "(finite) and 0 <= input_hold <= " + std::to_string(kMaxNisWindow) + " s");
      level_gain_ = 1.0 - std::exp(-dt_ / ad.window);
      hold_n_ = static_cast<int>(std::lround(ad.input_hold / dt_));
    }
  }
}

void AugmentedTimeVaryingObserver::restart(const State& X_hat_0) {
  X_hat_ = X_hat_0;
  P_ = P0_;
  s_ = s_used_ = 1.0;  // the adaptation restarts too (header)
  nis_head_ = nis_count_ = 0;
  nis_sum_ = 0.0;
  u_level_ = 0.0;
  level_set_ = triggered_ = s_from_input_ = alarmed_ = false;
  hold_left_ = nis_resets_ = input_resets_ = 0;
}

void AugmentedTimeVaryingObserver::set_prior(const Eigen::MatrixXd& P0) {
  if (P0.rows() != z_.size() || P0.cols() != z_.size())
    throw std::invalid_argument("time-varying augmented observer: the prior must be n x n");
  P0_ = detail::kept_block(P0, kept_);
  P_ = P0_;
}

void AugmentedTimeVaryingObserver::set_disturbances(const Eigen::VectorXd& d) {
  if (d.size() != d_.size())
    throw std::invalid_argument("time-varying augmented observer: set_disturbances needs " + std::to_string(d_.size()) +
                                " entries, got " + std::to_string(d.size()));
  d_.noalias() = d;  // same size: copies into the existing storage
}

void AugmentedTimeVaryingObserver::start(const SensorSample& s) { step(nullptr, s); }

void AugmentedTimeVaryingObserver::advance(const SensorSample& prev, const SensorSample& s, double dt) {
  if (!(std::abs(dt - dt_) <= 1e-9 * dt_))
    throw std::invalid_argument("time-varying augmented observer update: t_k - t_{k-1} = " + std::to_string(dt) +
                                " s, the design's sample time is " + std::to_string(dt_) + " s");
  step(&prev, s);
}

void AugmentedTimeVaryingObserver::interpolate() {
  // Bracket of the estimated forward speed of X_hat_{k-1}, clamped to the grid, weight w of the
  // upper point: AugmentedScheduledObserver::step's rule.
  speed_ = std::clamp(X_hat_(ix::v_x), points_.front().speed, points_.back().speed);
  if (points_.size() == 1) return;  // the constructor's copies
  std::size_t i = 0;
  while (i + 2 < points_.size() && speed_ > points_[i + 1].speed) ++i;
  const Point& a = points_[i];
  const Point& b = points_[i + 1];
  const double w = (speed_ - a.speed) / (b.speed - a.speed), v = 1.0 - w;
  X_star_ = v * a.X_star + w * b.X_star;
  u_star_ = v * a.u_star + w * b.u_star;
  y_star_ = v * a.y_star + w * b.y_star;
  Ad_ = v * a.Ad + w * b.Ad;
  Bd_ = v * a.Bd + w * b.Bd;
  C_ = v * a.C + w * b.C;
  D_ = v * a.D + w * b.D;
  Adr_ = v * a.Adr + w * b.Adr;
  Cr_ = v * a.Cr + w * b.Cr;
  Qdr_ = v * a.Qdr + w * b.Qdr;
  Rd_ = v * a.Rd + w * b.Rd;
}

void AugmentedTimeVaryingObserver::covariance_update() {
  // S = C P C^T + Rd, K = P C^T S^-1 (as (S^-1 C P)^T: S and P symmetric).
  CP_.noalias() = Cr_ * Pp_;
  S_.noalias() = CP_ * Cr_.transpose();
  S_ += Rd_;
  llt_.compute(S_);
  if (llt_.info() != Eigen::Success)
    throw std::runtime_error("time-varying augmented observer: innovation covariance not positive definite");
  llt_.solveInPlace(CP_);
  Kr_ = CP_.transpose();
  // Joseph form: P = (I - K C) Pp (I - K C)^T + K Rd K^T, then symmetrized.
  IKC_.setIdentity();
  IKC_.noalias() -= Kr_ * Cr_;
  T_.noalias() = IKC_ * Pp_;
  P_.noalias() = T_ * IKC_.transpose();
  CP_.noalias() = Rd_ * Kr_.transpose();
  P_.noalias() += Kr_ * CP_;
  T_ = P_.transpose();
  P_ += T_;
  P_ *= 0.5;
}

void AugmentedTimeVaryingObserver::step(const SensorSample* prev, const SensorSample& s) {
  interpolate();
  z_.head<ix::n>() = X_hat_ - X_star_;
  z_.tail(d_.size()) = d_;
  if (prev) {  // z_{k|k-1} = Ad z + Bd du_{k-1}, P_{k|k-1} = Ad P Ad^T + Qd
    zp_.noalias() = Ad_ * z_;
    zp_.noalias() += Bd_ * (prev->u - u_star_);
    T_.noalias() = Adr_ * P_;
    Pp_.noalias() = T_ * Adr_.transpose();
    if (s_ == 1.0 && s_used_ < 1.0) ++(s_from_input_ ? input_resets_ : nis_resets_);  // nis_resets() (header)
    s_used_ = s_;
    if (nis_buf_.size() > 0)
      Pp_.noalias() += s_ * Qdr_;  // Q_k = s_k Qd (header, "Adaptive process noise")
    else
      Pp_ += Qdr_;  // the fixed Qd, bit for bit as without the option
  } else {  // sample 0: the prior
    zp_ = z_;
    Pp_ = P_;
  }
  covariance_update();
  for (std::size_t i = 0; i < kept_.size(); ++i) K_.row(kept_[i]) = Kr_.row(static_cast<Eigen::Index>(i));
  innov_ = s.y - y_star_;  // dy_k - C z_{k|k-1} - D du_k
  innov_.noalias() -= C_ * zp_;
  innov_.noalias() -= D_ * (s.u - u_star_);
  z_ = zp_;
  z_.noalias() += K_ * innov_;
  X_hat_ = X_star_ + z_.head<ix::n>();
  d_ = z_.tail(d_.size());
  w_ = innov_;  // e_k = nu^T S^-1 nu = |L^-1 nu|^2 with the Cholesky factor of S from covariance_update()
  llt_.matrixL().solveInPlace(w_);
  nis_ = w_.squaredNorm();
  if (nis_buf_.size() > 0) adapt(s.u(iu::tau));
}

void AugmentedTimeVaryingObserver::adapt(double tau) {
  // header, "Adaptive process noise": the last min(k + 1, N) values, their sum against chi2_{1-alpha}(c m).
  nis_sum_ = detail::nis_ring_push(nis_buf_, nis_head_, nis_count_, nis_);
  const bool alarm = nis_sum_ > nis_bound_(nis_count_ - 1);  // a NaN does not alarm (NisHealth's flag does: nis_window.hpp)
  alarmed_ = alarmed_ || alarm;  // a_k (header, "Fall after an alarm"), also inside a trigger's hold
  if (aug_.adaptation.input_trigger()) {  // header, "Input-activity trigger"
    if (!level_set_) u_level_ = tau, level_set_ = true;  // l_{-1} = tau_0
    triggered_ = std::abs(tau - u_level_) > aug_.adaptation.input_threshold;
    u_level_ += level_gain_ * (tau - u_level_);
    if (triggered_ || hold_left_ > 0) {
      hold_left_ = triggered_ ? hold_n_ : hold_left_ - 1;
      s_ = 1.0;
      s_from_input_ = true;
      return;
    }
  }
  s_from_input_ = false;
  if (alarm)
    s_ = 1.0;
  else
    s_ = std::max(aug_.adaptation.floor, s_ * (alarmed_ ? alarm_fall_ : fall_));
}

Eigen::MatrixXd AugmentedTimeVaryingObserver::full_covariance() const {
  return detail::expand_kept(P_, kept_, z_.size());
}

}  // namespace moto::obs
