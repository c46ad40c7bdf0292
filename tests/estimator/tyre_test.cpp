// Tests of estimator/src/tyre.cpp and tyre.hpp: MF-MC reference values of docs/model.md sec. 8.4 at the static
// loads of docs/model.md sec. 7, the linear law, combined slip, and exact slip stiffnesses against central FD.
#define BOOST_TEST_MODULE tyre_test
#include <boost/test/unit_test.hpp>

#include <cmath>

#include "check_close.hpp"
#include "moto/estimator/jourdain.hpp"
#include "moto/estimator/tyre.hpp"
#include "moto/estimator/units.hpp"
#include "vehicles.hpp"

using namespace moto;
using moto::test::Tol;

namespace {
// docs/model.md sec. 8 prints 4-5 significant digits and asks for 1e-3 relative.
const Tol kSpecTol{1e-3, 0.0};
double fy(const WheelParams& w, double Fz, double beta, double gamma) {
  return steady_state_force<double>(w, TyreLaw::mfmc, true, Fz, 0.0, beta, gamma).Fy;
}
}  // namespace

BOOST_AUTO_TEST_CASE(slip_stiffness_reference_values_spec_5) {
  const VehicleParams& p = test::gsxr1000();
  const StaticLoads L = static_loads(p);
  const SlipStiffness f = mfmc_slip_stiffness(p.front_wheel.mfmc, L.F_fz);
  const SlipStiffness r = mfmc_slip_stiffness(p.rear_wheel.mfmc, L.F_rz);
  MOTO_CHECK_CLOSE(f.Ky / L.F_fz, 14.765, kSpecTol, "front Ky/Fz");
  MOTO_CHECK_CLOSE(f.Kg / L.F_fz, 0.6857, kSpecTol, "front Kg/Fz");
  MOTO_CHECK_CLOSE(f.Kx / L.F_fz, 27.556, kSpecTol, "front Kx/Fz");
  MOTO_CHECK_CLOSE(r.Ky / L.F_rz, 13.955, kSpecTol, "rear Ky/Fz");
  MOTO_CHECK_CLOSE(r.Kg / L.F_rz, 0.4541, kSpecTol, "rear Kg/Fz");
  MOTO_CHECK_CLOSE(r.Kx / L.F_rz, 25.596, kSpecTol, "rear Kx/Fz");
}

BOOST_AUTO_TEST_CASE(force_reference_values_spec_5) {
  const VehicleParams& p = test::gsxr1000();
  const StaticLoads L = static_loads(p);
  MOTO_CHECK_CLOSE(fy(p.front_wheel, L.F_fz, 0.0, 30 * units::kDeg) / L.F_fz, 0.4911, kSpecTol, "front camber 30 deg");
  MOTO_CHECK_CLOSE(fy(p.rear_wheel, L.F_rz, 0.0, 30 * units::kDeg) / L.F_rz, 0.3434, kSpecTol, "rear camber 30 deg");
  MOTO_CHECK_CLOSE(fy(p.front_wheel, L.F_fz, 0.05, 0.0) / L.F_fz, 0.6851, kSpecTol, "front beta 0.05");
  MOTO_CHECK_CLOSE(fy(p.rear_wheel, L.F_rz, 0.05, 0.0) / L.F_rz, 0.6967, kSpecTol, "rear beta 0.05");
}

BOOST_AUTO_TEST_CASE(signs_and_odd_symmetry) {
  const VehicleParams& p = test::gsxr1000();
  const double Fz = static_loads(p).F_rz;
  for (bool combined : {false, true}) {
    const auto pos = steady_state_force<double>(p.rear_wheel, TyreLaw::mfmc, combined, Fz, 0.05, 0.03, 0.2);
    const auto neg = steady_state_force<double>(p.rear_wheel, TyreLaw::mfmc, combined, Fz, 0.05, -0.03, -0.2);
    BOOST_CHECK_GT(pos.Fx, 0.0);  // positive kappa drives forward (docs/model.md sec. 8.3)
    BOOST_CHECK_GT(pos.Fy, 0.0);  // positive beta and gamma push to +n
    // Fx is even in beta (its combined-slip weight is even). Fy is odd in (beta, gamma) together for
    // pure slip; the combined weight's shift rby3 breaks that (docs/model.md sec. 8.4 as published; docs/model.md).
    MOTO_CHECK_CLOSE(neg.Fx, pos.Fx, Tol{1e-14, 1e-12}, "Fx even in beta");
    if (!combined) MOTO_CHECK_CLOSE(neg.Fy, -pos.Fy, Tol{1e-14, 1e-12}, "Fy odd");
  }
  const auto brake = steady_state_force<double>(p.rear_wheel, TyreLaw::mfmc, true, Fz, -0.05, 0.0, 0.0);
  BOOST_CHECK_LT(brake.Fx, 0.0);
}

BOOST_AUTO_TEST_CASE(combined_slip_reduces_both_forces) {
  const VehicleParams& p = test::gsxr1000();
  const double Fz = static_loads(p).F_fz;
  const auto pure_x = steady_state_force<double>(p.front_wheel, TyreLaw::mfmc, false, Fz, 0.05, 0.05, 0.0);
  const auto comb = steady_state_force<double>(p.front_wheel, TyreLaw::mfmc, true, Fz, 0.05, 0.05, 0.0);
  BOOST_CHECK_LT(std::abs(comb.Fx), std::abs(pure_x.Fx));
  BOOST_CHECK_LT(std::abs(comb.Fy), std::abs(pure_x.Fy));
  // With one slip zero the other force is unchanged (weights are cos(0) = 1).
  const auto px = steady_state_force<double>(p.front_wheel, TyreLaw::mfmc, false, Fz, 0.05, 0.0, 0.0);
  const auto cx = steady_state_force<double>(p.front_wheel, TyreLaw::mfmc, true, Fz, 0.05, 0.0, 0.0);
  MOTO_CHECK_CLOSE(cx.Fx, px.Fx, Tol{1e-14, 0.0}, "combined with beta = 0");
}

BOOST_AUTO_TEST_CASE(linear_law_is_linear_per_unit_load) {
  const VehicleParams& p = test::gsxr1000();
  const WheelParams& w = p.front_wheel;
  const auto f = steady_state_force<double>(w, TyreLaw::linear, true, 1000.0, 0.01, 0.02, 0.1);
  MOTO_CHECK_CLOSE(f.Fx, w.linear.C_kappa * 0.01 * 1000.0, Tol{1e-14, 0.0}, "linear Fx");
  MOTO_CHECK_CLOSE(f.Fy, (w.linear.C_beta * 0.02 + w.linear.C_gamma * 0.1) * 1000.0, Tol{1e-14, 0.0}, "linear Fy");
}

BOOST_AUTO_TEST_CASE(exact_slip_stiffness_matches_central_differences) {
  // Central FD with step hs: truncation ~ (B hs)^2 / 6 relative with B <= ~30 (hs = 1e-5: ~2e-8),
  // round-off ~ eps D / hs relative to K ~ 1e-16 * 1e3 / 1e-5 / 2e4 = 5e-13. Bound 1e-6 relative.
  const VehicleParams& p = test::gsxr1000();
  const double hs = 1e-5;
  for (const WheelParams* w : {&p.front_wheel, &p.rear_wheel}) {
    for (double Fz : {800.0, 1500.0, 2500.0}) {
      const SlipStiffness K = mfmc_slip_stiffness(w->mfmc, Fz);
      const double Kx = (mfmc_fx0<double>(w->mfmc, Fz, hs) - mfmc_fx0<double>(w->mfmc, Fz, -hs)) / (2 * hs);
      const double Ky = (mfmc_fy0<double>(w->mfmc, Fz, hs, 0.0) - mfmc_fy0<double>(w->mfmc, Fz, -hs, 0.0)) / (2 * hs);
      const double Kg = (mfmc_fy0<double>(w->mfmc, Fz, 0.0, hs) - mfmc_fy0<double>(w->mfmc, Fz, 0.0, -hs)) / (2 * hs);
      MOTO_CHECK_CLOSE(K.Kx, Kx, Tol{1e-6, 0.0}, "Kx");
      MOTO_CHECK_CLOSE(K.Ky, Ky, Tol{1e-6, 0.0}, "Ky");
      MOTO_CHECK_CLOSE(K.Kg, Kg, Tol{1e-6, 0.0}, "Kg");
    }
  }
}
