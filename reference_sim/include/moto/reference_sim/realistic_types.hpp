// Plain data of the `realistic` plant and its simulator, free of Simbody types (the layers above
// reference_sim use them without Simbody headers; docs/architecture.md, "NDEBUG boundary"): the
// coordinates X does not carry, the extra log columns, the start condition and the samples of a run.
// Frames and points as in docs/realistic_plant.md and docs/notation.md sec. 7.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "moto/estimator/simulate.hpp"  // SimStatus
#include "moto/estimator/state.hpp"
#include "moto/reference_sim/sim_types.hpp"  // ContactSummary

namespace moto::sim {

/// Coordinates that X does not carry.
struct RealisticPose {
  double x = 0.0, y = 0.0;              ///< [m] V in O
  double theta_f = 0.0, theta_r = 0.0;  ///< [rad] wheel angles relative to their carriers
  double heave_Gro = 0.0;               ///< [m] height of the frame origin Gro (0 at the nominal pose, < 0 when the tyres are compressed)
  double pitch = 0.0;                   ///< [rad] mu, + nose down
  double fork = 0.0;                    ///< [m] slider coordinate q_fork (0 = static sag)
  double arm = 0.0;                     ///< [rad] swing-arm pin angle alpha (0 = static sag)
  double heave_Gro_rate = 0.0;          ///< [m/s] d heave_Gro / dt
  double pitch_rate = 0.0, fork_rate = 0.0, arm_rate = 0.0;  ///< [rad/s], [m/s], [rad/s]
};

/// Extra log columns.
struct RealisticExtras {
  double pitch = 0.0;          ///< [rad] mu
  double heave_Gr = 0.0;       ///< [m] height of the point G_r (station [0, 0, h] of Gr) above the ground; log column `heave`
  double fork_travel = 0.0;    ///< [m] compression from top-out
  double arm_angle = 0.0;      ///< [rad] swing arm below horizontal in the rear-body frame (static_angle - alpha)
  double arm_travel = 0.0;     ///< [m] rear wheel travel from top-out
  double F_fz = 0.0, F_rz = 0.0;  ///< [N] normal loads from the penetration
};

/// Start condition of a realistic run (realistic_straight_start, RealisticSimulation::straight_start).
struct RealisticStart {
  FullState Z;
  Input u;
  RealisticPose pose;
};

struct RealisticSample {
  double t = 0.0;
  FullState Z;              ///< [X; x; y], psi unwrapped
  Input u;                  ///< inputs in force from t on
  RealisticExtras extra;
  std::array<ContactSummary, 2> contact;  ///< front, rear (contact point, load, slips, camber)
};

struct RealisticRun {
  std::vector<RealisticSample> samples;
  SimStatus status = SimStatus::completed;
  std::string message;  ///< why the run ended early
  double t_end = 0.0;   ///< [s] time reached
};

}  // namespace moto::sim
