// Gains JSON of an augmented observer (augmented_gain_io.hpp, docs/observer.md sec. 11).
#include "moto/io/augmented_gain_io.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "json_reader.hpp"
#include "moto/estimator/observer/augmented_tv_observer.hpp"
#include "moto/io/atomic_file.hpp"
#include "moto/io/gain_io.hpp"
#include "observability_object.hpp"

namespace moto::io {

namespace {

using nlohmann::json;
using detail::JsonReader;
constexpr const char* kFormat = "moto.augmented_gain";
// Version 1: the fixed Qd. Version 2: the file carries augmentation.adaptation (written only then),
// so a reader that knows version 1 only refuses it instead of running the fixed Qd without a word.
// Both are read; a version-1 file with the key (written before version 2) runs its adaptation.
// Version 3: the adaptation carries the input trigger (input_threshold, input_hold; written only
// then, docs/observer.md sec. 11.3), so a version-2 reader refuses it; versions 1..3 are read. The
// version and the trigger go together: a version-1 or -2 file with input_threshold, and a version-3
// file without it, are refused (the writer never produces either).
// Version 4: the adaptation carries alarm_fall_time (written only then, with or without the trigger;
// docs/observer.md sec. 11.6), so a version-3 reader refuses it; versions 1..4 are read. The version
// and the key go together as for version 3: a version 1..3 file with it, a version-4 file without it,
// are refused.
// Version 5: the augmentation carries resistance_prior {rolling_resistance, range} (written only then,
// docs/observer.md sec. 11.7), so a version-4 reader refuses it instead of running a design whose
// equilibrium holds a rolling resistance it does not know of; versions 1..5 are read. Version 5 allows
// any of the adaptation keys; the version and the prior go together as above.
constexpr int kVersion = 1, kVersionAdaptive = 2, kVersionInputTrigger = 3, kVersionAlarmFall = 4, kVersionPrior = 5;
/// Whether the gains JSON j has augmentation.adaptation.<key> (r names the file when "augmentation" is
/// missing): the keys that fix the version (above).
bool has_adaptation_key(const JsonReader& r, const json& j, const char* key) {
  const json& a = r.at(j, "augmentation", "");
  return a.contains("adaptation") && a["adaptation"].is_object() && a["adaptation"].contains(key);
}

json mat(const Eigen::MatrixXd& M) {
  json rows = json::array();
  for (Eigen::Index i = 0; i < M.rows(); ++i) {
    json r = json::array();
    for (Eigen::Index c = 0; c < M.cols(); ++c) r.push_back(M(i, c));
    rows.push_back(r);
  }
  return rows;
}
json vec(const Eigen::VectorXd& v) { return std::vector<double>(v.data(), v.data() + v.size()); }
json cvec(const Eigen::VectorXcd& v) {
  json a = json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(json::array({v(i).real(), v(i).imag()}));
  return a;
}

/// Kinds of the disturbances `indices` (into a.states) names.
std::vector<std::string> kinds(const obs::Augmentation& a, const std::vector<int>& indices) {
  std::vector<std::string> k;
  for (int i : indices) k.push_back(obs::to_string(a.states[static_cast<std::size_t>(i)].kind));
  return k;
}

/// The gains file's "observability" object (augmented_gain_io.hpp); augmented_observability_json
/// starts from it.
json observability_summary(const obs::AugmentedObservability& o, const obs::Augmentation& a) {
  return {{"detectable", o.detectable},
          {"unobservable_disturbances", kinds(a, o.unobservable_disturbances)},
          {"decoupled_states", o.decoupled},
          {"gramian_lambda_min", o.gramian_lambda_min},
          {"disturbance_information", vec(o.disturbance_information)}};
}

json augmentation_object(const obs::Augmentation& a) {
  json ds = json::array();
  for (const obs::DisturbanceSpec& s : a.states)
    ds.push_back({{"kind", obs::to_string(s.kind)}, {"unit", obs::unit_of(s.kind)},
                  {"time_constant", s.time_constant}, {"process_weight", s.process_weight},
                  {"prior_std", s.prior_std}});
  json o = {{"name", a.name}, {"disturbances", ds}};
  if (a.adaptation.on())  // absent when off: files without it run the fixed Qd (docs/observer.md sec. 11.2)
    o["adaptation"] = {{"floor", a.adaptation.floor}, {"window", a.adaptation.window},
                       {"fall_time", a.adaptation.fall_time}};
  if (a.adaptation.on() && a.adaptation.input_trigger()) {  // version 3
    o["adaptation"]["input_threshold"] = a.adaptation.input_threshold;
    o["adaptation"]["input_hold"] = a.adaptation.input_hold;
  }
  if (a.adaptation.on() && a.adaptation.alarm_fall_time > 0.0)  // version 4
    o["adaptation"]["alarm_fall_time"] = a.adaptation.alarm_fall_time;
  if (a.resistance_prior.on())  // version 5
    o["resistance_prior"] = {{"rolling_resistance", a.resistance_prior.rolling_resistance},
                             {"range", {a.resistance_prior.low, a.resistance_prior.high}}};
  return o;
}

obs::Augmentation augmentation_from(const JsonReader& r, const json& j, const std::string& path) {
  obs::Augmentation a;
  a.name = r.string(j, "name", path);
  const json& ds = r.at(j, "disturbances", path);
  if (!ds.is_array()) r.fail(path + "disturbances", "expected an array");
  // As the augmentation file (augmentation_loader.cpp): at least one disturbance, each kind once.
  if (ds.empty()) r.fail(path + "disturbances", "empty; allowed: at least one disturbance, each kind once");
  for (std::size_t i = 0; i < ds.size(); ++i) {
    const std::string p = path + "disturbances[" + std::to_string(i) + "].";
    obs::DisturbanceSpec s;
    const std::string kind = r.string(ds[i], "kind", p);
    try {
      s.kind = obs::parse_disturbance(kind);
    } catch (const std::invalid_argument& e) {
      r.fail(p + "kind", e.what());
    }
    for (const obs::DisturbanceSpec& o : a.states)
      if (o.kind == s.kind) r.fail(p + "kind", "'" + kind + "' is listed twice; allowed: each kind once");
    s.time_constant = r.number(ds[i], "time_constant", p);
    s.process_weight = r.number(ds[i], "process_weight", p);
    if (ds[i].contains("prior_std")) s.prior_std = r.number(ds[i], "prior_std", p);  // absent in older files: 0
    if (!(s.prior_std >= 0.0)) r.fail(p + "prior_std", "expected a standard deviation >= 0 (0: not given)");
    // All or none, as the augmentation file (augmentation_loader.cpp): the time-varying gain needs every one.
    if (!a.states.empty() && (s.prior_std > 0.0) != (a.states.front().prior_std > 0.0))
      r.fail(p + "prior_std", "given for some disturbances only; allowed: > 0 on every disturbance or on none");
    a.states.push_back(s);
  }
  if (j.contains("resistance_prior")) {  // version 5 (checked by the caller); as the augmentation file
    const std::string p = path + "resistance_prior.";
    const json& t = j["resistance_prior"];
    if (!t.is_object()) r.fail(path + "resistance_prior", "expected an object with rolling_resistance, range");
    const std::string allowed = "allowed: a coefficient in [0, " + json(obs::kMaxRollingResistancePrior).dump() + "]";
    obs::ResistancePrior& pr = a.resistance_prior;
    pr.given = true;
    pr.rolling_resistance = r.number(t, "rolling_resistance", p);
    const Eigen::VectorXd lh = r.vector(t, "range", 2, p);
    pr.low = lh(0), pr.high = lh(1);
    for (const auto& [key, v] : {std::pair<const char*, double>{"rolling_resistance", pr.rolling_resistance}, {"range", pr.low}, {"range", pr.high}})
      if (!(v >= 0.0 && v <= obs::kMaxRollingResistancePrior)) r.fail(p + key, "found " + json(v).dump() + "; " + allowed);
    if (!(pr.low <= pr.rolling_resistance && pr.rolling_resistance <= pr.high))
      r.fail(p + "range", "allowed: [low, high] with low <= rolling_resistance <= high");
    bool total = false;
    for (const obs::DisturbanceSpec& s : a.states) total = total || s.kind == obs::Disturbance::resistance_total;
    if (!total) r.fail(path + "resistance_prior", "allowed only with a resistance_total disturbance");
  }
  if (j.contains("adaptation")) {  // absent in older files and when off: the fixed Qd
    const std::string p = path + "adaptation.";
    const json& t = j["adaptation"];
    if (!t.is_object()) r.fail(path + "adaptation", "expected an object with floor, window, fall_time");
    if (!a.has_prior()) r.fail(path + "adaptation", "allowed only with prior_std on every disturbance (the time-varying gain)");
    for (const auto& [key, value] : t.items())  // as the augmentation file: unknown keys refused
      if (key != "floor" && key != "window" && key != "fall_time" && key != "input_threshold" && key != "input_hold" &&
          key != "alarm_fall_time")
        r.fail(p + key, "unknown key; allowed: floor, window, fall_time, input_threshold, input_hold, alarm_fall_time");
    a.adaptation.floor = r.number(t, "floor", p);
    a.adaptation.window = r.number(t, "window", p);
    a.adaptation.fall_time = r.number(t, "fall_time", p);
    if (!(a.adaptation.floor > 0.0 && a.adaptation.floor < 1.0)) r.fail(p + "floor", "allowed: 0 < floor < 1");
    if (!(a.adaptation.window > 0.0 && a.adaptation.window <= obs::kMaxNisWindow))  // augmented_tv_observer.hpp
      r.fail(p + "window", "found " + json(a.adaptation.window).dump() + "; allowed: a window in (0, " +
                               json(obs::kMaxNisWindow).dump() + "] s");
    if (!(a.adaptation.fall_time > 0.0)) r.fail(p + "fall_time", "allowed: a fall time > 0 s");
    if (t.contains("input_threshold") != t.contains("input_hold"))  // docs/observer.md sec. 11.3
      r.fail(p + (t.contains("input_threshold") ? "input_hold" : "input_threshold"),
             "missing; allowed: input_threshold and input_hold together (the input trigger) or neither");
    if (t.contains("input_threshold")) {
      a.adaptation.input_threshold = r.number(t, "input_threshold", p);
      a.adaptation.input_hold = r.number(t, "input_hold", p);
      if (!(a.adaptation.input_threshold > 0.0 && std::isfinite(a.adaptation.input_threshold)))
        r.fail(p + "input_threshold", "found " + json(a.adaptation.input_threshold).dump() +
                                          "; allowed: a steering-torque threshold > 0 N m");
      if (!(a.adaptation.input_hold >= 0.0 && a.adaptation.input_hold <= obs::kMaxNisWindow))
        r.fail(p + "input_hold", "found " + json(a.adaptation.input_hold).dump() + "; allowed: a hold in [0, " +
                                     json(obs::kMaxNisWindow).dump() + "] s");
    }
    if (t.contains("alarm_fall_time")) {  // docs/observer.md sec. 11.6
      a.adaptation.alarm_fall_time = r.number(t, "alarm_fall_time", p);
      if (!(a.adaptation.alarm_fall_time > 0.0 && std::isfinite(a.adaptation.alarm_fall_time)))
        r.fail(p + "alarm_fall_time", "found " + json(a.adaptation.alarm_fall_time).dump() +
                                          "; allowed: a fall time after an alarm > 0 s");
    }
  }
  return a;
}

}  // namespace

std::string augmented_gain_json(const obs::AugmentedDesign& d, const std::string& vehicle_hash) {
  json j;
  j["format"] = kFormat;
  const obs::NoiseAdaptation& ad = d.augmentation.adaptation;
  j["version"] = d.augmentation.resistance_prior.on() ? kVersionPrior
                 : !ad.on()                    ? kVersion
                 : ad.alarm_fall_time > 0.0 ? kVersionAlarmFall
                 : ad.input_trigger()       ? kVersionInputTrigger
                                            : kVersionAdaptive;
  if (!vehicle_hash.empty()) j["vehicle_hash"] = vehicle_hash;  // gain_io.hpp, "Provenance"
  j["base"] = json::parse(gain_json(d.base));
  j["augmentation"] = augmentation_object(d.augmentation);
  j["states"] = d.states();
  j["A"] = mat(d.model.A);
  j["B"] = mat(d.model.B);
  j["C"] = mat(d.model.C);
  j["D"] = mat(d.model.D);
  j["Q"] = mat(d.model.Q);
  j["state_scale"] = vec(d.model.state_scale);
  j["G"] = mat(d.G);
  j["observer_eigenvalues"] = cvec(d.observer_eigenvalues);
  j["riccati_residual"] = d.riccati_residual;
  j["observability"] = observability_summary(d.observability, d.augmentation);
  if (d.L.size() > 0)
    j["discrete"] = {{"dt", d.dt}, {"form", "current_estimate"}, {"Ad", mat(d.Ad)}, {"Bd", mat(d.Bd)},
                     {"L", mat(d.L)}, {"eigenvalues", cvec(d.discrete_eigenvalues)},
                     {"riccati_residual", d.discrete_riccati_residual},
                     // The time-varying runtime's data (augmented_tv_observer.hpp): the DARE's Qd, Rd
                     // and steady a-priori P; its prior is state_scale and the prior_std values.
                     {"Qd", mat(d.Qd)}, {"Rd", mat(d.Rd)}, {"P", mat(d.P)}};
  return j.dump(2) + "\n";
}

std::string augmented_observability_json(const obs::AugmentedObservability& o, const obs::Augmentation& a) {
  json j = observability_summary(o, a);
  j["undetectable_disturbances"] = kinds(a, o.undetectable_disturbances);
  std::vector<std::string> decoupled, weakest;
  for (int i : o.decoupled) decoupled.push_back(obs::augmented_state_name(a, i));
  for (int i : o.gramian_weakest_states) weakest.push_back(obs::augmented_state_name(a, i));
  j["decoupled_state_names"] = decoupled;
  std::vector<std::string> unobservable;
  for (int i : o.unobservable_states) unobservable.push_back(obs::augmented_state_name(a, i));
  j["unobservable_states"] = unobservable;
  j["gramian"] = detail::gramian_object(o.horizon, o.gramian_lambda_min, o.gramian_lambda_max, o.gramian_condition,
                                        o.gramian_weakest_direction, weakest);
  json states = json::array();
  for (int i = 0; i < a.size(); ++i) {
    const obs::DisturbanceSpec& s = a.states[static_cast<std::size_t>(i)];
    const auto in = [i](const std::vector<int>& v) { return std::find(v.begin(), v.end(), i) != v.end(); };
    const bool random_walk = s.time_constant == 0.0;
    states.push_back({{"kind", obs::to_string(s.kind)},
                      {"unit", obs::unit_of(s.kind)},
                      {"process", random_walk ? "random_walk" : "gauss_markov"},
                      {"time_constant", s.time_constant},
                      {"eigenvalue", random_walk ? 0.0 : -1.0 / s.time_constant},  // A_d's (augmentation.hpp)
                      {"in_unobservable_mode", in(o.unobservable_disturbances)},
                      {"in_undetectable_mode", in(o.undetectable_disturbances)},
                      {"information", o.disturbance_information(i)}});
  }
  j["disturbances"] = states;
  return j.dump(2);
}

void write_augmented_gain_json(const std::string& path, const obs::AugmentedDesign& d, const std::string& vehicle_hash) {
  const std::string text = augmented_gain_json(d, vehicle_hash);
  write_file_atomic(path, [&](std::ostream& os) { os << text; });
}

obs::AugmentedDesign parse_augmented_gain_json(const std::string& text, const std::string& source_name) {
  const json j = detail::parse_json_text(text, source_name);
  const JsonReader r{source_name};
  const std::string fmt = r.string(j, "format");
  if (fmt != kFormat) r.fail("format", "found '" + fmt + "'; allowed: '" + std::string(kFormat) + "'");
  const double version = r.number(j, "version");
  if (version != kVersion && version != kVersionAdaptive && version != kVersionInputTrigger && version != kVersionAlarmFall &&
      version != kVersionPrior)
    r.fail("version", "allowed: 1, 2, 3, 4 or 5");
  const bool prior = r.at(j, "augmentation", "").contains("resistance_prior");
  if (prior != (version == kVersionPrior))
    r.fail("version", "found " + std::to_string(static_cast<int>(version)) +
                          (prior ? " with augmentation.resistance_prior; allowed: 5" : " without augmentation.resistance_prior; allowed: 1..4"));
  // The version the keys allow (the writer's choice above): 4 with alarm_fall_time (with or without the
  // trigger), else 3 with input_threshold, else 1 or 2; each refusal names the version the file's keys allow.
  const bool trigger = has_adaptation_key(r, j, "input_threshold"), alarm_fall = has_adaptation_key(r, j, "alarm_fall_time");
  const std::string found = "found " + std::to_string(static_cast<int>(version));  // one of 1..5 (checked above)
  if (!prior) {  // versions 1..4: the adaptation keys fix the version (version 5 allows any)
    if (alarm_fall && version != kVersionAlarmFall)
      r.fail("version", found + " with augmentation.adaptation.alarm_fall_time; allowed: 4");
    else if (!alarm_fall && version == kVersionAlarmFall)
      r.fail("version", found + " without augmentation.adaptation.alarm_fall_time; allowed: " +
                            (trigger ? "3 (with input_threshold)" : "1 or 2"));
    else if (!alarm_fall && trigger && version != kVersionInputTrigger)
      r.fail("version", found + " with augmentation.adaptation.input_threshold; allowed: 3 (4 with alarm_fall_time)");
    else if (!alarm_fall && !trigger && version == kVersionInputTrigger)
      r.fail("version", found + " without augmentation.adaptation.input_threshold; allowed: 1 or 2");
  }
  obs::AugmentedDesign d;
  d.base = parse_gain_json(r.at(j, "base", "").dump(), source_name + " (base)");
  d.augmentation = augmentation_from(r, r.at(j, "augmentation", ""), "augmentation.");
  const Eigen::Index n = ix::n + d.augmentation.size(), m = d.base.outputs();
  if (r.number(j, "states") != static_cast<double>(n)) r.fail("states", "does not match 14 + the disturbances");
  d.model.A = r.matrix(j, "A", n, n);
  d.model.B = r.matrix(j, "B", n, iu::n);
  d.model.C = r.matrix(j, "C", m, n);
  d.model.D = r.matrix(j, "D", m, iu::n);
  d.model.Q = r.matrix(j, "Q", n, n);
  d.model.state_scale = r.vector(j, "state_scale", n);
  d.G = r.matrix(j, "G", n, m);
  d.observer_eigenvalues = r.complex_vector(j, "observer_eigenvalues");
  d.riccati_residual = r.number(j, "riccati_residual");
  const json& o = r.at(j, "observability", "");
  d.observability.detectable = r.boolean(o, "detectable", "observability.");
  d.observability.gramian_lambda_min = r.number(o, "gramian_lambda_min", "observability.");
  d.observability.disturbance_information =
      r.vector(o, "disturbance_information", d.augmentation.size(), "observability.");
  if (o.contains("decoupled_states")) {
    const Eigen::VectorXd dec = r.vector(o, "decoupled_states", static_cast<Eigen::Index>(o.at("decoupled_states").size()), "observability.");
    for (Eigen::Index i = 0; i < dec.size(); ++i) {
      if (!(dec(i) >= 0.0 && dec(i) < static_cast<double>(n) && dec(i) == std::floor(dec(i))))
        r.fail("observability.decoupled_states", "expected state indices in [0, " + std::to_string(n) + ")");
      d.observability.decoupled.push_back(static_cast<int>(dec(i)));
    }
  }
  if (j.contains("discrete")) {
    const json& dj = j.at("discrete");
    d.dt = r.number(dj, "dt", "discrete.");
    if (!(d.dt > 0.0)) r.fail("discrete.dt", "expected a sample time > 0 s");
    d.Ad = r.matrix(dj, "Ad", n, n, "discrete.");
    d.Bd = r.matrix(dj, "Bd", n, iu::n, "discrete.");
    d.L = r.matrix(dj, "L", n, m, "discrete.");
    d.discrete_eigenvalues = r.complex_vector(dj, "eigenvalues", "discrete.");
    d.discrete_riccati_residual = r.number(dj, "riccati_residual", "discrete.");
    if (dj.contains("Qd")) {  // absent in files written before the time-varying runtime
      d.Qd = r.matrix(dj, "Qd", n, n, "discrete.");
      d.Rd = r.matrix(dj, "Rd", m, m, "discrete.");
      d.P = r.matrix(dj, "P", n, n, "discrete.");
    } else if (d.augmentation.has_prior()) {  // the time-varying gain would have no Qd, Rd to run on
      r.fail("discrete.Qd", "missing; required with the augmentation's prior_std (the time-varying gain)");
    }
    if (d.augmentation.adaptation.on() && d.augmentation.adaptation.window < d.dt)  // N = window / dt >= 1
      r.fail("augmentation.adaptation.window", "found " + json(d.augmentation.adaptation.window).dump() +
                                                   " s; allowed: at least the sample time discrete.dt = " + json(d.dt).dump() + " s");
  }
  return d;
}

obs::AugmentedDesign load_augmented_gain_json(const std::string& path) {
  return parse_augmented_gain_json(detail::read_text_file(path), path);
}

}  // namespace moto::io
