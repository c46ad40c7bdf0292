// `moto modes --vehicle FILE [--vehicle FILE2 ...] [--speeds start:stop:step | --speeds-kph
//  start:stop:step] [--json] [--plot FILE.png] [--profile ...] [--contact ...] [--tyre-law ...]`:
// eigenvalues of straight running over a speed grid, tracked and named (docs/modes.md); the plot
// is modes_plot.cpp.
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include "commands.hpp"
#include "moto/estimator/modes.hpp"
#include "moto/bridge/gnuplot.hpp"
#include "moto/estimator/units.hpp"
#include "moto/io/vehicle_loader.hpp"
#include "modes_plot.hpp"
#include "model_options.hpp"
#include "output.hpp"

namespace moto::cli {

namespace {
struct ModesArgs {
  std::vector<std::string> vehicles;
  std::string speeds = "5:69:1";
  std::string speeds_kph;  ///< the grid in km/h; replaces `speeds` when given
  bool json = false;
  std::string plot;
  ModelConfig model;  ///< --profile, --contact, --tyre-law (model_options.hpp)
};

nlohmann::ordered_json complex_list(const std::vector<std::complex<double>>& z) {
  nlohmann::ordered_json a = nlohmann::ordered_json::array();
  for (auto x : z) a.push_back({x.real(), x.imag()});
  return a;
}

void print_table(const ModalAnalysis& r, const VehicleParams& p, const std::string& file, const ModesArgs& a) {
  std::cout << "# moto modes: " << p.name << " (" << file << "), " << model_summary(a.model) << "; " << r.speeds.size()
            << " speeds\n";
  std::cout << "# one row per mode and speed; a two-root mode with complex roots is shown once (Im > 0),\n"
            << "# with real roots as two rows. freq = |Im|/2pi, damping = -Re/|lambda|\n";
  std::cout << std::setw(9) << "speed_m/s" << std::setw(10) << "speed_kph" << "  " << std::left << std::setw(13)
            << "subsystem" << std::setw(24) << "mode" << std::right << std::setw(14) << "re_1/s" << std::setw(14)
            << "im_1/s" << std::setw(10) << "freq_Hz" << std::setw(10) << "damping" << "\n";
  auto row = [&](double V, const TrackedMode& m, std::complex<double> z) {
    std::cout << std::fixed << std::setprecision(2) << std::setw(9) << V << std::setw(10) << units::mps_to_kph(V) << "  " << std::left
              << std::setw(13) << to_string(m.subsystem) << std::setw(24) << m.name << std::right << std::setprecision(5)
              << std::setw(14) << z.real() << std::setw(14) << z.imag() << std::setprecision(4) << std::setw(10)
              << frequency_hz(z) << std::setw(10) << damping_ratio(z) << "\n";
  };
  for (size_t k = 0; k < r.speeds.size(); ++k)
    for (const TrackedMode& m : r.modes) {
      row(r.speeds[k], m, m.eigenvalues[k]);
      if (m.two_root() && m.partner[k].imag() == 0.0) row(r.speeds[k], m, m.partner[k]);
    }
}

nlohmann::ordered_json json_of(const ModalAnalysis& r, const VehicleParams& p, const std::string& file, const ModesArgs& a) {
  nlohmann::ordered_json j;
  j["vehicle"] = p.name;
  j["file"] = file;
  j["config"] = {{"profile", to_string(a.model.profile)}, {"contact", to_string(a.model.contact)},
                 {"tyre_law", to_string(a.model.tyre_law)}, {"formulation", "body"}};
  j["speeds"] = r.speeds;
  j["speed_unit"] = "m/s";
  j["eigenvalue_unit"] = "1/s";
  j["max_subsystem_coupling_per_s"] = r.max_coupling;
  j["modes"] = nlohmann::ordered_json::array();
  for (const TrackedMode& m : r.modes) {
    nlohmann::ordered_json e;
    e["name"] = m.name;
    e["subsystem"] = to_string(m.subsystem);
    e["eigenvalues"] = complex_list(m.eigenvalues);
    if (m.two_root()) e["partner_eigenvalues"] = complex_list(m.partner);
    nlohmann::ordered_json f = nlohmann::ordered_json::array(), z = nlohmann::ordered_json::array();
    for (auto x : m.eigenvalues) { f.push_back(frequency_hz(x)); z.push_back(damping_ratio(x)); }
    e["frequency_hz"] = f;
    e["damping_ratio"] = z;
    e["labels"] = m.labels;
    j["modes"].push_back(e);
  }
  return j;
}

/// The speed grid [m/s]: --speeds (m/s, parse_speed_grid) or --speeds-kph (km/h, converted field
/// by field, then the same grid rules and range check, the message naming both forms).
std::vector<double> speed_grid(const ModesArgs& a) {
  if (a.speeds_kph.empty()) return parse_speed_grid(a.speeds);
  std::ostringstream mps;
  mps << std::setprecision(17);
  std::stringstream ss(a.speeds_kph);
  std::string item;
  for (int i = 0; std::getline(ss, item, ':'); ++i) {
    std::size_t pos = 0;
    double x = 0.0;
    try {
      x = std::stod(item, &pos);
    } catch (const std::exception&) {
      pos = 0;
    }
    if (item.empty() || pos != item.size() || !std::isfinite(x))
      throw std::invalid_argument("--speeds-kph '" + a.speeds_kph + "': '" + item +
                                  "' is not a number (expected start:stop:step in km/h, e.g. 20:240:5, or one speed)");
    mps << (i ? ":" : "") << units::kph_to_mps(x);
  }
  try {
    return parse_speed_grid(mps.str());
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument("--speeds-kph '" + a.speeds_kph + "' (in m/s: " + e.what() + ")");
  }
}

void run_modes(const ModesArgs& a) {
  const std::vector<double> speeds = speed_grid(a);
  const ModelConfig& cfg = a.model;
  std::vector<ModesPlotRun> runs;
  std::vector<VehicleParams> params;
  for (const std::string& file : a.vehicles) {
    params.push_back(io::load_vehicle(file));
    runs.push_back({std::filesystem::path(file).stem().string(), modal_analysis(params.back(), cfg, speeds)});
  }
  if (!a.plot.empty())
    write_modes_plot(a.plot, runs, model_summary(cfg));
  if (a.json && runs.size() == 1) {
    std::cout << json_of(runs[0].analysis, params[0], a.vehicles[0], a).dump(2) << "\n";
  } else if (a.json) {  // several vehicles: an array of the one-vehicle objects, in --vehicle order
    nlohmann::ordered_json all = nlohmann::ordered_json::array();
    for (std::size_t v = 0; v < runs.size(); ++v) all.push_back(json_of(runs[v].analysis, params[v], a.vehicles[v], a));
    std::cout << all.dump(2) << "\n";
  } else {
    for (std::size_t v = 0; v < runs.size(); ++v) print_table(runs[v].analysis, params[v], a.vehicles[v], a);
  }
  if (!a.plot.empty())
    std::cerr << "moto modes: plot -> " << a.plot << " and " << bridge::svg_path(a.plot) << "\n";
}
}  // namespace

void register_modes(CLI::App& app) {
  auto a = std::make_shared<ModesArgs>();
  CLI::App* cmd = app.add_subcommand("modes", "Eigenvalues of straight running over a speed grid, tracked and named (capsize, weave, wobble, ...)");
  cmd->add_option("--vehicle", a->vehicles, "Vehicle file (TOML); repeat it to compare vehicles (one table each, overlaid in --plot)")
      ->required()
      ->check(CLI::ExistingFile)
      ->take_all();
  CLI::Option* mps = cmd->add_option("--speeds", a->speeds,
                                     "Speed grid start:stop:step in m/s (the SI form), stop included, or one speed; inside "
                                     "2.78..69.44 m/s (10..250 km/h)")
                         ->capture_default_str();
  cmd->add_option("--speeds-kph", a->speeds_kph,
                  "Speed grid start:stop:step in km/h, stop included, or one speed; inside 10..250 km/h (e.g. 20:240:5)")
      ->excludes(mps);
  cmd->add_flag("--json", a->json, "Machine-readable output");
  cmd->add_option("--plot", a->plot,
                  "Write FILE.png and FILE.svg: Re(lambda) and frequency against speed [km/h] and the root locus of the "
                  "lateral modes, every --vehicle overlaid (gnuplot)");
  add_model_options(*cmd, a->model);
  cmd->callback([a] { run_modes(*a); });
}

}  // namespace moto::cli
