// The travelled station of a run (docs/danger.md, "Scenario keys"): where the machine is along its
// path, the road station at which an `[[input]]` action starts. One accumulator for the rider's event
// clock (rider::with_input_events) and the danger benchmark's cause onset (danger::cause_onset), so
// that the two place an action at the same sample.
#pragma once

#include <cmath>

namespace moto::rider {

/// station_0 = x_0, station_k = station_{k-1} + hypot(x_k - x_{k-1}, y_k - y_{k-1}): x_0 [m] the
/// first position's x, then the path length of the successive ground positions (x, y) [m].
class TravelledStation {
 public:
  /// Takes the next ground position (x, y) [m]; returns the station [m] there.
  double add(double x, double y) {
    station_ = started_ ? station_ + std::hypot(x - x_, y - y_) : x;
    started_ = true;
    x_ = x;
    y_ = y;
    return station_;
  }

 private:
  bool started_ = false;
  double x_ = 0.0, y_ = 0.0;  ///< [m] the previous position
  double station_ = 0.0;      ///< [m]
};

}  // namespace moto::rider
