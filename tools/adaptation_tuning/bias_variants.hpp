// The bias variants of imu+aug's tuning and ship rules (docs/observer.md sec. 11.3, 11.5): A, the
// suite's seed 20241010 and data/sensors/imu.toml's biases; B..H, seeds 20261216..20261222 with new
// bias draws: each of the six IMU biases (f_x, f_y, f_z, w_x, w_y, w_z) uniform in [-0.03, 0.03] m/s^2 or
// [-0.003, 0.003] rad/s (1.5x the largest bias of imu.toml of its kind) from std::mt19937_64 seeded
// with the variant's seed, the top 53 bits of each output as a uniform in [0, 1) (portable, no
// std::uniform_real_distribution). One generator for moto_adaptation_tuning and moto_standstill_compare.
#pragma once

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace moto::tools {

struct Variant {
  std::string name;
  std::uint64_t seed;
  bool draw;  ///< false: imu.toml's biases
};

/// Every variant (header): A the suite's; B..E seen (sec. 11.3, 11.4); F, G, H new for sec. 11.5's rule.
inline const std::vector<Variant>& all_variants() {
  static const std::vector<Variant> v{{"A", 20241010, false}, {"B", 20261216, true}, {"C", 20261217, true},
                                      {"D", 20261218, true},  {"E", 20261219, true}, {"F", 20261220, true},
                                      {"G", 20261221, true},  {"H", 20261222, true}};
  return v;
}

/// The six biases of a draw (header): 6 entries [m/s^2 x3, rad/s x3], imu.toml's order.
inline std::vector<double> bias_draw(std::uint64_t seed) {
  std::vector<double> biases;
  std::mt19937_64 g(seed);
  for (int i = 0; i < 6; ++i) {
    const double u = static_cast<double>(g() >> 11) * 0x1.0p-53;  // [0, 1)
    const double b = i < 3 ? 0.03 : 0.003;                        // [m/s^2], [rad/s]
    biases.push_back(b * (2.0 * u - 1.0));
  }
  return biases;
}

/// src (data/sensors/imu.toml) with the six biases replaced by the variant's draw (header), written to
/// dir as imu_<name>.toml; biases gets the draw (6 entries [m/s^2 x3, rad/s x3]; empty for A, which
/// returns src itself).
inline std::string sensor_file(const std::string& src, const std::filesystem::path& dir, const Variant& v,
                               std::vector<double>& biases) {
  biases.clear();
  if (!v.draw) return src;
  biases = bias_draw(v.seed);
  std::ifstream in(src);
  const std::filesystem::path path = dir / ("imu_" + v.name + ".toml");
  std::ofstream out(path);
  std::size_t next = 0;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("bias = ", 0) == 0 && next < biases.size()) {
      std::ostringstream s;
      s.precision(17);
      s << "bias = " << biases[next++];
      line = s.str();
    }
    out << line << "\n";
  }
  if (next != biases.size()) throw std::runtime_error("imu.toml: expected six 'bias = ' lines");
  return path.string();
}

}  // namespace moto::tools
