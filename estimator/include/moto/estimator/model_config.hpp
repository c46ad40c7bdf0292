// Configuration of one model run: a value, never a global.
#pragma once

#include <string>

namespace moto {

/// Generalized speeds (docs/model.md sec. 2): `body` = velocity of V in V axes (default), `inertial` = dq/dt.
enum class Formulation { body, inertial };
/// Applied-force profile (docs/model.md sec. 6).
enum class ForceProfile { corrected, paper };
/// Contact-point geometry (docs/model.md sec. 8.1).
enum class ContactGeometry { exact, paper };
/// Steady-state tyre law (docs/model.md sec. 8.4).
enum class TyreLaw { mfmc, linear };

struct ModelConfig {
  Formulation formulation = Formulation::body;
  ForceProfile profile = ForceProfile::corrected;
  ContactGeometry contact = ContactGeometry::exact;
  TyreLaw tyre_law = TyreLaw::mfmc;
  bool combined_slip = true;   ///< docs/model.md sec. 8.4 combined-slip switch; independent of the profile here (paper() turns it off)
  double v_min = 1.0;          ///< [m/s] floor of V_ref in slips and relaxation rates (docs/model.md sec. 8.3)
  double brake_sign_speed = 0.1;  ///< [rad/s] spin rate scale of the smooth sign of brake torques (docs/model.md sec. 6)
  /// Tyre loads from the state's longitudinal balance (quasi-static load transfer, docs/observer.md
  /// sec. 12.1) instead of the static eq. (10) loads. Off: the paper's model.
  bool load_transfer = false;
  /// c_theta [rad/N], >= 0: the IMU measurement model (sensors.hpp) sees the rear body pitched by the
  /// quasi-static suspension pitch theta = c_theta dF_z of the longitudinal load transfer
  /// (suspension_pitch.hpp, docs/observer.md sec. 12.2). 0 (default): no pitch, the paper's model.
  double pitch_compliance = 0.0;

  /// The paper's literal settings (Table 01): paper profile, paper contact, no combined slip.
  static ModelConfig paper() {
    ModelConfig c;
    c.profile = ForceProfile::paper;
    c.contact = ContactGeometry::paper;
    c.combined_slip = false;
    return c;
  }
};

/// Throws std::invalid_argument unless v_min > 0 and brake_sign_speed > 0 (both divide) and
/// pitch_compliance is finite and >= 0.
void validate(const ModelConfig& cfg);

const char* to_string(Formulation);
const char* to_string(ForceProfile);
const char* to_string(ContactGeometry);
const char* to_string(TyreLaw);
/// Parse from the names above; throws std::invalid_argument naming the allowed values.
Formulation parse_formulation(const std::string&);
ForceProfile parse_force_profile(const std::string&);
ContactGeometry parse_contact_geometry(const std::string&);
TyreLaw parse_tyre_law(const std::string&);

}  // namespace moto
