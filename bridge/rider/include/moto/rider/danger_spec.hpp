// Danger-library settings of a scenario (table `[danger]`, docs/danger.md): plain data read by the
// io layer (moto/io/scenario_spec.hpp, moto/io/scenario_loader.hpp), named here for the rider's users.
#pragma once

#include "moto/io/scenario_spec.hpp"

namespace moto::rider {

using io::DangerSpec;

}  // namespace moto::rider
