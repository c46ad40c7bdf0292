#include "moto/estimator/model_config.hpp"

#include <cmath>
#include <stdexcept>

namespace moto {

const char* to_string(Formulation f) { return f == Formulation::body ? "body" : "inertial"; }
const char* to_string(ForceProfile p) { return p == ForceProfile::corrected ? "corrected" : "paper"; }
const char* to_string(ContactGeometry c) { return c == ContactGeometry::exact ? "exact" : "paper"; }
const char* to_string(TyreLaw l) { return l == TyreLaw::mfmc ? "mfmc" : "linear"; }

void validate(const ModelConfig& cfg) {
  if (!(cfg.v_min > 0.0) || !std::isfinite(cfg.v_min))
    throw std::invalid_argument("model config: v_min must be a finite speed > 0 m/s (it floors V_ref, docs/model.md sec. 8.3)");
  if (!(cfg.brake_sign_speed > 0.0) || !std::isfinite(cfg.brake_sign_speed))
    throw std::invalid_argument("model config: brake_sign_speed must be a finite spin rate > 0 rad/s (docs/model.md sec. 6)");
  if (!(cfg.pitch_compliance >= 0.0) || !std::isfinite(cfg.pitch_compliance))
    throw std::invalid_argument("model config: pitch_compliance must be a finite compliance >= 0 rad/N (docs/observer.md sec. 12.2)");
}

Formulation parse_formulation(const std::string& s) {
  if (s == "body") return Formulation::body;
  if (s == "inertial") return Formulation::inertial;
  throw std::invalid_argument("formulation '" + s + "': allowed values are body, inertial");
}
ForceProfile parse_force_profile(const std::string& s) {
  if (s == "corrected") return ForceProfile::corrected;
  if (s == "paper") return ForceProfile::paper;
  throw std::invalid_argument("force profile '" + s + "': allowed values are corrected, paper");
}
ContactGeometry parse_contact_geometry(const std::string& s) {
  if (s == "exact") return ContactGeometry::exact;
  if (s == "paper") return ContactGeometry::paper;
  throw std::invalid_argument("contact geometry '" + s + "': allowed values are exact, paper");
}
TyreLaw parse_tyre_law(const std::string& s) {
  if (s == "mfmc") return TyreLaw::mfmc;
  if (s == "linear") return TyreLaw::linear;
  throw std::invalid_argument("tyre law '" + s + "': allowed values are mfmc, linear");
}

}  // namespace moto
