// Typed JSON reads with one-line InputError refusals (json_reader.hpp).
#include "json_reader.hpp"

#include <cstdint>

#include "moto/estimator/state.hpp"
#include "moto/io/input_file.hpp"

namespace moto::io::detail {

using nlohmann::json;

const json& JsonReader::at(const json& j, const std::string& key, const std::string& path) const {
  if (!j.is_object() || !j.contains(key)) fail(path + key, "missing required key");
  return j.at(key);
}

double JsonReader::number(const json& j, const std::string& key, const std::string& path) const {
  const json& v = at(j, key, path);
  if (!v.is_number()) fail(path + key, "expected a number");
  return v.get<double>();
}

std::string JsonReader::string(const json& j, const std::string& key, const std::string& path) const {
  const json& v = at(j, key, path);
  if (!v.is_string()) fail(path + key, "expected a string");
  return v.get<std::string>();
}

bool JsonReader::boolean(const json& j, const std::string& key, const std::string& path) const {
  const json& v = at(j, key, path);
  if (!v.is_boolean()) fail(path + key, "expected true or false");
  return v.get<bool>();
}

double JsonReader::positive(const json& j, const std::string& key, double hi, const std::string& path) const {
  const double v = number(j, key, path);
  if (!(v > 0.0 && v <= hi))
    fail(path + key, "found " + json(v).dump() + "; allowed: a number in (0, " + json(hi).dump() + "]");
  return v;
}

int JsonReader::integer(const json& j, const std::string& key, int lo, int hi, const std::string& path) const {
  const json& v = at(j, key, path);
  const std::string allowed = "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  // Counts are integers: 2.0 and 1e300 are refused (no double-to-int cast of an out-of-range value).
  if (!v.is_number_integer()) fail(path + key, "found " + v.dump() + "; allowed: " + allowed);
  const bool too_big = v.is_number_unsigned() && v.get<std::uint64_t>() > static_cast<std::uint64_t>(hi);
  if (too_big || v.get<std::int64_t>() < lo || v.get<std::int64_t>() > hi) fail(path + key, "found " + v.dump() + "; allowed: " + allowed);
  return static_cast<int>(v.get<std::int64_t>());
}

double JsonReader::entry(const json& x, const std::string& key, const std::string& path, const std::string& where) const {
  if (!x.is_number()) fail(path + key, "entry " + where + " is not a number");
  return x.get<double>();
}

Eigen::MatrixXd JsonReader::matrix(const json& j, const std::string& key, Eigen::Index rows, Eigen::Index cols,
                                   const std::string& path) const {
  const json& v = at(j, key, path);
  const std::string shape = std::to_string(rows) + " x " + std::to_string(cols);
  if (!v.is_array() || static_cast<Eigen::Index>(v.size()) != rows)
    fail(path + key, "expected a " + shape + " matrix (array of " + std::to_string(rows) + " rows)");
  Eigen::MatrixXd M(rows, cols);
  for (Eigen::Index i = 0; i < rows; ++i) {
    const json& r = v[static_cast<std::size_t>(i)];
    if (!r.is_array() || static_cast<Eigen::Index>(r.size()) != cols)
      fail(path + key, "row " + std::to_string(i) + ": expected " + std::to_string(cols) + " numbers (" + shape + ")");
    for (Eigen::Index c = 0; c < cols; ++c)
      M(i, c) = entry(r[static_cast<std::size_t>(c)], key, path, "[" + std::to_string(i) + "][" + std::to_string(c) + "]");
  }
  return M;
}

Eigen::VectorXd JsonReader::vector(const json& j, const std::string& key, Eigen::Index n, const std::string& path) const {
  const json& v = at(j, key, path);
  if (!v.is_array() || (n >= 0 && static_cast<Eigen::Index>(v.size()) != n))
    fail(path + key, "expected an array of " + std::to_string(n) + " numbers");
  Eigen::VectorXd x(static_cast<Eigen::Index>(v.size()));
  for (std::size_t i = 0; i < v.size(); ++i)
    x(static_cast<Eigen::Index>(i)) = entry(v[i], key, path, "[" + std::to_string(i) + "]");
  return x;
}

Eigen::VectorXcd JsonReader::complex_vector(const json& j, const std::string& key, const std::string& path) const {
  const json& v = at(j, key, path);
  if (!v.is_array()) fail(path + key, "expected an array of [re, im] pairs");
  Eigen::VectorXcd x(static_cast<Eigen::Index>(v.size()));
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (!v[i].is_array() || v[i].size() != 2 || !v[i][0].is_number() || !v[i][1].is_number())
      fail(path + key, "entry [" + std::to_string(i) + "] is not a [re, im] pair");
    x(static_cast<Eigen::Index>(i)) = {v[i][0].get<double>(), v[i][1].get<double>()};
  }
  return x;
}

int JsonReader::state_index(const std::string& name, const std::string& key) const {
  for (int i = 0; i < ix::n; ++i)
    if (name == kStateNames[static_cast<std::size_t>(i)]) return i;
  fail(key, "unknown state name '" + name + "'");
}

namespace {
// nlohmann's "[json.exception.parse_error.101] parse error at line 1, ...": the part after the tag.
std::string without_prefix(const std::string& what) {
  const std::size_t close = what.find("] ");
  return what.rfind("[json.exception.", 0) == 0 && close != std::string::npos ? what.substr(close + 2) : what;
}
}  // namespace

json parse_json_text(const std::string& text, const std::string& file) {
  try {
    return json::parse(text);
  } catch (const json::parse_error& e) {
    throw InputError(file, "", std::string("JSON syntax error: ") + without_prefix(e.what()));
  } catch (const json::out_of_range& e) {
    // nlohmann reports a number beyond the double range (1e400) as out_of_range 406.
    throw InputError(file, "", std::string("JSON number out of range: ") + without_prefix(e.what()) +
                                   "; allowed: finite numbers within +-1.8e308");
  } catch (const json::exception& e) {
    throw InputError(file, "", std::string("JSON error: ") + without_prefix(e.what()));
  }
}

std::string read_text_file(const std::string& path) { return read_input_file(path); }

}  // namespace moto::io::detail
