// Normal-load figures of one suite run (docs/observer.md sec. 12): estimated F_fz, F_rz from the
// observer's estimate and its resistance states against the plant's tyre loads.
#pragma once

#include <memory>
#include <vector>

#include "moto/bridge/estimation_run.hpp"
#include "moto/estimator/observer/observer.hpp"
#include "moto/suite/paper_suite.hpp"

namespace moto::suite {

/// Forwards every sample to an observer (its own update(), so the timing is the inner observer's:
/// sample_use, covariance and clock are its) and records, after every update, the moment of its
/// resistance estimates [N m] (obs::resistance_moment of an augmented observer's states on the
/// vehicle p, 0 for the others) and its disturbance estimates: entry k belongs to the estimate of
/// sample k.
class DisturbanceTap final : public obs::Observer {
 public:
  DisturbanceTap(obs::Observer& inner, const VehicleParams& p) : inner_(inner), p_(p) {}
  const State& estimate() const override { return inner_.estimate(); }
  double gain_speed() const override { return inner_.gain_speed(); }
  int outputs() const override { return inner_.outputs(); }
  obs::SampleUse sample_use() const override { return inner_.sample_use(); }
  const Eigen::MatrixXd* covariance() const override { return inner_.covariance(); }
  /// the wrapped observer's (the tap is transparent to a caller holding it as an obs::Observer)
  const obs::DisturbanceStates* disturbance_states() const override { return inner_.disturbance_states(); }
  const std::vector<double>& resistance_moment() const { return resistance_; }  ///< per sample [N m]
  const std::vector<Eigen::VectorXd>& disturbances() const { return d_; }  ///< per sample
  /// The adaptive process noise per sample (empty without it, docs/observer.md sec. 11.2): s_k [-] of
  /// the sample's prediction, and whether its NIS window sum exceeded the bound; the floor s_min [-].
  const std::vector<double>& noise_scale() const { return s_; }
  const std::vector<char>& nis_alarm() const { return alarm_; }
  double noise_floor() const { return floor_; }
  /// The observer's model vehicle: the one its normal loads are estimated on (with its rolling resistance).
  const VehicleParams& vehicle() const { return p_; }

 private:
  void start(const obs::SensorSample& s) override { forward(s); }
  void advance(const obs::SensorSample&, const obs::SensorSample& s, double) override { forward(s); }
  void restart(const State& X_hat_0) override;
  void forward(const obs::SensorSample& s);
  obs::Observer& inner_;
  const VehicleParams& p_;  ///< the observer's vehicle (wheel radii and static loads of the shares)
  std::vector<double> resistance_;
  std::vector<Eigen::VectorXd> d_;
  std::vector<double> s_;
  std::vector<char> alarm_;
  double floor_ = 0.0;
};

/// Fills r.load_static_error, load_static_truth, load_rmse and r.static_disturbances from the
/// estimate e (and the tap's per-step resistance moment) against rec's contact columns F_fz, F_rz,
/// and r.adaptation from the tap's adaptive-noise record (when there is one).
void normal_load_metrics(const rider::Scenario& s, const runs::RunRecord& rec, const bridge::EstimationResult& e,
                         const DisturbanceTap& tap, RunSummary& r);

}  // namespace moto::suite
