// Stepping loop of both Simbody simulators (sampled_loop.hpp).
#include "sampled_loop.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace moto::sim::detail {

namespace {
/// Two instants are the same when they agree to 1e-12 relative (grids are t0 + k period, so
/// instants computed twice may differ in the last bits).
bool same_time(double a, double b) { return std::abs(a - b) <= 1e-12 * std::max(1.0, std::abs(b)); }
}  // namespace

std::unique_ptr<SimTK::Integrator> make_integrator(const SimTK::MultibodySystem& sys, const SimulatorOptions& o) {
  if (!(o.sample_period > 0.0) || !(o.control_period > 0.0) || !(o.accuracy > 0.0))
    throw std::invalid_argument("SimulatorOptions: sample_period, control_period and accuracy must be positive");
  std::unique_ptr<SimTK::Integrator> integ;
  switch (o.integrator) {
    case IntegratorKind::runge_kutta_merson: integ = std::make_unique<SimTK::RungeKuttaMersonIntegrator>(sys); break;
    case IntegratorKind::runge_kutta_feldberg: integ = std::make_unique<SimTK::RungeKuttaFeldbergIntegrator>(sys); break;
    case IntegratorKind::runge_kutta_3: integ = std::make_unique<SimTK::RungeKutta3Integrator>(sys); break;
    case IntegratorKind::cpodes: integ = std::make_unique<SimTK::CPodesIntegrator>(sys); break;
  }
  integ->setAccuracy(o.accuracy);
  if (o.max_step > 0.0) integ->setMaximumStepSize(o.max_step);
  return integ;
}

IntegratorStats integrator_stats(const SimTK::Integrator& i, long reinitializations) {
  IntegratorStats st;
  st.steps_taken = i.getNumStepsTaken();
  st.steps_attempted = i.getNumStepsAttempted();
  st.realizations = i.getNumRealizations();
  st.error_test_failures = i.getNumErrorTestFailures();
  st.convergence_test_failures = i.getNumConvergenceTestFailures();
  st.reinitializations = reinitializations;
  return st;
}

namespace {
/// How the loop's integrator returns: after every internal step, or after kStepsPerReturn at the latest.
void set_returns(SimTK::Integrator& integ, bool every_internal_step) {
  if (every_internal_step)
    integ.setReturnEveryInternalStep(true);
  else
    integ.setInternalStepLimit(SampledLoop::kStepsPerReturn);  // stepTo returns ReachedStepLimit: the loop goes on
}
}  // namespace

SampledLoop::SampledLoop(const SimTK::MultibodySystem& system, const SimulatorOptions& opt, bool every_internal_step)
    : system_(&system), every_internal_step_(every_internal_step), opt_(opt), integ_(make_integrator(system, opt)),
      budget_(opt) {
  set_returns(*integ_, every_internal_step);
}

IntegratorStats SampledLoop::stats() const {
  IntegratorStats st = integrator_stats(*integ_, reinits_);
  st.steps_taken += carried_.steps_taken;
  st.steps_attempted += carried_.steps_attempted;
  st.realizations += carried_.realizations;
  st.error_test_failures += carried_.error_test_failures;
  st.convergence_test_failures += carried_.convergence_test_failures;
  return st;
}

void SampledLoop::switch_integrator(const SimulatorOptions& opt) {
  SimulatorOptions o = opt_;
  o.integrator = opt.integrator;
  o.accuracy = opt.accuracy;
  o.max_step = opt.max_step;
  std::unique_ptr<SimTK::Integrator> fresh = make_integrator(*system_, o);
  set_returns(*fresh, every_internal_step_);
  fresh->initialize(integ_->getAdvancedState());
  carried_ = stats();
  carried_.reinitializations = 0;  // reinits_ goes on counting
  integ_ = std::move(fresh);
  opt_ = o;
}

void SampledLoop::initialize(const SimTK::State& s) {
  t0_ = s.getTime();
  next_sample_ = next_control_ = reinits_ = 0;
  carried_ = IntegratorStats{};
  integ_->initialize(s);
  integ_->resetAllStatistics();
  budget_.start();
}

void SampledLoop::skip_passed_instants(double t_start) {
  // Grids already passed (e.g. a previous run without rider): start from the first instants >= now.
  while (control_time(next_control_) < t_start && !same_time(control_time(next_control_), t_start)) ++next_control_;
  while (sample_time(next_sample_) < t_start && !same_time(sample_time(next_sample_), t_start)) ++next_sample_;
}

LoopEnd SampledLoop::run(double t_end, const LoopHooks& hooks) {
  SimTK::Integrator& integ = *integ_;
  skip_passed_instants(integ.getTime());
  for (;;) {
    const double t = integ.getTime();
    // Control instant reached exactly (advanced state is at t): apply the rider's new inputs.
    const double tc = control_time(next_control_);
    if (hooks.control && same_time(integ.getAdvancedTime(), tc) && same_time(t, tc) && t < t_end &&
        !same_time(t, t_end)) {
      if (hooks.control(t, integ.updAdvancedState())) {
        integ.reinitialize(SimTK::Stage::Dynamics, false);  // inputs invalidate Dynamics
        ++reinits_;
      }
      ++next_control_;
    }
    // Sample instant reached (report times are the sample instants, so at most one per pass;
    // the state may be interpolated, which is what a sampled output is).
    const double ts = sample_time(next_sample_);
    if ((ts <= t_end || same_time(ts, t_end)) && same_time(t, ts)) {
      hooks.sample(integ.getState());
      ++next_sample_;
      budget_.next_interval(realizations());
    }
    if (hooks.stop && hooks.stop(integ.getState())) return LoopEnd::stopped;
    if (t >= t_end || same_time(t, t_end)) return LoopEnd::reached_t_end;
    const double report = std::min(sample_time(next_sample_), t_end);
    // The integrator never advances past the next control instant nor past t_end, so after run()
    // the advanced state is at t_end exactly and a following run can apply a rider there.
    double scheduled = hooks.control ? std::min(control_time(next_control_), t_end) : t_end;
    scheduled = std::max(scheduled, t);
    const SimTK::Integrator::SuccessfulStepStatus status = integ.stepTo(report, scheduled);
    budget_.check(integ.getTime(), realizations());
    if (status == SimTK::Integrator::EndOfSimulation &&
        integ.getTerminationReason() != SimTK::Integrator::ReachedFinalTime)
      return LoopEnd::integrator_ended;
  }
}

}  // namespace moto::sim::detail
