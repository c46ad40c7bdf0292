// Typed reads from a parsed JSON document with one-line InputError refusals ("file: key: message"),
// for the gain and schedule files (gain_io.cpp). Private to moto::estimator_io.
#pragma once

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <string>

#include "moto/io/input_error.hpp"

namespace moto::io::detail {

/// Reads keys of JSON objects of `file`; `path` is the dotted prefix of the object ("designs[0].").
struct JsonReader {
  const std::string& file;

  [[noreturn]] void fail(const std::string& key, const std::string& msg) const { throw InputError(file, key, msg); }

  const nlohmann::json& at(const nlohmann::json& j, const std::string& key, const std::string& path) const;
  double number(const nlohmann::json& j, const std::string& key, const std::string& path = "") const;
  /// A number in (0, hi] (rates, speeds).
  double positive(const nlohmann::json& j, const std::string& key, double hi, const std::string& path = "") const;
  /// A JSON integer in [lo, hi] (a float such as 2.0 or 1e300 is refused).
  int integer(const nlohmann::json& j, const std::string& key, int lo, int hi, const std::string& path = "") const;
  std::string string(const nlohmann::json& j, const std::string& key, const std::string& path = "") const;
  bool boolean(const nlohmann::json& j, const std::string& key, const std::string& path = "") const;
  /// [rows x cols] from an array of `rows` arrays of `cols` numbers.
  Eigen::MatrixXd matrix(const nlohmann::json& j, const std::string& key, Eigen::Index rows, Eigen::Index cols,
                         const std::string& path = "") const;
  /// [n] from an array of n numbers (any length when n < 0).
  Eigen::VectorXd vector(const nlohmann::json& j, const std::string& key, Eigen::Index n,
                         const std::string& path = "") const;
  /// [any] from an array of [re, im] pairs.
  Eigen::VectorXcd complex_vector(const nlohmann::json& j, const std::string& key, const std::string& path = "") const;
  /// Index into kStateNames of `name`; refuses an unknown name at `key`.
  int state_index(const std::string& name, const std::string& key) const;

 private:
  /// x as a number, or a refusal "entry <where> is not a number" at path + key.
  double entry(const nlohmann::json& x, const std::string& key, const std::string& path, const std::string& where) const;
};

/// The JSON document in `text`; a syntax error is an InputError naming `file`.
nlohmann::json parse_json_text(const std::string& text, const std::string& file);
/// The whole content of the file at `path`; InputError when it cannot be opened.
std::string read_text_file(const std::string& path);

}  // namespace moto::io::detail
