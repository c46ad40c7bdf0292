// Observer design chain (paper sec. 4, docs/observer.md sec. 2). See design.hpp and docs/observer.md.
#include "moto/estimator/observer/design.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

#include "moto/estimator/linear/dare.hpp"
#include "moto/estimator/linear/discretize.hpp"
#include "moto/estimator/linear/observability.hpp"
#include "moto/estimator/units.hpp"

namespace moto::obs {

namespace {

Eigen::MatrixXd submatrix(const Eigen::MatrixXd& M, const std::vector<Eigen::Index>& rows,
                          const std::vector<Eigen::Index>& cols) {
  Eigen::MatrixXd S(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(cols.size()));
  for (std::size_t i = 0; i < rows.size(); ++i)
    for (std::size_t j = 0; j < cols.size(); ++j)
      S(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = M(rows[i], cols[j]);
  return S;
}

/// n x n matrix equal to S on (kept, kept) and zero elsewhere.
Eigen::MatrixXd expand_square(const Eigen::MatrixXd& S, const std::vector<Eigen::Index>& kept, Eigen::Index n) {
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n, n);
  for (std::size_t i = 0; i < kept.size(); ++i)
    for (std::size_t j = 0; j < kept.size(); ++j)
      M(kept[i], kept[j]) = S(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j));
  return M;
}

Eigen::VectorXcd sorted_by_real_desc(Eigen::VectorXcd v) {
  std::sort(v.data(), v.data() + v.size(), [](const std::complex<double>& a, const std::complex<double>& b) {
    if (a.real() != b.real()) return a.real() > b.real();
    return a.imag() > b.imag();
  });
  return v;
}

Eigen::VectorXcd sorted_by_modulus_desc(Eigen::VectorXcd v) {
  std::sort(v.data(), v.data() + v.size(), [](const std::complex<double>& a, const std::complex<double>& b) {
    if (std::abs(a) != std::abs(b)) return std::abs(a) > std::abs(b);
    return a.imag() > b.imag();
  });
  return v;
}

std::string unobservable_modes_text(const ObservabilityReport& r) {
  std::ostringstream os;
  os.precision(4);
  bool first = true;
  for (const ModeInfo& m : r.modes)
    if (!m.observable && !m.decoupled) {
      os << (first ? "" : "; ") << "lambda = " << m.eigenvalue.real();
      if (m.eigenvalue.imag() != 0.0) os << (m.eigenvalue.imag() > 0 ? " + " : " - ") << std::abs(m.eigenvalue.imag()) << "i";
      os << " 1/s (states " << state_list(m.dominant_states) << ")";
      first = false;
    }
  return os.str();
}

// Sampled form of a design whose continuous part is done (d.A, d.B, d.C, d.observability set):
// exact ZOH and DARE (current-estimate gain) at rate [Hz] > 0 on the detectable part red, with
// the continuous process weight Qr [kept x kept] of that part.
DiscreteDesign design_discrete(const ObserverDesign& d, const linear::ReducedSystem& red, const Eigen::MatrixXd& Qr,
                               double rate, const DesignOptions& opt) {
  DiscreteDesign dd;
  dd.rate_hz = rate;
  dd.dt = 1.0 / rate;
  const linear::ZohResult z = linear::zoh(d.A, d.B, dd.dt);
  dd.Ad = z.Ad;
  dd.Bd = z.Bd;
  // The decoupled states feed nothing, so the kept block of e^{A dt} is e^{A_r dt} exactly.
  const Eigen::MatrixXd Adr = submatrix(z.Ad, red.kept, red.kept);
  const Eigen::MatrixXd Qdr = linear::discrete_noise_covariance(red.A, Qr, dd.dt);
  dd.Rd = d.R / dd.dt;
  const linear::DareResult dare = linear::solve_dare(Adr, red.C, Qdr, dd.Rd, opt.riccati);
  dd.L = linear::expand_rows(red, dare.G, 0.0);
  dd.L_predictor = linear::expand_rows(red, dare.G_predictor, 0.0);
  dd.Qd = expand_square(Qdr, red.kept, ix::n);
  dd.P = expand_square(dare.P, red.kept, ix::n);
  dd.eigenvalues = sorted_by_modulus_desc(dare.closed_loop_eigenvalues);
  dd.riccati_residual = dare.residual;
  linear::PbhOptions po;
  po.rel_threshold = opt.observability.pbh_threshold;
  po.state_scale = d.observability.state_scale;
  po.output_scale = d.observability.output_scale;
  dd.detectable = linear::pbh_test(dd.Ad, d.C, po).detectable_discrete;
  Eigen::VectorXd Nr(static_cast<Eigen::Index>(red.kept.size()));
  for (std::size_t i = 0; i < red.kept.size(); ++i) Nr(static_cast<Eigen::Index>(i)) = po.state_scale(red.kept[i]);
  po.state_scale = Nr;
  dd.detectable_reduced = linear::pbh_test(Adr, red.C, po).detectable_discrete;
  return dd;
}

}  // namespace

double ObserverDesign::slowest_pole() const {
  double s = -std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < observer_eigenvalues.size(); ++i) s = std::max(s, observer_eigenvalues(i).real());
  return s;
}

void check_design_speed(double speed) {
  // 1e-12 relative slack so that 10 km/h and 250 km/h typed in km/h pass after the /3.6.
  if (!std::isfinite(speed) || speed < kMinEquilibriumSpeed * (1.0 - 1e-12) ||
      speed > kMaxEquilibriumSpeed * (1.0 + 1e-12)) {
    std::ostringstream os;
    os << "speed " << units::mps_to_kph(speed) << " km/h is out of range; allowed: " << units::mps_to_kph(kMinEquilibriumSpeed) << " to "
       << units::mps_to_kph(kMaxEquilibriumSpeed) << " km/h";
    throw std::invalid_argument(os.str());
  }
}

ObserverDesign design_observer(const VehicleParams& p, const ModelConfig& cfg, const SensorSet& set, double speed,
                               const DesignWeights& weights, const DesignOptions& opt) {
  check_design_speed(speed);
  validate_sensor_set(set);
  // Weights first: a singular R or a bad weight is refused before any numerical work.
  (void)measurement_weights(weights, set);
  (void)process_weights(weights);
  const Equilibrium eq = straight_running_equilibrium(p, cfg, speed);
  return design_observer_at(p, cfg, set, eq, weights, opt);
}

ObserverDesign design_observer_at(const VehicleParams& p, const ModelConfig& cfg, const SensorSet& set,
                                  const Equilibrium& eq, const DesignWeights& weights, const DesignOptions& opt) {
  ObserverDesign d;
  d.vehicle_name = p.name;
  d.cfg = cfg;
  d.sensors = set;
  d.weights_name = weights.name;
  d.speed = eq.speed;
  d.X_star = eq.X;
  d.u_star = eq.u;
  d.equilibrium_residual = eq.residual;
  d.equilibrium_iterations = eq.iterations;
  d.Q = process_weights(weights);          // 14 x 14
  d.R = measurement_weights(weights, set);  // m x m, > 0 (validates the set)

  // Exact linearization (docs/model.md sec. 12): A = dh/dX, B = dh/du; y = g(X, h(X, u)) -> C, D.
  const Linearization lin = linearize(p, cfg, eq.X, eq.u);
  const OutputLinearization out = linearize_outputs(p, cfg, set, eq.X, eq.u);
  d.A = lin.A;
  d.B = lin.B;
  d.C = out.C;
  d.D = out.D;
  d.y_star = out.y0;

  d.observability = analyze_observability(p, d.A, d.C, d.R, opt.observability);

  // Decoupled (undetectable) states out of the design; they get no gain (docs/observer.md sec. 4).
  const linear::ReducedSystem red =
      linear::remove_decoupled_states(d.A, d.B, d.C, d.D, opt.observability.decoupled_tol,
                                      opt.observability.decoupled_rel_tol);
  for (Eigen::Index j : red.removed) d.undetectable_states.push_back(static_cast<int>(j));
  d.undetectable_eigenvalues.resize(static_cast<Eigen::Index>(red.removed.size()));
  for (std::size_t k = 0; k < red.removed.size(); ++k)
    d.undetectable_eigenvalues(static_cast<Eigen::Index>(k)) = d.A(red.removed[k], red.removed[k]);
  if (red.A.rows() == 0) throw std::runtime_error("sensor set '" + set.name + "' sees none of the states");
  if (!d.observability.detectable_reduced) {
    std::ostringstream os;
    os << "sensor set '" << set.name << "' cannot detect the " << to_string(cfg.formulation) << "-formulation model at "
       << units::mps_to_kph(eq.speed) << " km/h: undetectable modes " << unobservable_modes_text(d.observability)
       << " (besides the decoupled states: " << state_list(d.undetectable_states) << ")";
    throw std::runtime_error(os.str());
  }

  // Continuous gain, dual LQR / Kalman CARE on the detectable part.
  const Eigen::MatrixXd Qr = submatrix(d.Q, red.kept, red.kept);
  const linear::RiccatiResult care = linear::solve_care(red.A, red.C, Qr, d.R, opt.riccati);
  d.G = linear::expand_rows(red, care.G, 0.0);  // undetectable rows exactly 0
  d.P = expand_square(care.P, red.kept, ix::n);
  d.riccati_residual = care.residual;
  d.observer_eigenvalues = sorted_by_real_desc(care.closed_loop_eigenvalues);

  // Sampled form: exact ZOH and DARE (current-estimate gain).
  const double rate = opt.rate_hz < 0.0 ? set.rate_hz : opt.rate_hz;
  if (!std::isfinite(rate)) throw std::invalid_argument("design: sample rate must be finite");
  if (rate > 0.0) {
    d.discrete = design_discrete(d, red, Qr, rate, opt);
  }
  return d;
}

SensorSet with_wheel_speeds(const SensorSet& set, double noise_density) {
  SensorSet s = set;
  for (Channel ch : {Channel::wheel_speed_front, Channel::wheel_speed_rear}) {
    bool has = false;
    for (const ChannelSpec& c : s.channels) has |= c.channel == ch;
    if (!has) s.channels.push_back({ch, noise_density, 0.0});
  }
  if (s.channels.size() != set.channels.size()) s.name = set.name + "+wheel_speeds";
  return s;
}

double reference_slowest_pole(const VehicleParams& p, const ModelConfig& cfg, const SensorSet& set, double speed) {
  DesignOptions o;
  o.rate_hz = 0.0;
  return design_observer(p, cfg, set, speed, DesignWeights{}, o).slowest_pole();
}

State paper_initial_estimate(const VehicleParams& p, double speed) {
  State X = State::Zero();
  X(ix::v_x) = speed;
  X(ix::thf_dot) = speed / p.front_wheel.radius;
  X(ix::thr_dot) = speed / p.rear_wheel.radius;
  return X;
}

}  // namespace moto::obs
