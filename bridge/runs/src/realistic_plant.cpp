// The realistic plant (realistic_plant.hpp): the loop of the matched plant (chunks of one sample,
// samples completed with u_k by SampledRider) with the realistic simulator's own end conditions
// and the optional settling before the log.
#include "moto/runs/realistic_plant.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

#include "moto/io/input_error.hpp"
#include "moto/io/realistic_params_loader.hpp"  // sim::load_realistic_params
#include "moto/runs/realistic_drive_torque.hpp"
#include "moto/runs/realistic_params_path.hpp"
#include "moto/reference_sim/realistic_simulation.hpp"
#include "sampled_rider.hpp"

namespace moto::runs {

namespace {

/// The extras of a simulator sample: contact columns, then pitch, heave, suspension travel.
Eigen::VectorXd realistic_extras(const sim::RealisticSample& smp) {
  Eigen::VectorXd e(icontact::n + 7);
  for (int w = 0; w < 2; ++w) {  // front, rear
    e(icontact::F_fz + w) = smp.contact[w].Fz;
    e(icontact::kappa_f + w) = smp.contact[w].kappa;
    e(icontact::beta_f + w) = smp.contact[w].beta;
    e(icontact::gamma_f + w) = smp.contact[w].gamma;
  }
  const sim::RealisticExtras& x = smp.extra;
  e.segment<5>(icontact::n) << x.pitch, x.heave_Gr, x.fork_travel, x.arm_angle, x.arm_travel;
  e.tail<2>() << smp.contact[0].road_factor, smp.contact[1].road_factor;  // road friction under each tyre
  return e;
}

/// A record sample of a simulator sample, t on the log's clock (t_sim - t_log0), u the sampled one.
Sample sample_of(const sim::RealisticSample& smp, double t_log0) {
  Sample x;
  x.t = smp.t - t_log0;
  x.Z = smp.Z;
  x.u = smp.u;
  x.extras = realistic_extras(smp);
  return x;
}

/// Checks the settling request and returns its sample count (on the sample grid).
long settle_samples(const rider::Scenario& s, double settle_time) {
  if (!(settle_time >= 0.0) || !std::isfinite(settle_time))
    throw std::invalid_argument("realistic plant: settle_time must be >= 0 s, got " + std::to_string(settle_time));
  if (settle_time > 0.0 && s.type == rider::ManoeuvreType::replay)
    throw std::invalid_argument(
        "realistic plant: settle_time > 0 with a replay scenario; allowed: 0 (a replay is time-indexed)");
  return std::lround(settle_time * s.sample_rate);
}

}  // namespace

sim::RoadFriction road_friction_for(const rider::Scenario& s) {
  sim::RoadFriction f;
  f.base = s.road.friction;
  f.transition = s.road.transition;
  for (const rider::RoadPatchSpec& p : s.road.patches) f.patches.push_back({p.start, p.end, p.friction});
  if (!s.road.is_nominal() && s.type != rider::ManoeuvreType::replay)
    f.station = rider::station_function(rider::rider_target(s).path);  // a replay: station = x
  return f;
}

const std::vector<Column>& realistic_columns() {
  static const std::vector<Column> c = [] {
    std::vector<Column> v = contact_columns();
    v.insert(v.end(), {{"pitch", "rad"}, {"heave", "m"}, {"fork_travel", "m"}, {"swing_arm_angle", "rad"},
                       {"swing_arm_travel", "m"}, {"road_mu_f", "-"}, {"road_mu_r", "-"}});
    return v;
  }();
  return c;
}

sim::RealisticParams realistic_params_for(const rider::Scenario& s, const RealisticSettings& settings) {
  const std::string vehicle_file = s.vehicle_file.empty() ? s.vehicle.source_file : s.vehicle_file;
  // The realistic plant's toroidal tyres come from its companion file; a crown on the vehicle would be
  // dropped (sim::require_no_vehicle_crown is the library's backstop): refused as an input error.
  for (const auto& [key, w] : {std::pair<const char*, const WheelParams*>{"front_wheel.crown_radius", &s.vehicle.front_wheel},
                               std::pair<const char*, const WheelParams*>{"rear_wheel.crown_radius", &s.vehicle.rear_wheel}}) {
    if (w->crown_radius == 0.0) continue;
    std::ostringstream os;
    os << w->crown_radius
       << " m; the realistic plant takes its tyres from its companion file (front_tyre / rear_tyre.crown_radius, "
          "docs/realistic_plant.md): leave it out (0)";
    throw InputError(vehicle_file, key, os.str());
  }
  return sim::load_realistic_params(realistic_params_path(s, settings.realistic_params_file), s.vehicle);
}

RunRecord RealisticPlant::run(const rider::Scenario& s_in, const RunOptions& opt) const {
  sim::RealisticParams p = settings_.params ? *settings_.params : realistic_params_for(s_in, settings_);
  p.fall_roll = s_in.fall_roll;
  // The solved start of the rider's speed integral (realistic_drive_torque.hpp); a replay has no rider.
  const bool solve = settings_.solved_speed_integral && s_in.type != rider::ManoeuvreType::replay;
  rider::Scenario solved;
  if (solve) {
    solved = s_in;
    solved.rider.speed_integral_start = realistic_speed_integral_start(s_in, p, settings_.config);
  }
  const rider::Scenario& s = solve ? solved : s_in;
  sim::RealisticConfig cfg = settings_.config;
  cfg.road = road_friction_for(s);
  const long n_settle = settle_samples(s, settings_.settle_time);  // samples run before the log
  // The settling's own integration (settle_accuracy, settle_max_step; by default looser than the log's,
  // moto/reference_sim/realistic_integration.hpp), switched to the logged one right after the sample at
  // the log's start; no switch when the two are the same or there is no settling.
  const RealisticSettings& g = settings_;
  const double settle_accuracy = g.settle_accuracy > 0.0 ? g.settle_accuracy : g.accuracy;
  const double settle_max_step = g.settle_max_step > 0.0 ? g.settle_max_step : g.max_step;
  const bool switch_at_log = n_settle > 0 && (settle_accuracy != g.accuracy || settle_max_step != g.max_step);
  sim::SimulatorOptions so = detail::simulator_options(s, switch_at_log ? settle_accuracy : g.accuracy, opt);
  so.max_step = switch_at_log ? settle_max_step : g.max_step;
  sim::RealisticSimulation simulator(p, cfg, so);
  const double t_settle = static_cast<double>(n_settle) / s.sample_rate;  // on the sample grid
  sim::RealisticStart start = simulator.straight_start(s.speed);
  start.Z(ifull::x) = -s.speed * t_settle;
  RunRecord r;
  r.plant = PlantKind::realistic;
  if (opt.sensors) r.sensors = *opt.sensors;
  r.extra_columns = realistic_columns();
  r.status.engine = "simbody-realistic";
  sim::RealisticPose pose;  // of the pending sample
  auto complete = [&](const Input& u) {
    Sample& x = r.samples.back();
    x.u = u;
    if (opt.sensors) x.y = simulator.measure(x.X(), u, pose, *opt.sensors);
  };
  // The rider reads Z in `body` speeds (the realistic X has the same meaning, get_X) and designs
  // on the default model, as on the matched plant.
  detail::SampledRider sr(s, ModelConfig{}, start.Z, complete);
  simulator.initialize(start.Z, sr.u0(), start.pose);
  const sim::Rider rider = sr.rider();
  // One sample per chunk: the chunk ends at the sample instant (or at the end condition), so the
  // simulator's state is the sample's and gives its full pose (pitch, heave, suspension).
  auto take = [&](const sim::RealisticRun& chunk, bool log) {
    if (chunk.samples.size() > 1)
      throw std::logic_error("realistic plant: a one-sample chunk returned " + std::to_string(chunk.samples.size()) +
                             " samples");
    for (const sim::RealisticSample& smp : chunk.samples) {
      if (!log) continue;  // settling: not logged
      r.samples.push_back(sample_of(smp, t_settle));
      pose = simulator.pose();
      sr.expect(smp.t, smp.Z);
    }
    if (chunk.status == SimStatus::completed) return true;
    r.status.status = chunk.status;
    r.status.message = chunk.message;
    return false;
  };
  const long n = std::lround(s.duration * s.sample_rate) + n_settle;
  try {
    if (take(simulator.run(0.0, rider), n_settle == 0))
      for (long k = 1; k <= n; ++k) {
        if (!take(simulator.run(static_cast<double>(k) / s.sample_rate, rider), k >= n_settle)) break;
        if (switch_at_log && k == n_settle) simulator.switch_integration(g.accuracy, g.max_step);  // the log's start
      }
  } catch (const std::logic_error&) {
    throw;
  } catch (const std::exception& e) {  // the simulator catches Simbody's own; this is the rider's or ours
    r.status.status = SimStatus::integrator_failure;
    r.status.message = std::string("realistic run failure: ") + e.what();
  }
  if (!r.samples.empty()) sr.finish(r.status.status, r.samples.back().u);
  if (r.samples.empty() && t_settle > 0.0 && r.status.status != SimStatus::completed)
    r.status.message += " (during the " + std::to_string(t_settle) + " s of settling, before the log)";
  const sim::IntegratorStats st = simulator.stats();
  r.steps_taken = st.steps_taken;
  r.realizations = st.realizations;
  detail::finish_status(r, simulator.time() - t_settle);
  return r;
}

RealisticSettings danger_truth_settings() {
  RealisticSettings st;
  st.settle_time = kRealisticSettleTime;
  st.accuracy = sim::kDangerTruthAccuracy;
  st.max_step = sim::kDangerTruthMaxStep;
  return st;
}

RunRecord realistic_record(const sim::RealisticRun& run) {
  RunRecord r;
  r.plant = PlantKind::realistic;
  r.extra_columns = realistic_columns();
  r.samples.reserve(run.samples.size());
  for (const sim::RealisticSample& smp : run.samples) r.samples.push_back(sample_of(smp, 0.0));
  r.status.status = run.status;
  r.status.message = run.message;
  r.status.engine = "simbody-realistic";
  detail::finish_status(r, run.t_end);
  return r;
}

}  // namespace moto::runs
