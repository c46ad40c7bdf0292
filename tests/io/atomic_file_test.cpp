// Tests of estimator/io/src/atomic_file.cpp (StagedFiles: all or nothing) and input_file.cpp
// (directory refused, BOM skipped, output equal to an input refused).
#define BOOST_TEST_MODULE atomic_file_test
#include <boost/test/unit_test.hpp>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "moto/io/atomic_file.hpp"
#include "moto/io/input_error.hpp"
#include "moto/io/input_file.hpp"

namespace fs = std::filesystem;
using namespace moto;

namespace {
fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("moto_atomic_file_test_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}
std::size_t entries(const fs::path& d) {
  std::size_t n = 0;
  for (const auto& e : fs::directory_iterator(d)) n += e.is_regular_file() ? 1 : 0;
  return n;
}
}  // namespace

BOOST_AUTO_TEST_CASE(staged_files_appear_together_on_commit) {
  const fs::path d = fresh_dir("commit");
  io::StagedFiles files;
  files.stage((d / "a.txt").string(), [](std::ostream& os) { os << "a"; });
  files.stage((d / "b.txt").string(), [](std::ostream& os) { os << "b"; });
  BOOST_CHECK(!fs::exists(d / "a.txt") && !fs::exists(d / "b.txt"));  // only temporaries so far
  files.commit();
  BOOST_CHECK(fs::exists(d / "a.txt") && fs::exists(d / "b.txt"));
  BOOST_CHECK_EQUAL(entries(d), 2u);  // no temporary left
}

BOOST_AUTO_TEST_CASE(a_failure_while_staging_leaves_nothing) {
  const fs::path d = fresh_dir("fail");
  {
    io::StagedFiles files;
    files.stage((d / "a.txt").string(), [](std::ostream& os) { os << "a"; });
    BOOST_CHECK_THROW(files.stage((d / "b.txt").string(), [](std::ostream&) { throw std::runtime_error("boom"); }),
                      std::runtime_error);
    BOOST_CHECK_THROW(files.stage((d / "no_such_dir" / "c.txt").string(), [](std::ostream& os) { os << "c"; }),
                      std::runtime_error);
  }
  BOOST_CHECK_EQUAL(entries(d), 0u);
}

BOOST_AUTO_TEST_CASE(uncommitted_stage_is_removed_by_the_destructor) {
  const fs::path d = fresh_dir("destructor");
  {
    io::StagedFiles files;
    files.stage((d / "a.txt").string(), [](std::ostream& os) { os << "a"; });
  }
  BOOST_CHECK_EQUAL(entries(d), 0u);
}

BOOST_AUTO_TEST_CASE(input_file_refusals_and_bom) {
  const fs::path d = fresh_dir("input");
  try {
    io::read_input_file(d.string());
    BOOST_ERROR("directory accepted");
  } catch (const InputError& e) {
    BOOST_CHECK_EQUAL(e.file(), d.string());
    BOOST_CHECK_MESSAGE(std::string(e.what()).find("is a directory") != std::string::npos, e.what());
  }
  BOOST_CHECK_THROW(io::read_input_file((d / "missing.toml").string()), InputError);
  std::ofstream((d / "bom.toml").string()) << "\xEF\xBB\xBF" << "x = 1\n";
  BOOST_CHECK_EQUAL(io::read_input_file((d / "bom.toml").string()), "x = 1\n");
}

BOOST_AUTO_TEST_CASE(output_equal_to_an_input_is_refused) {
  const fs::path d = fresh_dir("same");
  const std::string log = (d / "x.csv").string();
  std::ofstream(log) << "t\n";
  try {
    io::check_output_not_input({"--out", (d / "." / "x.csv").string()}, {{"--vehicle", "v.toml"}, {"--log", log}});
    BOOST_ERROR("output == input accepted");
  } catch (const InputError& e) {
    BOOST_CHECK_MESSAGE(std::string(e.what()).rfind("--out: ", 0) == 0, e.what());
    BOOST_CHECK_MESSAGE(std::string(e.what()).find("--log") != std::string::npos, e.what());
  }
  fs::create_hard_link(log, d / "link.csv");
  BOOST_CHECK_THROW(io::check_output_not_input({"--out", (d / "link.csv").string()}, {{"--log", log}}), InputError);
  BOOST_CHECK_NO_THROW(io::check_output_not_input({"--out", (d / "y.csv").string()}, {{"--log", log}}));
  BOOST_CHECK_THROW(io::check_outputs_distinct({{"--out", "g.json"}, {"--header", "g.json"}}, {}), InputError);
}

// create_file_exclusive: the first creator wins; a file that appears while the content is being
// written (another creator finishing first, the race of a check-then-write) is not overwritten.
BOOST_AUTO_TEST_CASE(exclusive_create_never_overwrites) {
  const fs::path d = fresh_dir("exclusive");
  const std::string path = (d / "m.json").string();
  BOOST_TEST(io::create_file_exclusive(path, [](std::ostream& os) { os << "first"; }));
  BOOST_TEST(!io::create_file_exclusive(path, [](std::ostream& os) { os << "second"; }));
  BOOST_TEST(io::read_input_file(path) == "first");
  const std::string raced = (d / "r.json").string();
  const bool created = io::create_file_exclusive(raced, [&](std::ostream& os) {
    std::ofstream(raced) << "winner";  // another creator completes while this one writes
    os << "loser";
  });
  BOOST_TEST(!created);
  BOOST_TEST(io::read_input_file(raced) == "winner");
  BOOST_CHECK_EQUAL(entries(d), 2u);  // no temporary left
}
