// Instantaneous cross-check: Jourdain model vs Simbody plant at random states.
//
// Why 1e-9 is the right bound (and not a tuned one). Both sides compute the same exact quantities
// in double precision by different algorithms (AD of Table 0 + Cholesky vs Simbody's recursive
// O(n) articulated-body method), so they differ by round-off only:
//  - M: each entry is a sum of O(10) products of O(1) geometric factors with masses and inertias,
//    relative error ~ 10 eps ~ 2e-15 in the energy metric used.
//  - v_dot = M^-1 (Q_a - Q_r): a perturbation of relative size r in M or Q changes v_dot by at most
//    kappa(M) r (in the mass metric, which is what the v_dot norm measures). Q gathers O(100)
//    terms, the largest being the load/gravity moments m g h ~ 2e3 N m and tyre forces ~ 2e3 N
//    against the result; r <~ 100 eps ~ 2e-14. kappa(M) of this machine is < 1e4 (wheel spin
//    inertias 0.24-0.64 kg m^2 against 303 kg; the run reports the largest met), so the expected
//    worst error is <~ 2e-10 in the very worst corner and typically ~1e-13. 1e-9 still rejects any
//    modelling difference: the smallest physical effect either model includes (e.g. the
//    gyroscopic coupling of a 0.24 kg m^2 wheel, or a 1 mm contact-point shift under a 1.5 kN
//    load) changes these normalized errors by > 1e-5.
//  - tyre-force rates: slips are ratios of contact velocities (~70 m/s) computed to ~eps * 70 m/s,
//    i.e. slip errors ~1e-16, force errors ~ Ky Fz 1e-16 ~ 1e-11 N, rate errors ~ V/sigma * 1e-11
//    ~ 3e-8 N/s, against the floor F_z,min v_min / sigma_max ~ 7e3 N/s: ~ 5e-12.
#include "moto/reference_sim/crosscheck.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "moto/estimator/jourdain.hpp"
#include "moto/simbody/plant.hpp"

namespace moto::sim {

namespace {

/// Uniform in [lo, hi) from the top 53 bits of one raw draw (portable across standard libraries).
double uniform(std::mt19937_64& rng, double lo, double hi) {
  const double u01 = static_cast<double>(rng() >> 11) * 0x1.0p-53;
  return lo + (hi - lo) * u01;
}
/// Magnitude in [lo, hi) with a random sign: never zero.
double signed_magnitude(std::mt19937_64& rng, double lo, double hi) {
  const double m = uniform(rng, lo, hi);
  return uniform(rng, 0.0, 1.0) < 0.5 ? -m : m;
}

void note(WorstError& w, double e, int i, int row, int col = -1) {
  if (!(e <= w.error)) {  // also catches NaN, which then sticks
    w.error = e;
    w.case_index = i;
    w.row = row;
    w.col = col;
  }
}

}  // namespace

RandomCase random_case(std::mt19937_64& rng, const VehicleParams& p, double F_fz, double F_rz) {
  constexpr double deg = M_PI / 180.0;
  RandomCase c;
  State& X = c.X;
  X[ix::psi] = uniform(rng, -M_PI, M_PI);
  X[ix::phi] = uniform(rng, -45 * deg, 45 * deg);
  X[ix::delta] = uniform(rng, -20 * deg, 20 * deg);
  X[ix::v_x] = uniform(rng, 5.0, 70.0);                       // [m/s]
  X[ix::v_y] = uniform(rng, -2.0, 2.0);                       // [m/s] side slip of V
  X[ix::psi_dot] = uniform(rng, -1.0, 1.0);                   // [rad/s]
  X[ix::phi_dot] = uniform(rng, -1.5, 1.5);                   // [rad/s]
  X[ix::delta_dot] = uniform(rng, -3.0, 3.0);                 // [rad/s]
  // Wheel spins near rolling, longitudinal slips within about +-10 %.
  X[ix::thf_dot] = X[ix::v_x] / p.front_wheel.radius * (1.0 + uniform(rng, -0.1, 0.1));
  X[ix::thr_dot] = X[ix::v_x] / p.rear_wheel.radius * (1.0 + uniform(rng, -0.1, 0.1));
  X[ix::F_fx] = uniform(rng, -0.8, 0.8) * F_fz;               // [N] within the friction ellipse
  X[ix::F_rx] = uniform(rng, -0.8, 0.8) * F_rz;
  X[ix::F_fy] = uniform(rng, -0.8, 0.8) * F_fz;
  X[ix::F_ry] = uniform(rng, -0.8, 0.8) * F_rz;
  c.u[iu::tau] = signed_magnitude(rng, 1.0, 50.0);            // [N m] rider steering torque
  c.u[iu::tau_D] = signed_magnitude(rng, 10.0, 500.0);        // [N m] drive (or engine braking)
  c.u[iu::tau_Bf] = uniform(rng, 10.0, 800.0);                // [N m] brake magnitudes
  c.u[iu::tau_Br] = uniform(rng, 10.0, 400.0);
  c.x = uniform(rng, -1000.0, 1000.0);
  c.y = uniform(rng, -1000.0, 1000.0);
  c.theta_f = uniform(rng, -M_PI, M_PI);
  c.theta_r = uniform(rng, -M_PI, M_PI);
  return c;
}

CrosscheckResult crosscheck_instant(const VehicleParams& p, int n_states, std::uint64_t seed,
                                    const ModelConfig& cfg) {
  return crosscheck_instant(p, p, n_states, seed, cfg);
}

CrosscheckResult crosscheck_instant(const VehicleParams& p_jou, const VehicleParams& p, int n_states,
                                    std::uint64_t seed, const ModelConfig& cfg_in) {
  if (n_states < 1) throw std::invalid_argument("crosscheck_instant: n_states must be >= 1");
  ModelConfig cfg = cfg_in;
  cfg.formulation = Formulation::body;
  const Plant plant(p, cfg);
  const PlantStaticLoads& L = plant.static_loads();
  const double F_floor = std::min(L.F_fz, L.F_rz) * cfg.v_min /
                         std::max(p.front_wheel.sigma_y, std::max(p.rear_wheel.sigma_y,
                                  std::max(p.front_wheel.sigma_x, p.rear_wheel.sigma_x)));
  const double a_floor = std::sqrt(L.m) * p.g;  // [sqrt(kg) m/s^2]

  CrosscheckResult r;
  r.n_states = n_states;
  r.seed = seed;
  std::mt19937_64 rng(seed);
  for (int i = 0; i < n_states; ++i) {
    const RandomCase c = random_case(rng, p, L.F_fz, L.F_rz);
    // Simbody side.
    const SimTK::State s = plant.make_state(c.X, c.u, PlantPose{c.x, c.y, c.theta_f, c.theta_r});
    const Mat7<double> M_sim = plant.mass_matrix(s);
    const Vec7<double> vd_sim = plant.v_dot(s);
    const Eigen::Vector4d Fd_sim = plant.tyre_force_rates(s);
    const std::array<ContactSample, 2> ct = plant.contacts(s);
    // Jourdain side (wheel angles zero: they must not matter).
    const Vec7<double> q = coordinates_of<double>(c.X, c.x, c.y);
    const ModelEval<double> e = evaluate_model<double>(p_jou, cfg, q, c.X.segment<7>(ix::v0),
                                                       c.X.segment<4>(ix::F_fx), c.u);
    // Mass matrix in the energy metric.
    const Eigen::Matrix<double, 7, 1> d = e.M.diagonal().cwiseSqrt();
    for (int a = 0; a < 7; ++a)
      for (int b = 0; b < 7; ++b) note(r.mass_matrix, std::abs(M_sim(a, b) - e.M(a, b)) / (d[a] * d[b]), i, a, b);
    // Accelerations in the mass metric.
    const Vec7<double> scaled_ref = d.cwiseProduct(e.v_dot);
    const double vd_den = scaled_ref.cwiseAbs().maxCoeff() + a_floor;
    for (int a = 0; a < 7; ++a) note(r.v_dot, d[a] * std::abs(vd_sim[a] - e.v_dot[a]) / vd_den, i, a);
    // Tyre-force rates.
    const double Fd_den = e.F_dot.cwiseAbs().maxCoeff() + F_floor;
    for (int k = 0; k < 4; ++k) note(r.tyre_rates, std::abs(Fd_sim[k] - e.F_dot[k]) / Fd_den, i, k);
    // Diagnostics: contact points and slips, absolute.
    for (int k = 0; k < 2; ++k) {
      const TyreState<double>& tj = e.tyre[k];
      double dp = 0.0;
      for (int a = 0; a < 3; ++a) dp = std::max(dp, std::abs(ct[k].p_OP_O[a] - tj.p_OP_O[a]));
      note(r.contact_point, dp, i, k);
      note(r.slips, std::abs(ct[k].kappa - tj.kappa), i, 3 * k + 0);
      note(r.slips, std::abs(ct[k].beta - tj.beta), i, 3 * k + 1);
      note(r.slips, std::abs(ct[k].gamma - tj.gamma), i, 3 * k + 2);
    }
    const Eigen::SelfAdjointEigenSolver<Mat7<double>> eig(e.M, Eigen::EigenvaluesOnly);  // M is SPD
    r.max_condition_M = std::max(r.max_condition_M, eig.eigenvalues()(6) / eig.eigenvalues()(0));
  }
  return r;
}

std::string CrosscheckResult::summary() const {
  static const char* v_names[7] = {"v_x", "v_y", "psi_dot", "phi_dot", "delta_dot", "thf_dot", "thr_dot"};
  static const char* F_names[4] = {"F_fx", "F_rx", "F_fy", "F_ry"};
  static const char* slip_names[6] = {"kappa_f", "beta_f", "gamma_f", "kappa_r", "beta_r", "gamma_r"};
  std::ostringstream os;
  os.precision(3);
  os << std::scientific;
  os << "instantaneous cross-check, Jourdain vs Simbody, " << n_states << " random states (seed " << seed
     << "), bound " << bound << ": " << (passed() ? "PASS" : "FAIL") << "\n";
  auto where = [&](const WorstError& w, const char* const* names) {
    std::ostringstream o;
    if (w.case_index < 0) return std::string(" (no data)");
    o << " (case " << w.case_index << ", " << (names ? names[w.row] : std::to_string(w.row).c_str());
    if (w.col >= 0) o << ", " << v_names[w.col];
    o << ")";
    return o.str();
  };
  os << "  mass matrix (energy metric)      " << mass_matrix.error << where(mass_matrix, v_names) << "\n";
  os << "  v_dot (mass metric, 1 g floor)   " << v_dot.error << where(v_dot, v_names) << "\n";
  os << "  tyre-force rates                 " << tyre_rates.error << where(tyre_rates, F_names) << "\n";
  os << "  contact point [m] (diagnostic)   " << contact_point.error << where(contact_point, nullptr) << "\n";
  os << "  slips (diagnostic)               " << slips.error << where(slips, slip_names) << "\n";
  os << "  largest cond(M)                  " << max_condition_M << "\n";
  return os.str();
}

}  // namespace moto::sim
