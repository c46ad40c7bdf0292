// Eigen -> SimTK conversions shared by the matched and realistic plants (private to reference_sim).
#pragma once

#include <Eigen/Core>
#include <Simbody.h>

namespace moto::sim::detail {

/// Inertia from its tensor elements [kg m^2] (SimTK::Inertia takes xx, yy, zz, xy, xz, yz).
inline SimTK::Inertia to_inertia(const Eigen::Matrix3d& I) {
  return SimTK::Inertia(I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2));
}

}  // namespace moto::sim::detail
