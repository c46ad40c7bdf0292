// Loading a vehicle data file (TOML, format in docs/vehicle_file.md) into moto::VehicleParams.
#pragma once

#include "moto/estimator/vehicle_params.hpp"
#include "moto/io/input_error.hpp"

#include <string>

namespace moto::io {

/// Read and validate a vehicle file; angles given in degrees (`*_deg` keys) come back in radians,
/// source_file is set to `path`. Throws moto::InputError ("file: key: found; allowed: ...") on the
/// first problem: unreadable file, TOML syntax, missing or unknown key, wrong type, NaN/inf, value
/// out of its range, inertia tensor not symmetric or not positive semi-definite, geometry that is
/// physically impossible (moto/io/vehicle_geometry.hpp). Nothing partly loaded is ever returned.
/// The geometry is either [geometry] (Table 0) or [geometry_from] (measured, derived here);
/// geometry that may be intentionally approximate loads with one `warning: file: key: ...` line
/// per finding on stderr (also in VehicleParams::load_warnings). [realistic] file is resolved
/// against the file's directory into VehicleParams::realistic_file (docs/vehicle_file.md).
///
/// The rigid-body triangle inequality is deliberately NOT checked here: Table 1's wheel tensors
/// diag(0, J, 0) violate it and the Jourdain model accepts them (docs/model.md sec. 16). Use
/// VehicleParams::has_rigid_body_inertias() where a multibody plant needs it.
VehicleParams load_vehicle(const std::string& path);

/// As load_vehicle, from TOML text; `source_name` stands for the file name in messages and in
/// source_file.
VehicleParams load_vehicle_from_string(const std::string& text, const std::string& source_name);

}  // namespace moto::io
