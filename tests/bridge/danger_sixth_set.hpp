// The sixth fresh held-out danger set (docs/danger_history.md, "A sixth fresh held-out set (2026-12-16)"):
// its six parts, each made by an engineer who did not see the others' runs: lowsides, highsides,
// falls, and three thirds of the safe runs.
#pragma once

#include "danger_sixth_set_falls.hpp"
#include "danger_sixth_set_highsides.hpp"
#include "danger_sixth_set_lowsides.hpp"
#include "danger_sixth_set_safe_first.hpp"
#include "danger_sixth_set_safe_second.hpp"
#include "danger_sixth_set_safe_third.hpp"
