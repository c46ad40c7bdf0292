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

#include "moto/simbody/plant.hpp"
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
                                      double accuracy, double* cpu = nullptr) {
  RealisticPlant plant(p, cfg);
  const auto st = moto::sim::realistic_straight_start(plant, scenario().speed);
  auto o = options();
  o.accuracy = accuracy;
  RealisticSimulator sim(plant, o);
  sim.initialize(st.Z, st.u, st.pose);
  const double t0 = thread_cpu_seconds();
  auto run = sim.run(scenario().duration, rider_callback());
  if (cpu) *cpu = thread_cpu_seconds() - t0;
  return run;
}

}  // namespace

// Must: >= 2x faster than real time (thread CPU time); goal >= 20x (reported). Accuracy 1e-6 (relative local error):
// the rider samples at 100 Hz, and 1e-6 vs 1e-8 changes the trajectory by far less than the
// rider's own resolution (checked below).
BOOST_AUTO_TEST_CASE(lane_change_runs_faster_than_real_time_and_logs) {
  double cpu = 0, cpu8 = 0;
  const auto run = run_realistic(moto::test::gsxr1000_realistic(), RealisticConfig{}, 1e-6, &cpu);
  const auto run8 = run_realistic(moto::test::gsxr1000_realistic(), RealisticConfig{}, 1e-8, &cpu8);
  BOOST_REQUIRE(run.status == moto::SimStatus::completed);
  BOOST_REQUIRE(run8.status == moto::SimStatus::completed);
  const double factor = scenario().duration / cpu, factor8 = scenario().duration / cpu8;
  double dy = 0, dphi = 0, ymax = 0, phimax = 0;
  for (std::size_t i = 0; i < std::min(run.samples.size(), run8.samples.size()); ++i) {
    dy = std::max(dy, std::abs(run.samples[i].Z[moto::ifull::y] - run8.samples[i].Z[moto::ifull::y]));
    dphi = std::max(dphi, std::abs(run.samples[i].Z[ix::phi] - run8.samples[i].Z[ix::phi]));
    ymax = std::max(ymax, std::abs(run.samples[i].Z[moto::ifull::y]));
    phimax = std::max(phimax, std::abs(run.samples[i].Z[ix::phi]));
  }
  BOOST_TEST_MESSAGE("lane change 8 s: CPU " << cpu << " s (" << factor << "x real time) at accuracy 1e-6, " << cpu8
                                             << " s (" << factor8 << "x) at 1e-8; 1e-6 vs 1e-8: max |dy| " << dy
                                             << " m, max |dphi| " << dphi << " rad; final y "
                                             << run.samples.back().Z[moto::ifull::y] << " m, max |phi| "
                                             << phimax / moto::units::kDeg << " deg");
  BOOST_TEST(factor >= 2.0);
  BOOST_TEST(std::abs(run.samples.back().Z[moto::ifull::y] - 3.5) < 0.3);  // the rider completed the manoeuvre
  BOOST_TEST(dy < 1e-3);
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
