// The fifth fresh held-out danger set (docs/danger_history.md, "A fifth fresh held-out set (2026-12-16)"):
// its four parts, each made by an engineer who did not see the others' runs: 13 lowsides and 4 falls,
// 9 highsides and 7 falls, and two halves of 16 safe runs.
#pragma once

#include "danger_fifth_set_highsides.hpp"
#include "danger_fifth_set_lowsides.hpp"
#include "danger_fifth_set_safe_first.hpp"
#include "danger_fifth_set_safe_second.hpp"
