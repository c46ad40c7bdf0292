#include "moto/engines/simbody_run.hpp"

#include <cmath>
#include <stdexcept>

#include "moto/estimator/jourdain.hpp"
#include "moto/estimator/state_scales.hpp"
#include "moto/reference_sim/initial_state.hpp"
#include "moto/reference_sim/plant.hpp"
#include "moto/reference_sim/plant_sensors.hpp"
#include "moto/reference_sim/simulator.hpp"
#include "scenario_run_support.hpp"

namespace moto::engines {

namespace {
rider::TruthRow row_of(const sim::Plant& plant, const sim::Sample& smp) {
  rider::TruthRow r;
  r.t = smp.t;
  r.X = smp.X.head<ix::n>();
  r.x = smp.X(ifull::x);
  r.y = smp.X(ifull::y);
  r.u = smp.u;
  const SimTK::State st = plant.make_state(r.X, smp.u, smp.pose);
  const auto c = plant.contacts(st);
  for (int w = 0; w < 2; ++w) {
    r.Fz[w] = c[w].Fz;
    r.kappa[w] = c[w].kappa;
    r.beta[w] = c[w].beta;
    r.gamma[w] = c[w].gamma;
  }
  return r;
}
}  // namespace

SimbodyRun run_simbody(const rider::Scenario& s, const SimbodyRunOptions& opt) {
  const ModelConfig cfg;  // the matched plant: corrected profile, exact contact, body speeds
  sim::Plant plant(s.vehicle, cfg);
  sim::SimulatorOptions so;
  so.accuracy = opt.accuracy;
  so.sample_period = 1.0 / s.sample_rate;
  so.control_period = 1.0 / s.sample_rate;
  sim::Simulator simulator(plant, so);
  const FullState Z0 = rider::initial_state(s, cfg);
  detail::ScenarioPolicy sp = detail::scenario_policy(s, cfg, Z0);
  InputPolicy& policy = sp.policy;
  simulator.initialize(Z0, sp.u0);
  const sim::Rider rider = [&](double t, const FullState& Z, const Input&) { return policy(t, Z); };

  SimbodyRun out;
  out.status.engine = "simbody";
  std::vector<sim::PlantPose> poses;  // per row, to rebuild the state with the applied input
  // Run in chunks of one sample so that a fall stops the run at the first sample beyond the limit.
  const long n = std::lround(s.duration * s.sample_rate);
  try {
    std::vector<sim::Sample> first = simulator.run(0.0, rider);
    for (const auto& smp : first) {
      out.rows.push_back(row_of(plant, smp));
      out.Z.push_back(smp.X);
      poses.push_back(smp.pose);
    }
    for (long k = 1; k <= n; ++k) {
      const double t = static_cast<double>(k) / s.sample_rate;
      for (const auto& smp : simulator.run(t, rider)) {
        out.rows.push_back(row_of(plant, smp));
        out.Z.push_back(smp.X);
        poses.push_back(smp.pose);
      }
      if (!out.Z.empty() && std::abs(out.Z.back()(ix::phi)) > s.fall_roll) {
        out.status.status = SimStatus::fall;
        out.status.message = "fall: |phi| exceeded the limit at t = " + std::to_string(out.rows.back().t) + " s";
        break;
      }
      if (!out.Z.back().allFinite()) {
        out.status.status = SimStatus::integrator_failure;
        out.status.message = "non-finite state at t = " + std::to_string(out.rows.back().t) + " s";
        break;
      }
    }
  } catch (const std::exception& e) {
    out.status.status = SimStatus::integrator_failure;
    out.status.message = std::string("Simbody integrator failure: ") + e.what();
  }
  detail::shift_inputs_to_applied(out.rows, out.Z, out.status.status, policy);
  // Measurements and dX/dt after the shift, so that the accelerations see u_k (applied from t_k
  // on). Both come from the same state rebuilt from the row (X, pose): the integrator's state at
  // t_k to round-off (the speed map is orthogonal), now holding u_k.
  out.X_dot.reserve(out.rows.size());
  if (opt.sensors) out.y.reserve(out.rows.size());
  for (std::size_t k = 0; k < out.rows.size(); ++k) {
    const SimTK::State st = plant.make_state(out.rows[k].X, out.rows[k].u, poses[k]);
    out.X_dot.push_back(plant.x_dot(st));
    if (opt.sensors) out.y.push_back(sim::measure(plant, st, *opt.sensors));
  }
  const sim::IntegratorStats st = simulator.stats();
  out.steps_taken = st.steps_taken;
  out.realizations = st.realizations;
  detail::finish_status(out.status, out.rows);
  return out;
}

FullState trajectory_scales(const VehicleParams& p, double V) {
  FullState s;
  s.head<ix::n>() = nominal_scales(p, V);  // the 14 states (state_scales.hpp)
  s(ifull::x) = s(ifull::y) = V * 1.0;     // distance run in 1 s
  return s;
}

TrajectoryCheck compare_trajectories(const std::vector<double>& t, const std::vector<FullState>& a,
                                     const std::vector<FullState>& b, const FullState& scale) {
  if (a.size() != b.size() || a.size() != t.size())
    throw std::invalid_argument("compare_trajectories: the two runs have different numbers of samples (" +
                                std::to_string(a.size()) + " vs " + std::to_string(b.size()) + ")");
  TrajectoryCheck c;
  c.samples = a.size();
  for (size_t k = 0; k < a.size(); ++k)
    for (int i = 0; i < ifull::n; ++i) {
      const double e = std::abs(a[k](i) - b[k](i)) / scale(i);
      if (e > c.max_rel_error || !std::isfinite(e)) {
        c.max_rel_error = std::isfinite(e) ? e : INFINITY;
        c.worst_state = i;
        c.worst_time = t[k];
      }
    }
  return c;
}

}  // namespace moto::engines
