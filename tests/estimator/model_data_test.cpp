// Tests of the Model/Data pipeline (estimator/src/dynamics): the stages against each other and
// against independent computations, the split evaluation against the evaluation of before the
// split (reference/jourdain_reference.cpp) at 100 random states, and the SPD solve's refusals.
#define BOOST_TEST_MODULE model_data_test
#include <boost/test/unit_test.hpp>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "check_close.hpp"
#include "moto/estimator/dynamics/algorithms.hpp"
#include "moto/estimator/dynamics/spd_solve.hpp"
#include "moto/estimator/jourdain.hpp"
#include "model_samples.hpp"
#include "random_states.hpp"
#include "reference/jourdain_reference.hpp"
#include "vehicles.hpp"

using namespace moto;
using namespace moto::test;  // Tol, all_configs, body, name_of, sample, Sample (model_samples.hpp)

namespace {

/// max |a - b| / max |b| over all entries (inf-norm relative error).
template <class A, class B> double rel_err(const A& a, const B& b) {
  return (a - b).cwiseAbs().maxCoeff() / b.cwiseAbs().maxCoeff();
}

double m_radius(const Model& m, int w) { return m.tyre[w].wheel.radius; }

/// Sum of the inf-norms of the terms of (5c): the scale of Q_r's rounding (terms cancel, e.g. the
/// wheels' gyroscopic and spin-axis terms, so the result can be much smaller than its terms). The
/// reference takes g_R as the skew part of R'' R^T, whose entries are ~|w|^2 (~6e4 1/s^2 for a wheel
/// spinning at 250 rad/s), so its g_R carries eps |w|^2: that enters through |P_w| |J| |w|^2.
double velocity_terms_scale(const Model& m, const Data<double>& d) {
  double s = 0.0;
  for (int i = 0; i < kNumBodies; ++i) {
    const BodyKinematics<double>& b = d.body[i];
    s += (b.P_v.transpose() * (m.mass[i] * b.a_R_O)).cwiseAbs().maxCoeff() +
         (b.P_w.transpose() * (b.J_O * b.g_R_O)).cwiseAbs().maxCoeff() +
         (b.P_w.transpose() * b.w_OB_O.cross(b.J_O * b.w_OB_O)).cwiseAbs().maxCoeff() +
         b.P_w.cwiseAbs().maxCoeff() * b.J_O.cwiseAbs().maxCoeff() * b.w_OB_O.squaredNorm();
  }
  return s;
}
/// Sum of the inf-norms of the terms of (5b): gravity, the tyre forces, the torques.
double applied_forces_scale(const Model& m, const Data<double>& d, const TyreForces4<double>& F, const Input& u) {
  double s = 0.0;
  for (int i = 0; i < kNumBodies; ++i) s += m.mass[i] * m.g * d.body[i].P_v.row(2).cwiseAbs().maxCoeff();
  for (int j = 0; j < 4; ++j) s += d.G_F.col(j).cwiseAbs().maxCoeff() * std::abs(F(j)) + d.G_u.col(j).cwiseAbs().maxCoeff() * std::abs(u(j));
  for (int w = 0; w < 2; ++w) {
    const BodyKinematics<double>& b = d.body[m.tyre[w].wheel_body];
    s += m.tyre[w].Fz * (b.P_v.cwiseAbs().maxCoeff() + b.P_w.cwiseAbs().maxCoeff() * d.tyre[w].p_CP_O.norm());
  }
  return s + m.K_delta * std::abs(d.v(iq::delta)) + m.drag_coefficient * d.v.head<2>().squaredNorm();
}

}  // namespace

BOOST_AUTO_TEST_CASE(split_evaluation_matches_the_reference_at_100_states) {
  // Not bitwise: the split pipeline writes the partial velocities in closed form (joint axes and
  // cross products) where the reference differentiates the poses by nested AD, so the same sums
  // are formed in a different order. A sum of n rounded products differs from another ordering by
  // at most ~n eps times the sum of |terms| (n <= ~40 here): bound 1e-14 (45 eps) of that scale:
  // for M its inf-norm (Gram matrices: no cancellation), for Q_r and Q_a the sum of the inf-norms of
  // their terms (velocity_terms_scale, applied_forces_scale), for F_dot = relax (F_ss - F) per entry
  // relax (1e-14 (|F_ss| + |F|) + the force bound below). v_dot = M^-1 (Q_a - Q_r) amplifies by cond(M) (computed): 1e-14 cond(M)
  // of |v_dot|_inf + |M^-1|(scale of Q). Slips are ratios of velocities formed to ~1e-14 of
  // (|Omega R| + |V_c|) / V_ref; forces move by at most the slip stiffness (< 30 Fz per unit slip,
  // pkx1 = 25.9) times that: bound 5e-13 Fz.
  test::StateSampler s(101);
  double worst_M = 0, worst_Q = 0, worst_vdot = 0;
  for (const VehicleParams* p : {&test::gsxr1000(), &test::gsxr1000_paper(), &test::gsxr1000_round()}) {
    for (const ModelConfig& cfg : all_configs()) {
      const Model model(*p, cfg);
      Data<double> d;
      for (int i = 0; i < 100; ++i) {
        const Sample x = sample(s);
        forward_dynamics<double>(model, d, x.q, x.v, x.F, x.u);
        const ModelEval<double> r = reference::evaluate_model<double>(*p, cfg, x.q, x.v, x.F, x.u);
        const std::string what = name_of(cfg) + " state " + std::to_string(i);
        worst_M = std::max(worst_M, rel_err(d.M, r.M));
        BOOST_CHECK_MESSAGE(rel_err(d.M, r.M) <= 1e-14, "M " + what);
        const double sQ_a = applied_forces_scale(model, d, x.F, x.u), sQ_r = velocity_terms_scale(model, d);
        worst_Q = std::max({worst_Q, (d.Q_a - r.Q_a).cwiseAbs().maxCoeff() / sQ_a,
                            (d.Q_r - r.Q_r).cwiseAbs().maxCoeff() / sQ_r});
        BOOST_CHECK_MESSAGE((d.Q_a - r.Q_a).cwiseAbs().maxCoeff() <= 1e-14 * sQ_a, "Q_a " + what);
        BOOST_CHECK_MESSAGE((d.Q_r - r.Q_r).cwiseAbs().maxCoeff() <= 1e-14 * sQ_r, "Q_r " + what);
        for (int k = 0; k < 4; ++k) {
          const double Fss = k < 2 ? d.tyre[k].Fx_ss : d.tyre[k - 2].Fy_ss;
          MOTO_CHECK_CLOSE(d.F_dot(k), r.F_dot(k), Tol{0.0, d.relax(k) * (1e-14 * (std::abs(Fss) + std::abs(x.F(k))) + 5e-13 * d.tyre[k % 2].Fz)}, "F_dot " + what);
        }
        BOOST_CHECK_MESSAGE(rel_err(d.q_dot, r.q_dot) <= 1e-15, "q_dot " + what);  // one product and sum
        const Eigen::SelfAdjointEigenSolver<Mat7<double>> es(r.M);
        const double cond = es.eigenvalues().maxCoeff() / es.eigenvalues().minCoeff();
        const double s_v = r.v_dot.cwiseAbs().maxCoeff() + (sQ_a + sQ_r) / es.eigenvalues().minCoeff();
        worst_vdot = std::max(worst_vdot, (d.v_dot - r.v_dot).cwiseAbs().maxCoeff() / (cond * s_v));
        BOOST_CHECK_MESSAGE((d.v_dot - r.v_dot).cwiseAbs().maxCoeff() <= 1e-14 * cond * s_v, "v_dot " + what);
        MOTO_CHECK_CLOSE(d.kinetic_energy, r.kinetic_energy, Tol{1e-14, 0.0}, "kinetic energy " + what);
        for (int w = 0; w < 2; ++w) {
          const auto &a = d.tyre[w], &b = r.tyre[w];
          BOOST_CHECK_MESSAGE(rel_err(a.p_OP_O, b.p_OP_O) <= 1e-14 && rel_err(a.V_c_O, b.V_c_O) <= 1e-14,
                              "contact point and velocity " + what);
          int qi = 0;
          const double slip_scale = 1e-14 * (std::abs(a.Omega) * m_radius(model, w) + a.V_c_O.norm()) / a.V_ref;
          for (auto [u, v] : {std::pair{a.kappa, b.kappa}, {a.beta, b.beta}, {a.gamma, b.gamma}, {a.Fx_ss, b.Fx_ss},
                              {a.Fy_ss, b.Fy_ss}})
            MOTO_CHECK_CLOSE(u, v, Tol{0.0, qi++ < 3 ? slip_scale : 5e-13 * a.Fz}, "tyre " + what);
        }
      }
    }
  }
  BOOST_TEST_MESSAGE("worst relative errors: M " << worst_M << ", Q " << worst_Q << ", v_dot/cond " << worst_vdot);
}

BOOST_AUTO_TEST_CASE(wrappers_are_the_pipeline_bitwise) {
  // evaluate_model and h by (VehicleParams, ModelConfig) build a Model and run the same stages.
  test::StateSampler s(102);
  const VehicleParams& p = test::gsxr1000();
  const Model model(p, ModelConfig{});
  Data<double> d;
  for (int i = 0; i < 20; ++i) {
    const State X = s.state();
    const Input u = s.input();
    const State a = h<double>(model, d, X, u);
    const State b = h<double>(p, ModelConfig{}, X, u);
    BOOST_CHECK((a.array() == b.array()).all());
  }
}

BOOST_AUTO_TEST_CASE(kinematics_stage_matches_jets_of_the_poses) {
  // Stage 1 against body_poses (kinematics.hpp) run on a second-order jet along the motion:
  // positions and orientations are the same operations in the same order (bitwise); velocities
  // and residual accelerations come from the closed forms vs. the jet's product rule, same terms in
  // another order: bound 1e-14 of each vector's scale (|v| ~ 70 m/s, |a| ~ |w|^2 r).
  // Also with toroidal tyres (docs/model.md sec. 3): the roll about the rear crown line, K for V.
  test::StateSampler s(103);
  for (const VehicleParams* pp : {&test::gsxr1000(), &test::gsxr1000_round()})
  for (const ModelConfig& cfg : all_configs()) {
    const VehicleParams& p = *pp;
    const Model model(p, cfg);
    Data<double> d;
    for (int i = 0; i < 25; ++i) {
      const Sample x = sample(s);
      compute_kinematics<double>(model, d, x.q, x.v);
      Vec7<double> qdd = Vec7<double>::Zero();
      if (cfg.formulation == Formulation::body) {  // d/dt(Tq) v at v_dot = 0
        qdd(iq::x) = -x.v(iq::psi) * d.q_dot(iq::y);
        qdd(iq::y) = x.v(iq::psi) * d.q_dot(iq::x);
      }
      Vec7<Jet<double>> qj;
      for (int j = 0; j < 7; ++j) qj(j) = Jet<double>(x.q(j), d.q_dot(j), qdd(j));
      const BodyPoses<Jet<double>> P = body_poses(p, qj);
      const BodyPoses<double> P0 = body_poses(p, x.q);
      for (int b = 0; b < kNumBodies; ++b) {
        const BodyKinematics<double>& k = d.body[b];
        BOOST_CHECK((k.p_OBcm_O.array() == P0.p_OBcm_O[b].array()).all());
        BOOST_CHECK((k.R_OB.array() == P0.R_OB[b].array()).all());
        Eigen::Vector3d v, a;
        Eigen::Matrix3d R1d, R2d;
        for (int r = 0; r < 3; ++r) {
          v(r) = P.p_OBcm_O[b](r).f1;
          a(r) = P.p_OBcm_O[b](r).f2;
          for (int c = 0; c < 3; ++c) {
            R1d(r, c) = P.R_OB[b](r, c).f1;
            R2d(r, c) = P.R_OB[b](r, c).f2;
          }
        }
        const Eigen::Matrix3d W = R1d * P0.R_OB[b].transpose(), G = R2d * P0.R_OB[b].transpose();
        const Eigen::Vector3d w(W(2, 1), W(0, 2), W(1, 0));                                   // [w]x = R' R^T
        const Eigen::Vector3d g(0.5 * (G(2, 1) - G(1, 2)), 0.5 * (G(0, 2) - G(2, 0)), 0.5 * (G(1, 0) - G(0, 1)));  // skew(R'' R^T)
        const double vs = v.norm() + 1.0, ws = w.norm() + 1.0;
        MOTO_CHECK_CLOSE((k.v_OBcm_O - v).norm(), 0.0, Tol{0.0, 1e-14 * vs}, "v body " + std::to_string(b));
        MOTO_CHECK_CLOSE((k.w_OB_O - w).norm(), 0.0, Tol{0.0, 1e-14 * ws}, "w body " + std::to_string(b));
        MOTO_CHECK_CLOSE((k.a_R_O - a).norm(), 0.0, Tol{0.0, 1e-14 * (a.norm() + ws * vs)}, "a_R body " + std::to_string(b));
        MOTO_CHECK_CLOSE((k.g_R_O - g).norm(), 0.0, Tol{0.0, 1e-14 * ws * ws}, "g_R body " + std::to_string(b));
      }
    }
  }
}

BOOST_AUTO_TEST_CASE(mass_matrix_is_the_hessian_of_kinetic_energy_from_pose_differences) {
  // Stage 2 (M from the partial velocities of stage 1) against an assembly that uses neither: the
  // kinetic energy T(v) = sum_i 0.5 m_i |v_i|^2 + 0.5 w_i.(J_i w_i), with v_i, w_i from central
  // differences of body_poses along q_dot = Tq v, is quadratic in v, so by polarization
  // M_jj = 2 T(e_j) and M_jk = T(e_j + e_k) - T(e_j) - T(e_k). Step 1e-5 s at unit speeds:
  // truncation ~ (1e-5)^2 (poses have curvature ~1/m) = 1e-10 relative, round-off
  // ~ eps * 1 m / 1e-5 s = 2e-11 relative; bound 1e-8 of |M|_inf.
  test::StateSampler s(104);
  const VehicleParams& p = test::gsxr1000();
  const double ht = 1e-5;
  for (auto f : {Formulation::body, Formulation::inertial}) {
    ModelConfig cfg;
    cfg.formulation = f;
    const Model model(p, cfg);
    Data<double> d;
    for (int i = 0; i < 20; ++i) {
      const Sample x = sample(s);
      compute_kinematics<double>(model, d, x.q, x.v);
      compute_mass_matrix<double>(model, d);
      const auto P0 = body_poses<double>(p, x.q);
      auto T = [&](const Vec7<double>& v) {
        compute_kinematics<double>(model, d, x.q, v);  // only for q_dot = Tq v
        const Vec7<double> qd = d.q_dot;
        const auto Pp = body_poses<double>(p, (x.q + ht * qd).eval()), Pm = body_poses<double>(p, (x.q - ht * qd).eval());
        double E = 0;
        for (int b = 0; b < kNumBodies; ++b) {
          const Eigen::Vector3d vb = (Pp.p_OBcm_O[b] - Pm.p_OBcm_O[b]) / (2 * ht);
          const Eigen::Matrix3d W = (Pp.R_OB[b] - Pm.R_OB[b]) / (2 * ht) * P0.R_OB[b].transpose();
          const Eigen::Vector3d wb(0.5 * (W(2, 1) - W(1, 2)), 0.5 * (W(0, 2) - W(2, 0)), 0.5 * (W(1, 0) - W(0, 1)));
          const Eigen::Matrix3d J = P0.R_OB[b] * body(p, b).I_Bcm_B * P0.R_OB[b].transpose();
          E += 0.5 * body(p, b).mass * vb.squaredNorm() + 0.5 * wb.dot(J * wb);
        }
        return E;
      };
      const Mat7<double> M = d.M;
      Mat7<double> Mfd;
      for (int j = 0; j < 7; ++j) Mfd(j, j) = 2 * T(Vec7<double>::Unit(j));
      for (int j = 0; j < 7; ++j)
        for (int k = j + 1; k < 7; ++k)
          Mfd(j, k) = Mfd(k, j) = T(Vec7<double>::Unit(j) + Vec7<double>::Unit(k)) - 0.5 * (Mfd(j, j) + Mfd(k, k));
      const double scale = M.cwiseAbs().maxCoeff();
      MOTO_CHECK_CLOSE_MAT(M, Mfd, (Tol{0.0, 1e-8 * scale}), "M vs kinetic energy " + std::string(to_string(f)));
    }
  }
}

BOOST_AUTO_TEST_CASE(inverse_dynamics_is_mass_matrix_times_a_plus_residual_forces) {
  // Stage 3 against stages 2 and 3 at a = 0: ID(a) = M a + Q_r exactly in exact arithmetic (both are
  // sums of the same bilinear terms). Round-off ~20 eps of |M a| + |Q_r|: bound 1e-14 of that scale.
  test::StateSampler s(105);
  const VehicleParams& p = test::gsxr1000();
  for (const ModelConfig& cfg : all_configs()) {
    const Model model(p, cfg);
    Data<double> d;
    for (int i = 0; i < 20; ++i) {
      const Sample x = sample(s);
      forward_dynamics<double>(model, d, x.q, x.v, x.F, x.u);
      Vec7<double> a;
      for (int j = 0; j < 7; ++j) a(j) = s.uniform(-10, 10);
      const Vec7<double> lhs = inverse_dynamics<double, double>(model, d, a);
      const Vec7<double> rhs = d.M * a + d.Q_r;
      const double scale = (d.M * a).cwiseAbs().maxCoeff() + d.Q_r.cwiseAbs().maxCoeff();
      MOTO_CHECK_CLOSE_MAT(lhs, rhs, (Tol{0.0, 1e-14 * scale}), "ID(a) = M a + Q_r " + name_of(cfg));
      // and the solve: ID(v_dot) = Q_a (eq. (5)), to cond(M) eps of the force scale.
      const Vec7<double> at_solution = inverse_dynamics<double, double>(model, d, d.v_dot);
      MOTO_CHECK_CLOSE_MAT(at_solution, d.Q_a, (Tol{0.0, 1e-12 * d.Q_a.cwiseAbs().maxCoeff()}), "ID(v_dot) = Q_a");
    }
  }
}

BOOST_AUTO_TEST_CASE(solve_spd_solves_and_refuses_bad_pivots) {
  // A random SPD matrix with condition ~1e2: the solution to ~cond eps against Eigen's LLT.
  test::StateSampler s(106);
  Mat7<double> G;
  for (int i = 0; i < 7; ++i)
    for (int j = 0; j < 7; ++j) G(i, j) = s.uniform(-1, 1);
  const Mat7<double> M = G * G.transpose() + Mat7<double>::Identity();
  Vec7<double> b;
  for (int i = 0; i < 7; ++i) b(i) = s.uniform(-1, 1);
  const Vec7<double> x = solve_spd<double>(M, b);
  const Vec7<double> xe = M.llt().solve(b);
  MOTO_CHECK_CLOSE_MAT(x, xe, (Tol{0.0, 1e-13 * xe.cwiseAbs().maxCoeff()}), "solve_spd vs LLT");

  auto refused_at = [&](const Mat7<double>& A, const std::string& pivot) {
    try {
      solve_spd<double>(A, b);
      BOOST_ERROR("no exception for a bad pivot " + pivot);
    } catch (const std::domain_error& e) {
      const std::string msg = e.what();
      BOOST_CHECK_MESSAGE(msg.find("pivot " + pivot) != std::string::npos, msg);
    }
  };
  Mat7<double> A = Mat7<double>::Identity();
  A(3, 3) = -2.0;  // indefinite: pivot 3 is -2
  refused_at(A, "3 of the 7x7 Cholesky factorization is -2");
  A = Mat7<double>::Identity();
  A(5, 5) = 0.0;  // singular
  refused_at(A, "5 of the 7x7 Cholesky factorization is 0");
  A = Mat7<double>::Identity();
  A(0, 0) = std::numeric_limits<double>::quiet_NaN();
  refused_at(A, "0 of the 7x7 Cholesky factorization is nan");
  A = Mat7<double>::Identity();
  A(2, 2) = std::numeric_limits<double>::infinity();
  refused_at(A, "2 of the 7x7 Cholesky factorization is inf");
  A = Mat7<double>::Ones();  // rank one: pivot 1 is 1 - 1 = 0 exactly
  refused_at(A, "1 of");
}
