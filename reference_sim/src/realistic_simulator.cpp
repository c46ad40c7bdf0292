// Stepping loop of the realistic plant: the shared loop of sampled_loop.hpp (control instants are
// scheduled events, samples are report times), returning after every internal step so that the
// fall / failure end conditions are checked after each one; a fall is then localized within the
// step it happened on (fall_instant.hpp); the internal step capped at a third of the control period
// (moto/reference_sim/realistic_integration.hpp).
#include "moto/simbody/realistic_simulator.hpp"

#include <cmath>
#include <optional>
#include <stdexcept>

#include "moto/estimator/units.hpp"
#include "moto/reference_sim/realistic_integration.hpp"
#include "contact_summary.hpp"
#include "fall_instant.hpp"
#include "sampled_loop.hpp"

namespace moto::sim {

struct RealisticSimulator::Impl {
  const RealisticPlant* plant;
  detail::SampledLoop loop;
  bool initialized = false, ended = false, fall_checks = true;
  double psi_last = 0.0, psi_offset = 0.0;  // [rad] unwrapping of psi
  detail::StepStart last_return;  // the state of the loop's last return without an end condition
  Input last_u = Input::Zero();   // [N m] the inputs there: the step's after it (they change at control instants only)
  std::optional<SimTK::State> fall_state;  // a fall's localized final state (time() and state() after it)

  Impl(const RealisticPlant& p, const SimulatorOptions& o)
      : plant(&p), loop(p.system(), realistic_integrator_options(o), true) {}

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
    RealisticSample r;  // evaluated in the order of the members
    r.t = s.getTime();
    r.Z = full(s);
    r.u = plant->get_inputs(s);
    r.extra = plant->get_extras(s);
    const std::array<RealisticContact, 2> c = plant->contacts(s);
    for (int w = 0; w < 2; ++w) {  // front, rear
      r.contact[w] = detail::summary_of(c[w]);
      r.contact[w].road_factor = c[w].road_factor;
    }
    return r;
  }

  /// Empty when the state is fine, else the reason of a fall (status fall) or a failure.
  std::string end_condition(const SimTK::State& s, SimStatus& status) const {
    for (int i = 0; i < s.getNY(); ++i)
      if (!std::isfinite(s.getY()[i])) {
        status = SimStatus::integrator_failure;
        return "non-finite state at t = " + std::to_string(s.getTime()) + " s";
      }
    if (!fall_checks) return {};
    const double phi = plant->roll(s);  // [rad] get_X's, without the rest of X
    if (std::abs(phi) > plant->params().fall_roll) {
      status = SimStatus::fall;
      return "roll angle " + std::to_string(phi * units::kRadToDeg) + " deg beyond the fall limit at t = " +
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

  /// Whether the fall condition of end_condition holds at s.
  bool falls(const SimTK::State& s) const {
    SimStatus st = SimStatus::completed;
    return !end_condition(s, st).empty() && st == SimStatus::fall;
  }

  /// The hooks of one run: rider on the unwrapped state, samples into out, end conditions.
  detail::LoopHooks hooks(const Rider& rider, RealisticRun& out) {
    detail::LoopHooks h;
    if (rider)
      h.control = [this, &rider](double t, SimTK::State& s) {
        const Input u_now = plant->get_inputs(s);
        const Input u_new = rider(t, full(s), u_now);
        if (u_new == u_now) return false;
        plant->set_inputs(s, u_new);
        return true;
      };
    h.sample = [this, &out](const SimTK::State& s) { out.samples.push_back(sample_of(s)); };
    h.stop = [this, &out](const SimTK::State& s) {
      SimStatus st = SimStatus::completed;
      std::string why = end_condition(s, st);
      if (why.empty()) {
        if (fall_checks) {  // the start of the next step, for the localization of a fall on it
          last_return.t = s.getTime();
          last_return.y = s.getY();
          last_return.valid = true;
          last_u = plant->get_inputs(s);  // after this instant's control hook: the next step's inputs
        } else {
          last_return.valid = false;  // no bracket across a stretch without checks
        }
        return false;
      }
      // A fall: the first instant of the step on which it holds (docs/simbody.md sec. 5), else s.
      const SimTK::State end = st == SimStatus::fall
                                   ? detail::localize_in_step(
                                         plant->system(), last_return, s,
                                         [this](const SimTK::State& x) { return falls(x); },
                                         // s may carry the inputs of a control instant that ended the step
                                         [this](SimTK::State& x) { plant->set_inputs(x, last_u); })
                                   : s;
      if (st == SimStatus::fall) why = end_condition(end, st);  // the message at the localized instant
      // A sample after the fall instant (the sample instant that ended the step) is not the run's.
      while (!out.samples.empty() && out.samples.back().t > end.getTime()) out.samples.pop_back();
      // The final state is kept as a sample (unless it is the sample just recorded).
      if (out.samples.empty() || out.samples.back().t < end.getTime()) out.samples.push_back(sample_of(end));
      out.status = st;
      out.message = why;
      out.t_end = end.getTime();
      if (st == SimStatus::fall) fall_state = end;
      return true;
    };
    return h;
  }
};

RealisticSimulator::RealisticSimulator(const RealisticPlant& plant, const SimulatorOptions& opt)
    : impl_(std::make_unique<Impl>(plant, opt)) {}
RealisticSimulator::~RealisticSimulator() = default;

void RealisticSimulator::set_fall_checks(bool on) {
  impl_->fall_checks = on;
  impl_->last_return.valid = false;
}

void RealisticSimulator::initialize(const FullState& Z0, const Input& u0, const RealisticPose& pose, double t0) {
  RealisticPose p = pose;
  p.x = Z0[ifull::x];
  p.y = Z0[ifull::y];
  SimTK::State s = impl_->plant->make_state(Z0.head<ix::n>(), u0, p);
  s.setTime(t0);
  Impl& m = *impl_;
  m.ended = false;
  m.last_return.valid = false;
  m.fall_state.reset();
  // get_X reports psi in (-pi, pi]; the offset restores the continuous Z0 psi.
  m.psi_last = std::remainder(Z0[ix::psi], 2 * SimTK::Pi);
  m.psi_offset = Z0[ix::psi] - m.psi_last;
  m.loop.initialize(s);
  m.initialized = true;
}

RealisticRun RealisticSimulator::run(double t_end, const Rider& rider) {
  Impl& m = *impl_;
  if (!m.initialized) throw std::logic_error("RealisticSimulator::run before initialize");
  const SimTK::Integrator& integ = m.loop.integrator();
  RealisticRun out;
  if (m.ended) {
    out.status = SimStatus::integrator_failure;
    out.message = "run already ended";
    out.t_end = time();
    return out;
  }
  try {
    const detail::LoopEnd end = m.loop.run(t_end, m.hooks(rider, out));
    if (end == detail::LoopEnd::integrator_ended) {
      out.status = SimStatus::integrator_failure;
      out.message = std::string("integrator stopped: ") +
                    SimTK::Integrator::getTerminationReasonString(integ.getTerminationReason());
    }
    m.ended = end != detail::LoopEnd::reached_t_end;
    if (end == detail::LoopEnd::stopped) return out;  // t_end: the stop hook's (a fall's localized instant)
  } catch (const detail::BudgetExceeded& e) {  // the message names the budget and its option
    out.status = SimStatus::integrator_failure;
    out.message = e.what();
    m.ended = true;
  } catch (const std::exception& e) {
    out.status = SimStatus::integrator_failure;
    out.message = std::string("integrator failure at t = ") + std::to_string(integ.getTime()) + " s: " + e.what();
    m.ended = true;
  }
  out.t_end = integ.getTime();
  return out;
}

double RealisticSimulator::time() const { return state().getTime(); }
const SimTK::State& RealisticSimulator::state() const {
  return impl_->fall_state ? *impl_->fall_state : impl_->loop.integrator().getState();
}
IntegratorStats RealisticSimulator::stats() const { return impl_->loop.stats(); }

void RealisticSimulator::switch_integration(double accuracy, double max_step) {
  SimulatorOptions o = impl_->loop.options();
  o.accuracy = accuracy;
  o.max_step = max_step;
  impl_->loop.switch_integrator(realistic_integrator_options(o));
}

}  // namespace moto::sim
