// The stiff method of simulate (simulate.hpp, Integrator::rosenbrock): Odeint's rosenbrock4
// (Shampine's L-stable Rosenbrock 4(3), error control in the RMS norm of err_i / (atol + rtol
// max(|z_i|, |z_old_i|))) with the exact Jacobian of full_jacobian.hpp. The input is held over the
// interval, so the system is autonomous there: d Z_dot / dt = 0 exactly.
//
// uBLAS checks its LU factorization against the product of the factors when NDEBUG is not defined
// (debug and sanitizer builds), which throws on the ill-conditioned matrices I - gamma dt J of a
// stiff run; the factorization itself is unaffected, so those checks are off here.
#ifndef BOOST_UBLAS_NDEBUG
#define BOOST_UBLAS_NDEBUG 1
#endif
#include <boost/numeric/odeint.hpp>

#include "moto/estimator/full_jacobian.hpp"
#include "simulate_interval.hpp"

namespace moto::detail {

namespace {
namespace odeint = boost::numeric::odeint;
using Stepper = odeint::rosenbrock4<double>;
using UVector = Stepper::state_type;   // boost::numeric::ublas::vector<double>, 16
using UMatrix = Stepper::matrix_type;  // boost::numeric::ublas::matrix<double>, 16x16

class Rosenbrock final : public IntervalIntegrator {
 public:
  Rosenbrock(const VehicleParams& p, const ModelConfig& cfg, const SimOptions& opt, EvaluationCounter& counter)
      : p_(p), model_(p, cfg), counter_(counter), controller_(opt.abs_tol, opt.rel_tol), x_(ifull::n) {}

  void advance(SimArray& z, double t0, double dt, const Input& u) override {
    const ModelConfig& cfg = model_.cfg;
    auto rhs = [&](const UVector& zz, UVector& dz, double tt) {
      counter_.count(tt);
      const FullState dZ = full_derivative(p_, cfg, Eigen::Map<const FullState>(&zz[0]), u);
      for (int i = 0; i < ifull::n; ++i) dz[i] = dZ(i);
    };
    auto jacobian = [&](const UVector& zz, UMatrix& J, double tt, UVector& dfdt) {
      counter_.count(tt);  // one Jacobian counts as one model evaluation in the budgets
      ++jacobians;
      full_jacobian(model_, jd_, Eigen::Map<const FullState>(&zz[0]), u, J_);
      for (int i = 0; i < ifull::n; ++i) {
        for (int k = 0; k < ifull::n; ++k) J(i, k) = J_(i, k);
        dfdt[i] = 0.0;  // input held over the interval: autonomous
      }
    };
    for (int i = 0; i < ifull::n; ++i) x_[i] = z[i];
    odeint::integrate_adaptive(controller_, std::make_pair(rhs, jacobian), x_, t0, t0 + dt, dt / 4.0);
    for (int i = 0; i < ifull::n; ++i) z[i] = x_[i];
  }

 private:
  const VehicleParams& p_;
  Model model_;
  EvaluationCounter& counter_;
  odeint::rosenbrock4_controller<Stepper> controller_;
  JacobianData jd_;
  FullJacobian J_;
  UVector x_;
};
}  // namespace

std::unique_ptr<IntervalIntegrator> make_rosenbrock(const VehicleParams& p, const ModelConfig& cfg,
                                                    const SimOptions& opt, EvaluationCounter& counter) {
  return std::make_unique<Rosenbrock>(p, cfg, opt, counter);
}

}  // namespace moto::detail
