// Small pieces shared by the matched and realistic plants (private to reference_sim): Eigen ->
// SimTK conversion, the 4-entry Z block of the relaxed tyre forces (spec 9: extra continuous
// states owned by a custom force, indexed through its subsystem), and integrator statistics.
#pragma once

#include <Eigen/Core>
#include <Simbody.h>

#include "moto/reference_sim/simulator.hpp"  // IntegratorStats

namespace moto::sim::detail {

/// Inertia from its tensor elements [kg m^2] (SimTK::Inertia takes xx, yy, zz, xy, xz, yz).
inline SimTK::Inertia to_inertia(const Eigen::Matrix3d& I) {
  return SimTK::Inertia(I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2));
}

/// The relaxed tyre forces [F_fx, F_rx, F_fy, F_ry] [N] in Z[z0 .. z0 + 3] of `forces`, their
/// values and their rates [N/s].
inline SimTK::Vec4 get_z4(const SimTK::Subsystem& forces, const SimTK::State& s, SimTK::ZIndex z0) {
  const SimTK::Vector& z = forces.getZ(s);
  return SimTK::Vec4(z[z0], z[z0 + 1], z[z0 + 2], z[z0 + 3]);
}
inline void set_z4(const SimTK::Subsystem& forces, SimTK::State& s, SimTK::ZIndex z0, const SimTK::Vec4& F) {
  SimTK::Vector& z = forces.updZ(s);
  for (int i = 0; i < 4; ++i) z[z0 + i] = F[i];
}
inline SimTK::Vec4 get_zdot4(const SimTK::Subsystem& forces, const SimTK::State& s, SimTK::ZIndex z0) {
  const SimTK::Vector& zd = forces.getZDot(s);
  return SimTK::Vec4(zd[z0], zd[z0 + 1], zd[z0 + 2], zd[z0 + 3]);
}

/// Statistics of an integrator, plus the simulator's own count of re-initializations.
inline IntegratorStats integrator_stats(const SimTK::Integrator& i, long reinitializations) {
  IntegratorStats st;
  st.steps_taken = i.getNumStepsTaken();
  st.steps_attempted = i.getNumStepsAttempted();
  st.realizations = i.getNumRealizations();
  st.error_test_failures = i.getNumErrorTestFailures();
  st.convergence_test_failures = i.getNumConvergenceTestFailures();
  st.reinitializations = reinitializations;
  return st;
}

}  // namespace moto::sim::detail
