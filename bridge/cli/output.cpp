#include "output.hpp"

#include <cmath>
#include <cstdlib>

namespace moto::cli {

nlohmann::json to_json(const Eigen::MatrixXd& M) {
  nlohmann::json rows = nlohmann::json::array();
  for (Eigen::Index i = 0; i < M.rows(); ++i) {
    nlohmann::json row = nlohmann::json::array();
    for (Eigen::Index j = 0; j < M.cols(); ++j) row.push_back(M(i, j));
    rows.push_back(row);
  }
  return rows;
}

void write_csv_header(std::ostream& os, const std::vector<std::string>& names, const std::vector<std::string>& units) {
  for (size_t i = 0; i < names.size(); ++i) os << (i ? "," : "") << names[i] << " [" << units[i] << "]";
  os << "\n";
}

CLI::Validator finite_number() {
  return CLI::Validator(
      [](std::string& text) {
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        return std::isfinite(v) ? std::string() : "'" + text + "' is not a finite number";
      },
      "FINITE");
}

}  // namespace moto::cli
