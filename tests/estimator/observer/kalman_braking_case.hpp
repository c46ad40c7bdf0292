// The braking case shared by ekf_test.cpp and ukf_test.cpp (docs/observer.md sec. 12.1): a hard
// front-brake step in straight running on the Jourdain plant with quasi-static load transfer,
// estimated by a filter whose model has the transfer (matched) or the static eq. (10) loads.
#pragma once

#include "kalman_fixtures.hpp"

#include "moto/io/weights_loader.hpp"

namespace moto::test {

/// Largest lean error of a braking run.
struct BrakingLean {
  double max_abs = 0.0;     ///< [rad] max_k |phi_hat - phi|
  double max_sigmas = 0.0;  ///< [-] max_k |phi_hat - phi| / sqrt(P_phi,phi)
  double min_v_x = 0.0;     ///< [m/s] plant speed at the end
  double max_decel = 0.0;   ///< [m/s^2] largest plant deceleration -v_x_dot
};

/// A braking run (as braking_lean below) with the plant's model `on` (its IMU output map included),
/// the filter's model `cfg` and the front brake torque `brake` [N m] from 1.2 s to 2.5 s.
template <class Filter>
BrakingLean braking_lean_with(const ModelConfig& on, const ModelConfig& cfg, double brake, std::uint64_t seed) {
  const obs::DesignWeights w = io::load_weights(source_path("data/weights/kalman.toml"));
  const VehicleParams& p = gsxr1000();
  const auto plant = std::make_shared<const obs::JourdainKalmanModel>(p, on, imu_set(), w);
  const auto model = std::make_shared<const obs::JourdainKalmanModel>(p, cfg, imu_set(), w);
  const Equilibrium eq = straight_running_equilibrium(p, on, units::kph_to_mps(100.0));
  const State N = obs::nominal_state_scale(p);
  Filter f(model, eq.X, (0.1 * N).cwiseAbs2().asDiagonal());
  Normal rng(seed);
  const Eigen::MatrixXd sqrt_Rd = chol(plant->measurement_covariance());
  Eigen::VectorXd X = eq.X;
  BrakingLean r;
  for (int k = 0; k < 600; ++k) {
    const double t = k * plant->dt();
    Eigen::VectorXd u = eq.u;
    u(iu::tau) = steer_doublet(t);
    if (t >= 1.2 && t < 2.5) u(iu::tau_Bf) = brake;
    f.step(u, plant->measure(X, u) + rng.draw(sqrt_Rd));
    const double e = std::abs(f.estimate()(ix::phi) - X(ix::phi));
    r.max_abs = std::max(r.max_abs, e);
    r.max_sigmas = std::max(r.max_sigmas, e / std::sqrt(f.covariance()(ix::phi, ix::phi)));
    const Eigen::VectorXd X_next = plant->flow(X, u);
    r.max_decel = std::max(r.max_decel, (X(ix::v_x) - X_next(ix::v_x)) / plant->dt());
    X = X_next;
  }
  r.min_v_x = X(ix::v_x);
  return r;
}
/// Plant: the Jourdain model with load transfer (flow(): RK4), from straight running at 100 km/h,
/// without process noise; the steer doublet (1..2 s, +-2 N m) excites the lateral states and a front
/// brake torque of 650 N m from 1.2 s to 2.5 s decelerates at up to 0.79 g (beyond the static-load
/// front tyre's peak, 0.66 g); IMU samples with the noise Rd. Filter: the suite's noise model
/// (data/weights/kalman.toml) with load transfer `matched` or not, started at the plant's state
/// with P0 = (0.1 N)^2 (kalman_fixtures.hpp), 3 s at 200 Hz.
template <class Filter>
BrakingLean braking_lean(bool matched, std::uint64_t seed) {
  ModelConfig on, cfg;
  on.load_transfer = true;
  cfg.load_transfer = matched;
  return braking_lean_with<Filter>(on, cfg, 650.0, seed);
}

/// The matched filter's lean error stays inside its own covariance: for a filter whose model is the
/// plant's (here: no plant process noise, so P over-bounds the error) phi_hat - phi ~ N(0, P_phi,phi),
/// and |z| > 5 has probability 5.7e-7 per sample, <= 3.4e-4 over the 600 samples (union bound):
/// bound 5 sigma at every sample. The static-load filter on the same samples must exceed it.
template <class Filter>
void check_braking_lean(std::uint64_t seed) {
  const BrakingLean on = braking_lean<Filter>(true, seed), off = braking_lean<Filter>(false, seed);
  BOOST_TEST_MESSAGE("braking: plant decel max " << on.max_decel << " m/s^2, v_x end " << on.min_v_x
                     << " m/s; lean error with load transfer " << on.max_abs << " rad (" << on.max_sigmas
                     << " sigma), static loads " << off.max_abs << " rad (" << off.max_sigmas << " sigma)");
  // The case brakes beyond the front tyre's peak at its static load, D_x = (p_dx1 + p_dx2 dfz) F_z
  // (tyre.hpp) over the mass: the static-load law cannot produce this deceleration.
  const VehicleParams& p = gsxr1000();
  const StaticLoads s = static_loads(p);
  const MfmcCoeffs& c = p.front_wheel.mfmc;
  const double peak = (c.pdx1 + c.pdx2 * (s.F_fz - c.Fz0) / c.Fz0) * s.F_fz;  // [N]
  BOOST_CHECK_GT(on.max_decel, peak / s.m);
  BOOST_CHECK_LT(on.max_sigmas, 5.0);
  // The same samples through the static-load model leave its own covariance: the case separates them.
  BOOST_CHECK_GT(off.max_sigmas, 5.0);
}

/// The 0.9 g stop with suspension pitch (docs/observer.md sec. 12.2): the plant's IMU sits on the
/// quasi-static pitch (c_theta 8.5e-5 rad/N of data/danger/kalman.toml: ~5.5 deg at 0.9 g), 780 N m
/// of front brake (the stop of scenarios/danger/safe_brake_09g_100kph). The filter whose output map
/// has the pitch is the plant's model: its lean error stays inside 5 sigma of its covariance
/// (check_braking_lean's bound). The same samples through the pitch-free map leave it: w_y and the
/// g sin(theta) of f_x are read as lean.
template <class Filter>
void check_pitch_stop_lean(std::uint64_t seed) {
  ModelConfig plant, off;
  plant.load_transfer = off.load_transfer = true;
  plant.pitch_compliance = 8.5e-5;
  const BrakingLean on = braking_lean_with<Filter>(plant, plant, 780.0, seed);
  const BrakingLean no = braking_lean_with<Filter>(plant, off, 780.0, seed);
  BOOST_TEST_MESSAGE("0.9 g stop: decel max " << on.max_decel << " m/s^2; lean error with pitch " << on.max_abs
                     << " rad (" << on.max_sigmas << " sigma), without " << no.max_abs << " rad (" << no.max_sigmas
                     << " sigma)");
  BOOST_CHECK_GT(on.max_decel, 0.85 * 9.81);  // the case is a 0.9 g stop
  BOOST_CHECK_LT(on.max_sigmas, 5.0);
  BOOST_CHECK_GT(no.max_sigmas, 5.0);
  BOOST_CHECK_LT(on.max_abs, no.max_abs);
}

}  // namespace moto::test
