// Danger scoring of a campaign run: src/danger_scoring.hpp, docs/campaigns.md "Danger campaigns".
#include "danger_scoring.hpp"

#include <stdexcept>

#ifdef MOTO_HAVE_SIMBODY
#include "moto/danger/danger_bench.hpp"
#include "moto/danger/event_truth.hpp"
#include "moto/danger/monitor_pass.hpp"
#include "moto/runs/truth_log.hpp"
#endif

namespace moto::campaign::detail {

#ifdef MOTO_HAVE_SIMBODY

struct DangerScoring::Impl {
  const Setup* su = nullptr;
  const rider::Scenario* nominal = nullptr;
  danger::EventTruth truth;
  std::vector<double> t;  ///< [s] sample times of the record
};

DangerScoring::DangerScoring(const Setup& su, const rider::Scenario& nominal, const rider::Scenario& drawn,
                             const runs::RunRecord& rec)
    : impl_(std::make_unique<Impl>()) {
  if (!su.danger_thresholds) throw std::logic_error("moto campaign: danger scoring without thresholds");
  impl_->su = &su;
  impl_->nominal = &nominal;
  impl_->truth = danger::event_truth(rec, drawn.vehicle);  // the plant's tyres judge the saturation
  impl_->t = runs::sample_times(rec);
}

DangerScoring::~DangerScoring() = default;

nlohmann::json DangerScoring::truth() const {
  const danger::EventTruth& tr = impl_->truth;
  const bool safe = tr.label == danger::EventClass::safe;
  return {{"expect", impl_->nominal->danger.expect},
          {"label", danger::to_string(tr.label)},
          {"t_impact", tr.t_impact},
          {"riding_time", (safe ? impl_->t.back() : tr.t_impact) - impl_->t.front()}};
}

nlohmann::json DangerScoring::detection(const bridge::EstimationResult& e) const {
  const rider::Scenario& s = *impl_->nominal;
  std::vector<danger::ImuSample> imu;
  imu.reserve(e.y.size());
  for (const Eigen::VectorXd& row : e.y) imu.push_back(danger::imu_of(impl_->su->imu_set, row));
  const danger::DangerModel m(s.nominal_vehicle, *impl_->su->danger_thresholds, s.sample_rate);  // the observer's vehicle
  const danger::Detection d = danger::judge(danger::monitor_pass(m, e.X_hat, imu), e.t, impl_->truth,
                                            danger::DangerOptions{}.arm_time);  // the benchmark's arming
  return {{"detected", d.detected}, {"lead", d.lead}, {"first_warning", d.first_warning},
          {"wrong_class", d.wrong_class}, {"onsets", d.onsets}};
}

#else

struct DangerScoring::Impl {};
DangerScoring::DangerScoring(const Setup&, const rider::Scenario&, const rider::Scenario&, const runs::RunRecord&) {
  throw std::logic_error("moto campaign: danger scoring needs the realistic plant (a Simbody build)");
}
DangerScoring::~DangerScoring() = default;
nlohmann::json DangerScoring::truth() const { return {}; }
nlohmann::json DangerScoring::detection(const bridge::EstimationResult&) const { return {}; }

#endif

}  // namespace moto::campaign::detail
