// The observer settings of the suite: the one table (settings.hpp).
#include "settings.hpp"

#include "moto/suite/setting_observers.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "moto/estimator/observer/augmented_observer.hpp"
#include "moto/estimator/observer/augmentation_text.hpp"
#include "moto/estimator/observer/resistance_prior.hpp"
#include "moto/estimator/observer/augmented_tv_observer.hpp"
#include "moto/estimator/observer/kalman_heave_model.hpp"
#include "moto/estimator/observer/kalman_observer.hpp"
#include "moto/estimator/observer/observability_report.hpp"
#include "moto/estimator/units.hpp"
#include "moto/io/augmentation_loader.hpp"
#include "moto/io/input_error.hpp"
#include "moto/io/path_resolve.hpp"
#include "moto/io/weights_loader.hpp"

namespace moto::suite {

long speed_key(double V) { return std::lround(V * 1000.0); }

namespace {

std::string kph(double V) {
  std::ostringstream os;
  os.precision(4);
  os << units::mps_to_kph(V);
  return os.str();
}
std::string schedule_text(const obs::GainSchedule& s) {
  return "gain schedule " + kph(s.min_speed()) + ".." + kph(s.max_speed()) + " km/h (" +
         std::to_string(s.designs.size()) + " designs)";
}
const obs::ObserverDesign& fixed(const std::map<long, obs::ObserverDesign>& m, const rider::Scenario& s) {
  return m.at(speed_key(s.estimation.design_speed));
}

std::unique_ptr<obs::Observer> make_paper(const ObserverInputs& in, std::string& d) {
  const obs::ObserverDesign& g = fixed(in.designs.fixed_paper, in.scenario);
  d = "fixed gain designed at " + kph(g.speed) +
      " km/h, paper force profile, paper sensors, continuous (LinearObserver, exact ZOH)";
  return std::make_unique<obs::LinearObserver>(g);
}
std::unique_ptr<obs::Observer> make_corrected(const ObserverInputs& in, std::string& d) {
  d = schedule_text(in.designs.schedule_paper) + ", corrected profile, paper sensors, linear scheduled observer (RK4)";
  return std::make_unique<obs::ScheduledObserver>(in.scenario.nominal_vehicle, ModelConfig{}, in.designs.schedule_paper);
}
std::unique_ptr<obs::Observer> make_imu(const ObserverInputs& in, std::string& d) {
  d = schedule_text(in.designs.schedule_imu) +
      ", corrected profile, IMU sensors with noise and bias, linear scheduled observer (RK4)";
  return std::make_unique<obs::ScheduledObserver>(in.scenario.nominal_vehicle, ModelConfig{}, in.designs.schedule_imu);
}
std::unique_ptr<obs::Observer> make_fixed_imu(const ObserverInputs& in, std::string& d) {
  const obs::ObserverDesign& g = fixed(in.designs.fixed_imu, in.scenario);
  d = "fixed gain designed at " + kph(g.speed) + " km/h, corrected profile, IMU sensors with noise and bias, "
      "continuous (LinearObserver, exact ZOH)";
  return std::make_unique<obs::LinearObserver>(g);
}
std::unique_ptr<obs::Observer> make_extended_imu(const ObserverInputs& in, std::string& d) {
  const obs::ObserverDesign& g = fixed(in.designs.fixed_imu, in.scenario);
  d = "extended observer (nonlinear model and output map, RK4) with the fixed gain designed at " + kph(g.speed) +
      " km/h, corrected profile, IMU sensors with noise and bias";
  return std::make_unique<obs::ExtendedObserver>(in.scenario.nominal_vehicle, ModelConfig{}, g);
}
const char* kKalmanText =
    " on the Jourdain model (corrected profile), IMU sensors with noise and bias, Q = diag(q) of the Kalman weights file "
    "(physical process-noise intensity), Rd = R f_s, P0 = diag(N^2) (docs/observer.md sec. 10)";
/// kKalmanText, naming the load transfer, the IMU's suspension pitch and the round tyres (docs/model.md
/// sec. 3, 8.1) when the model has them.
std::string kalman_text(const VehicleDesigns& d) {
  const obs::JourdainKalmanModel& m = *d.kalman;
  const double r_cf = d.kalman_vehicle.front_wheel.crown_radius, r_cr = d.kalman_vehicle.rear_wheel.crown_radius;  // [m]
  std::ostringstream tyres;
  if (r_cf > 0.0 || r_cr > 0.0) tyres << ", toroidal tyres of crown radius " << r_cf << " / " << r_cr << " m (front / rear)";
  return std::string(kKalmanText) + (m.config().load_transfer ? ", tyre loads with quasi-static load transfer" : "") +
         (m.config().pitch_compliance != 0.0 ? ", IMU on the quasi-static suspension pitch" : "") + tyres.str();
}
/// kalman_text of the settings ekf, ukf: naming the heave mode when their model has it.
std::string kalman_filter_text(const VehicleDesigns& d) {
  const auto* hv = dynamic_cast<const obs::HeaveKalmanModel*>(d.kalman_filter.get());
  if (hv == nullptr) return kalman_text(d);
  std::ostringstream os;
  os << ", a suspension heave mode (omega " << hv->mode().omega << " rad/s, zeta " << hv->mode().zeta << ", s_0 "
     << hv->mode().s_0 << " m; docs/observer.md sec. 12.4)";
  return kalman_text(d) + os.str();
}
/// The prior of the settings ekf, ukf: X0, then zero travel and rate for the heave mode's states.
Eigen::VectorXd kalman_filter_prior(const ObserverInputs& in) {
  Eigen::VectorXd x0 = Eigen::VectorXd::Zero(in.designs.kalman_filter->states());
  x0.head<ix::n>() = in.X0;
  return x0;
}
std::unique_ptr<obs::Observer> make_ekf(const ObserverInputs& in, std::string& d) {
  d = std::string("extended Kalman filter") + kalman_filter_text(in.designs);
  return std::make_unique<obs::EkfObserver>(
      obs::ExtendedKalmanFilter(in.designs.kalman_filter, kalman_filter_prior(in), in.designs.P0_filter));
}
std::unique_ptr<obs::Observer> make_ukf(const ObserverInputs& in, std::string& d) {
  d = std::string("square-root unscented Kalman filter (alpha 1, beta 2, kappa 0)") + kalman_filter_text(in.designs);
  return std::make_unique<obs::UkfObserver>(
      obs::UnscentedKalmanFilter(in.designs.kalman_filter, kalman_filter_prior(in), in.designs.P0_filter));
}
/// The bias states of ekf+aug, ukf+aug, named from the augmentation loaded (kalman_aug_states).
std::string kalman_aug_text(const VehicleDesigns& d) {
  return ", plus random-walk states for " + kalman_aug_states(d) + " (" + d.kalman_aug_file +
         ": q = B^2 / T_B from the parts' bias instability, prior sigma the zero-offset bound; docs/observer.md sec. 10.8)";
}
/// The prior of ekf+aug, ukf+aug: [X0; 0] with P0_aug, and the file's standstill calibration on its gyro-bias
/// states (docs/observer.md sec. 10.8, 11.9): the samples from the ride's sensor model, the prior std from
/// the filters' own sensor set, never the ride's.
bridge::KalmanPrior kalman_aug_prior(const ObserverInputs& in) {
  const obs::AugmentedJourdainKalmanModel& m = *in.designs.kalman_aug;
  return bridge::kalman_augmented_prior(m.augmentation(), m.base().sensors(), in.X0, in.designs.P0_aug, in.ride);
}
std::unique_ptr<obs::Observer> make_ekf_aug(const ObserverInputs& in, std::string& d) {
  d = std::string("extended Kalman filter") + kalman_text(in.designs) + kalman_aug_text(in.designs);
  const bridge::KalmanPrior p = kalman_aug_prior(in);
  return std::make_unique<obs::EkfObserver>(obs::ExtendedKalmanFilter(in.designs.kalman_aug, p.x0, p.P0));
}
std::unique_ptr<obs::Observer> make_ukf_aug(const ObserverInputs& in, std::string& d) {
  d = std::string("square-root unscented Kalman filter (alpha 1, beta 2, kappa 0)") + kalman_text(in.designs) +
      kalman_aug_text(in.designs);
  const bridge::KalmanPrior p = kalman_aug_prior(in);
  return std::make_unique<obs::UkfObserver>(obs::UnscentedKalmanFilter(in.designs.kalman_aug, p.x0, p.P0));
}
std::string augmented_text(const std::vector<obs::AugmentedDesign>& ds) {
  std::ostringstream rate;
  rate.precision(4);
  rate << 1.0 / ds.front().dt;
  return "augmented gain schedule " + kph(ds.front().base.speed) + ".." + kph(ds.back().base.speed) + " km/h, " +
         ds.front().augmentation.name + " (" + std::to_string(ds.front().augmentation.size()) +
         " disturbance states), corrected profile, discrete at " + rate.str() + " Hz";
}
std::unique_ptr<obs::Observer> make_paper_aug(const ObserverInputs& in, std::string& d) {
  d = augmented_text(in.designs.aug_paper) + ", paper sensors";
  return std::make_unique<obs::AugmentedScheduledObserver>(in.designs.aug_paper);
}
/// imu+aug's standstill calibration (docs/observer.md sec. 11.9): samples from the ride's sensor model, the
/// prior std from the design's own (front.base.sensors), never the ride's true set.
bridge::StandstillCalibration imu_aug_calibration(const ObserverInputs& in, const obs::AugmentedDesign& front) {
  if (!in.ride) throw std::invalid_argument("imu+aug: the standstill calibration needs the ride's sensor model");
  return bridge::standstill_calibration(front.augmentation, front.base.sensors, *in.ride);
}
std::unique_ptr<obs::Observer> make_imu_aug(const ObserverInputs& in, std::string& d) {
  d = augmented_text(in.designs.aug_imu) + ", IMU sensors with noise and bias";
  const obs::AugmentedDesign& front = in.designs.aug_imu.front();
  const bool calibrated = front.augmentation.calibration.on();
  if (front.augmentation.has_prior()) {  // the file's prior_std: the Kalman gain from P_0
    d += obs::describe(front.augmentation, front.base.sensors).runtime;
    auto ob = std::make_unique<obs::AugmentedTimeVaryingObserver>(in.designs.aug_imu);
    if (calibrated)  // described by obs::describe's runtime text
      bridge::apply_standstill_calibration(front, imu_aug_calibration(in, front), *ob);
    return ob;
  }
  auto ob = std::make_unique<obs::AugmentedScheduledObserver>(in.designs.aug_imu);
  if (calibrated) {  // the steady gain has no prior: only the means start d (sec. 11.12, as `moto estimate`)
    d += obs::describe(front.augmentation, front.base.sensors).calibration;
    ob->set_disturbances(bridge::calibrated_disturbances(imu_aug_calibration(in, front), front.augmentation.size()));
  }
  return ob;
}

}  // namespace

std::string kalman_aug_states(const VehicleDesigns& d) {
  const obs::AugmentationText t = obs::describe(d.kalman_aug->augmentation(), d.kalman_aug->base().sensors());
  return t.states + t.calibration;
}

obs::Augmentation load_kalman_bias_augmentation(const std::string& path) {
  const obs::Augmentation a = io::load_augmentation(path);
  // What only the Luenberger runtimes have (docs/observer.md sec. 11.2, 11.7): refused, not dropped silently.
  if (a.adaptation.on())
    throw InputError(path, "adaptation",
                     "the Kalman filters (ekf+aug, ukf+aug) have no adaptive process noise; allowed: a file without [adaptation]");
  if (a.resistance_prior.on())
    throw InputError(path, "disturbance.prior_rolling_resistance",
                     "the Kalman filters (ekf+aug, ukf+aug) start every resistance at 0; allowed: no rolling-resistance prior");
  return a;
}

namespace {

/// `name` (relative to the repository root) found upwards from the working directory; InputError
/// naming it and `what` if it is nowhere.
std::string find_data_file(const std::string& name, const std::string& what) {
  const io::PathLookup file = io::find_upwards_from_cwd(name);
  if (!file.found) throw InputError(name, "", what + " not found in the working directory or any parent");
  return *file.found;
}

/// The IMU schedule, the Kalman models and their priors of one vehicle (settings imu, ekf, ukf, ekf+aug,
/// ukf+aug); `kalman_aug_file` the bias augmentation of ekf+aug, ukf+aug (SuiteOptions::kalman_bias_augmentation).
void design_imu(VehicleDesigns& d, const VehicleParams& p, const SensorSet& imu_set, const std::vector<double>& grid,
                const obs::DesignWeights& w, const obs::DesignWeights& kalman_w, const obs::DesignOptions& dopt,
                const std::string& kalman_aug_file) {
  d.schedule_imu = obs::design_schedule(p, ModelConfig{}, imu_set, grid, w, dopt);
  ModelConfig kalman_cfg;
  kalman_cfg.load_transfer = kalman_w.load_transfer;  // the Kalman weights file's [model] table
  kalman_cfg.pitch_compliance = kalman_w.pitch_compliance;
  d.kalman = std::make_shared<const obs::JourdainKalmanModel>(p, kalman_cfg, imu_set, kalman_w);
  d.kalman_vehicle = obs::kalman_vehicle(p, kalman_w);
  // One nominal excursion per state (observability_report.hpp: 0.1 rad, 0.1 m/s lateral, 1 m/s
  // forward, 100 N): the paper initial estimate's error (tyre forces at zero instead of the
  // drag and rolling loads, 40..100 N) at about one standard deviation (a tenth of it would
  // make the filters 4..8 sigma sure of wrong forces at t_0; docs/observer.md sec. 10.7).
  d.P0 = obs::nominal_state_scale(p).cwiseAbs2().asDiagonal();
  d.kalman_filter = d.kalman;
  d.P0_filter = d.P0;
  if (kalman_w.heave.on) {  // docs/observer.md sec. 12.4: X, then the travel s and its rate
    d.kalman_filter = std::make_shared<const obs::HeaveKalmanModel>(p, kalman_cfg, imu_set, kalman_w);
    Eigen::VectorXd sd(obs::HeaveKalmanModel::kStates);  // prior standard deviations [state units]
    sd << obs::nominal_state_scale(p), obs::heave_prior_scale(kalman_w.heave);
    d.P0_filter = sd.cwiseAbs2().asDiagonal();
  }
  // ekf+aug, ukf+aug: the same model and noise plus the IMU biases, and the same prior rule with
  // each bias's zero-offset bound as its standard deviation (docs/observer.md sec. 10.8).
  const obs::Augmentation aug = load_kalman_bias_augmentation(find_data_file(kalman_aug_file, "Kalman bias augmentation"));
  d.kalman_aug_file = kalman_aug_file;
  d.kalman_aug = std::make_shared<const obs::AugmentedJourdainKalmanModel>(p, kalman_cfg, imu_set, kalman_w, aug);
  d.P0_aug = obs::augmented_prior_scale(p, aug).cwiseAbs2().asDiagonal();
}

/// The fixed IMU gain at the scenario's design speed (settings fixed, extended), once per speed.
void design_fixed_imu(VehicleDesigns& d, const rider::Scenario& s, const SensorSet& imu_set,
                      const obs::DesignWeights& w, const obs::DesignOptions& dopt) {
  const long key = speed_key(s.estimation.design_speed);
  if (!d.fixed_imu.count(key))
    d.fixed_imu.emplace(key, obs::design_observer(s.nominal_vehicle, ModelConfig{}, imu_set,
                                                  s.estimation.design_speed, w, dopt));
}

/// THE table: one row per Setting, in enum order.
/// The inputs column: what design_all builds each observer from (the Luenberger designs from the
/// weights file, imu+aug's base designs from its own weights, the Kalman models from the Kalman weights).
constexpr unsigned kPaperLuenberger = in_paper_sensors | in_weights, kImuLuenberger = in_imu_sensors | in_weights,
                   kKalman = in_imu_sensors | in_kalman_weights;
const SettingSpec kTable[] = {
    {Setting::paper, "paper", false, make_paper, kPaperLuenberger},
    {Setting::corrected, "corrected", false, make_corrected, kPaperLuenberger},
    {Setting::imu, "imu", true, make_imu, kImuLuenberger},
    {Setting::ekf, "ekf", true, make_ekf, kKalman},
    {Setting::ukf, "ukf", true, make_ukf, kKalman},
    {Setting::fixed_imu, "fixed", true, make_fixed_imu, kImuLuenberger},
    {Setting::extended_imu, "extended", true, make_extended_imu, kImuLuenberger},
    {Setting::paper_aug, "paper+aug", false, make_paper_aug, kPaperLuenberger | in_paper_augmentation},
    {Setting::imu_aug, "imu+aug", true, make_imu_aug, in_imu_sensors | in_imu_aug_weights | in_imu_augmentation},
    {Setting::ekf_aug, "ekf+aug", true, make_ekf_aug, kKalman | in_kalman_bias_augmentation},
    {Setting::ukf_aug, "ukf+aug", true, make_ukf_aug, kKalman | in_kalman_bias_augmentation},
};

}  // namespace

const char* input_key(InputFlag f) {
  switch (f) {
    case in_paper_sensors: return "paper_sensors";
    case in_imu_sensors: return "imu_sensors";
    case in_weights: return "weights";
    case in_kalman_weights: return "kalman_weights";
    case in_paper_augmentation: return "paper_augmentation";
    case in_imu_augmentation: return "imu_augmentation";
    case in_imu_aug_weights: return "imu_aug_weights";
    case in_kalman_bias_augmentation: return "kalman_bias_augmentation";
  }
  throw std::logic_error("suite: an input flag without a key");
}

const SettingSpec& setting_spec(Setting s) {
  for (const SettingSpec& r : kTable)
    if (r.id == s) return r;
  throw std::logic_error("suite: a setting without a table row");
}

const SettingSpec* find_setting(const std::string& name) {
  for (const SettingSpec& r : kTable)
    if (name == r.name) return &r;
  return nullptr;
}

std::vector<std::string> setting_names() {
  std::vector<std::string> v;
  for (const SettingSpec& r : kTable) v.push_back(r.name);
  return v;
}

const char* to_string(Setting s) { return setting_spec(s).name; }

const std::vector<Setting>& paper_settings() {
  static const std::vector<Setting> s{Setting::paper,     Setting::corrected, Setting::imu,    Setting::ekf,
                                      Setting::ukf,       Setting::paper_aug, Setting::imu_aug, Setting::ekf_aug,
                                      Setting::ukf_aug};
  return s;
}
const std::vector<Setting>& observer_settings() {
  static const std::vector<Setting> s{Setting::fixed_imu, Setting::imu,     Setting::extended_imu, Setting::ekf,
                                      Setting::ukf,       Setting::ekf_aug, Setting::ukf_aug};
  return s;
}

void design_all(const std::vector<rider::Scenario>& scenarios, const SuiteOptions& opt, const SensorSet& paper_set,
                const SensorSet& imu_set, const obs::Augmentation& paper_aug, const obs::Augmentation& imu_aug,
                const obs::DesignWeights& w, const obs::DesignWeights& kalman_w,
                std::map<std::string, VehicleDesigns>& out,
                const std::function<void(const std::string&)>& say) {
  std::vector<double> grid;
  for (double v : opt.schedule_speeds_kph) grid.push_back(units::kph_to_mps(v));
  obs::DesignOptions dopt;
  dopt.rate_hz = 0.0;  // the suite runs the continuous Luenberger observers
  // imu+aug's own weights (docs/observer.md sec. 11), read only when that setting runs.
  const bool imu_aug_on = std::find(opt.settings.begin(), opt.settings.end(), Setting::imu_aug) != opt.settings.end();
  const obs::DesignWeights w_imu_aug =
      imu_aug_on ? io::load_weights(find_data_file(opt.imu_aug_weights, "imu+aug design weights")) : obs::DesignWeights{};
  for (const auto& s : scenarios) {
    VehicleDesigns& d = out[s.vehicle_file];
    if (d.schedule_paper.designs.empty()) {
      say("moto paper: designing the gain schedules for " + s.vehicle_file);
      d.schedule_paper = obs::design_schedule(s.nominal_vehicle, ModelConfig{}, paper_set, grid, w, dopt);
      design_imu(d, s.nominal_vehicle, imu_set, grid, w, kalman_w, dopt, opt.kalman_bias_augmentation);
      // Augmented schedules: the base designs discrete at the sensor rate (DesignOptions default).
      // Each on its model vehicle: the scenario's with the augmentation's resistance prior where the
      // vehicle file gives no f_r (sec. 11.7); the designs carry the prior only where it acted.
      const obs::Augmentation pa = obs::prior_as_applied(s.nominal_vehicle, paper_aug);
      const obs::Augmentation ia = obs::prior_as_applied(s.nominal_vehicle, imu_aug);
      d.aug_paper_vehicle = obs::with_resistance_prior(s.nominal_vehicle, pa);
      d.aug_imu_vehicle = obs::with_resistance_prior(s.nominal_vehicle, ia);
      for (double V : grid) {
        const VehicleParams &pp = d.aug_paper_vehicle, &pi = d.aug_imu_vehicle;
        d.aug_paper.push_back(obs::design_augmented(pp, obs::design_observer(pp, ModelConfig{}, paper_set, V, w), pa));
        if (imu_aug_on)
          d.aug_imu.push_back(obs::design_augmented(pi, obs::design_observer(pi, ModelConfig{}, imu_set, V, w_imu_aug), ia));
      }
    }
    const long key = speed_key(s.estimation.design_speed);
    if (!d.fixed_paper.count(key))
      d.fixed_paper.emplace(key, obs::design_observer(s.nominal_vehicle, ModelConfig::paper(), paper_set,
                                                      s.estimation.design_speed, w, dopt));
    design_fixed_imu(d, s, imu_set, w, dopt);
  }
}

Setting parse_setting(const std::string& name) {
  if (const SettingSpec* r = find_setting(name)) return r->id;
  std::string allowed;
  for (const std::string& n : setting_names()) allowed += (allowed.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown observer setting '" + name + "'; allowed: " + allowed);
}

ImuSettingObservers::ImuSettingObservers(const std::vector<rider::Scenario>& scenarios, const SensorSet& imu_set,
                                         const std::vector<double>& schedule_kph, const obs::DesignWeights& w,
                                         const obs::DesignWeights& kalman_w, const std::vector<Setting>& settings)
    : settings_(settings) {
  bool fixed_gain = false;
  for (Setting s : settings) {
    if (!setting_spec(s).imu || s == Setting::imu_aug)
      throw std::invalid_argument(std::string("observer setting '") + to_string(s) +
                                  "' is not an IMU setting without an augmented Luenberger design; allowed: imu, ekf, ukf, fixed, extended, "
                                  "ekf+aug, ukf+aug");
    fixed_gain = fixed_gain || s == Setting::fixed_imu || s == Setting::extended_imu;
  }
  std::vector<double> grid;
  for (double v : schedule_kph) grid.push_back(units::kph_to_mps(v));
  obs::DesignOptions dopt;
  dopt.rate_hz = 0.0;  // continuous Luenberger observers, as design_all's
  std::map<std::string, VehicleDesigns> built;
  for (const auto& s : scenarios) {
    VehicleDesigns& d = built[s.vehicle_file];
    if (d.schedule_imu.designs.empty())  // make() has no ride's sensor model: the bias model without a calibration
      design_imu(d, s.nominal_vehicle, imu_set, grid, w, kalman_w, dopt, kUncalibratedKalmanBiasFile);
    if (fixed_gain) design_fixed_imu(d, s, imu_set, w, dopt);
  }
  for (auto& kv : built) designs_.emplace(kv.first, std::make_shared<const VehicleDesigns>(std::move(kv.second)));
}

ImuSettingObservers::~ImuSettingObservers() = default;

std::unique_ptr<obs::Observer> ImuSettingObservers::make(Setting s, const rider::Scenario& sc, const State& X0,
                                                         std::string& description) const {
  if (std::find(settings_.begin(), settings_.end(), s) == settings_.end())
    throw std::invalid_argument(std::string("observer setting '") + to_string(s) + "' was not designed");
  const auto it = designs_.find(sc.vehicle_file);
  if (it == designs_.end()) throw std::invalid_argument("no observer designs for vehicle file " + sc.vehicle_file);
  return setting_spec(s).make(ObserverInputs{*it->second, sc, X0}, description);
}

}  // namespace moto::suite
