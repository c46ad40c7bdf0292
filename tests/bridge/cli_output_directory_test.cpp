// Unit test of the CLI's output directory (bridge/cli/output_directory.hpp, README "The CLI"): a
// refusal after create() removes only what this process made (the --out leaf with its contents,
// made parents only while empty); a directory made by anyone else (a sibling run, a concurrent
// process, the user) and its files survive; a failure after started() keeps what was written and
// says so in one line. The commands end to end: tests/bridge/CMakeLists.txt (cli_*_leaves_no_out,
// cli_*_keeps_user_dir, cli_*_keeps_partial).
#define BOOST_TEST_MODULE cli_output_directory_test
#include <boost/test/unit_test.hpp>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "moto/io/input_error.hpp"
#include "output_directory.hpp"

namespace fs = std::filesystem;
using moto::cli::OutputDirectory;

namespace {
/// This run's scratch root: below the test's working directory (the build tree), unique per
/// process (concurrent ctest runs of main and a worktree), removed at the end.
fs::path root_dir() {
  static const fs::path d = fs::absolute("cli_output_directory_test." + std::to_string(getpid()));
  return d;
}
struct ScratchRoot {
  ScratchRoot() { fs::create_directories(root_dir()); }
  ~ScratchRoot() { fs::remove_all(root_dir()); }
};
/// A fresh scratch directory per test case.
fs::path scratch(const std::string& name) {
  const fs::path d = root_dir() / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}
void write(const fs::path& f, const std::string& text) { std::ofstream(f) << text; }
std::string read(const fs::path& f) {
  std::ifstream in(f);
  return std::string(std::istreambuf_iterator<char>(in), {});
}
enum class Fail { no, before_start, after_start };
/// A command on `out`: create(), `body` (writes), then a failure before or after started() or
/// none; returns what the helper wrote on its note stream.
template <class F>
std::string command(const std::string& out, Fail fail, F body) {
  std::ostringstream note;
  try {
    OutputDirectory d("moto test", "--out", out, note);
    d.create();
    body(d);
    if (fail == Fail::before_start) throw std::runtime_error("refused");
    d.started();
    if (fail == Fail::after_start) throw std::runtime_error("job failed");
  } catch (const std::runtime_error&) {
  }
  return note.str();
}
void nothing(OutputDirectory&) {}
}  // namespace

BOOST_GLOBAL_FIXTURE(ScratchRoot);

BOOST_AUTO_TEST_CASE(a_refusal_removes_the_directories_it_made_with_their_files) {
  const fs::path root = scratch("fresh");
  const fs::path out = root / "a" / "b" / "c";
  command(out.string(), Fail::before_start, [&](OutputDirectory& d) {
    BOOST_TEST(d.made().size() == 3u);  // a, a/b, a/b/c
    write(out / "half.csv", "time [s]\n");
    fs::create_directories(out / "run");
  });
  BOOST_TEST(!fs::exists(root / "a"));  // the leaf with its contents, then the empty parents
  BOOST_TEST(fs::is_directory(root));   // the one that existed stays
}

BOOST_AUTO_TEST_CASE(siblings_under_a_parent_made_by_neither_survive_each_others_refusal) {
  const fs::path root = scratch("siblings_neither");
  fs::create_directories(root / "shared");  // made by someone else
  command((root / "shared" / "a").string(), Fail::no, [&](OutputDirectory&) { write(root / "shared" / "a" / "report.md", "A"); });
  command((root / "shared" / "b").string(), Fail::before_start, [&](OutputDirectory& d) {
    BOOST_TEST(d.made().size() == 1u);  // only b: shared existed
    write(root / "shared" / "b" / "x.csv", "1\n");
  });
  BOOST_TEST(!fs::exists(root / "shared" / "b"));
  BOOST_TEST(read(root / "shared" / "a" / "report.md") == "A");
}

BOOST_AUTO_TEST_CASE(a_parent_made_by_the_failing_run_stays_while_a_sibling_is_in_it) {
  const fs::path root = scratch("siblings_one");
  // B constructs first and makes the parent; A, started later, writes its result beside B's
  // directory; B then fails: its leaf goes, the parent it made stays (not empty), A's file survives.
  std::ostringstream note;
  try {
    OutputDirectory b("moto test", "--out", (root / "shared" / "b").string(), note);
    b.create();
    BOOST_TEST(b.made().size() == 2u);  // shared and shared/b
    command((root / "shared" / "a").string(), Fail::no, [&](OutputDirectory& a) {
      BOOST_TEST(a.made().size() == 1u);  // shared/a only
      write(root / "shared" / "a" / "report.md", "A");
    });
    throw std::runtime_error("B refused");
  } catch (const std::runtime_error&) {
  }
  BOOST_TEST(!fs::exists(root / "shared" / "b"));
  BOOST_TEST(read(root / "shared" / "a" / "report.md") == "A");
}

BOOST_AUTO_TEST_CASE(a_directory_made_concurrently_after_construction_is_not_this_process_s) {
  const fs::path root = scratch("concurrent");
  const fs::path out = root / "p" / "out";
  std::ostringstream note;
  try {
    OutputDirectory d("moto test", "--out", out.string(), note);
    // Another process makes the whole path and writes into it between construction and create().
    fs::create_directories(out);
    write(out / "theirs.csv", "1\n");
    d.create();
    BOOST_TEST(d.made().empty());
    throw std::runtime_error("refused");
  } catch (const std::runtime_error&) {
  }
  BOOST_TEST(read(out / "theirs.csv") == "1\n");
}

BOOST_AUTO_TEST_CASE(dot_dotdot_trailing_slash_and_symbolic_links) {
  const fs::path root = scratch("paths");
  const fs::path user = root / "user";
  fs::create_directories(user);
  write(user / "notes.txt", "mine");
  // "." and ".." and "user/" name existing directories: nothing made, nothing removed.
  for (const std::string& p : {(user / ".").string(), (user / "..").string(), user.string() + "/", user.string() + "//./"})
    command(p, Fail::before_start, [&](OutputDirectory& d) { BOOST_TEST(d.made().empty(), p); });
  BOOST_TEST(read(user / "notes.txt") == "mine");
  // A missing parent with a trailing slash: both made, both removed.
  command((root / "n1").string() + "/n2/", Fail::before_start, [&](OutputDirectory& d) { BOOST_TEST(d.made().size() == 2u); });
  BOOST_TEST(!fs::exists(root / "n1"));
  // "m/../x" with m missing: m and x are made as the kernel resolves the path; both go again.
  command((root / "m" / ".." / "x").string(), Fail::before_start, [&](OutputDirectory& d) { BOOST_TEST(d.made().size() == 2u); });
  BOOST_TEST(!fs::exists(root / "m"));
  BOOST_TEST(!fs::exists(root / "x"));
  // "lnk/../y", lnk a link to user/sub: the kernel makes user/y (the link's target's parent);
  // that is what the helper made and removes; the user's directory and file stay.
  fs::create_directories(user / "sub");
  fs::create_directory_symlink(user / "sub", root / "lnk");
  command((root / "lnk" / ".." / "y").string(), Fail::before_start, [&](OutputDirectory& d) { BOOST_TEST(d.made().size() == 1u); });
  BOOST_TEST(!fs::exists(user / "y"));
  BOOST_TEST(fs::is_directory(user / "sub"));
  // --out a link to the user's directory: it exists, nothing is made or removed.
  command((root / "lnk").string(), Fail::before_start, [&](OutputDirectory& d) { BOOST_TEST(d.made().empty()); });
  BOOST_TEST(fs::is_symlink(root / "lnk"));
  // The leaf made, then replaced by a link to the user's directory before the failure: only the
  // link goes (remove_all does not follow it).
  command((root / "z").string(), Fail::before_start, [&](OutputDirectory&) {
    fs::remove(root / "z");
    fs::create_directory_symlink(user, root / "z");
  });
  BOOST_TEST(!fs::exists(fs::symlink_status(root / "z")));
  BOOST_TEST(read(user / "notes.txt") == "mine");
}

BOOST_AUTO_TEST_CASE(a_failure_after_the_start_keeps_what_was_written_and_says_where) {
  const fs::path root = scratch("partial");
  const fs::path out = root / "new" / "run";
  const std::string note = command(out.string(), Fail::after_start, [&](OutputDirectory&) { write(out / "metrics.json", "{}"); });
  BOOST_TEST(read(out / "metrics.json") == "{}");
  BOOST_TEST(note == "moto test: --out " + out.string() + ": partial results of the failed run kept (no report)\n");
  // Success and keep(): no note, the directory stays.
  BOOST_TEST(command((root / "ok").string(), Fail::no, nothing).empty());
  BOOST_TEST(fs::is_directory(root / "ok"));
  std::ostringstream kept_note;
  try {
    OutputDirectory d("moto test", "--out", (root / "failed_run").string(), kept_note);
    d.create();
    write(root / "failed_run" / "truth.csv", "# status: integrator_failure\n");
    d.keep();  // simulate: a failed run's log is its result
    throw std::runtime_error("integrator failure");
  } catch (const std::runtime_error&) {
  }
  BOOST_TEST(fs::exists(root / "failed_run" / "truth.csv"));
  BOOST_TEST(kept_note.str().empty());
}

BOOST_AUTO_TEST_CASE(a_directory_under_a_file_is_one_input_error_naming_the_option_and_the_path) {
  const fs::path root = scratch("under_file");
  write(root / "file", "x");
  const std::string out = (root / "new" / "file" / "sub").string();
  fs::create_directories(root / "new");
  write(root / "new" / "file", "x");
  std::ostringstream note;
  OutputDirectory d("moto test", "--out", out, note);
  try {
    d.create();
    BOOST_FAIL("created a directory under a regular file");
  } catch (const moto::InputError& e) {
    BOOST_TEST(std::string(e.what()).rfind("--out: " + out + ": cannot create the output directory", 0) == 0);
  }
  BOOST_TEST(read(root / "new" / "file") == "x");
  // A parent that existed before the refused component stays, and so does the file in the way.
  const std::string out2 = (root / "made" / "file2" / "sub").string();
  OutputDirectory d2("moto test", "--out", out2, note);
  fs::create_directories(root / "made");  // exists: not d2's
  write(root / "made" / "file2", "y");
  BOOST_CHECK_THROW(d2.create(), moto::InputError);
  BOOST_TEST(d2.made().empty());
  BOOST_TEST(read(root / "made" / "file2") == "y");
  // A parent it made before the refused component is removed again: a component of 300 bytes is
  // over every Linux file system's NAME_MAX of 255 (ENAMETOOLONG), refused after made_here was made.
  const std::string out3 = (root / "made_here" / std::string(300, 'a')).string();
  OutputDirectory d3("moto test", "--out", out3, note);
  BOOST_CHECK_THROW(d3.create(), moto::InputError);
  BOOST_TEST(d3.made().empty());
  BOOST_TEST(!fs::exists(root / "made_here"));
  BOOST_TEST(fs::is_directory(root));
}

BOOST_AUTO_TEST_CASE(an_empty_path_is_refused_not_taken_for_the_working_directory) {
  std::ostringstream note;
  OutputDirectory d("moto test", "--out", "", note);
  try {
    d.create();
    BOOST_FAIL("an empty --out was accepted");
  } catch (const moto::InputError& e) {
    BOOST_TEST(std::string(e.what()) == "--out: empty; allowed: a directory path");
  }
  BOOST_TEST(d.made().empty());
}

// A path that is not UTF-8 (byte 0xE9) is refused at construction, one line naming the option and
// the path (the byte shown as U+FFFD), before anything is made.
BOOST_AUTO_TEST_CASE(a_non_utf8_path_is_refused_up_front) {
  const fs::path root = scratch("non_utf8");
  const std::string bad = (root / "out").string() + "\xE9";
  std::ostringstream note;
  try {
    OutputDirectory d("moto test", "--out", bad, note);
    BOOST_FAIL("a non-UTF-8 --out was accepted");
  } catch (const moto::InputError& e) {
    const std::string what = e.what();
    BOOST_TEST(what == "--out: \"" + (root / "out").string() + "\xEF\xBF\xBD\": not valid UTF-8; allowed: a path in UTF-8 "
                           "(metrics.json and --json record it as given)", what);
  }
  BOOST_TEST(!fs::exists(bad));
  BOOST_TEST(note.str().empty());
}

BOOST_AUTO_TEST_CASE(a_shared_leaf_is_removed_only_while_empty) {
  // moto campaign run: a concurrent shard may be drawing into the DIR this process made; a failure
  // before the start removes DIR/draws and DIR only while empty, never another process's files.
  const fs::path root = scratch("shared");
  for (bool foreign : {false, true}) {
    const fs::path out = root / (foreign ? "busy" : "idle") / "dir";
    std::ostringstream note;
    try {
      OutputDirectory d("moto test", "--out", out.string(), note);
      d.leaf_only_while_empty("draws");
      d.create();
      BOOST_TEST(d.made().size() == 2u);  // busy|idle, dir
      fs::create_directories(out / "draws");  // the runner's claim
      if (foreign) write(out / "draws" / "draw_00000000.json", "{}");  // another shard's draw
      throw std::runtime_error("refused before the start");
    } catch (const std::runtime_error&) {
    }
    BOOST_TEST(note.str().empty());
    if (foreign) BOOST_TEST(read(out / "draws" / "draw_00000000.json") == "{}");  // kept, and its directories
    else BOOST_TEST(!fs::exists(root / "idle"));  // empty: all that was made is gone
  }
}
