// The eleventh fresh held-out danger set (docs/danger_history.md, "An eleventh fresh held-out set (2026-12-18)"):
// its eleven parts, each made by an engineer who did not see the others' runs: two parts of lowsides with the front tyre
// first, two with the rear tyre first, highsides, two parts of falls, and four parts of the safe runs.
#pragma once

#include <set>
#include <string>

#include "danger_eleventh_set_falls.hpp"
#include "danger_eleventh_set_falls2.hpp"
#include "danger_eleventh_set_highsides.hpp"
#include "danger_eleventh_set_lowsides_front.hpp"
#include "danger_eleventh_set_lowsides_front2.hpp"
#include "danger_eleventh_set_lowsides_rear.hpp"
#include "danger_eleventh_set_lowsides_rear2.hpp"
#include "danger_eleventh_set_safe1.hpp"
#include "danger_eleventh_set_safe2.hpp"
#include "danger_eleventh_set_safe3.hpp"
#include "danger_eleventh_set_safe4.hpp"

namespace moto::test {
/// The names of the eleventh fresh set's runs, all eleven parts.
inline std::set<std::string> eleventh_fresh() {
  std::set<std::string> v;
  for (const auto* part : {&kEleventhLowsidesFront, &kEleventhLowsidesFront2, &kEleventhLowsidesRear,
                           &kEleventhLowsidesRear2, &kEleventhHighsides, &kEleventhFalls, &kEleventhFalls2,
                           &kEleventhSafe1, &kEleventhSafe2, &kEleventhSafe3, &kEleventhSafe4})
    v.insert(part->begin(), part->end());
  return v;
}
}  // namespace moto::test
