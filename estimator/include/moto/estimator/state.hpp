// State, input and coordinate layouts (docs/model.md sec. 2, eq. (3e)). Index names are the only way
// code addresses these vectors.
#pragma once

#include <Eigen/Core>
#include <array>

namespace moto {

/// Extended state X, eq. (3e), paper order, 14 entries.
/// Units: angles [rad], v_x v_y [m/s], rates [rad/s], tyre forces [N].
namespace ix {
constexpr int psi = 0, phi = 1, delta = 2;
constexpr int v_x = 3, v_y = 4, psi_dot = 5, phi_dot = 6, delta_dot = 7, thf_dot = 8, thr_dot = 9;
constexpr int F_fx = 10, F_rx = 11, F_fy = 12, F_ry = 13;
constexpr int v0 = 3;   ///< first generalized speed in X
constexpr int n = 14;
}  // namespace ix

/// Inputs u = [tau, tau_D, tau_Bf, tau_Br] [N m]; brake torques are magnitudes >= 0 in `corrected`.
namespace iu {
constexpr int tau = 0, tau_D = 1, tau_Bf = 2, tau_Br = 3;
constexpr int n = 4;
}  // namespace iu

/// Generalized coordinates q = [x, y, psi, phi, delta, theta_f, theta_r] and speeds v (7 each).
namespace iq {
constexpr int x = 0, y = 1, psi = 2, phi = 3, delta = 4, thf = 5, thr = 6;
constexpr int n = 7;
}  // namespace iq

/// Full trajectory state: X (14) followed by x, y [m] of point V in O.
namespace ifull {
constexpr int x = 14, y = 15;
constexpr int n = 16;
}  // namespace ifull

template <class T> using Vec3 = Eigen::Matrix<T, 3, 1>;
template <class T> using Mat3 = Eigen::Matrix<T, 3, 3>;
template <class T> using Vec7 = Eigen::Matrix<T, 7, 1>;
template <class T> using Mat7 = Eigen::Matrix<T, 7, 7>;
template <class T> using StateT = Eigen::Matrix<T, ix::n, 1>;
template <class T> using InputT = Eigen::Matrix<T, iu::n, 1>;

using State = StateT<double>;       ///< X, 14x1
using Input = InputT<double>;       ///< u, 4x1
using FullState = Eigen::Matrix<double, ifull::n, 1>;  ///< [X; x; y], 16x1

/// Human-readable names and units of X, for CSV headers and reports.
extern const std::array<const char*, ix::n> kStateNames;
extern const std::array<const char*, ix::n> kStateUnits;
extern const std::array<const char*, iu::n> kInputNames;

}  // namespace moto
