// Localization of the fall instant within a step (fall_instant.hpp).
#include "fall_instant.hpp"

namespace moto::sim::detail {

namespace {
/// dY/dt of s: s realized to Acceleration.
SimTK::Vector ydot_at(const SimTK::MultibodySystem& system, SimTK::State& s) {
  system.realize(s, SimTK::Stage::Acceleration);
  return s.getYDot();
}
}  // namespace

SimTK::State localize_in_step(const SimTK::MultibodySystem& system, const StepStart& start,
                              const SimTK::State& end, const std::function<bool(const SimTK::State&)>& holds,
                              const std::function<void(SimTK::State&)>& step_inputs, double tol) {
  const double t0 = start.t, t1 = end.getTime();
  if (!start.valid || !(t0 < t1)) return end;
  SimTK::State base = end;  // the discrete state of the step: end's, with the step's inputs
  step_inputs(base);
  SimTK::State s = base;
  s.updY() = start.y;
  s.updTime() = t0;
  const SimTK::Vector y0 = start.y, yd0 = ydot_at(system, s);  // [Y], [dY/dt] at t0
  s = base;
  const SimTK::Vector y1 = end.getY(), yd1 = ydot_at(system, s);  // at t1
  const double h = t1 - t0;                                        // [s]
  // Cubic Hermite on [t0, t1] with theta = (t - t0) / h (Simbody's interpolateOrder3).
  auto at = [&](double t) {
    const double th = (t - t0) / h, th2 = th * th, th3 = th2 * th;
    const double h00 = 2 * th3 - 3 * th2 + 1, h10 = th3 - 2 * th2 + th, h01 = -2 * th3 + 3 * th2, h11 = th3 - th2;
    SimTK::State m = base;
    m.updY() = h00 * y0 + (h10 * h) * yd0 + h01 * y1 + (h11 * h) * yd1;
    m.updTime() = t;
    system.realize(m, SimTK::Stage::Time);
    system.getMatterSubsystem().normalizeQuaternions(m);  // the rear body's Free mobilizer
    return m;
  };
  double lo = t0, hi = t1;  // holds is false at lo, true at hi
  SimTK::State s_hi = base;
  while (hi - lo > tol) {
    const double mid = 0.5 * (lo + hi);
    SimTK::State m = at(mid);
    if (holds(m)) {
      hi = mid;
      s_hi = std::move(m);
    } else {
      lo = mid;
    }
  }
  return s_hi;
}

}  // namespace moto::sim::detail
