// One draw of a campaign: moto/campaign/runner.hpp, docs/campaigns.md "What a draw is".
#include <cmath>
#include <memory>

#include "moto/bridge/channel_sets.hpp"
#include "moto/bridge/estimation_run.hpp"
#include "moto/bridge/sensor_noise.hpp"
#include "moto/campaign/perturb.hpp"
#include "moto/campaign/runner.hpp"
#include "moto/campaign/sampling.hpp"
#include "danger_scoring.hpp"
#include "moto/estimator/observer/kalman_observer.hpp"
#include "moto/estimator/state_scales.hpp"
#include "moto/runs/plant.hpp"
#ifdef MOTO_HAVE_SIMBODY
#include "moto/runs/realistic_plant.hpp"
#endif

namespace moto::campaign {

runs::RunRecord run_drawn_plant(const Setup& su, runs::PlantKind kind, const rider::Scenario& s, const Draw& d,
                                const SensorSet& merged) {
  runs::RunOptions ro;
  ro.sensors = &merged;
#ifdef MOTO_HAVE_SIMBODY
  if (kind == runs::PlantKind::realistic) {
    runs::RealisticSettings r;
    r.settle_time = runs::kRealisticSettleTime;
    sim::RealisticParams p = runs::realistic_params_for(s, r);
    perturb_realistic(su.campaign, d.values, p);
    r.params = &p;
    rider::Scenario on_road = s;  // the drawn road friction: only this plant models the road
    perturb_road(su.campaign, d.values, on_road.road);
    return runs::RealisticPlant(r).run(on_road, ro);
  }
#else
  static_cast<void>(su);  // the drawn plant data act on the realistic plant only
  static_cast<void>(d);
#endif
  return runs::make_plant(kind)->run(s, ro);
}

namespace {

/// Per state [static error, RMSE, peak error] in the state's unit.
nlohmann::json state_metrics(const bridge::EstimationResult& e) {
  nlohmann::json st = nlohmann::json::object();
  for (int i = 0; i < ix::n; ++i) {
    const bridge::ErrorMetrics& m = e.metrics[i];
    st[kStateNames[i]] = {m.static_error, m.rmse, m.peak_error};
  }
  return st;
}

/// rec without its final samples off the sample grid: a fall ends the plant's log between two
/// samples (run_record.hpp), and the discrete-time observers (Kalman filters, augmented ones)
/// step on the grid only, to their own jitter bound (kalman_observer.hpp, kRelJitter).
runs::RunRecord on_sample_grid(const runs::RunRecord& rec, double rate_hz) {
  runs::RunRecord r = rec;
  const double dt = 1.0 / rate_hz;  // [s]
  while (r.samples.size() > 2 &&
         !(std::abs(r.samples.back().t - r.samples[r.samples.size() - 2].t - dt) <= obs::EkfObserver::kRelJitter * dt))
    r.samples.pop_back();
  return r;
}

/// Every setting of the campaign over one plant record of scenario `nominal` drawn as `drawn`, as
/// the paper suite runs a setting (bridge/suite/src/paper_suite.cpp, run_setting): the table's
/// observer, the paper set noise-free, the IMU set with the drawn noise and biases, one noise
/// realisation shared by every IMU setting of the run (label ".../imu"); on a danger scenario the
/// run's event truth and each setting's warnings (danger_scoring.hpp).
void run_settings(const Setup& su, const rider::Scenario& nominal, const rider::Scenario& drawn,
                  const runs::RunRecord& plant_rec, const Draw& d, const SensorSet& imu_true, nlohmann::json& run,
                  nlohmann::json& out) {
  const runs::RunRecord rec = on_sample_grid(plant_rec, nominal.sample_rate);
  const std::vector<Eigen::VectorXd> y = runs::measurements(rec);
  const int m_paper = su.paper_set.size();
  const auto y_paper = bridge::channel_slice(y, 0, m_paper);
  const auto y_imu = bridge::channel_slice(y, m_paper, imu_true.size());
  // The observer knows the nominal scenario only: initial estimate and scales at the nominal speed.
  const State X0 = obs::paper_initial_estimate(nominal.nominal_vehicle, nominal.speed);  // sec. 5
  const State scales = nominal_scales(nominal.nominal_vehicle, nominal.speed);
  const double window = std::min(nominal.estimation.final_window, rec.samples.back().t - rec.samples.front().t);
  std::unique_ptr<detail::DangerScoring> danger;
  if (nominal.danger.present) {
    danger = std::make_unique<detail::DangerScoring>(su, nominal, drawn, plant_rec);  // truth: the whole log
    run["danger"] = danger->truth();
  }
  for (const std::string& setting : su.campaign.settings) {
    const bool imu = uses_imu(setting);
    const std::string label = run["scenario"].get<std::string>() + "/" + run["plant"].get<std::string>() + "/" +
                              (imu ? std::string("imu") : setting);
    const std::uint64_t seed = bridge::seed_from_label(label, d.noise_seed);
    bridge::SensorNoise noise(imu ? imu_true : su.paper_set, nominal.sample_rate, seed, /*enabled=*/imu);
    const bridge::RideSensors ride{&imu_true, nominal.sample_rate, seed};  // a standstill calibration's (sec. 11.9)
    auto ob = make_observer(su, nominal, setting, X0, ride);
    const auto e = bridge::run_estimation(rec, imu ? y_imu : y_paper, *ob, noise, X0, window, scales);
    nlohmann::json r = run;
    r["setting"] = setting;
    r["states"] = state_metrics(e);
    if (danger) r["detection"] = danger->detection(e);
    out.push_back(r);
  }
}

}  // namespace

nlohmann::json run_draw(const Setup& su, std::uint64_t index) {
  const io::Campaign& c = su.campaign;
  const Draw d = make_draw(c, index);
  nlohmann::json j;
  j["campaign"] = c.name;
  j["campaign_hash"] = c.hash;
  j["draw"] = index;
  nlohmann::json par = nlohmann::json::object();
  for (std::size_t i = 0; i < c.parameters.size(); ++i) par[c.parameters[i].name] = d.values[i];
  j["parameters"] = par;
  nlohmann::json out = nlohmann::json::array();
  for (const rider::Scenario& nominal : su.scenarios) {
    for (runs::PlantKind kind : su.plants) {
      rider::Scenario s = nominal;  // each plant run perturbs the nominal scenario and sensor set
      SensorSet imu_true = su.imu_set;
      nlohmann::json run = {{"scenario", s.name}, {"plant", runs::to_string(kind)}};
      try {
        perturb_scenario(c, d.values, s);
        perturb_sensors(c, d.values, imu_true);
        const SensorSet merged = bridge::merged_sensor_set(su.paper_set, imu_true);
        const runs::RunRecord rec = run_drawn_plant(su, kind, s, d, merged);
        if (rec.samples.size() < 2) throw std::runtime_error("the plant run has fewer than 2 samples (" + rec.status.message + ")");
        run["status"] = to_string(rec.status.status);
        run["t_end"] = rec.status.t_end;
        run_settings(su, nominal, s, rec, d, imu_true, run, out);
      } catch (const std::exception& e) {
        run["error"] = e.what();
        out.push_back(run);
      }
    }
  }
  j["runs"] = out;
  return j;
}

}  // namespace moto::campaign
