// Python binding of the modal analysis over a speed grid (docs/modes.md).
#include <pybind11/complex.h>
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <Eigen/Core>
#include <vector>

#include "bindings.hpp"
#include "moto/estimator/modes.hpp"

namespace py = pybind11;

namespace moto::py {
namespace {

Eigen::VectorXcd to_array(const std::vector<std::complex<double>>& v) {
  return Eigen::Map<const Eigen::VectorXcd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

}  // namespace

void bind_modes(pybind11::module_& m) {
  ::py::class_<TrackedMode>(m, "Mode", "One named mode tracked over the speed grid")
      .def_readonly("name", &TrackedMode::name)
      .def_property_readonly("subsystem", [](const TrackedMode& t) { return std::string(to_string(t.subsystem)); })
      .def_property_readonly("eigenvalues", [](const TrackedMode& t) { return to_array(t.eigenvalues); },
                             "(n_speeds,) complex [1/s]; the Im > 0 root of a pair")
      .def_property_readonly("partner", [](const TrackedMode& t) { return to_array(t.partner); },
                             "(n_speeds,) complex [1/s], the other root of a two-root mode; empty otherwise")
      .def_property_readonly("two_root", &TrackedMode::two_root);
  ::py::class_<ModalAnalysis>(m, "ModalAnalysis")
      .def_property_readonly("speeds", [](const ModalAnalysis& a) {
        return Eigen::Map<const Eigen::VectorXd>(a.speeds.data(), static_cast<Eigen::Index>(a.speeds.size())).eval();
      }, "(n_speeds,) [m/s]")
      .def_readonly("modes", &ModalAnalysis::modes)
      .def_readonly("max_coupling", &ModalAnalysis::max_coupling);
  m.def("modal_analysis", [](const VehicleParams& p, const std::vector<double>& speeds, const ModelConfig& cfg) {
          return modal_analysis(p, cfg, speeds);
        }, ::py::arg("vehicle"), ::py::arg("speeds"), ::py::arg("config") = ModelConfig{},
        "Modes at each speed [m/s] (strictly increasing, 10..250 km/h), tracked and named");
}

}  // namespace moto::py
