// Open-loop replay of a recorded input series u(t_k), piecewise constant from each recorded sample
// time to the next. Run on the same sample grid (moto::simulate calls its policy at t_k = k dt and
// holds the result), a replay reproduces the recorded run exactly: the integrator sees the same
// inputs over the same intervals.
#pragma once

#include "moto/estimator/simulate.hpp"
#include "moto/estimator/state.hpp"
#include "moto/io/input_record.hpp"

#include <string>
#include <vector>

namespace moto::rider {

// The record and its CSV reader live on the io layer (moto/io/input_record.hpp).
using io::InputRecord;
using io::read_input_record;

/// The inputs of a trajectory as a record.
InputRecord input_record(const Trajectory& tr, const std::string& source = "trajectory");

/// u(t) = u[k] for t[k] <= t < t[k+1] (a time within 1e-9 of a period of t[k+1] counts as reached);
/// the last input is held after the last sample. Throws std::invalid_argument for an empty record or
/// t before t[0] (by more than that slack).
class Replay {
 public:
  explicit Replay(InputRecord record);
  Input operator()(double t, const FullState& Z) const;
  const InputRecord& record() const { return rec_; }

 private:
  InputRecord rec_;
  double slack_ = 0.0;  ///< [s]
};

}  // namespace moto::rider
