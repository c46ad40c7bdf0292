// Counter-based draws of a campaign: every draw's random numbers come from (master seed, draw
// index) alone, through std::seed_seq and std::mt19937_64 (both specified bit for bit by the C++
// standard), so a draw is the same whichever shard, thread or order computes it. Uniform and
// normal numbers are made here (53-bit mantissa, Box-Muller) because the standard library's
// distributions are not specified bit for bit.
#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include "moto/io/campaign_loader.hpp"

namespace moto::campaign {

/// The generator of draw `index` of a campaign with master seed `seed`: mt19937_64 seeded by
/// seed_seq{seed_lo, seed_hi, index_lo, index_hi} (32-bit halves).
std::mt19937_64 draw_generator(std::uint64_t seed, std::uint64_t index);

/// Uniform on [0, 1) from the top 53 bits of one output.
double uniform01(std::mt19937_64& g);
/// Standard normal from two outputs (Box-Muller, cosine branch).
double standard_normal(std::mt19937_64& g);
/// One value of d (truncated_normal by rejection: the loader guarantees >= 1 % acceptance).
double sample(const io::Distribution& d, std::mt19937_64& g);

/// What a draw needs besides its parameters: the seed of its sensor noise.
struct Draw {
  std::uint64_t index = 0;
  std::uint64_t noise_seed = 0;  ///< first output of the draw's generator
  std::vector<double> values;    ///< one per campaign parameter, in Campaign::parameters order
};

/// Draw `index` of campaign c: noise seed, then each parameter in order.
Draw make_draw(const io::Campaign& c, std::uint64_t index);

}  // namespace moto::campaign
