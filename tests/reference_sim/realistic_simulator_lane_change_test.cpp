// Realistic plant on the 8 s lane change of scenarios/lane_change_100kph.toml with the
// closed-loop rider (moto::rider::Rider): speed against real time, truth log, and convergence to
// the matched plant as the tyres are made rigid (suspension locked, crown radius 0).
#define BOOST_TEST_MODULE realistic_simulator_lane_change_test
#include <boost/test/unit_test.hpp>

#include <ctime>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>

#include "moto/estimator/units.hpp"
#include "moto/simbody/plant.hpp"
#include "moto/reference_sim/realistic_integration.hpp"
#include "moto/runs/realistic_plant.hpp"
#include "moto/runs/truth_log.hpp"
#include "moto/simbody/simulator.hpp"
#include "moto/rider/rider.hpp"
#include "moto/rider/scenario.hpp"
#include "realistic_test_support.hpp"

namespace ix = moto::ix;
using moto::sim::RealisticConfig;
using moto::sim::RealisticPlant;
using moto::sim::RealisticSimulator;

namespace {

const moto::rider::Scenario& scenario() {
  static const moto::rider::Scenario s =
      moto::rider::load_scenario(moto::test::source_path("scenarios/lane_change_100kph.toml"));
  return s;
}

moto::sim::Rider rider_callback() {
  const auto& sc = scenario();
  auto r = std::make_shared<moto::rider::Rider>(sc.vehicle, moto::ModelConfig{}, moto::rider::rider_target(sc), sc.rider);
  return [r](double t, const moto::FullState& Z, const moto::Input&) { return (*r)(t, Z); };
}

moto::sim::SimulatorOptions options() {
  moto::sim::SimulatorOptions o;
  o.sample_period = 1.0 / scenario().sample_rate;
  o.control_period = 1.0 / scenario().sample_rate;
  o.accuracy = 1e-6;
  return o;
}

/// [s] CPU time of the calling thread. The speed must is about the plant's code, so it is judged
/// on the thread's own CPU time: wall time on a machine shared with other jobs (ctest -j2, parallel
/// builds) once measured 1.88x for this run, which needs about 0.6 s of CPU (13.6x real time).
double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

moto::sim::RealisticRun run_realistic(const moto::sim::RealisticParams& p, const RealisticConfig& cfg,
                                      double accuracy, double* cpu = nullptr,
                                      moto::sim::IntegratorStats* stats = nullptr) {
  RealisticPlant plant(p, cfg);
  const auto st = moto::sim::realistic_straight_start(plant, scenario().speed);
  auto o = options();
  o.accuracy = accuracy;
  RealisticSimulator sim(plant, o);
  sim.initialize(st.Z, st.u, st.pose);
  const double t0 = thread_cpu_seconds();
  auto run = sim.run(scenario().duration, rider_callback());
  if (cpu) *cpu = thread_cpu_seconds() - t0;
  if (stats) *stats = sim.stats();
  return run;
}

}  // namespace

// Floor: >= 2x faster than real time (thread CPU time), low enough for a loaded CI machine; the
// 20x must is BM_RealisticLaneChange on a quiet machine (docs/benchmarks.md). The plant's own
// integration (sim::kRealisticAccuracy, step <= control period / 3) against accuracy 1e-8: the
// integration error must stay below the bound of moto/reference_sim/realistic_integration.hpp,
// 1 % of the smallest figure judged on: 0.05 N on the tyre forces (1 % of the 5 N design-speed
// claim), 1e-4 deg on lean and steer (1 % of the 0.01 deg static-lean goal). The 1e-8 run is itself within ~1e-6 N of accuracy 1e-10
// (docs/benchmarks.md, "Realistic plant: fewer realizations"), far below that bound. Measured:
// 2.4e-4 N, 1.4e-8 deg (200x and 7e3x inside; 19,458 realizations).
BOOST_AUTO_TEST_CASE(lane_change_runs_faster_than_real_time_and_logs) {
  double cpu = 0, cpu8 = 0;
  moto::sim::IntegratorStats stats;
  const double accuracy = moto::sim::kRealisticAccuracy;
  const auto run = run_realistic(moto::test::gsxr1000_realistic(), RealisticConfig{}, accuracy, &cpu, &stats);
  const auto run8 = run_realistic(moto::test::gsxr1000_realistic(), RealisticConfig{}, 1e-8, &cpu8);
  BOOST_REQUIRE(run.status == moto::SimStatus::completed);
  BOOST_REQUIRE(run8.status == moto::SimStatus::completed);
  BOOST_REQUIRE(run.samples.size() == run8.samples.size());
  const double factor = scenario().duration / cpu, factor8 = scenario().duration / cpu8;
  double dy = 0, dphi = 0, ddelta = 0, dF = 0, ymax = 0, phimax = 0;
  for (std::size_t i = 0; i < run.samples.size(); ++i) {
    const moto::FullState& a = run.samples[i].Z;
    const moto::FullState& b = run8.samples[i].Z;
    dy = std::max(dy, std::abs(a[moto::ifull::y] - b[moto::ifull::y]));
    dphi = std::max(dphi, std::abs(a[ix::phi] - b[ix::phi]));
    ddelta = std::max(ddelta, std::abs(a[ix::delta] - b[ix::delta]));
    for (int k : {ix::F_fx, ix::F_rx, ix::F_fy, ix::F_ry}) dF = std::max(dF, std::abs(a[k] - b[k]));
    for (int w = 0; w < 2; ++w)  // dynamic normal loads
      dF = std::max(dF, std::abs(run.samples[i].contact[w].Fz - run8.samples[i].contact[w].Fz));
    ymax = std::max(ymax, std::abs(a[moto::ifull::y]));
    phimax = std::max(phimax, std::abs(a[ix::phi]));
  }
  BOOST_TEST_MESSAGE("lane change 8 s: CPU " << cpu << " s (" << factor << "x real time) at accuracy " << accuracy
                                             << ", " << stats.realizations << " realizations, " << stats.steps_taken
                                             << " steps, " << stats.error_test_failures << " rejected; " << cpu8
                                             << " s (" << factor8 << "x) at 1e-8; against 1e-8: max |dy| " << dy
                                             << " m, max |dphi| " << dphi / moto::units::kDeg << " deg, max |ddelta| "
                                             << ddelta / moto::units::kDeg << " deg, max |dF| " << dF
                                             << " N; final y " << run.samples.back().Z[moto::ifull::y]
                                             << " m, max |phi| " << phimax / moto::units::kDeg << " deg");
  // Twice real time in Release; a build whose budgets are scaled (MOTO_TEST_TIME_SCALE,
  // tests/CMakeLists.txt: the sanitizers') may take that factor longer.
  BOOST_TEST(factor >= 2.0 / MOTO_TEST_TIME_SCALE);
  BOOST_TEST(std::abs(run.samples.back().Z[moto::ifull::y] - 3.5) < 0.3);  // the rider completed the manoeuvre
  BOOST_TEST(dF < 0.05);                         // [N] 1 % of the 5 N claim
  BOOST_TEST(dphi < 1e-4 * moto::units::kDeg);   // [rad] 1e-4 deg
  BOOST_TEST(ddelta < 1e-4 * moto::units::kDeg);
  BOOST_TEST(dy < 1e-3);                         // [m] 1 mm on the 3.5 m offset
  // Truth log: 29 standard columns + 7 extras, one row per sample, status sidecar.
  const std::string log = (std::filesystem::temp_directory_path() / "moto_realistic_lane_change.csv").string();
  moto::runs::write_truth_log(log, moto::runs::realistic_record(run));
  std::ifstream in(log);
  std::string header;
  std::getline(in, header);
  BOOST_TEST(std::count(header.begin(), header.end(), ',') + 1 == 36);  // + road_mu_f, road_mu_r
  BOOST_TEST(std::filesystem::exists(log + ".status"));
  std::size_t rows = 0;
  for (std::string line; std::getline(in, line);) ++rows;
  BOOST_TEST(rows == run.samples.size());
}

// The step cap of the realistic simulator (sim::realistic_integrator_options): no internal step
// longer than a third of the control period, so at least three accepted steps per control
// interval. At accuracy 1e-2 the error control alone takes longer steps (2,746 steps for the
// 11 s registry run, 2.5 per interval; capped: 3,303), so the count shows whether the cap acts.
BOOST_AUTO_TEST_CASE(step_is_capped_at_a_third_of_the_control_period) {
  moto::sim::IntegratorStats stats;
  const auto run = run_realistic(moto::test::gsxr1000_realistic(), RealisticConfig{}, 1e-2, nullptr, &stats);
  BOOST_REQUIRE(run.status == moto::SimStatus::completed);
  const long intervals = std::lround(scenario().duration * scenario().sample_rate);  // control period 1 / f_s
  BOOST_TEST_MESSAGE("accuracy 1e-2: " << stats.steps_taken << " steps for " << intervals << " control intervals");
  BOOST_TEST(stats.steps_taken >= moto::sim::kRealisticStepsPerControlPeriod * intervals);
}

// Convergence: suspension locked, crown radius 0, no rolling resistance or lift, drag at G_r (the
// matched force set), the law fed with the eq. (10) loads as in matched (static_law_loads), tyre
// radial stiffness k raised by 4x per step with the damping scaled to keep its ratio (c ~ sqrt(k)).
// The distance to the matched lane change must decrease monotonically. With the dynamic loads in
// the law (the realistic default) the distance stops falling at ~0.048 from k x 4 on: that floor is
// the dynamic load transfer (pitch moments of the roll/yaw motion that matched's planar joint
// absorbs) and is reported, not tested for monotonicity.
BOOST_AUTO_TEST_CASE(convergence_to_matched_as_tyres_stiffen) {
  // matched reference
  moto::sim::Plant matched(scenario().vehicle);
  moto::sim::Simulator msim(matched, options());
  const auto start = moto::sim::straight_running_start(scenario().vehicle, moto::ModelConfig{}, scenario().speed);
  msim.initialize(start.Z, start.u);
  const auto ref = msim.run(scenario().duration, rider_callback());
  BOOST_REQUIRE(ref.size() > 700u);

  moto::sim::RealisticParams p = moto::test::gsxr1000_realistic();
  p.front_tyre.crown_radius = p.rear_tyre.crown_radius = 0.0;
  p.C_L = 0.0;
  p.p_GroCp_Gr = Eigen::Vector3d(0, 0, p.vehicle.h);
  RealisticConfig cfg;
  cfg.suspension = false;
  cfg.rolling_resistance = false;
  cfg.static_law_loads = true;
  const double kf0 = p.front_tyre.radial_stiffness, kr0 = p.rear_tyre.radial_stiffness;
  const double cf0 = p.front_tyre.radial_damping, cr0 = p.rear_tyre.radial_damping;
  std::vector<double> dist;
  for (double scale : {1.0, 4.0, 16.0, 64.0, 256.0}) {
    p.front_tyre.radial_stiffness = kf0 * scale;
    p.rear_tyre.radial_stiffness = kr0 * scale;
    p.front_tyre.radial_damping = cf0 * std::sqrt(scale);
    p.rear_tyre.radial_damping = cr0 * std::sqrt(scale);
    const auto run = run_realistic(p, cfg, 1e-7);
    BOOST_REQUIRE(run.status == moto::SimStatus::completed);
    // Distance: max over the run of |dy| / 3.5 m + |dphi| / max|phi| + |dpsi| / max|psi| (unit-free).
    double ey = 0, ephi = 0, epsi = 0, phimax = 0, psimax = 0;
    for (std::size_t i = 0; i < std::min(run.samples.size(), ref.size()); ++i) {
      const auto& a = run.samples[i].Z;
      const auto& b = ref[i].X;
      ey = std::max(ey, std::abs(a[moto::ifull::y] - b[moto::ifull::y]));
      ephi = std::max(ephi, std::abs(a[ix::phi] - b[ix::phi]));
      epsi = std::max(epsi, std::abs(a[ix::psi] - b[ix::psi]));
      phimax = std::max(phimax, std::abs(b[ix::phi]));
      psimax = std::max(psimax, std::abs(b[ix::psi]));
    }
    dist.push_back(ey / 3.5 + ephi / phimax + epsi / psimax);
    BOOST_TEST_MESSAGE("k x " << scale << ": max |dy| " << ey << " m, max |dphi| " << ephi << " rad, max |dpsi| " << epsi
                              << " rad, distance " << dist.back());
  }
  for (std::size_t i = 1; i < dist.size(); ++i) BOOST_TEST(dist[i] < dist[i - 1]);
}
