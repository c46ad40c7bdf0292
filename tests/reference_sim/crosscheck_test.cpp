// Instantaneous cross-check: the Jourdain model (moto::evaluate_model, ModelConfig default:
// body, corrected, exact, mfmc, combined slip) and the Simbody plant at 200 random states must give
// the same mass matrix, v_dot and tyre-force rates. Norms and the 1e-9 bound: crosscheck.hpp/.cpp.
#define BOOST_TEST_MODULE crosscheck_test
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <random>

#include "moto/estimator/jourdain.hpp"
#include "moto/simbody/plant.hpp"

#include "moto/reference_sim/crosscheck.hpp"
#include "vehicles.hpp"

BOOST_AUTO_TEST_CASE(jourdain_vs_simbody_200_random_states) {
  const moto::VehicleParams p = moto::test::gsxr1000();
  const moto::sim::CrosscheckResult r = moto::sim::crosscheck_instant(p, 200, 20241010);
  BOOST_TEST_MESSAGE(r.summary());
  BOOST_TEST(r.n_states == 200);
  BOOST_TEST(r.mass_matrix.error <= r.bound);
  BOOST_TEST(r.v_dot.error <= r.bound);
  BOOST_TEST(r.tyre_rates.error <= r.bound);
  BOOST_TEST(r.passed());
}

// Same with rolling resistance on (docs/model.md sec. 8.6), same norms and bound: the matched plant
// applies the moment -f_r F_z R tanh(Omega R / v_s) about the axle to the wheel as the Jourdain model does.
BOOST_AUTO_TEST_CASE(rolling_resistance_on) {
  const moto::VehicleParams& p = moto::test::gsxr1000_rolling();
  const moto::sim::CrosscheckResult r = moto::sim::crosscheck_instant(p, 100, 20241011);
  BOOST_TEST_MESSAGE(r.summary());
  BOOST_TEST(r.passed());
  // Not vacuous: the plant without rolling resistance against the model with it fails the bound.
  const auto r_off = moto::sim::crosscheck_instant(p, moto::test::gsxr1000(), 20, 11, moto::ModelConfig{});
  BOOST_TEST(r_off.tyre_rates.error + r_off.v_dot.error > 10 * r_off.bound);
}

// Same with round tyres (docs/model.md sec. 3, 8.1; the realistic plant's crowns, 0.06 m front and 0.09 m
// rear), same norms and the same bound: both sides compute the same exact quantities in double by
// different algorithms (crosscheck.cpp); the crown adds a few products per contact point and the
// roll line's offset, which changes neither the round-off nor cond(M) by orders of magnitude.
BOOST_AUTO_TEST_CASE(round_tyres) {
  const moto::VehicleParams& p = moto::test::gsxr1000_round();
  const moto::sim::CrosscheckResult r = moto::sim::crosscheck_instant(p, 200, 20241012);
  BOOST_TEST_MESSAGE(r.summary());
  BOOST_TEST(r.passed());
  BOOST_TEST(r.max_condition_M < 1e4);  // the premise of the 1e-9 bound (crosscheck.cpp: kappa(M) < 1e4)
  // Not vacuous: the thin-disc model against the round-tyre plant fails by orders of magnitude, and
  // so does a 1e-6 relative change of the rear crown on the plant side (1e-7 m of roll line and
  // contact point; the front crown only moves the front contact).
  const moto::ModelConfig cfg;
  const auto r_thin = moto::sim::crosscheck_instant(moto::test::gsxr1000(), p, 20, 11, cfg);
  BOOST_TEST(r_thin.v_dot.error > 1e3 * r_thin.bound);
  moto::VehicleParams q = p;
  q.rear_wheel.crown_radius *= 1.0 + 1e-6;
  const auto r_cr = moto::sim::crosscheck_instant(p, q, 20, 11, cfg);
  BOOST_TEST(r_cr.v_dot.error + r_cr.mass_matrix.error > 10 * r_cr.bound);
  q = p;
  q.front_wheel.crown_radius *= 1.0 + 1e-6;
  const auto r_cf = moto::sim::crosscheck_instant(p, q, 20, 11, cfg);
  BOOST_TEST(r_cf.v_dot.error + r_cf.tyre_rates.error > 10 * r_cf.bound);
  BOOST_TEST_MESSAGE("thin-disc model against the round-tyre plant: v_dot " << r_thin.v_dot.error << ", rates "
                     << r_thin.tyre_rates.error << "; 1e-6 relative change of r_c,r: M " << r_cr.mass_matrix.error
                     << ", v_dot " << r_cr.v_dot.error << ", rates " << r_cr.tyre_rates.error << "; of r_c,f: v_dot "
                     << r_cf.v_dot.error << ", rates " << r_cf.tyre_rates.error);
}

// Round tyres with rolling resistance on (f_r = 0.015, docs/model.md sec. 8.6): the moment
// -f_r F_z R tanh(Omega R / v_s) keeps the lever R, not the contact lever R_P = (R - r_c) + r_c cos(gamma),
// on both sides. Same norms and bound as round_tyres (the moment adds one product per wheel to Q). A lever
// R_P on one side changes the moment by f_r F_z (R - R_P) ~ 0.015 * 1.5 kN * 8 mm ~ 0.2 N m at 40 deg,
// orders of magnitude above the bound's 1e-9 of Q.
BOOST_AUTO_TEST_CASE(round_tyres_rolling_resistance_on) {
  const moto::VehicleParams& p = moto::test::gsxr1000_round_rolling();
  const moto::sim::CrosscheckResult r = moto::sim::crosscheck_instant(p, 200, 20241013);
  BOOST_TEST_MESSAGE(r.summary());
  BOOST_TEST(r.passed());
  BOOST_TEST(r.max_condition_M < 1e4);  // the premise of the bound (crosscheck.cpp)
  // Not vacuous: the round-tyre plant without rolling resistance against the model with it fails.
  const auto r_off = moto::sim::crosscheck_instant(p, moto::test::gsxr1000_round(), 20, 11, moto::ModelConfig{});
  BOOST_TEST(r_off.tyre_rates.error + r_off.v_dot.error > 10 * r_off.bound);
}

// Same with the `linear` tyre law and combined slip off: the comparison must not depend on MF-MC.
BOOST_AUTO_TEST_CASE(linear_law_no_combined_slip) {
  const moto::VehicleParams p = moto::test::gsxr1000();
  moto::ModelConfig cfg;
  cfg.tyre_law = moto::TyreLaw::linear;
  cfg.combined_slip = false;
  const moto::sim::CrosscheckResult r = moto::sim::crosscheck_instant(p, 50, 7, cfg);
  BOOST_TEST_MESSAGE(r.summary());
  BOOST_TEST(r.passed());
}

// Sensitivity: a 1e-6 relative change of one parameter on the plant side only must push the
// corresponding error well above the 1e-9 bound (by more than 10x), so the bound is not vacuous.
BOOST_AUTO_TEST_CASE(norms_see_parameter_changes_of_1e_minus_6) {
  const moto::VehicleParams p = moto::test::gsxr1000();
  const moto::ModelConfig cfg;
  auto run = [&](void (*perturb)(moto::VehicleParams&)) {
    moto::VehicleParams q = p;
    perturb(q);
    return moto::sim::crosscheck_instant(p, q, 20, 11, cfg);
  };
  const auto r_J = run([](moto::VehicleParams& q) { q.front_wheel.body.I_Bcm_B *= 1.0 + 1e-6; });
  BOOST_TEST(r_J.mass_matrix.error > 10 * r_J.bound);
  const auto r_h = run([](moto::VehicleParams& q) { q.h *= 1.0 + 1e-6; });
  BOOST_TEST(r_h.mass_matrix.error > 10 * r_h.bound);
  const auto r_K = run([](moto::VehicleParams& q) { q.K_delta *= 1.0 + 1e-6; });
  BOOST_TEST(r_K.mass_matrix.error <= r_K.bound);  // K_delta does not enter M
  BOOST_TEST(r_K.v_dot.error > 10 * r_K.bound);
  const auto r_s = run([](moto::VehicleParams& q) { q.front_wheel.sigma_y *= 1.0 + 1e-6; });
  BOOST_TEST(r_s.v_dot.error <= r_s.bound);  // relaxation length enters only the force rates
  BOOST_TEST(r_s.tyre_rates.error > 10 * r_s.bound);
  const auto r_p = run([](moto::VehicleParams& q) { q.rear_wheel.mfmc.pky1 *= 1.0 + 1e-6; });
  BOOST_TEST(r_p.tyre_rates.error > 10 * r_p.bound);
  BOOST_TEST_MESSAGE("sensitivity to 1e-6 relative changes: J_f -> M "
                     << r_J.mass_matrix.error << ", h -> M " << r_h.mass_matrix.error << ", K_delta -> v_dot "
                     << r_K.v_dot.error << ", sigma_fy -> F_dot " << r_s.tyre_rates.error << ", pky1_r -> F_dot "
                     << r_p.tyre_rates.error);
}

// The random cases spin the wheels at >= 16 rad/s, where tanh(Omega / 0.1 rad/s) = 1: here the
// smooth brake sign is exercised with spins |Omega| <= 0.3 rad/s (near-locked wheels), same norm
// and bound as the main cross-check.
BOOST_AUTO_TEST_CASE(smooth_brake_sign_near_zero_spin) {
  const moto::VehicleParams& p = moto::test::gsxr1000();
  const moto::ModelConfig cfg;
  const moto::sim::Plant plant(p, cfg);
  std::mt19937_64 rng(5);
  const double a_floor = std::sqrt(plant.static_loads().m) * p.g;
  double worst = 0.0;
  for (int n = 0; n < 50; ++n) {
    moto::sim::RandomCase c = moto::sim::random_case(rng, p, plant.static_loads().F_fz, plant.static_loads().F_rz);
    c.X[moto::ix::thf_dot] = 0.3 * (2.0 * static_cast<double>(rng() >> 11) * 0x1.0p-53 - 1.0);
    c.X[moto::ix::thr_dot] = 0.3 * (2.0 * static_cast<double>(rng() >> 11) * 0x1.0p-53 - 1.0);
    const SimTK::State s = plant.make_state(c.X, c.u);
    const moto::Vec7<double> a = plant.v_dot(s);
    const moto::ModelEval<double> e = moto::evaluate_model<double>(
        p, cfg, moto::coordinates_of<double>(c.X, 0.0, 0.0), c.X.segment<7>(moto::ix::v0),
        c.X.segment<4>(moto::ix::F_fx), c.u);
    const Eigen::Matrix<double, 7, 1> d = e.M.diagonal().cwiseSqrt();
    const double den = d.cwiseProduct(e.v_dot).cwiseAbs().maxCoeff() + a_floor;
    for (int i = 0; i < 7; ++i) worst = std::max(worst, d[i] * std::abs(a[i] - e.v_dot[i]) / den);
  }
  BOOST_TEST_MESSAGE("near-zero spin: worst v_dot error " << worst);
  BOOST_TEST(worst <= 1e-9);
}
