// Target paths of the rider (ground plane, frame O of docs/model.md sec. 1: x forward at the start, y to the
// left, headings about z up). A path is a smooth plane curve c(sigma) of a scalar parameter sigma,
// the "station" [m]; the rider projects the vehicle's point V onto it locally (Newton from the
// previous station), so closed curves such as a full circle are followed lap after lap without
// ambiguity.
#pragma once

#include <Eigen/Core>

#include "moto/io/scenario_spec.hpp"

#include <memory>
#include <string>

namespace moto::rider {

/// c(sigma) and its first two derivatives with respect to the station sigma.
struct PathSample {
  Eigen::Vector2d c;    ///< [m] point (x, y) in O
  Eigen::Vector2d dc;   ///< [m/m] dc/dsigma (never zero)
  Eigen::Vector2d ddc;  ///< [m/m^2] d^2c/dsigma^2
};

/// Geometry of the path at one station.
struct PathPoint {
  double station = 0.0;    ///< [m] sigma
  Eigen::Vector2d c = Eigen::Vector2d::Zero();  ///< [m] point (x, y) in O
  double heading = 0.0;    ///< [rad] tangent direction, from x of O about z up
  double curvature = 0.0;  ///< [1/m] signed curvature, > 0 when the path turns left
  double speed = 1.0;      ///< [m/m] |dc/dsigma|: path length per unit station
};

/// The vehicle relative to the path: its projection and the errors the rider feeds back.
struct PathError {
  PathPoint point;       ///< nearest point of the path (local projection)
  double lateral = 0.0;  ///< [m] e_y: signed distance of V from the path, > 0 when V is left of it
  double heading = 0.0;  ///< [rad] e_psi = psi - path heading, wrapped to (-pi, pi]
};

class Path {
 public:
  virtual ~Path() = default;
  /// c, c', c'' at station sigma (any real sigma; paths extend as straight lines before their start).
  virtual PathSample sample(double sigma) const = 0;
  /// Station at which projection starts when there is no previous one: the parameter of the point
  /// nearest to (x, y) among the path's initial straight (all paths here start along +x).
  virtual double initial_station(double x, double y) const = 0;
  /// One-line human-readable description ("lane change 3.5 m over 83.3 m from x = 27.8 m").
  virtual std::string describe() const = 0;
};

/// Geometry at sigma: heading atan2(c'), curvature (c' x c'')/|c'|^3.
PathPoint evaluate(const Path& path, double sigma);

/// Nearest point to (x, y) near station `sigma_guess`: Newton on (P - c(sigma)) . c'(sigma) = 0
/// with steps limited to a quarter of the local radius of curvature, converged to 1e-10 m.
PathError project(const Path& path, double x, double y, double psi, double sigma_guess);

/// Station reached by moving `distance` [m] along the path from station sigma (first order in
/// distance / radius of curvature; used for preview only).
double station_ahead(const PathPoint& from, double distance);

/// Wrap an angle to (-pi, pi] [rad].
double wrap_angle(double a);

/// Straight line y = y0 along +x; station = x.
std::shared_ptr<const Path> make_straight_path(double y0 = 0.0);

/// Lateral-offset shapes S(s), s in [0, 1], S(0) = 0, S(1) = 1 (a scenario-file value, so declared
/// on the io layer: moto/io/scenario_spec.hpp).
using io::LaneChangeShape;
const char* to_string(LaneChangeShape);

/// y(x) = y0 + offset S((x - x_start)/length), clamped to S(0) and S(1) outside; station = x.
/// offset [m] > 0 moves to the left; length [m] > 0.
std::shared_ptr<const Path> make_lane_change_path(double x_start, double length, double offset,
                                                  LaneChangeShape shape = LaneChangeShape::quintic,
                                                  double y0 = 0.0);

/// Straight along +x at y = y0 up to x_entry, then a circle of radius R [m] (tangent at the entry)
/// turning left (+1) or right (-1), lap after lap; station = path length (= x before the entry).
std::shared_ptr<const Path> make_turn_path(double x_entry, double radius, int direction, double y0 = 0.0);

/// As make_turn_path, entered through a clothoid: from x_entry the curvature ramps linearly from 0
/// to direction / radius over entry_length [m] in (0, 2 radius], then the tangent circle; entry_length
/// 0 is the curvature step above. Station = path length (clothoid_turn_path.cpp).
std::shared_ptr<const Path> make_clothoid_turn_path(double x_entry, double radius, int direction, double entry_length,
                                                   double y0 = 0.0);

/// Straight along +x at y = y0 up to x_start, then an endless slalom: quintic lane changes of
/// offset [m] (> 0: first to the left) and back, each over half the wavelength [m] > 0; C2, the
/// peak lateral acceleration at speed v is |offset| (10 / sqrt 3) (2 v / wavelength)^2. Station = x
/// (slalom_path.cpp).
std::shared_ptr<const Path> make_slalom_path(double x_start, double wavelength, double offset, double y0 = 0.0);

}  // namespace moto::rider
