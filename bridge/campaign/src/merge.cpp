// Merging result directories: moto/campaign/report.hpp.
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>

#include "moto/campaign/report.hpp"
#include "moto/io/input_error.hpp"

namespace moto::campaign {

namespace fs = std::filesystem;

namespace {

nlohmann::json read_json(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "cannot read the file");
  std::ostringstream ss;
  ss << in.rdbuf();
  nlohmann::json j = nlohmann::json::parse(ss.str(), nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) throw InputError(path, "", "not valid JSON");
  return j;
}

}  // namespace

std::string index_ranges(const std::vector<std::uint64_t>& v) {
  std::string s;
  for (std::size_t i = 0; i < v.size();) {
    std::size_t j = i;
    while (j + 1 < v.size() && v[j + 1] == v[j] + 1) ++j;
    s += (s.empty() ? "" : ", ") + std::to_string(v[i]) + (j > i ? "-" + std::to_string(v[j]) : "");
    i = j + 1;
  }
  return s;
}

Merged merge_results(const std::vector<std::string>& dirs) {
  Merged m;
  std::string first_manifest;
  std::map<std::uint64_t, std::pair<nlohmann::json, std::string>> found;  // index -> (result, file)
  const std::regex name("draw_([0-9]{8})\\.json");  // temporaries (*.json.tmp.PID) of a killed run do not match
  for (const std::string& dir : dirs) {
    const std::string mpath = (fs::path(dir) / "campaign.json").string();
    if (!fs::exists(mpath)) throw InputError(mpath, "", "missing; allowed: a directory written by moto campaign run");
    const nlohmann::json man = read_json(mpath);
    for (const char* key : {"campaign_hash", "draws", "parameters", "settings"})
      if (!man.contains(key)) throw InputError(mpath, key, "missing; allowed: a manifest written by moto campaign run");
    if (first_manifest.empty()) {
      m.manifest = man;
      first_manifest = mpath;
    } else if (man.value("campaign_hash", std::string()) != m.manifest["campaign_hash"].get<std::string>()) {
      throw InputError(mpath, "campaign_hash", "differs from " + first_manifest + " (mixed campaign files); allowed: shards of one campaign file");
    }
    const fs::path ddir = fs::path(dir) / "draws";
    if (!fs::is_directory(ddir)) continue;
    std::vector<std::string> files;
    for (const auto& e : fs::directory_iterator(ddir)) files.push_back(e.path().string());
    std::sort(files.begin(), files.end());
    for (const std::string& f : files) {
      std::smatch sm;
      const std::string base = fs::path(f).filename().string();
      if (!std::regex_match(base, sm, name)) continue;
      const std::uint64_t k = std::stoull(sm[1].str());
      nlohmann::json j = read_json(f);
      if (j.value("campaign_hash", std::string()) != m.manifest["campaign_hash"].get<std::string>())
        throw InputError(f, "campaign_hash", "is another campaign's (mixed campaign files); allowed: " + m.manifest["campaign_hash"].dump());
      if (!j.contains("draw") || j["draw"] != k) throw InputError(f, "draw", "does not match the file name");
      if (k >= m.manifest["draws"].get<std::uint64_t>())
        throw InputError(f, "draw", std::to_string(k) + " is beyond the campaign's " + m.manifest["draws"].dump() + " draws");
      const auto it = found.find(k);
      if (it != found.end()) throw InputError(f, "draw", "duplicate: draw " + std::to_string(k) + " is also in " + it->second.second);
      found.emplace(k, std::make_pair(std::move(j), f));
    }
  }
  const std::uint64_t n = m.manifest["draws"].get<std::uint64_t>();
  for (std::uint64_t k = 0; k < n; ++k) {
    const auto it = found.find(k);
    if (it == found.end()) m.missing.push_back(k);
    else m.draws.push_back(std::move(it->second.first));
  }
  return m;
}

}  // namespace moto::campaign
