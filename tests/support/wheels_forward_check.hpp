// No wheel turns backwards before a danger run's end or impact (a locked wheel is kappa = -1, with plant_truth.hpp's
// kBackwardsSlack), the check every held-out part's plant run shares. Test-only: include it in a Boost.Test module.
// Used by lowside_cause_check.hpp and fall_check.hpp.
#pragma once

#include <boost/test/unit_test.hpp>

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

}  // namespace moto::test
