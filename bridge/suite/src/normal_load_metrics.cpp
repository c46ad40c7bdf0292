// Normal-load figures of one suite run (docs/observer.md sec. 12). See normal_load_metrics.hpp.
#include "normal_load_metrics.hpp"

#include <cmath>

#include "moto/estimator/observer/augmentation.hpp"
#include "moto/estimator/observer/normal_loads.hpp"
#ifdef MOTO_HAVE_SIMBODY
#include "moto/runs/realistic_plant.hpp"
#endif

namespace moto::suite {

namespace {

/// Lift and centre of pressure of the vehicle the observer runs on: the realistic plant has them
/// (its data file); the model's twins have none.
obs::AeroLoadParams aero_of(const rider::Scenario& s, const runs::RunRecord& rec) {
  obs::AeroLoadParams a;
#ifdef MOTO_HAVE_SIMBODY
  if (rec.plant == runs::PlantKind::realistic) {
    const sim::RealisticParams p = runs::realistic_params_for(s);
    a.lift_area = p.C_L * p.vehicle.A_v;
    a.x_cp = p.p_GroCp_Gr(0);
    a.h_cp = p.p_GroCp_Gr(2);
  }
#else
  (void)s;
  (void)rec;
#endif
  return a;
}

}  // namespace

void DisturbanceTap::restart(const State& X_hat_0) {
  inner_.reset(X_hat_0);
  resistance_.clear();
  d_.clear();
  s_.clear();
  alarm_.clear();
}

void DisturbanceTap::forward(const obs::SensorSample& s) {
  inner_.update(s);
  double sum = 0.0;
  Eigen::VectorXd d;
  if (const obs::DisturbanceStates* a = inner_.disturbance_states()) {  // the augmented Luenberger forms
    d = a->disturbances();
    sum = obs::resistance_moment(p_, a->augmentation(), d);
    if (a->nis_window() > 0) {  // the adaptive process noise (docs/observer.md sec. 11.2)
      floor_ = a->augmentation().adaptation.floor;
      s_.push_back(a->noise_scale());
      alarm_.push_back(a->nis_window_sum() > a->nis_window_bound() ? 1 : 0);
    }
  }
  resistance_.push_back(sum);
  d_.push_back(d);
}

void normal_load_metrics(const rider::Scenario& s, const runs::RunRecord& rec, const bridge::EstimationResult& e,
                         const DisturbanceTap& tap, RunSummary& r) {
  const obs::AeroLoadParams aero = aero_of(s, rec);
  const std::size_t n = e.X_hat.size(), n_steps = tap.resistance_moment().size();
  const double t_end = e.t.back();
  Eigen::Vector2d sum_e = Eigen::Vector2d::Zero(), sum_t = Eigen::Vector2d::Zero(), sq = Eigen::Vector2d::Zero();
  Eigen::VectorXd sum_d;
  int n_window = 0;
  for (std::size_t k = 0; k < n; ++k) {
    // X_hat[k] is the estimate of sample k, the tap's entry k (one update per sample).
    const std::size_t j = k;
    const double res = j < n_steps ? tap.resistance_moment()[j] : 0.0;
    const obs::NormalLoads L = obs::estimate_normal_loads(tap.vehicle(), e.X_hat[k], res, aero);
    const Eigen::Vector2d est(L.F_fz, L.F_rz);
    const Eigen::Vector2d truth(rec.samples[k].extras(runs::icontact::F_fz), rec.samples[k].extras(runs::icontact::F_rz));
    sq += (est - truth).cwiseAbs2();
    if (e.t[k] >= t_end - r.final_window - 1e-12) {
      sum_e += est - truth;
      sum_t += truth;
      if (j < n_steps && tap.disturbances()[j].size() > 0)
        sum_d = sum_d.size() ? Eigen::VectorXd(sum_d + tap.disturbances()[j]) : tap.disturbances()[j];
      ++n_window;
    }
  }
  r.load_rmse = (sq / static_cast<double>(n)).cwiseSqrt();
  r.load_static_error = sum_e / n_window;
  r.load_static_truth = sum_t / n_window;
  if (sum_d.size()) r.static_disturbances = sum_d / n_window;
  if (!tap.noise_scale().empty()) {  // RunSummary::adaptation; sample k is the tap's entry k
    RunSummary::Adaptation& a = r.adaptation;
    a = {0, 0, -1.0, 0.0};
    int in_window = 0, at_floor = 0;
    for (std::size_t k = 0; k < n && k < tap.noise_scale().size(); ++k) {
      if (tap.nis_alarm()[k]) ++a.alarms, a.last_alarm = e.t[k];
      if (k > 0 && tap.noise_scale()[k] == 1.0 && tap.noise_scale()[k - 1] < 1.0) ++a.resets;
      if (e.t[k] >= t_end - r.final_window - 1e-12) ++in_window, at_floor += tap.noise_scale()[k] == tap.noise_floor() ? 1 : 0;
    }
    a.final_window_at_floor = in_window > 0 ? static_cast<double>(at_floor) / in_window : 0.0;
  }
}

}  // namespace moto::suite
