// `moto campaign run FILE --out DIR [--shard i/N] [--threads T]` and `moto campaign report DIR...`:
// Monte-Carlo campaigns (docs/campaigns.md). run computes the shard's draws not yet in DIR (resume),
// progress on stderr; report merges result directories and writes DIR/report.md with its figures.
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "commands.hpp"
#include "output.hpp"
#include "moto/campaign/report.hpp"
#include "moto/campaign/runner.hpp"

namespace moto::cli {

namespace {
struct CampaignArgs {
  std::string file, out, shard = "0/1";
  int threads = 1;
  bool quiet = false, json = false;
  std::vector<std::string> dirs;
  std::optional<std::string> report_out;  // unset: the first result directory; "" is refused
  bool allow_missing = false, no_figures = false;
};
}  // namespace

void register_campaign(CLI::App& app) {
  auto a = std::make_shared<CampaignArgs>();
  CLI::App* cmd = app.add_subcommand("campaign", "Monte-Carlo campaigns: run draws (sharded, resumable), merge and report");
  cmd->require_subcommand(1);
  CLI::App* run = cmd->add_subcommand("run", "Compute the draws of a campaign file into DIR/draws (skips complete ones)");
  run->add_option("file", a->file, "Campaign file (campaigns/*.toml)")->required();
  run->add_option("--out", a->out, "Output directory (created; shared by all shards)")->required();
  run->add_option("--shard", a->shard, "This process's share i/N: the draws k with k mod N == i")->capture_default_str();
  run->add_option("--threads", a->threads, "Draws computed in parallel")->check(CLI::Range(1, 256))->capture_default_str();
  run->add_flag("--quiet", a->quiet, "No progress on stderr");
  run->add_flag("--json", a->json, "Machine-readable summary on stdout (one JSON object)");
  run->callback([a] {
    campaign::RunOptions o;
    o.out_dir = a->out;
    o.shard = campaign::parse_shard(a->shard);
    o.threads = a->threads;
    o.progress = a->quiet ? nullptr : &std::cerr;
    const campaign::Setup su = campaign::make_setup(a->file);
    // Resumable and shared by concurrent shards: a failure once the draws have begun keeps the
    // manifest and the completed draws (a rerun resumes); before that, only the directories this
    // process made go, and only while empty.
    OutputDirectory out("moto campaign", "--out", a->out, std::cerr);
    out.leaf_only_while_empty("draws");  // a concurrent shard may already be drawing into it
    out.create();
    o.on_start = [&out] { out.started(); };
    const campaign::RunTotals t = campaign::run_campaign(su, o);
    out.keep();  // the work succeeded: a failure from here (printing) is not a failed run
    if (a->json)
      return print_json({{"command", "campaign run"}, {"shard", a->shard}, {"computed", t.computed},
                         {"already_complete", t.already_complete}, {"shard_draws", t.shard_draws},
                         {"wall_seconds", t.wall_seconds}, {"out", a->out}});
    std::cout << "moto campaign run: shard " << a->shard << ": " << t.computed << " draws computed, "
              << t.already_complete << " already complete, of " << t.shard_draws << " in " << t.wall_seconds << " s\n";
  });
  CLI::App* rep = cmd->add_subcommand("report", "Merge result directories and write report.md (errors, danger warnings) with CDF, histogram and sensitivity figures");
  rep->add_option("dirs", a->dirs, "Result directories (moto campaign run --out); the first receives the report")->required();
  rep->add_option("--out", a->report_out, "Write the report here instead of the first directory");
  rep->add_flag("--allow-missing", a->allow_missing, "Report a partial campaign (missing draws listed) instead of refusing");
  rep->add_flag("--no-figures", a->no_figures, "Do not draw the figures (PNG and SVG; no gnuplot needed)");
  rep->add_flag("--json", a->json, "Machine-readable summary on stdout (one JSON object)");
  rep->callback([a] {
    campaign::ReportOptions o;
    o.dirs = a->dirs;
    o.out_dir = a->report_out ? *a->report_out : a->dirs.front();
    o.allow_missing = a->allow_missing;
    o.figures = !a->no_figures;
    // A derived product: a failure after the merge removes what this process made (the report
    // directory when --out names a new one; the first result directory is never made here).
    OutputDirectory out("moto campaign", "--out", o.out_dir, std::cerr);
    o.commit_out_dir = [&out] { out.create(); };
    const campaign::ReportSummary s = campaign::write_report(o);
    out.keep();  // the work succeeded: a failure from here (printing) is not a failed run
    if (a->json) return print_json({{"command", "campaign report"}, {"draws", s.draws}, {"report", s.report}});
    std::cout << "moto campaign report: " << s.draws << " draws merged; report: " << s.report << "\n";
  });
}

}  // namespace moto::cli
