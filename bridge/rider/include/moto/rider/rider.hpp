// The closed-loop rider: a sampled-data controller that reads the plant's true full state
// Z = [X; x; y] (16, docs/model.md sec. 1 conventions) and returns the inputs u = [tau, tau_D, tau_Bf, tau_Br] (4).
// Engine-agnostic: the Jourdain model (moto::simulate) and the Simbody plant call it the same way.
//
//  * Speed: PI on the forward speed v_x with feed-forward of the straight-running drive torque
//    tau_D*(v_ref) (docs/model.md sec. 11), a reference prefilter cancelling the PI zero (no overshoot on a change
//    of target), conditional-integration anti-windup; a negative demand is applied as rear-brake
//    torque magnitude tau_Br (tau_D never goes negative, tau_Bf stays 0).
//  * Steering: gain-scheduled LQR on the lateral part of the exact linearization (docs/model.md sec. 12) at the
//    current speed, in path-error coordinates (heading error, lateral error and its integral), with
//    a steady-turn feed-forward of the path curvature read `preview_time` ahead.
// Design and its reasoning: docs/rider.md.
#pragma once

#include "moto/estimator/model_config.hpp"
#include "moto/estimator/simulate.hpp"
#include "moto/estimator/state.hpp"
#include "moto/estimator/units.hpp"
#include "moto/estimator/vehicle_params.hpp"
#include "moto/rider/path.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <vector>

namespace moto::rider {

/// Lateral design state of the steering LQR (11): path errors and the lateral states of X.
namespace ilat {
constexpr int e_psi = 0;  ///< [rad] heading error psi - path heading
constexpr int phi = 1, delta = 2;                     ///< [rad]
constexpr int v_y = 3;                                ///< [m/s] (body axes)
constexpr int psi_dot = 4, phi_dot = 5, delta_dot = 6;  ///< [rad/s]
constexpr int F_fy = 7, F_ry = 8;                     ///< [N]
constexpr int e_y = 9;                                ///< [m] lateral error, > 0 left of the path
constexpr int int_e_y = 10;                           ///< [m s] integral of e_y
constexpr int n = 11;
}  // namespace ilat
using LatVector = Eigen::Matrix<double, ilat::n, 1>;
using LatGain = Eigen::Matrix<double, 1, ilat::n>;  ///< [N m per unit of each lateral state]

struct RiderOptions {
  double sample_rate = 100.0;  ///< [Hz] the rider recomputes u at t_k = k / sample_rate, holds it between
  /// Convention of v_x, v_y in the Z handed to the rider (docs/model.md sec. 2); converted to body axes inside.
  Formulation state_formulation = Formulation::body;

  // --- speed loop (tau_D / tau_Br) ---
  double speed_bandwidth = 1.0;       ///< [rad/s] crossover of the proportional part, Kp = m_eff R_r * this
  double speed_integral_ratio = 0.25; ///< [-] PI zero / bandwidth: Ki = Kp * bandwidth * this
  /// [N m] the speed PI's integral at the start (reset): 0, or the drive torque a plant needs at the
  /// target speed beyond the feed-forward (a start on that plant's own straight-running state).
  double speed_integral_start = 0.0;
  double drive_torque_limit = 500.0;  ///< [N m] tau_D <= this (rear-wheel torque)
  double brake_torque_limit = 1000.0; ///< [N m] tau_Br <= this

  // --- steering LQR (Bryson weights 1/scale^2; R = 1/steer_torque_scale^2) ---
  double lateral_error_scale = 0.3;    ///< [m]
  double heading_error_scale = 0.1;    ///< [rad]
  double roll_error_scale = 0.3;       ///< [rad]
  double lateral_integral_scale = 1.0; ///< [m s]
  double steer_torque_scale = 10.0;    ///< [N m]
  double steer_torque_limit = 100.0;   ///< [N m] |tau| <= this (a strong rider; docs/rider.md)
  double preview_time = 0.3;           ///< [s] curvature feed-forward read this far ahead (at current speed)

  // --- gain schedule grid (speeds of the straight-running linearizations) ---
  double schedule_min_speed = units::kph_to_mps(10.0);  ///< [m/s]
  double schedule_max_speed = units::kph_to_mps(250.0); ///< [m/s]
  double schedule_step = units::kph_to_mps(5.0);        ///< [m/s]
};

/// One LQR design at one speed.
struct SteeringDesign {
  double speed = 0.0;   ///< [m/s]
  LatGain K;            ///< tau = tau_ff - K (x_lat - x_ref)
  LatVector x_per_kappa;  ///< steady turn of the linear model per unit path curvature [state units * m]
  double tau_per_kappa = 0.0;  ///< [N m * m] steady steering torque per unit curvature
  Eigen::VectorXcd closed_loop_eigenvalues;  ///< of A_lat - B_lat K [1/s]
  double riccati_residual = 0.0;             ///< relative CARE residual [-]
};

/// Continuous lateral design model at speed V (11 states, input tau): the rows/columns of the exact
/// linearization for psi, phi, delta, v_y, psi_dot, phi_dot, delta_dot, F_fy, F_ry (psi read as the
/// heading error), plus e_y' = V e_psi + v_y and (int e_y)' = e_y. A: 11x11 [1/s], B: 11x1.
struct LateralModel {
  double speed = 0.0;
  Eigen::Matrix<double, ilat::n, ilat::n> A;
  Eigen::Matrix<double, ilat::n, 1> B;
};
LateralModel lateral_model(const VehicleParams& p, const ModelConfig& design_cfg, double speed);

/// LQR designs on a speed grid, linear interpolation in speed (clamped at the ends).
class SteeringSchedule {
 public:
  SteeringSchedule(const VehicleParams& p, const ModelConfig& design_cfg, const RiderOptions& opt);
  /// Interpolated design at speed v [m/s] (eigenvalues/residual: those of the nearer grid point).
  SteeringDesign at(double speed) const;
  const std::vector<SteeringDesign>& grid() const { return grid_; }

 private:
  friend class ScheduleCache;
  explicit SteeringSchedule(std::vector<SteeringDesign> grid) : grid_(std::move(grid)) {}
  std::vector<SteeringDesign> grid_;
};

/// Whole steering schedules, kept by the bit patterns of every input the designs are computed from:
/// the grid speeds V, each speed's lateral model (A, B), all of Q (11 x 11) and R (1 x 1) (the
/// RiderOptions' scales). A schedule is a deterministic function of those, so a stored one is what
/// designing anew gives, bit for bit; the 49 linearizations are still computed to build the key.
/// Owned by whoever runs many riders on the same vehicle (moto danger's run context) and handed to
/// each Rider; a Rider built without one designs anew. Thread safe. Grows by one schedule per distinct
/// key (the default 49-speed grid: ~72 KB, the key 53 KB and the designs 19 KB) while its owner keeps it.
class ScheduleCache {
 public:
  /// The schedule of (p, design_cfg, opt) (SteeringSchedule's constructor): the stored one for the
  /// same inputs, else designed now and stored. Throws as SteeringSchedule's constructor.
  std::shared_ptr<const SteeringSchedule> get(const VehicleParams& p, const ModelConfig& design_cfg,
                                              const RiderOptions& opt);
  std::size_t size() const;  ///< schedules stored
  long hits() const;         ///< get() calls answered by a stored schedule

 private:
  mutable std::mutex mutex_;
  std::map<std::vector<std::uint64_t>, std::shared_ptr<const SteeringSchedule>> schedules_;
  long hits_ = 0;
};

/// What the rider is asked to do: follow `path` at forward speed `speed`.
struct RiderTarget {
  std::shared_ptr<const Path> path;
  double speed = 0.0;  ///< [m/s]
};

/// Values of the last computed sample, for logs and tests.
struct RiderDiagnostics {
  double t = 0.0;                 ///< [s] sample time
  PathError path;                 ///< projection and errors
  double preview_curvature = 0.0; ///< [1/m]
  double roll_reference = 0.0;    ///< [rad]
  double speed_reference = 0.0;   ///< [m/s] prefiltered speed reference used at this sample
  double speed_error = 0.0;       ///< [m/s] speed_reference - v_x
  double steer_unsaturated = 0.0; ///< [N m]
  double drive_demand = 0.0;      ///< [N m] signed longitudinal demand (tau_D if > 0, -tau_Br if < 0)
  bool steer_saturated = false;
  bool drive_saturated = false;
};

/// [N m] The rider's drive feed-forward: the drive torque tau_D that holds the design model's straight
/// running at speed [m/s] (docs/model.md sec. 11), design_cfg as for Rider (in body axes). The speed
/// PI's integral adds to it; a plant that needs more starts settled with RiderOptions::speed_integral_start
/// at its own drive torque less this. Throws std::invalid_argument for a speed outside the equilibrium
/// solver's range.
double drive_feed_forward(const VehicleParams& p, const ModelConfig& design_cfg, double speed);

class Rider {
 public:
  /// design_cfg: the Jourdain model configuration used for the rider's internal linearizations
  /// (its formulation is ignored: the design is always in body axes). Throws std::invalid_argument
  /// on a bad option or a target speed outside the equilibrium solver's range.
  /// cache: where the steering schedule is taken from (ScheduleCache::get); nullptr: designed anew.
  Rider(const VehicleParams& p, const ModelConfig& design_cfg, RiderTarget target, const RiderOptions& opt = {},
        ScheduleCache* cache = nullptr);

  /// u at time t from the true state Z. Recomputed at each new sample index k = floor(t f_s + 1e-6)
  /// and held otherwise (so a plant may call it as often as it likes; if it skips samples, the
  /// integrators advance over the whole time the last u was held). Deterministic: depends only
  /// on (t, Z) and the internal state (path station, two integrators, speed prefilter, held u).
  /// Throws std::logic_error if t goes back to an earlier sample without reset().
  Input operator()(double t, const FullState& Z);
  /// Back to the state after construction (integrators zero, no projection history, nothing held).
  void reset();

  const RiderOptions& options() const { return opt_; }
  const RiderTarget& target() const { return target_; }
  const SteeringSchedule& schedule() const { return *schedule_; }
  const RiderDiagnostics& last() const { return diag_; }

 private:
  RiderOptions opt_;
  RiderTarget target_;
  std::shared_ptr<const SteeringSchedule> schedule_;
  double dt_ = 0.01;
  double tau_D_ff_ = 0.0;  ///< [N m] tau_D*(v_ref), the drive feedforward
  double kp_ = 0.0;        ///< [N m s/m] speed PI proportional gain
  double ki_ = 0.0;        ///< [N m/m] speed PI integral gain
  // internal state
  bool started_ = false;
  long k_last_ = 0;
  double station_ = 0.0;
  double int_e_y_ = 0.0;    ///< [m s]
  double int_speed_ = 0.0;  ///< [N m] integral part of the speed PI
  double v_ref_ = 0.0;      ///< [m/s] prefiltered speed reference
  double rate_int_e_y_ = 0.0;    ///< [m] d/dt of int_e_y_ until the next sample (0 when held by anti-windup)
  double rate_int_speed_ = 0.0;  ///< [N m/s] d/dt of int_speed_ until the next sample
  double prefilter_rate_ = 0.0;  ///< [1/s] pole of the speed-reference prefilter
  Input u_held_ = Input::Zero();
  RiderDiagnostics diag_;
};

/// An InputPolicy (moto::simulate) that drives `rider`; the rider is shared, not copied.
InputPolicy as_policy(std::shared_ptr<Rider> rider);

/// Body-axes speeds (v_x, v_y) of V from Z given the convention of Z (docs/model.md sec. 2) [m/s].
Eigen::Vector2d body_speeds(const FullState& Z, Formulation f);

}  // namespace moto::rider
