// The matched plant (matched_plant.hpp): chunks of one sample so that a fall stops the run at the
// first sample beyond the limit; each sample is completed with u_k by SampledRider.
#include "moto/runs/matched_plant.hpp"

#include <array>
#include <cmath>
#include <string>
#include <utility>

#include "moto/reference_sim/matched_simulation.hpp"
#include "sampled_rider.hpp"

namespace moto::runs {

namespace {

/// Completes sample `smp` with u: one Simbody state at (X_k, u_k, pose_k), the integrator's state
/// at t_k to round-off (the speed map is orthogonal), for the contacts and the measurements.
void complete(const sim::MatchedSimulation& sim, const SensorSet* sensors, Sample& smp, const sim::PlantPose& pose,
              const Input& u) {
  smp.u = u;
  sim::PlantProbe probe = sim.probe(smp.X(), u, pose, sensors);
  const std::array<sim::ContactSummary, 2>& c = probe.contacts;
  smp.extras.resize(icontact::n);
  for (int w = 0; w < 2; ++w) {  // front, rear
    smp.extras(icontact::F_fz + w) = c[w].Fz;
    smp.extras(icontact::kappa_f + w) = c[w].kappa;
    smp.extras(icontact::beta_f + w) = c[w].beta;
    smp.extras(icontact::gamma_f + w) = c[w].gamma;
  }
  if (sensors) smp.y = std::move(probe.y);
}

/// The end condition after a chunk: fall beyond fall_roll, or a non-finite state.
bool ended(const rider::Scenario& s, const Sample& last, RunStatus& st) {
  if (std::abs(last.Z(ix::phi)) > s.fall_roll) {
    st.status = SimStatus::fall;
    st.message = "fall: |phi| exceeded the limit at t = " + std::to_string(last.t) + " s";
    return true;
  }
  if (!last.Z.allFinite()) {
    st.status = SimStatus::integrator_failure;
    st.message = "non-finite state at t = " + std::to_string(last.t) + " s";
    return true;
  }
  return false;
}

}  // namespace

RunRecord MatchedPlant::run(const rider::Scenario& s, const RunOptions& opt) const {
  const ModelConfig cfg;  // the matched plant: corrected profile, exact contact, body speeds
  sim::MatchedSimulation simulator(s.vehicle, cfg, detail::simulator_options(s, settings_.accuracy, opt));
  RunRecord r;
  r.plant = PlantKind::matched;
  if (opt.sensors) r.sensors = *opt.sensors;
  r.extra_columns = contact_columns();
  r.status.engine = "simbody";
  sim::PlantPose pose;  // of the pending sample
  const FullState Z0 = rider::initial_state(s, cfg);
  detail::SampledRider sr(s, cfg, Z0, [&](const Input& u) { complete(simulator, opt.sensors, r.samples.back(), pose, u); });
  simulator.initialize(Z0, sr.u0());
  const sim::Rider rider = sr.rider();
  auto take = [&](const std::vector<sim::Sample>& chunk) {
    for (const sim::Sample& smp : chunk) {
      Sample& x = r.samples.emplace_back();
      x.t = smp.t;
      x.Z = smp.X;
      x.u = smp.u;  // the input in force until the rider's call at t_k completes the sample
      pose = smp.pose;
      sr.expect(smp.t, smp.X);
    }
  };
  const long n = std::lround(s.duration * s.sample_rate);
  try {
    take(simulator.run(0.0, rider));
    for (long k = 1; k <= n; ++k) {
      take(simulator.run(static_cast<double>(k) / s.sample_rate, rider));
      if (!r.samples.empty() && ended(s, r.samples.back(), r.status)) break;
    }
  } catch (const std::exception& e) {
    r.status.status = SimStatus::integrator_failure;
    r.status.message = std::string("Simbody integrator failure: ") + e.what();
  }
  if (!r.samples.empty()) sr.finish(r.status.status, r.samples.back().u);
  const sim::IntegratorStats st = simulator.stats();
  r.steps_taken = st.steps_taken;
  r.realizations = st.realizations;
  detail::finish_status(r, 0.0);
  return r;
}

}  // namespace moto::runs
