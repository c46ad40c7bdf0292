// No wheel turns backwards before a danger run's end or impact (a locked wheel is kappa = -1, with plant_truth.hpp's
// kBackwardsSlack), the check every held-out part's plant run shares. Test-only: include it in a Boost.Test module.
// Used by lowside_cause_check.hpp, fall_check.hpp and the danger_eighth_set and danger_ninth_set safe parts.
#pragma once

#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <string>

#include "plant_truth.hpp"

namespace moto::test {

/// The wheels' slips of rec before t_end [s] (slip_extremes), each kappa at -1 - kBackwardsSlack or above. name: the
/// run's, for the messages.
inline SlipExtremes check_wheels_forward(const std::string& name, const runs::RunRecord& rec, double t_end) {
  const SlipExtremes sx = slip_extremes(rec, t_end);
  BOOST_TEST(sx.kf_min >= -1.0 - kBackwardsSlack, name << ": the front turns backwards");
  BOOST_TEST(sx.kr_min >= -1.0 - kBackwardsSlack, name << ": the rear turns backwards");
  return sx;
}

/// The same over the whole of a safe run's record, both wheels in one check (the spins run forwards too).
inline SlipExtremes check_wheels_forward_whole_run(const std::string& name, const runs::RunRecord& rec) {
  const SlipExtremes k = slip_extremes(rec, rec.samples.back().t + 1.0);
  BOOST_TEST((k.kf_min >= -1.0 - kBackwardsSlack && k.kr_min >= -1.0 - kBackwardsSlack),
             name << ": kappa down to " << std::min(k.kf_min, k.kr_min));
  return k;
}

}  // namespace moto::test
