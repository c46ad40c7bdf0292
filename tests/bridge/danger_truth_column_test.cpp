// The truth-state column of the danger benchmark (docs/danger.md, "Benchmark"): the monitor on the
// plant's truth reads the plant's own tyre loads, slips and camber (moto::danger::plant_tyres), so
// it measures what a perfect estimator would give. On a steady dry-road turn:
//  - its utilisation is the event truth's (the plant's own) exactly: the same forces, loads and
//    peaks on a road of lambda_mu = 1 = mu_nominal;
//  - its grip deficit is the plant's relaxation residual and no more: the plant's relaxed force
//    obeys F' = (V_ref / sigma) (F_ss - F), so |F_ss|_D - |F|_D <= |F_ss - F|_D = |(sigma / V_ref) F'|_D
//    (friction-ellipse norm against the peaks D), with F' from the logged forces;
//  - the thin-disc reading of the same truth states (the estimator's contact kinematics and the
//    IMU loads) does not meet that bound: the round tyre's smaller rolling radius in a lean reads
//    as drive slip there (the reason the column takes the plant's slips).
//  - `moto danger`'s truth-state column (monitor.csv) is that pass, number for number, on a monitor
//    model with the plant's own crown radii;
//  - so its steady-turn lean phi_ss is the round tyre's, the plant's lean in the steady turn.
// The run is the tuning split's 35 deg turn (a held-out run is never looked at to build the monitor).
#define BOOST_TEST_MODULE danger_truth_column_test
#include <boost/test/unit_test.hpp>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "danger_options.hpp"
#include "moto/danger/danger_bench.hpp"
#include "moto/danger/event_truth.hpp"
#include "moto/danger/monitor_pass.hpp"
#include "moto/danger/thresholds_loader.hpp"
#include "moto/estimator/units.hpp"
#include "moto/io/log_csv.hpp"
#include "moto/io/sensor_loader.hpp"
#include "moto/rider/scenario.hpp"
#include "moto/runs/realistic_plant.hpp"
#include "test_paths.hpp"

using namespace moto;

namespace {
double peak_x(const MfmcCoeffs& c, double Fz) { return (c.pdx1 + c.pdx2 * (Fz - c.Fz0) / c.Fz0) * Fz; }
double peak_y(const MfmcCoeffs& c, double Fz) { return c.pdy1 * Fz; }

}  // namespace

BOOST_AUTO_TEST_CASE(truth_column_reads_the_plant_tyres) {
  const rider::Scenario s = rider::load_scenario(test::source_path("scenarios/danger/safe_turn_35deg_72kph.toml"));
  const SensorSet imu_set = io::load_sensor_set(test::source_path("data/sensors/imu.toml"));
  const runs::RealisticSettings st = runs::danger_truth_settings();  // as `moto danger` runs it
  runs::RunOptions ro;
  ro.sensors = &imu_set;
  const runs::RunRecord rec = runs::RealisticPlant(st).run(s, ro);
  const danger::EventTruth truth = danger::event_truth(rec, s.vehicle);
  BOOST_REQUIRE(truth.label == danger::EventClass::safe);
  const std::vector<State> X = runs::states(rec);
  std::vector<danger::ImuSample> imu;
  for (const runs::Sample& smp : rec.samples) imu.push_back(danger::imu_of(imu_set, smp.y));
  const danger::DangerModel m(s.nominal_vehicle,
                              danger::load_thresholds(test::source_path("data/danger/thresholds.toml")), s.sample_rate);
  BOOST_REQUIRE(m.thr.mu_nominal == 1.0);  // the identity below needs the monitor's road = the dry road
  const std::vector<danger::TyreReading> tyres = danger::plant_tyres(rec);
  const danger::MonitorTrace plant = danger::monitor_pass(m, X, imu, &tyres);
  const danger::MonitorTrace thin = danger::monitor_pass(m, X, imu);

  // The steady turn: from 3 s after the curvature step at 2 s (the lean's overshoot has decayed,
  // several roll periods of the rider's loop) to the end.
  const double t_steady = 5.0, dt = 1.0 / s.sample_rate;
  double util_err = 0.0, excess_plant = 0.0, excess_thin = 0.0, deficit_thin_max = 0.0;
  int n = 0;
  for (std::size_t k = 1; k + 1 < rec.samples.size(); ++k) {
    if (rec.samples[k].t < t_steady) continue;
    ++n;
    for (int w = 0; w < 2; ++w) {
      const WheelParams& wp = w == 0 ? s.vehicle.front_wheel : s.vehicle.rear_wheel;
      BOOST_REQUIRE(rec.samples[k].extras(runs::icontact::F_fz + w) > 10.0);  // above the plant's law_min_load
      // Exact identity with the plant's own utilisation: round-off only (1e-12 of O(1) ratios).
      util_err = std::max(util_err, std::abs(plant.indicators[k].utilisation[w] -
                                             (w == 0 ? truth.utilisation_f : truth.utilisation_r)[k]));
      // The relaxation residual |(sigma / V_ref) F'|_D (below 1e-3 of the peak in the steady turn),
      // F' by central difference.
      const double Fz = tyres[k].Fz[w], V = std::max(std::abs(X[k](ix::v_x)), 1.0);
      const double dFx = (X[k + 1](ix::F_fx + w) - X[k - 1](ix::F_fx + w)) / (2.0 * dt);
      const double dFy = (X[k + 1](ix::F_fy + w) - X[k - 1](ix::F_fy + w)) / (2.0 * dt);
      const double residual =
          std::hypot(wp.sigma_x / V * dFx / peak_x(wp.mfmc, Fz), wp.sigma_y / V * dFy / peak_y(wp.mfmc, Fz));
      // Slack 1e-4 of the peak, a tenth of the residual's size: the central difference is off by
      // (omega dt)^2 / 6 of the residual for a motion at omega (0.2 % at 20 rad/s, beyond the roll
      // and weave modes), and V_ref (the contact point's forward speed) differs from v_x by the yaw
      // rate times the contact point's lateral offset (~1 % at 35 deg): both below 1e-5.
      const double bound = residual + 1e-4;
      excess_plant = std::max(excess_plant, std::abs(plant.indicators[k].grip_deficit[w]) - bound);
      excess_thin = std::max(excess_thin, std::abs(thin.indicators[k].grip_deficit[w]) - bound);
      deficit_thin_max = std::max(deficit_thin_max, std::abs(thin.indicators[k].grip_deficit[w]));
    }
  }
  BOOST_TEST_MESSAGE("steady samples " << n << ", utilisation error " << util_err
                                       << ", deficit excess over the bound: plant reading " << excess_plant
                                       << ", thin-disc reading " << excess_thin << " (max |deficit| "
                                       << deficit_thin_max << ")");
  BOOST_REQUIRE(n > 500);  // at least 2.5 s of steady turn
  BOOST_TEST(util_err < 1e-9);
  BOOST_TEST(excess_plant <= 0.0);
  // The thin-disc reading breaks the bound by a large part of the peak (it would fail the test
  // above): the column must not go back to it.
  BOOST_TEST(excess_thin > 0.1);

  // The benchmark's truth-state column is this pass on the plant's crowns: its monitor.csv numbers
  // (17 significant digits, io::format_number, read back exactly) equal the pass's indicators bit for bit.
  const sim::RealisticParams rp = runs::realistic_params_for(s, st);
  VehicleParams crowned = s.nominal_vehicle;
  crowned.front_wheel.crown_radius = rp.front_tyre.crown_radius;
  crowned.rear_wheel.crown_radius = rp.rear_tyre.crown_radius;
  BOOST_REQUIRE(crowned.rear_wheel.crown_radius > 0.0);
  const danger::MonitorTrace round = danger::monitor_pass(danger::DangerModel(crowned, m.thr, s.sample_rate), X, imu, &tyres);
  namespace fs = std::filesystem;
  const fs::path out = fs::temp_directory_path() / ("moto_danger_truth_column_" + std::to_string(::getpid()));
  danger::DangerOptions o = test::shipped_danger_options(out.string());
  o.observers = {"imu"};
  o.only = {s.name};
  o.figures = false;
  o.jobs = 1;
  danger::run_danger(o, nullptr);
  // The truth-state columns of monitor.csv [-]: utilisation and grip deficit, front and rear.
  const io::LogTable log = io::read_log_csv((out / s.name / "monitor.csv").string(),
                                            {{"truth_u_f", "-"}, {"truth_u_r", "-"}, {"truth_deficit_f", "-"},
                                             {"truth_deficit_r", "-"}, {"truth_phi_ss", "rad"}, {"truth_phi", "rad"}});
  BOOST_REQUIRE(log.time.size() == round.indicators.size());
  std::size_t differ = 0;
  double lean_gap = 0.0, lean_gap_thin = 0.0;  // [rad] sums of phi_ss - phi over the steady turn
  int n_gap = 0;
  for (std::size_t k = 0; k < log.time.size(); ++k) {
    const danger::DangerIndicators& in = round.indicators[k];
    const double want[5] = {in.utilisation[0], in.utilisation[1], in.grip_deficit[0], in.grip_deficit[1], in.phi_ss};
    for (int c = 0; c < 5; ++c) differ += log.columns[static_cast<std::size_t>(c)][k] != want[c];
    if (log.time[k] < t_steady) continue;
    lean_gap += log.columns[4][k] - log.columns[5][k];
    lean_gap_thin += plant.indicators[k].phi_ss - log.columns[5][k];
    ++n_gap;
  }
  BOOST_TEST(differ == 0u);
  // In the steady turn the plant leans its round tyres' steady lean: the column's phi_ss must be the
  // plant's lean within what phi_ss neglects (the wheels' gyroscopic moment, 2.3 % of tan(phi),
  // about 0.6 deg at 0.7 g; the front contact's rise, below 0.1 deg: docs/danger.md "Indicators"),
  // not the thin disc's, which is short by the crown's 5.2 deg. Bound halfway between the two,
  // (0.6 + 5.2) / 2 = 2.9 deg. Measured: 0.88 deg (round) and 6.10 deg (thin disc) short of the
  // plant's lean on average over the steady turn.
  const double gap_deg = lean_gap / n_gap / units::kDeg, gap_thin_deg = lean_gap_thin / n_gap / units::kDeg;
  BOOST_TEST_MESSAGE("steady turn: truth column phi_ss - phi " << gap_deg << " deg (thin-disc phi_ss "
                                                              << gap_thin_deg << " deg) over " << n_gap << " samples");
  BOOST_TEST(std::abs(gap_deg) < 2.9);
  BOOST_TEST(std::abs(gap_thin_deg) > 2.9);  // the failure it guards against
  fs::remove_all(out);
}
