// Clean (noise-free) sensor signals synthesized from a Simbody plant's OWN kinematics
// (docs/model.md sec. 12): the same channels as moto::output_map (estimator/src/sensors.cpp), but computed from
// Simbody body states and accelerations, never from the Jourdain model, so that an observer run on
// a plant measures what that plant does (pitch, heave and suspension included for the realistic
// plant).
//
// Conventions (identical to output_map, so the two are comparable channel by channel):
//  - IMU point S is fixed in the rear body. Its position is p_GrS_Gr, measured from the rear body's
//    reference point G_r in rear-body axes, and the sensor axes are R_GrS (sensor -> rear-body
//    axes). G_r is the point [0, 0, h] of the rear-body frame (Table 0 / docs/model.md sec. 1: the Table 1
//    rear-body mass centre above V).
//  - specific force f = R_OS^T (a_S - g_vec), with g_vec = (0, 0, -g): at rest upright f_z = +g.
//  - angular rate w = R_OS^T w_OB_O, the rear body's angular velocity in sensor axes.
//  - wheel_speed_front/rear = theta_f_dot, theta_r_dot (spin relative to the carrier, as in X),
//    steer_angle = delta, psi_dot, phi_dot as in X (the plant's get_X).
//  - v_x_dot, v_y_dot: exact time derivatives of the v_x, v_y that the plant's get_X reports.
// The input acting on the accelerations is the one stored in the state (Plant::set_inputs): a
// measurement at sample t_k must be taken with the input applied from t_k on.
//
// Where the rear-body frame is:
//  - `matched` (Plant): the roll Pin's outboard body G_r; frame origin at V (on the ground below
//    G_r), axes R_OV R1(phi) (docs/model.md sec. 1). G_r = station [0, 0, h]; this is exactly the Jourdain
//    model's rear-body pose (BodyPoses, kRearBody), so the two implementations measure the same.
//  - `realistic` (RealisticPlant): the Free mobilizer's body; frame origin Gro (the matched V at
//    the nominal pose, below G_r; docs/notation.md sec. 7), axes R_OGr = Rz(psi) Rx(phi) Ry(mu) (mu = pitch, + nose down).
//    The IMU pitches and heaves with it. G_r = station [0, 0, h] of this frame: the Table 1
//    rear-body mass centre, NOT the mass centre of the Simbody body (which is the rear body minus
//    the swing arm, docs/realistic_plant.md "mass split"), so that a given p_GrS_Gr names the
//    same material point on both plants. With the suspension welded and mu = heave = 0 the two
//    plants' IMU kinematics coincide.
#pragma once

#include <Eigen/Core>

#include "Simbody.h"
#include "moto/estimator/sensors.hpp"

namespace moto::sim {

class Plant;
class RealisticPlant;

/// Clean measurements of `set` (size set.size(), channel order and units of the set, see
/// sensors.hpp) at the matched plant's state s (inputs = those stored in s). v_x_dot, v_y_dot are
/// Plant::v_dot's (plant.hpp: derivative of the `body` speeds via the speed map). Realizes s to
/// Acceleration only when the set needs accelerations (SensorSet::has_acceleration_channels), else
/// to Velocity.
Eigen::VectorXd measure(const Plant& plant, const SimTK::State& s, const SensorSet& set);

/// Same for the realistic plant (rear-body frame and G_r: file comment). The paper channels are
/// the exact derivatives of RealisticPlant::get_X's v_x = v_OGro_O . x_h, v_y = v_OGro_O . y_h
/// (horizontal velocity of Gro in heading axes, x_h = (cos psi, sin psi, 0), y_h = z x x_h):
/// since d x_h/dt = psi_dot y_h and d y_h/dt = -psi_dot x_h, with a_OGro_O the origin's acceleration
/// from Simbody and psi_dot the Euler yaw rate that get_X reports (the exact d psi/dt of the
/// z-x-y attitude),
///   v_x_dot = a_OGro_O . x_h + psi_dot v_y,   v_y_dot = a_OGro_O . y_h - psi_dot v_x.
Eigen::VectorXd measure(const RealisticPlant& plant, const SimTK::State& s, const SensorSet& set);

namespace detail {
/// Shared assembly of both overloads: fills the channels of `set` from the rear body's Simbody
/// kinematics (station G_r = p_GroGr_Gr of `rear`: from the rear-body frame origin Gro, rear-body axes) and the plant's X and paper
/// derivatives (vx_dot, vy_dot, read only when the set has those channels). s must be realized
/// to Acceleration when set.has_acceleration_channels(), else to Velocity.
Eigen::VectorXd assemble_measurement(const SensorSet& set, const SimTK::MobilizedBody& rear, const SimTK::State& s,
                                     const SimTK::Vec3& p_GroGr_Gr, double g, const State& X, double vx_dot,
                                     double vy_dot);
}  // namespace detail

}  // namespace moto::sim
