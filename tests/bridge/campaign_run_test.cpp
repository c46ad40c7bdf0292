// Campaign runner and merge (moto/campaign/runner.hpp, report.hpp) on the tiny test campaign
// (tests/bridge/data/tiny_campaign.toml: 6 one-second draws on the jourdain plant):
//  - every draw's file is byte-identical whether computed unsharded on 1 thread or in 3 shards on
//    2 threads each, and the merged reports are identical;
//  - an interrupted run (stopped after 2 draws) resumes, computing only the rest, same bytes;
//  - merge refuses a duplicate draw, a result of another campaign file, and missing draws;
//  - the report's figures: per (scenario, plant) a CDF figure per key state and the sensitivity
//    chart, each as PNG and SVG, named in report.md, byte-identical when drawn again; none with
//    figures off;
//  - of two claimers of one directory at once exactly one wins (claim_directory);
//  - a rear-body shift (perturb.hpp) keeps both wheel centres and G_f where they were.
#define BOOST_TEST_MODULE campaign_run
#include <boost/test/unit_test.hpp>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include <unistd.h>  // getpid

#include "moto/campaign/perturb.hpp"
#include "moto/campaign/report.hpp"
#include "moto/campaign/runner.hpp"
#include "moto/estimator/kinematics.hpp"
#include "moto/io/input_error.hpp"
#include "moto/io/vehicle_loader.hpp"
#include "figure_files.hpp"
#include "test_paths.hpp"

namespace fs = std::filesystem;
using namespace moto::campaign;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

const Setup& tiny() {
  static const Setup su = make_setup(moto::test::source_path("tests/bridge/data/tiny_campaign.toml"));
  return su;
}

// A scratch directory of this process (its pid in the name: ctest runs of other worktrees on the
// same machine use the same /tmp); all of them are removed when the test module ends (RemoveScratch).
std::string scratch_prefix() { return "moto_campaign_test_" + std::to_string(::getpid()) + "_"; }
fs::path fresh(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / (scratch_prefix() + name);
  fs::remove_all(d);
  return d;
}
struct RemoveScratch {
  ~RemoveScratch() {
    std::error_code ec;
    // advanced with increment(ec): a destructor must not throw while listing /tmp
    for (fs::directory_iterator it(fs::temp_directory_path(), ec), end; !ec && it != end; it.increment(ec))
      if (it->path().filename().string().rfind(scratch_prefix(), 0) == 0) fs::remove_all(it->path(), ec);
  }
};

RunTotals run(const fs::path& dir, Shard sh, int threads, std::uint64_t max_new = 0) {
  RunOptions o;
  o.out_dir = dir.string();
  o.shard = sh;
  o.threads = threads;
  o.max_new_draws = max_new;
  return run_campaign(tiny(), o);
}

std::string report_of(const fs::path& dir) {
  ReportOptions o;
  o.dirs = {dir.string()};
  o.out_dir = dir.string();
  o.figures = false;
  return slurp(write_report(o).report);
}

/// The test's reference: the unsharded single-thread run (computed once).
const fs::path& reference() {
  static const fs::path d = [] {
    const fs::path r = fresh("reference");
    run(r, {0, 1}, 1);
    return r;
  }();
  return d;
}

template <class F> void refused_with(F f, const std::string& needle) {
  try {
    f();
  } catch (const std::exception& e) {
    BOOST_TEST(std::string(e.what()).find(needle) != std::string::npos, e.what());
    return;
  }
  BOOST_FAIL("not refused: " + needle);
}

}  // namespace

BOOST_TEST_GLOBAL_FIXTURE(RemoveScratch);

BOOST_AUTO_TEST_CASE(shards_and_threads_give_the_same_bytes) {
  const fs::path sharded = fresh("sharded");
  std::uint64_t total = 0;
  for (std::uint64_t i = 0; i < 3; ++i) total += run(sharded, {i, 3}, 2).computed;
  BOOST_TEST(total == 6u);
  for (std::uint64_t k = 0; k < 6; ++k) {
    const std::string a = slurp(draw_path(reference().string(), k)), b = slurp(draw_path(sharded.string(), k));
    BOOST_TEST(!a.empty());
    BOOST_TEST(a == b, "draw " << k);
  }
  BOOST_TEST(report_of(reference()) == report_of(sharded));
  // Each draw holds every setting's metrics and its drawn parameters.
  const auto j = nlohmann::json::parse(slurp(draw_path(reference().string(), 0)));
  BOOST_TEST(j["runs"].size() == 3u);
  BOOST_TEST(j["parameters"].size() == 5u);
  BOOST_TEST(!j["runs"][0].contains("error"), j["runs"][0].dump());
  // No danger scenario: no event truth, no judged warnings, no danger table.
  BOOST_TEST(!j["runs"][0].contains("danger"));
  BOOST_TEST(!j["runs"][0].contains("detection"));
  BOOST_TEST(report_of(reference()).find("## Danger warnings") == std::string::npos);
}

BOOST_AUTO_TEST_CASE(report_figures) {
  // Reports of the reference draws into two directories, with figures (drawn by gnuplot).
  const fs::path a = fresh("figures_a"), b = fresh("figures_b");
  std::vector<std::string> md;
  for (const fs::path& d : {a, b}) {
    ReportOptions o;
    o.dirs = {reference().string()};
    o.out_dir = d.string();
    md.push_back(slurp(write_report(o).report));
  }
  // The one (scenario, plant) of the tiny campaign: a CDF per key state (v_x, v_y, F_fy, F_ry)
  // and, with its 5 uncertain parameters, the sensitivity chart.
  std::vector<std::string> expected;
  for (const char* st : {"F_fy", "F_ry", "v_x", "v_y"}) expected.push_back(std::string("cdf_straight_50kph_jourdain_") + st);
  expected.push_back("sensitivity_straight_50kph_jourdain");
  for (const char* ext : {".png", ".svg"}) {
    std::vector<std::string> files = moto::test::files_ending(a, ext);
    for (std::string& f : files) {
      const std::string bytes = slurp(a / f);
      BOOST_TEST((std::string(ext) == ".png" ? moto::test::is_png(bytes) : moto::test::is_svg(bytes)), f);
      BOOST_TEST(bytes == slurp(b / f), f);  // deterministic
      if (std::string(ext) == ".png") BOOST_TEST(md[0].find("](" + f + ")") != std::string::npos, f);
      f = fs::path(f).replace_extension().string();
    }
    BOOST_TEST(files == expected, boost::test_tools::per_element());
  }
  BOOST_TEST(md[0] == md[1]);
  // The CDF marks each setting's 95th and 99th percentile; the chart labels each parameter with its unit.
  const std::string cdf = slurp(a / "cdf_straight_50kph_jourdain_v_x.svg"), sens = slurp(a / "sensitivity_straight_50kph_jourdain.svg");
  for (const char* text : {"95th percentile", "99th percentile", "RMSE of forward speed v_x [km/h]"})
    BOOST_TEST(cdf.find(text) != std::string::npos, text);
  for (const char* text : {"rider_mass [-]", "imu_roll [deg]", "speed [km/h]", "Spearman rank correlation rho [-]"})
    BOOST_TEST(sens.find(text) != std::string::npos, text);
  // Figures off (--no-figures): report.md only.
  const fs::path off = fresh("figures_off");
  ReportOptions o;
  o.dirs = {reference().string()};
  o.out_dir = off.string();
  o.figures = false;
  BOOST_TEST(slurp(write_report(o).report).find("## Figures") == std::string::npos);
  BOOST_TEST(moto::test::files_ending(off, ".png").empty());
  BOOST_TEST(moto::test::files_ending(off, ".svg").empty());
}

BOOST_AUTO_TEST_CASE(interrupted_run_resumes) {
  const fs::path d = fresh("resume");
  BOOST_TEST(run(d, {0, 1}, 1, /*max_new=*/2).computed == 2u);  // "killed" after two draws
  const RunTotals t = run(d, {0, 1}, 2);
  BOOST_TEST(t.already_complete == 2u);
  BOOST_TEST(t.computed == 4u);
  for (std::uint64_t k = 0; k < 6; ++k)
    BOOST_TEST(slurp(draw_path(reference().string(), k)) == slurp(draw_path(d.string(), k)), "draw " << k);
  BOOST_TEST(run(d, {0, 1}, 1).computed == 0u);  // nothing left
}

BOOST_AUTO_TEST_CASE(merge_refusals) {
  // Missing draws: listed, refused unless allowed.
  const fs::path part = fresh("partial");
  run(part, {1, 3}, 1);  // draws 1 and 4
  refused_with([&] { report_of(part); }, "4 draws missing: 0, 2-3, 5");
  ReportOptions o;
  o.dirs = {part.string()};
  o.out_dir = part.string();
  o.figures = false;
  o.allow_missing = true;
  BOOST_TEST(slurp(write_report(o).report).find("missing draws: 0, 2-3, 5") != std::string::npos);
  // Duplicate draw: the same index in two directories.
  refused_with([&] { merge_results({reference().string(), part.string()}); }, "duplicate: draw 1");
  // Mixed campaign files: a copy of the campaign with one more comment line is another campaign.
  const fs::path other = fresh("other");
  fs::create_directories(other);
  const fs::path file = other / "tiny_changed.toml";
  std::ofstream(file) << slurp(moto::test::source_path("tests/bridge/data/tiny_campaign.toml")) << "# changed\n";
  RunOptions ro;
  ro.out_dir = (other / "out").string();
  ro.max_new_draws = 1;
  run_campaign(make_setup(file.string()), ro);
  refused_with([&] { merge_results({reference().string(), ro.out_dir}); }, "mixed campaign files");
  fs::copy_file(draw_path(ro.out_dir, 0), draw_path(part.string(), 0));
  refused_with([&] { merge_results({part.string()}); }, "another campaign's");
  // And the runner refuses to mix them in one directory.
  refused_with([&] { run(ro.out_dir, {0, 1}, 1); }, "another campaign");
}

// Two claimers of one fresh directory, of different campaigns, at once (two threads released
// together): exactly one may claim it, whichever; the other is refused, and the manifest is the
// winner's, complete. Repeated over fresh directories so that both orders and the tight race occur;
// a check-then-write claim lets both through whenever both checks precede both writes.
BOOST_AUTO_TEST_CASE(two_claimers_exactly_one_wins) {
  Setup other = tiny();
  other.campaign.hash = "0000000000000000";  // another campaign's manifest
  const Setup* setups[2] = {&tiny(), &other};
  for (int round = 0; round < 200; ++round) {
    const fs::path dir = fresh("claim_" + std::to_string(round));
    std::atomic<int> ready{0};
    bool won[2] = {false, false};
    std::string unexpected[2];  // an error other than the refusal, reported below, not std::terminate
    std::thread t[2];
    for (int i = 0; i < 2; ++i)
      t[i] = std::thread([&, i] {
        ++ready;
        while (ready.load() < 2) {}  // both start together
        try {
          claim_directory(*setups[i], dir.string());
          won[i] = true;
        } catch (const moto::InputError&) {
        } catch (const std::exception& e) {
          unexpected[i] = e.what();
        }
      });
    for (auto& th : t) th.join();
    for (int i = 0; i < 2; ++i)
      BOOST_REQUIRE_MESSAGE(unexpected[i].empty(), "round " << round << ", claimer " << i << ": " << unexpected[i]);
    BOOST_REQUIRE_MESSAGE(won[0] != won[1], "round " << round << ": winners " << won[0] << ", " << won[1]);
    const std::string text = slurp(dir / "campaign.json");
    BOOST_TEST(text == manifest(*setups[won[0] ? 0 : 1]).dump(2) + "\n", "round " << round);
    std::size_t files = 0;  // no temporary left beside it
    for (const auto& e : fs::directory_iterator(dir)) files += e.is_regular_file() ? 1 : 0;
    BOOST_TEST(files == 1u);
    fs::remove_all(dir);
  }
}

BOOST_AUTO_TEST_CASE(rear_body_shift_keeps_the_wheels_in_place) {
  const moto::VehicleParams p = moto::io::load_vehicle(moto::test::source_path("data/vehicles/gsxr1000.toml"));
  const double dx = 0.05;  // [m]
  const moto::VehicleParams q = with_rear_body_shift(p, dx);
  const moto::Vec7<double> z = moto::Vec7<double>::Zero();
  const auto a = moto::body_poses(p, z), b = moto::body_poses(q, z);
  // Positions from the new V (dx ahead of the old one): old - dx x, to round-off of ~1 m values.
  const Eigen::Vector3d shift(dx, 0, 0);
  for (int body : {moto::kRearWheel, moto::kFrontWheel, moto::kFrontAssembly})
    BOOST_TEST((b.p_OBcm_O[body] - (a.p_OBcm_O[body] - shift)).norm() < 1e-14, "body " << body);
  BOOST_TEST((b.p_OBcm_O[moto::kRearBody] - a.p_OBcm_O[moto::kRearBody]).norm() < 1e-14);  // G_r above V
}
