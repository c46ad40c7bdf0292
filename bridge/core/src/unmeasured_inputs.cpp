// What an unmeasured input costs (unmeasured_inputs.hpp).
#include "moto/bridge/unmeasured_inputs.hpp"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "moto/bridge/display_units.hpp"
#include "moto/estimator/observer/augmentation.hpp"
#include "moto/estimator/observer/observability_report.hpp"

namespace moto::bridge {

namespace {
/// Item 2 of the header: the input as a random-walk state appended to (A, C).
void estimability(const VehicleParams& p, const obs::ObserverDesign& d, int i, InputConsequence& c) {
  const Eigen::Index n = ix::n, m = d.C.rows();
  obs::AugmentedModel am;
  am.A = Eigen::MatrixXd::Zero(n + 1, n + 1);
  am.A.topLeftCorner(n, n) = d.A;
  am.A.topRightCorner(n, 1) = d.B.col(i);  // w_i enters as the input column; w_i' = 0 (random walk)
  am.B = Eigen::MatrixXd::Zero(n + 1, iu::n);
  am.B.topRows(n) = d.B;
  am.C = Eigen::MatrixXd(m, n + 1);
  am.C << d.C, d.D.col(i);
  am.D = d.D;
  am.Q = Eigen::MatrixXd::Identity(n + 1, n + 1);  // not used by the observability analysis
  am.state_scale = Eigen::VectorXd(n + 1);
  am.state_scale << obs::nominal_state_scale(p), 1.0;  // 1 N m: the offset item 1 is quoted for
  const obs::AugmentedObservability o = obs::analyze_augmented(am, d.R, ix::n);
  c.estimable = o.detectable;
  c.information = o.disturbance_information.size() > 0 ? o.disturbance_information(0) : 0.0;
}

/// Item 1 of the header on the detectable states r (complement of d.undetectable_states).
void static_error(const VehicleParams& p, const obs::ObserverDesign& d, int i, InputConsequence& c) {
  std::vector<int> r, u = d.undetectable_states;
  for (int s = 0; s < ix::n; ++s)
    if (std::find(u.begin(), u.end(), s) == u.end()) r.push_back(s);
  const auto nr = static_cast<Eigen::Index>(r.size());
  const Eigen::MatrixXd F = d.A - d.G * d.C;  // error dynamics matrix of eq. (50a)
  const Eigen::VectorXd b = d.B.col(i) - d.G * d.D.col(i);
  Eigen::MatrixXd Frr(nr, nr);
  Eigen::VectorXd br(nr);
  for (Eigen::Index a = 0; a < nr; ++a) {
    br(a) = b(r[a]);
    for (Eigen::Index k = 0; k < nr; ++k) Frr(a, k) = F(r[a], r[k]);
  }
  // e_ss,r = F_rr^-1 b_r per 1 N m, solved in nominal-scale coordinates (F~ = N^-1 F N: angles
  // 0.1 rad next to forces 100 N make F_rr badly scaled) by full-pivot LU, one refinement step.
  const State N = obs::nominal_state_scale(p);
  Eigen::VectorXd n(nr);
  for (Eigen::Index a = 0; a < nr; ++a) n(a) = N(r[a]);
  const Eigen::MatrixXd Fs = n.cwiseInverse().asDiagonal() * Frr * n.asDiagonal();
  const Eigen::VectorXd bs = n.cwiseInverse().asDiagonal() * br;
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(Fs);
  Eigen::VectorXd zs = lu.solve(bs);
  zs += lu.solve(bs - Fs * zs);
  const Eigen::VectorXd er = n.asDiagonal() * zs;
  for (Eigen::Index a = 0; a < nr; ++a) {
    c.static_error(r[a]) = er(a);
    if (std::abs(er(a)) > 0.01 * N(r[a])) c.degraded.push_back(r[a]);  // 1 % of the nominal magnitude
  }
  for (int s : u) {  // open loop: e_u' = A_u,r e_r - B_u,i (G rows of s are zero)
    double rate = -d.B(s, i);
    for (Eigen::Index k = 0; k < nr; ++k) rate += d.A(s, r[k]) * er(k);
    c.drift_rate(s) = rate;
    if (rate != 0.0) c.drifting.push_back(s);
  }
}
}  // namespace

std::vector<InputConsequence> analyze_unmeasured_inputs(const VehicleParams& p, const obs::ObserverDesign& d,
                                                         const std::array<bool, iu::n>& unmeasured) {
  std::vector<InputConsequence> out;
  for (int i = 0; i < iu::n; ++i) {
    if (!unmeasured[static_cast<std::size_t>(i)]) continue;
    InputConsequence c;
    c.input = i;
    static_error(p, d, i, c);
    estimability(p, d, i, c);
    out.push_back(c);
  }
  return out;
}

std::string unmeasured_inputs_markdown(const VehicleParams& p, const std::vector<InputConsequence>& cs,
                                       const obs::ObserverDesign& d) {
  std::ostringstream os;
  os.precision(3);
  os << "## Unmeasured inputs\n\n"
     << "Fed to the observer as the gain's equilibrium input u* (design at " << display_speed(d.speed)
     << " km/h, sensor set '" << d.sensors.name << "'); the true deviation acts as an unknown disturbance. "
     << "Static error per 1 N m of constant offset, e_ss = (A - G C)^-1 (B_i - G D_i) (continuous gain); "
     << "a state is degraded when |e_ss| exceeds 1 % of its nominal magnitude.\n";
  for (const InputConsequence& c : cs) {
    os << "\n### " << kInputNames[static_cast<std::size_t>(c.input)] << "\n\n"
       << "- degraded states: " << (c.degraded.empty() ? "none" : obs::state_list(c.degraded)) << "\n"
       << "- drifting (undetectable, open loop): " << (c.drifting.empty() ? "none" : obs::state_list(c.drifting)) << "\n"
       << "- as a random-walk disturbance state: " << (c.estimable ? "detectable" : "NOT detectable")
       << " (scaled Gramian information " << c.information << " s); a gain estimating it needs moto design --augmentation "
       << "with such a state, which the augmentation file format does not offer for inputs\n\n"
       << "| state | static error per N m | drift per N m |\n|---|---|---|\n";
    const State N = obs::nominal_state_scale(p);
    for (int s = 0; s < ix::n; ++s) {
      // Below 1e-9 of the nominal magnitude: rounding residue of the solve, printed as 0.
      auto shown = [&](double x) { return std::abs(x) < 1e-9 * N(s) ? 0.0 : x; };
      const DisplayValue e = to_display(s, shown(c.static_error(s))), r = to_display(s, shown(c.drift_rate(s)));
      const bool open_loop = std::find(d.undetectable_states.begin(), d.undetectable_states.end(), s) != d.undetectable_states.end();
      os << "| " << kStateNames[static_cast<std::size_t>(s)] << " | ";
      if (open_loop) os << "drifts | " << r.value << " " << r.unit << "/s |\n";
      else os << e.value << " " << e.unit << " | - |\n";
    }
  }
  return os.str();
}

}  // namespace moto::bridge
