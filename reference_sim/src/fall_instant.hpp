// The fall instant of the realistic plant localized within the last step (docs/simbody.md sec. 5):
// bisection of the end condition on the cubic Hermite interpolant of the step, the interpolant
// Simbody's explicit integrators use for their report times (when the bracket starts at a report
// time inside an internal step, its start is Simbody's interpolated state there, so the cubic is of
// the same order but not Simbody's own; the runs layer's steps never straddle a report time).
// Private to reference_sim.
#pragma once

#include <functional>

#include <Simbody.h>

namespace moto::sim::detail {

/// [s] Width of the bracket the fall instant is localized to. The danger benchmark judges impact
/// times to 1.5 ms (moto/reference_sim/realistic_integration.hpp): 1e-6 s is 0.07 % of that and of
/// the same order as the interpolant's own error on the instant (docs/simbody.md sec. 5), at
/// log2(step / 1e-6) ~ 11..13 position-stage realizations per run that falls.
inline constexpr double kFallInstantTolerance = 1e-6;

/// The start of the step the integrator last returned from: the time and Simbody's continuous
/// state vector Y = [q; u; z] there (the discrete state, e.g. the inputs, is the step end's: the
/// inputs change at control instants only, which end a step).
struct StepStart {
  double t = 0.0;
  SimTK::Vector y;
  bool valid = false;  ///< false before the first return of a run: nothing to localize in
};

/// The state at the first instant t* in (start.t, end.getTime()] where `holds` is true, to within
/// `tol` [s] (holds(result) is true, holds is false at t* - tol on the interpolant): bisection on
/// the cubic Hermite interpolant of Y between start (Y, Ydot) and end (Y, Ydot), quaternions
/// normalized (as Simbody's interpolated states). holds(end) must be true and holds at start
/// false; one crossing within the step (a step is at most one control period, 5 ms for the danger
/// truth). Returns end itself when start is not valid or not before end, else a state with end's
/// discrete variables and step_inputs applied. `system`: end's system.
/// step_inputs: applied to every state made from end (both ends' derivatives, the interpolated
/// states): sets the inputs the step was integrated with, which end lacks when a control instant
/// ended the step (its control hook runs first).
SimTK::State localize_in_step(const SimTK::MultibodySystem& system, const StepStart& start,
                              const SimTK::State& end, const std::function<bool(const SimTK::State&)>& holds,
                              const std::function<void(SimTK::State&)>& step_inputs,
                              double tol = kFallInstantTolerance);

}  // namespace moto::sim::detail
