// Python binding of the sampled-data simulation of the full ODE (docs/model.md sec. 10).
#include <pybind11/eigen.h>
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <Eigen/Core>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "moto/estimator/simulate.hpp"

namespace py = pybind11;

namespace moto::py {
namespace {

/// Trajectory as arrays: t (N,) [s], Z (N, 16) [X; x; y], u (N, 4) [N m].
struct PyTrajectory {
  Eigen::VectorXd t;
  Eigen::MatrixXd Z, u;
  std::string status, message;
  long rhs_evaluations = 0;
};

PyTrajectory to_arrays(const Trajectory& tr) {
  const auto n = static_cast<Eigen::Index>(tr.t.size());
  PyTrajectory out;
  out.t = Eigen::Map<const Eigen::VectorXd>(tr.t.data(), n);
  out.Z.resize(n, ifull::n);
  out.u.resize(n, iu::n);
  for (Eigen::Index k = 0; k < n; ++k) {
    out.Z.row(k) = tr.Z[static_cast<size_t>(k)].transpose();
    out.u.row(k) = tr.u[static_cast<size_t>(k)].transpose();
  }
  out.status = to_string(tr.status);
  out.message = tr.message;
  out.rhs_evaluations = tr.rhs_evaluations;
  return out;
}

/// `inputs`: a callable f(t [s], Z (16,)) -> (4,) [N m]; or an array (4,) held constant; or an
/// array (N, 4) whose row k is applied from sample k (the last row held after the end).
InputPolicy make_policy(const ::py::object& inputs, double sample_dt) {
  if (::py::isinstance<::py::function>(inputs)) {
    auto f = inputs.cast<::py::function>();
    return [f](double t, const FullState& Z) {
      const Input u = f(t, Eigen::VectorXd(Z)).cast<Input>();
      if (!u.allFinite()) throw std::invalid_argument("simulate: the input callable returned a non-finite value");
      return u;
    };
  }
  const auto a = ::py::array_t<double, ::py::array::c_style | ::py::array::forcecast>::ensure(inputs);
  if (!a || !((a.ndim() == 1 && a.shape(0) == iu::n) || (a.ndim() == 2 && a.shape(1) == iu::n && a.shape(0) > 0))) {
    throw std::invalid_argument("simulate: inputs must be a callable f(t, Z), an array (4,) or an array (N, 4) [N m]");
  }
  const Eigen::Index rows = a.ndim() == 1 ? 1 : a.shape(0);
  Eigen::Matrix<double, Eigen::Dynamic, iu::n, Eigen::RowMajor> U =
      Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, iu::n, Eigen::RowMajor>>(a.data(), rows, iu::n);
  if (!U.allFinite()) throw std::invalid_argument("simulate: inputs contain a non-finite value");
  return [U, sample_dt](double t, const FullState&) {
    const auto k = static_cast<Eigen::Index>(std::llround(t / sample_dt));  // sample index of t_k = k dt
    return Input(U.row(std::min(k, U.rows() - 1)).transpose());
  };
}

}  // namespace

void bind_simulate(pybind11::module_& m) {
  ::py::class_<PyTrajectory>(m, "Trajectory", "Samples of a run: t (N,), Z (N, 16) = [X, x, y], u (N, 4)")
      .def_readonly("t", &PyTrajectory::t)
      .def_readonly("Z", &PyTrajectory::Z)
      .def_readonly("u", &PyTrajectory::u)
      .def_readonly("status", &PyTrajectory::status, "'completed', 'fall' or 'integrator_failure'")
      .def_readonly("message", &PyTrajectory::message)
      .def_readonly("rhs_evaluations", &PyTrajectory::rhs_evaluations);
  m.def("simulate",
        [](const VehicleParams& p, const State& X0, const ::py::object& inputs, double duration, double sample_dt,
           const ModelConfig& cfg, double rel_tol, double abs_tol) {
          SimOptions opt;
          opt.duration = duration;
          opt.sample_dt = sample_dt;
          opt.rel_tol = rel_tol;
          opt.abs_tol = abs_tol;
          FullState Z0 = FullState::Zero();
          Z0.head<ix::n>() = X0;
          return to_arrays(simulate(p, cfg, Z0, make_policy(inputs, sample_dt), opt));
        },
        ::py::arg("vehicle"), ::py::arg("X0"), ::py::arg("inputs"), ::py::arg("duration"), ::py::arg("sample_dt") = 0.01,
        ::py::arg("config") = ModelConfig{}, ::py::arg("rel_tol") = 1e-8, ::py::arg("abs_tol") = 1e-10,
        "Integrate the full ODE from X0 (14,) at x = y = 0; inputs sampled every sample_dt [s] and held");
}

}  // namespace moto::py
