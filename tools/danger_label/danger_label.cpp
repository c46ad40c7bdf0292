// The plant-truth label of danger scenario files, as `moto danger` labels them (docs/danger.md,
// "Event truth"): the realistic plant on runs::danger_truth_settings, its settling included, and
// event_truth on its record. No monitor and no estimator runs: this is the tool that freezes a fresh
// held-out scenario from the plant's truth alone (docs/danger.md, "Held-out protocol"). Not part of ctest.
//
// Usage: moto_danger_label [--jobs N] FILE.toml...
//   one line per file, in the order given: name, label, cause tyre, lean and fall side, impact and
//   saturation times, the largest lean, the largest combined utilisation per tyre, the largest
//   |kappa_r|, the first locked-rear sample (kappa_r <= -0.9; -1 if none), the first and last samples braking the
//   rear (a rear brake torque > 0 or a drive torque < 0, an engine brake, the rider's own speed loop's
//   included; -1 if none), the start of each of the file's rear-braking [[input]] actions (placed by the
//   travelled station as the rider places it), the lowest normal load per tyre before the impact (or
//   the run's end), realizations.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <thread>
#include <vector>

#include "moto/danger/event_truth.hpp"
#include "moto/danger/cause_onset.hpp"
#include "moto/rider/scenario.hpp"
#include "moto/runs/realistic_plant.hpp"

namespace {

using namespace moto;

constexpr double kDeg = 180.0 / 3.14159265358979323846;

/// One file's line, or its error (the file could not be loaded or run).
struct Line {
  std::string text, error;
};

const char* side(int s) { return s > 0 ? "right" : s < 0 ? "left" : "-"; }

Line label_one(const std::string& file) {
  Line out;
  try {
    const rider::Scenario s = rider::load_scenario(file);
    const runs::RunRecord rec = runs::RealisticPlant(runs::danger_truth_settings()).run(s, {});
    const danger::EventTruth e = danger::event_truth(rec, s.vehicle);
    double phi_max = 0.0, u_f = 0.0, u_r = 0.0, kr = 0.0, fz_f = 1e300, fz_r = 1e300;
    double t_lock = -1.0, t_brake_r0 = -1.0, t_brake_r_end = -1.0;  // [s] first kappa_r <= -0.9; first, last rear braking
    // [s] the start of each [[input]] action that brakes the rear (tau_Br > 0, or tau_D < 0: an engine
    // brake), by the file's order, placed as the rider places it (danger::action_starts).
    std::vector<double> t_action;
    const std::vector<double> starts = danger::action_starts(rec, s);
    for (std::size_t i = 0; i < starts.size(); ++i) {
      const io::InputEvent& a = s.input_events[i];
      if ((a.input == iu::tau_Br && a.value > 0.0) || (a.input == iu::tau_D && a.value < 0.0)) t_action.push_back(starts[i]);
    }
    for (std::size_t k = 0; k < rec.samples.size(); ++k) {
      const runs::Sample& m = rec.samples[k];
      if (e.t_impact >= 0.0 && m.t > e.t_impact) break;
      phi_max = std::max(phi_max, std::abs(m.Z[ix::phi]));
      u_f = std::max(u_f, e.utilisation_f[k]);
      u_r = std::max(u_r, e.utilisation_r[k]);
      kr = std::max(kr, std::abs(m.extras(runs::icontact::kappa_r)));
      fz_f = std::min(fz_f, m.extras(runs::icontact::F_fz));
      fz_r = std::min(fz_r, m.extras(runs::icontact::F_rz));
      if (t_lock < 0.0 && m.extras(runs::icontact::kappa_r) <= -0.9) t_lock = m.t;
      const bool braking_r = m.u[iu::tau_Br] > 0.0 || m.u[iu::tau_D] < 0.0;  // a rear brake or an engine brake
      if (braking_r && t_brake_r0 < 0.0) t_brake_r0 = m.t;
      if (braking_r) t_brake_r_end = m.t;  // u applies over [t_k, t_k+1)
    }
    std::string actions;
    for (double ta : t_action) {
      char a[32];
      std::snprintf(a, sizeof a, "%s%.4f", actions.empty() ? "" : " ", ta);
      actions += a;
    }
    char buf[640];
    std::snprintf(buf, sizeof buf,
                  "%s: %s | tyre %s | lean %s fall %s | impact %.4f s | saturation %.4f s | max lean %.2f deg | "
                  "max util f %.3f r %.3f | max |kappa_r| %.3f | rear lock %.4f s | rear brake %.4f..%.4f s | "
                  "rear-braking actions start %s s | "
                  "min F_fz %.0f N F_rz %.0f N | %s | %ld realizations",
                  s.name.c_str(), danger::to_string(e.label),
                  e.saturated_tyre == 0 ? "front" : e.saturated_tyre == 1 ? "rear" : "-", side(e.lean_side),
                  side(e.fall_side), e.t_impact, e.t_saturation, phi_max * kDeg, u_f, u_r, kr, t_lock, t_brake_r0, t_brake_r_end, actions.empty() ? "-" : actions.c_str(), fz_f, fz_r,
                  rec.status.message.c_str(), rec.realizations);
    out.text = buf;
  } catch (const std::exception& ex) {
    out.error = ex.what();  // names the file and what is allowed
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> files;
  unsigned jobs = std::max(1u, std::thread::hardware_concurrency());
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--jobs" && i + 1 < argc) {
      const int j = std::atoi(argv[++i]);
      if (j < 1 || j > 256) {
        std::fprintf(stderr, "moto_danger_label: --jobs: expected 1..256, got %s\n", argv[i]);
        return 2;
      }
      jobs = static_cast<unsigned>(j);
    } else if (!a.empty() && a[0] == '-') {
      std::fprintf(stderr, "moto_danger_label: unknown option %s (allowed: --jobs N)\n", a.c_str());
      return 2;
    } else {
      files.push_back(a);
    }
  }
  if (files.empty()) {
    std::fprintf(stderr, "usage: moto_danger_label [--jobs N] FILE.toml...\n");
    return 2;
  }
  std::vector<Line> lines(files.size());
  std::atomic<std::size_t> next{0};
  std::vector<std::thread> pool;
  for (unsigned t = 0; t < std::min<std::size_t>(jobs, files.size()); ++t)
    pool.emplace_back([&] {
      for (std::size_t i; (i = next++) < files.size();) lines[i] = label_one(files[i]);
    });
  for (std::thread& t : pool) t.join();
  int rc = 0;
  for (const Line& l : lines) {
    if (!l.error.empty()) {
      std::fprintf(stderr, "moto_danger_label: %s\n", l.error.c_str());
      rc = 2;
    } else {
      std::printf("%s\n", l.text.c_str());
    }
  }
  return rc;
}
