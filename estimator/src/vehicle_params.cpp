// Rigid-body validity of inertia tensors (docs/model.md sec. 16, docs/simbody.md). Eigen only: the loader (moto::estimator_io)
// checks symmetry and positive semi-definiteness; this stricter check is what a multibody plant
// such as Simbody needs, and Table 1's wheel tensors diag(0, J, 0) fail it on purpose.
#include "moto/estimator/vehicle_params.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace moto {

bool is_rigid_body_inertia(const Eigen::Matrix3d& I, double rel_tol) {
  if (!I.allFinite() || !(rel_tol >= 0.0)) return false;
  // One scale for every comparison so that the tolerance is relative to the tensor's size [kg m^2].
  const double scale = I.cwiseAbs().maxCoeff();
  if (scale == 0.0) return true;  // a point mass: all principal moments zero, triangle holds with equality
  const double tol = rel_tol * scale;

  if ((I - I.transpose()).cwiseAbs().maxCoeff() > tol) return false;

  // Principal moments, ascending. The conditions below are frame-independent, so they are both
  // necessary and sufficient for a realisable mass distribution; Simbody's per-frame checks
  // (diagonal >= 0, triangle on the diagonal, |2 I_xz| <= I_yy, ...) follow from them.
  const Eigen::Matrix3d sym = 0.5 * (I + I.transpose());
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(sym, Eigen::EigenvaluesOnly);
  if (eig.info() != Eigen::Success) return false;
  const Eigen::Vector3d p = eig.eigenvalues();  // p(0) <= p(1) <= p(2)
  if (p(0) < -tol) return false;
  // With sorted moments only the largest can violate the triangle inequality: p0 + p1 >= p2.
  // Equality is a planar body such as a thin disc diag(J/2, J, J/2).
  return p(0) + p(1) >= p(2) - tol;
}

bool VehicleParams::has_rigid_body_inertias() const {
  return is_rigid_body_inertia(rear_body.I_Bcm_B) && is_rigid_body_inertia(front_assembly.I_Bcm_B) &&
         is_rigid_body_inertia(front_wheel.body.I_Bcm_B) && is_rigid_body_inertia(rear_wheel.body.I_Bcm_B);
}

VehicleParams with_rider_mass_change(const VehicleParams& p, double delta_mass, double rider_height) {
  const double m0 = p.rear_body.mass;
  const double m1 = m0 + delta_mass;
  if (!(m1 > 0.0) || !std::isfinite(m1))
    throw std::invalid_argument("rider mass change: the rear body mass would become " + std::to_string(m1) + " kg");
  // New CoM on the vertical through G_r: dz above the old one.
  const double dz = delta_mass * rider_height / m1;
  // Parallel axis for a displacement d = (0, 0, d_z) adds m d_z^2 to I_xx and I_yy.
  auto shift = [](double m, double d) {
    Eigen::Matrix3d S = Eigen::Matrix3d::Zero();
    S(0, 0) = S(1, 1) = m * d * d;
    return S;
  };
  VehicleParams q = p;
  q.rear_body.mass = m1;
  q.h = p.h + dz;
  // Old body about the new CoM (offset -dz) plus the point mass about the new CoM (offset rider_height - dz).
  q.rear_body.I_Bcm_B = p.rear_body.I_Bcm_B + shift(m0, dz) + shift(delta_mass, rider_height - dz);
  q.name = p.name + " (rider mass " + (delta_mass >= 0 ? "+" : "") + std::to_string(delta_mass) + " kg)";
  return q;
}

}  // namespace moto
