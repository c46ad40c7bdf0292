// Python bindings: vehicle files, model configuration, h(X, u), straight-running equilibrium and
// the exact linearization A = dh/dX, B = dh/du (docs/model.md sec. 11, 12).
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <stdexcept>
#include <string>

#include "bindings.hpp"
#include "moto/estimator/equilibrium.hpp"
#include "moto/estimator/jourdain.hpp"
#include "moto/io/vehicle_loader.hpp"

namespace py = pybind11;

namespace moto::py {
namespace {

template <class E> E parse_enum(const std::string& what, const std::string& text, const char* a, E ea, const char* b, E eb) {
  if (text == a) return ea;
  if (text == b) return eb;
  throw std::invalid_argument(what + " must be '" + a + "' or '" + b + "', got '" + text + "'");
}

const char* to_text(ContactGeometry c) { return c == ContactGeometry::exact ? "exact" : "paper"; }
const char* to_text(TyreLaw t) { return t == TyreLaw::mfmc ? "mfmc" : "linear"; }

}  // namespace

ModelConfig make_config(const std::string& formulation, const std::string& profile, const std::string& contact,
                        const std::string& tyre_law, bool combined_slip) {
  ModelConfig c;
  c.formulation = parse_enum("formulation", formulation, "body", Formulation::body, "inertial", Formulation::inertial);
  c.profile = parse_enum("profile", profile, "corrected", ForceProfile::corrected, "paper", ForceProfile::paper);
  c.contact = parse_enum("contact", contact, "exact", ContactGeometry::exact, "paper", ContactGeometry::paper);
  c.tyre_law = parse_enum("tyre_law", tyre_law, "mfmc", TyreLaw::mfmc, "linear", TyreLaw::linear);
  c.combined_slip = combined_slip;
  validate(c);
  return c;
}

void bind_model(pybind11::module_& m) {
  ::py::class_<VehicleParams>(m, "Vehicle", "Validated vehicle parameters (docs/vehicle_file.md), SI units")
      .def_readonly("name", &VehicleParams::name)
      .def_property_readonly("total_mass", &VehicleParams::total_mass, "[kg] sum of the four bodies")
      .def_property_readonly("has_rigid_body_inertias", &VehicleParams::has_rigid_body_inertias)
      .def("__repr__", [](const VehicleParams& p) { return "<moto.Vehicle '" + p.name + "'>"; });
  m.def("load_vehicle", &io::load_vehicle, ::py::arg("path"),
        "Load a vehicle file (TOML, docs/vehicle_file.md); raises moto.InputError naming file and key");

  ::py::class_<ModelConfig>(m, "ModelConfig", "Model switches (docs/model.md sec. 2, 6, 8)")
      .def(::py::init(&make_config), ::py::arg("formulation") = "body", ::py::arg("profile") = "corrected",
           ::py::arg("contact") = "exact", ::py::arg("tyre_law") = "mfmc", ::py::arg("combined_slip") = true)
      .def_static("paper", &ModelConfig::paper, "The paper's literal settings: paper profile and contact, no combined slip")
      .def_property_readonly("formulation", [](const ModelConfig& c) { return std::string(to_string(c.formulation)); })
      .def_property_readonly("profile", [](const ModelConfig& c) { return std::string(to_string(c.profile)); })
      .def_property_readonly("contact", [](const ModelConfig& c) { return std::string(to_text(c.contact)); })
      .def_property_readonly("tyre_law", [](const ModelConfig& c) { return std::string(to_text(c.tyre_law)); })
      .def_readonly("combined_slip", &ModelConfig::combined_slip);

  m.def("h", [](const VehicleParams& p, const State& X, const Input& u, const ModelConfig& cfg) { return h(p, cfg, X, u); },
        ::py::arg("vehicle"), ::py::arg("X"), ::py::arg("u"), ::py::arg("config") = ModelConfig{},
        "dX/dt = h(X, u): X (14,) in moto.state_names order and units, u (4,) [N m]");

  ::py::class_<Equilibrium>(m, "Equilibrium", "Straight-running equilibrium X*, u* (docs/model.md sec. 11)")
      .def_readonly("speed", &Equilibrium::speed, "[m/s]")
      .def_readonly("X", &Equilibrium::X, "(14,) X*")
      .def_readonly("u", &Equilibrium::u, "(4,) u* [N m]")
      .def_readonly("residual", &Equilibrium::residual)
      .def_readonly("iterations", &Equilibrium::iterations);
  m.def("equilibrium", [](const VehicleParams& p, double speed, const ModelConfig& cfg) {
          return straight_running_equilibrium(p, cfg, speed);
        }, ::py::arg("vehicle"), ::py::arg("speed"), ::py::arg("config") = ModelConfig{},
        "Newton solve of h = 0 at forward speed [m/s] (10..250 km/h)");

  ::py::class_<Linearization>(m, "Linearization", "A = dh/dX (14, 14), B = dh/du (14, 4), h0 = h(X, u)")
      .def_readonly("A", &Linearization::A)
      .def_readonly("B", &Linearization::B)
      .def_readonly("h0", &Linearization::h0);
  m.def("linearize", [](const VehicleParams& p, const State& X, const Input& u, const ModelConfig& cfg) {
          return linearize(p, cfg, X, u);
        }, ::py::arg("vehicle"), ::py::arg("X"), ::py::arg("u"), ::py::arg("config") = ModelConfig{},
        "Exact linearization of h at (X, u) (docs/model.md sec. 12)");
}

}  // namespace moto::py
