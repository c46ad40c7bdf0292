// Stepping loop around a Simbody integrator: control instants are scheduled events (the
// integrator lands on them exactly, the inputs change in the advanced state, the integrator is
// reinitialized), sample instants are report times (interpolated). spec 9: the first stepTo after
// initialize may return without stepping, so everything is driven by a loop on the time reached.
#include "moto/reference_sim/simulator.hpp"

#include "simtk_support.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace moto::sim {

const char* to_string(IntegratorKind k) {
  switch (k) {
    case IntegratorKind::runge_kutta_merson: return "rk_merson";
    case IntegratorKind::runge_kutta_feldberg: return "rk_feldberg";
    case IntegratorKind::runge_kutta_3: return "rk3";
    case IntegratorKind::cpodes: return "cpodes";
  }
  return "?";
}

IntegratorKind parse_integrator_kind(const std::string& s) {
  for (IntegratorKind k : {IntegratorKind::runge_kutta_merson, IntegratorKind::runge_kutta_feldberg,
                           IntegratorKind::runge_kutta_3, IntegratorKind::cpodes})
    if (s == to_string(k)) return k;
  throw std::invalid_argument("unknown integrator '" + s + "' (allowed: rk_merson, rk_feldberg, rk3, cpodes)");
}

struct Simulator::Impl {
  const Plant* plant;
  SimulatorOptions opt;
  std::unique_ptr<SimTK::Integrator> integ;
  double t0 = 0.0;
  long next_sample = 0;   // index k of the next sample instant t0 + k Ts
  long next_control = 0;  // index k of the next control instant t0 + k Tc
  long reinits = 0;
  bool initialized = false;

  Impl(const Plant& p, const SimulatorOptions& o) : plant(&p), opt(o) {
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
  }

  double sample_time(long k) const { return t0 + static_cast<double>(k) * opt.sample_period; }
  double control_time(long k) const { return t0 + static_cast<double>(k) * opt.control_period; }
  static bool same_time(double a, double b) { return std::abs(a - b) <= 1e-12 * std::max(1.0, std::abs(b)); }

  Sample sample_of(const SimTK::State& s) const {
    return {s.getTime(), plant->get_full(s), plant->get_inputs(s), plant->get_pose(s)};
  }
};

Simulator::Simulator(const Plant& plant, const SimulatorOptions& opt) : impl_(std::make_unique<Impl>(plant, opt)) {}
Simulator::~Simulator() = default;

void Simulator::initialize(const FullState& Z0, const Input& u0, double t0, const PlantPose& pose) {
  PlantPose p = pose;
  p.x = Z0[ifull::x];
  p.y = Z0[ifull::y];
  SimTK::State s = impl_->plant->make_state(Z0.head<ix::n>(), u0, p);
  s.setTime(t0);
  impl_->t0 = t0;
  impl_->next_sample = 0;
  impl_->next_control = 0;
  impl_->reinits = 0;
  impl_->integ->initialize(s);
  impl_->integ->resetAllStatistics();
  impl_->initialized = true;
}

std::vector<Sample> Simulator::run(double t_end, const Rider& rider) {
  Impl& m = *impl_;
  if (!m.initialized) throw std::logic_error("Simulator::run before initialize");
  SimTK::Integrator& integ = *m.integ;
  std::vector<Sample> out;
  // Grids already passed (e.g. a previous run without rider): start from the first instants >= now.
  const double t_start = integ.getTime();
  while (m.control_time(m.next_control) < t_start && !Impl::same_time(m.control_time(m.next_control), t_start))
    ++m.next_control;
  while (m.sample_time(m.next_sample) < t_start && !Impl::same_time(m.sample_time(m.next_sample), t_start))
    ++m.next_sample;
  for (;;) {
    const double t = integ.getTime();
    // Control instant reached exactly (advanced state is at t): apply the rider's new inputs.
    if (rider && Impl::same_time(integ.getAdvancedTime(), m.control_time(m.next_control)) &&
        Impl::same_time(t, m.control_time(m.next_control)) && t < t_end && !Impl::same_time(t, t_end)) {
      SimTK::State& s = integ.updAdvancedState();
      const Input u_now = m.plant->get_inputs(s);
      const Input u_new = rider(t, m.plant->get_full(s), u_now);
      if (u_new != u_now) {
        m.plant->set_inputs(s, u_new);
        integ.reinitialize(SimTK::Stage::Dynamics, false);  // inputs invalidate Dynamics
        ++m.reinits;
      }
      ++m.next_control;
    }
    // Sample instant reached (report times are the sample instants, so at most one per pass;
    // the state may be interpolated, which is what a sampled output is).
    const double ts = m.sample_time(m.next_sample);
    if ((ts <= t_end || Impl::same_time(ts, t_end)) && Impl::same_time(t, ts)) {
      out.push_back(m.sample_of(integ.getState()));
      ++m.next_sample;
    }
    if (t >= t_end || Impl::same_time(t, t_end)) break;
    const double report = std::min(m.sample_time(m.next_sample), t_end);
    // The integrator never advances past the next control instant nor past t_end, so after run()
    // the advanced state is at t_end exactly and a following run can apply a rider there.
    double scheduled = rider ? std::min(m.control_time(m.next_control), t_end) : t_end;
    scheduled = std::max(scheduled, t);
    integ.stepTo(report, scheduled);
  }
  return out;
}

double Simulator::time() const { return impl_->integ->getTime(); }
const SimTK::State& Simulator::state() const { return impl_->integ->getState(); }
const SimulatorOptions& Simulator::options() const { return impl_->opt; }

IntegratorStats Simulator::stats() const { return detail::integrator_stats(*impl_->integ, impl_->reinits); }

}  // namespace moto::sim
