// Observability and gains of the augmented pair (docs/observer.md sec. 11): the decoupled states
// removed as for the base design, PBH and scaled Gramian on the rest, the Kalman CARE and, at the
// base design's rate, exact ZOH and DARE (current-estimate gain). See augmentation.hpp.
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "moto/estimator/linear/dare.hpp"
#include "moto/estimator/linear/discretize.hpp"
#include "moto/estimator/linear/observability.hpp"
#include "moto/estimator/observer/augmentation.hpp"
#include "dominant_states.hpp"
#include "kept_states.hpp"

namespace moto::obs {

namespace {

using detail::expand_kept;
using detail::kept_block;

Eigen::VectorXd kept_entries(const Eigen::VectorXd& v, const std::vector<Eigen::Index>& kept) {
  Eigen::VectorXd r(static_cast<Eigen::Index>(kept.size()));
  for (std::size_t i = 0; i < kept.size(); ++i) r(static_cast<Eigen::Index>(i)) = v(kept[i]);
  return r;
}

/// Slowest first: by `key` descending (real part for continuous poles, modulus for discrete).
template <class Key> Eigen::VectorXcd sorted_desc(Eigen::VectorXcd v, Key key) {
  std::sort(v.data(), v.data() + v.size(), [&](const std::complex<double>& a, const std::complex<double>& b) {
    return key(a) != key(b) ? key(a) > key(b) : a.imag() > b.imag();
  });
  return v;
}

linear::ReducedSystem reduce(const AugmentedModel& m, const ObservabilityOptions& opt) {
  return linear::remove_decoupled_states(m.A, m.B, m.C, m.D, opt.decoupled_tol, opt.decoupled_rel_tol);
}

}  // namespace

AugmentedObservability analyze_augmented(const AugmentedModel& m, const Eigen::MatrixXd& R, int n_base,
                                         const ObservabilityOptions& opt) {
  AugmentedObservability r;
  const linear::ReducedSystem red = reduce(m, opt);
  for (Eigen::Index j : red.removed) r.decoupled.push_back(static_cast<int>(j));
  const Eigen::VectorXd Nr = kept_entries(m.state_scale, red.kept);
  const Eigen::VectorXd Ny = R.diagonal().cwiseSqrt();  // outputs in units of their noise
  linear::PbhOptions po;
  po.rel_threshold = opt.pbh_threshold;
  po.state_scale = Nr;
  po.output_scale = Ny;
  const linear::PbhReport pbh = linear::pbh_test(red.A, red.C, po);
  r.detectable = pbh.detectable;
  // A disturbance is named when it carries >= 1 % of a scaled unobservable direction; undetectable
  // when that mode is not stable (linear::PbhMode::detectable).
  std::vector<bool> named(static_cast<std::size_t>(m.A.rows()), false), unstable(named);
  for (const linear::PbhMode& mode : pbh.unobservable)
    for (Eigen::Index c = 0; c < mode.null_vectors.cols(); ++c) {
      Eigen::VectorXcd v = mode.null_vectors.col(c).cwiseQuotient(Nr.cast<std::complex<double>>());
      v.normalize();
      for (int k : detail::dominant(v, red.kept, opt.dominant_share))
        if (std::find(r.unobservable_states.begin(), r.unobservable_states.end(), k) == r.unobservable_states.end())
          r.unobservable_states.push_back(k);
      for (Eigen::Index i = 0; i < v.size(); ++i) {
        const std::size_t full = static_cast<std::size_t>(red.kept[static_cast<std::size_t>(i)]);
        if (static_cast<Eigen::Index>(full) < n_base || std::norm(v(i)) < 0.01) continue;
        named[full] = true;
        if (!mode.detectable) unstable[full] = true;
      }
    }
  for (Eigen::Index i = n_base; i < m.A.rows(); ++i) {
    if (named[static_cast<std::size_t>(i)]) r.unobservable_disturbances.push_back(static_cast<int>(i) - n_base);
    if (unstable[static_cast<std::size_t>(i)]) r.undetectable_disturbances.push_back(static_cast<int>(i) - n_base);
  }
  const linear::GramianReport g = linear::observability_gramian(red.A, red.C, opt.horizon, Nr, Ny);
  r.horizon = opt.horizon;
  r.gramian_lambda_min = g.lambda_min;
  r.gramian_lambda_max = g.lambda_max;
  r.gramian_condition = g.condition;
  r.gramian_weakest_direction = Eigen::VectorXd::Zero(m.A.rows());
  for (std::size_t i = 0; i < red.kept.size(); ++i)
    r.gramian_weakest_direction(red.kept[i]) = g.weakest_direction(static_cast<Eigen::Index>(i));
  r.gramian_weakest_states = detail::dominant(g.weakest_direction, red.kept, opt.dominant_share);
  r.disturbance_information = Eigen::VectorXd::Zero(m.A.rows() - n_base);
  for (std::size_t i = 0; i < red.kept.size(); ++i)
    if (red.kept[i] >= n_base)
      r.disturbance_information(red.kept[i] - n_base) = g.W(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(i));
  return r;
}

std::string augmented_state_name(const Augmentation& aug, int i) {
  if (i >= 0 && i < ix::n) return kStateNames[static_cast<std::size_t>(i)];
  if (i >= ix::n && i < ix::n + aug.size()) return to_string(aug.states[static_cast<std::size_t>(i - ix::n)].kind);
  throw std::out_of_range("augmented_state_name: state " + std::to_string(i) + " outside [0, " +
                          std::to_string(ix::n + aug.size()) + ")");
}

std::string augmented_state_list(const Augmentation& aug, const std::vector<int>& states) {
  std::string s;
  for (int i : states) s += (s.empty() ? "" : ", ") + augmented_state_name(aug, i);
  return s.empty() ? "none" : s;
}

double AugmentedDesign::slowest_pole() const {
  double s = -std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < observer_eigenvalues.size(); ++i) s = std::max(s, observer_eigenvalues(i).real());
  return s;
}

AugmentedDesign design_augmented(const VehicleParams& p, const ObserverDesign& base, const Augmentation& aug,
                                 const DesignOptions& opt) {
  AugmentedDesign a;
  a.base = base;
  a.augmentation = aug;
  a.model = augment(p, base, aug);
  a.observability = analyze_augmented(a.model, base.R, ix::n, opt.observability);
  if (!a.observability.detectable) {
    std::string names;
    for (int i : a.observability.unobservable_disturbances)
      names += (names.empty() ? "" : ", ") + std::string(to_string(aug.states[static_cast<std::size_t>(i)].kind));
    throw std::runtime_error("augmentation '" + aug.name + "' with sensor set '" + base.sensors.name +
                             "' is not detectable (unobservable: " + (names.empty() ? "base states" : names) + ")");
  }
  const linear::ReducedSystem red = reduce(a.model, opt.observability);
  const Eigen::MatrixXd Qr = kept_block(a.model.Q, red.kept);
  const linear::RiccatiResult care = linear::solve_care(red.A, red.C, Qr, base.R, opt.riccati);
  a.G = linear::expand_rows(red, care.G, 0.0);  // decoupled rows exactly 0 (open loop)
  a.riccati_residual = care.residual;
  a.observer_eigenvalues = sorted_desc(care.closed_loop_eigenvalues, [](const std::complex<double>& z) { return z.real(); });
  if (base.discrete) {
    a.dt = base.discrete->dt;
    const linear::ZohResult z = linear::zoh(a.model.A, a.model.B, a.dt);
    a.Ad = z.Ad;
    a.Bd = z.Bd;
    const Eigen::MatrixXd Qdr = linear::discrete_noise_covariance(red.A, Qr, a.dt);
    a.Rd = base.R / a.dt;  // sampled continuous white noise of intensity R
    const linear::DareResult dare = linear::solve_dare(kept_block(z.Ad, red.kept), red.C, Qdr, a.Rd, opt.riccati);
    a.L = linear::expand_rows(red, dare.G, 0.0);
    a.Qd = expand_kept(Qdr, red.kept, a.states());
    a.P = expand_kept(dare.P, red.kept, a.states());
    a.discrete_riccati_residual = dare.residual;
    a.discrete_eigenvalues = sorted_desc(dare.closed_loop_eigenvalues, [](const std::complex<double>& z) { return std::abs(z); });
  }
  return a;
}

}  // namespace moto::obs
