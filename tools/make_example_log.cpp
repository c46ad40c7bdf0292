// moto_make_example_log: the example sensor log of `moto estimate` (README, "Offline estimation").
// Runs a scenario on the Jourdain plant (runs::JourdainPlant, closed-loop rider), takes noise-free
// measurements of a sensor set at every sample (moto::measure) and writes
//   --out    the sensor log (bridge::write_sensor_log: time, channels, inputs),
//   --truth  the true states in the estimate schema (bridge::write_estimate_csv: time, 14 states),
// both atomically, 17 significant digits.
// With --noise-seed S the measurements go through the set's noise and biases (bridge::SensorNoise seeded
// S, in sample order, as `moto simulate --sensors --noise`), and --standstill FILE writes the record of
// `moto estimate --standstill` too: --standstill-s T of a still machine before the ride from the same sensor
// model on its own stream (bridge::synthesise_standstill: standstill_seed(S), the suite's calibration
// stream; clean reading bridge::standstill_reading, gravity on the accelerometers), times 0 .. (n - 1) / rate,
// inputs 0 (not read). Without --noise-seed the log is the noise-free one (the shipped files). The scenario's duration and sample rate are replaced by
// --duration and --rate-hz (the log rate must equal the gain's discrete rate, 200 Hz for the
// shipped sensor sets, for `moto estimate` to pick the discrete observer).
//
// Measurement timing: y_k = measure(X_k, u_{k-1}) (u_0 for k = 0), the LEFT limit at t_k. The
// input jumps at t_k to u_k, and the acceleration channels feed the input through; a sampler
// reads y_k before the controller computes u_k from it, and the discrete observer's step k uses
// the input held over [t_{k-1}, t_k] with y_k (docs/observer.md sec. 2, timing convention).
//
// Regenerate the shipped files (from the repository root):
//   cmake -S . -B build -DMOTO_BUILD_TOOLS=ON && cmake --build build --target moto moto_make_example_log -j2
// (one command per line; no trailing backslashes, which would continue this comment)
//   build/bin/moto design --vehicle data/vehicles/gsxr1000.toml --speed-kph 80 --sensors data/sensors/imu.toml --out data/logs/example_gain_80kph_imu.json
//   build/bin/moto_make_example_log --scenario scenarios/straight_80kph.toml --sensors data/sensors/imu.toml --duration 2.5 --rate-hz 200 --out data/logs/example_straight_80kph_imu.csv --truth data/logs/example_straight_80kph_imu_truth.csv
#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdint>
#include <exception>
#include <iostream>
#include <vector>

#include "moto/bridge/offline_estimate.hpp"
#include "moto/bridge/sensor_log.hpp"
#include "moto/bridge/sensor_noise.hpp"
#include "moto/bridge/standstill_calibration.hpp"
#include "moto/estimator/sensors.hpp"
#include "moto/io/sensor_loader.hpp"
#include "moto/rider/scenario.hpp"
#include "moto/runs/jourdain_plant.hpp"

int main(int argc, char** argv) {
  std::string scenario_file, sensors_file, out, truth, standstill;
  double duration = 2.5, rate_hz = 200.0, standstill_s = 10.0;
  std::uint64_t noise_seed = 0;
  CLI::App app{"Example sensor log for `moto estimate`: Jourdain run of a scenario, noise-free measurements"};
  app.add_option("--scenario", scenario_file, "Scenario file (TOML)")->required();
  app.add_option("--sensors", sensors_file, "Sensor-set file (TOML)")->required();
  app.add_option("--duration", duration, "Run length [s] (replaces the scenario's)")->check(CLI::PositiveNumber);
  app.add_option("--rate-hz", rate_hz, "Input hold and log rate [Hz] (replaces the scenario's)")->check(CLI::PositiveNumber);
  app.add_option("--out", out, "Sensor log CSV to write")->required();
  app.add_option("--truth", truth, "True-state CSV to write (time and the 14 states)")->required();
  CLI::Option* seed_opt = app.add_option("--noise-seed", noise_seed, "Noise and bias of the sensor set, seeded (default: noise-free)");
  CLI::Option* still_opt =
      app.add_option("--standstill", standstill, "Standstill record CSV to write (needs --noise-seed)")->needs(seed_opt);
  app.add_option("--standstill-s", standstill_s, "Standstill record length T [s] (default 10, the imu_aug.toml calibration's)")
      ->check(CLI::Range(0.0, 600.0))
      ->needs(still_opt);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  try {
    moto::rider::Scenario s = moto::rider::load_scenario(scenario_file);
    s.duration = duration;
    s.sample_rate = rate_hz;
    s.rider.sample_rate = rate_hz;  // the rider samples at the log rate too (scenario.cpp copies it on load)
    const moto::SensorSet set = moto::io::load_sensor_set(sensors_file);
    const moto::ModelConfig cfg{};  // the configuration `moto design` uses
    const moto::runs::RunRecord run = moto::runs::JourdainPlant(cfg).run(s, {});
    if (run.status.status != moto::SimStatus::completed)
      throw std::runtime_error("the run did not complete: " + run.status.message);
    const std::vector<double> t = moto::runs::sample_times(run);
    std::vector<Eigen::VectorXd> y;
    std::vector<moto::State> X = moto::runs::states(run);
    std::vector<moto::Input> u;
    for (std::size_t k = 0; k < run.samples.size(); ++k) {
      const moto::Input& u_held = run.samples[k == 0 ? 0 : k - 1].u;  // left limit at t_k (see above)
      y.push_back(moto::measure(s.vehicle, cfg, set, X[k], u_held));
      u.push_back(run.samples[k].u);
    }
    if (*seed_opt) {
      moto::bridge::SensorNoise noise(set, rate_hz, noise_seed);
      for (Eigen::VectorXd& yk : y) yk = noise.apply(yk);
    }
    std::vector<Eigen::VectorXd> y_still;  // n x m [output units]
    if (!standstill.empty()) {
      const long n = std::lround(standstill_s * rate_hz);
      y_still = moto::bridge::synthesise_standstill({&set, rate_hz, noise_seed}, moto::bridge::standstill_reading(set, s.vehicle.g), n);
    }
    moto::bridge::write_sensor_log(out, set, t, y, u);
    moto::bridge::write_estimate_csv(truth, t, X);
    if (!standstill.empty()) {
      std::vector<double> t_still(y_still.size());  // [s]
      for (std::size_t j = 0; j < t_still.size(); ++j) t_still[j] = static_cast<double>(j) / rate_hz;
      moto::bridge::write_sensor_log(standstill, set, t_still, y_still, std::vector<moto::Input>(y_still.size(), moto::Input::Zero()));
      std::cerr << "moto_make_example_log: standstill " << y_still.size() << " samples -> " << standstill << "\n";
    }
    std::cerr << "moto_make_example_log: " << t.size() << " samples at " << rate_hz << " Hz -> " << out << ", " << truth << "\n";
  } catch (const std::exception& e) {
    std::cerr << "moto_make_example_log: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
