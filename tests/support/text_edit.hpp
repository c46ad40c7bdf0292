// Text-file helpers of the loader tests: a bad input is a good file's text with one edit.
#pragma once

#include <boost/test/unit_test.hpp>

#include <fstream>
#include <sstream>
#include <string>

namespace moto::test {

/// The whole file at `path` (fails the test when unreadable).
inline std::string read_text(const std::string& path) {
  std::ifstream in(path);
  BOOST_REQUIRE_MESSAGE(in, "cannot read " << path);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

/// `text` with `from` replaced by `to`; `from` must occur exactly once, so that an edit can never
/// silently miss after the data file changes.
inline std::string replace_once(const std::string& text, const std::string& from, const std::string& to) {
  const auto pos = text.find(from);
  BOOST_REQUIRE_MESSAGE(pos != std::string::npos, "edit target not found: " << from);
  BOOST_REQUIRE_MESSAGE(text.find(from, pos + 1) == std::string::npos, "edit target not unique: " << from);
  std::string out = text;
  out.replace(pos, from.size(), to);
  return out;
}

/// `text` with every occurrence of `from` replaced by `to`; `from` must occur exactly `count` times,
/// for the same reason as replace_once.
inline std::string replace_n(std::string text, const std::string& from, const std::string& to, int count) {
  int n = 0;
  for (auto pos = text.find(from); pos != std::string::npos; pos = text.find(from, pos + to.size()), ++n)
    text.replace(pos, from.size(), to);
  BOOST_REQUIRE_MESSAGE(n == count, "edit target '" << from << "' found " << n << " times, expected " << count);
  return text;
}

}  // namespace moto::test
