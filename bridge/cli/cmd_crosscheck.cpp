// `moto crosscheck --vehicle FILE [--scenario FILE] [--json] [--profile corrected] [--contact exact]
//  [--tyre-law mfmc]`: the Jourdain model against the Simbody plant: instantaneous (random states)
// and trajectory (same rider, both engines). The model options are the shared ones; the Simbody
// plant models only their defaults, and other values are refused.
#include <iomanip>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "model_options.hpp"
#include "output.hpp"
#include "moto/io/vehicle_loader.hpp"
#include "moto/reference_sim/crosscheck.hpp"
#include "moto/rider/scenario.hpp"
#include "moto/runs/jourdain_plant.hpp"
#include "moto/runs/matched_plant.hpp"
#include "moto/runs/trajectory_check.hpp"

namespace moto::cli {

namespace {
struct CrosscheckArgs {
  std::string vehicle;
  std::string scenario = "scenarios/lane_change_100kph.toml";
  int states = 200;
  bool json = false;
  ModelConfig model;  // --profile, --contact, --tyre-law (model_options.hpp)
};

// Bounds: instantaneous 1e-9 (round-off through M^-1, cond(M) < 1e3, see
// reference_sim/src/crosscheck.cpp); trajectory 1e-6 of each state's scale with both integrators
// at tight tolerance (1e-12 Jourdain, 1e-10 Simbody: local errors << 1e-6 after 8 s of a
// closed-loop, stable manoeuvre).
constexpr double kTrajectoryBound = 1e-6;

void run_crosscheck(const CrosscheckArgs& a) {
  require_plant_model(a.model, "crosscheck");
  const VehicleParams p = io::load_vehicle(a.vehicle);
  const sim::CrosscheckResult inst = sim::crosscheck_instant(p, a.states);  // the plant's model: a.model, checked above

  rider::Scenario s = rider::load_scenario(a.scenario);
  s.vehicle = p;
  s.vehicle_file = a.vehicle;
  s.rel_tol = 1e-12;
  s.abs_tol = 1e-12;
  const runs::RunRecord jr = runs::JourdainPlant().run(s, {});
  runs::MatchedSettings ms;
  ms.accuracy = 1e-10;
  const runs::RunRecord sr = runs::MatchedPlant(ms).run(s, {});
  const size_t n = std::min(jr.samples.size(), sr.samples.size());
  std::vector<double> t = runs::sample_times(sr);
  std::vector<FullState> zj = runs::full_states(jr), zs = runs::full_states(sr);
  t.resize(n);
  zj.resize(n);
  zs.resize(n);
  const runs::TrajectoryCheck tc = runs::compare_trajectories(t, zj, zs, runs::trajectory_scales(p, s.speed));
  const bool same_length = jr.samples.size() == sr.samples.size();
  const bool traj_ok = same_length && tc.max_rel_error <= kTrajectoryBound && jr.status.status == SimStatus::completed &&
                       sr.status.status == SimStatus::completed;
  const double inst_err = std::max({inst.mass_matrix.error, inst.v_dot.error, inst.tyre_rates.error});
  const bool passed = inst.passed() && traj_ok;

  if (a.json) {
    nlohmann::json j;
    j["vehicle"] = a.vehicle;
    j["scenario"] = a.scenario;
    j["states_checked"] = inst.n_states;
    j["instant_max_rel_error"] = inst_err;
    j["instant_mass_matrix_error"] = inst.mass_matrix.error;
    j["instant_v_dot_error"] = inst.v_dot.error;
    j["instant_tyre_rate_error"] = inst.tyre_rates.error;
    j["instant_bound"] = inst.bound;
    j["trajectory_max_rel_error"] = tc.max_rel_error;
    j["trajectory_bound"] = kTrajectoryBound;
    j["trajectory_samples"] = tc.samples;
    j["jourdain_status"] = to_string(jr.status.status);
    j["simbody_status"] = to_string(sr.status.status);
    j["passed"] = passed;
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << std::scientific << std::setprecision(2);
    std::cout << "quantity                          worst error   bound\n";
    std::cout << "mass matrix (" << inst.n_states << " states)          " << inst.mass_matrix.error << "      " << inst.bound << "\n";
    std::cout << "v_dot                             " << inst.v_dot.error << "      " << inst.bound << "\n";
    std::cout << "tyre-force rates                  " << inst.tyre_rates.error << "      " << inst.bound << "\n";
    std::cout << "trajectory (" << s.name << ", " << tc.samples << " samples) " << tc.max_rel_error << "      "
              << kTrajectoryBound << "\n";
    std::cout << (passed ? "PASSED" : "FAILED") << "\n";
  }
  if (!passed) throw std::runtime_error("crosscheck: a bound was exceeded (see the table)");
}
}  // namespace

void register_crosscheck(CLI::App& app) {
  auto a = std::make_shared<CrosscheckArgs>();
  CLI::App* cmd = app.add_subcommand("crosscheck", "Cross-check the Jourdain model against the Simbody plant");
  cmd->add_option("--vehicle", a->vehicle, "Vehicle file (TOML)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--scenario", a->scenario, "Closed-loop scenario for the trajectory check")->check(CLI::ExistingFile);
  cmd->add_option("--states", a->states, "Number of random states of the instantaneous check")->check(CLI::Range(1, 100000));
  add_model_options(*cmd, a->model);
  cmd->add_flag("--json", a->json, "Machine-readable output");
  cmd->callback([a] { run_crosscheck(*a); });
}

}  // namespace moto::cli
