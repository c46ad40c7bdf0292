// Cost of the CSV writers' numbers (moto/io/number_format.hpp): one row of 16 "%.17g" numbers
// and commas appended to a reused string, as truth.csv, monitor.csv and health.csv rows are built
// (docs/benchmarks.md, "The danger library's cost"). Before: snprintf("%.17g") into a buffer and a
// std::string per number (the formatter as it was, reproduced here); after: io::append_number
// (std::to_chars, general, 17: the same bytes, tests/io/number_format_test.cpp). Items are numbers.
#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>

#include "moto/io/number_format.hpp"

namespace {

constexpr int kRow = 16;     ///< numbers per row (the width of a monitor.csv row)
constexpr int kValues = 1024;

/// Values of the logs' kind, fixed: sin(i) scaled by 10^-3 .. 10^3 (17 significant digits
/// almost always, both signs, fixed notation mostly, a few exponents), and every 64th a short one.
const std::array<double, kValues>& values() {
  static const std::array<double, kValues> v = [] {
    std::array<double, kValues> a{};
    for (int i = 0; i < kValues; ++i)
      a[static_cast<std::size_t>(i)] = i % 64 == 0 ? 0.005 * i : std::sin(i + 1.0) * std::pow(10.0, i % 7 - 3);
    return a;
  }();
  return v;
}

/// The formatter before std::to_chars: snprintf into a buffer, a string per number.
std::string format_number_snprintf(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

template <class Append>
void run_rows(benchmark::State& st, Append append) {
  const std::array<double, kValues>& v = values();
  std::string row;
  std::size_t k = 0;
  for (auto _ : st) {
    row.clear();
    for (int c = 0; c < kRow; ++c, k = (k + 1) % kValues) {
      if (c) row += ',';
      append(row, v[k]);
    }
    row += '\n';
    benchmark::DoNotOptimize(row.data());
  }
  st.SetItemsProcessed(static_cast<std::int64_t>(st.iterations()) * kRow);
}

void BM_format_number_snprintf(benchmark::State& st) {
  run_rows(st, [](std::string& row, double x) { row += format_number_snprintf(x); });
}
BENCHMARK(BM_format_number_snprintf);

void BM_append_number(benchmark::State& st) {
  run_rows(st, [](std::string& row, double x) { moto::io::append_number(row, x); });
}
BENCHMARK(BM_append_number);

}  // namespace
