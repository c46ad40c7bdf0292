// moto::io::load_weights (estimator/io/src/weights_loader.cpp): data/weights/default.toml, overrides
// and refusals.
#define BOOST_TEST_MODULE weights_loader
#include <boost/test/unit_test.hpp>

#include "check_close.hpp"
#include "moto/estimator/observer/weights.hpp"
#include "moto/io/sensor_loader.hpp"
#include "moto/io/vehicle_loader.hpp"
#include "moto/io/weights_loader.hpp"
#include "test_paths.hpp"

using namespace moto;
using moto::test::Tol;

BOOST_AUTO_TEST_CASE(default_weights_file_is_the_reference) {
  const obs::DesignWeights w = io::load_weights(test::source_path("data/weights/default.toml"));
  BOOST_CHECK_EQUAL(w.name, "default");
  BOOST_CHECK(w.q == State::Ones());
  BOOST_CHECK_EQUAL(w.r_scale, 1.0);
  BOOST_CHECK(w.r_override.empty());
  const SensorSet paper = io::load_sensor_set(test::source_path("data/sensors/paper.toml"));
  const Eigen::MatrixXd R = obs::measurement_weights(w, paper);
  for (int i = 0; i < paper.size(); ++i)
    MOTO_CHECK_CLOSE(R(i, i), paper.channels[i].noise_density * paper.channels[i].noise_density, Tol{1e-15, 0.0},
                     "R = diag(noise_density^2)");
}

BOOST_AUTO_TEST_CASE(weights_file_overrides_and_refusals) {
  const obs::DesignWeights w = io::load_weights_from_string(
      "[weights]\nname = \"speedy\"\n[process]\ndefault = 2.0\nv_x = 10.0\n[measurement]\nscale = 0.5\npsi_dot = 1e-7\n",
      "w.toml");
  BOOST_CHECK_EQUAL(w.q(ix::v_x), 10.0);
  BOOST_CHECK_EQUAL(w.q(ix::phi), 2.0);
  BOOST_CHECK_EQUAL(w.r_scale, 0.5);
  BOOST_REQUIRE_EQUAL(w.r_override.size(), 1u);
  BOOST_CHECK(w.r_override[0].first == Channel::psi_dot);
  const SensorSet paper = io::load_sensor_set(test::source_path("data/sensors/paper.toml"));
  const Eigen::MatrixXd R = obs::measurement_weights(w, paper);
  BOOST_CHECK_EQUAL(R(2, 2), 1e-7);
  MOTO_CHECK_CLOSE(R(0, 0), 0.5 * 0.01 * 0.01, Tol{1e-15, 0.0}, "scaled default");
  auto refuse = [](const std::string& text, const std::string& key) {
    bool thrown = false;
    try {
      io::load_weights_from_string(text, "w.toml");
    } catch (const InputError& e) {
      thrown = true;
      BOOST_CHECK_MESSAGE(e.key() == key, "key '" << e.key() << "' expected '" << key << "': " << e.what());
    }
    BOOST_CHECK_MESSAGE(thrown, "not refused: " << key);
  };
  refuse("[weights]\nname = \"x\"\n[process]\nv_xx = 1.0\n", "process.v_xx");
  refuse("[weights]\nname = \"x\"\n[process]\nphi = -1.0\n", "process.phi");
  refuse("[weights]\nname = \"x\"\n[measurement]\nyaw_acc = 1.0\n", "measurement.yaw_acc");
  refuse("[weights]\nname = \"x\"\n[measurement]\npsi_dot = 0.0\n", "measurement.psi_dot");
  // [model] load_transfer: default off, true read, a wrong type and an unknown key refused.
  BOOST_TEST(!w.load_transfer);
  BOOST_TEST(io::load_weights_from_string("[weights]\nname = \"x\"\n[model]\nload_transfer = true\n", "w.toml")
                 .load_transfer);
  BOOST_TEST(!io::load_weights(test::source_path("data/weights/kalman.toml")).load_transfer);
  BOOST_TEST(io::load_weights(test::source_path("data/danger/kalman.toml")).load_transfer);
  refuse("[weights]\nname = \"x\"\n[model]\nload_transfer = 1\n", "model.load_transfer");
  refuse("[weights]\nname = \"x\"\n[model]\nload_transfr = true\n", "model.load_transfr");
  // [model] pitch_compliance [rad/N]: default 0 (off), a value read, out of [0, 1e-3] refused by key.
  BOOST_CHECK_EQUAL(w.pitch_compliance, 0.0);
  BOOST_CHECK_EQUAL(io::load_weights(test::source_path("data/weights/kalman.toml")).pitch_compliance, 0.0);
  BOOST_CHECK_EQUAL(
      io::load_weights_from_string("[weights]\nname = \"x\"\n[model]\npitch_compliance = 8.5e-5\n", "w.toml")
          .pitch_compliance,
      8.5e-5);
  refuse("[weights]\nname = \"x\"\n[model]\npitch_compliance = -1e-5\n", "model.pitch_compliance");
  refuse("[weights]\nname = \"x\"\n[model]\npitch_compliance = 0.01\n", "model.pitch_compliance");
  refuse("[weights]\nname = \"x\"\n[model]\npitch_compliance = true\n", "model.pitch_compliance");
  // An override for a channel the set does not have is refused by the design.
  obs::DesignWeights wf;
  wf.r_override.emplace_back(Channel::f_z, 1.0);
  BOOST_CHECK_THROW(obs::measurement_weights(wf, paper), std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(kalman_crown_radii) {
  // [model] crown_radius_front / _rear [m] (docs/danger_history.md "Round tyres in the filters"): absent
  // (< 0) keeps the vehicle's own, a value replaces it, a negative value is refused by key, one not
  // below the wheel radius is refused where the vehicle is known (obs::kalman_vehicle).
  auto refuse = [](const std::string& text, const std::string& key) {
    try {
      io::load_weights_from_string(text, "w.toml");
      BOOST_ERROR("accepted " << key);
    } catch (const InputError& e) {
      BOOST_CHECK_MESSAGE(std::string(e.what()).find(key) != std::string::npos, e.what());
    }
  };
  const VehicleParams p = io::load_vehicle(test::source_path("data/vehicles/gsxr1000.toml"));
  const obs::DesignWeights none = io::load_weights(test::source_path("data/weights/kalman.toml"));
  BOOST_TEST(obs::kalman_vehicle(p, none).rear_wheel.crown_radius == 0.0);
  const obs::DesignWeights w = io::load_weights_from_string(
      "[weights]\nname = \"x\"\n[model]\ncrown_radius_rear = 0.09\n", "w.toml");
  BOOST_TEST(obs::kalman_vehicle(p, w).rear_wheel.crown_radius == 0.09);
  BOOST_TEST(obs::kalman_vehicle(p, w).front_wheel.crown_radius == 0.0);
  refuse("[weights]\nname = \"x\"\n[model]\ncrown_radius_front = -0.01\n", "model.crown_radius_front");
  obs::DesignWeights big = w;
  big.crown_radius_rear = p.rear_wheel.radius;
  try {  // one line naming the key and its allowed range (the wheel's radius as the bound)
    (void)obs::kalman_vehicle(p, big);
    BOOST_ERROR("accepted a crown radius equal to the wheel radius");
  } catch (const std::invalid_argument& e) {
    const std::string msg = e.what();
    BOOST_CHECK_MESSAGE(msg.find("weights 'x': model.crown_radius_rear = ") == 0, msg);
    BOOST_CHECK_MESSAGE(msg.find("allowed: 0 <= model.crown_radius_rear < ") != std::string::npos, msg);
    BOOST_CHECK_MESSAGE(msg.find('\n') == std::string::npos, msg);
  }
}

BOOST_AUTO_TEST_CASE(kalman_heave_mode_keys) {
  // [model] heave_* (docs/observer.md sec. 12.4): absent = off (every shipped weights file), all
  // five read as given, one missing refused naming it, a value out of its range refused by key.
  auto refuse = [](const std::string& text, const std::string& key, const std::string& words) {
    try {
      io::load_weights_from_string(text, "w.toml");
      BOOST_ERROR("accepted " << key);
    } catch (const InputError& e) {
      const std::string m = e.what();
      BOOST_CHECK_MESSAGE(m.find("w.toml") != std::string::npos && m.find(key) != std::string::npos &&
                              m.find(words) != std::string::npos,
                          m);
    }
  };
  for (const char* f : {"data/weights/kalman.toml", "data/danger/kalman.toml", "data/weights/default.toml"})
    BOOST_TEST(!io::load_weights(test::source_path(f)).heave.on);
  const std::string all =
      "[weights]\nname = \"x\"\n[model]\nheave_frequency = 12.48\nheave_damping_ratio = 0.494\n"
      "heave_travel = 0.063\nheave_q_travel = 1.25e-5\nheave_q_rate = 1.47e-3\n";
  const obs::HeaveMode h = io::load_weights_from_string(all, "w.toml").heave;
  BOOST_TEST(h.on);
  BOOST_CHECK_EQUAL(h.omega, 12.48);
  BOOST_CHECK_EQUAL(h.zeta, 0.494);
  BOOST_CHECK_EQUAL(h.s_0, 0.063);
  BOOST_CHECK_EQUAL(h.q_s, 1.25e-5);
  BOOST_CHECK_EQUAL(h.q_s_dot, 1.47e-3);
  const auto without = [&](const std::string& key) {
    std::string t = all;
    const std::size_t at = t.find(key + " = ");
    t.erase(at, t.find('\n', at) + 1 - at);
    return t;
  };
  for (const char* k : {"heave_frequency", "heave_damping_ratio", "heave_travel", "heave_q_travel", "heave_q_rate"})
    refuse(without(k), std::string("model.") + k, "missing");
  const auto with = [&](const std::string& key, const std::string& value) {
    std::string t = without(key);
    return t + key + " = " + value + "\n";
  };
  refuse(with("heave_frequency", "0.0"), "model.heave_frequency", "rad/s");
  refuse(with("heave_frequency", "150.0"), "model.heave_frequency", "rad/s");
  refuse(with("heave_damping_ratio", "-0.5"), "model.heave_damping_ratio", "(0, 5]");
  refuse(with("heave_travel", "0.6"), "model.heave_travel", "m");
  refuse(with("heave_q_travel", "0.0"), "model.heave_q_travel", "m^2/s");
  refuse(with("heave_q_rate", "true"), "model.heave_q_rate", "");
}
