#include "moto/runs/realistic_params_path.hpp"

#include <filesystem>
#include <string>

#include "moto/io/input_error.hpp"
#include "moto/io/path_resolve.hpp"

namespace moto::runs {

std::string realistic_params_path(const rider::Scenario& s, const std::string& override_file) {
  namespace fs = std::filesystem;
  std::string file = override_file;
  if (file.empty()) {
    // The vehicle's own companion ([realistic] file, resolved by the loader against the vehicle
    // file's directory); never another vehicle's data.
    const std::string vehicle_file = s.vehicle_file.empty() ? s.vehicle.source_file : s.vehicle_file;
    if (s.vehicle.realistic_file.empty())
      throw InputError(vehicle_file, "realistic.file",
                       "missing; the realistic plant needs this vehicle's suspension and tyre-carcass data: add "
                       "[realistic] file = \"<name>_realistic.toml\" (docs/vehicle_file.md, docs/realistic_plant.md)");
    if (!fs::exists(s.vehicle.realistic_file))
      throw InputError(vehicle_file, "realistic.file", s.vehicle.realistic_file + ": no such file");
    return s.vehicle.realistic_file;
  }
  if (fs::path(file).is_relative() && !fs::exists(file) && !s.vehicle_file.empty()) {
    // An explicit override not found from the working directory: from the vehicle file's directory upwards.
    const io::PathLookup l = io::find_upwards(file, fs::absolute(s.vehicle_file).parent_path().string());
    if (l.found) file = *l.found;
  }
  return file;
}

}  // namespace moto::runs
