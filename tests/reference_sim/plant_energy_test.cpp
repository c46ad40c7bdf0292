// Power balance of the plant: d/dt (KE + PE) equals the power of the non-gravity applied forces
// (tyre forces at the contact points' material velocities on the wheels, the rolling-resistance
// moments times the wheels' angular velocities about their axles, drag at G_r, the three joint
// torques times their relative rates). Ideal joints and the massless carriage do no work. On the
// data set (f_r = 0), with f_r = 0.015 (docs/model.md sec. 8.6, rolling resistance), with round tyres
// (crowns 0.06 / 0.09 m, docs/model.md sec. 3, 8.1: the forces at the crown contact point, the rear body
// rolling about the rear crown line) and with both (the moments' lever R where R_P != R).
// The left side is built from Simbody's body accelerations, independently of the force elements'
// bookkeeping, so this checks where and how the forces are applied.
#define BOOST_TEST_MODULE plant_energy_test
#include <boost/test/data/test_case.hpp>
#include <boost/test/unit_test.hpp>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "moto/reference_sim/crosscheck.hpp"
#include "moto/simbody/plant.hpp"
#include "vehicles.hpp"

namespace ix = moto::ix;

BOOST_DATA_TEST_CASE(power_balance_at_random_states, boost::unit_test::data::make({0, 1, 2, 3}), vehicle) {
  constexpr double kEps = std::numeric_limits<double>::epsilon();
  const bool rolling = vehicle == 1 || vehicle == 3;
  const moto::VehicleParams& p = vehicle == 0   ? moto::test::gsxr1000()
                                 : vehicle == 1 ? moto::test::gsxr1000_rolling()
                                 : vehicle == 2 ? moto::test::gsxr1000_round()
                                                : moto::test::gsxr1000_round_rolling();
  const moto::sim::Plant plant(p);
  const SimTK::SimbodyMatterSubsystem& matter = plant.matter();
  const moto::sim::PlantBodies& B = plant.bodies();
  std::mt19937_64 rng(99);
  double worst_ratio = 0.0;
  for (int n = 0; n < 100; ++n) {
    const moto::sim::RandomCase c = moto::sim::random_case(rng, p, plant.static_loads().F_fz, plant.static_loads().F_rz);
    const SimTK::State s = plant.make_state(c.X, c.u, moto::sim::PlantPose{c.x, c.y, c.theta_f, c.theta_r});
    plant.system().realize(s, SimTK::Stage::Acceleration);

    // d/dt(KE + PE) = sum_i m_i v_i.(a_i + g z) + w_i.(I_i alpha_i)  (d/dt 0.5 w.I w = w.I alpha
    // for I rotating with the body, since w.(w x I w) = 0). Collect |terms| for the round-off scale.
    double dE = 0.0, dE_scale = 0.0;
    for (SimTK::MobilizedBodyIndex i : {B.rear_body, B.rear_wheel, B.front_assembly, B.front_wheel}) {
      const SimTK::MobilizedBody& b = matter.getMobilizedBody(i);
      const double m = b.getBodyMass(s);
      const SimTK::Vec3 com = b.getBodyMassCenterStation(s);
      const SimTK::Vec3 v = b.findStationVelocityInGround(s, com);
      const SimTK::Vec3 a = b.findStationAccelerationInGround(s, com);
      const SimTK::Rotation& R = b.getBodyRotation(s);
      const SimTK::Inertia I_G = b.getBodyMassProperties(s).calcCentralInertia().reexpress(~R);
      const SimTK::Vec3 w = b.getBodyAngularVelocity(s), al = b.getBodyAngularAcceleration(s);
      const double trans = m * SimTK::dot(v, a + SimTK::Vec3(0, 0, p.g));
      const double rot = SimTK::dot(w, I_G * al);
      dE += trans + rot;
      dE_scale += std::abs(m * SimTK::dot(v, a)) + std::abs(m * p.g * v[2]) + std::abs(rot);
    }

    // Power of the applied non-gravity forces.
    double P = 0.0, P_scale = 0.0, P_wrong = 0.0, P_roll = 0.0;
    const auto contacts = plant.contacts(s);
    const SimTK::MobilizedBodyIndex wheels[2] = {B.front_wheel, B.rear_wheel};
    for (int k = 0; k < 2; ++k) {
      const SimTK::MobilizedBody& w = matter.getMobilizedBody(wheels[k]);
      const SimTK::Vec3 v_P = w.findStationVelocityInGround(s, w.findStationAtGroundPoint(s, contacts[k].p_OP_O));
      const double pk = SimTK::dot(contacts[k].F_O, v_P);
      P += pk;
      P_scale += contacts[k].F_O.norm() * v_P.norm();
      P_wrong += SimTK::dot(contacts[k].F_O, contacts[k].V_c_O);  // at the carrier's point: wrong
      // Rolling resistance recomputed from its law (not read from the element): -f_r F_z R tanh(Omega R / v_s)
      // about k_w, times the wheel's absolute angular velocity about k_w.
      const moto::WheelParams& wp = k == 0 ? p.front_wheel : p.rear_wheel;
      const double M = -wp.rolling_resistance * contacts[k].Fz * wp.radius *
                       std::tanh(contacts[k].Omega * wp.radius / wp.rolling_sign_speed);
      const double pm = M * SimTK::dot(contacts[k].k_w_O, w.getBodyAngularVelocity(s));
      P += pm;
      P_roll += pm;
      P_wrong += pm;
      P_scale += std::abs(pm);
    }
    const moto::sim::ActuatorSample act = plant.actuators(s);
    const SimTK::MobilizedBody& rb = matter.getMobilizedBody(B.rear_body);
    const double p_drag = SimTK::dot(act.F_drag_O, rb.findStationVelocityInGround(s, SimTK::Vec3(0, 0, p.h)));
    const double p_steer = act.steer_torque * c.X[ix::delta_dot];
    const double p_rear = act.rear_torque * c.X[ix::thr_dot];
    const double p_front = act.front_torque * c.X[ix::thf_dot];
    P += p_drag + p_steer + p_rear + p_front;
    P_wrong += p_drag + p_steer + p_rear + p_front;
    P_scale += std::abs(p_drag) + std::abs(p_steer) + std::abs(p_rear) + std::abs(p_front);

    // Bound: the accelerations solve M udot = f with relative error <= cond(M) x 100 eps (O(100)
    // flops per entry of f); every power term inherits that, relative to the sum of |terms|.
    const Eigen::SelfAdjointEigenSolver<moto::Mat7<double>> eig(plant.mass_matrix(s));
    const double cond = eig.eigenvalues()(6) / eig.eigenvalues()(0);
    const double bound = cond * 100 * kEps * (dE_scale + P_scale);
    BOOST_TEST(std::abs(dE - P) <= bound, "case " << n << ": dE/dt " << dE << " W, power " << P << " W, diff "
                                                  << dE - P << " > bound " << bound);
    worst_ratio = std::max(worst_ratio, std::abs(dE - P) / bound);
    // Negative control: forces applied at the carrier's material point would miss the slip power
    // F_x (Omega R_P - V_cx) of each tyre, which is far above the bound for these slips.
    BOOST_TEST(std::abs(dE - P_wrong) > 10 * bound);
    // With f_r on, the moments do work far above the bound (f_r F_z |Omega R| ~ 1e2..1e3 W): leaving them
    // out (the former contact-force convention dissipates only through the slip) would fail the balance.
    if (rolling) BOOST_TEST(std::abs(P_roll) > 10 * bound);
  }
  BOOST_TEST_MESSAGE("worst |dE/dt - P| / bound = " << worst_ratio);
}
