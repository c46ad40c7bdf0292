// Python module `moto` (pybind11): one bind_* function per concept, called from module.cpp.
// Arrays cross the boundary as NumPy float64 arrays (Eigen <-> NumPy by pybind11/eigen.h, copied).
#pragma once

#include <pybind11/pybind11.h>

#include <string>

#include "moto/estimator/model_config.hpp"

namespace moto::py {

void bind_model(pybind11::module_& m);      // vehicle, ModelConfig, h, equilibrium, linearize (bind_model.cpp)
void bind_modes(pybind11::module_& m);      // modal_analysis (bind_modes.cpp)
void bind_simulate(pybind11::module_& m);   // simulate (bind_simulate.cpp)
void bind_observer(pybind11::module_& m);   // sensor sets, weights, design, measure, estimate (bind_observer.cpp)

/// A ModelConfig from keyword strings; throws std::invalid_argument naming the bad value.
ModelConfig make_config(const std::string& formulation, const std::string& profile, const std::string& contact,
                        const std::string& tyre_law, bool combined_slip);

}  // namespace moto::py
