// Gains JSON and schedule JSON export/import. Format: gain_io.hpp and docs/observer.md
// ("Gain file"); the C header export is in gain_header.cpp.
#include "moto/io/gain_io.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <initializer_list>
#include <limits>
#include <string>

#include "json_reader.hpp"
#include "observability_object.hpp"
#include "moto/estimator/equilibrium.hpp"
#include "moto/estimator/units.hpp"
#include "moto/io/atomic_file.hpp"
#include "moto/io/finite_output.hpp"

namespace moto::io {

namespace {

using nlohmann::json;
constexpr const char* kGainFormat = "moto.observer_gain";
constexpr const char* kScheduleFormat = "moto.gain_schedule";
constexpr int kVersion = 1;

// ------------------------------------------------------------------ writing

json mat(const Eigen::MatrixXd& M) {
  json rows = json::array();
  for (Eigen::Index i = 0; i < M.rows(); ++i) {
    json r = json::array();
    for (Eigen::Index j = 0; j < M.cols(); ++j) r.push_back(M(i, j));
    rows.push_back(r);
  }
  return rows;
}
json vec(const Eigen::VectorXd& v) {
  json a = json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(v(i));
  return a;
}
json cvec(const Eigen::VectorXcd& v) {
  json a = json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(json::array({v(i).real(), v(i).imag()}));
  return a;
}
json names(const std::vector<int>& states) {
  json a = json::array();
  for (int i : states) a.push_back(kStateNames[static_cast<std::size_t>(i)]);
  return a;
}
json num_or_null(double x) { return std::isfinite(x) ? json(x) : json(nullptr); }

json observability_object(const obs::ObservabilityReport& r) {
  json j;
  json modes = json::array();
  for (const obs::ModeInfo& m : r.modes)
    modes.push_back({{"eigenvalue", {m.eigenvalue.real(), m.eigenvalue.imag()}},
                     {"pbh_sigma", m.pbh_sigma},
                     {"pbh_sigma_reduced", num_or_null(m.pbh_sigma_reduced)},
                     {"information_rate", num_or_null(m.information_rate)},
                     {"observable", m.observable},
                     {"weak", m.weak},
                     {"decoupled", m.decoupled},
                     {"dominant_states", names(m.dominant_states)}});
  j["modes"] = modes;
  j["unobservable_states"] = names(r.unobservable_states);
  j["decoupled_states"] = names(r.decoupled_states);
  j["weakly_observable_states"] = names(r.weak_states);
  j["detectable"] = r.detectable;
  j["detectable_without_decoupled_states"] = r.detectable_reduced;
  std::vector<std::string> weakest;
  for (int i : r.gramian_weakest_states) weakest.push_back(kStateNames[static_cast<std::size_t>(i)]);
  j["gramian"] = detail::gramian_object(r.horizon, r.gramian_lambda_min, r.gramian_lambda_max, r.gramian_condition,
                                        r.gramian_weakest_direction, weakest);
  j["state_scale"] = vec(r.state_scale);
  j["output_scale"] = vec(r.output_scale);
  j["pbh_threshold"] = r.pbh_threshold;
  j["weak_information_rate"] = r.weak_information_rate;
  return j;
}

json design_object(const obs::ObserverDesign& d) {
  json j;
  j["format"] = kGainFormat;
  j["version"] = kVersion;
  j["vehicle"] = d.vehicle_name;
  j["model_config"] = {{"formulation", to_string(d.cfg.formulation)}, {"profile", to_string(d.cfg.profile)},
                       {"contact", to_string(d.cfg.contact)},         {"tyre_law", to_string(d.cfg.tyre_law)},
                       {"combined_slip", d.cfg.combined_slip},         {"v_min", d.cfg.v_min},
                       {"brake_sign_speed", d.cfg.brake_sign_speed}};
  j["speed"] = d.speed;
  j["speed_kph"] = units::mps_to_kph(d.speed);
  json ch = json::array();
  json out_names = json::array(), out_units = json::array();
  for (const ChannelSpec& c : d.sensors.channels) {
    ch.push_back({{"name", to_string(c.channel)}, {"unit", unit_of(c.channel)},
                  {"noise_density", c.noise_density}, {"bias", c.bias}});
    out_names.push_back(to_string(c.channel));
    out_units.push_back(unit_of(c.channel));
  }
  j["sensor_set"] = {{"name", d.sensors.name}, {"rate_hz", d.sensors.rate_hz}, {"channels", ch},
                     {"mount_p_GrS_Gr", vec(d.sensors.p_GrS_Gr)}, {"R_GrS", mat(d.sensors.R_GrS)}};
  j["weights"] = d.weights_name;
  json sn = json::array(), su = json::array(), in = json::array();
  for (int i = 0; i < ix::n; ++i) {
    sn.push_back(kStateNames[static_cast<std::size_t>(i)]);
    su.push_back(kStateUnits[static_cast<std::size_t>(i)]);
  }
  for (int i = 0; i < iu::n; ++i) in.push_back(kInputNames[static_cast<std::size_t>(i)]);
  j["state_names"] = sn;
  j["state_units"] = su;
  j["input_names"] = in;
  j["output_names"] = out_names;
  j["output_units"] = out_units;
  j["X_star"] = vec(d.X_star);
  j["u_star"] = vec(d.u_star);
  j["y_star"] = vec(d.y_star);
  j["equilibrium_residual"] = d.equilibrium_residual;
  j["equilibrium_iterations"] = d.equilibrium_iterations;
  j["A"] = mat(d.A);
  j["B"] = mat(d.B);
  j["C"] = mat(d.C);
  j["D"] = mat(d.D);
  j["Q"] = mat(d.Q);
  j["R"] = mat(d.R);
  j["G"] = mat(d.G);
  j["P"] = mat(d.P);
  j["riccati_residual"] = d.riccati_residual;
  j["observer_eigenvalues"] = cvec(d.observer_eigenvalues);
  j["slowest_pole"] = d.slowest_pole();
  j["undetectable_states"] = names(d.undetectable_states);
  j["undetectable_eigenvalues"] = vec(d.undetectable_eigenvalues);
  j["observability"] = observability_object(d.observability);
  if (d.discrete) {
    const obs::DiscreteDesign& dd = *d.discrete;
    j["discrete"] = {{"rate_hz", dd.rate_hz},
                     {"dt", dd.dt},
                     {"form", "current_estimate"},
                     {"Ad", mat(dd.Ad)},
                     {"Bd", mat(dd.Bd)},
                     {"Qd", mat(dd.Qd)},
                     {"Rd", mat(dd.Rd)},
                     {"L", mat(dd.L)},
                     {"L_predictor", mat(dd.L_predictor)},
                     {"P", mat(dd.P)},
                     {"eigenvalues", cvec(dd.eigenvalues)},
                     {"riccati_residual", dd.riccati_residual},
                     {"detectable", dd.detectable},
                     {"detectable_without_undetectable_states", dd.detectable_reduced}};
  }
  return j;
}

// ------------------------------------------------------------------ reading

using detail::JsonReader;

// One matrix key of a gain object: read into *out with shape rows x cols.
struct MatrixKey {
  const char* key;
  Eigen::MatrixXd* out;
  Eigen::Index rows, cols;
};

// Reads the keys in the order given (so the first bad one is the one reported).
void read_matrices(const JsonReader& r, const json& j, const std::string& path, std::initializer_list<MatrixKey> keys) {
  for (const MatrixKey& k : keys) *k.out = r.matrix(j, k.key, k.rows, k.cols, path);
}

// "model_config" object of a gain object at path.
ModelConfig model_config_from(const JsonReader& r, const json& j, const std::string& path) {
  ModelConfig cfg;
  const json& mc = r.at(j, "model_config", path);
  const std::string mp = path + "model_config.";
  try {
    cfg.formulation = parse_formulation(r.string(mc, "formulation", mp));
    cfg.profile = parse_force_profile(r.string(mc, "profile", mp));
    cfg.contact = parse_contact_geometry(r.string(mc, "contact", mp));
    cfg.tyre_law = parse_tyre_law(r.string(mc, "tyre_law", mp));
  } catch (const std::invalid_argument& e) {
    r.fail(path + "model_config", e.what());
  }
  cfg.combined_slip = r.boolean(mc, "combined_slip", mp);
  cfg.v_min = r.number(mc, "v_min", mp);
  cfg.brake_sign_speed = r.number(mc, "brake_sign_speed", mp);
  return cfg;
}

// "sensor_set" object of a gain object at path.
SensorSet sensor_set_from(const JsonReader& r, const json& j, const std::string& path) {
  SensorSet set;
  const json& ss = r.at(j, "sensor_set", path);
  const std::string sp = path + "sensor_set.";
  set.name = r.string(ss, "name", sp);
  set.rate_hz = r.positive(ss, "rate_hz", 1e5, sp);  // [Hz], the sensor loader's range
  set.p_GrS_Gr = r.vector(ss, "mount_p_GrS_Gr", 3, sp);
  set.R_GrS = r.matrix(ss, "R_GrS", 3, 3, sp);
  const json& chans = r.at(ss, "channels", sp);
  if (!chans.is_array() || chans.empty()) r.fail(sp + "channels", "expected a non-empty array of channels");
  for (std::size_t i = 0; i < chans.size(); ++i) {
    const std::string cp = sp + "channels[" + std::to_string(i) + "].";
    ChannelSpec c{};
    const std::string name = r.string(chans[i], "name", cp);
    try {
      c.channel = parse_channel(name);
    } catch (const std::invalid_argument& e) {
      r.fail(cp + "name", e.what());
    }
    c.noise_density = r.number(chans[i], "noise_density", cp);
    c.bias = r.number(chans[i], "bias", cp);
    set.channels.push_back(c);
  }
  return set;
}

// "undetectable_states" (names) and "undetectable_eigenvalues" into d; their rows of d.G must be 0.
void undetectable_from(const JsonReader& r, const json& j, const std::string& path, obs::ObserverDesign& d) {
  const json& und = r.at(j, "undetectable_states", path);
  if (!und.is_array()) r.fail(path + "undetectable_states", "expected an array of state names");
  for (const json& s : und) {
    if (!s.is_string()) r.fail(path + "undetectable_states", "expected state names");
    d.undetectable_states.push_back(r.state_index(s.get<std::string>(), path + "undetectable_states"));
  }
  d.undetectable_eigenvalues = r.vector(j, "undetectable_eigenvalues", static_cast<Eigen::Index>(d.undetectable_states.size()), path);
  for (int s : d.undetectable_states)
    if (!d.G.row(s).isZero(0.0)) r.fail(path + "G", std::string("the row of undetectable state ") + kStateNames[static_cast<std::size_t>(s)] + " is not zero");
}

// The "discrete" object (dj, at dp) of a design with m outputs.
obs::DiscreteDesign discrete_from(const JsonReader& r, const json& dj, const std::string& dp, Eigen::Index m) {
  const Eigen::Index n = ix::n, nu = iu::n;
  obs::DiscreteDesign dd;
  dd.rate_hz = r.positive(dj, "rate_hz", 1e5, dp);  // [Hz], moto design --rate-hz range
  dd.dt = r.positive(dj, "dt", std::numeric_limits<double>::max(), dp);  // [s]
  if (std::abs(dd.dt * dd.rate_hz - 1.0) > 1e-9) r.fail(dp + "dt", "is not 1 / rate_hz");
  const std::string form = r.string(dj, "form", dp);
  if (form != "current_estimate") r.fail(dp + "form", "found '" + form + "'; allowed: 'current_estimate'");
  read_matrices(r, dj, dp,
                {{"Ad", &dd.Ad, n, n}, {"Bd", &dd.Bd, n, nu}, {"Qd", &dd.Qd, n, n}, {"Rd", &dd.Rd, m, m},
                 {"L", &dd.L, n, m}, {"L_predictor", &dd.L_predictor, n, m}, {"P", &dd.P, n, n}});
  dd.eigenvalues = r.complex_vector(dj, "eigenvalues", dp);
  dd.riccati_residual = r.number(dj, "riccati_residual", dp);
  dd.detectable = r.boolean(dj, "detectable", dp);
  dd.detectable_reduced = r.boolean(dj, "detectable_without_undetectable_states", dp);
  return dd;
}

obs::ObserverDesign design_from(const json& j, const std::string& file, const std::string& path) {
  const JsonReader r{file};
  const std::string fmt = r.string(j, "format", path);
  if (fmt != kGainFormat) r.fail(path + "format", "found '" + fmt + "'; allowed: '" + kGainFormat + "'");
  const double version = r.number(j, "version", path);
  if (version != kVersion) r.fail(path + "version", "found " + std::to_string(version) + "; allowed: 1");

  obs::ObserverDesign d;
  d.vehicle_name = r.string(j, "vehicle", path);
  d.cfg = model_config_from(r, j, path);
  d.speed = r.positive(j, "speed", kMaxEquilibriumSpeed, path);  // [m/s], the design range
  d.sensors = sensor_set_from(r, j, path);
  const Eigen::Index m = d.sensors.size(), n = ix::n, nu = iu::n;
  d.weights_name = r.string(j, "weights", path);
  d.X_star = r.vector(j, "X_star", n, path);
  d.u_star = r.vector(j, "u_star", nu, path);
  d.y_star = r.vector(j, "y_star", m, path);
  d.equilibrium_residual = r.number(j, "equilibrium_residual", path);
  d.equilibrium_iterations = r.integer(j, "equilibrium_iterations", 0, 50, path);  // Newton's iteration cap
  read_matrices(r, j, path,
                {{"A", &d.A, n, n}, {"B", &d.B, n, nu}, {"C", &d.C, m, n}, {"D", &d.D, m, nu}, {"Q", &d.Q, n, n},
                 {"R", &d.R, m, m}, {"G", &d.G, n, m}, {"P", &d.P, n, n}});
  d.riccati_residual = r.number(j, "riccati_residual", path);
  d.observer_eigenvalues = r.complex_vector(j, "observer_eigenvalues", path);
  undetectable_from(r, j, path, d);
  if (j.contains("discrete")) d.discrete = discrete_from(r, j.at("discrete"), path + "discrete.", m);
  return d;
}

}  // namespace

namespace detail {
json gramian_object(double horizon, double lambda_min, double lambda_max, double condition,
                    const Eigen::VectorXd& weakest_direction, const std::vector<std::string>& weakest_states) {
  return {{"horizon_s", horizon},
          {"lambda_min", lambda_min},
          {"lambda_max", lambda_max},
          {"condition", num_or_null(condition)},
          {"weakest_direction_scaled", vec(weakest_direction)},
          {"weakest_states", weakest_states}};
}
}  // namespace detail

std::string observability_json(const obs::ObservabilityReport& r) { return observability_object(r).dump(2); }

namespace {
json with_hash(json j, const std::string& vehicle_hash) {
  if (!vehicle_hash.empty()) j["vehicle_hash"] = vehicle_hash;
  return j;
}
}  // namespace

std::string gain_json(const obs::ObserverDesign& d, const std::string& vehicle_hash) {
  return with_hash(design_object(d), vehicle_hash).dump(2) + "\n";
}

void require_finite_design(const std::string& file, const obs::ObserverDesign& d) {
  const std::pair<const char*, const Eigen::MatrixXd*> keys[] = {{"A", &d.A}, {"B", &d.B}, {"C", &d.C}, {"D", &d.D},
                                                                 {"Q", &d.Q}, {"R", &d.R}, {"G", &d.G}, {"P", &d.P}};
  require_finite_matrix(file, "X_star", d.X_star.transpose());
  require_finite_matrix(file, "u_star", d.u_star.transpose());
  require_finite_matrix(file, "y_star", d.y_star.transpose());
  for (const auto& [key, M] : keys) require_finite_matrix(file, key, *M);
  if (!d.discrete) return;
  const obs::DiscreteDesign& dd = *d.discrete;
  const std::pair<const char*, const Eigen::MatrixXd*> dkeys[] = {{"discrete.Ad", &dd.Ad}, {"discrete.Bd", &dd.Bd},
                                                                  {"discrete.L", &dd.L}, {"discrete.L_predictor", &dd.L_predictor},
                                                                  {"discrete.P", &dd.P}};
  for (const auto& [key, M] : dkeys) require_finite_matrix(file, key, *M);
}

void write_gain_json(const std::string& path, const obs::ObserverDesign& d, const std::string& vehicle_hash) {
  require_finite_design(path, d);
  const std::string text = gain_json(d, vehicle_hash);
  write_file_atomic(path, [&](std::ostream& os) { os << text; });
}

obs::ObserverDesign parse_gain_json(const std::string& text, const std::string& source_name) {
  return design_from(detail::parse_json_text(text, source_name), source_name, "");
}

obs::ObserverDesign load_gain_json(const std::string& path) { return parse_gain_json(detail::read_text_file(path), path); }

std::string schedule_json(const obs::GainSchedule& s, const std::string& vehicle_hash) {
  s.validate();
  json j;
  j["format"] = kScheduleFormat;
  j["version"] = kVersion;
  j["designs"] = json::array();
  for (const obs::ObserverDesign& d : s.designs) j["designs"].push_back(design_object(d));
  return with_hash(j, vehicle_hash).dump(2) + "\n";
}

void write_schedule_json(const std::string& path, const obs::GainSchedule& s, const std::string& vehicle_hash) {
  for (std::size_t i = 0; i < s.designs.size(); ++i) require_finite_design(path + ": designs[" + std::to_string(i) + "]", s.designs[i]);
  const std::string text = schedule_json(s, vehicle_hash);
  write_file_atomic(path, [&](std::ostream& os) { os << text; });
}

obs::GainSchedule load_schedule_json(const std::string& path) {
  const json j = detail::parse_json_text(detail::read_text_file(path), path);
  const JsonReader r{path};
  const std::string fmt = r.string(j, "format");
  if (fmt != kScheduleFormat) r.fail("format", "found '" + fmt + "'; allowed: '" + kScheduleFormat + "'");
  if (r.number(j, "version") != kVersion) r.fail("version", "allowed: 1");
  const json& ds = r.at(j, "designs", "");
  if (!ds.is_array() || ds.empty()) r.fail("designs", "expected a non-empty array of gain objects");
  obs::GainSchedule s;
  for (std::size_t i = 0; i < ds.size(); ++i)
    s.designs.push_back(design_from(ds[i], path, "designs[" + std::to_string(i) + "]."));
  try {
    s.validate();
  } catch (const std::invalid_argument& e) {
    r.fail("designs", e.what());
  }
  return s;
}

GainFileHeader read_gain_file_header(const std::string& path) {
  const json j = detail::parse_json_text(detail::read_text_file(path), path);
  const JsonReader r{path};
  if (!j.is_object()) r.fail("format", "the file is not a JSON object; allowed: a gains JSON of `moto design`");
  GainFileHeader h;
  h.format = r.string(j, "format");
  if (j.contains("vehicle_hash")) h.vehicle_hash = r.string(j, "vehicle_hash");
  return h;
}

}  // namespace moto::io
