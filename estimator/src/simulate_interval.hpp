// Internal to simulate.cpp: budget bookkeeping (SimOptions, "Budgets") and the integration of one
// sample interval by each method of Integrator (simulate.hpp). Not installed.
#pragma once

#include <array>
#include <chrono>
#include <memory>
#include <string>

#include "moto/estimator/simulate.hpp"

namespace moto::detail {

using SimArray = std::array<double, ifull::n>;  ///< Z = [X; x; y] (16), state units

/// Thrown from a right-hand side when a budget is exceeded, caught in simulate (never escapes).
struct BudgetExceeded {
  std::string message;
};

/// Counts model evaluations (right-hand sides and Jacobians) of one run and checks its budgets.
class EvaluationCounter {
 public:
  explicit EvaluationCounter(const SimOptions& opt) : opt_(opt) {}
  /// One model evaluation at model time t [s]; throws BudgetExceeded when a budget is exceeded.
  void count(double t);
  void start_interval() { interval_start_ = total_; }
  long total() const { return total_; }
  /// Calls opt.progress when progress_interval wall seconds passed since the last call.
  void report(double t);

 private:
  double wall() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(); }
  long interval_limit() const;
  [[noreturn]] void exceeded(bool stiff, bool steps, double t) const;

  const SimOptions& opt_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  double last_progress_ = 0.0;  // [s] wall time of the last progress call
  long total_ = 0, interval_start_ = 0;
};

/// Advances Z over one sample interval [t0, t0 + dt] with the input u held (sampled data).
class IntervalIntegrator {
 public:
  virtual ~IntervalIntegrator() = default;
  /// z (16) from t0 to t0 + dt [s] (initial step guess dt / 4); every model evaluation goes
  /// through the counter.
  virtual void advance(SimArray& z, double t0, double dt, const Input& u) = 0;
  long jacobians = 0;  ///< exact Jacobians evaluated so far (rosenbrock)
};

std::unique_ptr<IntervalIntegrator> make_rk45(const VehicleParams& p, const ModelConfig& cfg, const SimOptions& opt,
                                              EvaluationCounter& counter);
std::unique_ptr<IntervalIntegrator> make_rosenbrock(const VehicleParams& p, const ModelConfig& cfg,
                                                    const SimOptions& opt, EvaluationCounter& counter);

}  // namespace moto::detail
