// Counter-based draws: moto/campaign/sampling.hpp.
#include "moto/campaign/sampling.hpp"

#include <cmath>

#include "moto/estimator/units.hpp"

namespace moto::campaign {

std::mt19937_64 draw_generator(std::uint64_t seed, std::uint64_t index) {
  std::seed_seq seq{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                    static_cast<std::uint32_t>(index), static_cast<std::uint32_t>(index >> 32)};
  return std::mt19937_64(seq);
}

double uniform01(std::mt19937_64& g) { return static_cast<double>(g() >> 11) * 0x1.0p-53; }

double standard_normal(std::mt19937_64& g) {
  const double u1 = 1.0 - uniform01(g);  // (0, 1]: log(u1) finite
  const double u2 = uniform01(g);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * units::kPi * u2);
}

double sample(const io::Distribution& d, std::mt19937_64& g) {
  switch (d.kind) {
    case io::DistributionKind::uniform: return d.lo + (d.hi - d.lo) * uniform01(g);
    case io::DistributionKind::normal: return d.a + d.b * standard_normal(g);
    case io::DistributionKind::truncated_normal:
      for (;;) {
        const double x = d.a + d.b * standard_normal(g);
        if (x >= d.lo && x <= d.hi) return x;
      }
    default: return std::exp(d.a + d.b * standard_normal(g));
  }
}

Draw make_draw(const io::Campaign& c, std::uint64_t index) {
  std::mt19937_64 g = draw_generator(c.seed, index);
  Draw d;
  d.index = index;
  d.noise_seed = g();
  for (const auto& p : c.parameters) d.values.push_back(sample(p.dist, g));
  return d;
}

}  // namespace moto::campaign
