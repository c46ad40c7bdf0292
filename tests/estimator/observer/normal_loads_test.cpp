// Tests of estimator/src/observer/normal_loads.cpp (docs/observer.md sec. 12): exact identities of
// the quasi-static load transfer.
#define BOOST_TEST_MODULE normal_loads_test
#include <boost/test/unit_test.hpp>

#include <cmath>

#include "moto/estimator/dynamics/model.hpp"
#include "moto/estimator/equilibrium.hpp"
#include "moto/estimator/observer/augmentation.hpp"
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
  // An estimated resistance moment sum d_k R_k = 282 N m (1000 N on the front wheel, R_f = 0.282 m)
  // is a couple of -282 N m on the machine (its slip forces are in the tyre states), moving
  // 282 N m / w to the rear.
  const obs::NormalLoads R = obs::estimate_normal_loads(p, eq.X, 282.0);
  BOOST_CHECK_SMALL(R.a_x - L.a_x, 1e-12);
  BOOST_CHECK_SMALL(R.F_fz - (L.F_fz - 282.0 / w), tol);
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

BOOST_AUTO_TEST_CASE(rolling_resistance_is_a_couple) {
  // f_r = 0.015 at 80 km/h (docs/model.md sec. 8.6, rolling resistance): at the model's equilibrium the
  // tyre states carry the resistance (F_fx + F_rx = D), so a_x = 0, and the moments -f_r F_z R of both
  // wheels (tanh(Omega R / v_s) = 1 to 1e-16 at Omega R / v_s = 222) move
  // (f_r,f F_fz R_f + f_r,r F_rz R_r) / w to the rear on top of the drag's h D / w.
  const VehicleParams& p = test::gsxr1000_rolling();
  const StaticLoads s = static_loads(p);
  const double w = p.l_f + p.l_r, tol = 1e-9 * s.m * p.g;  // round-off of sums of ~3e3 N terms
  const Equilibrium eq = straight_running_equilibrium(p, ModelConfig{}, 80 / 3.6);
  const obs::NormalLoads L = obs::estimate_normal_loads(p, eq.X, 0.0);
  const double D = 0.5 * p.rho_air * p.C_d * p.A_v * eq.speed * eq.speed;
  const double M = p.front_wheel.rolling_resistance * s.F_fz * p.front_wheel.radius +
                   p.rear_wheel.rolling_resistance * s.F_rz * p.rear_wheel.radius;  // [N m]
  BOOST_CHECK_SMALL(L.a_x, 1e-9);  // the equilibrium's residual (its Newton tolerance) over m
  BOOST_CHECK_SMALL(L.F_fz - (s.F_fz - (p.h * D + M) / w), tol);
  BOOST_CHECK_SMALL(L.F_fz + L.F_rz - s.m * p.g, tol);
}

BOOST_AUTO_TEST_CASE(resistance_moment_on_each_wheels_own_lever) {
  // obs::resistance_moment: each resistance state d on the radius of its own wheel (Table 1: R_f =
  // 0.282 m, R_r = 0.297 m, different), a total split as the static loads w_f = F_fz^s / (m g).
  // Hand values: 1000 N front -> 282 N m, 1000 N rear -> 297 N m, 1000 N total -> 1000 (w_f 0.282 +
  // (1 - w_f) 0.297) N m; the bias states contribute nothing. Exact to the round-off of 4 products.
  const VehicleParams& p = test::gsxr1000();
  BOOST_TEST_REQUIRE(p.front_wheel.radius == 0.282);
  BOOST_TEST_REQUIRE(p.rear_wheel.radius == 0.297);
  const StaticLoads s = static_loads(p);
  const double w_f = s.F_fz / (s.F_fz + s.F_rz), tol = 1e-12;  // [N m], 4 eps x 300 N m
  using D = obs::Disturbance;
  obs::Augmentation a;
  a.states = {{D::resistance_front, 0.0, 1.0}, {D::gyro_bias_x, 0.0, 1.0}, {D::resistance_rear, 0.0, 1.0},
              {D::resistance_total, 0.0, 1.0}};
  const auto at = [&](double f, double b, double r, double t) {
    return obs::resistance_moment(p, a, Eigen::Vector4d(f, b, r, t));
  };
  BOOST_CHECK_SMALL(at(1000.0, 0.0, 0.0, 0.0) - 282.0, tol);
  BOOST_CHECK_SMALL(at(0.0, 0.0, 1000.0, 0.0) - 297.0, tol);
  BOOST_CHECK_SMALL(at(0.0, 0.0, 0.0, 1000.0) - 1000.0 * (w_f * 0.282 + (1.0 - w_f) * 0.297), tol);
  BOOST_CHECK_EQUAL(at(0.0, 5.0, 0.0, 0.0), 0.0);
}
