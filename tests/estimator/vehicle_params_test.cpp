// is_rigid_body_inertia and VehicleParams::has_rigid_body_inertias (docs/model.md sec. 16, docs/simbody.md).
#define BOOST_TEST_MODULE vehicle_params
#include <boost/test/unit_test.hpp>

#include "moto/estimator/vehicle_params.hpp"
#include "check_close.hpp"
#include "vehicles.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <limits>

namespace {

Eigen::Matrix3d diag(double a, double b, double c) { return Eigen::Vector3d(a, b, c).asDiagonal(); }

// Table 1 tensors (tensor elements).
Eigen::Matrix3d J_Gr() {
  Eigen::Matrix3d I;
  I << 19.466, 0, -3.659, 0, 46.293, 0, -3.659, 0, 31.316;
  return I;
}
Eigen::Matrix3d J_Gf() {
  Eigen::Matrix3d I;
  I << 1.965, 0, -0.270, 0, 2.333, 0, -0.270, 0, 0.537;
  return I;
}

moto::VehicleParams rigid_vehicle() {
  moto::VehicleParams p;
  p.rear_body.I_Bcm_B = J_Gr();
  p.front_assembly.I_Bcm_B = J_Gf();
  p.front_wheel.body.I_Bcm_B = diag(0.242, 0.484, 0.242);
  p.rear_wheel.body.I_Bcm_B = diag(0.319, 0.638, 0.319);
  return p;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(is_rigid_body_inertia)

BOOST_AUTO_TEST_CASE(thin_disc_is_rigid) {
  // Equality case of the triangle inequality (planar body): must pass at the default tolerance.
  BOOST_TEST(moto::is_rigid_body_inertia(diag(0.242, 0.484, 0.242)));
  BOOST_TEST(moto::is_rigid_body_inertia(diag(0.319, 0.638, 0.319)));
}

BOOST_AUTO_TEST_CASE(rotated_thin_disc_is_rigid) {
  // The check works on principal moments, so it does not depend on the axes.
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(0.7, Eigen::Vector3d(1.0, 2.0, -0.5).normalized()).toRotationMatrix();
  const Eigen::Matrix3d I = R * diag(0.242, 0.484, 0.242) * R.transpose();
  BOOST_TEST(moto::is_rigid_body_inertia(I, 1e-12));
}

BOOST_AUTO_TEST_CASE(table1_body_tensors_are_rigid) {
  BOOST_TEST(moto::is_rigid_body_inertia(J_Gr()));
  BOOST_TEST(moto::is_rigid_body_inertia(J_Gf()));
}

BOOST_AUTO_TEST_CASE(table1_wheel_tensor_is_not_rigid) {
  // Table 1's diag(0, J, 0): PSD but 0 + 0 < J (docs/model.md sec. 16).
  BOOST_TEST(!moto::is_rigid_body_inertia(diag(0.0, 0.484, 0.0)));
  BOOST_TEST(!moto::is_rigid_body_inertia(diag(0.0, 0.638, 0.0)));
}

BOOST_AUTO_TEST_CASE(triangle_violation_is_not_rigid) {
  BOOST_TEST(!moto::is_rigid_body_inertia(diag(1.0, 1.0, 2.5)));
  // Off-diagonal terms: principal moments of [[1, 0, 0.9], [0, 0.3, 0], [0.9, 0, 1]] are 0.1, 0.3,
  // 1.9: positive but 0.1 + 0.3 < 1.9, although the diagonal (1, 0.3, 1) alone looks fine.
  Eigen::Matrix3d I;
  I << 1.0, 0.0, 0.9, 0.0, 0.3, 0.0, 0.9, 0.0, 1.0;
  BOOST_TEST(!moto::is_rigid_body_inertia(I));
}

BOOST_AUTO_TEST_CASE(tolerance_is_relative) {
  const Eigen::Matrix3d slightly_over = diag(1.0, 1.0, 2.0 * (1.0 + 1e-9));
  BOOST_TEST(!moto::is_rigid_body_inertia(slightly_over));        // default 1e-12
  BOOST_TEST(moto::is_rigid_body_inertia(slightly_over, 1e-6));   // within 1e-6 of the scale
  // Same relative violation at another scale: same verdict.
  BOOST_TEST(!moto::is_rigid_body_inertia(1e-6 * slightly_over));
  BOOST_TEST(moto::is_rigid_body_inertia(1e6 * slightly_over, 1e-6));
}

BOOST_AUTO_TEST_CASE(negative_moment_is_not_rigid) {
  BOOST_TEST(!moto::is_rigid_body_inertia(diag(-0.01, 1.0, 1.0)));
  BOOST_TEST(!moto::is_rigid_body_inertia(-diag(0.242, 0.484, 0.242)));
}

BOOST_AUTO_TEST_CASE(asymmetric_is_not_rigid) {
  Eigen::Matrix3d I = J_Gr();
  I(2, 0) = -3.0;  // I(0, 2) stays -3.659
  BOOST_TEST(!moto::is_rigid_body_inertia(I));
  BOOST_TEST(moto::is_rigid_body_inertia(0.5 * (I + I.transpose())));  // only the asymmetry was wrong
}

BOOST_AUTO_TEST_CASE(non_finite_is_not_rigid) {
  Eigen::Matrix3d I = J_Gf();
  I(1, 1) = std::numeric_limits<double>::quiet_NaN();
  BOOST_TEST(!moto::is_rigid_body_inertia(I));
  I(1, 1) = std::numeric_limits<double>::infinity();
  BOOST_TEST(!moto::is_rigid_body_inertia(I));
}

BOOST_AUTO_TEST_CASE(point_mass_is_rigid) {
  BOOST_TEST(moto::is_rigid_body_inertia(Eigen::Matrix3d::Zero()));
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(has_rigid_body_inertias)

BOOST_AUTO_TEST_CASE(all_four_bodies_are_checked) {
  BOOST_TEST(rigid_vehicle().has_rigid_body_inertias());
  const Eigen::Matrix3d bad = diag(0.0, 0.5, 0.0);
  {
    auto p = rigid_vehicle();
    p.rear_body.I_Bcm_B = bad;
    BOOST_TEST(!p.has_rigid_body_inertias());
  }
  {
    auto p = rigid_vehicle();
    p.front_assembly.I_Bcm_B = bad;
    BOOST_TEST(!p.has_rigid_body_inertias());
  }
  {
    auto p = rigid_vehicle();
    p.front_wheel.body.I_Bcm_B = bad;
    BOOST_TEST(!p.has_rigid_body_inertias());
  }
  {
    auto p = rigid_vehicle();
    p.rear_wheel.body.I_Bcm_B = bad;
    BOOST_TEST(!p.has_rigid_body_inertias());
  }
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_CASE(rider_mass_change_conserves_mass_moments) {
  // Adding 22.5 kg (30 % of a 75 kg rider) 0.45 m above G_r: total mass, first moment (CoM) and
  // the inertia about the ground-level roll axis must equal those of the old body plus the point.
  const moto::VehicleParams& p = moto::test::gsxr1000();
  const double dm = 22.5, zr = 0.45;
  const moto::VehicleParams q = moto::with_rider_mass_change(p, dm, zr);
  MOTO_CHECK_CLOSE(q.total_mass(), p.total_mass() + dm, moto::test::Tol{1e-15, 0.0}, "total mass");
  MOTO_CHECK_CLOSE(q.rear_body.mass * q.h, p.rear_body.mass * p.h + dm * (p.h + zr), moto::test::Tol{1e-14, 0.0}, "first moment");
  // Roll inertia about the ground line through V (x axis at z = 0): I_xx + m h^2, additive.
  const double Ix_old = p.rear_body.I_Bcm_B(0, 0) + p.rear_body.mass * p.h * p.h + dm * (p.h + zr) * (p.h + zr);
  const double Ix_new = q.rear_body.I_Bcm_B(0, 0) + q.rear_body.mass * q.h * q.h;
  MOTO_CHECK_CLOSE(Ix_new, Ix_old, moto::test::Tol{1e-13, 0.0}, "roll inertia about the ground line");
  MOTO_CHECK_CLOSE(q.rear_body.I_Bcm_B(2, 2), p.rear_body.I_Bcm_B(2, 2), moto::test::Tol{0.0, 0.0}, "yaw inertia unchanged");
  BOOST_CHECK(moto::is_rigid_body_inertia(q.rear_body.I_Bcm_B));
  // Removing the same mass and adding it back returns the original data.
  const moto::VehicleParams r = moto::with_rider_mass_change(q, -dm, zr + (p.h - q.h));
  MOTO_CHECK_CLOSE(r.h, p.h, moto::test::Tol{1e-14, 0.0}, "round trip h");
  MOTO_CHECK_CLOSE(r.rear_body.I_Bcm_B(0, 0), p.rear_body.I_Bcm_B(0, 0), moto::test::Tol{1e-12, 0.0}, "round trip I_xx");
  BOOST_CHECK_THROW(moto::with_rider_mass_change(p, -300.0, zr), std::invalid_argument);
}
