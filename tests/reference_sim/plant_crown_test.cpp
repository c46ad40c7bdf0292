// The matched plant with toroidal tyres (WheelParams::crown_radius r_c; docs/model.md sec. 3, 8.1,
// docs/reference_sim.md "Round tyres"): r_c = 0 is the thin-disc plant bit for bit; with r_c > 0 the
// rear body rolls about the rear crown line, the contact point is on the crown, the slips use the
// wheel's material point there with the lever R_P = (R - r_c) + r_c cos(gamma), and a steady turn
// leans as the Jourdain model's. The cross-check and the power balance with crowns are in
// crosscheck_test and plant_energy_test.
#define BOOST_TEST_MODULE plant_crown_test
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "check_close.hpp"
#include "lean_root.hpp"
#include "moto/estimator/dynamics/model.hpp"  // static_loads
#include "moto/estimator/jourdain.hpp"
#include "moto/io/vehicle_loader.hpp"
#include "moto/estimator/units.hpp"
#include "moto/reference_sim/crosscheck.hpp"
#include "moto/simbody/simulator.hpp"
#include "plant_crown_fingerprint.hpp"
#include "vehicles.hpp"

using moto::test::Tol;
namespace ix = moto::ix;
namespace iq = moto::iq;
namespace iu = moto::iu;

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

/// Both wheels with crown radius r_c [m] on the default data set.
moto::VehicleParams equal_crowns(double r_c) {
  moto::VehicleParams p = moto::test::gsxr1000();
  p.front_wheel.crown_radius = p.rear_wheel.crown_radius = r_c;
  return p;
}

/// State at yaw psi, roll phi, steer delta [rad], all speeds and forces zero.
moto::State pose_state(double psi, double phi, double delta) {
  moto::State X = moto::State::Zero();
  X[ix::psi] = psi;
  X[ix::phi] = phi;
  X[ix::delta] = delta;
  return X;
}

/// [m] lever of the contact point of a wheel about its axle at camber gamma (docs/model.md sec. 8.1).
double lever(const moto::WheelParams& w, double gamma) {
  return (w.radius - w.crown_radius) + w.crown_radius * std::cos(gamma);
}

/// Steady turn of the docs/model.md sec. 14 relation (crown_tyre_test/round_tyres_need_more_lean_in_a_steady_turn):
/// speed V [m/s], a right turn psi_dot = -a_y / V, delta = 0, no wheel spin, the lateral forces carrying
/// m a_y split as the static loads, at roll phi [rad].
moto::State turn_state(const moto::VehicleParams& p, double phi, double V, double a_y) {
  const moto::StaticLoads L = moto::static_loads(p);
  moto::State X = pose_state(0.0, phi, 0.0);
  X[ix::v_x] = V;
  X[ix::psi_dot] = -a_y / V;
  X[ix::F_fy] = -a_y * L.F_fz / p.g;
  X[ix::F_ry] = -a_y * L.F_rz / p.g;
  return X;
}

/// [N m] the plant's roll row of Q_a - Q_r at v_dot = 0 (a steady turn in `body` speeds) at state X:
/// minus Simbody's residual mobility force of the roll Pin with the applied forces of the system and
/// the u_dot that makes v_dot zero (plant.hpp speed map at psi = 0, v_y = 0: x_ddot = 0, y_ddot =
/// psi_dot v_x). No solve with M, so no cond(M) in its round-off.
double plant_roll_residual(const moto::sim::Plant& plant, const moto::State& X) {
  const SimTK::State s = plant.make_state(X);
  plant.system().realize(s, SimTK::Stage::Dynamics);
  const SimTK::SimbodyMatterSubsystem& matter = plant.matter();
  SimTK::Vector udot(s.getNU(), 0.0);
  udot[matter.getMobilizedBody(plant.bodies().carriage).getFirstUIndex(s) + 2] = X[ix::psi_dot] * X[ix::v_x];
  SimTK::Vector residual;
  matter.calcResidualForceIgnoringConstraints(s, plant.system().getMobilityForces(s, SimTK::Stage::Dynamics),
                                              plant.system().getRigidBodyForces(s, SimTK::Stage::Dynamics), udot,
                                              residual);
  return -residual[matter.getMobilizedBody(plant.bodies().rear_body).getFirstUIndex(s)];
}

/// [N m] the Jourdain model's roll row of Q_a - Q_r at the same state (v_dot = 0 in `body` speeds).
double model_roll_residual(const moto::VehicleParams& p, const moto::State& X) {
  const moto::ModelEval<double> e =
      moto::evaluate_model<double>(p, moto::ModelConfig{}, moto::coordinates_of<double>(X, 0.0, 0.0),
                                   X.segment<7>(ix::v0), X.segment<4>(ix::F_fx), moto::Input::Zero().eval());
  return e.Q_a(iq::phi) - e.Q_r(iq::phi);
}

}  // namespace

namespace {

/// The default vehicle file with `crown_radius = 0.0` written before each wheel's radius, through the
/// loader (as crown_tyre_test/explicit_zero_crown_is_the_thin_disc_bit_for_bit does for the model).
moto::VehicleParams zero_crowns_from_the_file() {
  std::ifstream in(moto::test::source_path("data/vehicles/gsxr1000.toml"));
  std::stringstream text;
  text << in.rdbuf();
  std::string with_key = text.str();
  for (const char* r : {"\nradius = 0.282", "\nradius = 0.297"}) {
    const std::size_t at = with_key.find(r);
    BOOST_REQUIRE(at != std::string::npos);
    with_key.insert(at + 1, "crown_radius = 0.0\n");
  }
  return moto::io::load_vehicle_from_string(with_key, "gsxr1000_zero_crown.toml");
}

/// The bit pattern of x: distinguishes -0.0 from +0.0 (and would NaNs), unlike ==.
std::uint64_t bits(double x) {
  std::uint64_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}

}  // namespace

// r_c = 0 gives the thin-disc plant of before round tyres bit for bit: kThinDiscPlant is fingerprint()
// (plant_crown_fingerprint.hpp) computed on the plant of commit 28efd0f, compared by bit pattern. Three
// ways to r_c = 0: the data set without the key, the key written as 0.0 in the file (the loader's path),
// and -0.0 (passes the range check [0, R) and the r_c == 0 branch, whose sign must not reach any result).
// The values belong to this toolchain (g++ 12, x86-64, Debian's Simbody 3.7, glibc's libm, which picks
// FMA variants of some functions from the CPU at run time): another toolchain or a CPU without FMA may
// round differently, and then the table is regenerated from commit 28efd0f (steps in the .inc header).
// After a deliberate change to the thin-disc plant it is regenerated from the new commit instead:
// MOTO_PRINT_FINGERPRINT=<file> writes this tree's table to <file> in the .inc's format.
BOOST_AUTO_TEST_CASE(zero_crown_is_the_thin_disc_plant_bit_for_bit) {
  static const double kThinDiscPlant[] = {
#include "plant_crown_test_thin_disc.inc"
  };
  const std::size_t n = sizeof(kThinDiscPlant) / sizeof(kThinDiscPlant[0]);
  if (moto::test::print_fingerprint_if_asked()) {
    BOOST_TEST_MESSAGE("fingerprint written to " << std::getenv("MOTO_PRINT_FINGERPRINT") << "; nothing compared");
    return;
  }
  const moto::VehicleParams from_file = zero_crowns_from_the_file();
  BOOST_REQUIRE(from_file.front_wheel.crown_radius == 0.0 && from_file.rear_wheel.crown_radius == 0.0);
  moto::VehicleParams minus_zero = moto::test::gsxr1000();
  minus_zero.front_wheel.crown_radius = minus_zero.rear_wheel.crown_radius = -0.0;
  BOOST_REQUIRE(std::signbit(minus_zero.rear_wheel.crown_radius));
  const struct {
    const char* what;
    const moto::VehicleParams* p;
  } zeros[] = {{"no key", &moto::test::gsxr1000()}, {"crown_radius = 0.0 in the file", &from_file}, {"-0.0", &minus_zero}};
  for (const auto& z : zeros) {
    const std::vector<double> f = moto::test::fingerprint(*z.p);
    BOOST_REQUIRE_EQUAL(f.size(), n);
    for (std::size_t i = 0; i < n; ++i)
      BOOST_TEST(bits(f[i]) == bits(kThinDiscPlant[i]),
                 z.what << ", entry " << i << ": " << std::hexfloat << f[i] << " != " << kThinDiscPlant[i]);
  }
  // Not vacuous: the round tyres change it.
  const std::vector<double> round = moto::test::fingerprint(moto::test::gsxr1000_round());
  std::size_t differ = 0;
  for (std::size_t i = 0; i < n; ++i) differ += bits(round[i]) != bits(kThinDiscPlant[i]);
  BOOST_TEST(differ > n / 2);
}

// docs/model.md sec. 3: the rear body rolls about the rear crown line K = p_OV + r_c,r z, so G_r sits at
// (0, -(h - r_c,r) sin(phi), r_c,r + (h - r_c,r) cos(phi)) in V, and the rear contact stays at
// p_OV + R_OV (-l_r, 0, 0) on the ground at any roll and steer. At delta = 0 the front contact (0.06 m
// crown against the rear's 0.09 m) is (r_c,r - r_c,f)(1 - cos(phi)) higher and (r_c,r - r_c,f) sin(phi)
// further out than the thin disc's e_0 (cos(phi), -sin(phi)), e_0 the upright thin-disc height
// (docs/model.md sec. 14, "Toroidal tyres of unequal crowns"). Positions are sums of a few products
// of lengths <= 4 m: 1e-14 m.
BOOST_AUTO_TEST_CASE(rear_body_rolls_about_the_crown_line_and_the_rear_contact_stays_on_the_ground) {
  const moto::VehicleParams& p = moto::test::gsxr1000_round();
  const moto::sim::Plant plant(p);
  const double r_cr = p.rear_wheel.crown_radius, dr = r_cr - p.front_wheel.crown_radius;
  const double e_0 = (p.a + p.c) * std::sin(p.eps) - p.s * std::cos(p.eps) - p.front_wheel.radius;
  const double x = 3.0, y = -2.0, tol = 1e-14;
  const SimTK::MobilizedBody& rear = plant.matter().getMobilizedBody(plant.bodies().rear_body);
  double front_float_45 = 0.0;
  for (double psi : {0.0, 0.7}) {
    const double cp = std::cos(psi), sp = std::sin(psi);
    // V axes -> ground: p_OV + R_OV r
    auto in_O = [&](double rx, double ry, double rz) { return SimTK::Vec3(x + cp * rx - sp * ry, y + sp * rx + cp * ry, rz); };
    for (int i = -3; i <= 3; ++i) {
      const double phi = 15.0 * i * moto::units::kDeg;
      for (double delta_deg : {-20.0, 0.0, 20.0}) {
        const SimTK::State s = plant.make_state(pose_state(psi, phi, delta_deg * moto::units::kDeg), moto::Input::Zero(),
                                                moto::sim::PlantPose{x, y, 0.0, 0.0});
        const auto c = plant.contacts(s);
        const std::string at = " at phi " + std::to_string(15 * i) + " deg, delta " + std::to_string(delta_deg) + " deg";
        const SimTK::Vec3 P_r = in_O(-p.l_r, 0.0, 0.0);
        for (int a = 0; a < 3; ++a) MOTO_CHECK_CLOSE(c[1].p_OP_O[a], P_r[a], (Tol{0, tol}), "rear contact " + std::to_string(a) + at);
        const SimTK::Vec3 G = rear.findStationLocationInGround(s, SimTK::Vec3(0, 0, p.h));
        const SimTK::Vec3 G_ref = in_O(0.0, -(p.h - r_cr) * std::sin(phi), r_cr + (p.h - r_cr) * std::cos(phi));
        for (int a = 0; a < 3; ++a) MOTO_CHECK_CLOSE(G[a], G_ref[a], (Tol{0, tol}), "G_r " + std::to_string(a) + at);
        MOTO_CHECK_CLOSE(c[1].gamma, -phi, (Tol{0, 1e-15}), "rear camber" + at);
        MOTO_CHECK_CLOSE(c[1].R_P, lever(p.rear_wheel, phi), (Tol{0, 1e-15}), "rear lever R_P" + at);
        if (delta_deg != 0.0) continue;
        const double y_P_V = -sp * (c[0].p_OP_O[0] - x) + cp * (c[0].p_OP_O[1] - y);  // front contact, y in V
        MOTO_CHECK_CLOSE(c[0].p_OP_O[2], e_0 * std::cos(phi) + dr * (1.0 - std::cos(phi)), (Tol{0, tol}), "front height" + at);
        MOTO_CHECK_CLOSE(y_P_V, (dr - e_0) * std::sin(phi), (Tol{0, tol}), "front lateral offset" + at);
        if (i == 3) front_float_45 = c[0].p_OP_O[2];
      }
    }
  }
  BOOST_TEST_MESSAGE("front contact at 45 deg, delta 0: " << front_float_45 * 1e3 << " mm above the ground");
}

// docs/model.md sec. 8.3: a free-rolling wheel at camber gamma spins at V / R_P. Rolling straight at lean
// phi (delta = 0, no rates) both contacts move at v_x along t, so spins V / R_P give kappa = 0, and the
// thin disc's V / R gives kappa = R_P / R - 1 on the round tyre; the thin-disc plant given the round
// tyre's spins reads R / R_P - 1 (docs/model.md sec. 8.3: 5.6 % front, 8.1 % rear at 41.2 deg). kappa is
// two products and a quotient: 10 eps.
BOOST_AUTO_TEST_CASE(free_rolling_wheel_at_lean_turns_at_V_over_R_P) {
  const moto::VehicleParams& p = moto::test::gsxr1000_round();
  const moto::sim::Plant plant(p), thin(moto::test::gsxr1000());
  const double V = 20.0;
  for (double phi_deg : {-41.2, -20.0, 0.0, 10.0, 41.2}) {
    const double phi = phi_deg * moto::units::kDeg;
    moto::State X = pose_state(0.0, phi, 0.0);
    X[ix::v_x] = V;
    const double R_Pf = lever(p.front_wheel, phi), R_Pr = lever(p.rear_wheel, phi);
    const std::string at = " at " + std::to_string(phi_deg) + " deg";
    X[ix::thf_dot] = V / R_Pf;
    X[ix::thr_dot] = V / R_Pr;
    const auto c = plant.contacts(plant.make_state(X));
    MOTO_CHECK_CLOSE(c[0].kappa, 0.0, (Tol{0, 10 * kEps}), "front kappa at V / R_P" + at);
    MOTO_CHECK_CLOSE(c[1].kappa, 0.0, (Tol{0, 10 * kEps}), "rear kappa at V / R_P" + at);
    const auto t = thin.contacts(thin.make_state(X));
    MOTO_CHECK_CLOSE(t[0].kappa, p.front_wheel.radius / R_Pf - 1.0, (Tol{0, 10 * kEps}), "thin disc, front" + at);
    MOTO_CHECK_CLOSE(t[1].kappa, p.rear_wheel.radius / R_Pr - 1.0, (Tol{0, 10 * kEps}), "thin disc, rear" + at);
    if (phi_deg == 41.2) BOOST_TEST_MESSAGE("thin disc on the round tyre's spin at 41.2 deg: kappa_f " << t[0].kappa
                                             << ", kappa_r " << t[1].kappa);
    X[ix::thf_dot] = V / p.front_wheel.radius;
    X[ix::thr_dot] = V / p.rear_wheel.radius;
    const auto d = plant.contacts(plant.make_state(X));
    MOTO_CHECK_CLOSE(d[0].kappa, R_Pf / p.front_wheel.radius - 1.0, (Tol{0, 10 * kEps}), "front kappa at V / R" + at);
    MOTO_CHECK_CLOSE(d[1].kappa, R_Pr / p.rear_wheel.radius - 1.0, (Tol{0, 10 * kEps}), "rear kappa at V / R" + at);
  }
}

// docs/model.md sec. 8.1: the slips are those of the wheel's material point at P: its velocity (a wheel
// station, Simbody's own) is -kappa V_ref along t and -beta V_ref along n (|V_cx| >= 5 m/s > v_min in
// these cases), and at the rear, where P stays on the ground, 0 vertically. So the contact force does
// work only through the slip (the power balance is plant_energy_test). Random cross-check states,
// round tyres. Bound: the speeds (<= 1e2 m/s) through a few products, 1e-12 m/s, plus the wheel station
// at P found from its ground point |p| <= |x| + |y| + 2 m (x, y up to 1 km in these cases) to ~4 eps |p|,
// which the wheel's spin (|w| <= |Omega| + 5 rad/s with the carriers' rates) turns into 4 eps |p| |w|.
BOOST_AUTO_TEST_CASE(material_velocity_at_the_crown_contact_is_the_slip_velocity) {
  const moto::VehicleParams& p = moto::test::gsxr1000_round();
  const moto::sim::Plant plant(p);
  const moto::sim::PlantBodies& B = plant.bodies();
  std::mt19937_64 rng(31);
  double worst = 0.0;  // along t, of the bound
  for (int n = 0; n < 50; ++n) {
    const moto::sim::RandomCase rc = moto::sim::random_case(rng, p, plant.static_loads().F_fz, plant.static_loads().F_rz);
    const SimTK::State s = plant.make_state(rc.X, rc.u, moto::sim::PlantPose{rc.x, rc.y, rc.theta_f, rc.theta_r});
    const auto c = plant.contacts(s);
    for (int k = 0; k < 2; ++k) {
      const SimTK::MobilizedBody& w = plant.matter().getMobilizedBody(k == 0 ? B.front_wheel : B.rear_wheel);
      const SimTK::Vec3 v_OP_O = w.findStationVelocityInGround(s, w.findStationAtGroundPoint(s, c[k].p_OP_O));
      const std::string at = (k == 0 ? " front, case " : " rear, case ") + std::to_string(n);
      BOOST_REQUIRE(std::abs(c[k].V_cx) > 1.0);
      const double tol = 1e-12 + 4 * kEps * (std::abs(rc.x) + std::abs(rc.y) + 2.0) * (std::abs(c[k].Omega) + 5.0);
      MOTO_CHECK_CLOSE(SimTK::dot(v_OP_O, c[k].t_O), -c[k].kappa * c[k].V_ref, (Tol{0, tol}), "along t" + at);
      MOTO_CHECK_CLOSE(SimTK::dot(v_OP_O, c[k].n_O), -c[k].beta * c[k].V_ref, (Tol{0, tol}), "along n" + at);
      if (k == 1) MOTO_CHECK_CLOSE(v_OP_O[2], 0.0, (Tol{0, tol}), "vertical" + at);
      worst = std::max(worst, std::abs(SimTK::dot(v_OP_O, c[k].t_O) + c[k].kappa * c[k].V_ref) / tol);
    }
  }
  BOOST_TEST_MESSAGE("material velocity along t against -kappa V_ref: worst " << worst << " of the bound");
}

// A steady turn (the roll balance of docs/model.md sec. 14 and crown_tyre_test/round_tyres_need_more_lean_in_a_steady_turn):
// the plant's roll row of Q_a - Q_r at v_dot = 0 vanishes at the Jourdain model's lean, thin discs, equal
// 0.09 m crowns and the realistic plant's 0.06 / 0.09 m, at 0.3 and 0.7 g, 60 m/s. Round tyres lean more
// than thin discs by what the model gives (6.46 deg at 0.7 g with equal 0.09 m crowns). Bound: each side's
// residual is a sum of O(100) products of terms <= Q_s = m g (l_f + l_r + h), exact to 100 eps Q_s, which
// moves the root by 100 eps Q_s / |df/dphi| (the slope measured on the plant by a central difference,
// only its size matters); plus the two bisections' 1e-13 rad.
BOOST_AUTO_TEST_CASE(steady_turn_leans_as_the_model_with_round_tyres) {
  const double V = 60.0;
  for (double a_g : {0.3, 0.7}) {
    double lean[3];
    int k = 0;
    for (const moto::VehicleParams& p : {equal_crowns(0.0), equal_crowns(0.09), moto::test::gsxr1000_round()}) {
      const double a_y = a_g * p.g;
      const moto::sim::Plant plant(p);
      const double phi_sim = moto::test::lean_root([&](double phi) { return plant_roll_residual(plant, turn_state(p, phi, V, a_y)); });
      const double phi_jou = moto::test::lean_root([&](double phi) { return model_roll_residual(p, turn_state(p, phi, V, a_y)); });
      const double h = 1e-6;
      const double slope = (plant_roll_residual(plant, turn_state(p, phi_sim + h, V, a_y)) -
                            plant_roll_residual(plant, turn_state(p, phi_sim - h, V, a_y))) / (2 * h);
      const double Q_s = plant.static_loads().m * p.g * (p.l_f + p.l_r + p.h);
      const double tol = 2e-13 + 2 * 100 * kEps * Q_s / std::abs(slope);
      const std::string which = std::to_string(a_g) + " g, r_c " + std::to_string(p.front_wheel.crown_radius) + " / " +
                                std::to_string(p.rear_wheel.crown_radius) + " m";
      MOTO_CHECK_CLOSE(phi_sim, phi_jou, (Tol{0, tol}), "plant lean against the model's at " + which);
      BOOST_TEST_MESSAGE(which << ": plant " << phi_sim / moto::units::kDeg << " deg, model " << phi_jou / moto::units::kDeg
                               << " deg, difference " << (phi_sim - phi_jou) << " rad (bound " << tol << ")");
      lean[k++] = phi_sim;
    }
    BOOST_TEST(lean[1] > lean[0] + 1.0 * moto::units::kDeg);  // round tyres lean more, by degrees
    BOOST_TEST_MESSAGE(a_g << " g on the plant: equal 0.09 m crowns minus thin discs " << (lean[1] - lean[0]) / moto::units::kDeg
                           << " deg; 0.06 / 0.09 minus equal 0.09: " << (lean[2] - lean[1]) / moto::units::kDeg << " deg");
  }
}
