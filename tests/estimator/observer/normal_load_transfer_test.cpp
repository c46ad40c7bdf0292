// Tests of the model's quasi-static load transfer (ModelConfig::load_transfer,
// estimator/include/moto/estimator/dynamics/load_transfer.hpp, compute_tyre_forces.cpp; docs/observer.md
// sec. 12.1): the identities of the balance (eq. (10) bitwise without longitudinal force, the sum of
// the loads, the transfer h_m F / w of a braking force, the floors of a lifted wheel) and the exact
// Jacobians with the option on, against forward-mode AD along all 18 variables through h and
// against central differences.
#define BOOST_TEST_MODULE normal_load_transfer_test
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <limits>

#include "check_close.hpp"
#include "../model_samples.hpp"
#include "moto/estimator/dynamics/jacobian.hpp"
#include "moto/estimator/dynamics/load_transfer.hpp"
#include "random_states.hpp"
#include "vehicles.hpp"

using namespace moto;
using moto::test::Tol;
using moto::test::all_configs;
using moto::test::name_of;
using moto::test::row_scale;
using moto::test::variable_scales;

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

ModelConfig with_transfer(ModelConfig c = {}) {
  c.load_transfer = true;
  return c;
}

/// The tyre loads h uses at (X, u) [N], front and rear.
Eigen::Vector2d loads_at(const Model& m, const State& X, const Input& u) {
  Data<double> d;
  h<double>(m, d, X, u);
  return {d.tyre[kFront].Fz, d.tyre[kRear].Fz};
}

}  // namespace

BOOST_AUTO_TEST_CASE(no_longitudinal_force_gives_the_static_loads_bitwise) {
  const VehicleParams& p = test::gsxr1000();
  const Model on(p, with_transfer()), off(p, ModelConfig{});
  // The formula: a_x = 0, no drag: the operations of eq. (10), so the same bits.
  const TransferredLoads<double> L = transferred_loads<double>(on.loads, on.g, on.l_r, on.wheelbase, 0.0, 1.0, 0.0, p.h, 0.0);
  BOOST_CHECK_EQUAL(L.F_z[0], on.loads.F_fz);
  BOOST_CHECK_EQUAL(L.F_z[1], on.loads.F_rz);
  // The model at rest (every speed and force zero: no drag, rolling resistance tanh(0) = 0), leaned
  // and steered: the loads are eq. (10)'s and h is that of the static-load model, bit for bit.
  State X = State::Zero();
  X(ix::phi) = 0.3;
  X(ix::delta) = 0.1;
  const Input u = Input::Zero();
  const Eigen::Vector2d F = loads_at(on, X, u);
  BOOST_CHECK_EQUAL(F(0), on.tyre[kFront].Fz);
  BOOST_CHECK_EQUAL(F(1), on.tyre[kRear].Fz);
  Data<double> d_on, d_off;
  const State h_on = h<double>(on, d_on, X, u), h_off = h<double>(off, d_off, X, u);
  for (int i = 0; i < ix::n; ++i) BOOST_CHECK_EQUAL(h_on(i), h_off(i));
}

BOOST_AUTO_TEST_CASE(sum_and_braking_transfer_and_lift_floors) {
  const VehicleParams& p = test::gsxr1000();
  const Model m(p, with_transfer());
  const StaticLoads& s = m.loads;
  const double w = p.l_f + p.l_r, mg = s.m * p.g;
  // Round-off: a handful of operations on terms of up to m g ~ 2.5e3 N, each within eps of it.
  const double tol = 16 * kEps * mg;
  // Braking force F on the front tyre at rest speeds (no drag, no rolling), upright and at 30 deg:
  // a_x = -F / m moves m a_x h_m cos(phi) / w = h_m F cos(phi) / w to the front; the sum stays
  // eq. (10)'s (the model has no lift: m g).
  for (const double phi : {0.0, 0.5235987755982988}) {
    for (const double F : {300.0, 1000.0, 2000.0}) {
      State X = State::Zero();
      X(ix::phi) = phi;
      X(ix::F_fx) = -F;
      const Eigen::Vector2d L = loads_at(m, X, Input::Zero());
      BOOST_CHECK_SMALL(L(0) - (s.F_fz + s.h_m * F * std::cos(phi) / w), tol);
      BOOST_CHECK_SMALL(L(0) + L(1) - mg, tol);
    }
  }
  // Wheel lift: a braking force beyond the stoppie point (a_x h_m < -g (l_f - l_m)) puts the rear
  // at its floor and the front at the rest of the weight; a traction beyond the wheelie point the
  // front at its floor. Either way the sum stays m g.
  for (const double F : {-8000.0, 8000.0}) {
    State X = State::Zero();
    X(ix::F_rx) = F;
    const Eigen::Vector2d L = loads_at(m, X, Input::Zero());
    const int lifted = F < 0 ? kRear : kFront;
    BOOST_CHECK_SMALL(L(lifted) - kLoadFloorFraction * m.tyre[lifted].Fz, tol);
    BOOST_CHECK_SMALL(L(0) + L(1) - mg, tol);
    BOOST_CHECK_GT(L(lifted), 0.0);
  }
}

BOOST_AUTO_TEST_CASE(model_loads_follow_the_state_balance_with_drag_and_rolling_resistance) {
  // At speed: a_x = (F_fx + F_rx + F_drag) / m with the model's own drag at G_r (height h) and the
  // couple M_y = M_roll,f + M_roll,r of the rolling-resistance moments at eq. (10)'s loads (written by
  // the pass with the option off): F_fz = F_fz^s - (D h + m a_x h_m - M_y) cos(phi) / w, D = -F_drag.
  const VehicleParams& p = test::gsxr1000_rolling();
  const Model on(p, with_transfer()), off(p, ModelConfig{});
  test::StateSampler smp(301);
  const double w = p.l_f + p.l_r;
  for (int i = 0; i < 20; ++i) {
    const State X = smp.state();
    const Input u = smp.input();
    Data<double> d;
    h<double>(off, d, X, u);
    const double a_x = (X(ix::F_fx) + X(ix::F_rx) + d.F_drag) / on.loads.m;
    const double M_y = d.tyre[0].M_roll + d.tyre[1].M_roll;
    const double raw =
        on.loads.F_fz - (-d.F_drag * p.h + on.loads.m * a_x * on.loads.h_m - M_y) * std::cos(X(ix::phi)) / w;
    const Eigen::Vector2d L = loads_at(on, X, u);
    const double lo = kLoadFloorFraction * on.loads.F_fz, hi = on.loads.F_fz + (1 - kLoadFloorFraction) * on.loads.F_rz;
    BOOST_CHECK_SMALL(L(0) - std::min(std::max(raw, lo), hi), 16 * kEps * on.loads.m * p.g);
  }
}

BOOST_AUTO_TEST_CASE(fast_jacobian_with_load_transfer_matches_ad_through_h) {
  // The fast path (the affine F columns plus the chain through the loads, jacobian.cpp) against
  // Dual<double, 18> along every state and input through the same h: equal in exact arithmetic;
  // the round-off bound of jacobian_test (1e-12 of the row scale: sums of products to ~1e2 eps,
  // times cond(M) ~1e2 on the v_dot rows).
  test::StateSampler s(302);
  for (const ModelConfig& base : all_configs(true)) {
    const ModelConfig cfg = with_transfer(base);
    const Model model(test::gsxr1000_rolling(), cfg);
    JacobianData jd;
    Data<LinScalar> dl;
    Linearization L;
    for (int i = 0; i < 40; ++i) {
      const State X = s.state();
      const Input u = s.input();
      compute_jacobians(model, jd, X, u, L);
      StateT<LinScalar> Xd;
      InputT<LinScalar> ud;
      for (int k = 0; k < ix::n; ++k) Xd(k) = LinScalar::variable(X(k), k);
      for (int k = 0; k < iu::n; ++k) ud(k) = LinScalar::variable(u(k), ix::n + k);
      const StateT<LinScalar> hd = h<LinScalar>(model, dl, Xd, ud);
      Eigen::Matrix<double, 14, 18> J, JR;
      J << L.A, L.B;
      State h0;
      for (int r = 0; r < 14; ++r) {
        h0(r) = hd(r).v;
        for (int c = 0; c < 18; ++c) JR(r, c) = hd(r).d[c];
      }
      for (int r = 0; r < 14; ++r) {
        const double row = row_scale(JR, h0, r);
        const double err = (J.row(r) - JR.row(r)).transpose().cwiseProduct(variable_scales()).cwiseAbs().maxCoeff();
        BOOST_CHECK_MESSAGE(err <= 1e-12 * row, name_of(cfg) + " state " + std::to_string(i) + " row " +
                                                    std::to_string(r) + ": " + std::to_string(err / row));
      }
    }
  }
}

BOOST_AUTO_TEST_CASE(fast_jacobian_with_load_transfer_matches_central_differences) {
  // Step h_j = 1e-6 s_j; truncation <= 1e-8 of the row and round-off 2e-10 |h_i| (jacobian_test's
  // derivation; the load is affine in F and smooth in phi, v: no new third derivatives of size).
  // Bound 1e-7 of the row scale. A sample within a step of a floor's kink would break central
  // differences: at this seed none is (the loads are printed on failure).
  test::StateSampler s(303);
  const Eigen::Matrix<double, 18, 1> sc = variable_scales();
  for (const ModelConfig& base : all_configs(true)) {
    const ModelConfig cfg = with_transfer(base);
    const Model model(test::gsxr1000_rolling(), cfg);
    JacobianData jd;
    Data<double> d;
    Linearization L;
    for (int i = 0; i < 10; ++i) {
      const State X = s.state();
      const Input u = s.input();
      compute_jacobians(model, jd, X, u, L);
      Eigen::Matrix<double, 14, 18> J, Jfd;
      J << L.A, L.B;
      using Z = Eigen::Matrix<double, 18, 1>;  // (X, u)
      const auto h_at = [&](const Z& z) { return State(h<double>(model, d, State(z.head<14>()), Input(z.tail<4>()))); };
      const Z z = (Z() << X, u).finished();
      for (int j = 0; j < 18; ++j) {
        const Z dz = Z::Unit(j) * (1e-6 * sc(j));
        Jfd.col(j) = (h_at(z + dz) - h_at(z - dz)) / (2 * dz(j));
      }
      const Eigen::Vector2d F = loads_at(model, X, u);
      for (int r = 0; r < 14; ++r) {
        const double row = row_scale(J, L.h0, r);
        for (int j = 0; j < 18; ++j)
          MOTO_CHECK_CLOSE(J(r, j) * sc(j), Jfd(r, j) * sc(j), Tol{0.0, 1e-7 * row},
                           name_of(cfg) + " loads " + std::to_string(F(0)) + "/" + std::to_string(F(1)) + " dh_" +
                               std::to_string(r) + "/dz_" + std::to_string(j));
      }
    }
  }
}

BOOST_AUTO_TEST_CASE(force_columns_see_the_transfer) {
  // The chain through the loads is not zero: at a 0.5 g braking state the front tyre's force rows
  // depend on F_rx (its load does), which they cannot with static loads. Guards against a fast
  // path that drops the chain (the AD comparison above would fail too; this names the cause).
  const VehicleParams& p = test::gsxr1000();
  const Equilibrium eq = straight_running_equilibrium(p, ModelConfig{}, 25.0);
  State X = eq.X;
  X(ix::F_fx) = -0.5 * static_loads(p).m * p.g;
  X(ix::thf_dot) *= 0.95;  // braking slip -0.05 (free rolling has F_x_ss = 0 at every load)
  X(ix::F_fy) = 300.0;  // some lateral force, so that d F_fy_ss / d F_z is not zero by symmetry
  X(ix::phi) = 0.2;
  const Linearization on = linearize(p, with_transfer(), X, eq.u), off = linearize(p, ModelConfig{}, X, eq.u);
  BOOST_CHECK_EQUAL(off.A(ix::F_fx, ix::F_rx), 0.0);
  BOOST_CHECK_NE(on.A(ix::F_fx, ix::F_rx), 0.0);
  BOOST_CHECK_NE(on.A(ix::F_fy, ix::F_rx), 0.0);
}
