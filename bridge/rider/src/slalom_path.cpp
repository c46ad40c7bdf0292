// A slalom (path.hpp, make_slalom_path): straight along +x at y = y0 up to x_start, then quintic
// lane changes of the offset d to the left and back, each over half the wavelength lambda, without
// end: y = y0 + d S(f) on even half-waves, y0 + d (1 - S(f)) on odd ones, f the fraction of the
// half-wave, S(f) = 10 f^3 - 15 f^4 + 6 f^5 (slope and curvature zero at every gate, so the path is
// C2). Station = x.
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "moto/rider/path.hpp"

namespace moto::rider {

namespace {

class SlalomPath final : public Path {
 public:
  SlalomPath(double x_start, double wavelength, double offset, double y0)
      : xs_(x_start), half_(0.5 * wavelength), d_(offset), y0_(y0) {
    if (!(wavelength > 0.0) || !std::isfinite(wavelength)) throw std::invalid_argument("slalom: wavelength must be > 0 m");
    if (!std::isfinite(x_start) || !std::isfinite(offset) || !std::isfinite(y0))
      throw std::invalid_argument("slalom: non-finite parameter");
  }
  PathSample sample(double x) const override {
    const double u = (x - xs_) / half_;  // half-waves since the start
    if (u <= 0.0) return {Eigen::Vector2d(x, y0_), Eigen::Vector2d(1.0, 0.0), Eigen::Vector2d::Zero()};
    const double n = std::floor(u), f = u - n;
    const double sg = std::fmod(n, 2.0) == 0.0 ? 1.0 : -1.0;  // +1 outbound (to the left for d > 0), -1 back
    const double S = f * f * f * (10.0 - 15.0 * f + 6.0 * f * f);
    const double dS = 30.0 * f * f * (1.0 - f) * (1.0 - f);
    const double ddS = 60.0 * f * (1.0 - f) * (1.0 - 2.0 * f);
    const double y = sg > 0.0 ? d_ * S : d_ * (1.0 - S);
    return {Eigen::Vector2d(x, y0_ + y), Eigen::Vector2d(1.0, sg * d_ * dS / half_),
            Eigen::Vector2d(0.0, sg * d_ * ddS / (half_ * half_))};
  }
  double initial_station(double x, double) const override { return x; }
  std::string describe() const override {
    std::ostringstream os;
    os.precision(6);
    os << "slalom of " << d_ << " m, wavelength " << 2.0 * half_ << " m, from x = " << xs_ << " m";
    return os.str();
  }

 private:
  double xs_, half_, d_, y0_;
};

}  // namespace

std::shared_ptr<const Path> make_slalom_path(double x_start, double wavelength, double offset, double y0) {
  return std::make_shared<SlalomPath>(x_start, wavelength, offset, y0);
}

}  // namespace moto::rider
