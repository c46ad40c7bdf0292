#include "moto/rider/replay.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace moto::rider {

namespace {

// Relative slack on sample times (see Replay): far above round-off of k * dt, far below a period.
constexpr double kTimeSlack = 1e-9;

}  // namespace

InputRecord input_record(const Trajectory& tr, const std::string& source) {
  InputRecord r;
  r.source = source;
  r.t = tr.t;
  r.u = tr.u;
  return r;
}

Replay::Replay(InputRecord record) : rec_(std::move(record)) {
  if (rec_.t.empty() || rec_.t.size() != rec_.u.size())
    throw std::invalid_argument("moto::rider::Replay: empty record or times/inputs of different lengths");
  double period = 1.0;  // [s] used for a one-sample record
  if (rec_.t.size() > 1) {
    period = rec_.t[1] - rec_.t[0];
    for (std::size_t k = 1; k < rec_.t.size(); ++k) period = std::min(period, rec_.t[k] - rec_.t[k - 1]);
  }
  slack_ = kTimeSlack * period;
}

Input Replay::operator()(double t, const FullState&) const {
  if (t < rec_.t.front() - slack_)
    throw std::invalid_argument("moto::rider::Replay: t = " + std::to_string(t) + " s before the record's start " +
                                std::to_string(rec_.t.front()) + " s (" + rec_.source + ")");
  const auto it = std::upper_bound(rec_.t.begin(), rec_.t.end(), t + slack_);
  return rec_.u[static_cast<std::size_t>(it - rec_.t.begin()) - 1];
}

}  // namespace moto::rider
