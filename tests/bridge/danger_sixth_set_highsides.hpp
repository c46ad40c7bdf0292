// The highsides of the sixth fresh held-out danger set (docs/danger.md, "A sixth fresh held-out set
// (2026-12-16)", "Highsides"): the scenario names, frozen with their plant-truth labels before any monitor
// ran on them. One of six parts made apart; danger_sixth_set.hpp joins them.
#pragma once

#include <set>
#include <string>

namespace moto::test {
inline const std::set<std::string> kSixthHighsides = {
};
}  // namespace moto::test
