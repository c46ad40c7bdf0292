// Tests of the toroidal tyre of the Jourdain model (WheelParams::crown_radius; docs/model.md sec. 3,
// 8.1): the rear body's roll about the rear crown-centre line (kinematics.hpp body_poses), the crown
// contact point and the slip lever R_P (src/dynamics/compute_tyre_forces.cpp). r_c = 0 reproducing
// the thin disc is every other model test, unchanged; the power balance, mirror symmetry and the
// Jacobians with r_c > 0 are in jourdain_test, model_data_test and jacobian_test (gsxr1000_round).
#define BOOST_TEST_MODULE crown_tyre_test
#include <boost/test/unit_test.hpp>

#include <Eigen/Dense>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "check_close.hpp"
#include "lean_root.hpp"
#include "moto/estimator/dynamics/algorithms.hpp"
#include "moto/estimator/dynamics/model.hpp"
#include "moto/estimator/dynamics/model_data.hpp"
#include "moto/estimator/jourdain.hpp"
#include "moto/estimator/kinematics.hpp"
#include "moto/estimator/units.hpp"
#include "moto/io/vehicle_loader.hpp"
#include "vehicles.hpp"

using namespace moto;
using moto::test::Tol;

namespace {

Vec7<double> q_of(double phi, double delta, double psi = 0.0) {
  Vec7<double> q = Vec7<double>::Zero();
  q(iq::x) = 3.0;
  q(iq::y) = -2.0;
  q(iq::psi) = psi;
  q(iq::phi) = phi;
  q(iq::delta) = delta;
  return q;
}

ModelEval<double> eval(const VehicleParams& p, const Vec7<double>& q, const Vec7<double>& v,
                       const TyreForces4<double>& F = TyreForces4<double>::Zero()) {
  return evaluate_model<double>(p, ModelConfig{}, q, v, F, Input::Zero().eval());
}

/// Both wheels with the same crown radius r_c [m]: the machine is one rigid body rolling about the
/// line at height r_c, both contacts on the ground below it (docs/model.md sec. 3).
VehicleParams equal_crowns(double r_c) {
  VehicleParams p = test::gsxr1000();
  p.front_wheel.crown_radius = p.rear_wheel.crown_radius = r_c;
  return p;
}

}  // namespace

BOOST_AUTO_TEST_CASE(rear_body_rolls_about_the_rear_crown_line) {
  // docs/model.md sec. 3: a rear-body point r (V axes at upright) is at
  // p_OV + R_OV ([0, 0, r_c] + R1(phi) (r - [0, 0, r_c])), written here with dense products.
  // Sums of a few products of numbers <= 3 m: 1e-14 m.
  const VehicleParams& p = test::gsxr1000_round();
  const double r_c = p.rear_wheel.crown_radius;
  const Eigen::Vector3d K_V(0, 0, r_c), G_V(0, 0, p.h), C_V(-p.l_r, 0, p.rear_wheel.radius);
  for (double phi : {-1.1, -0.4, 0.0, 0.3, 0.9}) {
    const Vec7<double> q = q_of(phi, 0.2, 0.7);
    const BodyPoses<double> P = body_poses<double>(p, q);
    const Eigen::Vector3d p_OV(q(iq::x), q(iq::y), 0.0);
    const Eigen::Matrix3d R_OV = Rz(q(iq::psi)), R_1 = R1(phi);
    MOTO_CHECK_CLOSE_MAT(P.p_OBcm_O[kRearBody], (p_OV + R_OV * (K_V + R_1 * (G_V - K_V))).eval(), (Tol{0.0, 1e-14}), "G_r");
    MOTO_CHECK_CLOSE_MAT(P.p_OBcm_O[kRearWheel], (p_OV + R_OV * (K_V + R_1 * (C_V - K_V))).eval(), (Tol{0.0, 1e-14}), "C_r");
  }
}

BOOST_AUTO_TEST_CASE(rear_contact_stays_on_the_ground_at_any_roll) {
  // P_r = C_r - (R - r_c) d - r_c z with d = R_Or z: p_OV + R_OV (-l_r, 0, 0), height 0 exactly in
  // exact arithmetic at any roll, steer and heading (docs/model.md sec. 3). Round-off of sums of
  // products of numbers <= 0.6 m: 1e-15 m. The front contact, with the same delta = 0, floats by
  // (r_c,r - r_c,f)(1 - cos phi) on top of the thin-disc model's own upright offset e_0 (Table 0
  // places the front centre within 1e-3 m of R_f), which leans with the machine: e_0 cos(phi)
  // (docs/model.md sec. 13, "Known limitations"). Same round-off bound.
  const VehicleParams& p = test::gsxr1000_round();
  const double e_0 = eval(test::gsxr1000(), q_of(0, 0), Vec7<double>::Zero()).tyre[kFront].p_OP_O(2);
  const double dr = p.rear_wheel.crown_radius - p.front_wheel.crown_radius;
  for (double phi : {-1.2, -0.7, -0.2, 0.0, 0.35, 0.7, 1.2}) {
    for (double delta : {-0.4, 0.0, 0.25}) {
      const ModelEval<double> e = eval(p, q_of(phi, delta, -0.6), Vec7<double>::Zero());
      MOTO_CHECK_CLOSE(e.tyre[kRear].p_OP_O(2), 0.0, Tol{0.0, 1e-15}, "rear contact height at phi " + std::to_string(phi));
    }
    const ModelEval<double> e = eval(p, q_of(phi, 0.0, -0.6), Vec7<double>::Zero());
    MOTO_CHECK_CLOSE(e.tyre[kFront].p_OP_O(2), dr * (1.0 - std::cos(phi)) + e_0 * std::cos(phi), Tol{0.0, 1e-15},
                     "front contact height at phi " + std::to_string(phi));
  }
  // The documented float (docs/model.md sec. 14, "Toroidal tyres of unequal crowns"): 7.0 mm at
  // 40 deg above the upright offset's e_0 cos(phi), read from the model's contact point. The
  // figure is quoted to 0.1 mm: bound half of that, 5e-5 m (the model's value is 7.02 mm).
  const double phi_40 = 40.0 * units::kDeg;
  const double float_40 = eval(p, q_of(phi_40, 0.0, -0.6), Vec7<double>::Zero()).tyre[kFront].p_OP_O(2) - e_0 * std::cos(phi_40);
  BOOST_TEST_MESSAGE("front contact float at 40 deg (r_c 0.06 / 0.09 m): " << float_40 * 1e3 << " mm");
  MOTO_CHECK_CLOSE(float_40, 7.0e-3, Tol{0.0, 5e-5}, "documented figure");
}

BOOST_AUTO_TEST_CASE(explicit_zero_crown_is_the_thin_disc_bit_for_bit) {
  // docs/model.md sec. 3: crown_radius = 0 is the paper's thin disc. A vehicle file that states
  // crown_radius = 0.0 on both wheels and the same file without the key give the same h(X, u),
  // bit for bit (exact ==, no tolerance: the same operations), at a leaning, steering state.
  std::ifstream in(test::source_path("data/vehicles/gsxr1000.toml"));
  std::stringstream text;
  text << in.rdbuf();
  std::string with_key = text.str();
  for (const char* r : {"\nradius = 0.282", "\nradius = 0.297"}) {
    const std::size_t at = with_key.find(r);
    BOOST_REQUIRE(at != std::string::npos);
    with_key.insert(at + 1, "crown_radius = 0.0\n");
  }
  const VehicleParams zero = io::load_vehicle_from_string(with_key, "gsxr1000_zero_crown.toml");
  BOOST_REQUIRE(zero.front_wheel.crown_radius == 0.0 && zero.rear_wheel.crown_radius == 0.0);
  State X;
  X << 0.3, 0.6, 0.05, 22.0, 0.4, -0.35, 0.1, 0.2, 80.0, 76.0, -40.0, 150.0, 900.0, 1300.0;
  Input u;
  u << 3.0, 20.0, 0.0, 0.0;
  const State h_zero = h<double>(zero, ModelConfig{}, X, u), h_none = h<double>(test::gsxr1000(), ModelConfig{}, X, u);
  for (int i = 0; i < ix::n; ++i) BOOST_TEST(h_zero(i) == h_none(i), "state " << i);
}

BOOST_AUTO_TEST_CASE(free_rolling_wheel_at_lean_turns_at_V_over_R_P) {
  // Upright-free translation at V along x_V at lean phi, no rotation: every carrier-fixed point moves
  // at V x_V, so V_cx = V, and kappa = (Omega R_P - V) / V vanishes at Omega = V / R_P with
  // R_P = (R - r_c) + r_c cos(gamma), gamma = phi at delta = 0 (docs/model.md sec. 8.1). Round-off:
  // a few ulp of 1: 1e-14. The thin-disc model at the same spin reads kappa = R / R_P - 1 (the drive
  // slip it sees on a round tyre; docs/danger_history.md "Lean in a steady turn").
  const VehicleParams& p = test::gsxr1000_round();
  const double V = 20.0;
  for (double phi : {0.0, 0.3, 41.2 * units::kDeg, 0.9}) {
    Vec7<double> v = Vec7<double>::Zero();
    v(iq::x) = V;
    double R_P[2];
    for (int w = 0; w < 2; ++w) {
      const WheelParams& wp = w == kFront ? p.front_wheel : p.rear_wheel;
      R_P[w] = (wp.radius - wp.crown_radius) + wp.crown_radius * std::cos(phi);
      v(w == kFront ? iq::thf : iq::thr) = V / R_P[w];
    }
    const ModelEval<double> e = eval(p, q_of(phi, 0.0), v);
    const ModelEval<double> thin = eval(test::gsxr1000(), q_of(phi, 0.0), v);
    for (int w = 0; w < 2; ++w) {
      const std::string which = std::string(w == kFront ? "front" : "rear") + " at phi " + std::to_string(phi);
      MOTO_CHECK_CLOSE(e.tyre[w].R_P, R_P[w], Tol{0.0, 1e-15}, "lever " + which);
      MOTO_CHECK_CLOSE(e.tyre[w].kappa, 0.0, Tol{0.0, 1e-14}, "kappa " + which);
      const double R = (w == kFront ? p.front_wheel : p.rear_wheel).radius;
      MOTO_CHECK_CLOSE(thin.tyre[w].kappa, R / R_P[w] - 1.0, Tol{0.0, 1e-14}, "thin-disc kappa " + which);
      BOOST_TEST_MESSAGE(which << ": R_P " << R_P[w] << " m, thin-disc drive slip " << 100 * thin.tyre[w].kappa << " %");
    }
  }
}

BOOST_AUTO_TEST_CASE(ground_does_no_work_at_the_rear_crown_contact_but_through_slip) {
  // The material velocity of the rear contact point, v_C + w_wheel x r_CP from the model's own
  // kinematics, has no vertical part (P stays on the ground, the torus is tangent to it there), and
  // along t and n it is the slip velocity: t: V_cx - Omega R_P = -kappa V_ref, n: V_cy = -beta V_ref
  // (when |V_cx| > v_min). So F . v_P = F_x (-kappa V_ref) + F_y (-beta V_ref): slip power only.
  // Terms are sums of products of speeds <= 1e2 m/s and lengths <= 1 m: bound 1e-12 m/s.
  const VehicleParams& p = test::gsxr1000_round();
  const Model m(p, ModelConfig{});
  for (int i = 0; i < 20; ++i) {
    const double s = 0.1 * i;
    const Vec7<double> q = q_of(-0.9 + s, 0.3 * std::sin(3 * s), 0.4 * s);
    Vec7<double> v;
    v << 25.0 + s, 0.3 - s, 0.2 * std::cos(s), 0.5 - 0.3 * s, 0.2, 85.0 + 2 * s, 80.0 - s;
    Data<double> d;
    forward_dynamics<double>(m, d, q, v, TyreForces4<double>::Zero().eval(), Input::Zero().eval());
    const TyreState<double>& ts = d.tyre[kRear];
    const BodyKinematics<double>& wb = d.body[kRearWheel];
    const Eigen::Vector3d v_P = wb.v_OBcm_O + wb.w_OB_O.cross(ts.p_CP_O);
    MOTO_CHECK_CLOSE(v_P(2), 0.0, Tol{0.0, 1e-12}, "vertical material velocity " + std::to_string(i));
    MOTO_CHECK_CLOSE(v_P.dot(ts.t_O), -ts.kappa * ts.V_ref, Tol{0.0, 1e-12}, "along t " + std::to_string(i));
    MOTO_CHECK_CLOSE(v_P.dot(ts.n_O), -ts.beta * ts.V_ref, Tol{0.0, 1e-12}, "along n " + std::to_string(i));
  }
}

namespace {
/// Lean [rad] of the model's steady turn at speed V [m/s] and lateral acceleration a_y = V |psi_dot|
/// [m/s^2], no wheel spin (no gyroscopic moment), delta = 0, the lateral forces carrying m a_y
/// split as the static loads: the root of the roll row of (Q_a - Q_r) at v_dot = 0 (a steady turn in
/// the body formulation), by bisection on (0, 1.4) rad to 1e-13 rad.
double model_steady_lean(const VehicleParams& p, double V, double a_y) {
  const StaticLoads s = static_loads(p);
  Vec7<double> v = Vec7<double>::Zero();
  v(iq::x) = V;
  v(iq::psi) = -a_y / V;  // a right turn: the machine leans right (phi > 0)
  const TyreForces4<double> F(0.0, 0.0, -a_y * s.F_fz / p.g, -a_y * s.F_rz / p.g);
  auto roll = [&](double phi) {
    const ModelEval<double> e = eval(p, q_of(phi, 0.0), v, F);
    return e.Q_a(iq::phi) - e.Q_r(iq::phi);
  };
  return test::lean_root(roll);
}
}  // namespace

namespace {
/// Lean [rad] of the rigid machine's steady turn at lateral acceleration a_y [m/s^2] by the balance
/// of roll moments about the rear contact's line on the ground (the machine rolls about the rear
/// crown line at height r_c,r; every term below is a moment increasing the lean):
///   m g (h_m - r_c,r) sin(phi)                          gravity at the CoM
///   + F_fz dr sin(phi) + F_fy dr (1 - cos(phi))         front load and lateral force at the front contact,
///                                                        dr (sin, 1 - cos) outward and up (dr = r_c,r - r_c,f)
///   = m a_y (r_c,r + (h_m - r_c,r) cos(phi))            the d'Alembert force at the CoM,
/// F_fy = F_fz a_y / g (the split of model_steady_lean). Equal crowns: the closed form below.
/// Bisection on (0, 1.4) rad to 1e-13 rad.
double relation_lean(const VehicleParams& p, double a_y) {
  const StaticLoads s = static_loads(p);
  const double r_c = p.rear_wheel.crown_radius, dr = r_c - p.front_wheel.crown_radius, g = p.g;
  auto f = [&](double phi) {
    return s.m * g * (s.h_m - r_c) * std::sin(phi) + s.F_fz * dr * (std::sin(phi) + a_y / g * (1.0 - std::cos(phi))) -
           s.m * a_y * (r_c + (s.h_m - r_c) * std::cos(phi));
  };
  double lo = 0.0, hi = 1.4;
  BOOST_REQUIRE(f(lo) < 0.0 && f(hi) > 0.0);
  while (hi - lo > 1e-13) {
    const double mid = 0.5 * (lo + hi);
    (f(mid) < 0.0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}
}  // namespace

BOOST_AUTO_TEST_CASE(round_tyres_need_more_lean_in_a_steady_turn) {
  // Rigid machine of mass m, CoM at height h_m upright, rolling about the crown line at height r_c
  // with both contacts on the ground below it (equal crowns). Moments about the contact line of
  // gravity and the d'Alembert force -m a_y at the CoM (lateral offset (h_m - r_c) sin phi, height
  // r_c + (h_m - r_c) cos phi):
  //   g (h_m - r_c) sin(phi) = a_y (r_c + (h_m - r_c) cos(phi)),
  //   phi = atan(a_y / g) + asin(a_y r_c / ((h_m - r_c) sqrt(g^2 + a_y^2)))   (r_c = 0: tan phi = a_y / g).
  // Unequal crowns (0.06 front / 0.09 rear, the realistic plant's): the front contact sits dr sin(phi)
  // outward and dr (1 - cos phi) up, and its load and lateral force add the moments of relation_lean
  // (docs/model.md sec. 14, "Toroidal tyres of unequal crowns"); the case checks the model against that
  // relation with the same bound, and that the shift is resolved: the relation's lean differs from
  // the equal-crown 0.09 m one by more than the two bounds together.
  // Neglected by it and present in the model, as fractions eps of the gravity moment: the CoM's
  // smaller turn radius, (h_m - r_c) sin(phi) / rho (rho = V^2 / a_y), at most h_m / rho; the bodies'
  // own rotation at psi_dot, |w x J w| <= psi_dot^2 sum_i tr(J_i) against m g (h_m - r_c) sin(phi);
  // the front contact's upright offset e_0 (Table 0, ~1e-3 m): a lateral offset e_0 sin(phi) under
  // F_fz and a height e_0 cos(phi) under F_fy = F_fz a_y / g, at most 2 F_fz |e_0| / (m g (h_m - r_c) sin(phi)). A moment error eps times the gravity moment moves the root by
  // at most eps sin(phi) / cos(phi - atan(a_y / g)) (the derivative of the balance). High speed
  // (60 m/s) keeps psi_dot small.
  const double V = 60.0, g = test::gsxr1000().g;
  const double e_0 = std::abs(eval(test::gsxr1000(), q_of(0, 0), Vec7<double>::Zero()).tyre[kFront].p_OP_O(2));
  for (double a_g : {0.3, 0.7}) {
    const double a_y = a_g * g, rho = V * V / a_y, psi_dot = a_y / V;
    double lean[3], relation[3], bound[3];
    int k = 0;
    for (const VehicleParams& p : {equal_crowns(0.0), equal_crowns(0.09), test::gsxr1000_round()}) {
      const double r_c = p.rear_wheel.crown_radius;
      const StaticLoads s = static_loads(p);
      const double phi = relation_lean(p, a_y);
      if (p.front_wheel.crown_radius == r_c)  // the closed form; 1e-12 rad: the bisection's 1e-13 and the asin's round-off
        MOTO_CHECK_CLOSE(phi, std::atan(a_y / g) + std::asin(a_y * r_c / ((s.h_m - r_c) * std::hypot(g, a_y))),
                         Tol{0.0, 1e-12}, "closed form at r_c " + std::to_string(r_c));
      double trJ = 0.0;
      for (const Eigen::Matrix3d* J : {&p.rear_body.I_Bcm_B, &p.front_assembly.I_Bcm_B, &p.front_wheel.body.I_Bcm_B,
                                       &p.rear_wheel.body.I_Bcm_B})
        trJ += J->trace();
      const double grav = s.m * g * (s.h_m - r_c) * std::sin(phi);
      const double eps = s.h_m / rho + psi_dot * psi_dot * trJ / grav + 2.0 * s.F_fz * e_0 / grav;
      const double tol = eps * std::sin(phi) / std::cos(phi - std::atan(a_y / g));
      lean[k] = model_steady_lean(p, V, a_y);
      relation[k] = phi;
      bound[k] = tol;
      const std::string which = std::to_string(a_g) + " g, r_c " + std::to_string(p.front_wheel.crown_radius) + " / " +
                                std::to_string(r_c) + " m";
      MOTO_CHECK_CLOSE(lean[k], phi, Tol{0.0, tol}, "steady lean at " + which);
      BOOST_TEST_MESSAGE(which << ": model " << lean[k] / units::kDeg << " deg, relation " << phi / units::kDeg
                               << " deg (bound " << tol / units::kDeg << " deg)");
      ++k;
    }
    BOOST_CHECK_GT(lean[1], lean[0]);
    BOOST_CHECK_GT(std::abs(relation[2] - relation[1]), bound[1] + bound[2]);  // the shift is resolved
    BOOST_TEST_MESSAGE(a_g << " g: round minus thin " << (lean[1] - lean[0]) / units::kDeg << " deg; unequal (0.06 / 0.09) minus equal 0.09: "
                           << (lean[2] - lean[1]) / units::kDeg << " deg");
  }
}
