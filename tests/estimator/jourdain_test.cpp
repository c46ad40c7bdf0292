// Tests of estimator/src/jourdain.cpp: eq. (5) and its parts, checked against quantities computed
// independently of the model's own Jacobians (finite differences of the Table 0 poses).
#define BOOST_TEST_MODULE jourdain_test
#include <boost/test/unit_test.hpp>

#include <Eigen/Dense>
#include <cmath>

#include "check_close.hpp"
#include "moto/estimator/equilibrium.hpp"
#include "moto/estimator/jourdain.hpp"
#include "moto/estimator/kinematics.hpp"
#include "model_samples.hpp"
#include "random_states.hpp"
#include "vehicles.hpp"

using namespace moto;
using moto::test::Tol;
using moto::test::all_configs;
using moto::test::body;
using moto::test::sample;
using moto::test::Sample;

namespace {

/// Velocities of the bodies along q_dot by central differences of the poses (step hq in time).
struct FdMotion {
  std::array<Eigen::Vector3d, kNumBodies> v, w;  // CoM velocity, angular velocity [O axes]
};
FdMotion fd_motion(const VehicleParams& p, const Vec7<double>& q, const Vec7<double>& qdot, double ht) {
  const auto Pp = body_poses<double>(p, (q + ht * qdot).eval());
  const auto Pm = body_poses<double>(p, (q - ht * qdot).eval());
  FdMotion m;
  for (int b = 0; b < kNumBodies; ++b) {
    m.v[b] = (Pp.p_OBcm_O[b] - Pm.p_OBcm_O[b]) / (2 * ht);
    const Eigen::Matrix3d W = Pp.R_OB[b] * Pm.R_OB[b].transpose();  // = exp(2 ht [w]x) + O(ht^3)
    const Eigen::Matrix3d S = 0.5 * (W - W.transpose());
    m.w[b] = Eigen::Vector3d(S(2, 1), S(0, 2), S(1, 0)) / (2 * ht);
  }
  return m;
}

double potential_energy(const VehicleParams& p, const Vec7<double>& q) {
  const auto P = body_poses<double>(p, q);
  double V = 0;
  for (int b = 0; b < kNumBodies; ++b) V += body(p, b).mass * p.g * P.p_OBcm_O[b](2);
  return V;
}

Vec7<double> q_dot_of(const ModelConfig& cfg, const Vec7<double>& q, const Vec7<double>& v) {
  Vec7<double> qd = v;
  if (cfg.formulation == Formulation::body) {
    const double c = std::cos(q(iq::psi)), s = std::sin(q(iq::psi));
    qd(0) = c * v(0) - s * v(1);
    qd(1) = s * v(0) + c * v(1);
  }
  return qd;
}

}  // namespace

BOOST_AUTO_TEST_CASE(static_loads_spec_4) {
  const StaticLoads L = static_loads(test::gsxr1000());
  // docs/model.md sec. 7 prints m to 0.1 kg, l_m to 0.1 mm and loads to 0.1 N: half a printed unit each.
  MOTO_CHECK_CLOSE(L.m, 303.0, Tol{0.0, 0.05}, "m");
  MOTO_CHECK_CLOSE(L.l_m, 0.0457, Tol{0.0, 5e-5}, "l_m");
  MOTO_CHECK_CLOSE(L.F_fz, 1494.3, Tol{0.0, 0.05}, "F_fz");
  MOTO_CHECK_CLOSE(L.F_rz, 1478.1, Tol{0.0, 0.05}, "F_rz");
  MOTO_CHECK_CLOSE(L.F_fz + L.F_rz, L.m * 9.81, Tol{1e-14, 0.0}, "loads carry the weight");
}

BOOST_AUTO_TEST_CASE(mass_matrix_symmetric_positive_definite) {
  test::StateSampler s(11);
  for (const VehicleParams* p : {&test::gsxr1000(), &test::gsxr1000_paper()}) {
    for (int i = 0; i < 50; ++i) {
      const Sample x = sample(s);
      for (auto f : {Formulation::body, Formulation::inertial}) {
        ModelConfig cfg;
        cfg.formulation = f;
        const auto e = evaluate_model<double>(*p, cfg, x.q, x.v, x.F, x.u);
        // (5a) is a sum of Gram matrices, symmetric to round-off of its ~1e2 kg entries.
        MOTO_CHECK_CLOSE((e.M - e.M.transpose()).cwiseAbs().maxCoeff(), 0.0, Tol{0.0, 1e-12}, "M - M^T");
        const Eigen::SelfAdjointEigenSolver<Mat7<double>> es(e.M);
        BOOST_CHECK_GT(es.eigenvalues().minCoeff(), 0.0);
      }
    }
  }
}

BOOST_AUTO_TEST_CASE(kinetic_energy_matches_finite_differences_of_poses) {
  // 0.5 v^T M v against sum 0.5 m |v|^2 + 0.5 w.(J w) with v, w from central differences of the
  // poses along q_dot. Step 1e-6 s: truncation ~ (1e-6 * |q_dot|~70 / 1 m)^2 ~ 5e-9 relative,
  // round-off ~ eps * 50 m / 1e-6 s / 70 m/s ~ 1e-10 relative. Bound 1e-7 relative.
  test::StateSampler s(12);
  for (int i = 0; i < 50; ++i) {
    const Sample x = sample(s);
    for (auto f : {Formulation::body, Formulation::inertial}) {
      ModelConfig cfg;
      cfg.formulation = f;
      const VehicleParams& p = test::gsxr1000();
      const auto e = evaluate_model<double>(p, cfg, x.q, x.v, x.F, x.u);
      const FdMotion m = fd_motion(p, x.q, q_dot_of(cfg, x.q, x.v), 1e-6);
      const auto P = body_poses<double>(p, x.q);
      double T = 0;
      for (int b = 0; b < kNumBodies; ++b) {
        const Eigen::Matrix3d J = P.R_OB[b] * body(p, b).I_Bcm_B * P.R_OB[b].transpose();
        T += 0.5 * body(p, b).mass * m.v[b].squaredNorm() + 0.5 * m.w[b].dot(J * m.w[b]);
      }
      MOTO_CHECK_CLOSE(e.kinetic_energy, T, Tol{1e-7, 0.0}, "kinetic energy");
    }
  }
}

BOOST_AUTO_TEST_CASE(power_balance_all_profiles) {
  // d/dt(T + V) along the motion (central difference on the tangent line z +- h z_dot, which is
  // second-order accurate for the derivative) equals the power of all non-gravity applied forces,
  // computed from finite-difference body velocities (not from the model's partial velocities).
  // Step 1e-6 s; terms are ~1e3..1e5 W; truncation ~(h * 1e3 1/s)^2 ~ 1e-6 relative at worst for the
  // fastest rates, round-off ~ eps * E / h ~ 1e-16 * 1e6 J / 1e-6 s = 1e-4 W. Bound: 1e-6 of the sum of
  // |power terms| + 1e-3 W.
  // Run on the data set and with rolling resistance on (docs/model.md sec. 8.6): a moment M k_w on the
  // wheel with its reaction on the ground, power M k_w.w_wheel (the wheel's absolute angular velocity),
  // which is -f_r F_z R |Omega| (1 + O(w_carrier / Omega)) < 0: it dissipates. And with toroidal
  // tyres (docs/model.md sec. 8.1): the forces act at the crown contact P, v_P its material velocity.
  test::StateSampler s(13);
  const double ht = 1e-6;
  for (const VehicleParams* pp : {&test::gsxr1000(), &test::gsxr1000_rolling(), &test::gsxr1000_round()})
  for (const ModelConfig& cfg : all_configs()) {
    const VehicleParams& p = *pp;
    for (int i = 0; i < 25; ++i) {
      const Sample x = sample(s);
      const auto e = evaluate_model<double>(p, cfg, x.q, x.v, x.F, x.u);
      const Vec7<double> qd = q_dot_of(cfg, x.q, x.v);
      auto energy = [&](double sign) {
        const Vec7<double> q = x.q + sign * ht * qd;
        const Vec7<double> v = x.v + sign * ht * e.v_dot;
        const auto ee = evaluate_model<double>(p, cfg, q, v, x.F, x.u);
        return ee.kinetic_energy + potential_energy(p, q);
      };
      const double dE = (energy(+1) - energy(-1)) / (2 * ht);

      const FdMotion m = fd_motion(p, x.q, qd, ht);
      const auto P = body_poses<double>(p, x.q);
      double power = 0, scale = 0;
      auto add = [&](double w) { power += w; scale += std::abs(w); };
      const double c = std::cos(x.q(iq::psi)), sn = std::sin(x.q(iq::psi));
      const Eigen::Vector3d x_V(c, sn, 0), y_V(-sn, c, 0), z(0, 0, 1);
      for (int w = 0; w < 2; ++w) {
        const int wb = w == kFront ? kFrontWheel : kRearWheel;
        const auto& ts = e.tyre[w];
        const double Fx = x.F(w == kFront ? 0 : 1), Fy = x.F(w == kFront ? 2 : 3);
        Eigen::Vector3d F = cfg.profile == ForceProfile::corrected ? Eigen::Vector3d(ts.t_O * Fx + ts.n_O * Fy + z * ts.Fz)
                                                                          : Eigen::Vector3d(x_V * Fx + y_V * Fy + z * ts.Fz);
        const Eigen::Vector3d v_P = m.v[wb] + m.w[wb].cross(ts.p_OP_O - P.p_OBcm_O[wb]);
        add(F.dot(v_P));
        // Rolling resistance recomputed from its law, not read from the model: -f_r Fz R tanh(Omega R / v_s)
        // about the axle k_w (the wheel body's y axis), Omega the spin speed of the state.
        const WheelParams& wp = w == kFront ? p.front_wheel : p.rear_wheel;
        const double Omega = x.v(w == kFront ? iq::thf : iq::thr), R = wp.radius;
        const double M_roll = -wp.rolling_resistance * ts.Fz * R * std::tanh(Omega * R / wp.rolling_sign_speed);
        add(M_roll * P.R_OB[wb].col(1).dot(m.w[wb]));
      }
      const double v_fwd = qd(iq::x) * c + qd(iq::y) * sn;  // forward speed of V (docs/model.md sec. 6)
      add(-0.5 * p.rho_air * p.C_d * p.A_v * v_fwd * std::abs(v_fwd) * x_V.dot(m.v[kRearBody]));
      const double tau_s = x.u(iu::tau) - p.K_delta * x.v(iq::delta);
      if (cfg.profile == ForceProfile::corrected) {
        const Eigen::Vector3d ks = P.R_OB[kFrontAssembly].col(2);
        add(tau_s * ks.dot(m.w[kFrontAssembly] - m.w[kRearBody]));
        const Eigen::Vector3d kr = P.R_OB[kRearWheel].col(1), kf = P.R_OB[kFrontWheel].col(1);
        const double Wr = kr.dot(m.w[kRearWheel] - m.w[kRearBody]), Wf = kf.dot(m.w[kFrontWheel] - m.w[kFrontAssembly]);
        add(x.u(iu::tau_D) * Wr);
        add(-x.u(iu::tau_Br) * std::tanh(x.v(iq::thr) / cfg.brake_sign_speed) * Wr);
        add(-x.u(iu::tau_Bf) * std::tanh(x.v(iq::thf) / cfg.brake_sign_speed) * Wf);
      } else {
        add(tau_s * z.dot(m.w[kFrontAssembly]));
        add((x.u(iu::tau_D) + x.u(iu::tau_Br)) * y_V.dot(m.w[kRearWheel]));
        add(x.u(iu::tau_Bf) * y_V.dot(m.w[kFrontWheel]));
      }
      MOTO_CHECK_CLOSE(dE, power, Tol{0.0, 1e-6 * scale + 1e-3},
                       std::string("power balance ") + to_string(cfg.formulation) + "/" + to_string(cfg.profile) + "/" +
                           to_string(cfg.contact));
    }
  }
}

BOOST_AUTO_TEST_CASE(residual_forces_equal_lagrange_velocity_terms) {
  // The power balance cannot see workless terms (gyroscopic w x J w). Lagrange's equations can: with
  // v = q_dot (inertial formulation), (5c) must equal M_dot q_dot - d/dq (0.5 q_dot^T M(q) q_dot),
  // here by central differences of the model's M(q) (itself checked against pose differences above).
  // Step 1e-6 (s or rad): truncation ~1e-12 relative, round-off ~ eps * |M| |q_dot|^2 / 1e-6 ~ 1e-4 N
  // for |q_dot| ~ 70 m/s and M ~ 300 kg. Bound 1e-7 of |Q_r|_inf + 1e-3 N.
  test::StateSampler s(18);
  const VehicleParams& p = test::gsxr1000();
  ModelConfig cfg;
  cfg.formulation = Formulation::inertial;
  const double hq = 1e-6;
  for (int i = 0; i < 30; ++i) {
    const Sample x = sample(s);
    const Vec7<double>& qd = x.v;
    auto M_at = [&](const Vec7<double>& q) { return evaluate_model<double>(p, cfg, q, x.v, x.F, x.u).M; };
    const Vec7<double> Q_r = evaluate_model<double>(p, cfg, x.q, x.v, x.F, x.u).Q_r;
    Vec7<double> lagr = (M_at(x.q + hq * qd) - M_at(x.q - hq * qd)) / (2 * hq) * qd;
    for (int j = 0; j < 7; ++j) {
      Vec7<double> e = Vec7<double>::Zero();
      e(j) = hq;
      lagr(j) -= 0.5 * qd.dot((M_at(x.q + e) - M_at(x.q - e)) * qd) / (2 * hq);
    }
    const double scale = Q_r.cwiseAbs().maxCoeff();
    for (int j = 0; j < 7; ++j) MOTO_CHECK_CLOSE(Q_r(j), lagr(j), Tol{0.0, 1e-7 * scale + 1e-3}, "Q_r(" + std::to_string(j) + ")");
  }
}

BOOST_AUTO_TEST_CASE(formulations_give_the_same_accelerations) {
  // Inertial speeds are the time derivatives of x, y; body speeds are their V-axis components:
  // x_ddot = c v_x_dot - s v_y_dot - psi_dot (s v_x + c v_y), and likewise y. Same physics, so the
  // inertial model's accelerations must equal the body model's mapped ones (round-off of M^-1, cond ~1e3).
  test::StateSampler s(14);
  const VehicleParams& p = test::gsxr1000();
  for (int i = 0; i < 50; ++i) {
    const Sample x = sample(s);
    ModelConfig body_cfg, inertial_cfg;
    inertial_cfg.formulation = Formulation::inertial;
    const auto eb = evaluate_model<double>(p, body_cfg, x.q, x.v, x.F, x.u);
    const double c = std::cos(x.q(iq::psi)), sn = std::sin(x.q(iq::psi)), r = x.v(iq::psi);
    Vec7<double> vi = x.v;
    vi(0) = c * x.v(0) - sn * x.v(1);
    vi(1) = sn * x.v(0) + c * x.v(1);
    const auto ei = evaluate_model<double>(p, inertial_cfg, x.q, vi, x.F, x.u);
    Vec7<double> mapped = eb.v_dot;
    mapped(0) = c * eb.v_dot(0) - sn * eb.v_dot(1) - r * (sn * x.v(0) + c * x.v(1));
    mapped(1) = sn * eb.v_dot(0) + c * eb.v_dot(1) + r * (c * x.v(0) - sn * x.v(1));
    const double scale = eb.v_dot.cwiseAbs().maxCoeff();
    for (int k = 0; k < 7; ++k) MOTO_CHECK_CLOSE(ei.v_dot(k), mapped(k), Tol{0.0, 1e-11 * scale}, "v_dot(" + std::to_string(k) + ")");
    MOTO_CHECK_CLOSE(ei.kinetic_energy, eb.kinetic_energy, Tol{1e-13, 0.0}, "same kinetic energy");
    MOTO_CHECK_CLOSE_MAT(ei.F_dot, eb.F_dot, (Tol{1e-11, 1e-9}), "same tyre-force rates");
  }
}

BOOST_AUTO_TEST_CASE(mirror_symmetry) {
  // Mirroring in the x-z plane negates psi, phi, delta, v_y, the lateral rates, lateral forces and tau.
  // The MF-MC combined-slip weight cos(rcy1 atan(rby1 cos(atan(rby2 (beta - rby3))) kappa)) is
  // not even in beta when rby3 != 0 (a real tyre asymmetry, docs/model.md), so the exact mirror
  // test uses a copy of the data with rby3 = 0; the next case shows rby3 is the only asymmetry.
  // Also with rolling resistance on (docs/model.md sec. 8.6): it is even in the lateral motion; and
  // with toroidal tyres (docs/model.md sec. 3): the roll line and the crowns lie in the x-z plane.
  for (const VehicleParams* pp : {&test::gsxr1000(), &test::gsxr1000_rolling(), &test::gsxr1000_round()}) {
  VehicleParams sym = *pp;
  sym.front_wheel.mfmc.rby3 = 0.0;
  sym.rear_wheel.mfmc.rby3 = 0.0;
  Eigen::Matrix<double, 14, 1> m;
  m << -1, -1, -1, 1, -1, -1, -1, -1, 1, 1, 1, 1, -1, -1;
  const State Mx = m;
  Input Mu(-1, 1, 1, 1);
  test::StateSampler s(15);
  for (const ModelConfig& base : all_configs()) {
    if (base.formulation == Formulation::inertial) continue;  // heading-dependent; mirrored psi covers it in body
    for (int i = 0; i < 25; ++i) {
      const State X = s.state();
      const Input u = s.input();
      const State h1 = h<double>(sym, base, X, u);
      const State h2 = h<double>(sym, base, Mx.cwiseProduct(X), Mu.cwiseProduct(u));
      const double scale = h1.cwiseAbs().maxCoeff();
      for (int k = 0; k < ix::n; ++k)
        MOTO_CHECK_CLOSE(h2(k), Mx(k) * h1(k), Tol{0.0, 1e-12 * scale}, std::string("mirrored ") + kStateNames[k]);
    }
  }
  }
}

BOOST_AUTO_TEST_CASE(combined_slip_shift_is_the_only_asymmetry) {
  // With the published rby3 the mirrored lateral-force rates differ, but only there.
  test::StateSampler s(17);
  Eigen::Matrix<double, 14, 1> m;
  m << -1, -1, -1, 1, -1, -1, -1, -1, 1, 1, 1, 1, -1, -1;
  const State Mx = m;
  const Input Mu(-1, 1, 1, 1);
  ModelConfig no_combined;
  no_combined.combined_slip = false;
  double worst_lateral = 0.0;
  for (int i = 0; i < 25; ++i) {
    const State X = s.state();
    const Input u = s.input();
    const State a = h<double>(test::gsxr1000(), no_combined, X, u);
    const State b = h<double>(test::gsxr1000(), no_combined, Mx.cwiseProduct(X), Mu.cwiseProduct(u));
    MOTO_CHECK_CLOSE((b - Mx.cwiseProduct(a)).cwiseAbs().maxCoeff(), 0.0, Tol{0.0, 1e-12 * a.cwiseAbs().maxCoeff()},
                     "mirror without combined slip");
    const State c = h<double>(test::gsxr1000(), ModelConfig{}, X, u);
    const State d = h<double>(test::gsxr1000(), ModelConfig{}, Mx.cwiseProduct(X), Mu.cwiseProduct(u));
    const State diff = d - Mx.cwiseProduct(c);
    MOTO_CHECK_CLOSE(diff.head<12>().cwiseAbs().maxCoeff(), 0.0, Tol{0.0, 1e-12 * c.cwiseAbs().maxCoeff()},
                     "mirror of all but the lateral-force rates with combined slip");
    worst_lateral = std::max(worst_lateral, diff.tail<2>().cwiseAbs().maxCoeff());
  }
  BOOST_CHECK_GT(worst_lateral, 1.0);  // the asymmetry is real and visible [N/s]
}

BOOST_AUTO_TEST_CASE(slip_signs_spec_5_3) {
  const VehicleParams& p = test::gsxr1000();
  const ModelConfig cfg;
  const Equilibrium eq = straight_running_equilibrium(p, cfg, 80 / 3.6);
  auto tyres = [&](const State& X) {
    return evaluate_model<double>(p, cfg, coordinates_of<double>(X, 0.0, 0.0), X.segment<7>(ix::v0),
                                  X.segment<4>(ix::F_fx), eq.u).tyre;
  };
  State X = eq.X;
  X(ix::v_y) = 1.0;  // sliding to the left: slip forces must point right (oppose V_cy)
  for (const auto& t : tyres(X)) {
    BOOST_CHECK_GT(t.V_c_O.dot(t.n_O), 0.0);
    BOOST_CHECK_LT(t.Fy_ss, 0.0);
  }
  X = eq.X;
  X(ix::phi) = 0.3;  // leaning right: camber thrust points right (to the side the wheel leans to)
  for (const auto& t : tyres(X)) {
    BOOST_CHECK_LT(t.gamma, 0.0);
    BOOST_CHECK_LT(t.Fy_ss, 0.0);
  }
  MOTO_CHECK_CLOSE(tyres(X)[kRear].gamma, -0.3, Tol{0.0, 1e-15}, "gamma_r = -phi");
  X = eq.X;
  X(ix::thr_dot) *= 1.05;  // rear wheel spinning faster than rolling: positive kappa, forward force
  BOOST_CHECK_GT(tyres(X)[kRear].kappa, 0.0);
  BOOST_CHECK_GT(tyres(X)[kRear].Fx_ss, 0.0);
  // Rolling without slip at the equilibrium front wheel: zero longitudinal slip.
  MOTO_CHECK_CLOSE(tyres(eq.X)[kFront].kappa, 0.0, Tol{0.0, 1e-12}, "free-rolling front kappa");
}

BOOST_AUTO_TEST_CASE(ad_jacobians_match_central_differences) {
  // A = dh/dX, B = dh/du by AD against central FD with steps 1e-6 of each variable's scale s_j.
  // Compared as A_ij s_j (change of h_i over a typical variation of X_j): truncation ~1e-12 of that,
  // round-off ~ eps |h_i| / 1e-6 = 2e-10 |h_i|. Bound 1e-7 (row scale + |h_i|). Thin discs and
  // toroidal tyres (docs/model.md sec. 3, 8.1: the roll line and the crown contact enter every row).
  test::StateSampler s(16);
  Eigen::Matrix<double, 18, 1> scale;
  scale << 1, 1, 1, 30, 1, 1, 1, 1, 100, 100, 1000, 1000, 1000, 1000, 30, 300, 300, 300;
  for (const VehicleParams* pp : {&test::gsxr1000(), &test::gsxr1000_round()})
  for (const ModelConfig& cfg : all_configs()) {
    const VehicleParams& p = *pp;
    for (int i = 0; i < 5; ++i) {
      const State X = s.state();
      const Input u = s.input();
      const Linearization L = linearize(p, cfg, X, u);
      Eigen::Matrix<double, 14, 18> J, Jfd;
      J << L.A, L.B;
      for (int j = 0; j < 18; ++j) {
        const double hj = 1e-6 * scale(j);
        State Xp = X, Xm = X;
        Input up = u, um = u;
        if (j < 14) { Xp(j) += hj; Xm(j) -= hj; } else { up(j - 14) += hj; um(j - 14) -= hj; }
        Jfd.col(j) = (h<double>(p, cfg, Xp, up) - h<double>(p, cfg, Xm, um)) / (2 * hj);
      }
      const State h0 = h<double>(p, cfg, X, u);
      // Same arithmetic up to operation order (the dual division multiplies by 1/b): ~100 ulp.
      MOTO_CHECK_CLOSE_MAT(L.h0, h0, (Tol{1e-12, 1e-10}), "AD value part equals h");
      for (int r = 0; r < 14; ++r) {
        const double row = (J.row(r).transpose().cwiseProduct(scale)).cwiseAbs().maxCoeff() + std::abs(h0(r));
        for (int j = 0; j < 18; ++j)
          MOTO_CHECK_CLOSE(J(r, j) * scale(j), Jfd(r, j) * scale(j), Tol{0.0, 1e-7 * row},
                           "dh_" + std::to_string(r) + "/dz_" + std::to_string(j));
      }
    }
  }
}
