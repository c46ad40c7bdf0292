// Tests of estimator/src/observer/normal_loads.cpp (docs/observer.md sec. 12): exact identities of
// the quasi-static load transfer.
#define BOOST_TEST_MODULE normal_loads_test
#include <boost/test/unit_test.hpp>

#include <cmath>

#include "moto/estimator/dynamics/model.hpp"
#include "moto/estimator/equilibrium.hpp"
#include "moto/estimator/observer/normal_loads.hpp"
#include "vehicles.hpp"

using namespace moto;

BOOST_AUTO_TEST_CASE(static_drag_braking_and_lift) {
  const VehicleParams& p = test::gsxr1000();
  const StaticLoads s = static_loads(p);
  const double w = p.l_f + p.l_r, tol = 1e-9 * s.m * p.g;  // round-off of sums of ~3e3 N terms
  // At rest the loads are eq. (10).
  const obs::NormalLoads L0 = obs::estimate_normal_loads(p, State::Zero(), 0.0);
  BOOST_CHECK_CLOSE_FRACTION(L0.F_fz, s.F_fz, 1e-12);
  BOOST_CHECK_CLOSE_FRACTION(L0.F_rz, s.F_rz, 1e-12);
  // Straight running at 80 km/h: a_x = 0, the drag at G_r (height h) moves h D / w to the rear.
  const Equilibrium eq = straight_running_equilibrium(p, ModelConfig{}, 80 / 3.6);
  const obs::NormalLoads L = obs::estimate_normal_loads(p, eq.X, 0.0);
  const double D = 0.5 * p.rho_air * p.C_d * p.A_v * eq.speed * eq.speed;
  BOOST_CHECK_SMALL(L.a_x, 1e-9);
  BOOST_CHECK_SMALL(L.F_fz - (s.F_fz - p.h * D / w), tol);
  BOOST_CHECK_SMALL(L.F_fz + L.F_rz - s.m * p.g, tol);
  // Braking 1000 N on the front tyre: a_x = -1000 N / m, h_m m a_x / w moves to the front.
  State X = eq.X;
  X(ix::F_fx) -= 1000.0;
  const obs::NormalLoads B = obs::estimate_normal_loads(p, X, 0.0);
  BOOST_CHECK_SMALL(B.F_fz - L.F_fz - s.h_m * 1000.0 / w, tol);
  // An estimated resistance of 1000 N acts as the same braking force.
  const obs::NormalLoads R = obs::estimate_normal_loads(p, eq.X, 1000.0);
  BOOST_CHECK_SMALL(R.F_fz - B.F_fz, tol);
  // Lift 0.09 m^2 at x_cp = 0.1 m: total load less the lift, front less lift (l_r + x_cp) / w.
  obs::AeroLoadParams a;
  a.lift_area = 0.09;
  a.x_cp = 0.1;
  a.h_cp = p.h;
  const obs::NormalLoads A = obs::estimate_normal_loads(p, eq.X, 0.0, a);
  const double lift = 0.5 * p.rho_air * 0.09 * eq.speed * eq.speed;
  BOOST_CHECK_SMALL(A.F_fz + A.F_rz - (s.m * p.g - lift), tol);
  BOOST_CHECK_SMALL(A.F_fz - (L.F_fz - lift * (p.l_r + 0.1) / w), tol);
}
