// `moto vehicle --vehicle FILE [--json] [--derive]`: derived quantities of a vehicle file (docs/model.md
// sec. 1, 7, 8); with --derive its geometry as both vehicle-file tables, [geometry] (Table 0
// offsets) and [geometry_from] (measured; docs/vehicle_file.md). `moto vehicle FILE` still works.
#include <iomanip>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <utility>
#include <vector>

#include "commands.hpp"
#include "moto/estimator/jourdain.hpp"
#include "moto/estimator/kinematics.hpp"
#include "moto/estimator/tyre.hpp"
#include "moto/estimator/units.hpp"
#include "moto/io/number_format.hpp"
#include "moto/io/vehicle_geometry.hpp"
#include "moto/io/vehicle_loader.hpp"
#include "output.hpp"

namespace moto::cli {

namespace {
struct VehicleArgs {
  std::string file, positional;
  bool json = false, derive = false;
};

/// --derive: the two geometry tables of `p`, as TOML to paste into a vehicle file (or as JSON).
void print_geometry_tables(const VehicleParams& p, bool json) {
  const io::MeasuredGeometry m = io::measured_geometry(p);
  const std::vector<std::pair<std::string, double>> table0{
      {"l_f", p.l_f}, {"l_r", p.l_r}, {"h", p.h}, {"a", p.a}, {"c", p.c}, {"s", p.s}, {"e", p.e}, {"f", p.f},
      {"eps_deg", p.eps * units::kRadToDeg}};
  const std::vector<std::pair<std::string, double>> measured{
      {"wheelbase", m.wheelbase}, {"trail", m.trail}, {"rake_deg", m.eps * units::kRadToDeg},
      {"rear_body_com_x", m.rear_com_x}, {"rear_body_com_height", m.rear_com_height},
      {"front_assembly_com_x", m.front_com_x}, {"front_assembly_com_height", m.front_com_height}};
  if (json) {
    nlohmann::ordered_json j;
    for (const auto& [k, v] : table0) j["geometry"][k] = v;
    for (const auto& [k, v] : measured) j["geometry_from"][k] = v;
    std::cout << j.dump(2) << "\n";
    return;
  }
  std::cout << "# " << p.name << " (" << p.source_file << "): its geometry as either table (use one; "
            << "docs/vehicle_file.md). Lengths in m.\n[geometry]\n";
  // [geometry] round trip exact (%.17g): pasted, it is the same vehicle to the content hash
  // (moto/io/vehicle_hash.hpp), so gains designed on this file still match it.
  for (const auto& [k, v] : table0) std::cout << k << " = " << io::format_number(v) << "\n";
  std::cout << "\n[geometry_from]   # measured at upright, steering straight; from the rear contact point\n";
  // 12 significant digits: below 1e-11 m on a metre, far below any measurement, and short to read.
  for (const auto& [k, v] : measured) std::cout << k << " = " << io::format_short(v, 12) << "\n";
}

void run_vehicle(VehicleArgs a) {
  if (!a.positional.empty() && !a.file.empty() && a.positional != a.file)
    throw std::invalid_argument("--vehicle " + a.file + " and FILE " + a.positional + ": allowed: one vehicle file");
  if (a.file.empty()) a.file = a.positional;
  if (a.file.empty()) throw std::invalid_argument("--vehicle: a vehicle file is required");
  const VehicleParams p = io::load_vehicle(a.file);
  if (a.derive) return print_geometry_tables(p, a.json);
  const StaticLoads L = static_loads(p);
  const UprightGeometry g = upright_geometry(p);
  const ModelConfig cfg;  // body formulation: M depends on (phi, delta) only
  const Vec7<double> zero = Vec7<double>::Zero();
  const Eigen::Matrix<double, 4, 1> F = Eigen::Matrix<double, 4, 1>::Zero();
  const Mat7<double> M = evaluate_model<double>(p, cfg, zero, zero, F, Input::Zero().eval()).M;
  const SlipStiffness kf = mfmc_slip_stiffness(p.front_wheel.mfmc, L.F_fz);
  const SlipStiffness kr = mfmc_slip_stiffness(p.rear_wheel.mfmc, L.F_rz);

  if (a.json) {
    nlohmann::json j;
    j["name"] = p.name;
    j["file"] = a.file;
    j["mass_kg"] = L.m;
    j["l_m_m"] = L.l_m;
    j["h_m_m"] = L.h_m;
    j["front_load_N"] = L.F_fz;
    j["rear_load_N"] = L.F_rz;
    j["wheelbase_m"] = g.wheelbase;
    j["trail_m"] = g.trail;
    j["rake_deg"] = p.eps * 180.0 / units::kPi;
    j["rigid_body_inertias"] = p.has_rigid_body_inertias();
    j["mass_matrix_upright"] = to_json(M);
    j["mass_matrix_speeds"] = {"v_x", "v_y", "psi_dot", "phi_dot", "delta_dot", "theta_f_dot", "theta_r_dot"};
    j["front_tyre_static"] = {{"Kx_per_Fz", kf.Kx / L.F_fz}, {"Ky_per_Fz_per_rad", kf.Ky / L.F_fz}, {"Kg_per_Fz_per_rad", kf.Kg / L.F_fz}};
    j["rear_tyre_static"] = {{"Kx_per_Fz", kr.Kx / L.F_rz}, {"Ky_per_Fz_per_rad", kr.Ky / L.F_rz}, {"Kg_per_Fz_per_rad", kr.Kg / L.F_rz}};
    std::cout << j.dump(2) << "\n";
    return;
  }
  std::cout << std::fixed;
  std::cout << "vehicle            " << p.name << "  (" << a.file << ")\n";
  std::cout << std::setprecision(2) << "total mass         " << L.m << " kg\n";
  std::cout << std::setprecision(4) << "CoM ahead of V     l_m = " << L.l_m << " m, height " << L.h_m << " m\n";
  std::cout << std::setprecision(1) << "static loads (10)  front " << L.F_fz << " N, rear " << L.F_rz << " N\n";
  std::cout << std::setprecision(4) << "wheelbase          " << g.wheelbase << " m (contact to contact)\n";
  std::cout << "trail              " << g.trail << " m, rake " << std::setprecision(2) << p.eps * 180.0 / units::kPi << " deg\n";
  std::cout << std::setprecision(4) << "front tyre static  Kx/Fz " << kf.Kx / L.F_fz << ", Ky/Fz " << kf.Ky / L.F_fz
            << " /rad, Kg/Fz " << kf.Kg / L.F_fz << " /rad\n";
  std::cout << "rear tyre static   Kx/Fz " << kr.Kx / L.F_rz << ", Ky/Fz " << kr.Ky / L.F_rz << " /rad, Kg/Fz "
            << kr.Kg / L.F_rz << " /rad\n";
  std::cout << "rigid-body inertias " << (p.has_rigid_body_inertias() ? "yes (Simbody plant accepts it)" : "no (Jourdain model only)") << "\n";
  std::cout << "mass matrix at upright, body speeds [v_x v_y psi_dot phi_dot delta_dot theta_f_dot theta_r_dot]:\n";
  std::cout << std::setprecision(4);
  for (int i = 0; i < 7; ++i) {
    for (int j = 0; j < 7; ++j) std::cout << std::setw(11) << M(i, j);
    std::cout << "\n";
  }
}
}  // namespace

void register_vehicle(CLI::App& app) {
  auto args = std::make_shared<VehicleArgs>();
  CLI::App* cmd = app.add_subcommand("vehicle", "Print derived quantities of a vehicle file (loads, geometry, mass matrix)");
  cmd->add_option("--vehicle", args->file, "Vehicle file (TOML), e.g. data/vehicles/gsxr1000.toml (required)");
  cmd->add_option("file", args->positional, "Older positional form of --vehicle")->group("");  // hidden
  cmd->add_flag("--derive", args->derive, "Print the geometry as [geometry] and [geometry_from] tables (docs/vehicle_file.md)");
  cmd->add_flag("--json", args->json, "Machine-readable output");
  cmd->callback([args] { run_vehicle(*args); });
}

}  // namespace moto::cli
