// Content hash of VehicleParams (vehicle_hash.hpp).
#include "moto/io/vehicle_hash.hpp"

#include <boost/crc.hpp>

#include <cstdio>
#include <string>
#include <vector>

namespace moto::io {

namespace {

// Guard: a field added to VehicleParams (or to one of its parts) changes the size; the canonical
// text below must then list it (and this count be updated). 3 strings (name, source_file,
// realistic_file) and the loader's warnings, none of them content, then the doubles:
// 9 geometry, 2 bodies x 10, 2 wheels x (10 body + 6 + MF-MC 32 + linear 3), 5 aero/damper/g.
// The crown radius enters the text only when non-zero, so thin-disc vehicles keep their hashes.
constexpr std::size_t kWheelDoubles = 10 + 6 + 32 + 3;
constexpr std::size_t kVehicleDoubles = 9 + 2 * 10 + 2 * kWheelDoubles + 5;
static_assert(sizeof(MfmcCoeffs) == 32 * sizeof(double), "MfmcCoeffs changed: update vehicle_canonical_text");
static_assert(sizeof(WheelParams) == kWheelDoubles * sizeof(double), "WheelParams changed: update vehicle_canonical_text");
static_assert(sizeof(VehicleParams) ==
                  3 * sizeof(std::string) + sizeof(std::vector<std::string>) + kVehicleDoubles * sizeof(double),
              "VehicleParams changed: update vehicle_canonical_text");

struct Text {
  std::string s;
  void add(const std::string& key, double v) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    s += key + " = " + buf + "\n";
  }
  void body(const std::string& key, const RigidBodyParams& b) {
    add(key + ".mass", b.mass);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) add(key + ".I_Bcm_B(" + std::to_string(i) + "," + std::to_string(j) + ")", b.I_Bcm_B(i, j));
  }
  void mfmc(const std::string& k, const MfmcCoeffs& c) {
    const std::pair<const char*, double> f[] = {
        {"Fz0", c.Fz0},   {"pcx1", c.pcx1}, {"pdx1", c.pdx1}, {"pdx2", c.pdx2}, {"pex1", c.pex1}, {"pex2", c.pex2},
        {"pex3", c.pex3}, {"pex4", c.pex4}, {"pkx1", c.pkx1}, {"pkx2", c.pkx2}, {"pkx3", c.pkx3}, {"rbx1", c.rbx1},
        {"rbx2", c.rbx2}, {"rcx1", c.rcx1}, {"pcy1", c.pcy1}, {"pdy1", c.pdy1}, {"pey1", c.pey1}, {"pey2", c.pey2},
        {"pey4", c.pey4}, {"pky1", c.pky1}, {"pky2", c.pky2}, {"pky3", c.pky3}, {"pky4", c.pky4}, {"pky5", c.pky5},
        {"pcy2", c.pcy2}, {"pky6", c.pky6}, {"pky7", c.pky7}, {"pey5", c.pey5}, {"rby1", c.rby1}, {"rby2", c.rby2},
        {"rby3", c.rby3}, {"rcy1", c.rcy1}};
    static_assert(sizeof(f) / sizeof(f[0]) == 32, "Fz0 + 31 coefficients");
    for (const auto& [name, v] : f) add(k + ".mfmc." + name, v);
  }
  void wheel(const std::string& k, const WheelParams& w) {
    body(k + ".body", w.body);
    add(k + ".radius", w.radius);
    if (w.crown_radius != 0.0) add(k + ".crown_radius", w.crown_radius);  // thin discs keep their hash
    add(k + ".sigma_x", w.sigma_x);
    add(k + ".sigma_y", w.sigma_y);
    add(k + ".rolling_resistance", w.rolling_resistance);
    add(k + ".rolling_sign_speed", w.rolling_sign_speed);
    mfmc(k, w.mfmc);
    add(k + ".linear.C_kappa", w.linear.C_kappa);
    add(k + ".linear.C_beta", w.linear.C_beta);
    add(k + ".linear.C_gamma", w.linear.C_gamma);
  }
};

}  // namespace

std::string vehicle_canonical_text(const VehicleParams& p) {
  Text t;
  const std::pair<const char*, double> geometry[] = {{"l_f", p.l_f}, {"l_r", p.l_r}, {"h", p.h}, {"a", p.a}, {"c", p.c},
                                                     {"s", p.s},     {"e", p.e},     {"f", p.f}, {"eps", p.eps}};
  for (const auto& [k, v] : geometry) t.add(k, v);
  t.body("rear_body", p.rear_body);
  t.body("front_assembly", p.front_assembly);
  t.wheel("front_wheel", p.front_wheel);
  t.wheel("rear_wheel", p.rear_wheel);
  const std::pair<const char*, double> rest[] = {{"C_d", p.C_d}, {"A_v", p.A_v}, {"rho_air", p.rho_air},
                                                 {"K_delta", p.K_delta}, {"g", p.g}};
  for (const auto& [k, v] : rest) t.add(k, v);
  return t.s;
}

std::uint64_t crc64_xz(const std::string& bytes) {
  // CRC-64/XZ: width 64, poly 0x42F0E1EBA9EA3693, init ~0, xorout ~0, reflected in and out.
  boost::crc_optimal<64, 0x42F0E1EBA9EA3693ULL, ~0ULL, ~0ULL, true, true> crc;
  crc.process_bytes(bytes.data(), bytes.size());
  return crc.checksum();
}

std::string vehicle_hash(const VehicleParams& p) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "crc64-xz:%016llx", static_cast<unsigned long long>(crc64_xz(vehicle_canonical_text(p))));
  return buf;
}

}  // namespace moto::io
