// The extra part of the tenth fresh held-out danger set (docs/danger_history.md, "A tenth fresh held-out set
// (2026-12-18)", "Extra part: eased releases"): the scenario names, frozen with their plant-truth labels before any
// monitor ran on them. A seventh part, made apart from the other six; after the review its one run is a held rear
// lock in a short wet clothoid entry (the "eased" release keeps the rear locked).
#pragma once

#include <set>
#include <string>

namespace moto::test {
inline const std::set<std::string> kTenthExtra = {
    "lowside_eased_rear_lock_release_clothoid_wet_58p7413kph",
};
}  // namespace moto::test
