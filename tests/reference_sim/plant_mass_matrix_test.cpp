// Mass matrix of the plant in `body` speeds (docs/model.md sec. 2) and mirror symmetry of its accelerations.
#define BOOST_TEST_MODULE plant_mass_matrix_test
#include <boost/test/unit_test.hpp>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>
#include <random>

#include "check_close.hpp"
#include "moto/reference_sim/crosscheck.hpp"
#include "moto/simbody/plant.hpp"
#include "vehicles.hpp"

using moto::test::Tol;
namespace ix = moto::ix;
namespace iu = moto::iu;

namespace {
constexpr double kEps = std::numeric_limits<double>::epsilon();

struct Fixture {
  const moto::VehicleParams& p = moto::test::gsxr1000();
  moto::sim::Plant plant{p};
  std::mt19937_64 rng{424242};
  moto::sim::RandomCase draw() {
    return moto::sim::random_case(rng, p, plant.static_loads().F_fz, plant.static_loads().F_rz);
  }
  SimTK::State state_of(const moto::sim::RandomCase& c) const {
    return plant.make_state(c.X, c.u, moto::sim::PlantPose{c.x, c.y, c.theta_f, c.theta_r});
  }
};

/// Mirror image in the x-z plane of O: lateral quantities and the steering torque change sign.
moto::sim::RandomCase mirror(const moto::sim::RandomCase& c) {
  moto::sim::RandomCase m = c;
  for (int i : {ix::psi, ix::phi, ix::delta, ix::v_y, ix::psi_dot, ix::phi_dot, ix::delta_dot, ix::F_fy, ix::F_ry})
    m.X[i] = -c.X[i];
  m.u[iu::tau] = -c.u[iu::tau];
  m.y = -c.y;
  return m;
}
}  // namespace

BOOST_FIXTURE_TEST_SUITE(mass_matrix, Fixture)

// Symmetric, positive definite, 0.5 v^T M v equals Simbody's own kinetic energy, independent of
// heading, position and wheel angles (docs/model.md sec. 2: M depends on (phi, delta) only in `body` speeds).
BOOST_AUTO_TEST_CASE(symmetric_positive_definite_energy_consistent) {
  for (int n = 0; n < 50; ++n) {
    const moto::sim::RandomCase c = draw();
    const SimTK::State s = state_of(c);
    const moto::Mat7<double> M = plant.mass_matrix(s);
    const double Mmax = M.cwiseAbs().maxCoeff();
    // Simbody's calcM is symmetric by construction up to the round-off of its O(n) sweeps; T^T M T
    // adds two rotations: a few eps of the largest entry (303 kg).
    BOOST_TEST((M - M.transpose()).cwiseAbs().maxCoeff() <= 10 * kEps * Mmax);
    const Eigen::SelfAdjointEigenSolver<moto::Mat7<double>> eig(0.5 * (M + M.transpose()));
    BOOST_TEST(eig.eigenvalues()(0) > 0.1);  // smallest: wheel spin ~ J = 0.484 kg m^2 class
    BOOST_TEST(Eigen::LLT<moto::Mat7<double>>(M).info() == Eigen::Success);
    const moto::Vec7<double> v = c.X.segment<7>(ix::v0);
    const double T = 0.5 * v.dot(M * v);
    // Energy ~ 0.5 m v^2 ~ 1e5..7e5 J; both sides are O(50)-term sums: 100 eps relative.
    MOTO_CHECK_CLOSE(T, plant.kinetic_energy(s), (Tol{100 * kEps, 0}), "0.5 v^T M v vs Simbody KE");
    // Heading, position and wheel angles do not change M (rotation/translation invariance).
    moto::sim::RandomCase c2 = c;
    c2.X[ix::psi] += 1.234;
    c2.x += 50;
    c2.y -= 70;
    c2.theta_f += 2.0;
    c2.theta_r -= 1.0;
    const moto::Mat7<double> M2 = plant.mass_matrix(state_of(c2));
    BOOST_TEST((M2 - M).cwiseAbs().maxCoeff() <= 100 * kEps * Mmax);
  }
}

// The speed map of plant.hpp: u_s = T v with T orthogonal, and the state round trip X -> Simbody -> X.
BOOST_AUTO_TEST_CASE(speed_map_and_round_trip) {
  const moto::sim::RandomCase c = draw();
  const SimTK::State s = state_of(c);
  const Eigen::Matrix<double, 7, 7> T = plant.speed_map(s);
  BOOST_TEST((T.transpose() * T - Eigen::Matrix<double, 7, 7>::Identity()).cwiseAbs().maxCoeff() <= 4 * kEps);
  Eigen::Matrix<double, 7, 1> u_s;
  for (int i = 0; i < 7; ++i) u_s[i] = s.getU()[i];
  const moto::Vec7<double> v = c.X.segment<7>(ix::v0);
  BOOST_TEST((T * v - u_s).cwiseAbs().maxCoeff() <= 4 * kEps * v.cwiseAbs().maxCoeff());
  const moto::State X = plant.get_X(s);
  // v_x, v_y pass through a rotation and back: exact to a few eps of the speed |v|.
  const double speed = std::hypot(c.X[ix::v_x], c.X[ix::v_y]);
  for (int i = 0; i < ix::n; ++i) {
    const double abs_tol = (i == ix::v_x || i == ix::v_y) ? 4 * kEps * speed : 0.0;
    MOTO_CHECK_CLOSE(X[i], c.X[i], (Tol{4 * kEps, abs_tol}), std::string("round trip ") + moto::kStateNames[i]);
  }
  const moto::Input u = plant.get_inputs(s);
  for (int i = 0; i < iu::n; ++i) BOOST_TEST(u[i] == c.u[i]);
}

// Mirror symmetry (the machine is symmetric about its x-z plane: no I_xy, I_yz): mirrored state and
// inputs give mirrored accelerations and tyre rates. The tyre data are not quite symmetric: the
// combined-slip factor Gy of docs/model.md sec. 8.4 has the horizontal shift rby3 = -0.05914 (beta - rby3), the
// only odd term of the law, so the tyre-rate part uses a copy of the data with rby3 = 0 (the
// accelerations use the relaxed forces, which are states, and are checked with the real data). Both evaluations run the same code on
// sign-flipped data, so they differ by round-off only; measured in the mass metric of the
// cross-check (floor sqrt(m) g) the bound is cond(M) (< 1e3) x 100 eps ~ 2e-11, taken as 1e-10.
BOOST_AUTO_TEST_CASE(mirror_symmetry_of_accelerations) {
  moto::VehicleParams p_sym = p;
  p_sym.front_wheel.mfmc.rby3 = 0.0;
  p_sym.rear_wheel.mfmc.rby3 = 0.0;
  const moto::sim::Plant plant_sym(p_sym);
  const double a_floor = std::sqrt(plant.static_loads().m) * p.g;
  for (int n = 0; n < 50; ++n) {
    const moto::sim::RandomCase c = draw();
    const moto::sim::RandomCase m = mirror(c);
    const SimTK::State s = state_of(c), sm = state_of(m);
    const moto::State a = plant.x_dot(s), b = plant.x_dot(sm);
    const moto::Mat7<double> M = plant.mass_matrix(s);
    moto::State expected = a;
    for (int i : {ix::psi, ix::phi, ix::delta, ix::v_y, ix::psi_dot, ix::phi_dot, ix::delta_dot, ix::F_fy, ix::F_ry})
      expected[i] = -a[i];
    const Eigen::Matrix<double, 7, 1> d = M.diagonal().cwiseSqrt();
    const double den = d.cwiseProduct(a.segment<7>(ix::v0)).cwiseAbs().maxCoeff() + a_floor;
    for (int i = 0; i < 7; ++i)
      BOOST_TEST(d[i] * std::abs(b[ix::v0 + i] - expected[ix::v0 + i]) / den <= 1e-10,
                 "mirror " << moto::kStateNames[ix::v0 + i] << ": " << b[ix::v0 + i] << " vs " << expected[ix::v0 + i]);
    // Tyre rates: same norm and floor as the cross-check; round-off only, so the same 1e-10.
    const moto::State as = plant_sym.x_dot(plant_sym.make_state(c.X, c.u)),
                      bs = plant_sym.x_dot(plant_sym.make_state(m.X, m.u));
    const double F_floor = std::min(plant.static_loads().F_fz, plant.static_loads().F_rz) * 1.0 / 0.2;
    const double Fden = as.segment<4>(ix::F_fx).cwiseAbs().maxCoeff() + F_floor;
    for (int i = ix::F_fx; i < ix::n; ++i) {
      const double sign = (i == ix::F_fy || i == ix::F_ry) ? -1.0 : 1.0;
      BOOST_TEST(std::abs(bs[i] - sign * as[i]) / Fden <= 1e-10,
                 "mirror " << moto::kStateNames[i] << ": " << bs[i] << " vs " << sign * as[i]);
    }
    // Mass matrix: lateral rows/columns flip sign pairwise.
    const moto::Mat7<double> Mm = plant.mass_matrix(sm);
    const double sgn[7] = {1, -1, -1, -1, -1, 1, 1};  // v_x, v_y, psi_dot, phi_dot, delta_dot, thf, thr
    for (int i = 0; i < 7; ++i)
      for (int j = 0; j < 7; ++j)
        BOOST_TEST(std::abs(Mm(i, j) - sgn[i] * sgn[j] * M(i, j)) <= 100 * kEps * d[i] * d[j]);
  }
}

BOOST_AUTO_TEST_SUITE_END()
