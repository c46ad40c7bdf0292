// The one number formatter of moto's text outputs (truth logs, estimate files, status sidecars,
// error messages quoting a value): 17 significant digits, so that a double written and read back
// (strtod) is bit-identical, e.g. a recorded input series replays exactly (rider/replay.hpp).
#pragma once

#include <cmath>
#include <cstdio>
#include <string>

namespace moto::io {

/// v as "%.17g" (round trip exact).
inline std::string format_number(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

/// v with `digits` significant digits ("%.*g"), for a value quoted in a message to a person
/// (not for round trips); nan and +-inf spelt as such.
inline std::string format_short(double v, int digits) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

}  // namespace moto::io
