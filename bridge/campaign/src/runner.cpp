// Shards, threads, resume and progress: moto/campaign/runner.hpp.
#include "moto/campaign/runner.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "moto/io/atomic_file.hpp"
#include "moto/io/input_error.hpp"

namespace moto::campaign {

namespace fs = std::filesystem;

Shard parse_shard(const std::string& text) {
  Shard s;
  const auto slash = text.find('/');
  try {
    std::size_t used_i = 0, used_n = 0;
    if (slash == std::string::npos) throw std::invalid_argument("no '/'");
    const std::string a = text.substr(0, slash), b = text.substr(slash + 1);
    s.index = std::stoull(a, &used_i);
    s.count = std::stoull(b, &used_n);
    if (used_i != a.size() || used_n != b.size() || a[0] == '-' || b[0] == '-') throw std::invalid_argument("junk");
  } catch (const std::exception&) {
    throw std::invalid_argument("--shard " + text + ": allowed: i/N with integers 0 <= i < N");
  }
  if (!(s.count >= 1 && s.index < s.count))
    throw std::invalid_argument("--shard " + text + ": allowed: i/N with integers 0 <= i < N");
  return s;
}

std::string draw_path(const std::string& dir, std::uint64_t index) {
  char name[32];
  std::snprintf(name, sizeof name, "draw_%08llu.json", static_cast<unsigned long long>(index));
  return (fs::path(dir) / "draws" / name).string();
}

nlohmann::json manifest(const Setup& su) {
  const io::Campaign& c = su.campaign;
  nlohmann::json j;
  j["campaign"] = c.name;
  j["campaign_hash"] = c.hash;
  j["file"] = fs::path(c.file).filename().string();
  j["draws"] = c.draws;
  j["seed"] = c.seed;
  j["scenarios"] = nlohmann::json::array();
  for (const auto& s : su.scenarios) j["scenarios"].push_back(s.name);
  j["plants"] = c.plants;
  j["settings"] = c.settings;
  nlohmann::json par = nlohmann::json::array();
  for (const auto& p : c.parameters) {
    const io::ParameterInfo& info = io::campaign_parameters()[p.index];
    par.push_back({{"name", p.name}, {"apply", to_string(p.mode)}, {"distribution", to_string(p.dist.kind)},
                   {"unit", p.mode == io::ApplyMode::factor ? "-" : info.unit}});
  }
  j["parameters"] = par;
  return j;
}

namespace {

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// True when the draw's file exists (complete: written atomically) and is of this campaign;
/// a file of another campaign is refused.
bool draw_done(const Setup& su, const std::string& path) {
  if (!fs::exists(path)) return false;
  const nlohmann::json j = nlohmann::json::parse(read_text(path), nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded() || !j.contains("campaign_hash"))
    throw InputError(path, "", "not a campaign result file; allowed: remove it to recompute the draw");
  if (j["campaign_hash"] != su.campaign.hash)
    throw InputError(path, "campaign_hash", j["campaign_hash"].dump() + " is another campaign's (this one: \"" +
                                                su.campaign.hash + "\"); allowed: one campaign per output directory");
  return true;
}

}  // namespace

void claim_directory(const Setup& su, const std::string& dir) {
  fs::create_directories(fs::path(dir) / "draws");
  const std::string path = (fs::path(dir) / "campaign.json").string();
  const std::string text = manifest(su).dump(2) + "\n";
  // Exclusive and atomic: of concurrent claimers exactly one creates the manifest; every other one
  // (a later shard, or a claimer that lost the race) reads the complete winner's file and checks it.
  if (io::create_file_exclusive(path, [&](std::ostream& os) { os << text; })) return;
  // The same bytes under another file name are the same campaign.
  const nlohmann::json old = nlohmann::json::parse(read_text(path), nullptr, /*allow_exceptions=*/false);
  if (old.is_discarded() || old.value("campaign_hash", std::string()) != su.campaign.hash)
    throw InputError(path, "campaign_hash", "the directory holds another campaign (or another version of the file " +
                                                su.campaign.file + "); allowed: one campaign per output directory");
}

namespace {

struct Progress {
  std::ostream* os = nullptr;
  std::mutex m;
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now(), last = start;
  std::uint64_t todo = 0, done = 0, skipped = 0;
  std::string shard;

  void tick(bool final) {
    std::lock_guard<std::mutex> lock(m);
    if (!final) ++done;
    const auto now = std::chrono::steady_clock::now();
    if (!os || (final && todo > 0)) return;  // the last draw's tick printed the final line
    if (!final && now - last < std::chrono::seconds(2) && done != todo) return;
    last = now;
    const double t = std::chrono::duration<double>(now - start).count();
    const double rate = t > 0 ? done / t : 0.0;  // [draws/s]
    std::ostringstream line;
    line.precision(3);
    line << "moto campaign: shard " << shard << ": " << done << "/" << todo << " draws computed (" << skipped
         << " already complete), " << rate << " draws/s, ETA " << (rate > 0 ? (todo - done) / rate : 0.0) << " s";
    *os << line.str() << std::endl;
  }
};

}  // namespace

RunTotals run_campaign(const Setup& su, const RunOptions& opt) {
  const auto t0 = std::chrono::steady_clock::now();
  claim_directory(su, opt.out_dir);
  RunTotals tot;
  std::vector<std::uint64_t> todo;
  for (std::uint64_t k = opt.shard.index; k < static_cast<std::uint64_t>(su.campaign.draws); k += opt.shard.count) {
    ++tot.shard_draws;
    if (draw_done(su, draw_path(opt.out_dir, k))) ++tot.already_complete;
    else todo.push_back(k);
  }
  if (opt.max_new_draws > 0 && todo.size() > opt.max_new_draws) todo.resize(opt.max_new_draws);
  if (opt.on_start) opt.on_start();  // the directory is claimed and checked: draws begin
  Progress pr;
  pr.os = opt.progress;
  pr.todo = todo.size();
  pr.skipped = tot.already_complete;
  pr.shard = std::to_string(opt.shard.index) + "/" + std::to_string(opt.shard.count);
  std::atomic<std::size_t> next{0};
  std::mutex err_m;
  std::string error;
  auto worker = [&]() {
    for (std::size_t i = next++; i < todo.size(); i = next++) {
      try {
        const nlohmann::json j = run_draw(su, todo[i]);
        io::write_file_atomic(draw_path(opt.out_dir, todo[i]), [&](std::ostream& os) { os << j.dump() << '\n'; });
        pr.tick(false);
      } catch (const std::exception& e) {
        std::lock_guard<std::mutex> lock(err_m);
        if (error.empty()) error = "draw " + std::to_string(todo[i]) + ": " + e.what();
        next = todo.size();  // stop the pool: a write failure will repeat
      }
    }
  };
  std::vector<std::thread> pool;
  const int n = std::max(1, std::min<int>(opt.threads, static_cast<int>(std::max<std::size_t>(todo.size(), 1))));
  for (int i = 0; i < n; ++i) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  if (!error.empty()) throw std::runtime_error(error);  // the command's name: the CLI's prefix
  pr.tick(true);
  tot.computed = todo.size();
  tot.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return tot;
}

}  // namespace moto::campaign
