// A turn entered through a clothoid (path.hpp, make_clothoid_turn_path): straight along
// +x at y = y0 up to x_entry, then the curvature ramps linearly from 0 to dir/R over the entry length
// L (a clothoid, heading h(s) = dir s^2 / (2 R L)), then the circle of radius R tangent at the
// clothoid's end, lap after lap. The curvature is continuous (the rider's steady-turn feedforward
// and the lean follow a ramp instead of a step); station = path length.
#include <array>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "moto/rider/path.hpp"

namespace moto::rider {

namespace {

// 8-point Gauss-Legendre nodes and weights on [-1, 1] (Abramowitz & Stegun 25.4.30): exact for
// polynomials of degree 15; cos h and sin h of the clothoid's heading h <= L / (2 R) <= 1 rad are
// entire with Taylor terms below 1/16! ~ 5e-14 beyond that degree, so the position error is far
// below the projection tolerance (1e-10 m per metre of path).
constexpr std::array<double, 4> kGlX{0.1834346424956498, 0.5255324099163290, 0.7966664774136267, 0.9602898564975363};
constexpr std::array<double, 4> kGlW{0.3626837833783620, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763};

class ClothoidTurnPath final : public Path {
 public:
  ClothoidTurnPath(double x_entry, double entry_length, double radius, int direction, double y0)
      : xe_(x_entry), L_(entry_length), R_(radius), dir_(direction), y0_(y0) {
    if (!(radius > 0.0) || !std::isfinite(radius)) throw std::invalid_argument("turn: radius must be > 0 m");
    if (!(entry_length > 0.0) || !(entry_length <= 2.0 * radius))
      throw std::invalid_argument("turn: entry length must be in (0, 2 radius] m (a clothoid turning at most 1 rad)");
    if (direction != 1 && direction != -1) throw std::invalid_argument("turn: direction must be +1 (left) or -1 (right)");
    if (!std::isfinite(x_entry) || !std::isfinite(y0)) throw std::invalid_argument("turn: non-finite parameter");
    const PathSample e = clothoid(L_);
    h_end_ = heading(L_);
    // Centre of the circle: R along the normal towards the turn, c_O = c_end + dir R (-sin h, cos h).
    centre_ = e.c + dir_ * R_ * Eigen::Vector2d(-std::sin(h_end_), std::cos(h_end_));
  }

  PathSample sample(double s) const override {
    if (s <= xe_) return {Eigen::Vector2d(s, y0_), Eigen::Vector2d(1.0, 0.0), Eigen::Vector2d::Zero()};
    const double u = s - xe_;  // [m] path length since the entry
    if (u <= L_) return clothoid(u);
    // Circle: h = h_end + dir (u - L) / R; c = c_O + dir R (sin h, -cos h), c' = (cos h, sin h).
    const double h = h_end_ + dir_ * (u - L_) / R_;
    const Eigen::Vector2d t(std::cos(h), std::sin(h)), n(-t.y(), t.x());
    return {centre_ + dir_ * R_ * Eigen::Vector2d(t.y(), -t.x()), t, dir_ * n / R_};
  }
  double initial_station(double x, double) const override { return std::min(x, xe_); }
  std::string describe() const override {
    std::ostringstream os;
    os.precision(6);
    os << (dir_ > 0 ? "left" : "right") << " turn of radius " << R_ << " m from x = " << xe_
       << " m through a clothoid of " << L_ << " m";
    return os.str();
  }

 private:
  double heading(double u) const { return dir_ * u * u / (2.0 * R_ * L_); }  // [rad] h(u), u in [0, L]

  /// The clothoid at path length u in [0, L] since the entry: c = (x_e, y0) + int_0^u (cos h, sin h).
  PathSample clothoid(double u) const {
    Eigen::Vector2d c(0.0, 0.0);
    for (std::size_t i = 0; i < kGlX.size(); ++i)
      for (double sgn : {-1.0, 1.0}) {
        const double w = 0.5 * u * (1.0 + sgn * kGlX[i]);
        c += 0.5 * u * kGlW[i] * Eigen::Vector2d(std::cos(heading(w)), std::sin(heading(w)));
      }
    const double h = heading(u), kappa = dir_ * u / (R_ * L_);  // [rad], [1/m] kappa = dh/du
    const Eigen::Vector2d t(std::cos(h), std::sin(h));
    return {Eigen::Vector2d(xe_, y0_) + c, t, kappa * Eigen::Vector2d(-t.y(), t.x())};
  }

  double xe_, L_, R_;
  int dir_;
  double y0_;
  double h_end_ = 0.0;
  Eigen::Vector2d centre_ = Eigen::Vector2d::Zero();
};

}  // namespace

std::shared_ptr<const Path> make_clothoid_turn_path(double x_entry, double radius, int direction, double entry_length,
                                                   double y0) {
  if (entry_length == 0.0) return make_turn_path(x_entry, radius, direction, y0);
  return std::make_shared<ClothoidTurnPath>(x_entry, entry_length, radius, direction, y0);
}

}  // namespace moto::rider
