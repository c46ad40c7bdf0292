// The fingerprint of the matched plant that plant_crown_test/zero_crown_is_the_thin_disc_plant_bit_for_bit
// compares with the thin-disc plant of commit 28efd0f (plant_crown_test_thin_disc.inc). Kept apart from
// plant_crown_test.cpp and written against the plant's interface of that commit only (no crown field), so
// the same code regenerates the table from an unmodified checkout of it (the steps are in the .inc header).
#pragma once

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "moto/reference_sim/crosscheck.hpp"  // random_case
#include "moto/simbody/plant.hpp"
#include "moto/simbody/simulator.hpp"
#include "vehicles.hpp"  // gsxr1000, source_path

namespace moto::test {

/// Start of the fingerprint's run, stored so that the run does not depend on the estimator's
/// equilibrium solver: straight running at 80 km/h on the default data set (gsxr1000.toml) as
/// moto::straight_running_equilibrium(p, ModelConfig{}, 80 / 3.6) gave it at commit 28efd0f, X (14,
/// docs/model.md sec. 1 order and units) then u (4, N m and N), as hexfloats.
inline const State& fingerprint_start_X() {
  static const State X = (State() << 0x0p+0, 0x0p+0, 0x0p+0, 0x1.638e38e38e38ep+4, 0x0p+0, 0x0p+0, 0x0p+0, 0x0p+0,
                            0x1.3b35759c57f4cp+6, 0x1.2c064c3f2a2a6p+6, -0x0p+0, 0x1.73a06d3a06d39p+6, 0x0p+0, 0x0p+0)
                               .finished();
  return X;
}
inline const Input& fingerprint_start_u() {
  static const Input u = (Input() << 0x0p+0, 0x1.b97e132b55efp+4, 0x0p+0, 0x0p+0).finished();
  return u;
}

/// What the matched plant of vehicle p computes, flattened: at 4 random cross-check cases (seed 4242,
/// sim::random_case) x_dot (14), per tyre the contact point (3) [m], kappa, beta, gamma [rad], F_x,ss,
/// F_y,ss [N] (16), the diagonal of M (7) and KE + PE [J]; then the full state (16) and the wheel angles
/// (2) [rad] after a 0.5 s run (RK-Merson, accuracy 1e-8) from fingerprint_start_X/u with a 5 N m
/// steering pulse over [0.1, 0.3) s. 4 x 38 + 18 = 170 values.
inline std::vector<double> fingerprint(const VehicleParams& p) {
  const sim::Plant plant(p);
  std::vector<double> out;
  std::mt19937_64 rng(4242);
  for (int n = 0; n < 4; ++n) {
    const sim::RandomCase c = sim::random_case(rng, p, plant.static_loads().F_fz, plant.static_loads().F_rz);
    const SimTK::State s = plant.make_state(c.X, c.u, sim::PlantPose{c.x, c.y, c.theta_f, c.theta_r});
    const State Xd = plant.x_dot(s);
    out.insert(out.end(), Xd.data(), Xd.data() + ix::n);
    for (const sim::ContactSample& k : plant.contacts(s)) {
      for (int a = 0; a < 3; ++a) out.push_back(k.p_OP_O[a]);
      out.insert(out.end(), {k.kappa, k.beta, k.gamma, k.Fx_ss, k.Fy_ss});
    }
    const Mat7<double> M = plant.mass_matrix(s);
    for (int a = 0; a < 7; ++a) out.push_back(M(a, a));
    out.push_back(plant.kinetic_energy(s) + plant.potential_energy(s));
  }
  FullState Z0 = FullState::Zero();
  Z0.head<ix::n>() = fingerprint_start_X();
  const Input u0 = fingerprint_start_u();
  sim::Simulator sim(plant);
  sim.initialize(Z0, u0);
  const auto samples = sim.run(0.5, [&](double t, const FullState&, const Input&) {
    Input v = u0;
    const long k = std::lround(t / 0.01);
    if (k >= 10 && k < 30) v[iu::tau] = 5.0;
    return v;
  });
  const sim::Sample& last = samples.back();
  out.insert(out.end(), last.X.data(), last.X.data() + ifull::n);
  out.insert(out.end(), {last.pose.theta_f, last.pose.theta_r});
  return out;
}

/// Print mode: with MOTO_PRINT_FINGERPRINT=<file> in the environment, writes fingerprint(gsxr1000()) of
/// this tree's plant to <file> as plant_crown_test_thin_disc.inc (its comment header copied from the
/// source tree's .inc, then the values %a, four a line) and returns true; false without the variable.
/// Throws std::runtime_error if the file cannot be written.
inline bool print_fingerprint_if_asked() {
  const char* path = std::getenv("MOTO_PRINT_FINGERPRINT");
  if (!path) return false;
  std::ifstream inc(source_path("tests/reference_sim/plant_crown_test_thin_disc.inc"));
  std::string header, line;
  while (std::getline(inc, line) && line.rfind("//", 0) == 0) header += line + "\n";
  const std::vector<double> f = fingerprint(gsxr1000());
  std::FILE* out = std::fopen(path, "w");
  if (!out) throw std::runtime_error(std::string("MOTO_PRINT_FINGERPRINT=") + path + ": cannot write");
  std::fputs(header.c_str(), out);
  for (std::size_t i = 0; i < f.size(); ++i) std::fprintf(out, "%a,%s", f[i], (i % 4 == 3 || i + 1 == f.size()) ? "\n" : " ");
  if (std::fclose(out) != 0) throw std::runtime_error(std::string("MOTO_PRINT_FINGERPRINT=") + path + ": cannot write");
  return true;
}

}  // namespace moto::test
