// Truth log of a RunRecord (moto/runs/truth_log.hpp): header and units, content and round trip,
// atomic write, status sidecar, the Jourdain contact columns, and exact
// replay of a recorded input series read back from a log.
#define BOOST_TEST_MODULE truth_log
#include <boost/test/unit_test.hpp>

#include "check_close.hpp"
#include "test_paths.hpp"
#include "vehicles.hpp"

#include "moto/estimator/equilibrium.hpp"
#include "moto/estimator/units.hpp"
#include "moto/io/atomic_file.hpp"
#include "moto/rider/replay.hpp"
#include "moto/rider/scenario.hpp"
#include "moto/runs/jourdain_plant.hpp"
#include "moto/runs/truth_log.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

using namespace moto;
using namespace moto::rider;
using namespace moto::runs;
using moto::test::Tol;
namespace fs = std::filesystem;

namespace {

struct TempDir {
  fs::path path;
  explicit TempDir(const std::string& tag)
      : path(fs::temp_directory_path() / ("moto_truth_log_test_" + tag + "_" + std::to_string(::getpid()))) {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
  std::string file(const std::string& name) const { return (path / name).string(); }
  std::size_t entries() const {
    return static_cast<std::size_t>(std::distance(fs::directory_iterator(path), fs::directory_iterator()));
  }
};

std::vector<std::string> read_lines(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  for (std::string c; std::getline(ss, c, ',');) out.push_back(c);
  return out;
}

Sample some_sample(double t) {
  Sample r;
  r.t = t;
  for (int i = 0; i < ix::n; ++i) r.Z(i) = 0.1 * (i + 1) + 1.0 / 3.0;
  r.Z(ifull::x) = 12.345678901234567;
  r.Z(ifull::y) = -1e-300;
  r.u = Input(1.0 / 7.0, 27.59, 0.0, 3.0);
  r.extras.resize(icontact::n);
  r.extras << 1494.3, 1478.1, -1e-5, 2.457e-3, 0.01, -0.02, 0.2, -0.2;  // icontact order
  return r;
}

/// A Jourdain-plant record of the given samples (the 8 contact columns as extras).
RunRecord some_record(std::initializer_list<double> times) {
  RunRecord r;
  r.extra_columns = contact_columns();
  for (double t : times) r.samples.push_back(some_sample(t));
  r.status.samples = r.samples.size();
  r.status.engine = "jourdain";
  return r;
}

}  // namespace

BOOST_AUTO_TEST_CASE(header_names_and_units) {
  const auto c = truth_log_columns(some_record({}));
  BOOST_REQUIRE_EQUAL(c.size(), kTruthLogColumns);
  BOOST_CHECK_EQUAL(c.size(), 29u);  // 1 + 14 + 2 + 4 + 2 + 6
  BOOST_CHECK_EQUAL(c[0], "time [s]");
  BOOST_CHECK_EQUAL(c[1], "psi [rad]");
  BOOST_CHECK_EQUAL(c[1 + ix::v_x], "v_x [m/s]");
  BOOST_CHECK_EQUAL(c[1 + ix::thr_dot], "theta_r_dot [rad/s]");
  BOOST_CHECK_EQUAL(c[1 + ix::F_ry], "F_ry [N]");
  BOOST_CHECK_EQUAL(c[15], "x [m]");
  BOOST_CHECK_EQUAL(c[16], "y [m]");
  BOOST_CHECK_EQUAL(c[17], "tau [N m]");
  BOOST_CHECK_EQUAL(c[20], "tau_Br [N m]");
  BOOST_CHECK_EQUAL(c[21], "F_fz [N]");
  BOOST_CHECK_EQUAL(c[24], "kappa_r [-]");
  BOOST_CHECK_EQUAL(c[25], "beta_f [rad]");
  BOOST_CHECK_EQUAL(c[28], "gamma_r [rad]");
  for (const auto& name : c) {  // every column says its unit
    BOOST_CHECK_MESSAGE(name.find(" [") != std::string::npos && name.back() == ']', name);
    BOOST_CHECK(name.find(',') == std::string::npos);
  }
}

BOOST_AUTO_TEST_CASE(rows_round_trip_exactly) {
  TempDir d("roundtrip");
  const std::string path = d.file("log.csv");
  write_truth_log(path, some_record({0.0, 0.01}));
  const auto lines = read_lines(path);
  BOOST_REQUIRE_EQUAL(lines.size(), 3u);
  const auto header = split(lines[0]);
  BOOST_CHECK(header == truth_log_columns(some_record({})));
  const auto cells = split(lines[2]);
  BOOST_REQUIRE_EQUAL(cells.size(), kTruthLogColumns);
  const Sample r = some_sample(0.01);
  BOOST_CHECK_EQUAL(std::strtod(cells[0].c_str(), nullptr), r.t);  // 17 digits: bit-exact
  for (int i = 0; i < ix::n; ++i) BOOST_CHECK_EQUAL(std::strtod(cells[1 + i].c_str(), nullptr), r.Z(i));
  BOOST_CHECK_EQUAL(std::strtod(cells[15].c_str(), nullptr), r.Z(ifull::x));
  BOOST_CHECK_EQUAL(std::strtod(cells[16].c_str(), nullptr), r.Z(ifull::y));
  BOOST_CHECK_EQUAL(std::strtod(cells[17].c_str(), nullptr), r.u(0));
  BOOST_CHECK_EQUAL(std::strtod(cells[24].c_str(), nullptr), r.extras(icontact::kappa_r));
  BOOST_CHECK_EQUAL(std::strtod(cells[28].c_str(), nullptr), r.extras(icontact::gamma_r));
  BOOST_CHECK_EQUAL(d.entries(), 2u);  // the log and its status; no temporary left behind
}

// Slips and loads of the Jourdain rows at the 80 km/h equilibrium: docs/model.md sec. 7 and 11 reference values.
BOOST_AUTO_TEST_CASE(jourdain_row_at_equilibrium) {
  const VehicleParams& p = test::gsxr1000();
  const Equilibrium eq = straight_running_equilibrium(p, ModelConfig{}, units::kph_to_mps(80));
  FullState Z = FullState::Zero();
  Z.head<ix::n>() = eq.X;
  const Eigen::VectorXd c = jourdain_contacts(p, ModelConfig{}, Z, eq.u);
  BOOST_REQUIRE_EQUAL(c.size(), icontact::n);
  MOTO_CHECK_CLOSE(c(icontact::F_fz), 1494.3, (Tol{0, 0.05}), "F_fz (docs/model.md sec. 7)");
  MOTO_CHECK_CLOSE(c(icontact::F_rz), 1478.1, (Tol{0, 0.05}), "F_rz (docs/model.md sec. 7)");
  MOTO_CHECK_CLOSE(c(icontact::kappa_r), 2.457e-3, (Tol{5e-4, 0}), "kappa_r (docs/model.md sec. 11)");
  // Front rolls freely (F_fx = 0): kappa_f = 0 up to the Newton residual.
  BOOST_CHECK_SMALL(c(icontact::kappa_f), 1e-9);
  BOOST_CHECK_SMALL(c(icontact::beta_f), 1e-12);
  BOOST_CHECK_SMALL(c(icontact::gamma_r), 1e-15);
  // Leaning right (phi > 0): rear camber gamma_r = -phi (docs/model.md sec. 8.3).
  Z(ix::phi) = 0.1;
  MOTO_CHECK_CLOSE(jourdain_contacts(p, ModelConfig{}, Z, eq.u)(icontact::gamma_r), -0.1, (Tol{1e-12, 0}), "gamma_r");
}

// --- atomic write ----------------------------------------------------------------------------

// The log text goes through moto::io::write_file_atomic: a failure while producing it leaves no
// file under the final name and no temporary, and keeps a previous log.
BOOST_AUTO_TEST_CASE(no_final_file_when_writing_fails_midway) {
  TempDir d("abort");
  const std::string path = d.file("log.csv");
  BOOST_CHECK_THROW(io::write_file_atomic(path,
                                          [&](std::ostream& os) {
                                            write_truth_csv(os, some_record({0.0}));
                                            BOOST_CHECK(!fs::exists(path));  // nothing under the final name while writing
                                            BOOST_CHECK_EQUAL(d.entries(), 1u);  // the temporary, in the target's directory
                                            throw std::runtime_error("simulated failure while producing rows");
                                          }),
                    std::runtime_error);
  BOOST_CHECK(!fs::exists(path));
  BOOST_CHECK_EQUAL(d.entries(), 0u);  // temporary removed
}

BOOST_AUTO_TEST_CASE(failed_write_keeps_previous_log) {
  TempDir d("keep");
  const std::string path = d.file("log.csv");
  write_truth_log(path, some_record({0.0}));
  const auto before = read_lines(path);
  // A record whose sample does not match its columns is refused while writing.
  RunRecord bad = some_record({0.0, 0.01});
  bad.samples[1].extras.resize(3);
  BOOST_CHECK_THROW(write_truth_log(path, bad), std::invalid_argument);
  BOOST_CHECK(read_lines(path) == before);
  BOOST_CHECK_EQUAL(d.entries(), 2u);  // the log and its status
}

BOOST_AUTO_TEST_CASE(unwritable_directory_throws_and_leaves_nothing) {
  TempDir d("nodir");
  const std::string path = d.file("missing/sub/log.csv");
  BOOST_CHECK_THROW(write_truth_log(path, some_record({0.0})), std::runtime_error);
  BOOST_CHECK(!fs::exists(path));
  BOOST_CHECK_EQUAL(d.entries(), 0u);
}

BOOST_AUTO_TEST_CASE(status_sidecar) {
  TempDir d("status");
  const std::string path = d.file("run.csv");
  RunStatus st;
  st.status = SimStatus::integrator_failure;
  st.message = "non-finite state at t = 1.5 s \"x\"";
  st.samples = 151;
  st.t_end = 1.5;
  st.engine = "jourdain";
  RunRecord rec = some_record({0.0});
  rec.status = st;
  write_truth_log(path, rec);
  BOOST_CHECK(fs::exists(path));
  const auto lines = read_lines(status_path(path));
  BOOST_CHECK_EQUAL(status_path(path), path + ".status");
  const std::string all = [&] {
    std::string s;
    for (const auto& l : lines) s += l + "\n";
    return s;
  }();
  BOOST_CHECK(all.find("status = \"integrator_failure\"") != std::string::npos);
  BOOST_CHECK(all.find("message = \"non-finite state at t = 1.5 s \\\"x\\\"\"") != std::string::npos);
  BOOST_CHECK(all.find("samples = 151") != std::string::npos);
  BOOST_CHECK_EQUAL(d.entries(), 2u);
}

// --- exact replay ----------------------------------------------------------------------------

// Record the closed-loop lane change, write its truth log, replay the log's inputs open loop from
// the same initial state on the same sample grid: the integrator sees identical inputs over
// identical intervals, so the trajectories agree to the last bit (checked to 1e-12 relative to
// allow a different but equally valid floating-point evaluation order; in practice they are equal).
BOOST_AUTO_TEST_CASE(replay_reproduces_recorded_run) {
  TempDir d("replay");
  const Scenario s = load_scenario(test::source_path("scenarios/lane_change_100kph.toml"));
  const RunRecord rec = JourdainPlant().run(s, {});
  BOOST_REQUIRE(rec.status.status == SimStatus::completed);
  const std::string log = d.file("recorded.csv");
  write_truth_log(log, rec);

  std::ofstream(d.file("replay.toml")) << "[scenario]\nvehicle = \"" << s.vehicle_file
                                       << "\"\nspeed_kph = 100.0\nduration = 8.0\nsample_rate = 100.0\n"
                                          "[integrator]\nrel_tol = 1e-8\nabs_tol = 1e-10\n"
                                          "[manoeuvre]\ntype = \"replay\"\nfile = \"recorded.csv\"\n";
  const Scenario r = load_scenario(d.file("replay.toml"));
  BOOST_REQUIRE_EQUAL(r.replay.record.t.size(), rec.samples.size());
  const RunRecord rep = JourdainPlant().run(r, {});
  BOOST_REQUIRE(rep.status.status == SimStatus::completed);
  BOOST_REQUIRE_EQUAL(rep.samples.size(), rec.samples.size());
  double worst = 0.0;
  for (std::size_t k = 0; k < rec.samples.size(); ++k) {
    BOOST_REQUIRE(rep.samples[k].u == rec.samples[k].u);  // same inputs, bit for bit
    const FullState& a = rep.samples[k].Z;
    const FullState& b = rec.samples[k].Z;
    for (int i = 0; i < ifull::n; ++i)
      worst = std::max(worst, std::abs(a(i) - b(i)) / std::max(1.0, std::abs(b(i))));
  }
  BOOST_TEST_MESSAGE("replay vs recorded run: largest relative state difference " << worst);
  BOOST_CHECK_LE(worst, 1e-12);

  // And the piecewise-constant lookup itself: between samples the earlier input holds.
  const Replay rp(r.replay.record);
  const FullState Z = FullState::Zero();
  BOOST_CHECK(rp(0.355, Z) == rec.samples[35].u);
  BOOST_CHECK(rp(0.36, Z) == rec.samples[36].u);
  BOOST_CHECK(rp(100.0, Z) == rec.samples.back().u);
  BOOST_CHECK_THROW(rp(-0.01, Z), std::invalid_argument);
}
