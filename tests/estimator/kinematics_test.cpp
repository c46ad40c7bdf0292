// Tests of estimator/include/moto/estimator/kinematics.hpp (Table 0, eq. (1); docs/model.md sec. 1 consequences).
#define BOOST_TEST_MODULE kinematics_test
#include <boost/test/unit_test.hpp>

#include <Eigen/Dense>
#include <random>

#include "check_close.hpp"
#include "moto/estimator/kinematics.hpp"
#include "vehicles.hpp"

using namespace moto;
using moto::test::Tol;

namespace {
Vec7<double> q_of(double phi, double delta, double psi = 0.0) {
  Vec7<double> q = Vec7<double>::Zero();
  q(iq::psi) = psi;
  q(iq::phi) = phi;
  q(iq::delta) = delta;
  return q;
}
}  // namespace

BOOST_AUTO_TEST_CASE(front_wheel_centre_at_lf_Rf) {
  const VehicleParams& p = test::gsxr1000();
  const Vec3<double> C = body_poses<double>(p, q_of(0, 0)).p_OBcm_O[kFrontWheel];
  // docs/model.md sec. 1: (l_f, 0, R_f) to 1e-3 m with Table 1 data (Table 1 rounds to 0.1 mm).
  MOTO_CHECK_CLOSE(C(0), p.l_f, Tol{0.0, 1e-3}, "x");
  MOTO_CHECK_CLOSE(C(1), 0.0, Tol{0.0, 1e-12}, "y");
  MOTO_CHECK_CLOSE(C(2), p.front_wheel.radius, Tol{0.0, 1e-3}, "z");
}

BOOST_AUTO_TEST_CASE(trail_from_the_rotation_fixed_points) {
  // Independent of how Table 0 is coded: the steering axis is the set of points that the front
  // assembly's motion under delta leaves fixed. Recover it from two poses and intersect with ground.
  const VehicleParams& p = test::gsxr1000();
  const auto P0 = body_poses<double>(p, q_of(0, 0));
  const auto P1 = body_poses<double>(p, q_of(0, 0.3));
  const Eigen::Matrix3d R = P1.R_OB[kFrontAssembly] * P0.R_OB[kFrontAssembly].transpose();  // rotation in O
  const Eigen::Vector3d d = P1.p_OBcm_O[kFrontAssembly] - R * P0.p_OBcm_O[kFrontAssembly];
  // Fixed points A satisfy (I - R) A = d; the solution set is a line along the rotation axis.
  const Eigen::Matrix3d IR = Eigen::Matrix3d::Identity() - R;
  const Eigen::Vector3d A = IR.completeOrthogonalDecomposition().solve(d);
  Eigen::AngleAxisd aa(R);
  Eigen::Vector3d k = aa.axis();
  if (k(2) < 0) k = -k;
  MOTO_CHECK_CLOSE(std::atan2(-k(0), k(2)), p.eps, Tol{0.0, 1e-12}, "axis leans back by the rake");
  const Eigen::Vector3d G = A - k * (A(2) / k(2));  // axis meets the ground
  const double x_contact = P0.p_OBcm_O[kFrontWheel](0);  // upright disc: contact below the centre
  MOTO_CHECK_CLOSE(G(0) - x_contact, 0.0965, Tol{0.0, 5e-5}, "trail (docs/model.md sec. 1, printed to 0.1 mm)");
  MOTO_CHECK_CLOSE(G(1), 0.0, Tol{0.0, 1e-12}, "axis in the symmetry plane");
}

BOOST_AUTO_TEST_CASE(sign_conventions_spec_1) {
  const VehicleParams& p = test::gsxr1000();
  const auto lean = body_poses<double>(p, q_of(0.2, 0));
  BOOST_CHECK_LT(lean.p_OBcm_O[kRearBody](1), 0.0);  // positive phi leans right: CoM to -y
  const auto steer = body_poses<double>(p, q_of(0, 0.2));
  const Eigen::Vector3d k_f = steer.R_OB[kFrontWheel].col(1);
  const Eigen::Vector3d heading = k_f.cross(Eigen::Vector3d::UnitZ());
  BOOST_CHECK_GT(heading(1), 0.0);  // positive delta turns the front wheel to the left
  BOOST_CHECK_GT(heading(0), 0.0);
  const auto yaw = body_poses<double>(p, q_of(0, 0, 0.5));
  BOOST_CHECK_GT(yaw.R_OB[kRearBody](1, 0), 0.0);  // positive psi turns the heading to +y
}

BOOST_AUTO_TEST_CASE(structured_products_equal_dense_products) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> U(-3.0, 3.0);
  const Tol tol{0.0, 1e-15};  // entries are sums of 2 products of numbers <= 1: a few ulp
  for (int i = 0; i < 20; ++i) {
    const double a = U(rng), b = U(rng), c = U(rng), eps = 0.4;
    Vec7<double> q = Vec7<double>::Zero();
    q(iq::psi) = a; q(iq::phi) = b; q(iq::delta) = c; q(iq::thf) = U(rng); q(iq::thr) = U(rng);
    const VehicleParams& p = test::gsxr1000();
    const auto P = body_poses<double>(p, q);
    const Eigen::Matrix3d Rf = Rz(a) * R1(b) * R2(p.eps) * R3(c);
    MOTO_CHECK_CLOSE_MAT(P.R_OB[kFrontAssembly], Rf, tol, "R_OGf");
    MOTO_CHECK_CLOSE_MAT(P.R_OB[kFrontWheel], (Rf * Ry(q(iq::thf))).eval(), tol, "R_ORf");
    MOTO_CHECK_CLOSE_MAT(P.R_OB[kRearWheel], (Rz(a) * R1(b) * Ry(q(iq::thr))).eval(), tol, "R_ORr");
    const Eigen::Matrix3d R = R2(eps);
    MOTO_CHECK_CLOSE((R.transpose() * R - Eigen::Matrix3d::Identity()).norm(), 0.0, Tol{0.0, 1e-15}, "R2 orthogonal");
    MOTO_CHECK_CLOSE(R(0, 2), -std::sin(eps), Tol{0.0, 1e-16}, "R2 z-axis leans back");
  }
}
