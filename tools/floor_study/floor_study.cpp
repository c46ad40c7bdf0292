// Exploratory study of the convergence floor of the realistic plant against `matched`
// (docs/realistic_plant.md, "Convergence floor"). Not part of ctest.
//
// Configuration as in tests/reference_sim/realistic_simulator_lane_change_test.cpp
// (convergence_to_matched_as_tyres_stiffen): suspension locked, crown radius 0, no rolling
// resistance or lift, drag at G_r, static_law_loads, k x s with c x sqrt(s); 100 km/h lane change.
//
// Usage: moto_floor_study [what ...]   (default: all)
//   sweep     baseline distance per stiffness (runs::RealisticPlant vs sim::Simulator on matched)
//   loads     normal-load deviation from eq. (10) and its generalized forces on steer and roll
//   inject    matched + the steering torque of the realistic run's load deviation (candidate 1)
//   compsweep compensated realistic vs matched for k x 1 .. 256
//   comp1ms   as compsweep with the compensation refreshed every 1 ms
//   comp      realistic with the steering torque of its own load deviation removed, live (candidate 1)
//   late      lane change 2 s later (settled start), distance over the manoeuvre only (candidate 2)
//   geom      matched front contact height, realistic pitch/heave (candidate 3)
//   accuracy  realistic at 1e-9, matched at 1e-9 (candidate 4)
//   replay    matched inputs replayed open-loop on realistic (candidate 4)
#include <cstdio>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "study_support.hpp"

using namespace floor_study;

namespace {

/// What every section reads: the scenario, the matched reference, the stiffness scales and the
/// baseline realistic runs at `scales` (filled after the sweep).
struct Study {
  rider::Scenario sc;
  double acc = 1e-7;  ///< [-] realistic integrator accuracy
  Traj ref;           ///< matched at 1e-6, as the test
  std::vector<double> scales_sweep = {1, 4, 16, 64, 256};
  std::vector<double> scales = {16, 64};
  std::vector<Traj> real;  ///< realistic baseline per `scales` entry
};

/// [sweep] section of the study.
void study_sweep(const Study& st) {
  const rider::Scenario& sc = st.sc;
  const Traj& ref = st.ref;
  const double acc = st.acc;
  const std::vector<double>& scales_sweep = st.scales_sweep;
  std::printf("\n[sweep] runs::RealisticPlant at 1e-7 vs matched\n");
  for (double s : scales_sweep) {
    const rider::Scenario& S = sc;
    const sim::RealisticParams p = conv_params(S, s);
    runs::RealisticSettings o;
    o.accuracy = acc;
    o.params = &p;
    o.config = conv_config();
    const auto run = runs::RealisticPlant(o).run(S, {});
    Traj a;
    for (const auto& smp : run.samples) a.t.push_back(smp.t), a.Z.push_back(smp.Z);
    char lab[64];
    std::snprintf(lab, sizeof lab, "k x %g", s);
    print_dist(lab, distance(a, ref));
    print_dist("   same, t in [0, 1] (before the manoeuvre)", distance(a, ref, -1, 1.0));
  }
}

/// [loads] section of the study.
void study_loads(const Study& st) {
  const rider::Scenario& sc = st.sc;
  const Traj& ref = st.ref;
  const std::vector<double>& scales = st.scales;
  const std::vector<Traj>& real = st.real;
  std::printf("\n[loads] normal-load deviation from eq. (10) (candidate 1)\n");
  sim::Plant mplant(sc.vehicle);
  for (std::size_t k = 0; k < scales.size(); ++k) {
    char lab[32];
    std::snprintf(lab, sizeof lab, "k x %g", scales[k]);
    print_loads(lab, real[k], mplant, ref);
  }
}

/// [inject] section of the study.
void study_inject(const Study& st) {
  const rider::Scenario& sc = st.sc;
  const Traj& ref = st.ref;
  const std::vector<double>& scales = st.scales;
  const std::vector<Traj>& real = st.real;
  std::printf("\n[inject] matched + steering torque of the realistic run's dF_fz (at matched geometry)\n");
  for (std::size_t k = 0; k < scales.size(); ++k) {
    const Traj mi = run_matched(sc, 1e-6, inject_from(real[k]));
    char lab[96];
    std::snprintf(lab, sizeof lab, "k x %g realistic vs matched+dtau", scales[k]);
    print_dist(lab, distance(real[k], mi));
    print_dist("   matched+dtau vs matched", distance(mi, ref));
    const Traj m1 = run_matched(sc, 1e-6, inject_from(real[k], 1));
    print_dist("   only the straight-running mean dF_fz: vs realistic", distance(real[k], m1));
    const Traj m2 = run_matched(sc, 1e-6, inject_from(real[k], 2));
    print_dist("   only dF_fz - that mean: vs realistic", distance(real[k], m2));
  }
}

/// Compensated realistic runs (steer torque of their own dF_fz removed, refreshed every
/// `refresh` s; 0: at the rider's 10 ms) against the matched reference, one line per scale.
void compensated_vs_matched(const Study& st, const std::vector<double>& scales, double refresh, const char* suffix) {
  for (double s : scales) {
    const Traj rc = run_real(st.sc, s, st.acc, RMode::compensate, nullptr, refresh);
    char lab[96];
    std::snprintf(lab, sizeof lab, "k x %g %s", s, suffix);
    print_dist(lab, distance(rc, st.ref));
  }
}

/// [comp] section of the study.
void study_comp(const Study& st) {
  std::printf("\n[comp] realistic with tau -= steer torque of its own dF_fz (live, held over 10 ms)\n");
  compensated_vs_matched(st, st.scales, 0.0, "compensated realistic vs matched");
}

/// [compsweep] section of the study.
void study_compsweep(const Study& st) {
  std::printf("\n[compsweep] compensated realistic vs matched, per stiffness\n");
  compensated_vs_matched(st, st.scales_sweep, 0.0, "compensated");
}

/// [comp1ms] section of the study.
void study_comp1ms(const Study& st) {
  std::printf("\n[comp1ms] as compsweep, compensation refreshed every 1 ms (rider still at 100 Hz)\n");
  compensated_vs_matched(st, st.scales_sweep, 1e-3, "compensated, 1 ms");
}

/// [late] section of the study.
void study_late(const Study& st) {
  const rider::Scenario& sc = st.sc;
  const double acc = st.acc;
  const std::vector<double>& scales = st.scales;
  std::printf("\n[late] lane change 2 s later, run 10 s (candidate 2)\n");
  rider::Scenario sl = sc;
  sl.lane_change.start_time += 2.0;
  sl.duration += 2.0;
  const Traj refl = run_matched(sl, 1e-6);
  for (double s : scales) {
    const Traj rl = run_real(sl, s, acc);
    char lab[96];
    std::snprintf(lab, sizeof lab, "k x %g late, whole run", s);
    print_dist(lab, distance(rl, refl));
    print_dist("   late, t in [0, 3] (straight)", distance(rl, refl, -1, 3.0));
    // errors carried into the manoeuvre start are subtracted: compare increments from t = 3 s
    Traj a = rl, b = refl;
    const std::size_t i0 = static_cast<std::size_t>(std::lround(3.0 * sl.sample_rate));
    for (auto* tr : {&a, &b}) {
      const FullState z0 = tr->Z[i0];
      for (auto& z : tr->Z) {
        z[ifull::y] -= z0[ifull::y];
        z[ix::phi] -= z0[ix::phi];
        z[ix::psi] -= z0[ix::psi];
      }
    }
    print_dist("   late, t >= 3, offsets at t = 3 removed", distance(a, b, 3.0));
  }
}

/// [geom] section of the study.
void study_geom(const Study& st) {
  const rider::Scenario& sc = st.sc;
  const Traj& ref = st.ref;
  const std::vector<double>& scales = st.scales;
  const std::vector<Traj>& real = st.real;
  std::printf("\n[geom] candidate 3\n");
  sim::Plant mplant(sc.vehicle);
  double zmin = 1e9, zmax = -1e9, zr_min = 1e9, zr_max = -1e9;
  for (std::size_t i = 0; i < ref.Z.size(); ++i) {
    SimTK::State s = mplant.make_state(ref.Z[i].head<ix::n>(), ref.u[i], sim::PlantPose{ref.Z[i][ifull::x], ref.Z[i][ifull::y]});
    mplant.system().realize(s, SimTK::Stage::Velocity);
    const auto c = mplant.contacts(s);
    zmin = std::min(zmin, c[0].p_OP_O[2]), zmax = std::max(zmax, c[0].p_OP_O[2]);
    zr_min = std::min(zr_min, c[1].p_OP_O[2]), zr_max = std::max(zr_max, c[1].p_OP_O[2]);
  }
  std::printf("  matched front contact height: %.1f .. %.1f um (range %.1f um); rear %.2f .. %.2f um\n", zmin * 1e6,
              zmax * 1e6, (zmax - zmin) * 1e6, zr_min * 1e6, zr_max * 1e6);
  for (std::size_t k = 0; k < scales.size(); ++k) {
    const auto& r = real[k];
    const auto [pmin, pmax] = std::minmax_element(r.pitch.begin(), r.pitch.end());
    const auto [hmin, hmax] = std::minmax_element(r.heave.begin(), r.heave.end());
    (void)hmin, (void)hmax;
    std::printf("  realistic k x %g: pitch %.2f .. %.2f urad (range %.2f urad, at t=0 %.2f)\n", scales[k], *pmin * 1e6,
                *pmax * 1e6, (*pmax - *pmin) * 1e6, r.pitch.front() * 1e6);
  }
}

/// [accuracy] section of the study.
void study_accuracy(const Study& st) {
  const rider::Scenario& sc = st.sc;
  const Traj& ref = st.ref;
  const std::vector<double>& scales = st.scales;
  const std::vector<Traj>& real = st.real;
  std::printf("\n[accuracy] candidate 4a\n");
  const Traj ref9 = run_matched(sc, 1e-9);
  print_dist("matched 1e-9 vs matched 1e-6", distance(ref9, ref));
  const Traj r9 = run_real(sc, scales[0], 1e-9);
  char lab[96];
  std::snprintf(lab, sizeof lab, "realistic k x %g at 1e-9 vs matched 1e-9", scales[0]);
  print_dist(lab, distance(r9, ref9));
  print_dist("   realistic 1e-9 vs realistic 1e-7", distance(r9, real[0]));
}

/// [replay] section of the study.
void study_replay(const Study& st) {
  const rider::Scenario& sc = st.sc;
  const Traj& ref = st.ref;
  const double acc = st.acc;
  const std::vector<double>& scales = st.scales;
  std::printf("\n[replay] matched's inputs open-loop (candidate 4b)\n");
  rider::InputRecord rec;
  rec.source = "matched run";
  rec.t = ref.t;
  rec.u = ref.u;
  const rider::Replay rp(rec);
  const Traj mr = run_matched(sc, 1e-6, {}, &rp);
  print_dist("matched replay vs matched (must be ~0)", distance(mr, ref));
  for (double s : scales) {
    const Traj rr = run_real(sc, s, acc, RMode::replay, &rp);
    char lab[96];
    std::snprintf(lab, sizeof lab, "k x %g realistic open-loop vs matched", s);
    print_dist(lab, distance(rr, ref));
    print_dist("   t in [0, 2]", distance(rr, ref, -1, 2.0));
    print_dist("   t in [0, 4]", distance(rr, ref, -1, 4.0));
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::set<std::string> what;
  for (int i = 1; i < argc; ++i) what.insert(argv[i]);
  auto want = [&](const char* w) { return what.empty() || what.count(w) || what.count("all"); };
  Study st;
  st.sc = base_scenario();
  std::printf("matched reference (accuracy 1e-6, as the test)\n");
  st.ref = run_matched(st.sc, 1e-6);
  if (want("sweep")) study_sweep(st);
  for (double s : st.scales) {
    std::printf("\nrealistic k x %g (RealisticSimulator + scenario rider, 1e-7)\n", s);
    st.real.push_back(run_real(st.sc, s, st.acc));
    print_dist("baseline", distance(st.real.back(), st.ref));
  }
  const std::vector<std::pair<const char*, void (*)(const Study&)>> sections = {
      {"loads", study_loads},
      {"inject", study_inject},
      {"comp", study_comp},
      {"compsweep", study_compsweep},
      {"comp1ms", study_comp1ms},
      {"late", study_late},
      {"geom", study_geom},
      {"accuracy", study_accuracy},
      {"replay", study_replay},
  };
  for (const auto& [name, run] : sections)
    if (want(name)) run(st);
  return 0;
}
