// The danger monitor (moto/estimator/danger/monitor.hpp, docs/danger.md "Monitor"): indicators
// against values computed by hand from their definitions at fixed states, the warning latch's
// latency and hysteresis, and the warning logic on constructed sample sequences.
#define BOOST_TEST_MODULE danger_monitor_test
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <array>
#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <new>
#include <stdexcept>
#include <vector>

#include "moto/estimator/danger/monitor.hpp"
#include "moto/estimator/dynamics/algorithms.hpp"
#include "moto/estimator/equilibrium.hpp"
#include "moto/estimator/tyre.hpp"
#include "moto/estimator/units.hpp"
#include "vehicles.hpp"

using namespace moto;
using namespace moto::danger;

// Every heap allocation of this test program is counted (the monitor must not allocate per step),
// at the C allocator: operator new (every form) ends in malloc or aligned_alloc, and Eigen's
// dynamic matrices call std::malloc directly (aligned_malloc), which a replaced operator new never
// sees.
static std::atomic<long> g_allocations{0};
void* volatile g_allocation_sink = nullptr;  // a block stored here escapes: its allocation cannot be elided

#if defined(__SANITIZE_ADDRESS__)
#define MOTO_TEST_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define MOTO_TEST_ASAN 1
#endif
#endif

#ifdef MOTO_TEST_ASAN
// Under AddressSanitizer (the sanitize presets) its interceptors own malloc and free: a malloc of
// ours forwarding to glibc would hand ASan's free a block it never allocated. The sanitizer's own
// allocation hook counts instead; it runs on every allocation of ASan's allocator (malloc, calloc,
// realloc, the aligned forms and every operator new), installed before main by a static object.
// Declared here as in the sanitizers' <sanitizer/allocator_interface.h> (g++ on Debian does not
// ship that header; libasan exports the function).
extern "C" int __sanitizer_install_malloc_and_free_hooks(void (*malloc_hook)(const volatile void*, std::size_t),
                                                         void (*free_hook)(const volatile void*));
namespace {
void count_allocation(const volatile void*, std::size_t) { ++g_allocations; }
void ignore_free(const volatile void*) {}
const int g_hooks_installed = __sanitizer_install_malloc_and_free_hooks(count_allocation, ignore_free);
}  // namespace
#else
// The definitions below take the place of glibc's (Debian, the project's platform) for the whole
// program and forward to glibc's own entry points; free is glibc's, so nothing is mismatched.
// Counted: malloc, calloc, realloc, aligned_alloc, posix_memalign, memalign (all that libstdc++'s
// operator new and Eigen use); the obsolete valloc, pvalloc and reallocarray are not.
extern "C" {
void* __libc_malloc(std::size_t n);
void* __libc_calloc(std::size_t n, std::size_t size);
void* __libc_realloc(void* p, std::size_t n);
void* __libc_memalign(std::size_t alignment, std::size_t n);
void* malloc(std::size_t n) noexcept {
  ++g_allocations;
  return __libc_malloc(n);
}
void* calloc(std::size_t n, std::size_t size) noexcept {
  ++g_allocations;
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t n) noexcept {
  ++g_allocations;
  return __libc_realloc(p, n);
}
void* aligned_alloc(std::size_t alignment, std::size_t n) noexcept {
  ++g_allocations;
  return __libc_memalign(alignment, n);
}
void* memalign(std::size_t alignment, std::size_t n) noexcept {
  ++g_allocations;
  return __libc_memalign(alignment, n);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t n) noexcept {
  ++g_allocations;
  // POSIX: the alignment a power of two multiple of sizeof(void*), else EINVAL (nothing allocated).
  if (alignment < sizeof(void*) || (alignment & (alignment - 1)) != 0) return EINVAL;
  void* p = __libc_memalign(alignment, n);
  if (p == nullptr) return ENOMEM;
  *out = p;
  return 0;
}
}
#endif

namespace {
constexpr double kRate = 200.0;  // Hz, the IMU rate
// Round-off of a few operations on O(1) numbers: the indicators are closed forms evaluated in the
// same order, so agreement to 1e-12 relative is expected; 1e-9 leaves room for libm differences.
constexpr double kTol = 1e-9;

State straight(double V) { return straight_running_equilibrium(test::gsxr1000(), ModelConfig{}, V).X; }

/// X with its tyre forces at the law's steady state for its slips at the static loads (a state on
/// which the observer's relaxed forces have settled).
State settled_forces(const DangerModel& m, State X) {
  Data<double> d;
  compute_kinematics<double>(m.model, d, coordinates_of<double>(X, 0.0, 0.0), X.segment<7>(ix::v0));
  compute_tyre_forces<double>(m.model, d, X.segment<4>(ix::F_fx));
  for (int k = 0; k < 2; ++k) {
    const TyreForce<double> f = steady_state_force<double>(m.wheel[k], TyreLaw::mfmc, true, d.tyre[k].Fz,
                                                           d.tyre[k].kappa, d.tyre[k].beta, d.tyre[k].gamma);
    X(ix::F_fx + k) = f.Fx;
    X(ix::F_fy + k) = f.Fy;
  }
  return X;
}

/// One monitor step of the rule tests: v_x 20 m/s, lean 0.52 rad (30 deg) to `side` (-1 left,
/// +1 right), the tyre forces settled, the IMU's specific force that of the lean carried (g sin phi,
/// g cos phi) and roll rate w_x [rad/s]; the rear wheel locked (omega_r 0) when `rear_locked`, the
/// front braked past its peak (F_fx = -2 F_fz, beyond mu = 1.3 of the data) when `front_braked`;
/// with `carried` the specific force is instead that of a steady turn carrying the lean, (0, 0,
/// g / cos phi) in the rolled axes (no force imbalance: no front lowside by it).
/// Steps `dd` once (phi_c the lean); the indicators and warnings land in `dd`.
void step_leaning(const DangerModel& m, DangerData& dd, double side, bool rear_locked, double w_x,
                  bool front_braked = false, bool carried = false) {
  const double g = test::gsxr1000().g;
  State X = straight(20.0);
  X(ix::phi) = 0.52 * side;
  if (rear_locked) X(ix::thr_dot) = 0.0;
  X = settled_forces(m, X);
  if (front_braked) X(ix::F_fx) = -2.0 * m.model.loads.F_fz;
  ImuSample imu;
  imu.f_S << 0.0, g * std::sin(0.52 * side), g * std::cos(0.52 * side);
  if (carried) imu.f_S << 0.0, 0.0, g / std::cos(0.52);
  imu.w_S.x() = w_x;
  dd.phi_c = X(ix::phi);
  danger_step(m, dd, X, imu);
}

/// The rules the shipped data/danger/thresholds.toml switches on (docs/danger_history.md, "Monitor rules
/// chosen on 55 runs", "on 85 runs", "on 128 runs": slip_min_speed, "on 193 runs": K, and SC, adopted at
/// "The ninth fresh set's look"), on the defaults of the others; the loader lives in the bridge, so the
/// values are repeated here.
DangerThresholds shipped_rules() {
  DangerThresholds t;
  t.front_force_imbalance = 25.0 * units::kDeg;
  t.highside_roll_rate = 215.0 * units::kDeg;
  t.front_slide_roll_rate = 110.0 * units::kDeg;
  t.fall_stop_imbalance = 2.0 * units::kDeg;
  t.fall_turn_latency = 0.2;
  t.rear_slide_min = 0.03;
  t.rear_slide_lowside_memory = 0.2;
  t.slip_min_speed = 1.26;  // m/s
  t.rear_lock_roll_rate = 100.0 * units::kDeg;
  t.rear_lock_class_bound = 0.5;  // s
  t.slow_capsize_speed = 6.7;  // m/s
  t.slow_capsize_latency = 0.25;  // s
  return t;
}

double peak_x(const MfmcCoeffs& c, double Fz) { return (c.pdx1 + c.pdx2 * (Fz - c.Fz0) / c.Fz0) * Fz; }
double peak_y(const MfmcCoeffs& c, double Fz) { return c.pdy1 * Fz; }
}  // namespace

BOOST_AUTO_TEST_CASE(loads_and_utilisation_by_hand) {
  const VehicleParams& p = test::gsxr1000();
  const DangerModel m(p, DangerThresholds{}, kRate);
  DangerData dd(m);
  State X = straight(20.0);
  X(ix::F_fx) = -800.0;  // N: braking front, a lateral force on the rear
  X(ix::F_ry) = 600.0;
  ImuSample imu;
  imu.f_S << -4.0, 0.0, p.g;  // m/s^2: deceleration, upright (vertical specific force g: load factor 1)
  danger_step(m, dd, X, imu);
  // Load transfer m h a_x / L onto the front (a_x < 0).
  const double dF = m.model.loads.m * m.model.loads.h_m * (-4.0) / (p.l_f + p.l_r);  // load factor 1
  const double Ff = m.model.loads.F_fz - dF, Fr = m.model.loads.F_rz + dF;
  BOOST_TEST(std::abs(dd.ind.Fz[0] - Ff) < kTol * Ff);
  BOOST_TEST(std::abs(dd.ind.Fz[1] - Fr) < kTol * Fr);
  const double uf = std::hypot(-800.0 / peak_x(p.front_wheel.mfmc, Ff), X(ix::F_fy) / peak_y(p.front_wheel.mfmc, Ff));
  const double ur = std::hypot(X(ix::F_rx) / peak_x(p.rear_wheel.mfmc, Fr), 600.0 / peak_y(p.rear_wheel.mfmc, Fr));
  BOOST_TEST(std::abs(dd.ind.utilisation[0] - uf) < kTol);
  BOOST_TEST(std::abs(dd.ind.utilisation[1] - ur) < kTol);
  BOOST_TEST(!dd.ind.saturated[0]);
}

BOOST_AUTO_TEST_CASE(grip_deficit_is_zero_on_the_law_and_scales_with_the_force) {
  const VehicleParams& p = test::gsxr1000();
  const DangerModel m(p, DangerThresholds{}, kRate);
  DangerData dd(m);
  State X = straight(25.0);
  X(ix::phi) = -0.4;  // leaning left with a side slip: a lateral law force on both tyres
  X(ix::v_y) = -0.3;
  // The slips do not depend on F (F enters only the relaxation): take them from the model.
  Data<double> d;
  d.want_force_directions = false;
  compute_kinematics<double>(m.model, d, coordinates_of<double>(X, 0.0, 0.0), X.segment<7>(ix::v0));
  compute_tyre_forces<double>(m.model, d, X.segment<4>(ix::F_fx));
  const double Fz[2] = {m.model.loads.F_fz, m.model.loads.F_rz};  // f_x = 0: static loads
  double law_norm[2];
  for (int k = 0; k < 2; ++k) {
    const WheelParams& w = k == 0 ? p.front_wheel : p.rear_wheel;
    const TyreForce<double> f = steady_state_force<double>(w, TyreLaw::mfmc, true, Fz[k], d.tyre[k].kappa,
                                                           d.tyre[k].beta, d.tyre[k].gamma);
    X(ix::F_fx + k) = f.Fx;
    X(ix::F_fy + k) = f.Fy;
    law_norm[k] = std::hypot(f.Fx / peak_x(w.mfmc, Fz[k]), f.Fy / peak_y(w.mfmc, Fz[k]));
  }
  ImuSample level;  // vertical specific force g in the lean: load factor 1, the static loads
  level.f_S << 0.0, p.g * std::sin(-0.4), p.g * std::cos(-0.4);
  dd.phi_c = -0.4;  // the IMU lean agrees with the estimate
  danger_step(m, dd, X, level);
  for (int k = 0; k < 2; ++k) BOOST_TEST(std::abs(dd.ind.grip_deficit[k]) < kTol);
  // Half the law's force (a road of half the friction, sliding): deficit = half the law's ellipse norm.
  X.segment<4>(ix::F_fx) *= 0.5;
  dd.phi_c = -0.4;
  danger_step(m, dd, X, level);
  for (int k = 0; k < 2; ++k) {
    BOOST_TEST(law_norm[k] > 0.05);  // a real lateral force, not a trivial zero
    BOOST_TEST(std::abs(dd.ind.grip_deficit[k] - 0.5 * law_norm[k]) < kTol);
  }
}

BOOST_AUTO_TEST_CASE(given_tyre_reading_replaces_the_monitors_own) {
  // danger_step with a TyreReading (the truth-state column: the plant's loads, slips and camber)
  // judges those instead of the IMU loads and the model's slips: given its own reading it is the
  // same step; given other loads and slips, utilisation and deficit follow them by hand.
  const VehicleParams& p = test::gsxr1000();
  const DangerModel m(p, DangerThresholds{}, kRate);
  State X = straight(25.0);
  X(ix::phi) = -0.4;
  X(ix::v_y) = -0.3;
  X(ix::F_fy) = -900.0;  // N: lateral forces, a drive force on the rear
  X(ix::F_ry) = -700.0;
  X(ix::F_rx) = 300.0;
  ImuSample imu;
  imu.f_S << 1.0, p.g * std::sin(-0.4), p.g * std::cos(-0.4) + 2.0;  // m/s^2: load factor > 1, transfer
  DangerData own(m), given(m);
  own.phi_c = given.phi_c = -0.4;
  danger_step(m, own, X, imu);
  TyreReading r;
  r.Fz = own.ind.Fz;
  for (int k = 0; k < 2; ++k) {
    r.kappa[k] = own.d.tyre[k].kappa;
    r.beta[k] = own.d.tyre[k].beta;
    r.gamma[k] = own.d.tyre[k].gamma;
  }
  danger_step(m, given, X, imu, r);
  for (int k = 0; k < 2; ++k) {
    BOOST_TEST(given.ind.utilisation[k] == own.ind.utilisation[k]);  // the same operations: bit-identical
    BOOST_TEST(given.ind.grip_deficit[k] == own.ind.grip_deficit[k]);
  }
  // Other loads and slips (a drive slip of 0.1 on the rear, a camber of 0.5 rad): by hand.
  r.Fz = {1500.0, 1800.0};
  r.kappa[1] = 0.1;
  r.gamma = {-0.5, -0.5};
  danger_step(m, given, X, imu, r);
  for (int k = 0; k < 2; ++k) {
    const WheelParams& w = k == 0 ? p.front_wheel : p.rear_wheel;
    const double Dx = peak_x(w.mfmc, r.Fz[k]), Dy = peak_y(w.mfmc, r.Fz[k]);
    const TyreForce<double> f =
        steady_state_force<double>(w, TyreLaw::mfmc, true, r.Fz[k], r.kappa[k], r.beta[k], r.gamma[k]);
    const double Fx = X(ix::F_fx + k), Fy = X(ix::F_fy + k);
    BOOST_TEST(given.ind.Fz[k] == r.Fz[k]);
    BOOST_TEST(std::abs(given.ind.utilisation[k] - std::hypot(Fx / Dx, Fy / Dy)) < kTol);
    BOOST_TEST(std::abs(given.ind.grip_deficit[k] - (std::hypot(f.Fx / Dx, f.Fy / Dy) - std::hypot(Fx / Dx, Fy / Dy))) <
               kTol);
  }
}

BOOST_AUTO_TEST_CASE(roll_indicators_by_hand) {
  const VehicleParams& p = test::gsxr1000();
  const DangerThresholds thr;
  const DangerModel m(p, thr, kRate);
  DangerData dd(m);
  State X = straight(20.0);
  X(ix::phi) = -0.8;
  ImuSample imu;
  imu.w_S.x() = -1.2;  // rolling further left
  // A left turn at 0.3 rad/s seen in the rolled axes: (0, psi_dot sin phi, psi_dot cos phi).
  imu.w_S.y() = 0.3 * std::sin(-0.8);
  imu.w_S.z() = 0.3 * std::cos(-0.8);
  dd.phi_c = -0.8;  // the IMU lean has converged to the estimate's
  danger_step(m, dd, X, imu);
  const double phi_ss = std::atan(-20.0 * 0.3 / p.g);  // tan(phi_ss) = -v psi_dot / g
  BOOST_TEST(std::abs(dd.ind.phi_ss - phi_ss) < kTol);
  // One Euler step of phi_c' = w_x + (phi_ss - phi_c) / tau.
  BOOST_TEST(std::abs(dd.ind.phi_imu - (-0.8 + (-1.2 + (phi_ss + 0.8) / thr.lean_filter_tau) / kRate)) < kTol);
  BOOST_TEST(!dd.ind.lean_from_imu);
  BOOST_TEST(dd.ind.phi == -0.8);
  BOOST_TEST(std::abs(dd.ind.roll_imbalance - (-0.8 - phi_ss) * -1.0) < kTol);
  BOOST_TEST(std::abs(dd.ind.time_to_impact - (60.0 * units::kDeg - 0.8) / 1.2) < kTol);
  // 0.25 rad beyond the turn (> 0.17), 1.2 rad/s (> 0.35), impact in 0.21 s (< 1 s): diverging.
  BOOST_TEST(dd.ind.diverging);
  // The same lean rolling back towards the turn's lean is not.
  imu.w_S.x() = 1.2;
  danger_step(m, dd, X, imu);
  BOOST_TEST(!dd.ind.diverging);
}

BOOST_AUTO_TEST_CASE(steady_turn_lean_of_round_tyres_by_hand) {
  // docs/danger.md, "Indicators": phi_ss = atan(a / g) + asin(a r_c / ((h_m - r_c) sqrt(g^2 + a^2)))
  // at a = -v_x psi_dot, r_c the crowns weighted by the static loads (the realistic plant's 0.06 /
  // 0.09 m). The same fixed state as roll_indicators_by_hand: v_x 20 m/s, a left turn at 0.3 rad/s
  // (a = -6 m/s^2, 0.61 g).
  const VehicleParams& p = test::gsxr1000_round();
  const DangerModel m(p, DangerThresholds{}, kRate);
  const StaticLoads& s = m.model.loads;
  const double r_c = (s.F_fz * 0.06 + s.F_rz * 0.09) / (s.F_fz + s.F_rz);
  BOOST_TEST(p.front_wheel.crown_radius == 0.06);
  BOOST_TEST(p.rear_wheel.crown_radius == 0.09);
  BOOST_TEST(m.crown_ss == r_c, boost::test_tools::tolerance(1e-15));
  BOOST_TEST(m.h_m == s.h_m);
  DangerData dd(m);
  State X = straight(20.0);
  X(ix::phi) = -0.8;
  ImuSample imu;
  imu.w_S.y() = 0.3 * std::sin(-0.8);
  imu.w_S.z() = 0.3 * std::cos(-0.8);
  danger_step(m, dd, X, imu);
  const double a = -20.0 * 0.3;
  const double thin = std::atan(a / p.g);
  const double phi_ss = thin + std::asin(a * r_c / ((s.h_m - r_c) * std::hypot(p.g, a)));
  BOOST_TEST(std::abs(dd.ind.phi_ss - phi_ss) < kTol);
  // More lean than the thin disc's, to the same side (the contact line moves inwards by
  // r_c sin(phi)), and between what equal crowns of 0.06 m and of 0.09 m would give (the weighted
  // crown lies between the two): 4.73 deg here, within 3.67..5.87 deg.
  const auto extra = [&](double r) { return -std::asin(a * r / ((s.h_m - r) * std::hypot(p.g, a))); };
  BOOST_TEST_MESSAGE("round-tyre phi_ss " << dd.ind.phi_ss / units::kDeg << " deg, thin disc " << thin / units::kDeg
                                          << " deg, r_c " << r_c << " m, h_m " << s.h_m << " m");
  BOOST_TEST(dd.ind.phi_ss < thin);
  BOOST_TEST(thin - dd.ind.phi_ss > extra(0.06));
  BOOST_TEST(thin - dd.ind.phi_ss < extra(0.09));
  // The thin disc (crowns 0) is the old indicator bit for bit.
  const DangerModel m0(test::gsxr1000(), DangerThresholds{}, kRate);
  DangerData d0(m0);
  danger_step(m0, d0, X, imu);
  BOOST_TEST(m0.crown_ss == 0.0);
  BOOST_TEST(d0.ind.phi_ss == std::atan(-X(ix::v_x) * std::copysign(std::hypot(imu.w_S.y(), imu.w_S.z()), imu.w_S.z()) / p.g));
}

namespace {
/// phi_ss of one monitor step at v_x 20 m/s on a steady turn at yaw rate psi_dot [rad/s] (> 0 left),
/// the gyros reading it in the rear-body axes rolled by the lean phi [rad] (roll_indicators_by_hand).
double phi_ss_at(const DangerModel& m, double psi_dot, double phi) {
  DangerData dd(m);
  State X = straight(20.0);
  X(ix::phi) = phi;
  ImuSample imu;
  imu.w_S.y() = psi_dot * std::sin(phi);
  imu.w_S.z() = psi_dot * std::cos(phi);
  danger_step(m, dd, X, imu);
  return dd.ind.phi_ss;
}
/// The roll-moment balance about the contact of a machine on crowns r_c [m] with its CoM h_m [m]
/// up, leaning phi [rad] at the lateral acceleration a [m/s^2] (docs/danger.md, "Indicators"):
/// g (h_m - r_c) sin(phi) - a (r_c + (h_m - r_c) cos(phi)) [m^2/s^2], zero in the steady turn.
double roll_balance(double g, double h_m, double r_c, double phi, double a) {
  return g * (h_m - r_c) * std::sin(phi) - a * (r_c + (h_m - r_c) * std::cos(phi));
}
}  // namespace

BOOST_AUTO_TEST_CASE(steady_turn_lean_of_round_tyres_balances_the_roll_moment_both_ways) {
  // Not the closed form again: phi_ss must zero the moment balance it solves, on left and right
  // turns from 0.03 g to beyond 2 g (a = -v_x psi_dot, v_x 20 m/s). The balance's terms are
  // g h_m ~ 5.4 m^2/s^2 times O(1): round-off of a few operations, ~1e-15 of that; 1e-12 m^2/s^2
  // leaves libm's asin/atan last-bit differences room. A formula right on a left turn only (e.g.
  // atan(a/g) - asin(|..|)) leaves a residual of order a r_c here on the right turns.
  const VehicleParams& p = test::gsxr1000_round();
  const DangerModel m(p, DangerThresholds{}, kRate);
  for (double psi_dot : {0.015, 0.1, 0.3, 0.6, 1.2}) {
    const double left = phi_ss_at(m, psi_dot, -0.8), right = phi_ss_at(m, -psi_dot, 0.8);
    for (double w : {psi_dot, -psi_dot}) {
      const double phi_ss = w > 0.0 ? left : right;
      BOOST_TEST(std::abs(roll_balance(m.g, m.h_m, m.crown_ss, phi_ss, -20.0 * w)) < 1e-12, "psi_dot " << w);
    }
    // The mirrored turn (w_z < 0, the same |psi_dot|): exactly minus the left turn's lean (every
    // operation of phi_ss is odd in a, or even and exact).
    BOOST_TEST(right == -left, "psi_dot " << psi_dot);
    BOOST_TEST(left < 0.0);  // a left turn leans left (phi > 0 right)
  }
  // Straight running (a = 0): upright, and finite (no 0/0).
  const double straight_on = phi_ss_at(m, 0.0, 0.0);
  BOOST_TEST(std::isfinite(straight_on));
  BOOST_TEST(straight_on == 0.0);
}

BOOST_AUTO_TEST_CASE(steady_turn_crown_is_below_half_the_com_height) {
  // |asin argument| < r_c / (h_m - r_c), below 1 at every a if and only if r_c < h_m / 2
  // (docs/danger.md, "Indicators"). Crowns below the wheels' radii (0.282 / 0.297 m) but weighted
  // to about 0.278 m, beyond h_m / 2 = 0.274 m: the monitor refuses the vehicle.
  VehicleParams p = test::gsxr1000_round();
  p.front_wheel.crown_radius = 0.275;
  p.rear_wheel.crown_radius = 0.28;
  BOOST_CHECK_THROW(DangerModel(p, DangerThresholds{}, kRate), std::invalid_argument);
  // Just below h_m / 2 (equal crowns 0.27 m against 0.2744 m): accepted, and at 1000 m/s^2 (|v_x
  // psi_dot| = 20 x 50) the lean is finite and balances the roll moment (no clamp needed).
  p.front_wheel.crown_radius = p.rear_wheel.crown_radius = 0.27;
  const DangerModel m(p, DangerThresholds{}, kRate);
  BOOST_TEST(m.crown_ss < 0.5 * m.h_m);
  for (double w : {50.0, -50.0}) {
    const double phi_ss = phi_ss_at(m, w, 0.0);
    BOOST_TEST(std::isfinite(phi_ss));
    // The terms are now a h_m ~ 550 m^2/s^2: round-off ~1e-13, bound 1e-10 m^2/s^2.
    BOOST_TEST(std::abs(roll_balance(m.g, m.h_m, m.crown_ss, phi_ss, -20.0 * w)) < 1e-10, "psi_dot " << w);
  }
}

BOOST_AUTO_TEST_CASE(steady_turn_lean_at_the_course_rate_by_hand) {
  // docs/danger_history.md, "A rear-slide steady-turn reference": with turn_reference course_rate, phi_ss is taken at the
  // path's centripetal acceleration a = -(v_x psi_dot + r), r the sample difference of v_y
  // low-passed by backward Euler, r_k = r_{k-1} + dt / (tau + dt) ((v_y,k - v_y,k-1) / dt - r_{k-1}).
  // Thin discs (the closed form tan(phi_ss) = a / g), the fixed state of roll_indicators_by_hand:
  // v_x 20 m/s, a left turn at 0.3 rad/s (psi_dot > 0, a = -6 m/s^2).
  const VehicleParams& p = test::gsxr1000();
  DangerThresholds thr;
  thr.turn_reference = TurnReference::course_rate;
  thr.sideslip_rate_tau = 0.05;
  DangerThresholds yaw = thr;
  yaw.turn_reference = TurnReference::yaw_rate;  // a = -v_x psi_dot
  const DangerModel m(p, thr, kRate), m_yaw(p, yaw, kRate);
  DangerData dd(m), d_yaw(m_yaw);
  State X = straight(20.0);
  X(ix::phi) = -0.8;
  X(ix::v_y) = -0.2;  // a sideslip, constant at first: its rate is zero
  ImuSample imu;
  imu.w_S.x() = -1.2;
  imu.w_S.y() = 0.3 * std::sin(-0.8);
  imu.w_S.z() = 0.3 * std::cos(-0.8);
  // Zero sideslip rate (the first sample after a reset, then a constant v_y): the yaw-rate
  // reference bit for bit, and so every indicator and warning.
  for (int k = 0; k < 5; ++k) {
    danger_step(m, dd, X, imu);
    danger_step(m_yaw, d_yaw, X, imu);
    BOOST_TEST(dd.ind.v_y_rate == 0.0);
    BOOST_TEST(dd.ind.phi_ss == d_yaw.ind.phi_ss);
    BOOST_TEST(dd.ind.roll_imbalance == d_yaw.ind.roll_imbalance);
    BOOST_TEST(dd.ind.phi_imu == d_yaw.ind.phi_imu);
  }
  BOOST_TEST(d_yaw.ind.phi_ss == std::atan(-20.0 * 0.3 / p.g));
  // The rear sliding out of the left turn: V (below the rear body) moves to the right, v_y falls by
  // 0.05 m/s in one sample (10 m/s^2 raw). r = 0.05 / (tau + dt) = 0.909 m/s^2 to the right; the
  // path turns at (6 - 0.909) / 20 rad/s, slower than the machine yaws.
  X(ix::v_y) = -0.25;
  danger_step(m, dd, X, imu);
  danger_step(m_yaw, d_yaw, X, imu);
  const double r = -0.05 / (0.05 + 1.0 / kRate);
  BOOST_TEST(std::abs(dd.ind.v_y_rate - r) < kTol);
  const double phi_ss = std::atan(-(20.0 * 0.3 + r) / p.g);  // -31.45 deg yaw-rate, -27.42 deg course rate
  BOOST_TEST_MESSAGE("course-rate phi_ss " << dd.ind.phi_ss / units::kDeg << " deg, yaw-rate "
                                           << d_yaw.ind.phi_ss / units::kDeg << " deg");
  BOOST_TEST(std::abs(dd.ind.phi_ss - phi_ss) < kTol);
  BOOST_TEST(std::abs(dd.ind.phi_ss) < std::abs(d_yaw.ind.phi_ss));  // a slide carries less lean than its yaw rate says
  BOOST_TEST(std::abs(dd.ind.roll_imbalance - (-0.8 - phi_ss) * -1.0) < kTol);
  // A steady sideslip rate c (v_y a ramp) is passed with gain 1: after n samples of it the filter
  // holds c (1 - (tau / (tau + dt))^n) + r (tau / (tau + dt))^n; 200 samples (1 s = 20 tau) leave
  // (1/1.1)^200 = 5e-9 of the start.
  const double c = 0.8;  // [m/s^2]
  for (int k = 0; k < 200; ++k) {
    X(ix::v_y) += c / kRate;
    danger_step(m, dd, X, imu);
  }
  const double q = std::pow(0.05 / (0.05 + 1.0 / kRate), 200);
  // The v_y ramp's sums round at 4e-16 m/s (half an ulp at |v_y| < 4 m/s); differenced over dt that
  // is 1e-13 m/s^2 per sample, passed with gain 1: far below kTol.
  BOOST_TEST(std::abs(dd.ind.v_y_rate - (c * (1.0 - q) + r * q)) < kTol);
  BOOST_TEST(std::abs(dd.ind.phi_ss - std::atan(-(20.0 * 0.3 + dd.ind.v_y_rate) / p.g)) < kTol);
  // reset() forgets the previous v_y: the first rate is zero again.
  dd.reset(m);
  X(ix::v_y) = 3.0;
  danger_step(m, dd, X, imu);
  BOOST_TEST(dd.ind.v_y_rate == 0.0);
}

BOOST_AUTO_TEST_CASE(steady_turn_lean_at_the_tyre_forces_by_hand) {
  // docs/danger_history.md, "A rear-slide steady-turn reference": with turn_reference tyre_forces, phi_ss is
  // taken at the centre of mass's lateral acceleration a = -(F_fy + F_ry) / m (Newton's law, the
  // ground's lateral forces the only lateral forces), whatever the gyros say. Thin discs, the fixed
  // state of roll_indicators_by_hand (v_x 20 m/s, a left turn at 0.3 rad/s, a = -6 m/s^2 by the yaw
  // rate); the forces are those of a steady turn at that acceleration, then of a rear that slid out.
  const VehicleParams& p = test::gsxr1000();
  DangerThresholds thr;
  thr.turn_reference = TurnReference::tyre_forces;
  DangerThresholds yaw = thr;
  yaw.turn_reference = TurnReference::yaw_rate;
  const DangerModel m(p, thr, kRate), m_yaw(p, yaw, kRate);
  const double mass = m.model.loads.m;
  DangerData dd(m), d_yaw(m_yaw);
  State X = straight(20.0);
  X(ix::phi) = -0.8;
  ImuSample imu;
  imu.w_S.x() = -1.2;
  imu.w_S.y() = 0.3 * std::sin(-0.8);
  imu.w_S.z() = 0.3 * std::cos(-0.8);
  // Steady turn: the lateral forces (to the left, +y) carry m 6 m/s^2, shared as the static loads.
  const StaticLoads& s = m.model.loads;
  X(ix::F_fy) = mass * 6.0 * s.F_fz / (s.F_fz + s.F_rz);
  X(ix::F_ry) = mass * 6.0 * s.F_rz / (s.F_fz + s.F_rz);
  danger_step(m, dd, X, imu);
  danger_step(m_yaw, d_yaw, X, imu);
  // The same acceleration by both references: the same lean to round-off (one division and a sum).
  BOOST_TEST(std::abs(dd.ind.phi_ss - d_yaw.ind.phi_ss) < kTol);
  BOOST_TEST(std::abs(dd.ind.phi_ss - std::atan(-6.0 / p.g)) < kTol);
  // The rear slid out: its lateral force down to a tenth; the gyros still see the same yaw rate.
  X(ix::F_ry) *= 0.1;
  danger_step(m, dd, X, imu);
  danger_step(m_yaw, d_yaw, X, imu);
  const double phi_ss = std::atan(-(X(ix::F_fy) + X(ix::F_ry)) / (mass * p.g));
  BOOST_TEST_MESSAGE("tyre-force phi_ss " << dd.ind.phi_ss / units::kDeg << " deg, yaw-rate "
                                          << d_yaw.ind.phi_ss / units::kDeg << " deg, m " << mass << " kg");
  BOOST_TEST(std::abs(dd.ind.phi_ss - phi_ss) < kTol);
  BOOST_TEST(d_yaw.ind.phi_ss == std::atan(-20.0 * 0.3 / p.g));  // the yaw rate does not see the slide
  BOOST_TEST(std::abs(dd.ind.phi_ss) < std::abs(d_yaw.ind.phi_ss));
  BOOST_TEST(std::abs(dd.ind.roll_imbalance - (-0.8 - phi_ss) * -1.0) < kTol);
}

BOOST_AUTO_TEST_CASE(imu_lean_replaces_a_lost_estimate) {
  // A steady left turn at 20 m/s, 0.3 rad/s, measured by the gyros; the estimate says upright (an
  // observer that lost the lean). After 3 s = 6 tau the IMU lean is the steady-turn lean within
  // e^-6 = 0.25 % of it; the estimate differs by 29 deg > 15: the indicators use the IMU's lean.
  // The shipped file switches the replacement off (89 deg); this tests the mechanism at 15 deg.
  const VehicleParams& p = test::gsxr1000();
  DangerThresholds thr;
  thr.lean_disagree = 15.0 * units::kDeg;
  const DangerModel m(p, thr, kRate);
  DangerData dd(m);
  const double phi_ss = std::atan(-20.0 * 0.3 / p.g);
  ImuSample imu;
  imu.w_S.y() = 0.3 * std::sin(phi_ss);
  imu.w_S.z() = 0.3 * std::cos(phi_ss);
  imu.f_S.z() = p.g / std::cos(phi_ss);
  const State X = straight(20.0);
  for (int k = 0; k < 3 * static_cast<int>(kRate); ++k) danger_step(m, dd, X, imu);
  BOOST_TEST(std::abs(dd.ind.phi_imu - phi_ss) < 0.003 * std::abs(phi_ss));
  BOOST_TEST(dd.ind.lean_from_imu);
  BOOST_TEST(dd.ind.phi == dd.ind.phi_imu);
}

BOOST_AUTO_TEST_CASE(saturation_past_the_peak_lift_and_low_speed) {
  const VehicleParams& p = test::gsxr1000();
  const DangerThresholds thr;
  const DangerModel m(p, thr, kRate);
  ImuSample level;
  level.f_S.z() = p.g;
  // A locked rear wheel (kappa = -1) with its law's force: past the peak, saturated, though its
  // utilisation is below the peak (a locked tyre gives less than the peak).
  {
    DangerData dd(m);
    State X = straight(20.0);
    X(ix::thr_dot) = 0.0;
    X = settled_forces(m, X);
    danger_step(m, dd, X, level);
    BOOST_TEST(dd.ind.past_peak[1]);
    BOOST_TEST(dd.ind.utilisation[1] < thr.utilisation_sat);
    BOOST_TEST(dd.ind.saturated[1]);
    BOOST_TEST(!dd.ind.past_peak[0]);  // the front rolls free
  }
  // The same wheel with 10 % of the static load on it (the load factor 0.1: a lifting machine)
  // is lifting, not sliding.
  {
    DangerData dd(m);
    State X = straight(20.0);
    X(ix::thr_dot) = 0.0;
    ImuSample light = level;
    light.f_S.z() = 0.1 * p.g;
    danger_step(m, dd, settled_forces(m, X), light);
    BOOST_TEST(dd.ind.Fz[1] < thr.lift_fraction * m.model.loads.F_rz);
    BOOST_TEST(!dd.ind.saturated[1]);
  }
  // Half the law's lateral force on both tyres at a lean: a grip deficit of half the law's norm,
  // saturated at 20 m/s (lag 0.2 m / 20 m/s = 10 ms < 30 ms), not at 4 m/s (50 ms: the relaxed
  // force lags the law without any loss of grip).
  for (double V : {20.0, 4.0}) {
    DangerData dd(m);
    State X = straight(V);
    X(ix::phi) = -0.6;
    X(ix::v_y) = -0.05 * V;
    X = settled_forces(m, X);
    X.segment<4>(ix::F_fx) *= 0.3;
    dd.phi_c = -0.6;
    ImuSample lean;
    lean.f_S << 0.0, p.g * std::sin(-0.6), p.g * std::cos(-0.6);
    danger_step(m, dd, X, lean);
    BOOST_TEST(dd.ind.grip_deficit[0] > thr.deficit_sat);
    BOOST_TEST(dd.ind.deficit_valid[0] == (V > 10.0));  // per wheel: sigma_y of each tyre
    BOOST_TEST(dd.ind.deficit_valid[1] == (m.wheel[1].sigma_y <= thr.deficit_max_lag * V));
    BOOST_TEST(dd.ind.saturated[0] == (V > 10.0), "V = " << V);
  }
}

BOOST_AUTO_TEST_CASE(latch_latency_and_hysteresis) {
  WarningLatch l;
  l.on_samples = 4;
  l.off_samples = 3;
  const bool seq[] = {1, 1, 1, 0, 1, 1, 1, 1, 0, 0, 1, 0, 0, 0, 1};
  // Raised at the 4th consecutive true sample (k = 7), the single true at k = 10 resets the release
  // count, released at the 3rd consecutive false (k = 13); a lone true at k = 14 does not raise it.
  for (int k = 0; k < 15; ++k) {
    const bool w = l.update(seq[k]);
    const bool expect = k >= 7 && k < 13;
    BOOST_TEST(w == expect, "k = " << k);
  }
}

BOOST_AUTO_TEST_CASE(warnings_on_constructed_sequences) {
  const VehicleParams& p = test::gsxr1000();
  DangerThresholds thr;
  const DangerModel m(p, thr, kRate);
  const int on = static_cast<int>(std::lround(thr.latency * kRate));
  const int on_fall = static_cast<int>(std::lround(thr.fall_latency * kRate));
  // A fall: upright straight running, then the lean grows at 1 rad/s with no turn and no tyre load.
  {
    DangerData dd(m);
    int k_raise = -1;
    for (int k = 0; k < 100; ++k) {
      State X = straight(4.0);
      ImuSample imu;
      imu.f_S.z() = p.g;
      if (k >= 10) {
        X(ix::phi) = 0.2 + 0.005 * (k - 10);
        imu.w_S.x() = 1.0;
      }
      dd.phi_c = X(ix::phi);  // the IMU lean agrees with the estimate (constructed samples)
      danger_step(m, dd, settled_forces(m, X), imu);
      if (dd.warning[kFall] && k_raise < 0) k_raise = k;
      BOOST_TEST(!dd.warning[kLowside]);
      BOOST_TEST(!dd.warning[kHighside]);
    }
    BOOST_TEST(k_raise == 10 + on_fall - 1);  // the latency: raised at the on-th sample of the condition
  }
  // A lowside: a saturated front tyre at 30 deg lean.
  {
    DangerData dd(m);
    State X = straight(20.0);
    X(ix::phi) = -0.52;
    X(ix::F_fx) = -2.0 * m.model.loads.F_fz;  // beyond mu = 1.3 of the data
    int n_on = 0;
    ImuSample imu;
    imu.f_S.z() = p.g;
    for (int k = 0; k < on; ++k) {
      dd.phi_c = X(ix::phi);  // the IMU lean agrees with the estimate (constructed samples)
      danger_step(m, dd, X, imu);
      n_on += dd.warning[kLowside];
    }
    BOOST_TEST(dd.ind.saturated[0]);
    BOOST_TEST(n_on == 1);  // raised exactly at the on-th sample
  }
}

// The counter sees the allocations the monitor could make: operator new, new[], an over-aligned
// new and an Eigen dynamic vector (std::malloc through Eigen's aligned_malloc) each count.
BOOST_AUTO_TEST_CASE(allocation_counter_sees_new_and_eigen) {
  struct alignas(64) Wide {
    double v[8];
  };
#ifdef MOTO_TEST_ASAN
  BOOST_TEST_REQUIRE(g_hooks_installed != 0);  // the sanitizer took the counting hook
#endif
  long n = g_allocations.load();
  auto* i = new int(1);
  g_allocation_sink = i;
  BOOST_TEST(g_allocations.load() > n);
  delete i;
  n = g_allocations.load();
  auto* a = new double[3];
  g_allocation_sink = a;
  BOOST_TEST(g_allocations.load() > n);
  delete[] a;
  n = g_allocations.load();
  auto* w = new Wide;
  g_allocation_sink = w;
  BOOST_TEST(g_allocations.load() > n);
  delete w;
  n = g_allocations.load();
  {
    Eigen::VectorXd v = Eigen::VectorXd::Zero(64);
    g_allocation_sink = v.data();
    BOOST_TEST(g_allocations.load() > n);
  }
}

// With every rule off (the defaults), with the shipped rules on (shipped_rules) and with those and FL
// (fall_lean_follow 0.5), whose state reset() must clear too.
BOOST_AUTO_TEST_CASE(no_allocation_per_step_and_deterministic) {
  const VehicleParams& p = test::gsxr1000();
  for (int variant : {0, 1, 2}) {  // 0 the defaults, 1 the shipped rules, 2 those with FL (fall_lean_follow 0.5)
  DangerThresholds rules = variant == 0 ? DangerThresholds{} : shipped_rules();
  if (variant == 2) rules.fall_lean_follow = 0.5;
  const DangerModel m(p, rules, kRate);
  DangerData a(m), b(m);
  State X = straight(20.0);
  X(ix::phi) = -0.5;
  X(ix::v_y) = -0.4;
  ImuSample imu;
  imu.f_S << -3.0, 1.0, 9.0;
  imu.w_S << -0.3, 0.1, 0.25;
  const long before = g_allocations.load();
  for (int k = 0; k < 400; ++k) {
    imu.w_S.x() = -0.3 + 0.002 * k;  // a changing sample: lean, loads and latches move
    X(ix::phi) = -0.5 + 0.0005 * k;  // [rad] the estimate's lean moves too (FL differences it)
    danger_step(m, a, X, imu);
  }
  BOOST_TEST(g_allocations.load() == before);
  // The same sequence on a fresh workspace gives bit-identical indicators and warnings.
  for (int k = 0; k < 400; ++k) {
    imu.w_S.x() = -0.3 + 0.002 * k;
    X(ix::phi) = -0.5 + 0.0005 * k;
    danger_step(m, b, X, imu);
  }
  BOOST_TEST(a.ind.phi_imu == b.ind.phi_imu);
  BOOST_TEST(a.ind.utilisation[0] == b.ind.utilisation[0]);
  BOOST_TEST(a.ind.grip_deficit[1] == b.ind.grip_deficit[1]);
  BOOST_TEST(a.ind.roll_accel == b.ind.roll_accel);  // the w_x difference's state (reset with the workspace)
  BOOST_TEST(a.ind.roll_accel != 0.0);               // w_x changes every sample: 0.002 rad/s per 5 ms
  BOOST_TEST((a.warning == b.warning));
  BOOST_TEST(a.follow_lean_rate == b.follow_lean_rate);
  BOOST_TEST(a.follow_roll_rate == b.follow_roll_rate);
  if (variant == 2) BOOST_TEST(a.follow_roll_rate != 0.0);  // FL ran: w_x is never 0 for long
  // reset() of the used workspace: the sequence again gives b's figures bit for bit (the filters'
  // and differences' states, have_v_y and have_w_x included, back to a fresh workspace's).
  a.reset(m);
  for (int k = 0; k < 400; ++k) {
    imu.w_S.x() = -0.3 + 0.002 * k;
    X(ix::phi) = -0.5 + 0.0005 * k;
    danger_step(m, a, X, imu);
  }
  BOOST_TEST(a.ind.phi_imu == b.ind.phi_imu);
  BOOST_TEST(a.ind.v_y_rate == b.ind.v_y_rate);
  BOOST_TEST(a.ind.roll_accel == b.ind.roll_accel);
  BOOST_TEST(a.ind.stops_beyond_impact == b.ind.stops_beyond_impact);
  BOOST_TEST((a.warning == b.warning));
  // FL's low-passes and previous lean (monitor.cpp's reset): left over, they would differ from b's.
  BOOST_TEST(a.follow_lean_rate == b.follow_lean_rate);
  BOOST_TEST(a.follow_roll_rate == b.follow_roll_rate);
  }
}

BOOST_AUTO_TEST_CASE(front_saturating_during_a_rear_slide_is_a_lowside_at_once) {
  // A rear slide (a locked rear, past its peak) at 30 deg lean, then the front saturates 1 sample
  // later: both tyres slide; the lowside comes after the latency, not after rear_slide_lowside.
  const VehicleParams& p = test::gsxr1000();
  const DangerThresholds thr;
  const DangerModel m(p, thr, kRate);
  DangerData dd(m);
  const int on = static_cast<int>(std::lround(thr.latency * kRate));
  ImuSample imu;
  imu.f_S.z() = p.g;
  int k_raise = -1;
  for (int k = 0; k < 40 && k_raise < 0; ++k) {
    State X = straight(20.0);
    X(ix::phi) = -0.52;
    X(ix::thr_dot) = 0.0;  // rear locked
    X = settled_forces(m, X);
    if (k >= 1) X(ix::F_fx) = -2.0 * m.model.loads.F_fz;  // front beyond its peak from the next sample
    dd.phi_c = X(ix::phi);
    danger_step(m, dd, X, imu);
    BOOST_TEST(!dd.warning[kHighside]);
    if (dd.warning[kLowside]) k_raise = k;
  }
  BOOST_TEST(k_raise == 1 + on - 1);  // raised at the on-th sample of the front's saturation
}

// docs/danger_history.md, "Leads and false warnings on the 35 tuning runs": the force imbalance, the lean
// beyond what the ground's force carries. The specific force (0, f_y, f_z) in the rolled rear-body
// axes points atan(f_y / f_z) away from the body's vertical; on thin discs the ground force passes
// through the CoM when it lies along the body's vertical, so the imbalance is atan(f_y / f_z) at
// every lean (the estimate's lean drops out).
BOOST_AUTO_TEST_CASE(force_imbalance_of_thin_discs_is_the_specific_force_angle_at_any_lean) {
  const VehicleParams& p = test::gsxr1000();
  const DangerModel m(p, DangerThresholds{}, kRate);
  BOOST_TEST(m.crown_ss == 0.0);
  ImuSample imu;
  imu.f_S << 0.0, 1.5, 9.0;  // tilted 9.46 deg to the left of the body's vertical
  for (double phi : {-0.6, 0.0, 0.4}) {
    DangerData dd(m);
    State X = straight(20.0);
    X(ix::phi) = phi;
    danger_step(m, dd, X, imu);
    BOOST_TEST(std::abs(dd.ind.force_imbalance - std::atan(1.5 / 9.0)) < kTol, "phi = " << phi);
  }
}

// Round tyres: the machine rolls about its crown line, and the ground force through the contact
// point carries the lean when it passes through the CoM: at lean phi the CoM sits r_c up (the
// world's vertical) and (h_m - r_c) along the body's vertical from the contact point. A specific
// force along that line gives no imbalance at either lean (mirrored), one along the body's vertical
// about the angle between the two lines, atan(r_c sin(phi) / (h_m - r_c + r_c cos(phi))).
BOOST_AUTO_TEST_CASE(force_imbalance_of_round_tyres_vanishes_through_the_com) {
  const VehicleParams& p = test::gsxr1000_round();
  const DangerModel m(p, DangerThresholds{}, kRate);
  const double r = m.crown_ss, h = m.h_m;
  BOOST_TEST(r > 0.07);  // 0.075 m for the 0.06 / 0.09 m crowns
  double body_vertical[2] = {0.0, 0.0};  // [rad] imbalance of a force along the body's vertical, left / right
  for (double phi : {-0.7, 0.7}) {
    // The contact-to-CoM line in the rolled axes (y left, z up): the world's up is (sin phi, cos phi)
    // there for a lean phi > 0 to the right, so the CoM is at (r sin phi, r cos phi + h - r).
    const double y = r * std::sin(phi), z = r * std::cos(phi) + h - r;
    const double along = std::atan(y / z);  // its angle from the body's vertical
    DangerData dd(m);
    State X = straight(20.0);
    X(ix::phi) = phi;
    ImuSample imu;
    imu.f_S << 0.0, 10.0 * std::sin(along), 10.0 * std::cos(along);
    danger_step(m, dd, X, imu);
    BOOST_TEST(std::abs(dd.ind.force_imbalance) < kTol, "phi = " << phi);
    imu.f_S << 0.0, 0.0, 10.0;
    danger_step(m, dd, X, imu);
    // Along the body's vertical the force leans phi in the world; it carries the lean phi' whose
    // line to the CoM leans as much: atan((h_m - r_c) sin(phi') / (r_c + (h_m - r_c) cos(phi'))) = phi,
    // phi' = phi - imbalance, beyond phi (the line to the CoM leans less than the body).
    const double carried = phi - dd.ind.force_imbalance;
    BOOST_TEST(std::abs(std::atan((h - r) * std::sin(carried) / (r + (h - r) * std::cos(carried))) - phi) < kTol,
               "phi = " << phi);
    BOOST_TEST(dd.ind.force_imbalance * phi < 0.0);
    body_vertical[phi > 0.0] = dd.ind.force_imbalance;
  }
  BOOST_TEST(std::abs(body_vertical[0] + body_vertical[1]) < kTol);
}

// docs/danger.md, "Warnings": a saturated front at 30 deg lean (the fixed state of
// warnings_on_constructed_sequences) is a lowside only while the ground's force leaves the lean
// uncarried by front_force_imbalance to the side leaned (left: the force's lean right of the body's).
// The same imbalance to the other side (the force leaning further in than the body, -30 deg) keeps
// the gate shut: the gate is directional, not on |imbalance|. The right lean is the exact mirror
// (phi, f_y -> -phi, -f_y): the same imbalances negated, the same warning samples.
BOOST_AUTO_TEST_CASE(front_saturation_is_a_lowside_only_while_the_lean_is_uncarried) {
  const VehicleParams& p = test::gsxr1000();
  DangerThresholds thr;
  thr.front_force_imbalance = 25.0 * units::kDeg;
  const int on = static_cast<int>(std::lround(thr.latency * kRate));
  for (double side : {-1.0, 1.0}) {  // sgn of the lean: left, right
    State X = straight(20.0);
    X(ix::phi) = 0.52 * side;
    X(ix::F_fx) = -2.0 * DangerModel(p, thr, kRate).model.loads.F_fz;  // beyond mu = 1.3 of the data
    // tilt [deg] of the specific force away from the lean (to the right of the body's vertical in a
    // left lean): force imbalance tilt * side, i.e. tilt towards the side leaned
    for (double tilt : {-30.0, 0.0, 20.0, 30.0}) {
      for (bool gate : {true, false}) {
        DangerThresholds t = thr;
        if (!gate) t.front_force_imbalance = DangerThresholds{}.front_force_imbalance;  // -90 deg: always
        const DangerModel m(p, t, kRate);
        DangerData dd(m);
        ImuSample imu;
        imu.f_S << 0.0, side * p.g * std::sin(tilt * units::kDeg), p.g * std::cos(tilt * units::kDeg);
        int k_raise = -1;
        for (int k = 0; k < 40; ++k) {
          dd.phi_c = X(ix::phi);
          danger_step(m, dd, X, imu);
          BOOST_TEST(dd.ind.saturated[0]);
          BOOST_TEST(dd.saturation_side == static_cast<int>(side));
          if (dd.warning[kLowside] && k_raise < 0) k_raise = k;
        }
        BOOST_TEST(std::abs(dd.ind.force_imbalance - side * tilt * units::kDeg) < kTol, "side " << side);
        // uncarried by 30 deg >= 25: the latency; by 0 or 20 deg, or 30 deg to the other side: never;
        // without the gate: always
        const bool want = !gate || tilt >= 25.0;
        BOOST_TEST(k_raise == (want ? on - 1 : -1), "side " << side << " tilt " << tilt << " gate " << gate);
      }
    }
  }
}

/// Steps a fresh monitor on thresholds `t` for `n` samples at 34 deg (0.6 rad) lean to `side` (-1
/// left, +1 right), the rear wheel locked (kappa_r = -1) on the samples k where locked(k), the machine
/// rolling in (to the side leaned) at rate(k) [rad/s] read by the gyro; checks on every sample that
/// the lock is read as such (kappa_lock below 1: the rule on), the machine rolls, the front is not
/// saturated and no highside is raised. Returns the first sample with a lowside (-1: none).
template <class Locked, class Rate>
int first_rear_lock_lowside(const DangerThresholds& t, double side, int n, Locked locked, Rate rate) {
  const VehicleParams& p = test::gsxr1000();
  const DangerModel m(p, t, kRate);
  DangerData dd(m);
  const bool rule = t.kappa_lock < 1.0;
  int k_raise = -1;
  for (int k = 0; k < n; ++k) {
    ImuSample imu;
    imu.f_S << 0.0, p.g * std::sin(0.6 * side), p.g * std::cos(0.6 * side);  // load factor 1
    imu.w_S.x() = rate(k) * side;  // rolling further to the side leaned, in
    State X = straight(20.0);
    X(ix::phi) = 0.6 * side;
    if (locked(k)) X(ix::thr_dot) = 0.0;
    X = settled_forces(m, X);
    dd.phi_c = X(ix::phi);
    danger_step(m, dd, X, imu);
    BOOST_TEST(dd.ind.rear_locked == (rule && locked(k)));
    BOOST_TEST(dd.ind.rolling);
    BOOST_TEST(!dd.ind.saturated[0]);
    BOOST_TEST(!dd.warning[kHighside]);
    if (dd.warning[kLowside] && k_raise < 0) k_raise = k;
  }
  return k_raise;
}

/// The lock rule's thresholds of the tests below: kappa_lock 0.7, rear_lock_lowside 0.25 s (50
/// samples), the slide-and-divergence path (rear_slide_lowside) out of the way; K off.
DangerThresholds lock_rule() {
  DangerThresholds thr;
  thr.kappa_lock = 0.7;
  thr.rear_lock_lowside = 0.25;
  thr.rear_slide_lowside = 10.0;
  return thr;
}

// docs/danger.md, "Warnings": a rear wheel locked (kappa_r = -1: the wheel stopped) at 34 deg lean
// while the machine rolls in at 1 rad/s (impact lean in 0.45 s): a lowside once the lock has lasted
// rear_lock_lowside (50 samples at 200 Hz) in a row, after the latency; a lock released at 0.2 s (a
// rear-lock highside's) never is, nor is a held lock without the rule (kappa_lock 2: the monitor
// before). A lock released for one sample at 0.2 s and held again counts afresh from its new onset
// (50 more samples): the rule asks for one unbroken lock, not 50 locked samples in all. The right
// lean (phi, f_y, w_x -> -phi, -f_y, -w_x) warns at the same samples.
// docs/danger_history.md, "Monitor rules chosen on 193 runs", K (rear_lock_roll_rate 100 deg/s = 1.745 rad/s
// as shipped, rear_lock_class_bound 0.5 s = 100 samples): rolling in at 1 rad/s (57 deg/s, below the
// rate) the held lock is a lowside only at its 100th sample in a row plus the latency (sample 99 + 3
// = 102), the lock after the blip (from sample 41) not within the 130 samples (its 100th would be
// sample 140), and with the bound off never; rolling in at 2 rad/s (115 deg/s, above the rate) every
// case warns where it does without K. The impact lean is 0.22 s away at 2 rad/s: still rolling.
BOOST_AUTO_TEST_CASE(a_held_rear_lock_rolling_in_is_a_lowside_a_released_one_is_not) {
  const DangerThresholds thr = lock_rule();
  const int on = static_cast<int>(std::lround(thr.latency * kRate));
  const int n_lock = static_cast<int>(std::lround(thr.rear_lock_lowside * kRate));
  const int n_bound = 100;  // 0.5 s at 200 Hz
  enum Lock { held, released, blip };
  enum Class { k_off, k_bound, k_rate_only };  // K off; rate and bound; rate without the bound
  for (double side : {-1.0, 1.0}) {  // sgn of the lean: left, right
    for (double rate : {1.0, 2.0}) {  // [rad/s] inward roll rate
      for (Class cls : {k_off, k_bound, k_rate_only}) {
        for (Lock lock : {held, released, blip}) {
          for (bool rule : {true, false}) {
            DangerThresholds t = thr;
            if (!rule) t.kappa_lock = DangerThresholds{}.kappa_lock;
            if (cls != k_off) t.rear_lock_roll_rate = 100.0 * units::kDeg;
            if (cls == k_bound) t.rear_lock_class_bound = 0.5;
            const auto locked = [lock](int k) {
              return lock == held || (lock == released && k < 40) || (lock == blip && k != 40);
            };
            const int k_raise = first_rear_lock_lowside(t, side, 130, locked, [rate](int) { return rate; });
            // the lock's 50th sample in a row: 49 (held), 41 + 49 = 90 (after the blip), none (released);
            // below K's rate its 100th: 99 (held), 140 (after the blip: beyond the run), none without the bound
            const bool decided_by_rate = cls == k_off || rate > 1.5;
            const int n_need = decided_by_rate ? n_lock : cls == k_bound ? n_bound : 1000;
            const int k_held = lock == held ? n_need - 1 : lock == blip ? 41 + n_need - 1 : -1;
            const bool want = rule && k_held >= 0 && k_held + on - 1 < 130;
            BOOST_TEST(k_raise == (want ? k_held + on - 1 : -1),
                       "side " << side << " rate " << rate << " K " << cls << " lock " << lock << " rule " << rule);
          }
        }
      }
    }
  }
}

// docs/danger_history.md, "Monitor rules chosen on 193 runs", K at the shipped rate (100 deg/s, bound 0.5 s =
// 100 samples), a held lock: rolling in at 0.95 x the rate (95 deg/s) it is decided only by the bound,
// the lowside at sample 99 + 3 = 102; at 1.05 x (105 deg/s) and at exactly the rate (the test is >=,
// not >) by the rate, at the lock's 50th sample plus the latency, 49 + 3 = 52. The decision is read on
// every sample, not latched: at 105 deg/s with one sample (51, inside the latency after the 50th
// locked sample) at 95 deg/s the condition breaks there and holds again from 52, so the lowside comes
// 4 samples later, at 52 + 3 = 55 (a decision latched at sample 49 would give 52). Both leans alike.
BOOST_AUTO_TEST_CASE(the_lock_class_rate_is_read_while_the_lock_holds) {
  DangerThresholds t = lock_rule();
  t.rear_lock_roll_rate = 100.0 * units::kDeg;
  t.rear_lock_class_bound = 0.5;
  const double r = t.rear_lock_roll_rate;  // [rad/s]
  const auto held = [](int) { return true; };
  for (double side : {-1.0, 1.0}) {
    BOOST_TEST(first_rear_lock_lowside(t, side, 130, held, [r](int) { return 0.95 * r; }) == 102);
    BOOST_TEST(first_rear_lock_lowside(t, side, 130, held, [r](int) { return 1.05 * r; }) == 52);
    BOOST_TEST(first_rear_lock_lowside(t, side, 130, held, [r](int) { return r; }) == 52);
    BOOST_TEST(first_rear_lock_lowside(t, side, 130, held, [r](int k) { return k == 51 ? 0.95 * r : 1.05 * r; }) == 55);
  }
}

/// Steps a fresh monitor on thresholds `t` for `n` samples at 34 deg (0.6 rad) lean to `side`, rolling
/// in at 1 rad/s (57 deg/s: below K's 100 deg/s; the impact lean in 0.45 s; the roll imbalance 34 deg
/// on the straight path, diverging), the rear sliding on every sample: locked (the wheel stopped,
/// kappa_r = -1) while locked(k), else turning at half its rolling speed (kappa_r about -0.5: past its
/// peak, saturated, not locked at kappa_lock 0.7). Checks that reading on every sample; returns the
/// first sample with a lowside (-1: none).
template <class Locked>
int first_rear_slide_lowside(const DangerThresholds& t, double side, int n, Locked locked) {
  const VehicleParams& p = test::gsxr1000();
  const DangerModel m(p, t, kRate);
  DangerData dd(m);
  int k_raise = -1;
  for (int k = 0; k < n; ++k) {
    ImuSample imu;
    imu.f_S << 0.0, p.g * std::sin(0.6 * side), p.g * std::cos(0.6 * side);
    imu.w_S.x() = 1.0 * side;
    State X = straight(20.0);
    X(ix::phi) = 0.6 * side;
    X(ix::thr_dot) = locked(k) ? 0.0 : 0.5 * X(ix::thr_dot);
    X = settled_forces(m, X);
    dd.phi_c = X(ix::phi);
    danger_step(m, dd, X, imu);
    BOOST_TEST(dd.ind.rear_locked == locked(k));
    BOOST_TEST(dd.ind.saturated[1]);
    BOOST_TEST(!dd.ind.saturated[0]);
    BOOST_TEST(dd.ind.diverging);
    BOOST_TEST(!dd.warning[kHighside]);
    if (dd.warning[kLowside] && k_raise < 0) k_raise = k;
  }
  return k_raise;
}

/// [samples] the index of the first sample at which a slide begun at sample 0 has lasted `seconds`:
/// slide_time sums dt per saturated sample, so the sum is compared as the monitor compares it.
int slide_sample(double seconds) {
  double s = 0.0;
  int k = 0;
  for (s += 1.0 / kRate; s < seconds; s += 1.0 / kRate) ++k;
  return k;
}

// RL of docs/danger.md, "Warnings" (rear_lock_lean_deg; a candidate), with K as shipped (100 deg/s,
// bound 0.5 s = 100 samples): a held lock at 34 deg (0.6 rad) rolling in at 57 deg/s, below K's rate,
// is decided by the bound (sample 99 + 3 = 102) without RL and with a lean key above the lean (40 deg);
// with the key at or below the lean (30 deg; 0.6 rad exactly: the test is >=) at the lock's 50th
// sample plus the latency, 49 + 3 = 52. Both leans alike.
BOOST_AUTO_TEST_CASE(the_lock_lean_decides_a_held_lock) {
  DangerThresholds t = lock_rule();
  t.rear_lock_roll_rate = 100.0 * units::kDeg;
  t.rear_lock_class_bound = 0.5;
  const auto held = [](int) { return true; };
  const double rate = 1.0;  // [rad/s]
  for (double side : {-1.0, 1.0}) {
    for (double lean : {0.0, 40.0 * units::kDeg, 30.0 * units::kDeg, 0.6}) {
      t.rear_lock_lean = lean;
      const int want = lean > 0.0 && lean <= 0.6 ? 52 : 102;
      BOOST_TEST(first_rear_lock_lowside(t, side, 130, held, [rate](int) { return rate; }) == want,
                 "side " << side << " lean key " << lean);
    }
  }
}

// RL: a locked rear is judged by the lock's rules alone. With rear_slide_lowside as shipped (0.3 s) a
// rear locked from sample 0 while the machine rolls in, diverging, is a lowside of the long rear slide
// once the slide has lasted 0.3 s (sample slide_sample(0.3) plus the latency) without RL; with RL (the
// lean key 80 deg, never reached) the long slide is not read while the rear is locked and the lock's
// bound decides (102); with the key at 30 deg the lean does (52). A lock released at sample 40 (the
// rear sliding on, unlocked, its saturation unbroken): without RL the same long-slide sample; with
// RL the slide counts from the release, a lowside at 40 + slide_sample(0.3) plus the latency (the lock
// was too short for the lock branch). Both leans alike.
BOOST_AUTO_TEST_CASE(a_locked_rear_is_judged_by_the_lock_and_its_slide_is_timed_from_the_release) {
  DangerThresholds t = lock_rule();
  t.rear_slide_lowside = 0.3;
  t.rear_lock_roll_rate = 100.0 * units::kDeg;
  t.rear_lock_class_bound = 0.5;
  const int on = static_cast<int>(std::lround(t.latency * kRate));
  const int k_long = slide_sample(t.rear_slide_lowside) + on - 1;
  BOOST_TEST(k_long < 102);  // the long slide (62) comes before the lock's bound: the test separates them
  const auto held = [](int) { return true; };
  const auto released = [](int k) { return k < 40; };
  for (double side : {-1.0, 1.0}) {
    t.rear_lock_lean = 0.0;
    BOOST_TEST(first_rear_slide_lowside(t, side, 130, held) == k_long, "side " << side);
    BOOST_TEST(first_rear_slide_lowside(t, side, 130, released) == k_long, "side " << side);
    t.rear_lock_lean = 80.0 * units::kDeg;
    BOOST_TEST(first_rear_slide_lowside(t, side, 130, held) == 102, "side " << side);
    BOOST_TEST(first_rear_slide_lowside(t, side, 130, released) == 40 + k_long, "side " << side);
    t.rear_lock_lean = 30.0 * units::kDeg;
    BOOST_TEST(first_rear_slide_lowside(t, side, 130, held) == 52, "side " << side);
  }
}

/// LO of docs/danger.md, "Warnings": steps a fresh monitor on thresholds `t` for `n` samples leaning
/// lean(k) [rad] to `side`, rolling at rate(k) [rad/s] (positive: in, to the side leaned; the gyro's
/// w_x is rate(k) side), the rear wheel locked (kappa_r = -1) where locked(k), else rolling freely.
/// Checks that the lock is read as such and that no front saturation, highside nor fall enters. Returns the
/// first sample with a lowside (-1: none).
/// With yaw(k) [rad/s]: the vertical yaw rate psi_dot of a turn to the lean's side (sign folded in by side),
/// seen by the gyros in the rolled axes as (psi_dot sin phi, psi_dot cos phi) (LS's runs; 0: no turn).
template <class Lean, class Rate, class Locked, class Yaw>
int first_lock_onset_lowside(const DangerThresholds& t, double side, int n, Lean lean, Rate rate, Locked locked, Yaw yaw) {
  const VehicleParams& p = test::gsxr1000();
  const DangerModel m(p, t, kRate);
  DangerData dd(m);
  int k_raise = -1;
  for (int k = 0; k < n; ++k) {
    ImuSample imu;
    imu.f_S << 0.0, p.g * std::sin(lean(k) * side), p.g * std::cos(lean(k) * side);  // load factor 1
    imu.w_S.x() = rate(k) * side;
    imu.w_S.y() = yaw(k) * side * std::sin(lean(k) * side);
    imu.w_S.z() = yaw(k) * side * std::cos(lean(k) * side);
    State X = straight(20.0);
    X(ix::phi) = lean(k) * side;
    if (locked(k)) X(ix::thr_dot) = 0.0;
    X = settled_forces(m, X);
    dd.phi_c = X(ix::phi);
    danger_step(m, dd, X, imu);
    BOOST_TEST(dd.ind.rear_locked == locked(k));
    BOOST_TEST(!dd.ind.saturated[0]);
    BOOST_TEST(!dd.warning[kHighside]);
    BOOST_TEST(!dd.warning[kFall]);  // nor a fall (SC's keys set or not: the locked rear reads saturated)
    if (dd.warning[kLowside] && k_raise < 0) k_raise = k;
  }
  return k_raise;
}
template <class Lean, class Rate, class Locked>
int first_lock_onset_lowside(const DangerThresholds& t, double side, int n, Lean lean, Rate rate, Locked locked) {
  return first_lock_onset_lowside(t, side, n, lean, rate, locked, [](int) { return 0.0; });
}

// LO (rear_lock_onset_lean_deg; a candidate), with K as shipped (100 deg/s, bound 0.5 s = 100 samples):
// a lock held from sample 0 at 40 deg rolling in at 1 rad/s (57 deg/s, below K's rate; the impact lean
// in 0.35 s, rolling) is decided by the bound, 99 + 3 = 102, without LO and with the key above the
// lean (45 deg); with the key at or below it (36 deg; 40 deg exactly: the test is >=) from the lock's
// first sample, the lowside after the latency alone, 0 + 3 = 3. The onset is judged once, at the
// lock's first sample: begun rolling out (sample 0 at -1 rad/s, in from sample 1) or at 30 deg (40 deg
// from sample 1), the lock waits the bound (102; judged on every sample it would be 4). A lock at 40
// deg released at sample 2 (before the latency) and locked again from sample 10 at 30 deg is judged
// at its new onset: not steep, its bound at 10 + 102 = 112 (a flag kept over the release: 3). Both leans alike.
BOOST_AUTO_TEST_CASE(a_lock_begun_at_a_steep_lean_rolling_in_is_decided_at_its_onset) {
  DangerThresholds t = lock_rule();
  t.rear_lock_roll_rate = 100.0 * units::kDeg;
  t.rear_lock_class_bound = 0.5;
  const double steep = 40.0 * units::kDeg, shallow = 30.0 * units::kDeg;  // [rad]
  const auto held = [](int) { return true; };
  const auto in = [](int) { return 1.0; };  // [rad/s]
  const auto at = [](double phi) { return [phi](int) { return phi; }; };
  // With SC's keys set too (its speed gate open above these runs' speed), the same samples: a locked
  // rear reads saturated and SC asks no saturation within memory, so the two candidates meet only
  // through the class latch, which LO's lowside reaches first (docs/danger.md, "Warnings").
  for (double sc_speed : {0.0, 25.0}) {  // [m/s]
    t.slow_capsize_speed = sc_speed;
    t.slow_capsize_latency = sc_speed > 0.0 ? 0.25 : 0.0;
    for (double side : {-1.0, 1.0}) {
      for (double key : {0.0, 45.0 * units::kDeg, 36.0 * units::kDeg, steep}) {
        t.rear_lock_onset_lean = key;
        const int want = key > 0.0 && key <= steep ? 3 : 102;
        BOOST_TEST(first_lock_onset_lowside(t, side, 130, at(steep), in, held) == want, "side " << side << " key " << key << " SC " << sc_speed);
      }
      t.rear_lock_onset_lean = 36.0 * units::kDeg;
      BOOST_TEST(first_lock_onset_lowside(t, side, 130, at(steep), [](int k) { return k == 0 ? -1.0 : 1.0; }, held) == 102,
                 "side " << side);
      const auto late_steep = [steep, shallow](int k) { return k == 0 ? shallow : steep; };
      BOOST_TEST(first_lock_onset_lowside(t, side, 130, late_steep, in, held) == 102, "side " << side);
      const auto relean = [steep, shallow](int k) { return k < 10 ? steep : shallow; };
      const auto relocked = [](int k) { return k < 2 || k >= 10; };
      BOOST_TEST(first_lock_onset_lowside(t, side, 140, relean, in, relocked) == 112, "side " << side);
    }
  }
}

// LS (rear_lock_onset_imbalance_deg; a candidate) on LO at 36 deg, K as shipped (100 deg/s, bound 100
// samples): the lock held from sample 0 at 40 deg rolling in at 1 rad/s, as LO's case. Without a turn
// (phi_ss 0: the lean 40 deg beyond the steady turn's) LO decides it at its onset, 0 + 3 = 3, with LS at
// 0 deg or off, and waits the bound (102) with LS at 45 deg (the test is >=: at 40 deg, 3). In a turn whose
// path asks more lean than the machine has, the yaw rate of a steady turn at 52 deg at 20 m/s
// (psi_dot = g tan(52 deg) / 20 m/s; phi_ss above 50 deg and the imbalance below -10 deg, checked: 52 and
// -12 deg without a crown term), the lock is LS's swing: 102 with LS at 0 or -5 deg, 3 with LS off or at -30 deg.
// Judged once, at the lock's first sample: the turn at sample 0 only, 102; the turn from sample 1 only, 3.
BOOST_AUTO_TEST_CASE(a_steep_lock_short_of_the_steady_turn_is_not_decided_at_its_onset) {
  DangerThresholds t = lock_rule();
  t.rear_lock_roll_rate = 100.0 * units::kDeg;
  t.rear_lock_class_bound = 0.5;
  t.rear_lock_onset_lean = 36.0 * units::kDeg;
  const double steep = 40.0 * units::kDeg;  // [rad]
  const auto held = [](int) { return true; };
  const auto in = [](int) { return 1.0; };  // [rad/s]
  const auto at = [steep](int) { return steep; };
  const double r52 = test::gsxr1000().g * std::tan(52.0 * units::kDeg) / 20.0;  // [rad/s] steady turn at 52 deg
  // The sign of psi_dot that turns the path to the lean's side: the one whose phi_ss has the lean's sign.
  double turn = 0.0;
  for (double s : {-1.0, 1.0}) {
    const DangerModel m(test::gsxr1000(), t, kRate);
    DangerData dd(m);
    ImuSample imu;
    imu.f_S << 0.0, test::gsxr1000().g * std::sin(steep), test::gsxr1000().g * std::cos(steep);
    imu.w_S << 1.0, s * r52 * std::sin(steep), s * r52 * std::cos(steep);
    State X = straight(20.0);
    X(ix::phi) = steep;
    X(ix::thr_dot) = 0.0;
    X = settled_forces(m, X);
    dd.phi_c = X(ix::phi);
    danger_step(m, dd, X, imu);
    if (dd.ind.phi_ss > 0.0) {
      turn = s * r52;
      BOOST_TEST(dd.ind.phi_ss > 50.0 * units::kDeg);
      BOOST_TEST(dd.ind.roll_imbalance < -10.0 * units::kDeg);  // the lean short of the turn's
    }
  }
  BOOST_TEST_REQUIRE(turn != 0.0);
  const auto none = [](int) { return 0.0; };
  const auto turning = [turn](int) { return turn; };
  const auto first_only = [turn](int k) { return k == 0 ? turn : 0.0; };
  const auto after_first = [turn](int k) { return k == 0 ? 0.0 : turn; };
  const double off = -90.0 * units::kDeg;
  for (double side : {-1.0, 1.0}) {
    for (double key : {off, 0.0, 45.0 * units::kDeg, steep}) {
      t.rear_lock_onset_imbalance = key;
      BOOST_TEST(first_lock_onset_lowside(t, side, 130, at, in, held, none) == (key > steep ? 102 : 3), "side " << side << " key " << key);
    }
    for (double key : {off, -30.0 * units::kDeg, -5.0 * units::kDeg, 0.0}) {
      t.rear_lock_onset_imbalance = key;
      BOOST_TEST(first_lock_onset_lowside(t, side, 130, at, in, held, turning) == (key < -10.0 * units::kDeg ? 3 : 102),
                 "side " << side << " key " << key);
    }
    t.rear_lock_onset_imbalance = 0.0;
    BOOST_TEST(first_lock_onset_lowside(t, side, 130, at, in, held, first_only) == 102, "side " << side);
    BOOST_TEST(first_lock_onset_lowside(t, side, 130, at, in, held, after_first) == 3, "side " << side);
    // LO off: LS reads nothing (the reader refuses the key alone; the monitor ignores it).
    t.rear_lock_onset_lean = 0.0;
    BOOST_TEST(first_lock_onset_lowside(t, side, 130, at, in, held, none) == 102, "side " << side);
    t.rear_lock_onset_lean = 36.0 * units::kDeg;
  }
}

// docs/danger.md, "Warnings": the lock rule's inward side is the lean's at the lock's onset, not the
// lean's at the last saturation onset. Samples 0..1: the front and the rear saturate (forces at twice
// the load) at 17 deg to the right, the machine not rolling (too short for the latency: no warning),
// the front then released; from sample 2 the rear, still saturated (no new saturation onset), is
// locked at 34 deg to the left while the machine rolls left, in. The right-lean saturation is stale:
// the lock rolling in is a lowside at its 50th sample in a row plus the latency. Mirrored, the same.
BOOST_AUTO_TEST_CASE(a_rear_lock_rolls_in_to_its_own_lean_not_a_stale_saturations) {
  const VehicleParams& p = test::gsxr1000();
  DangerThresholds thr;
  thr.kappa_lock = 0.7;
  thr.rear_lock_lowside = 0.25;
  thr.rear_slide_lowside = 10.0;  // the slide-and-divergence path out of the way
  const DangerModel m(p, thr, kRate);
  const int on = static_cast<int>(std::lround(thr.latency * kRate));
  const int n_lock = static_cast<int>(std::lround(thr.rear_lock_lowside * kRate));
  for (double side : {-1.0, 1.0}) {  // sgn of the lock's lean
    DangerData dd(m);
    int k_raise = -1;
    for (int k = 0; k < 100; ++k) {
      const bool stale = k < 2;
      ImuSample imu;
      const double phi = stale ? -0.3 * side : 0.6 * side;
      imu.f_S << 0.0, p.g * std::sin(phi), p.g * std::cos(phi);
      imu.w_S.x() = stale ? 0.0 : side;
      State X = straight(20.0);
      X(ix::phi) = phi;
      if (!stale) X(ix::thr_dot) = 0.0;  // locked
      X = settled_forces(m, X);
      if (stale) X(ix::F_fx) = -2.0 * m.model.loads.F_fz;
      X(ix::F_rx) = -2.0 * m.model.loads.F_rz;  // the rear saturated throughout
      dd.phi_c = X(ix::phi);
      danger_step(m, dd, X, imu);
      BOOST_TEST(dd.ind.saturated[0] == stale);
      BOOST_TEST(dd.ind.saturated[1]);
      BOOST_TEST(dd.ind.rear_locked == !stale);
      BOOST_TEST(dd.saturation_side == -static_cast<int>(side));  // the stale side, never renewed
      BOOST_TEST(!dd.warning[kHighside]);
      BOOST_TEST(!dd.warning[kFall]);
      if (dd.warning[kLowside] && k_raise < 0) k_raise = k;
    }
    BOOST_TEST(dd.rear_side == static_cast<int>(side));
    BOOST_TEST(k_raise == 2 + n_lock - 1 + on - 1, "side " << side);
  }
}

// A rear wheel spinning at kappa_r = 0.6 (turning 1.6 times the free-rolling speed) while the
// machine rolls in: a lowside after the latency; rolling out (towards upright) it is none. The right
// lean (phi, f_y, w_x -> -phi, -f_y, -w_x) warns at the same samples.
BOOST_AUTO_TEST_CASE(a_spinning_rear_rolling_in_is_a_lowside) {
  const VehicleParams& p = test::gsxr1000();
  DangerThresholds thr;
  thr.kappa_spin = 0.5;
  thr.rear_slide_lowside = 10.0;
  const DangerModel m(p, thr, kRate);
  const int on = static_cast<int>(std::lround(thr.latency * kRate));
  for (double side : {-1.0, 1.0}) {  // sgn of the lean: left, right
    for (double w_x : {side, -side}) {  // rolling in, out
      DangerData dd(m);
      ImuSample imu;
      imu.f_S << 0.0, p.g * std::sin(0.6 * side), p.g * std::cos(0.6 * side);
      imu.w_S.x() = w_x;
      int k_raise = -1;
      for (int k = 0; k < 40; ++k) {
        State X = straight(20.0);
        X(ix::phi) = 0.6 * side;
        X(ix::thr_dot) *= 1.6;
        X = settled_forces(m, X);
        dd.phi_c = X(ix::phi);
        danger_step(m, dd, X, imu);
        BOOST_TEST(std::abs(dd.ind.kappa_r - 0.6) < 0.01);  // free rolling has a rolling-resistance slip of order 1e-3
        BOOST_TEST(dd.ind.rear_spinning);
        if (dd.warning[kLowside] && k_raise < 0) k_raise = k;
      }
      BOOST_TEST(dd.rear_side == static_cast<int>(side));
      BOOST_TEST(k_raise == (w_x == side ? on - 1 : -1), "side " << side << " w_x " << w_x);
    }
  }
}

// docs/danger_history.md, "Monitor rules chosen on 55 runs": the roll acceleration is the sample difference
// of w_x low-passed by backward Euler with roll_accel_tau, r_k = r_{k-1} + (dw_x / dt - r_{k-1}) a,
// a = dt / (tau + dt), 0 at the first sample; for w_x growing at c from k = 1 on, r_k = c (1 - (1 -
// a)^k). The stopping test is phi_dot^2 >= 2 max(0, decel) (impact_roll - phi sgn(phi_dot)) with
// decel = -roll_accel sgn(phi_dot). Both leans (the mirror negates w_x, c and phi): the same flags.
BOOST_AUTO_TEST_CASE(roll_acceleration_and_stopping_lean_by_hand) {
  const VehicleParams& p = test::gsxr1000();
  const DangerThresholds thr;
  const DangerModel m(p, thr, kRate);
  const double a = m.dt / (thr.roll_accel_tau + m.dt);
  for (double side : {-1.0, 1.0}) {
    // [rad/s^2] along the roll: 0 steady, < 0 slowing, > 0 speeding up; -1.9 / -2.3 bracket the
    // boundary at the last sample (below)
    for (double c : {0.0, -1.0, -1.9, -2.3, -4.0, 3.0}) {
      DangerData dd(m);
      const State X = [&] {
        State s = straight(20.0);
        s(ix::phi) = 0.26 * side;  // 15 deg
        return s;
      }();
      for (int k = 0; k < 30; ++k) {
        ImuSample imu;
        imu.f_S.z() = p.g;
        imu.w_S.x() = side * (2.1 + c * m.dt * k);
        dd.phi_c = X(ix::phi);
        danger_step(m, dd, X, imu);
        const double r = side * c * (1.0 - std::pow(1.0 - a, k));  // closed form above; k = 0: 0
        // w_x (|w_x| <= 3 rad/s) is rounded to 2.2e-16 relative, 6.7e-16 rad/s; its difference over
        // dt = 5 ms carries 2 x 6.7e-16 / 0.005 = 2.7e-13 rad/s^2, and the filter's gains a (1 - a)^j sum
        // to <= 1, so r_k is off the closed form by <= 2.7e-13, plus each step's own rounding (30 steps x
        // 4 rad/s^2 x 2.2e-16 = 2.6e-14) and the pow's few ulps of |c| <= 4
        BOOST_TEST(std::abs(dd.ind.roll_accel - r) < 1e-12, "k " << k << " c " << c);
        const double w = std::abs(imu.w_S.x()), decel = std::max(0.0, -r * side);
        const bool stops_beyond = w * w >= 2.0 * decel * (thr.impact_roll - 0.26);
        BOOST_TEST(dd.ind.stops_beyond_impact == stops_beyond, "k " << k << " c " << c);
      }
      // At the last sample (k = 29) r = 0.9985 c (0.8^29 = 0.0015 of c left) and the rate is w =
      // 2.1 + 0.145 c with 0.787 rad (45 deg) to the impact lean: the roll stops beyond it while
      // (2.1 + 0.145 c)^2 >= -2 x 0.9985 c x 0.787, i.e. for c >= -2.063 rad/s^2 (w = 1.80 rad/s there)
      BOOST_TEST(dd.ind.stops_beyond_impact == (c > -2.063), "c " << c);
    }
  }
}

// docs/danger_history.md, "Monitor rules chosen on 55 runs": a front saturated at 15 deg of lean with the
// ground's force along the body's vertical (force imbalance 0: the 25 deg gate shut) is a lowside
// after the latency when the machine rolls in at front_slide_roll_rate or faster and the roll would
// not stop before the impact lean (steady, or slowing at 1 rad/s^2); not when it slows at 4 rad/s^2
// (it stops at 15 + 2.2^2 / 8 rad = 50 deg), not rolling in at 1.5 rad/s, not rolling out, and never
// with the rule off. For 20 samples before the front saturates the machine rolls already (the roll
// acceleration settled; a fall's latency, 30 samples, not reached). Left and right: the same samples.
BOOST_AUTO_TEST_CASE(a_saturated_front_rolling_in_fast_is_a_lowside_below_the_gate) {
  const VehicleParams& p = test::gsxr1000();
  DangerThresholds thr;
  thr.front_force_imbalance = 25.0 * units::kDeg;
  thr.front_slide_roll_rate = 110.0 * units::kDeg;
  const int on = static_cast<int>(std::lround(thr.latency * kRate));
  constexpr int k_sat = 20;
  struct Case {
    double w0, c;  // [rad/s] inward roll rate at sample k_sat, [rad/s^2] its rate of change (< 0 slowing)
    bool want;
  };
  const Case cases[] = {{2.2, 0.0, true}, {2.2, -1.0, true}, {2.2, -4.0, false}, {1.5, 0.0, false}, {-2.2, 0.0, false}};
  for (double side : {-1.0, 1.0}) {
    for (const Case& cs : cases) {
      for (bool rule : {true, false}) {
        DangerThresholds t = thr;
        if (!rule) t.front_slide_roll_rate = 0.0;
        const DangerModel m(p, t, kRate);
        DangerData dd(m);
        int k_raise = -1;
        for (int k = 0; k < 40; ++k) {
          State X = straight(20.0);
          X(ix::phi) = 0.26 * side;
          X = settled_forces(m, X);
          if (k >= k_sat) X(ix::F_fx) = -2.0 * m.model.loads.F_fz;  // beyond mu = 1.3 of the data
          ImuSample imu;
          imu.f_S << 0.0, 0.0, p.g;  // along the body's vertical (rear-body axes)
          imu.w_S.x() = side * (cs.w0 + cs.c * m.dt * (k - k_sat));
          dd.phi_c = X(ix::phi);
          danger_step(m, dd, X, imu);
          BOOST_TEST(dd.ind.saturated[0] == (k >= k_sat));
          BOOST_TEST(!dd.ind.saturated[1]);
          BOOST_TEST(std::abs(dd.ind.force_imbalance) < 1.0 * units::kDeg);  // the gate shut
          BOOST_TEST(!dd.warning[kHighside]);
          BOOST_TEST(!dd.warning[kFall]);
          if (dd.warning[kLowside] && k_raise < 0) k_raise = k;
        }
        BOOST_TEST(k_raise == (rule && cs.want ? k_sat + on - 1 : -1),
                   "side " << side << " w0 " << cs.w0 << " c " << cs.c << " rule " << rule);
      }
    }
  }
}

// docs/danger_history.md, "Monitor rules chosen on 55 runs": the front-slide rule's guards. With the gate
// shut (force imbalance 0), a front saturated from sample 25 on while the machine rolls in at 2.2
// rad/s (steady: the roll would not stop before the impact lean) is no lowside (1) during a rear
// slide of its own (the rear locked, past its peak, from sample 0, the front gripping for 25 samples,
// longer than common_slide's 20: the highside's case, whose front the rolling, yawing machine
// loads) and (2) at 8 deg of lean, below lean_min (9.7 deg); the same run at 15 deg without the
// rear slide warns after the latency (the control). Left and right: the same samples.
BOOST_AUTO_TEST_CASE(the_front_slide_rule_is_off_in_a_rear_slide_and_below_lean_min) {
  const VehicleParams& p = test::gsxr1000();
  DangerThresholds thr;
  thr.front_force_imbalance = 25.0 * units::kDeg;
  thr.front_slide_roll_rate = 110.0 * units::kDeg;
  thr.rear_slide_lowside = 10.0;  // the slide-and-divergence path out of the way
  const int on = static_cast<int>(std::lround(thr.latency * kRate));
  constexpr int k_sat = 25;
  BOOST_TEST(k_sat * (1.0 / kRate) > thr.common_slide);  // the front saturates as the slide's consequence
  BOOST_TEST(8.0 * units::kDeg < thr.lean_min);
  struct Case {
    double lean;  // [rad]
    bool rear_locked, want;
  };
  const Case cases[] = {{0.26, false, true}, {0.26, true, false}, {8.0 * units::kDeg, false, false}};
  const DangerModel m(p, thr, kRate);
  for (double side : {-1.0, 1.0}) {
    for (const Case& cs : cases) {
      DangerData dd(m);
      int k_raise = -1;
      for (int k = 0; k < 45; ++k) {
        State X = straight(20.0);
        X(ix::phi) = cs.lean * side;
        if (cs.rear_locked) X(ix::thr_dot) = 0.0;
        X = settled_forces(m, X);
        if (k >= k_sat) X(ix::F_fx) = -2.0 * m.model.loads.F_fz;
        ImuSample imu;
        imu.f_S << 0.0, 0.0, p.g;  // along the body's vertical: the gate shut
        imu.w_S.x() = side * 2.2;  // rolling in, steady
        dd.phi_c = X(ix::phi);
        danger_step(m, dd, X, imu);
        BOOST_TEST(dd.ind.saturated[0] == (k >= k_sat));
        BOOST_TEST(dd.ind.saturated[1] == cs.rear_locked);
        if (k >= k_sat) BOOST_TEST((dd.ind.rolling && dd.ind.stops_beyond_impact));  // the rule's roll holds
        BOOST_TEST(!dd.warning[kHighside]);
        BOOST_TEST(!dd.warning[kFall]);
        if (dd.warning[kLowside] && k_raise < 0) k_raise = k;
      }
      BOOST_TEST(k_raise == (cs.want ? k_sat + on - 1 : -1),
                 "side " << side << " lean " << cs.lean << " rear locked " << cs.rear_locked);
    }
  }
}

// docs/danger_history.md, "Monitor rules chosen on 55 runs": a rear slide of its own (the rear locked, past
// its peak, for 5 samples at 30 deg of lean, the front gripping), then the rear released and the
// machine rolling out (to the other side) at w: a highside after the latency only at w >=
// highside_roll_rate (215 deg/s, 3.75 rad/s): at 4 rad/s, not at 3 rad/s (a regrip the rider
// survives); with the rule off at both. Left and right lean: the same samples.
BOOST_AUTO_TEST_CASE(a_highside_needs_the_snaps_roll_rate) {
  const VehicleParams& p = test::gsxr1000();
  DangerThresholds thr;
  thr.highside_roll_rate = 215.0 * units::kDeg;
  const int on = static_cast<int>(std::lround(thr.latency * kRate));
  constexpr int k_out = 5;
  for (double side : {-1.0, 1.0}) {
    for (double w : {3.0, 4.0}) {
      for (bool rule : {true, false}) {
        DangerThresholds t = thr;
        if (!rule) t.highside_roll_rate = 0.0;
        const DangerModel m(p, t, kRate);
        DangerData dd(m);
        int k_raise = -1;
        for (int k = 0; k < 30; ++k) {
          step_leaning(m, dd, side, k < k_out, k < k_out ? 0.0 : -side * w);  // rolling out after the release
          if (k < k_out) BOOST_TEST(dd.ind.saturated[1]);
          BOOST_TEST(!dd.ind.saturated[0]);
          BOOST_TEST(!dd.warning[kLowside]);
          if (dd.warning[kHighside] && k_raise < 0) k_raise = k;
        }
        const bool want = !rule || w >= 3.75;
        BOOST_TEST(k_raise == (want ? k_out + on - 1 : -1), "side " << side << " w " << w << " rule " << rule);
      }
    }
  }
}

namespace {
/// The yaw rate psi_dot [rad/s] at which one monitor step at v_x 20 m/s and lean phi [rad] reads the
/// steady-turn lean phi_ss = phi - below [rad] (secant on phi_ss_at, from the thin-disc guess).
double yaw_rate_for(const DangerModel& m, double phi, double below) {
  const double target = phi - std::copysign(below, phi);
  double x0 = -std::tan(target) * m.g / 20.0, x1 = 1.05 * x0;
  double f0 = phi_ss_at(m, x0, phi) - target, f1 = phi_ss_at(m, x1, phi) - target;
  for (int i = 0; i < 20 && std::abs(f1) > 1e-12; ++i) {
    const double x2 = x1 - f1 * (x1 - x0) / (f1 - f0);
    x0 = x1, f0 = f1, x1 = x2, f1 = phi_ss_at(m, x1, phi) - target;
  }
  return x1;
}
}  // namespace

// docs/danger_history.md, "Monitor rules chosen on 85 runs", H: a machine at 30 deg of lean in a steady turn
// whose steady lean follows 4 deg behind (roll imbalance 4 deg: below roll_imbalance's 10, the old
// fall rule shut), rolling on into the turn at 1 rad/s (the impact lean 0.53 s away), tyres gripping:
// a fall after fall_turn_latency (0.2 s, 40 samples: raised at sample 39) when the roll does not
// slow; not when it slows at 2 rad/s^2 (it would stop after 1 / 4 rad = 14 deg more, at 44 deg,
// once the filter has settled), not at 1 deg of imbalance (below fall_stop_imbalance 2 deg), not
// rolling towards upright, never with the rule off; with fall_turn_latency below fall_latency at the
// fall latency (30 samples: sample 29). Left and right: the same samples.
BOOST_AUTO_TEST_CASE(a_capsize_out_of_a_steady_turn_is_a_fall) {
  const VehicleParams& p = test::gsxr1000();
  DangerThresholds thr;
  thr.fall_stop_imbalance = 2.0 * units::kDeg;
  thr.fall_turn_latency = 0.2;
  const int n_turn = static_cast<int>(std::lround(thr.fall_turn_latency * kRate));
  const int n_fall = static_cast<int>(std::lround(thr.fall_latency * kRate));
  struct Case {
    double below, w0, c, turn_latency;  // [rad] phi - phi_ss; [rad/s] roll rate into the turn; [rad/s^2]; [s]
    bool rule;
    int want;  // sample of the fall warning, -1: none
  };
  const double d4 = 4.0 * units::kDeg, d1 = 1.0 * units::kDeg;
  const Case cases[] = {{d4, 1.0, 0.0, 0.2, true, n_turn - 1}, {d4, 1.0, -2.0, 0.2, true, -1},
                        {d1, 1.0, 0.0, 0.2, true, -1},          {d4, -1.0, 0.0, 0.2, true, -1},
                        {d4, 1.0, 0.0, 0.2, false, -1},         {d4, 1.0, 0.0, 0.1, true, n_fall - 1}};
  for (double side : {-1.0, 1.0}) {
    for (const Case& cs : cases) {
      DangerThresholds t = thr;
      t.fall_turn_latency = cs.turn_latency;
      if (!cs.rule) t.fall_stop_imbalance = 0.0;
      const DangerModel m(p, t, kRate);
      const double phi = 0.52 * side;
      const double psi_dot = yaw_rate_for(m, phi, cs.below);
      DangerData dd(m);
      int k_raise = -1;
      for (int k = 0; k < 60; ++k) {
        State X = straight(20.0);
        X(ix::phi) = phi;
        X = settled_forces(m, X);
        ImuSample imu;
        imu.f_S << 0.0, p.g * std::sin(phi), p.g * std::cos(phi);
        imu.w_S << side * (cs.w0 + cs.c * m.dt * k), psi_dot * std::sin(phi), psi_dot * std::cos(phi);
        dd.phi_c = X(ix::phi);
        danger_step(m, dd, X, imu);
        BOOST_TEST(!dd.ind.saturated[0]);
        BOOST_TEST(!dd.ind.saturated[1]);
        BOOST_TEST(!dd.ind.diverging);  // the old fall rule stays shut
        // yaw_rate_for's secant stops at |phi_ss - target| <= 1e-12 rad, and the monitor evaluates
        // phi_ss by the same closed form (a few ulps of 0.5 rad); 1e-9 rad is kTol's room for libm.
        if (cs.w0 > 0.0) BOOST_TEST(std::abs(dd.ind.roll_imbalance - cs.below) < kTol);
        BOOST_TEST(!dd.warning[kLowside]);
        BOOST_TEST(!dd.warning[kHighside]);
        if (dd.warning[kFall] && k_raise < 0) k_raise = k;
      }
      BOOST_TEST(k_raise == cs.want, "side " << side << " below " << cs.below << " w0 " << cs.w0 << " c " << cs.c
                                             << " latency " << cs.turn_latency << " rule " << cs.rule);
    }
  }
}

// docs/danger_history.md, "Monitor rules chosen on 193 runs", G: at 30 deg of lean, no yaw (phi_ss 0, the
// roll imbalance 30 deg) and rolling on into the lean at 1 rad/s (the impact lean 0.52 s away), the
// fall condition holds from sample 0 and the fall is raised at fall_latency's 30th sample (29). A rear
// saturation (the wheel locked, past its peak; kappa_lock off, so no lock rule) of n samples from
// sample 20, inside that latency: without G every saturated sample bars the fall (none within the
// 60 samples, the memory 300 samples); with fall_saturation_min 0.02 s (4 samples) a 2- or 3-sample
// saturation does not (the fall at 29), a 4-sample one bars it from its 4th sample (23: none); with
// 0.03 s (6 samples) the 4-sample one does not bar either (29). No lowside or highside: the front
// grips and the rear is no rear slide (rear_slide_min 0.03 s, shipped_rules). Left and right alike.
BOOST_AUTO_TEST_CASE(a_saturation_too_short_does_not_bar_a_fall) {
  const VehicleParams& p = test::gsxr1000();
  struct Case {
    double fall_min;  // [s] fall_saturation_min
    int n_sat;        // samples of the rear's saturation from sample 20
    int want;         // sample of the fall warning, -1: none
  };
  const Case cases[] = {{0.0, 2, -1}, {0.0, 0, 29}, {0.02, 2, 29}, {0.02, 3, 29},
                        {0.02, 4, -1}, {0.03, 4, 29}, {0.03, 6, -1}};
  for (double side : {-1.0, 1.0}) {
    for (const Case& cs : cases) {
      DangerThresholds t = shipped_rules();
      t.fall_saturation_min = cs.fall_min;
      const DangerModel m(p, t, kRate);
      DangerData dd(m);
      int k_raise = -1;
      for (int k = 0; k < 60; ++k) {
        const bool sat = k >= 20 && k < 20 + cs.n_sat;
        State X = straight(20.0);
        X(ix::phi) = 0.52 * side;
        if (sat) X(ix::thr_dot) = 0.0;
        X = settled_forces(m, X);
        ImuSample imu;
        imu.f_S << 0.0, p.g * std::sin(0.52 * side), p.g * std::cos(0.52 * side);
        imu.w_S.x() = side;
        dd.phi_c = X(ix::phi);
        danger_step(m, dd, X, imu);
        BOOST_TEST(dd.ind.saturated[1] == sat);
        BOOST_TEST(!dd.ind.saturated[0]);
        BOOST_TEST(dd.ind.diverging);
        BOOST_TEST(!dd.warning[kLowside]);
        BOOST_TEST(!dd.warning[kHighside]);
        if (dd.warning[kFall] && k_raise < 0) k_raise = k;
      }
      BOOST_TEST(k_raise == cs.want, "side " << side << " fall_saturation_min " << cs.fall_min << " n " << cs.n_sat);
    }
  }
}

// docs/danger_history.md, "Monitor rules chosen on 85 runs", W: at 30 deg of lean the rear saturates (locked,
// past its peak) for n_r samples with the front gripping, then grips; the front saturates at sample
// 12 (outside common_slide's escape, the rear no longer saturated then). With rear_slide_min 0.03 s
// (6 samples) a 2-sample rear saturation is no rear slide: the front's lowside after the latency
// (sample 12 + 4 - 1 = 15); a 10-sample one is a rear slide of its own and blocks it, as without the
// rule both do. Left and right: the same samples.
BOOST_AUTO_TEST_CASE(a_brief_rear_saturation_does_not_block_the_front) {
  const VehicleParams& p = test::gsxr1000();
  DangerThresholds thr;
  thr.rear_slide_min = 0.03;
  const int on = static_cast<int>(std::lround(thr.latency * kRate));
  constexpr int k_front = 12;
  for (double side : {-1.0, 1.0}) {
    for (int n_r : {2, 10}) {
      for (bool rule : {true, false}) {
        DangerThresholds t = thr;
        if (!rule) t.rear_slide_min = 0.0;
        const DangerModel m(p, t, kRate);
        DangerData dd(m);
        int k_raise = -1;
        for (int k = 0; k < 40; ++k) {
          step_leaning(m, dd, side, k < n_r, 0.0, k >= k_front);
          BOOST_TEST(dd.ind.saturated[1] == (k < n_r));
          BOOST_TEST(dd.ind.saturated[0] == (k >= k_front));
          BOOST_TEST(!dd.warning[kHighside]);
          BOOST_TEST(!dd.warning[kFall]);
          if (dd.warning[kLowside] && k_raise < 0) k_raise = k;
        }
        const bool want = rule && n_r * (1.0 / kRate) < t.rear_slide_min;
        BOOST_TEST(k_raise == (want ? k_front + on - 1 : -1), "side " << side << " n_r " << n_r << " rule " << rule);
      }
    }
  }
}

// docs/danger_history.md, "Monitor rules chosen on 85 runs", Q: a rear slide of its own 0.35 s long (locked,
// past its peak, beyond rear_slide_lowside 0.3 s) at 30 deg of lean on a straight path (phi_ss 0),
// the rear gripping again, and n_wait samples later the machine rolling in at 1 rad/s (diverging,
// the roll imbalance 30 deg): a lowside after the latency while the roll starts within
// rear_slide_lowside_memory (0.3 s, 60 samples) of the rear's last saturated sample: at 20 samples,
// not at 100; without the rule (the full memory, 1.5 s) at both. Left and right: the same samples.
BOOST_AUTO_TEST_CASE(a_long_rear_slides_lowside_follows_the_slide) {
  const VehicleParams& p = test::gsxr1000();
  DangerThresholds thr;
  thr.rear_slide_lowside_memory = 0.3;
  const int on = static_cast<int>(std::lround(thr.latency * kRate));
  constexpr int n_slide = 70;
  for (double side : {-1.0, 1.0}) {
    for (int n_wait : {20, 100}) {
      for (bool rule : {true, false}) {
        DangerThresholds t = thr;
        if (!rule) t.rear_slide_lowside_memory = 0.0;
        const DangerModel m(p, t, kRate);
        DangerData dd(m);
        const int k_roll = n_slide + n_wait;
        int k_raise = -1;
        for (int k = 0; k < k_roll + 20; ++k) {
          step_leaning(m, dd, side, k < n_slide, k >= k_roll ? side * 1.0 : 0.0);
          BOOST_TEST(dd.ind.saturated[1] == (k < n_slide));
          BOOST_TEST(!dd.ind.saturated[0]);
          if (k >= k_roll) BOOST_TEST(dd.ind.diverging);
          BOOST_TEST(!dd.warning[kHighside]);
          if (dd.warning[kLowside] && k_raise < 0) k_raise = k;
        }
        const bool want = !rule || n_wait * (1.0 / kRate) <= t.rear_slide_lowside_memory;
        BOOST_TEST(k_raise == (want ? k_roll + on - 1 : -1), "side " << side << " wait " << n_wait << " rule " << rule);
      }
    }
  }
}

// "Monitor rules chosen on 85 runs", hygiene: a non-finite gyro or sideslip sample leaves the
// roll-acceleration, sideslip-rate and complementary-lean filters as they were (before, one NaN
// w_x made roll_accel NaN until reset, which shut the front-slide rule for good); the next finite
// sample's difference is 0 and the filters run on. One NaN (or infinite) sample at k = 20 in a
// steady roll at 2.2 rad/s: every other sample's filters are finite, roll_accel and v_y_rate exactly
// 0 after it (w_x and v_y steady, the restarted difference 0). The rules' state through such a
// sample: a_non_finite_sample_holds_the_rules_state.
BOOST_AUTO_TEST_CASE(a_non_finite_sample_does_not_poison_the_filters) {
  const VehicleParams& p = test::gsxr1000();
  const DangerModel m(p, DangerThresholds{}, kRate);
  for (bool bad_gyro : {true, false}) {
    DangerData dd(m);
    for (int k = 0; k < 40; ++k) {
      State X = straight(20.0);
      X(ix::phi) = 0.26;
      ImuSample imu;
      imu.f_S.z() = p.g;
      imu.w_S.x() = 2.2;
      if (k == 20) {
        if (bad_gyro) imu.w_S.x() = std::numeric_limits<double>::quiet_NaN();
        else X(ix::v_y) = std::numeric_limits<double>::infinity();
      }
      danger_step(m, dd, X, imu);
      if (k != 20) {
        BOOST_TEST(std::isfinite(dd.ind.roll_accel), "k " << k);
        BOOST_TEST(std::isfinite(dd.ind.v_y_rate), "k " << k);
        BOOST_TEST(std::isfinite(dd.ind.phi_imu), "k " << k);
      }
      if (k > 20) BOOST_TEST(dd.ind.roll_accel == 0.0);  // steady w_x, the restarted difference 0
      if (k > 20) BOOST_TEST(dd.ind.v_y_rate == 0.0);    // v_y steady
    }
    BOOST_TEST(dd.ind.stops_beyond_impact);  // the rule that reads roll_accel still sees the roll
  }
}

// "Monitor rules chosen on 85 runs", H: the capsize's fall is held by the fall latch's hysteresis.
// The capsize of a_capsize_out_of_a_steady_turn_is_a_fall for 50 samples (raised at sample 39),
// then the roll stops (w_x 0: not rolling, the condition false from sample 50): the fall stays up
// for release (0.5 s, 100 samples) less one and is released at the 100th false sample, 149; a
// capsize condition broken for one sample restarts its count (raised 40 samples after the break).
BOOST_AUTO_TEST_CASE(a_capsize_fall_is_released_after_the_release_time) {
  const VehicleParams& p = test::gsxr1000();
  DangerThresholds thr;
  thr.fall_stop_imbalance = 2.0 * units::kDeg;
  thr.fall_turn_latency = 0.2;
  const DangerModel m(p, thr, kRate);
  const int n_turn = static_cast<int>(std::lround(thr.fall_turn_latency * kRate));
  const int n_off = static_cast<int>(std::lround(thr.release * kRate));
  for (double side : {-1.0, 1.0}) {
    const double phi = 0.52 * side;
    const double psi_dot = yaw_rate_for(m, phi, 4.0 * units::kDeg);
    for (int k_break : {-1, 20}) {  // -1: no break; 20: w_x 0 at sample 20 only
      DangerData dd(m);
      int k_raise = -1, k_release = -1;
      for (int k = 0; k < 200; ++k) {
        State X = straight(20.0);
        X(ix::phi) = phi;
        X = settled_forces(m, X);
        ImuSample imu;
        imu.f_S << 0.0, p.g * std::sin(phi), p.g * std::cos(phi);
        const bool rolling = k < 50 + (k_break < 0 ? 0 : n_turn) && k != k_break;
        imu.w_S << (rolling ? side : 0.0), psi_dot * std::sin(phi), psi_dot * std::cos(phi);
        dd.phi_c = X(ix::phi);
        danger_step(m, dd, X, imu);
        if (dd.warning[kFall] && k_raise < 0) k_raise = k;
        if (k_raise >= 0 && !dd.warning[kFall] && k_release < 0) k_release = k;
      }
      const int k0 = k_break < 0 ? 0 : k_break + 1;      // the condition's first sample of the raising run
      const int k_off = k_break < 0 ? 50 : 50 + n_turn;  // its first false sample after it
      BOOST_TEST(k_raise == k0 + n_turn - 1, "side " << side << " break " << k_break);
      BOOST_TEST(k_release == k_off + n_off - 1, "side " << side << " break " << k_break);
    }
  }
}

// docs/danger_history.md, "Monitor rules chosen on 85 runs", W: the rear locked for 50 samples at 30 deg of
// lean (a rear slide of its own, 0.25 s >= rear_slide_min 0.03 s), gripping for n_gap samples, locked
// again for 3 (0.015 s, below rear_slide_min), then gripping while the machine snaps out at 4 rad/s
// (above highside_roll_rate 3.75): the re-saturation continues the slide while the gap is within
// memory (1.5 s, 300 samples: gaps of 1 and 299), so the snap is a highside after the latency (sample
// k_out + 4 - 1); after a gap of 301 samples the 3 samples are a new saturation shorter than
// rear_slide_min and no highside. Without the rule (rear_slide_min 0) a highside in every case.
// Before rear_slide_held, only the 3-sample saturation counted: no highside at any gap.
BOOST_AUTO_TEST_CASE(a_re_saturation_within_memory_continues_the_rear_slide) {
  const VehicleParams& p = test::gsxr1000();
  const DangerThresholds thr = shipped_rules();
  const int on = static_cast<int>(std::lround(thr.latency * kRate));
  const int n_memory = static_cast<int>(std::lround(thr.memory * kRate));
  constexpr int n_slide = 50, n_again = 3;
  for (double side : {-1.0, 1.0}) {
    for (int n_gap : {1, n_memory - 1, n_memory + 1}) {
      for (bool rule : {true, false}) {
        DangerThresholds t = thr;
        if (!rule) t.rear_slide_min = 0.0;
        const DangerModel m(p, t, kRate);
        DangerData dd(m);
        const int k_again = n_slide + n_gap, k_out = k_again + n_again;
        int k_raise = -1;
        for (int k = 0; k < k_out + 20; ++k) {
          const bool locked = k < n_slide || (k >= k_again && k < k_out);
          step_leaning(m, dd, side, locked, k < k_out ? 0.0 : -side * 4.0);
          BOOST_TEST(dd.ind.saturated[1] == locked);
          BOOST_TEST(!dd.ind.saturated[0]);
          BOOST_TEST(!dd.warning[kLowside]);
          BOOST_TEST(!dd.warning[kFall]);
          if (dd.warning[kHighside] && k_raise < 0) k_raise = k;
        }
        const bool want = !rule || n_gap <= n_memory - 1;
        BOOST_TEST(k_raise == (want ? k_out + on - 1 : -1), "side " << side << " gap " << n_gap << " rule " << rule);
      }
    }
  }
}

namespace {
/// The rules' state of a workspace (what a skipped sample must leave as it was).
struct RuleState {
  std::array<double, 2> since_saturation, slide_time;
  std::array<bool, 2> saturated;
  int capsize_samples, lock_samples;
  bool rear_alone, rear_slide_held;
  std::array<int, kNumWarnings> run;
  std::array<bool, kNumWarnings> warning;
  bool operator==(const RuleState& o) const {
    return since_saturation == o.since_saturation && slide_time == o.slide_time && saturated == o.saturated &&
           capsize_samples == o.capsize_samples && lock_samples == o.lock_samples && rear_alone == o.rear_alone &&
           rear_slide_held == o.rear_slide_held && run == o.run && warning == o.warning;
  }
};
RuleState rule_state(const DangerData& dd) {
  RuleState r{dd.since_saturation, dd.slide_time, dd.ind.saturated, dd.capsize_samples, dd.lock_samples,
              dd.rear_alone, dd.rear_slide_held, {}, dd.warning};
  for (int w = 0; w < kNumWarnings; ++w) r.run[w] = dd.latch[w].run;
  return r;
}
}  // namespace

// docs/danger_history.md, "Monitor rules chosen on 85 runs", hygiene: a non-finite sample updates no rule.
// Shipped rules on, two sequences with a varying gyro: (capsize) the steady-turn capsize of
// a_capsize_out_of_a_steady_turn_is_a_fall with its roll accelerating, w_x = 1 + 2 t rad/s (fall at
// sample 39 when every sample is finite); (highside) the rear locked for 30 samples, the gyro
// drifting 0..0.05 rad/s (not rolling), then snapping out at 4 rad/s (highside at sample 33). One
// sample, k_bad = 20 (inside the capsize's 40-sample latency, inside the lock), is made non-finite in
// w_x or in v_y. The rules' state after the bad sample is the one before it, and after every later
// sample k exactly that of a reference workspace fed the same samples without k_bad, after its k:
// the capsize count and the slide's time run on where they were, the capsize's fall comes one
// sample later (40, as the reference's), the highside at 33. Before the skip the NaN gyro restarted
// the capsize count (fall at 21 + 39 = 60) and every bad sample counted as a sample of the lock.
// The low-passed indicators (roll_accel, v_y_rate, the complementary lean phi_imu) are the
// reference's too, bit for bit, and the bad sample writes none of them: the first finite sample after
// it differences w_x and v_y to the last finite sample, as the reference does (the gyro ramps, so a
// filter that advanced on the bad sample's finite part, or fed a difference of 0 after it, differs).
BOOST_AUTO_TEST_CASE(a_non_finite_sample_holds_the_rules_state) {
  const VehicleParams& p = test::gsxr1000();
  const DangerModel m(p, shipped_rules(), kRate);
  constexpr int k_bad = 20, n_steps = 80, n_lock = 30;
  for (double side : {-1.0, 1.0}) {
    const double phi = 0.52 * side;
    const double psi_dot = yaw_rate_for(m, phi, 4.0 * units::kDeg);
    for (bool capsize : {true, false}) {
      auto sample = [&](int k, State& X, ImuSample& imu) {
        X = straight(20.0);
        X(ix::phi) = phi;
        if (!capsize && k < n_lock) X(ix::thr_dot) = 0.0;  // rear locked
        X = settled_forces(m, X);
        imu = ImuSample{};
        imu.f_S << 0.0, p.g * std::sin(phi), p.g * std::cos(phi);
        if (capsize) imu.w_S << side * (1.0 + 2.0 * m.dt * k), psi_dot * std::sin(phi), psi_dot * std::cos(phi);
        else imu.w_S.x() = k < n_lock ? side * 0.05 * k / n_lock : -side * 4.0;
      };
      const int want = capsize ? 40 : n_lock + 3;  // the warning's sample without k_bad
      const int w_want = capsize ? kFall : kHighside;
      for (bool bad_gyro : {true, false}) {
        DangerData dd(m), ref(m);
        std::vector<RuleState> ref_states;
        std::vector<std::array<double, 3>> ref_filters;  // roll_accel, v_y_rate, phi_imu
        auto filters = [](const DangerData& d) {
          return std::array<double, 3>{d.ind.roll_accel, d.ind.v_y_rate, d.ind.phi_imu};
        };
        int k_ref = -1, k_raise = -1;
        for (int k = 0; k < n_steps; ++k) {
          if (k == k_bad) continue;
          State X;
          ImuSample imu;
          sample(k, X, imu);
          ref.phi_c = X(ix::phi);
          danger_step(m, ref, X, imu);
          ref_states.push_back(rule_state(ref));
          ref_filters.push_back(filters(ref));
          if (ref.warning[w_want] && k_ref < 0) k_ref = k;
        }
        BOOST_TEST(k_ref == want);
        for (int k = 0; k < n_steps; ++k) {
          State X;
          ImuSample imu;
          sample(k, X, imu);
          if (k == k_bad) {
            if (bad_gyro) imu.w_S.x() = std::numeric_limits<double>::quiet_NaN();
            else X(ix::v_y) = std::numeric_limits<double>::infinity();
          }
          dd.phi_c = X(ix::phi);
          const RuleState before = rule_state(dd);
          const std::array<double, 3> filters_before = filters(dd);
          danger_step(m, dd, X, imu);
          if (k == k_bad) {
            BOOST_TEST((rule_state(dd) == before), "k " << k);
            BOOST_TEST((filters(dd) == filters_before), "k " << k);
          } else {
            const int i = k < k_bad ? k : k - 1;
            BOOST_TEST((rule_state(dd) == ref_states[i]), "k " << k << " side " << side << " capsize " << capsize);
            BOOST_TEST((filters(dd) == ref_filters[i]), "k " << k << " side " << side << " capsize " << capsize
                                                             << " gyro " << bad_gyro);
          }
          if (dd.warning[w_want] && k_raise < 0) k_raise = k;
        }
        BOOST_TEST(k_raise == want, "side " << side << " capsize " << capsize << " gyro " << bad_gyro);
        for (int w = 0; w < kNumWarnings; ++w)
          if (w != w_want) BOOST_TEST(!dd.warning[w]);
      }
    }
  }
}

// docs/danger_history.md, "Monitor rules chosen on 128 runs", S: a slip below slip_min_speed is no
// measurement. The shipped gate (shipped_rules(), 1.26 m/s) and the gate off; the rear wheel locked
// (omega_r 0) or spun at three times its rolling rate on a straight at v_x 0.6 m/s and at 0.95 and
// 1.05 x the gate (a gate misplaced by 5 % or more, e.g. at 0.8 x, fails at 0.95 x). The speed gated
// is the largest of v_x and the wheels' rim speeds omega R (slip_speed): V for the locked rear (the
// front rolls at V), 3 V for the spun one, so the spun rear at 0.6 m/s (rim speed 1.8 m/s) is read,
// at 0.95 x the gate too; and a state whose v_x has collapsed to 0.05 m/s while both wheels roll at
// 15 m/s (the EKF's slalom divergence) keeps its slips read. The slip is
// (omega R - v) / max(|v_x|, v_min = 1 m/s): locked -V / max(V, 1), spun +2 V / max(V, 1) (but for
// the contact point's speed along the tyre, a few mm/s off v_x in the straight's equilibrium).
// So below v_min a locked wheel reads -0.6 at 0.6 m/s, above -kappa_lock 0.7: a lock is already
// self-gated below 0.7 m/s by the floor, gate or no gate; the spun wheel reads +1.2 >= kappa_spin 0.5.
// Read (V >= gate): past its peak, locked where its value says so, spinning, saturated. Not read:
// none of them; but the utilisation, the forces over the peaks, is still read below the gate: the
// rear braked to F_rx = -2 F_rz (beyond the data's mu 1.3 x its static load) is saturated there.
BOOST_AUTO_TEST_CASE(slips_below_walking_pace_are_not_read) {
  const VehicleParams& p = test::gsxr1000();
  ImuSample level;
  level.f_S.z() = p.g;
  const double g_ship = shipped_rules().slip_min_speed;
  for (double gate : {0.0, g_ship}) {
    DangerThresholds t;
    t.kappa_lock = 0.7;
    t.kappa_spin = 0.5;
    t.slip_min_speed = gate;
    const DangerModel m(p, t, kRate);
    for (double V : {0.6, 0.95 * g_ship, 1.05 * g_ship}) {
      for (double spin : {0.0, 3.0}) {  // omega_r as a multiple of its rolling rate: locked, spinning
        DangerData dd(m);
        State X = straight(20.0);
        X.segment<7>(ix::v0) *= V / 20.0;  // the straight's velocities scaled (its equilibrium starts at 10 km/h)
        X(ix::thr_dot) *= spin;
        X = settled_forces(m, X);
        danger_step(m, dd, X, level);
        // [m/s] the largest speed by hand: v_x, the front's and the rear's rim speed omega R (about V and
        // spin V: the straight's equilibrium rolls each wheel within a few mm/s of v_x)
        const double rim = std::max({std::abs(X(ix::v_x)), std::abs(X(ix::thf_dot)) * p.front_wheel.radius,
                                     std::abs(X(ix::thr_dot)) * p.rear_wheel.radius});
        BOOST_TEST(dd.ind.slip_speed == rim);
        BOOST_TEST(std::abs(rim - std::max(V, spin * V)) < 0.01 * V);  // within 1 %: the 5 % steps stay on their side
        const bool read = rim >= gate;
        const double kappa = (spin - 1.0) * V / std::max(V, 1.0);  // [-] the slip by hand, v_min 1 m/s
        const bool by_value = spin == 0.0 ? kappa <= -t.kappa_lock : kappa >= t.kappa_spin;
        BOOST_TEST((dd.ind.kappa_r <= -t.kappa_lock) == (spin == 0.0 && by_value));  // the slip itself is read
        BOOST_TEST((dd.ind.kappa_r >= t.kappa_spin) == (spin == 3.0));
        BOOST_TEST(dd.ind.past_peak[1] == read, "gate " << gate << " V " << V << " spin " << spin);
        BOOST_TEST(dd.ind.rear_locked == (read && spin == 0.0 && by_value), "gate " << gate << " V " << V);
        BOOST_TEST(dd.ind.rear_spinning == (read && spin == 3.0), "gate " << gate << " V " << V);
        BOOST_TEST(dd.ind.utilisation[1] < t.utilisation_sat);
        BOOST_TEST(dd.ind.saturated[1] == read, "gate " << gate << " V " << V << " spin " << spin);
        // The utilisation below the gate: the rear's force beyond its peak saturates it still.
        DangerData db(m);
        X(ix::F_rx) = -2.0 * m.model.loads.F_rz;
        danger_step(m, db, X, level);
        BOOST_TEST(db.ind.utilisation[1] >= t.utilisation_sat);
        BOOST_TEST(db.ind.saturated[1], "gate " << gate << " V " << V << " spin " << spin);
      }
    }
    // v_x collapsed to 0.05 m/s (a diverged filter's), one wheel or both still rolling at 15 m/s, the
    // other stopped: the gate stays open on either wheel's rim speed, and the rolling wheel's slip,
    // (omega R - v) / max(v, 1 m/s) = 14.95, is read: far past its peak (and, the rear, spinning). Each
    // wheel's term is needed: without the front's, the front-only case closes the gate.
    for (int rolling : {0, 1, 2}) {  // the front rolling, the rear rolling, both
      DangerData dc(m);
      State X = straight(20.0);
      X.segment<7>(ix::v0) *= 15.0 / 20.0;
      X(ix::v_x) = 0.05;
      if (rolling == 1) X(ix::thf_dot) = 0.0;
      if (rolling == 0) X(ix::thr_dot) = 0.0;
      X = settled_forces(m, X);
      danger_step(m, dc, X, level);
      BOOST_TEST(dc.ind.slip_speed > 14.0);
      if (rolling != 1) BOOST_TEST(dc.ind.past_peak[0], "gate " << gate << " rolling " << rolling);
      if (rolling != 0) BOOST_TEST(dc.ind.past_peak[1], "gate " << gate << " rolling " << rolling);
      if (rolling != 0) BOOST_TEST(dc.ind.rear_spinning, "gate " << gate << " rolling " << rolling);
    }
  }
}

// docs/danger_history.md, "Monitor rules chosen on 128 runs", F: a front flag too short to be a front
// slide. The shipped rules; the rear locked at samples 0..2 and again from 5 to 39 (a re-saturation
// within memory, as the 41 km/h lane-change lock in the filters), the front braked past its peak
// from sample 1 for n_f samples (within common_slide of the rear's onset), then at sample 40 the
// machine thrown out at 4 rad/s (beyond highside_roll_rate's 3.75 rad/s). With front_slide_min
// 0.02 s (4 samples) a 2-sample front flag is no front slide: the rear slides alone and the highside
// is raised at the latency's 4th sample, 40 + 4 - 1 = 43; a 10-sample front is both tyres letting go
// (no highside), and without the rule either flag cancels the rear slide. The front's lowside: the
// specific force (0, g sin phi, g cos phi) leaves the 30 deg lean uncarried (force imbalance 30 deg,
// above the 25 deg gate), and the rear's first 3 samples are no rear slide (rear_slide_min 6), so a
// 10-sample front raises it at its 4th sample, 1 + 4 - 1 = 4, with the rule or without; a 2-sample
// flag holds it 2 samples, short of the latency: no lowside.
BOOST_AUTO_TEST_CASE(a_brief_front_flag_does_not_cancel_a_rear_slide) {
  const VehicleParams& p = test::gsxr1000();
  const int on = static_cast<int>(std::lround(shipped_rules().latency * kRate));
  constexpr int k_out = 40;
  for (double side : {-1.0, 1.0}) {
    for (int n_f : {2, 10}) {
      for (bool rule : {true, false}) {
        DangerThresholds t = shipped_rules();
        t.front_slide_min = rule ? 0.02 : 0.0;
        const DangerModel m(p, t, kRate);
        DangerData dd(m);
        int k_high = -1, k_low = -1;
        for (int k = 0; k < k_out + 20; ++k) {
          const bool locked = k < 3 || (k >= 5 && k < k_out);
          const bool front = k >= 1 && k < 1 + n_f;
          step_leaning(m, dd, side, locked, k < k_out ? 0.0 : -side * 4.0, front);
          BOOST_TEST(dd.ind.saturated[1] == locked);
          BOOST_TEST(dd.ind.saturated[0] == front);
          BOOST_TEST(!dd.warning[kFall]);
          if (dd.warning[kHighside] && k_high < 0) k_high = k;
          if (dd.warning[kLowside] && k_low < 0) k_low = k;
        }
        const bool want = rule && n_f < 4;
        BOOST_TEST(k_high == (want ? k_out + on - 1 : -1), "side " << side << " n_f " << n_f << " rule " << rule);
        BOOST_TEST(k_low == (n_f >= on ? 1 + on - 1 : -1), "side " << side << " n_f " << n_f << " rule " << rule);
      }
    }
  }
}

// docs/danger_history.md, "Monitor rules chosen on 128 runs", F, with the rear saturated without a break (no
// re-onset re-judging rear_alone) and the lean carried by the specific force (step_leaning's
// `carried`: no force imbalance, so no front lowside). The shipped rules, front_slide_min 0.02 s (4
// samples) and off; the rear locked from sample 0 to 39, the machine thrown out at 4 rad/s from
// sample 40. The front braked past its peak from sample k_f for n_f samples:
// - k_f 1, n_f 2 (within common_slide 0.1 s of the rear's onset, shorter than front_slide_min): with
//   F the rear slides alone throughout and the highside comes at 40 + 4 - 1 = 43; without F the
//   front's first sample ends rear_alone (the common slide), no highside;
// - k_f 1, n_f 6: with F rear_alone ends at the front's 4th sample (k 4: it has lasted
//   front_slide_min and began 1 sample, 5 ms, after the rear's onset); without F at its 1st (k 1);
//   no highside either way;
// - k_f 25, n_f 6 (0.125 s after the rear's onset, past common_slide: the slide's consequence):
//   rear_alone holds in both, the highside at 43.
BOOST_AUTO_TEST_CASE(a_front_flag_judged_in_a_continuous_rear_slide) {
  const VehicleParams& p = test::gsxr1000();
  const int on = static_cast<int>(std::lround(shipped_rules().latency * kRate));
  constexpr int k_out = 40;
  struct Front { int k_f, n_f; };
  for (double side : {-1.0, 1.0}) {
    for (Front fr : {Front{1, 2}, Front{1, 6}, Front{25, 6}}) {
      for (bool rule : {true, false}) {
        DangerThresholds t = shipped_rules();
        t.front_slide_min = rule ? 0.02 : 0.0;
        const DangerModel m(p, t, kRate);
        DangerData dd(m);
        const bool common = fr.k_f * m.dt <= t.common_slide;
        // The sample from which the rear no longer slides alone (none: k_out + 20).
        const int n_min = 4;  // front_slide_min 0.02 s at 200 Hz, in samples
        const int k_end = !common ? k_out + 20 : !rule ? fr.k_f : fr.n_f >= n_min ? fr.k_f + n_min - 1 : k_out + 20;
        int k_high = -1;
        for (int k = 0; k < k_out + 20; ++k) {
          const bool front = k >= fr.k_f && k < fr.k_f + fr.n_f;
          step_leaning(m, dd, side, k < k_out, k < k_out ? 0.0 : -side * 4.0, front, true);
          BOOST_TEST(dd.ind.saturated[1] == (k < k_out));
          BOOST_TEST(dd.ind.saturated[0] == front);
          if (k < k_out)
            BOOST_TEST(dd.rear_alone == (k < k_end), "side " << side << " k_f " << fr.k_f << " n_f " << fr.n_f
                                                             << " rule " << rule << " k " << k);
          BOOST_TEST(!dd.warning[kLowside]);
          BOOST_TEST(!dd.warning[kFall]);
          if (dd.warning[kHighside] && k_high < 0) k_high = k;
        }
        BOOST_TEST(k_high == (k_end > k_out ? k_out + on - 1 : -1),
                   "side " << side << " k_f " << fr.k_f << " n_f " << fr.n_f << " rule " << rule);
      }
    }
  }
}

namespace {
/// One step of the candidate-key tests: v_x 20 m/s, lean 0.52 rad (30 deg) to `side`, no yaw (phi_ss
/// 0: the roll imbalance is the lean, 30 deg, beyond roll_imbalance's 10), the tyre forces settled,
/// the IMU's specific force that of the lean carried (g sin phi, g cos phi: load factor 1) and roll
/// rate w_x [rad/s]; the front braked past its peak (F_fx = -2 F_fz, beyond mu = 1.3 of the data)
/// when `front_braked` (as a_saturation_too_short_does_not_bar_a_fall's samples, without the rear).
void step_no_yaw(const DangerModel& m, DangerData& dd, double side, double w_x, bool front_braked) {
  State X = straight(20.0);
  X(ix::phi) = 0.52 * side;
  X = settled_forces(m, X);
  if (front_braked) X(ix::F_fx) = -2.0 * m.model.loads.F_fz;
  ImuSample imu;
  const double g = test::gsxr1000().g;
  imu.f_S << 0.0, g * std::sin(0.52 * side), g * std::cos(0.52 * side);
  imu.w_S.x() = w_x;
  dd.phi_c = X(ix::phi);
  danger_step(m, dd, X, imu);
}
}  // namespace

// docs/danger.md, "Warnings", FS (fall_needs_stops_beyond_impact): at 30 deg of lean, no yaw (roll
// imbalance 30 deg: diverging) and rolling on into the lean at 1 rad/s, tyres gripping, the fall
// condition's divergence branch holds from sample 0 and the fall is raised at fall_latency's 30th
// sample (29), with or without FS, when the roll does not slow. Slowing at 2 rad/s^2 it would stop
// after 1 / (2 x 2) = 0.25 rad more, at 44 deg, short of the 60 deg impact lean: stops_beyond_impact
// falls once the roll-acceleration filter (gain 0.2) reads 0.95 rad/s^2 of it (sample 3: 2 (1 -
// 0.8^3) = 0.98), and with FS the fall is never raised, without it at sample 29 (1 - 0.01 x 29 = 0.71
// rad/s there: still rolling, the impact 0.74 s away within the 1 s horizon). The capsize branch is
// off (fall_stop_imbalance 0) so that the divergence branch alone decides. Left and right alike.
BOOST_AUTO_TEST_CASE(fs_a_roll_that_stops_before_the_impact_lean_is_no_fall) {
  const VehicleParams& p = test::gsxr1000();
  const int n_fall = static_cast<int>(std::lround(DangerThresholds{}.fall_latency * kRate));
  for (double side : {-1.0, 1.0}) {
    for (double c : {0.0, -2.0}) {  // [rad/s^2] the roll's rate of change (< 0 slowing)
      for (bool fs : {false, true}) {
        DangerThresholds t;
        t.fall_needs_stops_beyond_impact = fs;
        const DangerModel m(p, t, kRate);
        DangerData dd(m);
        int k_raise = -1;
        for (int k = 0; k < 40; ++k) {
          step_no_yaw(m, dd, side, side * (1.0 + c * m.dt * k), false);
          BOOST_TEST(!dd.ind.saturated[0]);
          BOOST_TEST(!dd.ind.saturated[1]);
          BOOST_TEST(dd.ind.diverging);  // the divergence branch's own gate holds throughout
          if (c < 0.0) BOOST_TEST(dd.ind.stops_beyond_impact == (k < 3), "k " << k);
          BOOST_TEST(!dd.warning[kLowside]);
          BOOST_TEST(!dd.warning[kHighside]);
          if (dd.warning[kFall] && k_raise < 0) k_raise = k;
        }
        const int want = fs && c < 0.0 ? -1 : n_fall - 1;
        BOOST_TEST(k_raise == want, "side " << side << " c " << c << " fs " << fs);
      }
    }
  }
}

// docs/danger.md, "Warnings", H (class_hold): a fall raised at sample 29 (the construction of the FS
// test, steady roll) is released, its condition false from sample 40 (no roll), after release's 100
// samples at sample 139, its last sample up 138, with or without H (latency and hysteresis
// unchanged). From sample k_low on, the front saturates at the lean (a lowside condition: the
// force-imbalance gate off, as its default); without H the lowside is raised after latency's 4
// samples at k_low + 3. With class_hold 1.5 s (300 samples) no other class is raised while
// k - 138 <= 300: the lowside is raised at max(k_low, 439) + 3, not later (k_low 200 -> 442, k_low 500
// -> 503 as without H); with class_hold 0.5 s (100 samples) at max(k_low, 239) + 3 (200 -> 242). The
// fall's own class stays free: its condition back at sample 200 (no front saturation) raises it
// after fall_latency at 229 with H. Left and right alike.
BOOST_AUTO_TEST_CASE(h_a_released_event_keeps_its_class_for_class_hold_and_not_beyond) {
  const VehicleParams& p = test::gsxr1000();
  const DangerThresholds t0;
  const int on = static_cast<int>(std::lround(t0.latency * kRate));
  const int n_fall = static_cast<int>(std::lround(t0.fall_latency * kRate));
  const int n_off = static_cast<int>(std::lround(t0.release * kRate));
  constexpr int k_quiet = 40;  // the fall condition false from here (no roll)
  const int k_last_up = k_quiet + n_off - 2;  // 138: the release falls on the n_off-th false sample (139)
  struct Case {
    double hold;  // [s] class_hold (0: off)
    int k_second;  // the second condition's first sample
    bool second_fall;  // the second condition a fall (else a front saturation: a lowside)
    int want;  // the sample the second warning is raised at
  };
  const Case cases[] = {{0.0, 200, false, 200 + on - 1},
                        {1.5, 200, false, k_last_up + 300 + 1 + on - 1},
                        {1.5, 500, false, 500 + on - 1},
                        {0.5, 200, false, k_last_up + 100 + 1 + on - 1},
                        {1.5, 200, true, 200 + n_fall - 1},
                        {0.0, 200, true, 200 + n_fall - 1}};
  for (double side : {-1.0, 1.0}) {
    for (const Case& cs : cases) {
      DangerThresholds t;
      t.class_hold = cs.hold;
      const DangerModel m(p, t, kRate);
      DangerData dd(m);
      int k_fall = -1, k_release = -1, k_second = -1;
      for (int k = 0; k < 700; ++k) {
        const bool second = k >= cs.k_second;
        const bool rolling = k < k_quiet || (second && cs.second_fall);
        step_no_yaw(m, dd, side, rolling ? side * 1.0 : 0.0, second && !cs.second_fall);
        if (k < cs.k_second) {
          if (dd.warning[kFall] && k_fall < 0) k_fall = k;
          if (k_fall >= 0 && !dd.warning[kFall] && k_release < 0) k_release = k;
          BOOST_TEST(!dd.warning[kLowside]);
        } else {
          const int w = cs.second_fall ? kFall : kLowside;
          if (dd.warning[w] && k_second < 0) k_second = k;
          BOOST_TEST(!dd.warning[cs.second_fall ? kLowside : kFall]);
        }
        BOOST_TEST(!dd.warning[kHighside]);
      }
      BOOST_TEST(k_fall == n_fall - 1);
      BOOST_TEST(k_release == k_last_up + 1);
      BOOST_TEST(k_second == cs.want, "side " << side << " hold " << cs.hold << " k_second " << cs.k_second
                                               << " fall " << cs.second_fall);
    }
  }
}

// docs/danger.md, "Warnings", CL (highside_hold): the rear locked for samples 0..4 at 30 deg of lean, then
// rolling out at 4 rad/s (the snap; the impact 90 deg away, 0.39 s at that rate, within the horizon): the
// highside is raised after latency's 4 samples at 5 + 3 = 8, with or without CL. No roll from sample 20
// on: released at the 100th false sample (release 0.5 s), 119, its last sample up 118. From sample 320
// on (the rear's last saturation, sample 4, out of memory's 300 samples: no rear slide, no saturation
// barring the fall), a second condition: the front braked past its peak at the lean (a lowside: the
// force-imbalance gate off, as its default), or the lean rolling on into its side at 1 rad/s with no
// yaw (a fall: 30 deg beyond phi_ss 0, diverging). Without CL the lowside is raised at 320 + 3 = 323 and
// the fall after fall_latency's 30 samples at 349. With highside_hold S (n = S x 200 samples) neither
// is raised while k - 118 <= n: 1.5 s (300) holds them to 418, the lowside raised at 419 + 3 = 422, the
// fall at 419 + 29 = 448; 2 s (400) to 518, the lowside at 522; 0.5 s (100) ends at 218, before the
// condition: 323 as without CL. After a fall (not a highside) nothing is held: the fall of H's test
// (raised at 29, last up 138), then the front braked from 200, is a lowside at 203 with highside_hold
// 1.5 s (H's class_hold 1.5 s holds it to 442). Left and right alike.
BOOST_AUTO_TEST_CASE(cl_a_highsides_throw_keeps_its_class_for_highside_hold_and_only_after_a_highside) {
  const VehicleParams& p = test::gsxr1000();
  const DangerThresholds t0;
  const int on = static_cast<int>(std::lround(t0.latency * kRate));
  const int n_fall = static_cast<int>(std::lround(t0.fall_latency * kRate));
  const int n_off = static_cast<int>(std::lround(t0.release * kRate));
  constexpr int k_out = 5, k_quiet = 20, k_second = 320;
  const int k_last_up = k_quiet + n_off - 2;  // 118
  struct Case {
    double hold;  // [s] highside_hold (0: off)
    bool second_fall;  // the second condition a fall (else a front saturation: a lowside)
    int want;  // the sample the second warning is raised at
  };
  const Case cases[] = {{0.0, false, k_second + on - 1},
                        {1.5, false, k_last_up + 300 + 1 + on - 1},
                        {2.0, false, k_last_up + 400 + 1 + on - 1},
                        {0.5, false, k_second + on - 1},
                        {0.0, true, k_second + n_fall - 1},
                        {1.5, true, k_last_up + 300 + 1 + n_fall - 1}};
  for (double side : {-1.0, 1.0}) {
    for (const Case& cs : cases) {
      DangerThresholds t;
      t.highside_hold = cs.hold;
      const DangerModel m(p, t, kRate);
      DangerData dd(m);
      int k_high = -1, k_release = -1, k_raise = -1;
      for (int k = 0; k < 700; ++k) {
        const bool second = k >= k_second;
        const double w_x = k < k_out ? 0.0 : k < k_quiet ? -side * 4.0 : second && cs.second_fall ? side * 1.0 : 0.0;
        step_leaning(m, dd, side, k < k_out, w_x, second && !cs.second_fall);
        if (dd.warning[kHighside] && k_high < 0) k_high = k;
        if (k_high >= 0 && !dd.warning[kHighside] && k_release < 0) k_release = k;
        const int w = cs.second_fall ? kFall : kLowside;
        if (dd.warning[w] && k_raise < 0) k_raise = k;
        BOOST_TEST(!dd.warning[cs.second_fall ? kLowside : kFall]);
        if (!second) BOOST_TEST(!dd.warning[w]);
      }
      BOOST_TEST(k_high == k_out + on - 1);
      BOOST_TEST(k_release == k_last_up + 1);
      BOOST_TEST(k_raise == cs.want, "side " << side << " hold " << cs.hold << " fall " << cs.second_fall);
    }
    // After a fall: the fall of H's test, then the front braked from sample 200.
    constexpr int k_quiet_fall = 40, k_low = 200;
    for (double hold : {0.0, 1.5}) {
      DangerThresholds t;
      t.highside_hold = hold;
      const DangerModel m(p, t, kRate);
      DangerData dd(m);
      int k_fall = -1, k_raise = -1;
      for (int k = 0; k < 500; ++k) {
        step_no_yaw(m, dd, side, k < k_quiet_fall ? side * 1.0 : 0.0, k >= k_low);
        if (dd.warning[kFall] && k_fall < 0) k_fall = k;
        if (dd.warning[kLowside] && k_raise < 0) k_raise = k;
        BOOST_TEST(!dd.warning[kHighside]);
      }
      BOOST_TEST(k_fall == n_fall - 1);
      BOOST_TEST(k_raise == k_low + on - 1, "side " << side << " hold " << hold << " after a fall");
    }
  }
}

namespace {
/// SC's tests: the yaw rate psi_dot [rad/s] at which one monitor step at v_x V [m/s] (straight(V):
/// v_y 0, so the course rate is the yaw rate's) and lean phi [rad] reads phi_ss = phi - below sgn(phi) [rad]
/// (secant from the thin-disc guess, as yaw_rate_for at 20 m/s).
double slow_yaw_rate_for(const DangerModel& m, double V, double phi, double below) {
  const auto phi_ss = [&](double psi_dot) {
    DangerData dd(m);
    State X = straight(V);
    X(ix::phi) = phi;
    ImuSample imu;
    imu.w_S.y() = psi_dot * std::sin(phi);
    imu.w_S.z() = psi_dot * std::cos(phi);
    danger_step(m, dd, X, imu);
    return dd.ind.phi_ss;
  };
  const double target = phi - below * (phi > 0.0 ? 1.0 : -1.0);  // below < 0: phi_ss beyond the lean
  double x0 = -std::tan(target) * m.g / V, x1 = 1.05 * x0;
  double f0 = phi_ss(x0) - target, f1 = phi_ss(x1) - target;
  for (int i = 0; i < 30 && std::abs(f1) > 1e-12; ++i) {
    const double x2 = x1 - f1 * (x1 - x0) / (f1 - f0);
    x0 = x1, f0 = f1, x1 = x2, f1 = phi_ss(x1) - target;
  }
  return x1;
}
}  // namespace

// docs/danger.md, "Warnings", SC (slow_capsize_speed, slow_capsize_latency): the shipped rules (the
// capsize's 2 deg gate on) plus SC at 7.97 m/s and 0.25 s (50 samples). A machine at 5 m/s (below the
// weave's 7.97 m/s) at 30 deg of lean whose steady-turn lean follows 0.5 deg behind (roll imbalance
// 0.5 deg: below the capsize's 2 deg and the divergence's 10, both shut), rolling on into the lean at
// 1 rad/s (the impact lean 0.52 s away, within the 1 s horizon), tyres gripping: a fall raised at
// sample 49 when the roll does not slow, and at any imbalance (phi_ss 3 deg beyond the lean: -3 deg);
// none with SC off (speed 0), at 10 m/s (above the bound; the same lean and imbalance), when the roll
// slows at 1 rad/s^2 (from 1 rad/s it would stop after 1 / 2 rad = 28.6 deg more, at 58.6 deg, short of
// the 60 deg impact lean: stops_beyond_impact false once the roll-acceleration filter reads 0.96 rad/s^2
// of it, sample 10, while the roll, above 0.52 rad/s to sample 95, still reaches the impact lean within
// the horizon), or rolling towards upright; with slow_capsize_latency 0.1 s (below fall_latency) at the
// fall latency's sample 29 (and none at 10 m/s: the count's floor of one sample, not zero, keeps the
// speed gate). The gate's comparison is strict: with the gate at the reading's slip speed s exactly none,
// with the gate one double above s (s one step of its representation under the gate) at sample 49.
// Left and right: the same samples.
BOOST_AUTO_TEST_CASE(sc_a_slow_machines_unslowed_roll_is_a_fall_at_any_imbalance) {
  const VehicleParams& p = test::gsxr1000();
  DangerThresholds thr = shipped_rules();
  thr.slow_capsize_speed = 7.97;  // m/s
  thr.slow_capsize_latency = 0.25;  // s
  const int n_slow = static_cast<int>(std::lround(thr.slow_capsize_latency * kRate));
  const int n_fall = static_cast<int>(std::lround(thr.fall_latency * kRate));
  struct Case {
    double V, below, w0, c, speed, latency;  // [m/s]; [rad] phi - phi_ss; [rad/s]; [rad/s^2]; [m/s] key; [s] key
    int want;       // sample of the fall warning, -1: none
    int blip = -1;  // the one sample at which the machine runs at 2 V (above the gate), -1: none
    // >= 0: the gate is not `speed` but the reading's slip speed s (every sample's: the state is the same)
    // moved up this many doubles: 0 the gate at s exactly, 1 the gate the next double above s (s the
    // largest double under the gate: the smallest step the reading carries). -1: `speed`
    int gate_step = -1;
  };
  const double d05 = 0.5 * units::kDeg, dm3 = -3.0 * units::kDeg;
  const Case cases[] = {{5.0, d05, 1.0, 0.0, 7.97, 0.25, n_slow - 1}, {5.0, dm3, 1.0, 0.0, 7.97, 0.25, n_slow - 1},
                        {5.0, d05, 1.0, 0.0, 0.0, 0.25, -1},           {10.0, d05, 1.0, 0.0, 7.97, 0.25, -1},
                        {5.0, d05, 1.0, -1.0, 7.97, 0.25, -1},         {5.0, d05, -1.0, 0.0, 7.97, 0.25, -1},
                        {5.0, d05, 1.0, 0.0, 7.97, 0.1, n_fall - 1},
                        // one sample above the gate at sample 20 restarts the count: the fall n_slow
                        // samples after sample 21, not at n_slow - 1 (a count that is not reset)
                        {5.0, d05, 1.0, 0.0, 7.97, 0.25, 21 + n_slow - 1, 20},
                        // growing but not rolling (0.2 rad/s: the impact lean 0.53 rad away, beyond the
                        // horizon): no fall (SC asks `rolling`)
                        {5.0, d05, 0.2, 0.0, 7.97, 0.25, -1},
                        // above the gate with the latency below fall_latency: slow_capsize_needed's floor
                        // is one sample (a floor of zero would count a fall at every speed)
                        {10.0, d05, 1.0, 0.0, 7.97, 0.1, -1},
                        // the speed at the gate: `slip_speed < slow_capsize_speed` shut (`<=` would raise
                        // the fall at n_slow - 1); one double under it: open, the fall at n_slow - 1
                        {5.0, d05, 1.0, 0.0, 0.0, 0.25, -1, -1, 0},
                        {5.0, d05, 1.0, 0.0, 0.0, 0.25, n_slow - 1, -1, 1}};
  for (double side : {-1.0, 1.0}) {
    for (const Case& cs : cases) {
      DangerThresholds t = thr;
      t.slow_capsize_speed = cs.speed;
      t.slow_capsize_latency = cs.latency;
      // [m/s] the reading's slip speed of every sample (tyre_indicators(): the largest of |v_x| and the
      // wheels' rim speeds |theta_dot| R; the lean and the settled forces leave them as straight(V)'s)
      const State X0 = straight(cs.V);
      const double s = std::max({std::abs(X0(ix::v_x)), std::abs(X0(ix::thf_dot)) * p.front_wheel.radius,
                                 std::abs(X0(ix::thr_dot)) * p.rear_wheel.radius});
      if (cs.gate_step >= 0) {
        t.slow_capsize_speed = s;
        for (int i = 0; i < cs.gate_step; ++i)
          t.slow_capsize_speed = std::nextafter(t.slow_capsize_speed, std::numeric_limits<double>::infinity());
      }
      const DangerModel m(p, t, kRate);
      const double phi = 0.52 * side;
      const double psi_dot = slow_yaw_rate_for(m, cs.V, phi, cs.below);
      DangerData dd(m);
      int k_raise = -1;
      for (int k = 0; k < 80; ++k) {
        const double V = k == cs.blip ? 2.0 * cs.V : cs.V;  // [m/s] this sample's speed
        State X = straight(V);
        X(ix::phi) = phi;
        X = settled_forces(m, X);
        ImuSample imu;
        imu.f_S << 0.0, p.g * std::sin(phi), p.g * std::cos(phi);
        imu.w_S << side * (cs.w0 + cs.c * m.dt * k), psi_dot * std::sin(phi), psi_dot * std::cos(phi);
        dd.phi_c = X(ix::phi);
        danger_step(m, dd, X, imu);
        BOOST_TEST(!dd.ind.saturated[0]);
        BOOST_TEST(!dd.ind.saturated[1]);
        BOOST_TEST(!dd.ind.diverging);  // the divergence branch stays shut
        if (cs.c < 0.0 && k >= 20) BOOST_TEST(!dd.ind.stops_beyond_impact);  // past sample 10 with a margin
        if (cs.c < 0.0) BOOST_TEST(dd.ind.rolling);  // only the stopping lean shuts SC
        // the slip speed is the machine's speed: straight(V)'s wheels roll at v_x (upright radius, no slip)
        BOOST_TEST(std::abs(dd.ind.slip_speed - V) < 1e-3 * V);
        if (k != cs.blip) BOOST_TEST(dd.ind.slip_speed == s);  // the same operations on the same numbers
        // slow_yaw_rate_for's secant stops at 1e-12 rad; the monitor's closed form as the helper's (kTol)
        if (cs.w0 > 0.0 && k != cs.blip) BOOST_TEST(std::abs(dd.ind.roll_imbalance - cs.below) < kTol);
        BOOST_TEST(!dd.warning[kLowside]);
        BOOST_TEST(!dd.warning[kHighside]);
        if (dd.warning[kFall] && k_raise < 0) k_raise = k;
      }
      BOOST_TEST(k_raise == cs.want, "side " << side << " V " << cs.V << " below " << cs.below << " w0 " << cs.w0
                                             << " c " << cs.c << " speed " << cs.speed << " latency " << cs.latency
                                             << " gate_step " << cs.gate_step);
    }
  }
}

namespace {
/// A case of the FL tests below: the key, the estimate's lean rate over its gyro's, the expected raise.
struct FlCase {
  double follow;  // [-] fall_lean_follow
  double c;       // [-] the estimate's lean rate over the gyro's roll rate
  int want;       // sample of the fall warning, -1: none
};
/// One sample of the FL cases below: the estimate straight at 20 m/s but leaning phi [rad] with its tyre
/// forces settled, the accelerometer reading gravity at that lean, the gyro rolling at w_x [rad/s]; one
/// monitor step, then the checks both cases share (no tyre saturated, no lowside, no highside).
void fl_step(const VehicleParams& p, const DangerModel& m, DangerData& dd, double phi, double w_x) {
  State X = straight(20.0);
  X(ix::phi) = phi;
  X = settled_forces(m, X);
  ImuSample imu;
  imu.f_S << 0.0, p.g * std::sin(phi), p.g * std::cos(phi);
  imu.w_S.x() = w_x;
  dd.phi_c = X(ix::phi);
  danger_step(m, dd, X, imu);
  BOOST_TEST(!dd.ind.saturated[0]);
  BOOST_TEST(!dd.ind.saturated[1]);
  BOOST_TEST(!dd.warning[kLowside]);
  BOOST_TEST(!dd.warning[kHighside]);
}
}  // namespace

// docs/danger.md, "Warnings", FL (fall_lean_follow): the shipped rules at 30 deg of lean, no yaw (phi_ss 0,
// the roll imbalance 30 deg and more), the gyro rolling on into the lean at 1 rad/s, the estimate's lean
// growing at c times that rate (c 0: the estimate holds its lean against its gyro). The fall condition
// holds from sample 0 and the fall is raised at fall_latency's 30th sample (29) with FL off at every c;
// with fall_lean_follow 0.5 it is raised at 29 while the lean follows at c 1 or 0.6 (the ratio of the two
// low-passes is c at every sample: the same filter on c w and on w) and never at c 0.4 or 0 (the gate shuts
// from sample 1). The low-passes themselves by hand: after k updates (none at sample 0, which has no
// previous lean) of a constant input x the backward-Euler state is x (1 - (1 - a)^k), a = dt / (fall_latency
// + dt). Left and right alike.
BOOST_AUTO_TEST_CASE(fl_a_fall_needs_a_lean_that_follows_its_roll) {
  const VehicleParams& p = test::gsxr1000();
  const FlCase cases[] = {{0.0, 0.0, 29}, {0.0, 1.0, 29}, {0.5, 1.0, 29}, {0.5, 0.6, 29}, {0.5, 0.4, -1}, {0.5, 0.0, -1}};
  for (double side : {-1.0, 1.0}) {
    for (const FlCase& cs : cases) {
      DangerThresholds t = shipped_rules();
      t.fall_lean_follow = cs.follow;
      const DangerModel m(p, t, kRate);
      DangerData dd(m);
      const double a = m.dt / (t.fall_latency + m.dt);
      int k_raise = -1;
      for (int k = 0; k < 45; ++k) {
        const double phi = side * (0.52 + cs.c * 1.0 * m.dt * k);  // [rad]
        fl_step(p, m, dd, phi, side * 1.0);  // the gyro at 1 rad/s
        BOOST_TEST(dd.ind.diverging);
        if (cs.follow > 0.0) {
          // Each update rounds a difference of two ~0.5 rad leans divided by dt (1e-16 / 5e-3 = 2e-14
          // rad/s); 45 of them stay far below kTol.
          const double built = 1.0 - std::pow(1.0 - a, k);
          BOOST_TEST(std::abs(dd.follow_lean_rate - side * cs.c * built) < kTol);
          BOOST_TEST(std::abs(dd.follow_roll_rate - side * built) < kTol);
        }
        if (dd.warning[kFall] && k_raise < 0) k_raise = k;
      }
      BOOST_TEST(k_raise == cs.want, "side " << side << " fall_lean_follow " << cs.follow << " c " << cs.c);
    }
  }
}

// docs/danger.md, "Warnings", FL: the low-passes run on every sample, whatever the rule's state. The case
// above, after K = 20 samples where the fall's base fails: the gyro rolls at 1 rad/s towards upright and
// the estimate's lean shrinks at c times that rate (not growing: phi phi_dot < 0), then both reverse at
// sample K + 1 into the case above's roll (the lean at 0.52 rad at K). The base holds from K + 1, so with
// FL off the fall is raised at K + 30 = 50 at every c. With fall_lean_follow 0.5 both low-passes start the
// reversal pointing the old way: after K updates of -1 the roll rate's state is -(1 - (1 - a)^K) = -0.4810
// (a = 0.005 / 0.155), and after j more of +1 it is 1 - 1.4810 (1 - a)^j, which turns past 0 at j = 12
// (1.4810 x 0.9677^11 = 1.032, x 0.9677^12 = 0.9985). The lean rate's state is c times it, so the gate
// (c - 0.5) y s >= 0 is shut while y s < 0 at c 1 or 0.6: it opens at K + 12 = 32 and the fall is raised at
// 32 + 29 = 61. At c 0.4 or 0 it is open only while y s < 0 (11 samples, short of the 30): no fall. A
// low-pass run only while the base holds would start at K + 1 from 0 and raise the fall at 50. Left and
// right alike.
BOOST_AUTO_TEST_CASE(fl_low_passes_run_while_the_fall_base_fails) {
  const VehicleParams& p = test::gsxr1000();
  const int K = 20;  // samples rolling towards upright before the reversal
  const FlCase cases[] = {{0.0, 0.0, 50}, {0.0, 1.0, 50}, {0.5, 1.0, 61}, {0.5, 0.6, 61}, {0.5, 0.4, -1}, {0.5, 0.0, -1}};
  for (double side : {-1.0, 1.0}) {
    for (const FlCase& cs : cases) {
      DangerThresholds t = shipped_rules();
      t.fall_lean_follow = cs.follow;
      const DangerModel m(p, t, kRate);
      DangerData dd(m);
      const double a = m.dt / (t.fall_latency + m.dt);
      int k_raise = -1;
      for (int k = 0; k < 80; ++k) {
        const int j = std::abs(k - K);  // samples from the reversal
        const double phi = side * (0.52 + cs.c * 1.0 * m.dt * j);  // [rad] shrinking to 0.52 at K, then growing
        fl_step(p, m, dd, phi, side * (k <= K ? -1.0 : 1.0));  // the gyro at 1 rad/s, reversed after K
        if (cs.follow > 0.0) {
          // The closed form of the backward-Euler state counted from sample 1 (no update at sample 0);
          // the rounding as in the case above, 80 updates far below kTol.
          const double y_K = -(1.0 - std::pow(1.0 - a, K));
          const double y = k <= K ? -(1.0 - std::pow(1.0 - a, k)) : 1.0 + (y_K - 1.0) * std::pow(1.0 - a, k - K);
          BOOST_TEST(std::abs(dd.follow_lean_rate - side * cs.c * y) < kTol);
          BOOST_TEST(std::abs(dd.follow_roll_rate - side * y) < kTol);
        }
        if (dd.warning[kFall] && k_raise < 0) k_raise = k;
      }
      BOOST_TEST(k_raise == cs.want, "side " << side << " fall_lean_follow " << cs.follow << " c " << cs.c);
    }
  }
}

// docs/danger.md, "Warnings", FS with the shipped rules (the candidate FW2: the shipped file plus FS;
// docs/danger_history.md, "The tuning runs' last false warnings"): at 30 deg of lean, no yaw (phi_ss 0, the roll
// imbalance 30 deg and more: diverging), FL on at the shipped 0.5, the capsize branch on. The gyro rolls into the
// lean at w_k = 1 + c dt k rad/s and the estimate's lean follows it exactly (phi_k = phi_{k-1} + w_k dt: FL's two
// low-passes see the same input, ratio 1). c = 0: the roll does not slow, stops_beyond_impact holds, and the
// divergence raises the fall at fall_latency's 30th sample (29) with or without FS. c = -2 rad/s^2: the roll
// acceleration's filter (gain 0.2) reads 2 (1 - 0.8^k) of deceleration, and stops_beyond_impact (w^2 >= 2 a (60 deg -
// phi)) holds at k = 0..2 and fails from k = 3 (w 0.97 rad/s: 0.941 against 2 x 0.976 x 0.512 = 0.999; later the
// deceleration grows and w falls faster than the lean's distance to the impact): without FS the divergence still
// raises the fall at 29 (w 0.71 rad/s: rolling, the impact 0.6 s away); with FS the divergence branch needs it too,
// the capsize branch always did, the slow capsize is off at 20 m/s: no fall in the 40 samples. Left and right alike.
BOOST_AUTO_TEST_CASE(fw2_fs_with_the_shipped_rules_a_slowing_roll_is_no_fall) {
  const VehicleParams& p = test::gsxr1000();
  for (double side : {-1.0, 1.0}) {
    for (double c : {0.0, -2.0}) {  // [rad/s^2] the gyro's roll rate's rate of change (< 0 slowing)
      for (bool fs : {false, true}) {
        DangerThresholds t = shipped_rules();
        t.fall_lean_follow = 0.5;  // the shipped file's FL
        t.fall_needs_stops_beyond_impact = fs;
        const DangerModel m(p, t, kRate);
        DangerData dd(m);
        double phi = side * 0.52;  // [rad]
        int k_raise = -1;
        for (int k = 0; k < 40; ++k) {
          const double w = side * (1.0 + c * m.dt * k);  // [rad/s]
          if (k > 0) phi += w * m.dt;
          fl_step(p, m, dd, phi, w);
          BOOST_TEST(dd.ind.diverging);  // the divergence branch's own gate holds throughout
          BOOST_TEST(dd.ind.stops_beyond_impact == (c == 0.0 || k < 3), "k " << k << " c " << c);
          if (dd.warning[kFall] && k_raise < 0) k_raise = k;
        }
        const int want = fs && c < 0.0 ? -1 : static_cast<int>(std::lround(t.fall_latency * kRate)) - 1;
        BOOST_TEST(k_raise == want, "side " << side << " c " << c << " fs " << fs);
      }
    }
  }
}
