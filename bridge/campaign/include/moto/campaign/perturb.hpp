// The plant side of one draw: the drawn parameters applied to a copy of the scenario's PLANT
// vehicle and speed, to the true IMU sensor set (mount, noise, biases) and, for the realistic
// plant, to its suspension and tyre-carcass data and to the scenario's road friction. The observers keep the nominal vehicle and
// sensor set (Scenario::nominal_vehicle, the loaded set): that is what a campaign measures.
// Which parameter acts on what: docs/campaigns.md, "Parameters".
#pragma once

#include <string>
#include <vector>

#include "moto/estimator/sensors.hpp"
#include "moto/estimator/vehicle_params.hpp"
#include "moto/io/campaign_loader.hpp"
#include "moto/rider/scenario.hpp"

#ifdef MOTO_HAVE_SIMBODY
#include "moto/reference_sim/realistic_params.hpp"
#endif

namespace moto::campaign {

/// v per mode from nominal p: factor p v, absolute v, offset p + v (v already in SI units).
double applied(io::ApplyMode mode, double nominal, double v);

/// G_r moved forward by dx [m] with wheels and steering axis fixed in space (kinematics.hpp,
/// body_poses): l_f - dx, l_r + dx, a - dx cos eps, and the head point slides along the steering
/// axis by -dx sin eps, so s - dx sin eps and f + dx sin eps keep R_f and G_f where they were.
VehicleParams with_rear_body_shift(const VehicleParams& p, double dx);

/// Applies the vehicle and speed parameters of draw `values` (Campaign::parameters order) to
/// s.vehicle and s.speed (s.nominal_vehicle untouched). Throws std::invalid_argument naming the
/// parameter when the result is not physical (e.g. a non-positive mass).
void perturb_scenario(const io::Campaign& c, const std::vector<double>& values, rider::Scenario& s);

/// Applies the IMU parameters (mount offsets [m], misalignment [deg], noise factors, biases) to `set`.
void perturb_sensors(const io::Campaign& c, const std::vector<double>& values, SensorSet& set);

/// Applies road_friction to the scenario's [road] (docs/danger.md, "Road friction"), which the
/// realistic plant turns into its friction field: a factor f scales lambda_mu of the base road and
/// of every patch; an absolute value x sets the base to x and scales the patches by x / base (a
/// wet patch stays as much slipperier than the road around it). Throws std::invalid_argument when
/// a factor comes out <= 0.
void perturb_road(const io::Campaign& c, const std::vector<double>& values, io::RoadSpec& road);

#ifdef MOTO_HAVE_SIMBODY
/// Applies the realistic-plant parameters (rolling resistance, spring rates) to `p`.
void perturb_realistic(const io::Campaign& c, const std::vector<double>& values, sim::RealisticParams& p);
#endif

}  // namespace moto::campaign
