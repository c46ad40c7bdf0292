// The danger monitor (moto/estimator/danger/monitor.hpp, docs/danger.md "Monitor"): indicators
// against values computed by hand from their definitions at fixed states, the warning latch's
// latency and hysteresis, and the warning logic on constructed sample sequences.
#define BOOST_TEST_MODULE danger_monitor_test
#include <boost/test/unit_test.hpp>

#include <cmath>

#include "moto/estimator/danger/monitor.hpp"
#include "moto/estimator/dynamics/algorithms.hpp"
#include "moto/estimator/equilibrium.hpp"
#include "moto/estimator/tyre.hpp"
#include "moto/estimator/units.hpp"
#include "vehicles.hpp"

using namespace moto;
using namespace moto::danger;

namespace {
constexpr double kRate = 200.0;  // Hz, the IMU rate
// Round-off of a few operations on O(1) numbers: the indicators are closed forms evaluated in the
// same order, so agreement to 1e-12 relative is expected; 1e-9 leaves room for libm differences.
constexpr double kTol = 1e-9;

State straight(double V) { return straight_running_equilibrium(test::gsxr1000(), ModelConfig{}, V).X; }

/// X with its tyre forces at the law's steady state for its slips at the static loads (a state on
/// which the observer's relaxed forces have settled).
State settled_forces(const DangerModel& m, State X) {
  Data<double> d;
  compute_kinematics<double>(m.model, d, coordinates_of<double>(X, 0.0, 0.0), X.segment<7>(ix::v0));
  compute_tyre_forces<double>(m.model, d, X.segment<4>(ix::F_fx));
  for (int k = 0; k < 2; ++k) {
    const TyreForce<double> f = steady_state_force<double>(m.wheel[k], TyreLaw::mfmc, true, d.tyre[k].Fz,
                                                           d.tyre[k].kappa, d.tyre[k].beta, d.tyre[k].gamma);
    X(ix::F_fx + k) = f.Fx;
    X(ix::F_fy + k) = f.Fy;
  }
  return X;
}

double peak_x(const MfmcCoeffs& c, double Fz) { return (c.pdx1 + c.pdx2 * (Fz - c.Fz0) / c.Fz0) * Fz; }
double peak_y(const MfmcCoeffs& c, double Fz) { return c.pdy1 * Fz; }
}  // namespace

BOOST_AUTO_TEST_CASE(loads_and_utilisation_by_hand) {
  const VehicleParams& p = test::gsxr1000();
  const DangerModel m(p, DangerThresholds{}, kRate);
  DangerData dd(m);
  State X = straight(20.0);
  X(ix::F_fx) = -800.0;  // N: braking front, a lateral force on the rear
  X(ix::F_ry) = 600.0;
  ImuSample imu;
  imu.f_S << -4.0, 0.0, p.g;  // m/s^2: deceleration, upright (vertical specific force g: load factor 1)
  danger_step(m, dd, X, imu);
  // Load transfer m h a_x / L onto the front (a_x < 0).
  const double dF = m.model.loads.m * m.model.loads.h_m * (-4.0) / (p.l_f + p.l_r);  // load factor 1
  const double Ff = m.model.loads.F_fz - dF, Fr = m.model.loads.F_rz + dF;
  BOOST_TEST(std::abs(dd.ind.Fz[0] - Ff) < kTol * Ff);
  BOOST_TEST(std::abs(dd.ind.Fz[1] - Fr) < kTol * Fr);
  const double uf = std::hypot(-800.0 / peak_x(p.front_wheel.mfmc, Ff), X(ix::F_fy) / peak_y(p.front_wheel.mfmc, Ff));
  const double ur = std::hypot(X(ix::F_rx) / peak_x(p.rear_wheel.mfmc, Fr), 600.0 / peak_y(p.rear_wheel.mfmc, Fr));
  BOOST_TEST(std::abs(dd.ind.utilisation[0] - uf) < kTol);
  BOOST_TEST(std::abs(dd.ind.utilisation[1] - ur) < kTol);
  BOOST_TEST(!dd.ind.saturated[0]);
}

BOOST_AUTO_TEST_CASE(grip_deficit_is_zero_on_the_law_and_scales_with_the_force) {
  const VehicleParams& p = test::gsxr1000();
  const DangerModel m(p, DangerThresholds{}, kRate);
  DangerData dd(m);
  State X = straight(25.0);
  X(ix::phi) = -0.4;  // leaning left with a side slip: a lateral law force on both tyres
  X(ix::v_y) = -0.3;
  // The slips do not depend on F (F enters only the relaxation): take them from the model.
  Data<double> d;
  d.want_force_directions = false;
  compute_kinematics<double>(m.model, d, coordinates_of<double>(X, 0.0, 0.0), X.segment<7>(ix::v0));
  compute_tyre_forces<double>(m.model, d, X.segment<4>(ix::F_fx));
  const double Fz[2] = {m.model.loads.F_fz, m.model.loads.F_rz};  // f_x = 0: static loads
  double law_norm[2];
  for (int k = 0; k < 2; ++k) {
    const WheelParams& w = k == 0 ? p.front_wheel : p.rear_wheel;
    const TyreForce<double> f = steady_state_force<double>(w, TyreLaw::mfmc, true, Fz[k], d.tyre[k].kappa,
                                                           d.tyre[k].beta, d.tyre[k].gamma);
    X(ix::F_fx + k) = f.Fx;
    X(ix::F_fy + k) = f.Fy;
    law_norm[k] = std::hypot(f.Fx / peak_x(w.mfmc, Fz[k]), f.Fy / peak_y(w.mfmc, Fz[k]));
  }
  ImuSample level;  // vertical specific force g in the lean: load factor 1, the static loads
  level.f_S << 0.0, p.g * std::sin(-0.4), p.g * std::cos(-0.4);
  danger_step(m, dd, X, level);
  for (int k = 0; k < 2; ++k) BOOST_TEST(std::abs(dd.ind.grip_deficit[k]) < kTol);
  // Half the law's force (a road of half the friction, sliding): deficit = half the law's ellipse norm.
  X.segment<4>(ix::F_fx) *= 0.5;
  danger_step(m, dd, X, level);
  for (int k = 0; k < 2; ++k) {
    BOOST_TEST(law_norm[k] > 0.05);  // a real lateral force, not a trivial zero
    BOOST_TEST(std::abs(dd.ind.grip_deficit[k] - 0.5 * law_norm[k]) < kTol);
  }
}

BOOST_AUTO_TEST_CASE(roll_indicators_by_hand) {
  const VehicleParams& p = test::gsxr1000();
  const DangerModel m(p, DangerThresholds{}, kRate);
  DangerData dd(m);
  State X = straight(20.0);
  X(ix::psi_dot) = 0.3;  // left turn
  X(ix::phi) = -0.8;
  ImuSample imu;
  imu.w_S.x() = -1.2;  // rolling further left
  danger_step(m, dd, X, imu);
  const double phi_ss = std::atan(-20.0 * 0.3 / p.g);  // tan(phi_ss) = -v psi_dot / g
  BOOST_TEST(std::abs(dd.ind.phi_ss - phi_ss) < kTol);
  BOOST_TEST(std::abs(dd.ind.roll_imbalance - (-0.8 - phi_ss) * -1.0) < kTol);
  BOOST_TEST(std::abs(dd.ind.time_to_impact - (60.0 * units::kDeg - 0.8) / 1.2) < kTol);
  // 0.25 rad beyond the turn (> 0.17), 1.2 rad/s (> 0.35), impact in 0.21 s (< 1 s): diverging.
  BOOST_TEST(dd.ind.diverging);
  // The same lean rolling back towards the turn's lean is not.
  imu.w_S.x() = 1.2;
  danger_step(m, dd, X, imu);
  BOOST_TEST(!dd.ind.diverging);
}

BOOST_AUTO_TEST_CASE(latch_latency_and_hysteresis) {
  WarningLatch l;
  l.on_samples = 4;
  l.off_samples = 3;
  const bool seq[] = {1, 1, 1, 0, 1, 1, 1, 1, 0, 0, 1, 0, 0, 0, 1};
  // Raised at the 4th consecutive true sample (k = 7), the single true at k = 10 resets the release
  // count, released at the 3rd consecutive false (k = 13); a lone true at k = 14 does not raise it.
  for (int k = 0; k < 15; ++k) {
    const bool w = l.update(seq[k]);
    const bool expect = k >= 7 && k < 13;
    BOOST_TEST(w == expect, "k = " << k);
  }
}

BOOST_AUTO_TEST_CASE(warnings_on_constructed_sequences) {
  const VehicleParams& p = test::gsxr1000();
  DangerThresholds thr;
  const DangerModel m(p, thr, kRate);
  const int on = static_cast<int>(std::lround(thr.latency * kRate));
  const int on_fall = static_cast<int>(std::lround(thr.fall_latency * kRate));
  // A fall: upright straight running, then the lean grows at 1 rad/s with no turn and no tyre load.
  {
    DangerData dd(m);
    int k_raise = -1;
    for (int k = 0; k < 100; ++k) {
      State X = straight(4.0);
      ImuSample imu;
      imu.f_S.z() = p.g;
      if (k >= 10) {
        X(ix::phi) = 0.2 + 0.005 * (k - 10);
        imu.w_S.x() = 1.0;
      }
      danger_step(m, dd, settled_forces(m, X), imu);
      if (dd.warning[kFall] && k_raise < 0) k_raise = k;
      BOOST_TEST(!dd.warning[kLowside]);
      BOOST_TEST(!dd.warning[kHighside]);
    }
    BOOST_TEST(k_raise == 10 + on_fall - 1);  // the latency: raised at the on-th sample of the condition
  }
  // A lowside: a saturated front tyre at 30 deg lean.
  {
    DangerData dd(m);
    State X = straight(20.0);
    X(ix::phi) = -0.52;
    X(ix::F_fx) = -2.0 * m.model.loads.F_fz;  // beyond mu = 1.3 of the data
    int n_on = 0;
    ImuSample imu;
    imu.f_S.z() = p.g;
    for (int k = 0; k < on; ++k) {
      danger_step(m, dd, X, imu);
      n_on += dd.warning[kLowside];
    }
    BOOST_TEST(dd.ind.saturated[0]);
    BOOST_TEST(n_on == 1);  // raised exactly at the on-th sample
  }
}
