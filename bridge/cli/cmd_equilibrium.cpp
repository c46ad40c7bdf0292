// `moto equilibrium --vehicle FILE --speed-kph V [--profile ...] [--contact ...] [--tyre-law ...] [--json]`: straight-running equilibrium X*, u*
// (paper sec. 4, docs/model.md sec. 11) with the Newton residual and iteration count.
#include <iomanip>
#include <iostream>
#include <memory>
#include <vector>

#include "commands.hpp"
#include "moto/estimator/equilibrium.hpp"
#include "moto/estimator/observer/design.hpp"
#include "moto/estimator/units.hpp"
#include "moto/io/vehicle_loader.hpp"
#include "model_options.hpp"
#include "output.hpp"

namespace moto::cli {

namespace {
nlohmann::json flat(const Eigen::VectorXd& v) { return std::vector<double>(v.data(), v.data() + v.size()); }

struct EquilibriumArgs {
  std::string vehicle;
  double speed_kph = 0.0;
  bool json = false;
  ModelConfig model;  // --profile, --contact, --tyre-law (model_options.hpp)
};

void run_equilibrium(const EquilibriumArgs& a) {
  const VehicleParams p = io::load_vehicle(a.vehicle);
  const double V = units::kph_to_mps(a.speed_kph);
  obs::check_design_speed(V);
  const ModelConfig& cfg = a.model;
  const Equilibrium eq = straight_running_equilibrium(p, cfg, V);
  if (a.json) {
    nlohmann::json j;
    j["vehicle"] = p.name;
    j["file"] = a.vehicle;
    j["model"] = model_summary(cfg);
    j["speed"] = eq.speed;
    j["speed_kph"] = units::mps_to_kph(eq.speed);
    j["state_names"] = kStateNames;
    j["state_units"] = kStateUnits;
    j["input_names"] = kInputNames;
    j["X_star"] = flat(eq.X);
    j["u_star"] = flat(eq.u);
    j["residual"] = eq.residual;
    j["iterations"] = eq.iterations;
    std::cout << j.dump(2) << "\n";
    return;
  }
  std::cout << "straight-running equilibrium of " << p.name << " at " << a.speed_kph << " km/h (" << std::setprecision(6)
            << eq.speed << " m/s), " << model_summary(cfg) << "\n";
  std::cout << "X*:\n";
  for (int i = 0; i < ix::n; ++i)
    std::cout << "  " << std::left << std::setw(12) << kStateNames[static_cast<std::size_t>(i)] << std::right
              << std::setw(16) << std::setprecision(9) << eq.X(i) << "  " << kStateUnits[static_cast<std::size_t>(i)]
              << "\n";
  std::cout << "u*:\n";
  for (int i = 0; i < iu::n; ++i)
    std::cout << "  " << std::left << std::setw(12) << kInputNames[static_cast<std::size_t>(i)] << std::right
              << std::setw(16) << eq.u(i) << "  N m\n";
  std::cout << "residual " << std::setprecision(3) << eq.residual << " (scaled max |h|), Newton iterations "
            << eq.iterations << "\n";
}
}  // namespace

void register_equilibrium(CLI::App& app) {
  auto args = std::make_shared<EquilibriumArgs>();
  CLI::App* cmd = app.add_subcommand("equilibrium", "Straight-running equilibrium X*, u* at a speed (10..250 km/h)");
  cmd->add_option("--vehicle", args->vehicle, "Vehicle file (TOML), e.g. data/vehicles/gsxr1000.toml")->required();
  cmd->add_option("--speed-kph", args->speed_kph, "Forward speed [km/h], 10..250")->required();
  add_model_options(*cmd, args->model);
  cmd->add_flag("--json", args->json, "Machine-readable output");
  cmd->callback([args] { run_equilibrium(*args); });
}

}  // namespace moto::cli
