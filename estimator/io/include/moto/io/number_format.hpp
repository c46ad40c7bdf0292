// The one number formatter of moto's text outputs (truth logs, estimate files, status sidecars,
// error messages quoting a value): 17 significant digits, so that a double written and read back
// (strtod) is bit-identical, e.g. a recorded input series replays exactly (rider/replay.hpp).
#pragma once

#include <cassert>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <string>
#include <system_error>

namespace moto::io {

/// Enough for any double in "%.17g": sign, 17 digits, point, "e-308" (24), with room to spare.
constexpr std::size_t kNumberChars = 32;

/// Writes v as "%.17g" into [first, first + kNumberChars) and returns the end (no terminator).
/// std::to_chars(general, 17) is printf's "%.17g" by the standard's definition (C++17
/// [charconv.to.chars]: "as if by printf in the C locale"), nan, inf and signs included
/// (tests/io/number_format_test.cpp checks it against snprintf), but without printf's format
/// parsing or a string per number: the CSV writers' hot path (docs/benchmarks.md, "The danger
/// library's cost").
/// It cannot fail (at most 24 chars, tests/io/number_format_test.cpp checks the longest): the
/// assert states it, since on failure .ptr would be the buffer's end.
inline char* put_number(char* first, double v) {
  const std::to_chars_result r = std::to_chars(first, first + kNumberChars, v, std::chars_format::general, 17);
  assert(r.ec == std::errc{});
  return r.ptr;
}

/// Appends v as "%.17g" to `out` (put_number).
inline void append_number(std::string& out, double v) {
  char buf[kNumberChars];
  out.append(buf, put_number(buf, v));
}

/// v as "%.17g" (round trip exact; put_number).
inline std::string format_number(double v) {
  char buf[kNumberChars];
  return std::string(buf, put_number(buf, v));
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
