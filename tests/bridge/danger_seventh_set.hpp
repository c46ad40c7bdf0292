// The seventh fresh held-out danger set (docs/danger_history.md, "A seventh fresh held-out set (2026-12-17)"):
// its six parts, each made by an engineer who did not see the others' runs: lowsides, highsides,
// falls, and three thirds of the safe runs.
#pragma once

#include <set>
#include <string>

#include "danger_seventh_set_falls.hpp"
#include "danger_seventh_set_highsides.hpp"
#include "danger_seventh_set_lowsides.hpp"
#include "danger_seventh_set_safe_first.hpp"
#include "danger_seventh_set_safe_second.hpp"
#include "danger_seventh_set_safe_third.hpp"

namespace moto::test {
/// The names of the seventh fresh set's runs, all six parts.
inline std::set<std::string> seventh_fresh() {
  std::set<std::string> v;
  for (const auto* part : {&kSeventhLowsides, &kSeventhHighsides, &kSeventhFalls, &kSeventhSafeFirst, &kSeventhSafeSecond,
                           &kSeventhSafeThird})
    v.insert(part->begin(), part->end());
  return v;
}
}  // namespace moto::test
