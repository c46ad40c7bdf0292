// Tests of the output scaling of estimator/src/observer/observability_report.cpp: one very precise
// sensor (a tiny noise density) must not make a sensor set look undetectable. Row scaling of C
// leaves the rank of [A - lambda I; C] unchanged, so the exact verdicts with the shipped noise
// densities and with one density 1e-12 must agree.
#define BOOST_TEST_MODULE observability_scaling_test
#include <boost/test/unit_test.hpp>

#include "moto/estimator/observer/design.hpp"
#include "moto/estimator/units.hpp"
#include "moto/io/sensor_loader.hpp"
#include "vehicles.hpp"

using namespace moto;

BOOST_AUTO_TEST_CASE(tiny_noise_density_keeps_the_verdicts) {
  const SensorSet set = io::load_sensor_set(test::source_path("data/sensors/imu.toml"));
  const obs::ObserverDesign d = obs::design_observer(test::gsxr1000(), ModelConfig{}, set, units::kph_to_mps(80));
  const obs::ObservabilityReport base = obs::analyze_observability(test::gsxr1000(), d.A, d.C, d.R);
  for (Eigen::Index i = 0; i < d.R.rows(); ++i) {
    Eigen::MatrixXd R = d.R;
    R(i, i) = 1e-24;  // noise density 1e-12 on output i
    const obs::ObservabilityReport r = obs::analyze_observability(test::gsxr1000(), d.A, d.C, R);
    const std::string what = "output " + std::to_string(i) + " with noise density 1e-12";
    BOOST_CHECK_MESSAGE(r.detectable == base.detectable, what << ": detectable " << r.detectable);
    BOOST_CHECK_MESSAGE(r.detectable_reduced == base.detectable_reduced, what << ": detectable_reduced");
    BOOST_CHECK_MESSAGE(r.unobservable_states == base.unobservable_states,
                        what << ": unobservable " << obs::state_list(r.unobservable_states) << " vs "
                             << obs::state_list(base.unobservable_states));
    // The scale of a precise output that sees the states (||C_i N|| > 0) is raised to the cap
    // ||C_i N|| / ||N^-1 A N|| (> 1e-12); an output blind at straight running keeps 1e-12.
    const double row = (d.C.row(i) * r.state_scale.asDiagonal()).norm();
    if (row > 0.0) BOOST_CHECK_MESSAGE(r.output_scale(i) > 1e-12, what << ": scale " << r.output_scale(i));
  }
}
