// The second 16 safe runs of the fifth fresh held-out danger set (docs/danger.md, "A fifth fresh held-out set
// (2026-12-16)", "Safe runs, second half"): the scenario names, frozen with their plant-truth labels before any monitor
// ran on them. One of four parts made apart; danger_fifth_set.hpp joins them.
#pragma once

#include <set>
#include <string>

namespace moto::test {
inline const std::set<std::string> kFifthSafeSecond = {
};
}  // namespace moto::test
