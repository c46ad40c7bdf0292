// Tests of estimator/src/equilibrium.cpp: docs/model.md sec. 11 reference values, h = 0, refusals, A/B vs FD.
#define BOOST_TEST_MODULE equilibrium_test
#include <boost/test/unit_test.hpp>

#include "check_close.hpp"
#include "moto/estimator/equilibrium.hpp"
#include "vehicles.hpp"

#include <cmath>
#include <limits>
#include <vector>

using namespace moto;
using moto::test::Tol;

BOOST_AUTO_TEST_CASE(reference_values_80_kph_spec_7) {
  const VehicleParams& p = test::gsxr1000();
  const Equilibrium eq = straight_running_equilibrium(p, ModelConfig{}, 80 / 3.6);
  // Half a unit of the last printed digit of docs/model.md sec. 11.
  MOTO_CHECK_CLOSE(eq.X(ix::F_rx), 92.91, Tol{0.0, 0.005}, "drag = F_rx");
  MOTO_CHECK_CLOSE(eq.X(ix::thr_dot), 75.006, Tol{0.0, 5e-4}, "theta_r_dot");
  MOTO_CHECK_CLOSE(eq.X(ix::thf_dot), 78.802, Tol{0.0, 5e-4}, "theta_f_dot");
  MOTO_CHECK_CLOSE(eq.u(iu::tau_D), 27.59, Tol{0.0, 0.005}, "tau_D");
  MOTO_CHECK_CLOSE(eq.X(ix::F_fx), 0.0, Tol{0.0, 1e-9}, "front rolls freely");
  const double kappa_r = eq.X(ix::thr_dot) * p.rear_wheel.radius / eq.speed - 1.0;
  MOTO_CHECK_CLOSE(kappa_r, 2.457e-3, Tol{0.0, 5e-7}, "kappa_r");
  // Closed forms of docs/model.md sec. 11 hold to Newton's tolerance.
  MOTO_CHECK_CLOSE(eq.u(iu::tau_D), eq.X(ix::F_rx) * p.rear_wheel.radius, Tol{1e-12, 0.0}, "tau_D = F_rx R_r");
  MOTO_CHECK_CLOSE(eq.X(ix::thf_dot), eq.speed / p.front_wheel.radius, Tol{1e-12, 0.0}, "theta_f_dot = V/R_f");
  for (int k : {ix::psi, ix::phi, ix::delta, ix::v_y, ix::psi_dot, ix::phi_dot, ix::delta_dot, ix::F_fy, ix::F_ry})
    MOTO_CHECK_CLOSE(eq.X(k), 0.0, Tol{0.0, 0.0}, std::string("lateral state ") + kStateNames[k]);
}

BOOST_AUTO_TEST_CASE(rolling_resistance_reference_values_80_kph) {
  // docs/model.md sec. 8.6: the rolling resistance is a moment M_k = -f_r F_kz R_k on each wheel
  // (reaction on the ground). Free front wheel, spin balance F_fx R_f = M_f: F_fx = -f_r F_fz
  // (backwards); the machine's longitudinal balance F_fx + F_rx = drag: F_rx = drag + f_r F_fz; the
  // rear spin balance tau_D = F_rx R_r - M_r: tau_D = R_r (drag + f_r (F_fz + F_rz)). tanh(Omega R /
  // 0.1 m/s) = 1 in double at 22 m/s, so these are exact identities; bounds: Newton's scaled residual
  // 1e-10 times the static load (the force rows' scale), and the 80 km/h reference values above
  // (docs/model.md sec. 11; drag = 92.91 N, F_fz = 1494.3 N, F_rz = 1478.1 N, R_r = 0.297 m).
  const VehicleParams& p = test::gsxr1000_rolling();
  const StaticLoads loads = static_loads(p);
  const double f_r = p.front_wheel.rolling_resistance;
  BOOST_REQUIRE_EQUAL(f_r, 0.015);
  BOOST_REQUIRE_EQUAL(p.rear_wheel.rolling_resistance, f_r);
  const Equilibrium eq = straight_running_equilibrium(p, ModelConfig{}, 80 / 3.6);
  const Equilibrium eq0 = straight_running_equilibrium(test::gsxr1000(), ModelConfig{}, 80 / 3.6);
  const double tol = 1e-10 * loads.F_rz, drag = eq0.X(ix::F_rx);
  MOTO_CHECK_CLOSE(eq.X(ix::F_fx), -f_r * loads.F_fz, Tol{0.0, tol}, "F_fx = -f_r F_fz");
  MOTO_CHECK_CLOSE(eq.X(ix::F_rx), drag + f_r * loads.F_fz, Tol{0.0, tol}, "F_rx = drag + f_r F_fz");
  MOTO_CHECK_CLOSE(eq.u(iu::tau_D), p.rear_wheel.radius * (drag + f_r * (loads.F_fz + loads.F_rz)),
                   Tol{0.0, tol * p.rear_wheel.radius}, "tau_D = R_r (drag + f_r (F_fz + F_rz))");
  // Hand values: 0.015 x 1494.3 N = 22.41 N; 92.91 + 22.41 = 115.32 N;
  // 0.297 m x (92.91 + 22.41 + 22.17) N = 40.84 N m (half a unit of the last digit, plus the inputs' rounding).
  MOTO_CHECK_CLOSE(eq.X(ix::F_fx), -22.41, Tol{0.0, 0.005}, "-f_r F_fz = -0.015 * 1494.3 N");
  MOTO_CHECK_CLOSE(eq.X(ix::F_rx), 115.32, Tol{0.0, 0.01}, "drag + 0.015 * 1494.3 N");
  MOTO_CHECK_CLOSE(eq.u(iu::tau_D), 40.84, Tol{0.0, 0.01}, "0.297 m x 137.49 N");
  // The slip the braking force needs: the front wheel now turns slower than V / R_f.
  BOOST_CHECK_LT(eq.X(ix::thf_dot), eq.speed / p.front_wheel.radius);
  const State hX = h<double>(p, ModelConfig{}, eq.X, eq.u);
  BOOST_CHECK_LT(hX.cwiseAbs().maxCoeff(), 1e-10 * loads.F_rz);
}

BOOST_AUTO_TEST_CASE(rolling_resistance_dissipates_f_r_F_z_V) {
  // Power balance of steady straight running with f_r = 0.015 at 80 km/h (docs/model.md sec. 8.6): the
  // drive power tau_D Omega_r goes into the drag D V, the slip power sum_k F_kx (Omega_k R_k - V) and
  // the rolling-resistance moments' -M_k Omega_k = f_r F_kz R_k Omega_k, which is f_r (F_fz + F_rz) V
  // to the slips' relative size (|kappa| < 1e-2 here): a real dissipation, unlike a force at the
  // contact point. The balance is the sum of the three equilibrium rows (front and rear spin, v_x),
  // each times its speed, so it holds to Newton's residual (1e-10 of the static load per row) times
  // the speeds: bound 1e-10 F_rz (V + Omega_f R_f + Omega_r R_r) ~ 1e-5 W.
  const VehicleParams& p = test::gsxr1000_rolling();
  const StaticLoads loads = static_loads(p);
  const double f_r = p.front_wheel.rolling_resistance, R_f = p.front_wheel.radius, R_r = p.rear_wheel.radius;
  const Equilibrium eq = straight_running_equilibrium(p, ModelConfig{}, 80 / 3.6);
  const double V = eq.speed, W_f = eq.X(ix::thf_dot), W_r = eq.X(ix::thr_dot);
  const double P_drive = eq.u(iu::tau_D) * W_r;
  const double P_drag = 0.5 * p.rho_air * p.C_d * p.A_v * V * V * V;
  const double P_slip = eq.X(ix::F_fx) * (W_f * R_f - V) + eq.X(ix::F_rx) * (W_r * R_r - V);
  const double P_roll = f_r * (loads.F_fz * R_f * W_f + loads.F_rz * R_r * W_r);
  BOOST_TEST_MESSAGE("P_drive " << P_drive << " W = P_drag " << P_drag << " + P_slip " << P_slip << " + P_roll "
                                << P_roll << " W; f_r (F_fz + F_rz) V = " << f_r * (loads.F_fz + loads.F_rz) * V << " W");
  MOTO_CHECK_CLOSE(P_drive, P_drag + P_slip + P_roll, Tol{0.0, 1e-10 * loads.F_rz * (V + W_f * R_f + W_r * R_r)},
                   "power balance");
  MOTO_CHECK_CLOSE(P_roll, f_r * (loads.F_fz + loads.F_rz) * V, Tol{1e-2, 0.0}, "P_roll = f_r F_z V");
  BOOST_CHECK_GT(P_roll, 0.9 * f_r * (loads.F_fz + loads.F_rz) * V);  // ~990 W, half the drive power
}

BOOST_AUTO_TEST_CASE(h_vanishes_at_equilibrium_all_speeds_and_profiles) {
  const VehicleParams& p = test::gsxr1000();
  for (ModelConfig cfg : {ModelConfig{}, ModelConfig::paper()}) {
    for (double kph : {10.0, 50.0, 80.0, 100.0, 180.0, 250.0}) {
      const Equilibrium eq = straight_running_equilibrium(p, cfg, kph / 3.6);
      const State hX = h<double>(p, cfg, eq.X, eq.u);
      BOOST_CHECK_LT(eq.residual, 1e-10);
      // Recomputed independently of the solver's own residual: accelerations against V per second,
      // force rates against the static load per second; 1e-10 is the solver's stopping bound.
      const double V = eq.speed, Fz = static_loads(p).F_rz;
      for (int k = 0; k < ix::n; ++k) {
        const double scale = k >= ix::F_fx ? Fz : (k == ix::thf_dot || k == ix::thr_dot ? V / p.rear_wheel.radius : V);
        MOTO_CHECK_CLOSE(hX(k), 0.0, Tol{0.0, 1e-10 * scale}, std::string("h_") + kStateNames[k] + " at " + std::to_string(kph) + " km/h");
      }
    }
  }
}

BOOST_AUTO_TEST_CASE(refuses_speeds_outside_range) {
  const VehicleParams& p = test::gsxr1000();
  BOOST_CHECK_THROW(straight_running_equilibrium(p, ModelConfig{}, 9.0 / 3.6), std::invalid_argument);
  BOOST_CHECK_THROW(straight_running_equilibrium(p, ModelConfig{}, 251.0 / 3.6), std::invalid_argument);
  try {
    straight_running_equilibrium(p, ModelConfig{}, 300.0 / 3.6);
  } catch (const std::invalid_argument& e) {
    BOOST_CHECK(std::string(e.what()).find("10..250 km/h") != std::string::npos);
  }
}

BOOST_AUTO_TEST_CASE(heading_is_decoupled_in_body_formulation) {
  // In the body formulation nothing depends on psi: its column of A is exactly zero (docs/model.md sec. 12).
  const VehicleParams& p = test::gsxr1000();
  const Equilibrium eq = straight_running_equilibrium(p, ModelConfig{}, 80 / 3.6);
  const Linearization L = linearize(p, ModelConfig{}, eq.X, eq.u);
  MOTO_CHECK_CLOSE(L.A.col(ix::psi).cwiseAbs().maxCoeff(), 0.0, Tol{0.0, 0.0}, "dh/dpsi");
  // Lateral and longitudinal subsystems decouple at straight running (mirror symmetry).
  for (int r : {ix::v_x, ix::thf_dot, ix::thr_dot, ix::F_fx, ix::F_rx})
    for (int c : {ix::phi, ix::delta, ix::v_y, ix::psi_dot, ix::phi_dot, ix::delta_dot, ix::F_fy, ix::F_ry})
      MOTO_CHECK_CLOSE(L.A(r, c), 0.0, Tol{0.0, 1e-9}, "longitudinal row " + std::to_string(r) + " lateral col " + std::to_string(c));
}

namespace {
// Geometric scaling of a vehicle: lengths x L, masses x M, inertias x M L^2, frontal area x L^2,
// MF-MC nominal load x M (so that the tyre sees the same load ratio).
VehicleParams scaled_vehicle(const VehicleParams& p0, double L, double M) {
  VehicleParams p = p0;
  for (double* x : {&p.l_f, &p.l_r, &p.h, &p.a, &p.c, &p.s, &p.e, &p.f}) *x *= L;
  for (RigidBodyParams* b : {&p.rear_body, &p.front_assembly, &p.front_wheel.body, &p.rear_wheel.body}) {
    b->mass *= M;
    b->I_Bcm_B *= M * L * L;
  }
  for (WheelParams* w : {&p.front_wheel, &p.rear_wheel}) {
    w->radius *= L;
    w->mfmc.Fz0 *= M;
  }
  p.A_v *= L * L;
  p.name += " scaled";
  return p;
}

struct FamilyMember {
  const char* name;
  double total_mass;                 // [kg]
  std::vector<double> speeds_kph;    // the vehicle's sane range within 10..250 km/h
};

// Solves at one point and checks convergence to round-off and a finite linearization; returns 1
// when the solution's scaled residual is above the old fixed bound 1e-10, else 0.
int check_member(const VehicleParams& p, const ModelConfig& cfg, double kph, const std::string& what) {
  Equilibrium eq;
  try {
    eq = straight_running_equilibrium(p, cfg, kph / 3.6);
  } catch (const std::exception& e) {
    BOOST_ERROR(what << ": " << e.what());
    return 0;
  }
  const Linearization L = linearize(p, cfg, eq.X, eq.u);
  BOOST_CHECK_MESSAGE(L.A.allFinite() && L.B.allFinite() && L.h0.allFinite(), what << ": linearization not finite");
  // Recomputed independently of the solver: every row of h within a few rounding floors
  // (c eps sum|A||X| + |B||u|); stagnation accepts an iterate whose next Newton step is below
  // 8 ulp, whose residual is then at most ~8 x the floor (one ulp of an unknown moves a row by
  // about its floor / c), so 8 floors is the bound either way.
  const State floor =
      64.0 * std::numeric_limits<double>::epsilon() * (L.A.cwiseAbs() * eq.X.cwiseAbs() + L.B.cwiseAbs() * eq.u.cwiseAbs());
  for (int k = 0; k < ix::n; ++k)
    BOOST_CHECK_MESSAGE(std::abs(L.h0(k)) <= 8.0 * floor(k) + 1e-300,
                        what << ": h_" << kStateNames[k] << " = " << L.h0(k) << ", floor " << floor(k));
  // Physics: the rear wheel's spin balance tau_D = F_rx R_r (no lateral load at straight running),
  // to the v_x row's rounding (relative 1e-9 >> 64 eps x the few terms of the row).
  BOOST_CHECK_MESSAGE(std::abs(eq.u(iu::tau_D) - eq.X(ix::F_rx) * p.rear_wheel.radius) <=
                          1e-9 * std::abs(eq.u(iu::tau_D)) + 1e-12,
                      what << ": tau_D != F_rx R_r");
  return eq.residual > 1e-10 ? 1 : 0;
}
}  // namespace

// Scale-aware convergence (docs/model.md sec. 11): a child's bicycle to a 400 kg tourer, linear tyres
// with slip stiffness 5..1e5 per unit load and MF-MC tyres, relaxation lengths 1e-5..1 m, over each
// vehicle's sane speed range: Newton converges everywhere and the linearization is finite.
BOOST_AUTO_TEST_CASE(converges_for_vehicle_family) {
  const VehicleParams& base = test::gsxr1000();
  const double m0 = base.total_mass();
  const std::vector<FamilyMember> family = {{"child's bicycle", 30.0, {10.0, 25.0, 40.0}},
                                            {"gsxr1000", m0, {10.0, 50.0, 130.0, 250.0}},
                                            {"400 kg tourer", 400.0, {10.0, 50.0, 130.0, 200.0}}};
  int solved = 0, beyond_fixed_bound = 0;
  for (const FamilyMember& v : family) {
    const double M = v.total_mass / m0, L = std::cbrt(M);
    const VehicleParams p0 = scaled_vehicle(base, L, M);
    for (double sigma : {1e-5, 1e-3, 0.1, 1.0}) {
      VehicleParams p = p0;
      for (WheelParams* w : {&p.front_wheel, &p.rear_wheel}) w->sigma_x = w->sigma_y = sigma;
      for (double kph : v.speeds_kph) {
        const std::string at = std::string(v.name) + ", sigma " + std::to_string(sigma) + " m, " + std::to_string(kph) + " km/h";
        beyond_fixed_bound += check_member(p, ModelConfig{}, kph, at + ", mfmc");
        ++solved;
        ModelConfig lin;
        lin.tyre_law = TyreLaw::linear;
        for (double C : {5.0, 1e2, 1e4, 1e5}) {
          for (WheelParams* w : {&p.front_wheel, &p.rear_wheel}) w->linear.C_kappa = w->linear.C_beta = C;
          beyond_fixed_bound += check_member(p, lin, kph, at + ", linear C " + std::to_string(C));
          ++solved;
        }
      }
    }
  }
  // 4 relaxation lengths x (3 + 4 + 4) speeds x (1 MF-MC + 4 linear stiffnesses).
  BOOST_CHECK_EQUAL(solved, 4 * 11 * 5);
  // The family reaches the regime the fixed bound could not accept (residual scaled by V, V/R_r
  // and F_rz above 1e-10): the scale-aware criterion is what lets these converge.
  BOOST_TEST_MESSAGE(beyond_fixed_bound << " of " << solved << " accepted above the fixed 1e-10 bound");
  BOOST_CHECK_GT(beyond_fixed_bound, 0);
}

// The failure message names the vehicle file, the speed, the worst row with its floor and a hint.
BOOST_AUTO_TEST_CASE(failure_message_names_file_speed_row_and_floor) {
  VehicleParams p = test::gsxr1000();
  // A rear tyre without longitudinal grip (linear law, C_kappa = 0) cannot balance the drag:
  // J is singular in the rear slip, so Newton's steps are tiny but the residual stays large.
  p.rear_wheel.linear.C_kappa = 0.0;
  ModelConfig cfg;
  cfg.tyre_law = TyreLaw::linear;
  try {
    const Equilibrium eq = straight_running_equilibrium(p, cfg, 200 / 3.6);
    BOOST_ERROR("expected a refusal; got F_rx " << eq.X(ix::F_rx) << ", residual " << eq.residual << ", floor ratio "
                                                << eq.floor_ratio << ", stagnated " << eq.stagnated);
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    BOOST_TEST_MESSAGE(m);
    BOOST_CHECK(m.find(p.source_file) == 0);
    BOOST_CHECK(m.find("200 km/h") != std::string::npos);
    BOOST_CHECK(m.find("rounding floor") != std::string::npos);
    BOOST_CHECK(m.find("worst row d") != std::string::npos);
  }
}
