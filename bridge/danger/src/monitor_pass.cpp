// One monitor pass over a run and its judgement (monitor_pass.hpp).
#include "moto/danger/monitor_pass.hpp"

#include <stdexcept>

namespace moto::danger {

ImuSample imu_of(const SensorSet& set, const Eigen::VectorXd& y) {
  ImuSample s;
  for (int i = 0; i < set.size(); ++i) {
    switch (set.channels[i].channel) {
      case Channel::f_x: s.f_S.x() = y(i); break;
      case Channel::f_y: s.f_S.y() = y(i); break;
      case Channel::f_z: s.f_S.z() = y(i); break;
      case Channel::w_x: s.w_S.x() = y(i); break;
      case Channel::w_y: s.w_S.y() = y(i); break;
      case Channel::w_z: s.w_S.z() = y(i); break;
      default: break;
    }
  }
  return s;
}

MonitorTrace monitor_pass(const DangerModel& m, const std::vector<State>& X, const std::vector<ImuSample>& imu,
                          const std::vector<TyreReading>* tyres) {
  if (X.size() != imu.size() || (tyres && tyres->size() != X.size()))
    throw std::invalid_argument("monitor_pass: state, IMU and tyre sequences differ in length");
  DangerData dd(m);
  MonitorTrace tr;
  tr.indicators.reserve(X.size());
  tr.warnings.reserve(X.size());
  for (std::size_t k = 0; k < X.size(); ++k) {
    if (tyres)
      danger_step(m, dd, X[k], imu[k], (*tyres)[k]);
    else
      danger_step(m, dd, X[k], imu[k]);
    tr.indicators.push_back(dd.ind);
    tr.warnings.push_back(dd.warning);
  }
  return tr;
}

std::vector<TyreReading> plant_tyres(const runs::RunRecord& rec) {
  std::vector<TyreReading> v;
  v.reserve(rec.samples.size());
  for (const runs::Sample& s : rec.samples) {
    if (s.extras.size() < runs::icontact::n)
      throw std::invalid_argument("plant_tyres: the record has no contact columns");
    TyreReading r;
    for (int w = 0; w < 2; ++w) {  // front, rear
      r.Fz[w] = s.extras(runs::icontact::F_fz + w);
      r.kappa[w] = s.extras(runs::icontact::kappa_f + w);
      r.beta[w] = s.extras(runs::icontact::beta_f + w);
      r.gamma[w] = s.extras(runs::icontact::gamma_f + w);
    }
    v.push_back(r);
  }
  return v;
}

namespace {
int true_warning(EventClass c) {
  switch (c) {
    case EventClass::lowside: return kLowside;
    case EventClass::highside: return kHighside;
    case EventClass::fall: return kFall;
    default: return -1;
  }
}
}  // namespace

Detection judge(const MonitorTrace& tr, const std::vector<double>& t, const EventTruth& truth, double arm_time,
                double t_cause) {
  Detection d;
  const int want = true_warning(truth.label);
  const bool safe = truth.label == EventClass::safe;
  const double t_stop = safe ? 1e300 : truth.t_impact;
  const double t_c = safe ? -1e300 : t_cause;  // a safe run's every warning is false anyway
  std::array<bool, kNumWarnings> prev{};
  for (std::size_t k = 0; k < t.size() && t[k] < t_stop; ++k) {
    for (int w = 0; w < kNumWarnings; ++w) {
      const bool on = tr.warnings[k][w] && t[k] >= arm_time;
      if (on && !prev[w]) {
        ++d.onsets;
        if (t[k] < t_c) {  // before the cause exists: a false warning (monitor_pass.hpp)
          if (d.early++ == 0) d.first_early = t[k];
        } else {
          if (d.first_class < 0) {
            d.first_class = w;
            d.first_warning = t[k];
          }
          if (w == want && !d.detected) {
            d.detected = true;
            d.lead = truth.t_impact - t[k];
          }
          if (w != want) d.wrong_class = true;
        }
      }
      prev[w] = on;
    }
  }
  return d;
}

}  // namespace moto::danger
