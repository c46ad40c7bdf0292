// PYBIND11_MODULE entry point of moto._moto (docs/python.md).
#include "bindings.hpp"

#include <pybind11/stl.h>

#include <string>
#include <vector>

#include "moto/estimator/state.hpp"
#include "moto/io/input_error.hpp"

namespace py = pybind11;

PYBIND11_MODULE(_moto, m) {
  m.doc() = "moto: four-body motorcycle model, straight-running equilibrium, exact linearization, "
            "modes, LQR observer design, simulation and estimation (docs/python.md)";
  m.attr("__version__") = MOTO_VERSION;
  m.attr("state_names") = std::vector<std::string>(moto::kStateNames.begin(), moto::kStateNames.end());
  m.attr("state_units") = std::vector<std::string>(moto::kStateUnits.begin(), moto::kStateUnits.end());
  m.attr("input_names") = std::vector<std::string>(moto::kInputNames.begin(), moto::kInputNames.end());
  // moto::InputError (bad file or key) arrives in Python as moto.InputError, a ValueError.
  py::register_exception<moto::InputError>(m, "InputError", PyExc_ValueError);
  moto::py::bind_model(m);
  moto::py::bind_modes(m);
  moto::py::bind_simulate(m);
  moto::py::bind_observer(m);
}
