#include "output.hpp"

#include <cmath>
#include <cstdlib>
#include <iostream>

#include "moto/suite/paper_suite.hpp"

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

void print_json(const nlohmann::ordered_json& j) { std::cout << j.dump(2) << "\n"; }

nlohmann::ordered_json suite_json(const std::string& command, const suite::SuiteOptions& o, const suite::SuiteResult& r) {
  nlohmann::ordered_json j;
  j["command"] = command;
  std::vector<std::string> scenarios, settings;
  std::size_t runs = 0, evaluated = 0, met = 0;
  for (const suite::ScenarioOutcome& s : r.scenarios) {
    scenarios.push_back(s.scenario.name);
    for (const suite::RunSummary& run : s.runs) {
      ++runs;
      evaluated += run.claim.evaluated ? 1 : 0;
      met += run.claim.evaluated && run.claim.met ? 1 : 0;
    }
  }
  for (suite::Setting s : o.settings) settings.push_back(suite::to_string(s));
  j["scenarios"] = scenarios;
  j["plants"] = r.plants;
  j["settings"] = settings;
  j["runs"] = runs;
  j["wall_seconds"] = r.wall_seconds;
  j["jobs"] = r.jobs;
  // ClaimResult of every run: evaluated (the scenario has a claim and its reference run), met or not.
  j["claims"] = {{"evaluated", evaluated}, {"met", met}, {"not_met", evaluated - met}};
  nlohmann::ordered_json inputs = nlohmann::ordered_json::object();  // SuiteResult::inputs
  for (const suite::InputFile& f : r.inputs) inputs[f.key] = {{"file", f.file}, {"fnv1a64", f.fnv1a64}};
  j["inputs"] = inputs;
  j["report"] = o.out_dir + "/report.md";
  return j;
}

}  // namespace moto::cli
