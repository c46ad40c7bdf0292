// `moto campaign run`: the draws of one shard, on a pool of threads, one small JSON file per draw
// (metrics and drawn parameters, docs/campaigns.md "Result files"), written atomically so that a
// file on disk is complete and an interrupted run resumes by skipping the draws already there.
// A draw's file depends on (campaign file, draw index) only: byte-identical whatever the sharding
// and the thread count.
#pragma once

#include <cstdint>
#include <functional>
#include <iosfwd>
#include <string>

#include <nlohmann/json.hpp>

#include "moto/campaign/sampling.hpp"
#include "moto/campaign/setup.hpp"
#include "moto/runs/run_record.hpp"

namespace moto::campaign {

/// Shard i of n (0 <= i < n) takes the draws k with k mod n == i.
struct Shard {
  std::uint64_t index = 0, count = 1;
};
/// "i/N" -> Shard; throws std::invalid_argument naming the text unless 0 <= i < N.
Shard parse_shard(const std::string& text);

/// The plant run of draw d on `drawn` (a scenario with the draw's vehicle and speed applied) with
/// `sensors` measured: the registry's plant, or the realistic plant on the drawn suspension, tyre
/// carcass and road friction (settling as the registry's, runs::kRealisticSettleTime).
runs::RunRecord run_drawn_plant(const Setup& su, runs::PlantKind kind, const rider::Scenario& drawn, const Draw& d,
                                const SensorSet& sensors);

/// One draw: the plant runs of every scenario x plant on the drawn parameters and every observer
/// setting over each. A run that throws is recorded with its message (no metrics).
nlohmann::json run_draw(const Setup& su, std::uint64_t index);

/// "<dir>/draws/draw_<8 digits>.json".
std::string draw_path(const std::string& dir, std::uint64_t index);
/// The manifest "<dir>/campaign.json": name, hash, draws, parameters, settings, plants, scenarios.
nlohmann::json manifest(const Setup& su);
/// Claims `dir` for the campaign (run_campaign's first step): makes dir/draws and creates the
/// manifest dir/campaign.json exclusively and atomically (io::create_file_exclusive: of concurrent
/// claimers exactly one writes it, the others read the complete file), or checks the one there.
/// Refuses (moto::InputError naming the file and campaign_hash) a manifest of another campaign.
void claim_directory(const Setup& su, const std::string& dir);

struct RunOptions {
  std::string out_dir;
  Shard shard;
  int threads = 1;  ///< >= 1
  std::ostream* progress = nullptr;  ///< progress lines (done, rate, ETA) when non-null
  /// Stop after this many newly computed draws (0: no limit); tests of resume use it to
  /// interrupt a run at a known point.
  std::uint64_t max_new_draws = 0;
  /// Called once the directory is claimed and its result files checked, before the first draw (the
  /// CLI's OutputDirectory::started: a later failure keeps the completed draws). Empty: nothing.
  std::function<void()> on_start;
};

struct RunTotals {
  std::uint64_t shard_draws = 0, already_complete = 0, computed = 0;
  double wall_seconds = 0.0;
};

/// Runs the shard's draws that have no result file yet. Refuses (moto::InputError) an output
/// directory holding another campaign's manifest or results. Throws std::runtime_error if writing fails.
RunTotals run_campaign(const Setup& su, const RunOptions& opt);

}  // namespace moto::campaign
