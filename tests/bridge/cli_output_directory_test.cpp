// Unit test of the CLI's output directory (bridge/cli/output_directory.hpp, README "The CLI"): a
// command that fails leaves no directory of its own behind, and never removes or empties a
// directory that existed before it. The commands' refusals are tested end to end in
// tests/bridge/CMakeLists.txt (cli_*_leaves_no_out, cli_*_keeps_user_dir); here the failures after
// the directory was written to, which no input of the shipped commands reaches on purpose.
#define BOOST_TEST_MODULE cli_output_directory_test
#include <boost/test/unit_test.hpp>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "moto/io/input_error.hpp"
#include "output_directory.hpp"

namespace fs = std::filesystem;
using moto::cli::OutputDirectory;

namespace {
/// A fresh scratch directory per test case, below the build tree's temporary directory.
fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("moto_output_directory_test_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}
void write(const fs::path& f, const std::string& text) { std::ofstream(f) << text; }
std::string read(const fs::path& f) {
  std::ifstream in(f);
  return std::string(std::istreambuf_iterator<char>(in), {});
}
/// Runs `body` with an OutputDirectory on `out` that creates it; `body` may throw (swallowed).
template <class F>
void command(const fs::path& out, OutputDirectory::Cleanup c, F body) {
  try {
    OutputDirectory d("--out", out.string(), c);
    d.create();
    body(d);
  } catch (const std::runtime_error&) {
  }
}
}  // namespace

BOOST_AUTO_TEST_CASE(a_failed_command_removes_the_directories_it_created_with_their_files) {
  const fs::path root = scratch("fresh");
  const fs::path out = root / "a" / "b" / "c";
  command(out, OutputDirectory::Cleanup::all, [&](OutputDirectory&) {
    write(out / "half.csv", "time [s]\n");
    fs::create_directories(out / "run");
    throw std::runtime_error("job failed");
  });
  BOOST_TEST(!fs::exists(root / "a"));  // the outermost directory it created, with everything in it
  BOOST_TEST(fs::is_directory(root));   // the one that existed stays
}

BOOST_AUTO_TEST_CASE(a_user_directory_and_its_files_survive_a_failure) {
  const fs::path user = scratch("user");
  write(user / "notes.txt", "mine");
  // --out is the user's directory itself: nothing of it is removed (what the command wrote inside
  // stays too: the command may not tell its files from the user's).
  command(user, OutputDirectory::Cleanup::all, [&](OutputDirectory&) { throw std::runtime_error("refused"); });
  BOOST_TEST(fs::is_directory(user));
  BOOST_TEST(read(user / "notes.txt") == "mine");
  // --out below it: only the part the command created goes.
  command(user / "new" / "run", OutputDirectory::Cleanup::all, [&](OutputDirectory&) {
    write(user / "new" / "run" / "x.csv", "1\n");
    throw std::runtime_error("refused");
  });
  BOOST_TEST(!fs::exists(user / "new"));
  BOOST_TEST(read(user / "notes.txt") == "mine");
}

BOOST_AUTO_TEST_CASE(success_and_keep_leave_the_directory) {
  const fs::path root = scratch("kept");
  command(root / "ok", OutputDirectory::Cleanup::all, [&](OutputDirectory&) { write(root / "ok" / "r.md", "done"); });
  BOOST_TEST(read(root / "ok" / "r.md") == "done");
  // keep(): what was written before the failure is the command's result (simulate: a failed run's log).
  command(root / "failed_run", OutputDirectory::Cleanup::all, [&](OutputDirectory& d) {
    write(root / "failed_run" / "truth.csv", "# status: integrator_failure\n");
    d.keep();
    throw std::runtime_error("integrator failure");
  });
  BOOST_TEST(fs::exists(root / "failed_run" / "truth.csv"));
}

BOOST_AUTO_TEST_CASE(empty_only_keeps_a_directory_with_files_and_removes_empty_ones) {
  const fs::path root = scratch("shared");
  // A campaign directory another shard has written a draw into: it stays with the draw.
  command(root / "campaign", OutputDirectory::Cleanup::empty_only, [&](OutputDirectory&) {
    write(root / "campaign" / "draw_0.json", "{}");
    throw std::runtime_error("draw 1 failed");
  });
  BOOST_TEST(fs::exists(root / "campaign" / "draw_0.json"));
  command(root / "empty" / "dir", OutputDirectory::Cleanup::empty_only,
          [&](OutputDirectory&) { throw std::runtime_error("refused"); });
  BOOST_TEST(!fs::exists(root / "empty"));
}

BOOST_AUTO_TEST_CASE(a_directory_under_a_file_is_one_input_error_naming_the_option_and_the_path) {
  const fs::path root = scratch("under_file");
  write(root / "file", "x");
  const std::string out = (root / "file" / "sub").string();
  OutputDirectory d("--out", out);
  try {
    d.create();
    BOOST_FAIL("created a directory under a regular file");
  } catch (const moto::InputError& e) {
    BOOST_TEST(std::string(e.what()).rfind("--out: " + out + ": cannot create the output directory", 0) == 0);
  }
  BOOST_TEST(read(root / "file") == "x");
}
