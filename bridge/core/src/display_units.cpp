#include "moto/bridge/display_units.hpp"

#include <array>
#include <string>
#include <stdexcept>

#include "moto/estimator/state.hpp"
#include "moto/estimator/units.hpp"

namespace moto::bridge {

namespace {

using units::kMpsToKph;
using units::kRadToDeg;

// eq. (3e) order: psi, phi, delta, v_x, v_y, psi_dot, phi_dot, delta_dot, theta_f_dot, theta_r_dot,
// F_fx, F_rx, F_fy, F_ry.
const std::array<DisplayUnit, ix::n> kUnits = {{{"heading", "deg", kRadToDeg},
                                                {"lean", "deg", kRadToDeg},
                                                {"steer angle", "deg", kRadToDeg},
                                                {"forward speed", "km/h", kMpsToKph},
                                                {"lateral speed", "m/s", 1.0},
                                                {"yaw rate", "deg/s", kRadToDeg},
                                                {"roll rate", "deg/s", kRadToDeg},
                                                {"steer rate", "deg/s", kRadToDeg},
                                                {"front wheel spin", "rad/s", 1.0},
                                                {"rear wheel spin", "rad/s", 1.0},
                                                {"front longitudinal force", "N", 1.0},
                                                {"rear longitudinal force", "N", 1.0},
                                                {"front lateral force", "N", 1.0},
                                                {"rear lateral force", "N", 1.0}}};

}  // namespace

const DisplayUnit& display_unit(int state) {
  if (state < 0 || state >= ix::n) throw std::out_of_range("display_unit: no state " + std::to_string(state));
  return kUnits[static_cast<std::size_t>(state)];
}

}  // namespace moto::bridge
