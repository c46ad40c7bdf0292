#include "moto/estimator/equilibrium.hpp"

#include <Eigen/LU>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "moto/estimator/dynamics/jacobian.hpp"
#include "moto/estimator/units.hpp"

namespace moto {

Linearization linearize(const VehicleParams& p, const ModelConfig& cfg, const State& X, const Input& u) {
  const Model model(p, cfg);
  JacobianData jd;
  Linearization L;
  compute_jacobians(model, jd, X, u, L);  // dynamics/jacobian.hpp
  return L;
}

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
// Rounding-floor multiple c of docs/model.md sec. 11 (convergence): a row of h is a sum of ~18
// products (14 states, 4 inputs) through M^-1 and the tyre law; its rounding error is bounded by
// ~n eps sum|terms| with n ~ 18, and each product carries a few eps of its own (trig, slip
// quotient): 64 covers 18 terms x ~3.5 eps each.
constexpr double kFloorMultiple = 64.0;
// A Newton step below this many ulp of every unknown's scale is rounding noise (stagnation).
constexpr double kStagnationUlps = 8.0;
// Stagnation is accepted only within this many rounding floors of every row: the floor's c
// understates the rounding of badly conditioned rows by at most ~cond(M) ~ 1e3 (docs/model.md
// sec. 11), while a non-root where J is singular sits many orders above.
constexpr double kStagnationFloors = 1e3;

// Unknowns and the residual rows they close (square 5x5 system): theta_f_dot, theta_r_dot,
// F_fx, F_rx from X and tau_D from u; rows v_x_dot, theta_f_ddot, theta_r_ddot, F_fx_dot, F_rx_dot.
constexpr int kUnknownX[4] = {ix::thf_dot, ix::thr_dot, ix::F_fx, ix::F_rx};
constexpr int kRows[5] = {ix::v_x, ix::thf_dot, ix::thr_dot, ix::F_fx, ix::F_rx};

// Rounding floor of each row of h at (X, u) [row units]: c eps (sum_k |A_ik||X_k| + sum_j |B_ij||u_j|),
// the first-order size of the terms the row sums (its value is their near-cancelling sum).
// For a force row this is eps (V/sigma) C F_z, the rate a one-ulp slip error produces.
State rounding_floor(const Linearization& L, const State& X, const Input& u) {
  return kFloorMultiple * kEps * (L.A.cwiseAbs() * X.cwiseAbs() + L.B.cwiseAbs() * u.cwiseAbs());
}

// Physical hint for a row that stays above its floor.
const char* hint_for(int row) {
  switch (row) {
    case ix::v_x: return "the drag (C_d, A_v, rho_air) and the rear tyre's drive force do not balance";
    case ix::thf_dot: case ix::thr_dot: return "check the wheel radius and spin inertia (Iyy) of the wheels";
    case ix::F_fx: case ix::F_rx:
      return "check the tyre's longitudinal slip stiffness and relaxation length sigma_x "
             "(very stiff tyres or very short relaxation lengths)";
    default: return "a lateral row is not zero at straight running: check the vehicle's symmetry";
  }
}

[[noreturn]] void fail_to_converge(const VehicleParams& p, double V, int iterations, const State& h0, const State& floor) {
  int worst = 0;
  for (int i = 0; i < ix::n; ++i)
    if (std::abs(h0(i)) / floor(i) > std::abs(h0(worst)) / floor(worst)) worst = i;
  std::ostringstream os;
  os << (p.source_file.empty() ? p.name : p.source_file) << ": equilibrium at " << units::mps_to_kph(V)
     << " km/h: Newton did not converge in " << iterations << " iterations; worst row d" << kStateNames[worst]
     << "/dt: residual " << h0(worst) << ", rounding floor " << floor(worst) << " (" << kStateUnits[worst] << "/s); "
     << hint_for(worst);
  throw std::runtime_error(os.str());
}

void check_speed(double V) {
  if (!(V >= kMinEquilibriumSpeed * (1 - 1e-12) && V <= kMaxEquilibriumSpeed * (1 + 1e-12))) {
    std::ostringstream os;
    os << "equilibrium: speed " << units::mps_to_kph(V) << " km/h is outside the allowed range "
       << units::mps_to_kph(kMinEquilibriumSpeed) << ".." << units::mps_to_kph(kMaxEquilibriumSpeed) << " km/h";
    throw std::invalid_argument(os.str());
  }
}

/// Initial guess: the closed forms of docs/model.md sec. 11 with kappa_r = 0. Rolling resistance is
/// a moment -f_r F_z R on each wheel (docs/model.md sec. 8.6): the free front wheel's spin balance
/// F_fx R_f = M_f gives F_fx = -f_r,f F_fz (backwards); the machine's F_fx + F_rx = D gives
/// F_rx = D + f_r,f F_fz; the rear spin balance tau_D = F_rx R_r - M_r gives
/// tau_D = R_r (D + f_r,f F_fz + f_r,r F_rz).
void initial_guess(const VehicleParams& p, const StaticLoads& loads, double V, State& X, Input& u) {
  const double drag = 0.5 * p.rho_air * p.C_d * p.A_v * V * V;
  const double Rr_f = p.front_wheel.rolling_resistance * loads.F_fz;  // [N] f_r,f F_fz, the front moment over R_f
  const double Rr_r = p.rear_wheel.rolling_resistance * loads.F_rz;   // [N] f_r,r F_rz, the rear moment over R_r
  X = State::Zero();
  X(ix::v_x) = V;
  X(ix::thf_dot) = V / p.front_wheel.radius;
  X(ix::thr_dot) = V / p.rear_wheel.radius;
  X(ix::F_fx) = -Rr_f;
  X(ix::F_rx) = drag + Rr_f;
  u = Input::Zero();
  u(iu::tau_D) = (drag + Rr_f + Rr_r) * p.rear_wheel.radius;
}

}  // namespace

Equilibrium straight_running_equilibrium(const VehicleParams& p, const ModelConfig& cfg, double V) {
  validate(cfg);
  check_speed(V);
  const StaticLoads loads = static_loads(p);
  State X;
  Input u;
  initial_guess(p, loads, V, X, u);

  // Residual scales (Equilibrium::residual): accelerations against V per second, force rates against the static load per second.
  auto scale = [&](int row) { return row >= ix::F_fx ? loads.F_rz : (row == ix::v_x ? V : V / p.rear_wheel.radius); };
  // Scales of the unknowns for the stagnation test: wheel spins V/R, forces F_rz, torque F_rz R_r.
  const double z_scale[5] = {V / p.front_wheel.radius, V / p.rear_wheel.radius, loads.F_rz, loads.F_rz,
                             loads.F_rz * p.rear_wheel.radius};

  Equilibrium eq;
  eq.speed = V;
  bool converged_once = false, floor_once = false;
  double first_worst = 0.0;
  State h0 = State::Zero(), floor = State::Ones();
  for (int it = 0; it < 50; ++it) {
    const Linearization L = linearize(p, cfg, X, u);
    h0 = L.h0;
    floor = rounding_floor(L, X, u).cwiseMax(std::numeric_limits<double>::min());
    Eigen::Matrix<double, 5, 1> r;
    Eigen::Matrix<double, 5, 5> J;
    for (int i = 0; i < 5; ++i) {
      r(i) = L.h0(kRows[i]);
      for (int k = 0; k < 4; ++k) J(i, k) = L.A(kRows[i], kUnknownX[k]);
      J(i, 4) = L.B(kRows[i], iu::tau_D);
    }
    double worst = 0.0, worst_floor = 0.0;
    for (int i = 0; i < ix::n; ++i) {
      worst = std::max(worst, std::abs(L.h0(i)) / scale(i));
      worst_floor = std::max(worst_floor, std::abs(L.h0(i)) / floor(i));
    }
    if (it == 0) first_worst = worst;
    eq.residual = worst;
    eq.floor_ratio = worst_floor;
    eq.iterations = it;
    eq.X = X;
    eq.u = u;
    // Converged (a) when the scaled residual is at round-off level for moderate vehicles: h involves
    // M^-1 (condition ~1e3) and relaxation rates V/sigma ~1e3 1/s multiplying forces ~1e2..1e3 N, so
    // ~1e-16 * 1e3 * 1e3; one more Newton step after the bound is met takes the residual to round-off
    // (quadratic convergence); or (b) when every row is within its own rounding floor on two
    // successive iterates, whatever the vehicle's scale (stiff tyres, short relaxation lengths:
    // floors up to ~1e-7 of F_rz); the second iterate makes (b) as tight as (a) where both apply.
    const bool within_floor = worst_floor <= 1.0;
    if (it > 0 && ((worst < 1e-10 && (worst < 1e-13 || converged_once)) || (within_floor && floor_once))) return eq;
    converged_once = worst < 1e-10;
    floor_once = within_floor;
    const Eigen::Matrix<double, 5, 1> dz = J.fullPivLu().solve(-r);
    // (c) Stagnation: after the residual fell, a Newton step within a few ulp of every unknown's
    // scale cannot change anything the rows resolve; the iterate is the solution to round-off.
    // Only near a root: within kStagnationFloors floors (a singular J also gives tiny steps).
    bool stagnant = it > 0 && worst < first_worst && worst_floor <= kStagnationFloors;
    const double z[5] = {X(kUnknownX[0]), X(kUnknownX[1]), X(kUnknownX[2]), X(kUnknownX[3]), u(iu::tau_D)};
    for (int k = 0; k < 5; ++k) stagnant = stagnant && std::abs(dz(k)) <= kStagnationUlps * kEps * std::max(std::abs(z[k]), z_scale[k]);
    if (stagnant) {
      eq.stagnated = true;
      return eq;
    }
    for (int k = 0; k < 4; ++k) X(kUnknownX[k]) += dz(k);
    u(iu::tau_D) += dz(4);
    if (!X.allFinite() || !u.allFinite()) break;
  }
  fail_to_converge(p, V, eq.iterations, h0, floor);
}

}  // namespace moto
