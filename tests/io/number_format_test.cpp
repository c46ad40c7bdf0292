// Tests of moto/io/number_format.hpp: put_number / append_number / format_number (std::to_chars,
// general format, precision 17) write the same bytes as snprintf("%.17g") — the outputs (truth logs,
// monitor.csv, health.csv, the suite's files) were written with snprintf before, so any difference
// would change a file. Edge values (signed zeros, denormals, the extremes, nan and inf of both
// signs, rounding ties at the 17th digit, the %g switch points between fixed and exponent
// notation) and 2 million random bit patterns and values (every exponent, every payload; among the
// scaled values thousands of 17th-digit ties), a fixed seed.
#define BOOST_TEST_MODULE number_format_test
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "moto/io/number_format.hpp"

namespace {
std::string printf_17g(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}
double from_bits(std::uint64_t b) {
  double v;
  std::memcpy(&v, &b, sizeof v);
  return v;
}
}  // namespace

BOOST_AUTO_TEST_CASE(edge_values_as_printf) {
  using L = std::numeric_limits<double>;
  const std::vector<double> edges = {
      0.0, -0.0, L::denorm_min(), -L::denorm_min(), L::min(), -L::min(), std::nextafter(L::min(), 0.0), L::max(),
      -L::max(), L::epsilon(), 1e300, -1e300, 1e-300, L::infinity(), -L::infinity(), L::quiet_NaN(),
      -L::quiet_NaN(), from_bits(0x7ff0000000000001ULL), from_bits(0xfff8000000000001ULL),
      // %g switches to exponent notation below 1e-4 and from 1e17 (precision 17)
      1e-4, std::nextafter(1e-4, 0.0), 1e-5, 1e16, 1e17, std::nextafter(1e17, 0.0), 99999999999999999.0,
      // short exact values, and carries at the 17th significant digit (none of these is a tie: each
      // has 17 or fewer exact digits)
      0.5, 1.5, 2.5, 0.125, 9.5, 0.1, 0.3, 2.0 / 3.0, 1e15 + 0.5, 9007199254740993.0, 0.99999999999999989,
      99.0, -99.0, 1.0, -1.0,
      // ties at the 17th digit: exact doubles (ulp 0.25 below 2^51) of 18 digits ending in 5
      1234567890123456.25, 1234567890123456.75, -1234567890123456.25, -1234567890123456.75};
  for (double v : edges) {
    BOOST_TEST(moto::io::format_number(v) == printf_17g(v), printf_17g(v));
    std::string s = "x";
    moto::io::append_number(s, v);
    BOOST_TEST(s == "x" + printf_17g(v));
  }
  // The ties round half to even, as printf does under round-to-nearest (checked above), and as
  // written here independently of the C library: ...456.2|5 down to the even 2, ...456.7|5 up to 8.
  BOOST_TEST(moto::io::format_number(1234567890123456.25) == "1234567890123456.2");
  BOOST_TEST(moto::io::format_number(1234567890123456.75) == "1234567890123456.8");
  BOOST_TEST(moto::io::format_number(-1234567890123456.25) == "-1234567890123456.2");
  // The longest outputs fit the buffer put_number is given (so to_chars cannot fail with
  // value_too_large): sign, 17 digits, point, "e+308" / "e-308", 24 chars, against kNumberChars.
  for (double v : {-1.7976931348623157e+308, -2.2250738585072014e-308, -2.2250738585072009e-308}) {
    BOOST_TEST(moto::io::format_number(v).size() == 24u, printf_17g(v));
    BOOST_TEST(moto::io::format_number(v).size() <= moto::io::kNumberChars);
  }
}

BOOST_AUTO_TEST_CASE(random_bit_patterns_and_values_as_printf) {
  std::mt19937_64 g(20261216);
  int differ = 0;
  for (int i = 0; i < 1000000; ++i) {
    const double any = from_bits(g());  // every exponent, nan payloads of both signs included
    // values of the logs' kind: mantissas at scales 2^0 .. 2^-79 of both signs, and millis
    const double scaled = std::ldexp(static_cast<double>(g() >> 11), -static_cast<int>(g() % 80)) * ((g() & 1) ? 1 : -1);
    for (double v : {any, scaled})
      if (moto::io::format_number(v) != printf_17g(v) && ++differ <= 5) BOOST_TEST(moto::io::format_number(v) == printf_17g(v));
  }
  BOOST_TEST(differ == 0);
}
