// Tests of the stiff integrator (estimator/src/simulate_rosenbrock.cpp, Integrator::rosenbrock) and
// its exact Jacobian (estimator/src/full_jacobian.cpp): the Jacobian against central differences,
// agreement with Dormand-Prince on a normal run, the stiff steering damper integrated within the
// budgets with the steering held by the damper, and the error order in the tolerance.
#define BOOST_TEST_MODULE simulate_rosenbrock_test
#include <boost/test/unit_test.hpp>

#include <chrono>
#include <cmath>
#include <limits>

#include "check_close.hpp"
#include "moto/estimator/equilibrium.hpp"
#include "moto/estimator/full_jacobian.hpp"
#include "moto/estimator/simulate.hpp"
#include "moto/estimator/units.hpp"
#include "vehicles.hpp"

using namespace moto;

namespace {
FullState start(const Equilibrium& eq) {
  FullState Z = FullState::Zero();
  Z.head<ix::n>() = eq.X;
  return Z;
}
/// The equilibrium input plus a steering torque tau [N m] on [t_on, t_off) s.
InputPolicy steer_pulse(const Input& u0, double tau, double t_on, double t_off) {
  return [=](double t, const FullState&) {
    Input u = u0;
    if (t >= t_on - 1e-12 && t < t_off - 1e-12) u(iu::tau) = tau;
    return u;
  };
}
SimOptions options(Integrator integrator, double tol, double duration) {
  SimOptions opt;
  opt.integrator = integrator;
  opt.rel_tol = tol;
  opt.abs_tol = tol;
  opt.duration = duration;
  return opt;
}
/// max_k over samples, max_i over angles and speeds (X's first 10 entries) of |a - b|; +inf when
/// the sample counts differ.
double max_deviation(const Trajectory& a, const Trajectory& b) {
  if (a.t.size() != b.t.size()) return std::numeric_limits<double>::infinity();
  double worst = 0.0;
  for (size_t k = 0; k < a.t.size(); ++k) worst = std::max(worst, (a.Z[k] - b.Z[k]).head<10>().cwiseAbs().maxCoeff());
  return worst;
}
}  // namespace

// The 16x16 Jacobian against central differences of full_derivative, both formulations, at a
// state off the equilibrium (heading, roll, steer, lateral speed and rates all non-zero).
BOOST_AUTO_TEST_CASE(full_jacobian_matches_central_differences) {
  const VehicleParams& p = test::gsxr1000();
  for (Formulation f : {Formulation::body, Formulation::inertial}) {
    ModelConfig cfg;
    cfg.formulation = f;
    const Equilibrium eq = straight_running_equilibrium(p, cfg, units::kph_to_mps(80));
    FullState Z = start(eq);
    Z(ix::psi) = 0.3;
    Z(ix::phi) = 0.1;
    Z(ix::delta) = 0.02;
    Z(ix::v_y) = 0.4;
    Z(ix::psi_dot) = 0.2;
    Z(ix::phi_dot) = -0.3;
    Z(ix::delta_dot) = 0.5;
    Z(ix::F_fy) = 300.0;
    Z(ix::F_ry) = 500.0;
    Z(ifull::x) = 12.0;
    Z(ifull::y) = -3.0;
    if (f == Formulation::inertial) {  // inertial speeds: rotate the body speeds by psi
      const double c = std::cos(Z(ix::psi)), s = std::sin(Z(ix::psi)), vx = Z(ix::v_x), vy = Z(ix::v_y);
      Z(ix::v_x) = c * vx - s * vy;
      Z(ix::v_y) = s * vx + c * vy;
    }
    Input u = eq.u;
    u(iu::tau) = 3.0;
    const Model m(p, cfg);
    JacobianData jd;
    FullJacobian J;
    full_jacobian(m, jd, Z, u, J);
    for (int k = 0; k < ifull::n; ++k) {
      // Step 1e-6 of the column's scale (1 + |Z_k|): truncation ~ h^2 |f'''| / 6 ~ 1e-12 relative,
      // rounding ~ eps |f_i| / h ~ 2e-10 |f_i| per unit of Z_k. With |f_i| <= ~1e5 (force rates,
      // N/s) and h ~ 1e-6..1e-3 that is <= ~1e-2 absolute on entries of size up to ~1e7; bound
      // 1e-6 of the row's largest entry plus 2e-10 |f_i| / h.
      const double h = 1e-6 * (1.0 + std::abs(Z(k)));
      FullState Zp = Z, Zm = Z;
      Zp(k) += h;
      Zm(k) -= h;
      const FullState fp = full_derivative(p, cfg, Zp, u), fm = full_derivative(p, cfg, Zm, u);
      const FullState f0 = full_derivative(p, cfg, Z, u);
      for (int i = 0; i < ifull::n; ++i) {
        const double fd = (fp(i) - fm(i)) / (2.0 * h);
        const double bound = 1e-6 * J.row(i).cwiseAbs().maxCoeff() + 2e-10 * std::abs(f0(i)) / h + 1e-12;
        BOOST_CHECK_MESSAGE(std::abs(J(i, k) - fd) <= bound, "formulation " << static_cast<int>(f) << " J(" << i << ","
                                                                             << k << ") = " << J(i, k) << ", central "
                                                                             << fd << ", bound " << bound);
      }
    }
  }
}

// Both methods solve the same ODE to their stated tolerances, so they agree within the sum of
// their global error bounds. Each accepted step's local error is bounded by the controller: dopri5
// (max norm) |e_i| <= tol (1 + |z_i|) (atol = rtol = tol; Odeint's check also adds dt |z_dot_i|,
// neglected: it is small next to |z_i| for dt <= 2.5 ms), rosenbrock4 (RMS norm over 16 states)
// |e_i| <= sqrt(16) tol (1 + |z_i|). Without assuming any contraction, the global error is at most
// the sum over steps: bound_i = (n_rk45 + 4 n_ros) tol (1 + max_t |z_i|), with n_rk45 =
// evaluations / 6 (6 new evaluations per Dormand-Prince step) and n_ros = Jacobians (one per
// attempted step). A 2 N m pulse excites roll by ~3e-2 rad, far above the bound on phi (~1e-5 rad).
BOOST_AUTO_TEST_CASE(rosenbrock_agrees_with_rk45_on_a_normal_run) {
  const VehicleParams& p = test::gsxr1000();
  const Equilibrium eq = straight_running_equilibrium(p, ModelConfig{}, units::kph_to_mps(80));
  const double tol = 1e-9;
  const InputPolicy pulse = steer_pulse(eq.u, 2.0, 0.5, 1.0);
  const Trajectory rk = simulate(p, ModelConfig{}, start(eq), pulse, options(Integrator::rk45, tol, 2.0));
  const Trajectory ros = simulate(p, ModelConfig{}, start(eq), pulse, options(Integrator::rosenbrock, tol, 2.0));
  BOOST_REQUIRE(rk.status == SimStatus::completed && ros.status == SimStatus::completed);
  BOOST_REQUIRE_EQUAL(rk.t.size(), ros.t.size());
  BOOST_CHECK_EQUAL(rk.jacobian_evaluations, 0);
  BOOST_CHECK_GT(ros.jacobian_evaluations, 0);
  const double steps = rk.rhs_evaluations / 6.0 + 4.0 * ros.jacobian_evaluations;
  const double dev = max_deviation(rk, ros);
  BOOST_TEST_MESSAGE("rk45 " << rk.rhs_evaluations << " evaluations; rosenbrock " << ros.rhs_evaluations << " ("
                             << ros.jacobian_evaluations << " Jacobians); max deviation " << dev);
  FullState scale = FullState::Zero();
  for (const FullState& Z : rk.Z) scale = scale.cwiseMax(Z.cwiseAbs());
  for (size_t k = 0; k < rk.t.size(); ++k)
    for (int i = 0; i < 10; ++i)  // angles and speeds
      BOOST_CHECK_MESSAGE(std::abs(rk.Z[k](i) - ros.Z[k](i)) <= steps * tol * (1.0 + scale(i)),
                          "state " << i << " at t = " << rk.t[k] << ": rk45 " << rk.Z[k](i) << ", rosenbrock "
                                   << ros.Z[k](i) << ", bound " << steps * tol * (1.0 + scale(i)));
  BOOST_CHECK_GT(scale(ix::phi), 1e-3);  // the pulse really excited the lateral dynamics
  BOOST_CHECK_LT(steps * tol * (1.0 + scale(ix::phi)), 1e-2 * scale(ix::phi));  // the bound is far below the motion
}

// The audit's stiff steering damper K_delta = 1e9 N m s/rad (an eigenvalue near -K_delta / I_steer
// ~ -1e10 1/s; rk45 is refused by the stiffness guard, simulate_test) with a 2 N m steering step
// from t = 0: rosenbrock runs the whole second within the default budgets. Physics: the damper
// dominates the steering equation I delta_ddot + K_delta delta_dot = tau + tau_other, so after
// ~I/K_delta ~ 1e-10 s delta_dot = (tau + tau_other) / K_delta. Near straight running every other
// steering torque (trail, aligning moment, gyroscopic) is well below 100 N m, so |delta_dot| <=
// 100 / 1e9 = 1e-7 rad/s and |delta - delta_0| <= 1e-7 rad over 1 s, while delta_dot >= 0.5 x 2/1e9
// shows the step acted (tau_other stays small next to 2 N m while delta is held).
BOOST_AUTO_TEST_CASE(stiff_damper_integrates_within_the_budget) {
  const VehicleParams& p0 = test::gsxr1000();
  const Equilibrium eq = straight_running_equilibrium(p0, ModelConfig{}, units::kph_to_mps(80));
  VehicleParams p = p0;
  p.K_delta = 1e9;
  const double tau = 2.0;
  const InputPolicy step_now = steer_pulse(eq.u, tau, 0.0, 1e9);
  const auto t0 = std::chrono::steady_clock::now();
  const Trajectory tr = simulate(p, ModelConfig{}, start(eq), step_now, options(Integrator::rosenbrock, 1e-8, 1.0));
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  BOOST_TEST_MESSAGE("stiff damper on rosenbrock: " << tr.rhs_evaluations << " evaluations, " << tr.jacobian_evaluations
                                                    << " Jacobians, " << wall << " s");
  BOOST_REQUIRE_MESSAGE(tr.status == SimStatus::completed, tr.message);
  BOOST_CHECK(!tr.budget_exceeded);
  BOOST_CHECK_EQUAL(tr.t.size(), 101u);
  // Far inside the stiffness guard: the whole run uses less than one interval's budget (1e4).
  BOOST_CHECK_LT(tr.rhs_evaluations, 10000);
  // The audit's limit, 10 s in Release (~0.01 s there), times the build's budget factor
  // (MOTO_TEST_TIME_SCALE, tests/CMakeLists.txt: 15 under the sanitizers).
  BOOST_TEST_MESSAGE("wall-clock budget " << 10.0 * MOTO_TEST_TIME_SCALE << " s");
  BOOST_CHECK_LT(wall, 10.0 * MOTO_TEST_TIME_SCALE);
  for (size_t k = 1; k < tr.t.size(); ++k) {
    const FullState& Z = tr.Z[k];
    BOOST_CHECK_LE(std::abs(Z(ix::delta) - eq.X(ix::delta)), 1e-7);
    BOOST_CHECK_LE(std::abs(Z(ix::delta_dot)), 100.0 / p.K_delta);
    BOOST_CHECK_GE(Z(ix::delta_dot), 0.5 * tau / p.K_delta);
  }
}

// Error order in the tolerance: against a fine Dormand-Prince reference (1e-13), the error of the
// angles and speeds falls with the tolerance by at least sqrt(10) per decade (tolerance
// proportionality predicts 10; below 1e-6 the interval length, not the tolerance, limits the step)
// and stays below 10 tol (observed ~0.2 tol): a wrong Jacobian or error estimate breaks both.
BOOST_AUTO_TEST_CASE(rosenbrock_error_shrinks_with_tolerance) {
  const VehicleParams& p = test::gsxr1000();
  const Equilibrium eq = straight_running_equilibrium(p, ModelConfig{}, units::kph_to_mps(80));
  const InputPolicy pulse = steer_pulse(eq.u, 2.0, 0.5, 1.0);
  const Trajectory ref = simulate(p, ModelConfig{}, start(eq), pulse, options(Integrator::rk45, 1e-13, 1.5));
  double prev = 0.0;
  for (double tol : {1e-6, 1e-7, 1e-8, 1e-9, 1e-10}) {
    const Trajectory tr = simulate(p, ModelConfig{}, start(eq), pulse, options(Integrator::rosenbrock, tol, 1.5));
    BOOST_REQUIRE(tr.status == SimStatus::completed);
    const double err = max_deviation(tr, ref);
    BOOST_TEST_MESSAGE("tol " << tol << ": max error " << err << ", " << tr.rhs_evaluations << " evaluations");
    BOOST_CHECK_LT(err, 10.0 * tol);
    if (prev > 0.0) BOOST_CHECK_GE(prev / err, std::sqrt(10.0));
    prev = err;
  }
}
