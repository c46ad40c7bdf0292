// Tests of estimator/src/state_scales.cpp: the nominal scales at a speed, against the values they
// are defined from (docs/model.md sec. 7 static loads, Table 1 radii).
#define BOOST_TEST_MODULE state_scales_test
#include <boost/test/unit_test.hpp>

#include "check_close.hpp"
#include "moto/estimator/jourdain.hpp"
#include "moto/estimator/state_scales.hpp"
#include "moto/estimator/units.hpp"
#include "vehicles.hpp"

using namespace moto;
using moto::test::Tol;

BOOST_AUTO_TEST_CASE(scales_at_80_kph) {
  const VehicleParams& p = test::gsxr1000();
  const double V = units::kph_to_mps(80.0);
  const State s = nominal_scales(p, V);
  const Tol exact{1e-15, 0.0};
  MOTO_CHECK_CLOSE(s(ix::phi), 1.0, exact, "angle scale [rad]");
  MOTO_CHECK_CLOSE(s(ix::v_x), V, exact, "speed scale");
  MOTO_CHECK_CLOSE(s(ix::phi_dot), V / 1.0, exact, "rate scale [1/s]");
  MOTO_CHECK_CLOSE(s(ix::thr_dot), V / 0.297, exact, "rear spin scale (R_r = 0.297 m, Table 1)");
  MOTO_CHECK_CLOSE(s(ix::thf_dot), V / 0.282, exact, "front spin scale (R_f = 0.282 m, Table 1)");
  MOTO_CHECK_CLOSE(s(ix::F_fx), 1494.3, (Tol{0.0, 0.05}), "front force scale = static load (docs/model.md sec. 7: 1494.3 N)");
  MOTO_CHECK_CLOSE(s(ix::F_ry), 1478.1, (Tol{0.0, 0.05}), "rear force scale = static load (docs/model.md sec. 7: 1478.1 N)");
  BOOST_CHECK_THROW(nominal_scales(p, 0.0), std::invalid_argument);
}
