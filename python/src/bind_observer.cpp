// Python bindings: sensor sets, design weights, output map, observer design and offline
// estimation with the runtime observers (docs/observer.md).
#include <pybind11/complex.h>
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "moto/estimator/observer/design.hpp"
#include "moto/estimator/observer/observer.hpp"
#include "moto/io/sensor_loader.hpp"
#include "moto/io/weights_loader.hpp"

namespace py = pybind11;

namespace moto::py {
namespace {

std::vector<std::string> channel_list(const SensorSet& s) {
  std::vector<std::string> out;
  for (const ChannelSpec& c : s.channels) out.emplace_back(to_string(c.channel));
  return out;
}

/// Runs an observer over the samples: u (N, 4) [N m], y (N, m), sample k at t_k = k dt with u_k
/// applied from t_k on and y_k read with u_k in force; row k of the result (N, 14) is the
/// estimate at t_k (docs/observer.md sec. 5). Discrete: dt is the design's; continuous: dt [s] given.
Eigen::MatrixXd run_observer(const obs::ObserverDesign& d, const Eigen::MatrixXd& u, const Eigen::MatrixXd& y,
                             const std::optional<State>& X0, bool discrete, double dt) {
  if (u.cols() != iu::n || y.cols() != d.outputs() || u.rows() != y.rows()) {
    throw std::invalid_argument("estimate: u must be (N, 4) and y (N, " + std::to_string(d.outputs()) +
                                ") with the same N");
  }
  std::unique_ptr<obs::Observer> o;
  if (discrete) {
    o = obs::make_discrete_observer(d);
    dt = d.discrete->dt;
  } else {
    if (!(dt > 0.0)) throw std::invalid_argument("estimate: the continuous observer needs dt > 0 [s]");
    o = std::make_unique<obs::LinearObserver>(d);
  }
  o->reset(X0 ? *X0 : d.X_star);
  Eigen::MatrixXd X_hat(u.rows(), ix::n);
  for (Eigen::Index k = 0; k < u.rows(); ++k) {
    // Sample k (sample.hpp): t_k = k dt, u_k applied from t_k on, y_k read with u_k in force.
    obs::SensorSample smp{static_cast<double>(k) * dt, u.row(k).transpose(), y.row(k).transpose()};
    X_hat.row(k) = o->update(smp).transpose();
  }
  return X_hat;
}

void bind_sensors(pybind11::module_& m) {
  ::py::class_<SensorSet>(m, "SensorSet", "Channels, noise densities and IMU mount (data/sensors/*.toml)")
      .def_readonly("name", &SensorSet::name)
      .def_property_readonly("channels", &channel_list)
      .def_readonly("rate_hz", &SensorSet::rate_hz, "[Hz]")
      .def("__len__", &SensorSet::size);
  m.def("paper_sensor_set", &paper_sensor_set, ::py::arg("accel_noise") = 0.01, ::py::arg("rate_noise") = 0.001,
        "The paper's set [v_x_dot, v_y_dot, psi_dot, phi_dot] (docs/model.md sec. 12)");
  m.def("load_sensor_set", &io::load_sensor_set, ::py::arg("path"));
  m.def("with_wheel_speeds", &obs::with_wheel_speeds, ::py::arg("sensors"), ::py::arg("noise_density") = 0.01);
  ::py::class_<obs::DesignWeights>(m, "DesignWeights", "Observer weights Q, R (docs/observer.md sec. 3)")
      .def(::py::init<>())
      .def_readonly("name", &obs::DesignWeights::name)
      .def_readonly("q", &obs::DesignWeights::q)
      .def_readonly("r_scale", &obs::DesignWeights::r_scale);
  m.def("load_weights", &io::load_weights, ::py::arg("path"));
  m.def("measure", [](const VehicleParams& p, const SensorSet& s, const State& X, const Input& u, const ModelConfig& cfg) {
          return measure(p, cfg, s, X, u);
        }, ::py::arg("vehicle"), ::py::arg("sensors"), ::py::arg("X"), ::py::arg("u"), ::py::arg("config") = ModelConfig{},
        "y = g(X, h(X, u)), (m,) in the set's channel order and units");
  ::py::class_<OutputLinearization>(m, "OutputLinearization", "y ~ y0 + C dX + D du")
      .def_readonly("y0", &OutputLinearization::y0)
      .def_readonly("C", &OutputLinearization::C)
      .def_readonly("D", &OutputLinearization::D);
  m.def("linearize_outputs", [](const VehicleParams& p, const SensorSet& s, const State& X, const Input& u,
                                const ModelConfig& cfg) { return linearize_outputs(p, cfg, s, X, u); },
        ::py::arg("vehicle"), ::py::arg("sensors"), ::py::arg("X"), ::py::arg("u"), ::py::arg("config") = ModelConfig{});
}

}  // namespace

void bind_observer(pybind11::module_& m) {
  bind_sensors(m);
  ::py::class_<obs::DiscreteDesign>(m, "DiscreteDesign", "Sampled design: exact ZOH + DARE, filter-form gain L")
      .def_readonly("rate_hz", &obs::DiscreteDesign::rate_hz)
      .def_readonly("dt", &obs::DiscreteDesign::dt)
      .def_readonly("Ad", &obs::DiscreteDesign::Ad)
      .def_readonly("Bd", &obs::DiscreteDesign::Bd)
      .def_readonly("L", &obs::DiscreteDesign::L)
      .def_readonly("eigenvalues", &obs::DiscreteDesign::eigenvalues)
      .def_readonly("riccati_residual", &obs::DiscreteDesign::riccati_residual);
  using D = obs::ObserverDesign;
  ::py::class_<D>(m, "ObserverDesign", "LQR observer at one straight-running speed (docs/observer.md sec. 2)")
      .def_readonly("vehicle_name", &D::vehicle_name)
      .def_readonly("speed", &D::speed, "[m/s]")
      .def_readonly("X_star", &D::X_star)
      .def_readonly("u_star", &D::u_star)
      .def_readonly("y_star", &D::y_star)
      .def_readonly("A", &D::A).def_readonly("B", &D::B).def_readonly("C", &D::C).def_readonly("D", &D::D)
      .def_readonly("Q", &D::Q).def_readonly("R", &D::R).def_readonly("G", &D::G).def_readonly("P", &D::P)
      .def_readonly("undetectable_states", &D::undetectable_states)
      .def_readonly("observer_eigenvalues", &D::observer_eigenvalues, "[1/s], slowest first")
      .def_readonly("riccati_residual", &D::riccati_residual)
      .def_readonly("discrete", &D::discrete, "DiscreteDesign or None")
      .def_property_readonly("slowest_pole", &D::slowest_pole, "[1/s] max Re of the observer eigenvalues");
  m.def("design_observer",
        [](const VehicleParams& p, const SensorSet& s, double speed, const obs::DesignWeights& w,
           const ModelConfig& cfg, double rate_hz) {
          obs::DesignOptions opt;
          opt.rate_hz = rate_hz;
          return obs::design_observer(p, cfg, s, speed, w, opt);
        },
        ::py::arg("vehicle"), ::py::arg("sensors"), ::py::arg("speed"), ::py::arg("weights") = obs::DesignWeights{},
        ::py::arg("config") = ModelConfig{}, ::py::arg("rate_hz") = -1.0,
        "Design chain at speed [m/s]; rate_hz < 0: the set's rate, 0: continuous only");
  m.def("paper_initial_estimate", &obs::paper_initial_estimate, ::py::arg("vehicle"), ::py::arg("speed"));
  m.def("estimate", &run_observer, ::py::arg("design"), ::py::arg("u"), ::py::arg("y"), ::py::arg("X0") = ::py::none(),
        ::py::arg("discrete") = true, ::py::arg("dt") = 0.0,
        "Observer over samples u (N, 4) [N m], y (N, m): X_hat (N, 14). Discrete: u_k held over the step "
        "ending at sample k, y_k measured there; continuous (discrete=False): eq. (50a) with u, y held over dt");
}

}  // namespace moto::py
