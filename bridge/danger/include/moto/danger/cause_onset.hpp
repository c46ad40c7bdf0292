// When a danger's cause begins in a run (docs/danger.md, "Physical lead bound"): the first sample
// at which an input action of the scenario starts (`[[input]]`: a brake grabbed, the throttle
// opened, the bars let go or forced) or a tyre reaches a patch of other friction (`[[road.patch]]`),
// whichever comes first. Impact minus this instant is the physical lead bound: no causal estimator
// can warn of a danger before its cause exists.
#pragma once

#include <vector>

#include "moto/io/scenario_spec.hpp"
#include "moto/runs/run_record.hpp"

namespace moto::danger {

/// Returns the cause onset t_c [s] of a realistic-plant record, or -1 when the scenario has neither
/// an input action nor a patch (a danger of the manoeuvre itself, with no instant to name).
///   rec: the run (samples Z with the ground position x, y [m]; extras with the columns road_mu_f,
///        road_mu_r [-] when s has patches, as the realistic truth log has them);
///   s:   its scenario (input_events: the road station [m] each action starts at; road: base friction
///        and patches).
/// An action starts at the first sample whose travelled station (rider::TravelledStation: x_0 + the
/// path length of the samples' ground positions, x_0 the first sample's x) reaches the action's
/// station: the rule of rider::with_input_events on the same sample grid. The rider's own station
/// starts earlier, at the settling run's start (x = -v0 t_settle, realistic_plant.cpp), and reaches
/// x_0 at t_0 exactly when the settling path is straight, whatever its speed: the settling run
/// rides upright along the x axis, so its lateral drift y is what moves the two apart (by
/// sum dy^2 / (2 dx) over its samples, second order in the drift). An action that adds 0 to its
/// input changes nothing and is no cause. A tyre reaches a patch at the first sample at
/// which road_mu_f or road_mu_r differs from the base friction (the smoothstep transition begins
/// exactly at the patch's start). Throws std::invalid_argument when s has patches and rec lacks the
/// road columns.
double cause_onset(const runs::RunRecord& rec, const io::ScenarioSpec& s);

/// [s] The start of each `[[input]]` action of s in rec, in s.input_events' order: the first sample
/// whose travelled station reaches the action's (the rule above); -1 for an action the run never
/// reaches. rec, s: as for cause_onset.
std::vector<double> action_starts(const runs::RunRecord& rec, const io::ScenarioSpec& s);

}  // namespace moto::danger
