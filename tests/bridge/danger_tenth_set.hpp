// The tenth fresh held-out danger set (docs/danger_history.md, "A tenth fresh held-out set (2026-12-18)"):
// its nine parts, each made by an engineer who did not see the others' runs: lowsides, three small parts of
// lowsides (a held rear lock in a clothoid; gradual grip loss; an engine brake in a lane change), highsides, falls,
// and three thirds of the safe runs.
#pragma once

#include <set>
#include <string>

#include "danger_tenth_set_extra.hpp"
#include "danger_tenth_set_extra2.hpp"
#include "danger_tenth_set_extra3.hpp"
#include "danger_tenth_set_falls.hpp"
#include "danger_tenth_set_highsides.hpp"
#include "danger_tenth_set_lowsides.hpp"
#include "danger_tenth_set_safe1.hpp"
#include "danger_tenth_set_safe2.hpp"
#include "danger_tenth_set_safe3.hpp"

namespace moto::test {
/// The names of the tenth fresh set's runs, all nine parts.
inline std::set<std::string> tenth_fresh() {
  std::set<std::string> v;
  for (const auto* part : {&kTenthLowsides, &kTenthExtra, &kTenthExtra2, &kTenthExtra3, &kTenthHighsides,
                           &kTenthFalls, &kTenthSafe1, &kTenthSafe2, &kTenthSafe3})
    v.insert(part->begin(), part->end());
  return v;
}
}  // namespace moto::test
