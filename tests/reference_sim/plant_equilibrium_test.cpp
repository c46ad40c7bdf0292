// Straight running (docs/model.md sec. 11) on the Simbody plant: with the right slips and u = [0, F_rx R_r, 0, 0]
// all accelerations and tyre-force rates vanish to round-off.
#define BOOST_TEST_MODULE plant_equilibrium_test
#include <boost/test/unit_test.hpp>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>

#include "check_close.hpp"
#include "moto/estimator/equilibrium.hpp"
#include "moto/estimator/tyre.hpp"
#include "moto/simbody/plant.hpp"
#include "vehicles.hpp"

using moto::test::Tol;
namespace ix = moto::ix;
namespace iu = moto::iu;

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

struct Trim {
  moto::State X;
  moto::Input u;
  double drag, kappa_r, newton_residual;  // [N], [-], [N]
};

/// Independent trim (not the Jourdain solver): drag from docs/model.md sec. 6, kappa_r from Fx_ss(kappa_r) = drag
/// by Newton on the shared tyre law with a central-difference slope (only the root matters).
Trim trim(const moto::VehicleParams& p, const moto::ModelConfig& cfg, double F_rz, double V) {
  Trim t;
  t.drag = 0.5 * p.rho_air * p.C_d * p.A_v * V * V;
  auto Fx = [&](double k) {
    return moto::steady_state_force<double>(p.rear_wheel, cfg.tyre_law, cfg.combined_slip, F_rz, k, 0.0, 0.0).Fx;
  };
  double k = 0.0;
  for (int i = 0; i < 50; ++i) {
    const double h = 1e-7, slope = (Fx(k + h) - Fx(k - h)) / (2 * h);
    const double step = (Fx(k) - t.drag) / slope;
    k -= step;
    if (std::abs(step) < 1e-17) break;
  }
  t.kappa_r = k;
  t.newton_residual = std::abs(Fx(k) - t.drag);
  t.X = moto::State::Zero();
  t.X[ix::v_x] = V;
  t.X[ix::thf_dot] = V / p.front_wheel.radius;
  t.X[ix::thr_dot] = V * (1.0 + k) / p.rear_wheel.radius;
  t.X[ix::F_rx] = t.drag;
  t.u = moto::Input::Zero();
  t.u[iu::tau_D] = t.drag * p.rear_wheel.radius;
  return t;
}

}  // namespace

BOOST_AUTO_TEST_CASE(straight_running_80_kmh_is_an_equilibrium) {
  const moto::VehicleParams& p = moto::test::gsxr1000();
  const moto::ModelConfig cfg;
  const moto::sim::Plant plant(p, cfg);
  const double V = 80.0 / 3.6;
  const Trim t = trim(p, cfg, plant.static_loads().F_rz, V);

  // docs/model.md sec. 11 reference numbers (quoted to 4-5 digits).
  MOTO_CHECK_CLOSE(t.drag, 92.91, (Tol{0, 0.005}), "drag [N]");
  MOTO_CHECK_CLOSE(t.kappa_r, 2.457e-3, (Tol{0, 5e-7}), "kappa_r");
  MOTO_CHECK_CLOSE(t.X[ix::thr_dot], 75.006, (Tol{0, 5e-4}), "theta_r_dot [rad/s]");
  MOTO_CHECK_CLOSE(t.X[ix::thf_dot], 78.802, (Tol{0, 5e-4}), "theta_f_dot [rad/s]");
  MOTO_CHECK_CLOSE(t.u[iu::tau_D], 27.59, (Tol{0, 0.005}), "tau_D [N m]");

  // For every flip in turn: in the plant, for the v's, in the same round figures:
  // Generalized forces are sums of O(100) products of size up to Q_s = m g (l_f + l_r + h) (the
  // largest moment of the loads and weights), so each is exact to ~100 eps Q_s; the accelerations
  // then carry at most ||M^-1||_2 sqrt(7) 100 eps Q_s (mixed units, conservative).
  const SimTK::State s = plant.make_state(t.X, t.u);
  const moto::State Xd = plant.x_dot(s);
  const moto::Mat7<double> M = plant.mass_matrix(s);
  const double lambda_min = Eigen::SelfAdjointEigenSolver<moto::Mat7<double>>(M).eigenvalues()(0);
  const double Q_s = plant.static_loads().m * p.g * (p.l_f + p.l_r + p.h);
  const double acc_bound = std::sqrt(7.0) * 100 * kEps * Q_s / lambda_min;
  // Tyre rates: kappa is exact to ~4 eps (two products and a quotient), Fx_ss then to Kx 4 eps,
  // plus the trim's own Newton residual; times V_ref / sigma_x.
  const double Kx = moto::mfmc_slip_stiffness(p.rear_wheel.mfmc, plant.static_loads().F_rz).Kx;
  const double rate_bound = V / p.rear_wheel.sigma_x * (10 * kEps * Kx + t.newton_residual + 10 * kEps * t.drag);
  BOOST_TEST_MESSAGE("bounds: accelerations " << acc_bound << ", tyre rates " << rate_bound << " N/s");
  for (int i = 0; i < 3; ++i) MOTO_CHECK_CLOSE(Xd[i], 0.0, (Tol{0, 0.0}), "angle rate");  // zero rates copied
  for (int i = ix::v0; i < ix::v0 + 7; ++i)
    MOTO_CHECK_CLOSE(Xd[i], 0.0, (Tol{0, acc_bound}), std::string("v_dot ") + moto::kStateNames[i]);
  for (int i = ix::F_fx; i < ix::n; ++i)
    MOTO_CHECK_CLOSE(Xd[i], 0.0, (Tol{0, rate_bound}), std::string("F_dot ") + moto::kStateNames[i]);

  // Slips seen by the plant: the trim's kappa_r, free rolling in front, no side slip or camber.
  const auto c = plant.contacts(s);
  MOTO_CHECK_CLOSE(c[1].kappa, t.kappa_r, (Tol{0, 10 * kEps}), "plant kappa_r");
  MOTO_CHECK_CLOSE(c[0].kappa, 0.0, (Tol{0, 10 * kEps}), "plant kappa_f");
  for (int k = 0; k < 2; ++k) {
    MOTO_CHECK_CLOSE(c[k].beta, 0.0, (Tol{0, 0.0}), "beta");
    MOTO_CHECK_CLOSE(c[k].gamma, 0.0, (Tol{0, 0.0}), "gamma");
  }
}

// The Jourdain model's Newton equilibrium (docs/model.md sec. 11) is an equilibrium of the plant as well, and it
// matches the independent trim above.
BOOST_AUTO_TEST_CASE(jourdain_equilibrium_is_plant_equilibrium) {
  const moto::VehicleParams& p = moto::test::gsxr1000();
  const moto::ModelConfig cfg;
  const moto::sim::Plant plant(p, cfg);
  for (double kmh : {50.0, 80.0, 150.0}) {
    const double V = kmh / 3.6;
    const moto::Equilibrium eq = moto::straight_running_equilibrium(p, cfg, V);
    const Trim t = trim(p, cfg, plant.static_loads().F_rz, V);
    MOTO_CHECK_CLOSE(eq.X[ix::thr_dot], t.X[ix::thr_dot], (Tol{1e-12, 0}), "theta_r_dot vs trim");
    MOTO_CHECK_CLOSE(eq.u[iu::tau_D], t.u[iu::tau_D], (Tol{1e-12, 0}), "tau_D vs trim");
    const moto::State Xd = plant.x_dot(plant.make_state(eq.X, eq.u));
    // Same round-off scales as above; the Newton residual of the Jourdain solver is reported in
    // eq.residual (accelerations per V / 1 s, rates per F_z / 1 s).
    const double acc_bound = 1e-9 + eq.residual * V;
    const double rate_bound = 1e-6 + eq.residual * plant.static_loads().F_rz;
    for (int i = ix::v0; i < ix::v0 + 7; ++i)
      MOTO_CHECK_CLOSE(Xd[i], 0.0, (Tol{0, acc_bound}), std::string("v_dot ") + moto::kStateNames[i]);
    for (int i = ix::F_fx; i < ix::n; ++i)
      MOTO_CHECK_CLOSE(Xd[i], 0.0, (Tol{0, rate_bound}), std::string("F_dot ") + moto::kStateNames[i]);
  }
}
