// Stepping loop of the realistic plant: as simulator.cpp (control instants are scheduled events,
// samples are report times), plus fall / failure end conditions checked after every internal step.
#include "moto/reference_sim/realistic_simulator.hpp"

#include "simtk_support.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace moto::sim {

struct RealisticSimulator::Impl {
  const RealisticPlant* plant;
  SimulatorOptions opt;
  std::unique_ptr<SimTK::Integrator> integ;
  double t0 = 0.0;
  long next_sample = 0, next_control = 0, reinits = 0;
  bool initialized = false, ended = false, fall_checks = true;
  double psi_last = 0.0, psi_offset = 0.0;  // unwrapping of psi

  Impl(const RealisticPlant& p, const SimulatorOptions& o) : plant(&p), opt(o) {
    if (!(o.sample_period > 0.0) || !(o.control_period > 0.0) || !(o.accuracy > 0.0))
      throw std::invalid_argument("SimulatorOptions: sample_period, control_period and accuracy must be positive");
    const SimTK::MultibodySystem& sys = p.system();
    switch (o.integrator) {
      case IntegratorKind::runge_kutta_merson: integ = std::make_unique<SimTK::RungeKuttaMersonIntegrator>(sys); break;
      case IntegratorKind::runge_kutta_feldberg: integ = std::make_unique<SimTK::RungeKuttaFeldbergIntegrator>(sys); break;
      case IntegratorKind::runge_kutta_3: integ = std::make_unique<SimTK::RungeKutta3Integrator>(sys); break;
      case IntegratorKind::cpodes: integ = std::make_unique<SimTK::CPodesIntegrator>(sys); break;
    }
    integ->setAccuracy(o.accuracy);
    if (o.max_step > 0.0) integ->setMaximumStepSize(o.max_step);
    integ->setReturnEveryInternalStep(true);  // end conditions are checked after every step
  }

  double sample_time(long k) const { return t0 + static_cast<double>(k) * opt.sample_period; }
  double control_time(long k) const { return t0 + static_cast<double>(k) * opt.control_period; }
  static bool same_time(double a, double b) { return std::abs(a - b) <= 1e-12 * std::max(1.0, std::abs(b)); }

  /// Unwrapped full state (psi continuous across +-pi).
  FullState full(const SimTK::State& s) {
    FullState Z = plant->get_full(s);
    const double psi = Z[ix::psi];
    double d = psi - psi_last;
    if (d > SimTK::Pi) psi_offset -= 2 * SimTK::Pi;
    if (d < -SimTK::Pi) psi_offset += 2 * SimTK::Pi;
    psi_last = psi;
    Z[ix::psi] = psi + psi_offset;
    return Z;
  }

  RealisticSample sample_of(const SimTK::State& s) {
    return {s.getTime(), full(s), plant->get_inputs(s), plant->get_extras(s), plant->contacts(s)};
  }

  /// Empty when the state is fine, else the reason of a fall (status fall) or a failure.
  std::string end_condition(const SimTK::State& s, SimStatus& status) const {
    for (int i = 0; i < s.getNY(); ++i)
      if (!std::isfinite(s.getY()[i])) {
        status = SimStatus::integrator_failure;
        return "non-finite state at t = " + std::to_string(s.getTime()) + " s";
      }
    if (!fall_checks) return {};
    const State X = plant->get_X(s);
    if (std::abs(X[ix::phi]) > plant->params().fall_roll) {
      status = SimStatus::fall;
      return "roll angle " + std::to_string(X[ix::phi] * 180 / SimTK::Pi) + " deg beyond the fall limit at t = " +
             std::to_string(s.getTime()) + " s";
    }
    const auto lowest = plant->lowest_touch_point(s);
    if (lowest.second >= 0 && lowest.first <= 0.0) {
      status = SimStatus::fall;
      return plant->params().touch_points[static_cast<std::size_t>(lowest.second)].name + " touches the ground at t = " +
             std::to_string(s.getTime()) + " s";
    }
    return {};
  }
};

RealisticSimulator::RealisticSimulator(const RealisticPlant& plant, const SimulatorOptions& opt)
    : impl_(std::make_unique<Impl>(plant, opt)) {}
RealisticSimulator::~RealisticSimulator() = default;

void RealisticSimulator::set_fall_checks(bool on) { impl_->fall_checks = on; }

void RealisticSimulator::initialize(const FullState& Z0, const Input& u0, const RealisticPose& pose, double t0) {
  RealisticPose p = pose;
  p.x = Z0[ifull::x];
  p.y = Z0[ifull::y];
  SimTK::State s = impl_->plant->make_state(Z0.head<ix::n>(), u0, p);
  s.setTime(t0);
  Impl& m = *impl_;
  m.t0 = t0;
  m.next_sample = m.next_control = m.reinits = 0;
  m.ended = false;
  m.psi_last = Z0[ix::psi];
  m.psi_offset = 0.0;
  m.psi_last = std::remainder(Z0[ix::psi], 2 * SimTK::Pi);
  m.psi_offset = Z0[ix::psi] - m.psi_last;
  m.integ->initialize(s);
  m.integ->resetAllStatistics();
  m.initialized = true;
}

RealisticRun RealisticSimulator::run(double t_end, const Rider& rider) {
  Impl& m = *impl_;
  if (!m.initialized) throw std::logic_error("RealisticSimulator::run before initialize");
  SimTK::Integrator& integ = *m.integ;
  RealisticRun out;
  if (m.ended) {
    out.status = SimStatus::integrator_failure;
    out.message = "run already ended";
    out.t_end = integ.getTime();
    return out;
  }
  const double t_start = integ.getTime();
  while (m.control_time(m.next_control) < t_start && !Impl::same_time(m.control_time(m.next_control), t_start))
    ++m.next_control;
  while (m.sample_time(m.next_sample) < t_start && !Impl::same_time(m.sample_time(m.next_sample), t_start))
    ++m.next_sample;
  try {
    for (;;) {
      const double t = integ.getTime();
      if (rider && Impl::same_time(integ.getAdvancedTime(), m.control_time(m.next_control)) &&
          Impl::same_time(t, m.control_time(m.next_control)) && t < t_end && !Impl::same_time(t, t_end)) {
        SimTK::State& s = integ.updAdvancedState();
        const Input u_now = m.plant->get_inputs(s);
        const Input u_new = rider(t, m.full(s), u_now);
        if (u_new != u_now) {
          m.plant->set_inputs(s, u_new);
          integ.reinitialize(SimTK::Stage::Dynamics, false);
          ++m.reinits;
        }
        ++m.next_control;
      }
      const double ts = m.sample_time(m.next_sample);
      if ((ts <= t_end || Impl::same_time(ts, t_end)) && Impl::same_time(t, ts)) {
        out.samples.push_back(m.sample_of(integ.getState()));
        ++m.next_sample;
      }
      SimStatus st = SimStatus::completed;
      const std::string why = m.end_condition(integ.getState(), st);
      if (!why.empty()) {
        if (out.samples.empty() || out.samples.back().t < integ.getTime()) out.samples.push_back(m.sample_of(integ.getState()));
        out.status = st;
        out.message = why;
        m.ended = true;
        break;
      }
      if (t >= t_end || Impl::same_time(t, t_end)) break;
      const double report = std::min(m.sample_time(m.next_sample), t_end);
      double scheduled = rider ? std::min(m.control_time(m.next_control), t_end) : t_end;
      scheduled = std::max(scheduled, t);
      const SimTK::Integrator::SuccessfulStepStatus status = integ.stepTo(report, scheduled);
      if (status == SimTK::Integrator::EndOfSimulation && integ.getTerminationReason() != SimTK::Integrator::ReachedFinalTime) {
        out.status = SimStatus::integrator_failure;
        out.message = std::string("integrator stopped: ") + SimTK::Integrator::getTerminationReasonString(integ.getTerminationReason());
        m.ended = true;
        break;
      }
    }
  } catch (const std::exception& e) {
    out.status = SimStatus::integrator_failure;
    out.message = std::string("integrator failure at t = ") + std::to_string(integ.getTime()) + " s: " + e.what();
    m.ended = true;
  }
  out.t_end = integ.getTime();
  return out;
}

double RealisticSimulator::time() const { return impl_->integ->getTime(); }
const SimTK::State& RealisticSimulator::state() const { return impl_->integ->getState(); }

IntegratorStats RealisticSimulator::stats() const { return detail::integrator_stats(*impl_->integ, impl_->reinits); }

}  // namespace moto::sim
