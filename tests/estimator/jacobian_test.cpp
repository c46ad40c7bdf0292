// Tests of the fast exact Jacobians (estimator/src/dynamics/jacobian.cpp, output_jacobian.cpp):
// against the linearization of before the split (Dual<double, 18> through the whole reference h,
// reference/jourdain_reference.cpp) at 100 random states per configuration, against central
// differences of h, and the output Jacobians against Dual<double, 18> through h and the output map.
#define BOOST_TEST_MODULE jacobian_test
#include <boost/test/unit_test.hpp>

#include <cmath>

#include "check_close.hpp"
#include "moto/estimator/dynamics/jacobian.hpp"
#include "moto/estimator/sensors.hpp"
#include "moto/io/sensor_loader.hpp"
#include "model_samples.hpp"
#include "random_states.hpp"
#include "reference/jourdain_reference.hpp"
#include "vehicles.hpp"

using namespace moto;
using moto::test::Tol;
using moto::test::all_configs;
using moto::test::name_of;
using moto::test::row_scale;
using moto::test::variable_scales;

BOOST_AUTO_TEST_CASE(fast_jacobian_matches_the_reference_linearization) {
  // Same derivatives in exact arithmetic; the fast path differentiates the closed-form kinematics
  // and solves M dv_dot = d(Q_a - ID) instead of propagating 18 directions through the Cholesky
  // factorization, so the round-off differs. Each A_ij s_j is a derivative of h_i over a typical
  // variation; both are sums of products to ~1e2 eps of the row scale, times cond(M) ~1e2 for the
  // v_dot rows: bound 1e-12 of the row scale.
  test::StateSampler s(201);
  double worst = 0.0;
  for (const VehicleParams* p : {&test::gsxr1000(), &test::gsxr1000_paper(), &test::gsxr1000_round()}) {
    for (const ModelConfig& cfg : all_configs(true)) {
      const Model model(*p, cfg);
      JacobianData jd;
      Linearization L;
      for (int i = 0; i < 100; ++i) {
        const State X = s.state();
        const Input u = s.input();
        compute_jacobians(model, jd, X, u, L);
        const Linearization R = reference::linearize(*p, cfg, X, u);
        Eigen::Matrix<double, 14, 18> J, JR;
        J << L.A, L.B;
        JR << R.A, R.B;
        for (int r = 0; r < 14; ++r) {
          const double row = row_scale(JR, R.h0, r);
          const double err = (J.row(r) - JR.row(r)).transpose().cwiseProduct(variable_scales()).cwiseAbs().maxCoeff();
          worst = std::max(worst, err / row);
          BOOST_CHECK_MESSAGE(err <= 1e-12 * row, name_of(cfg) + " state " + std::to_string(i) + " row " +
                                                      std::to_string(r) + ": " + std::to_string(err / row));
          MOTO_CHECK_CLOSE(L.h0(r), R.h0(r), Tol{0.0, 1e-13 * row}, "h0");
        }
      }
    }
  }
  BOOST_TEST_MESSAGE("worst row-relative difference to the reference: " << worst);
}

BOOST_AUTO_TEST_CASE(fast_jacobian_matches_central_differences) {
  // Central differences with step h_j = 1e-6 s_j. Truncation h_j^2/6 |d^3 h_i / dz_j^3|: the MF-MC
  // curves at low V_ref give third derivatives up to ~6e4 row / s_j^3 (measured: at 1e-5 s_j the
  // truncation reached 1e-6 of the row), so <= 1e-8 row at 1e-6 s_j; round-off eps |h_i| / 1e-6
  // = 2e-10 |h_i|. Bound 1e-7 of the row scale.
  // Also with rolling resistance on (docs/model.md sec. 8.6): its tanh(V_cx / v_s) is saturated at
  // the sampled speeds, so the same truncation bound holds.
  test::StateSampler s(202);
  const Eigen::Matrix<double, 18, 1> sc = variable_scales();
  for (const VehicleParams* p : {&test::gsxr1000(), &test::gsxr1000_rolling()})
  for (const ModelConfig& cfg : all_configs(true)) {
    const Model model(*p, cfg);
    JacobianData jd;
    Data<double> d;
    Linearization L;
    for (int i = 0; i < 10; ++i) {
      const State X = s.state();
      const Input u = s.input();
      compute_jacobians(model, jd, X, u, L);
      Eigen::Matrix<double, 14, 18> J, Jfd;
      J << L.A, L.B;
      for (int j = 0; j < 18; ++j) {
        const double hj = 1e-6 * sc(j);
        State Xp = X, Xm = X;
        Input up = u, um = u;
        if (j < 14) { Xp(j) += hj; Xm(j) -= hj; } else { up(j - 14) += hj; um(j - 14) -= hj; }
        const State hp = h<double>(model, d, Xp, up);
        Jfd.col(j) = (hp - h<double>(model, d, Xm, um)) / (2 * hj);
      }
      for (int r = 0; r < 14; ++r) {
        const double row = row_scale(J, L.h0, r);
        for (int j = 0; j < 18; ++j)
          MOTO_CHECK_CLOSE(J(r, j) * sc(j), Jfd(r, j) * sc(j), Tol{0.0, 1e-7 * row},
                           name_of(cfg) + " dh_" + std::to_string(r) + "/dz_" + std::to_string(j));
      }
    }
  }
}

BOOST_AUTO_TEST_CASE(body_formulation_psi_column_is_exactly_zero) {
  // Heading invariance (docs/model.md sec. 2): exact zero at any heading, not only at psi = 0.
  test::StateSampler s(203);
  const Model model(test::gsxr1000(), ModelConfig{});
  JacobianData jd;
  Linearization L;
  for (int i = 0; i < 10; ++i) {
    compute_jacobians(model, jd, s.state(), s.input(), L);
    BOOST_CHECK_EQUAL(L.A.col(ix::psi).cwiseAbs().maxCoeff(), 0.0);
  }
}

BOOST_AUTO_TEST_CASE(output_jacobians_match_ad_through_h_and_the_output_map) {
  // C, D from the fast A, B fed into the output map as Dual X_dot, against Dual<double, 18> through
  // the reference h and the same output map. The output map is linear in X_dot for the paper
  // channels and smooth for the IMU; differences are those of A, B (1e-12 of the row scale above)
  // carried through O(1) factors: bound 1e-12 of each output row's scale.
  test::StateSampler s(204);
  const VehicleParams& p = test::gsxr1000();
  const SensorSet imu = io::load_sensor_set(test::source_path("data/sensors/imu.toml"));
  const SensorSet paper = paper_sensor_set();
  for (const SensorSet* set : {&paper, &imu}) {
    for (const ModelConfig& cfg : all_configs(true)) {
      for (int i = 0; i < 10; ++i) {
        const State X = s.state();
        const Input u = s.input();
        const OutputLinearization O = linearize_outputs(p, cfg, *set, X, u);
        StateT<LinScalar> Xd;
        InputT<LinScalar> ud;
        for (int k = 0; k < ix::n; ++k) Xd(k) = LinScalar::variable(X(k), k);
        for (int k = 0; k < iu::n; ++k) ud(k) = LinScalar::variable(u(k), ix::n + k);
        const VecX<LinScalar> y = output_map<LinScalar>(p, cfg, *set, Xd, reference::h<LinScalar>(p, cfg, Xd, ud));
        for (int r = 0; r < set->size(); ++r) {
          Eigen::Matrix<double, 1, 18> ref;
          for (int c = 0; c < 18; ++c) ref(c) = y(r).d[c];
          Eigen::Matrix<double, 1, 18> got;
          got << O.C.row(r), O.D.row(r);
          const double row = ref.cwiseProduct(variable_scales().transpose()).cwiseAbs().maxCoeff() + std::abs(y(r).v);
          const double err = (got - ref).cwiseProduct(variable_scales().transpose()).cwiseAbs().maxCoeff();
          BOOST_CHECK_MESSAGE(err <= 1e-12 * row, name_of(cfg) + " output row " + std::to_string(r) + ": " +
                                                      std::to_string(err / row));
          MOTO_CHECK_CLOSE(O.y0(r), y(r).v, Tol{0.0, 1e-13 * row}, "y0");
        }
      }
    }
  }
}
