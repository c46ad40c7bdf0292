// The plant-truth checks every safe turn of the fresh sets' turn parts shares (docs/danger.md, "Event truth"):
// what a plant run shows (its largest lean and utilisation, the side it leaned to, its samples past a tyre's peak,
// its wheels' smallest slip ratio) and that it is a hard but safe turn to the side its name states. Test-only:
// include it in a Boost.Test module; used by the eighth to eleventh sets' safe2 part tests. Also each turn file's
// opening checks, what its novelty moves, and the hard roll-ins' peak.
#pragma once

#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "moto/estimator/units.hpp"
#include "plant_truth.hpp"
#include "safe_run_check.hpp"
#include "set_part_check.hpp"
#include "what_acts.hpp"

namespace moto::test {

/// What a plant run shows.
struct TurnFigures {
  double lean_deg = 0.0;    ///< [deg] largest |phi|
  double phi_signed = 0.0;  ///< [rad] phi where |phi| is largest (> 0: to the right, docs/scenario_file.md)
  double util = 0.0;        ///< [-] largest utilisation of either tyre
  long past_peak = 0;       ///< samples with either tyre saturated (event_truth's per-sample test)
  double kappa_min = 0.0;   ///< [-] smallest slip ratio of either wheel
};

/// t: a scenario's plant truth (plant_truth.hpp). Reads the record's samples and event_truth's per-sample series.
inline TurnFigures turn_figures(const Truth& t) {
  TurnFigures r;
  for (const auto& x : t.rec.samples) {
    const double deg = std::abs(x.Z[ix::phi]) * units::kRadToDeg;
    if (deg > r.lean_deg) r.lean_deg = deg, r.phi_signed = x.Z[ix::phi];
    r.kappa_min = std::min({r.kappa_min, x.extras(runs::icontact::kappa_f), x.extras(runs::icontact::kappa_r)});
  }
  for (std::size_t k = 0; k < t.e.utilisation_f.size(); ++k) {
    r.util = std::max({r.util, t.e.utilisation_f[k], t.e.utilisation_r[k]});
    if (t.e.saturated_f[k] || t.e.saturated_r[k]) ++r.past_peak;
  }
  return r;
}

/// A hard but safe turn, as the turn parts froze them: labelled safe with no impact, run to its end, no tyre past
/// its peak and no wheel locked at any sample (their harder neighbours do), the largest lean to the side the name
/// states (right: "_right"; a mirrored file fails) and below atan(mu_y) of the dry road (52.4 deg, docs/danger.md,
/// "Event truth"). name: the run's, for the messages; s, t, f: its scenario, plant truth and figures.
inline void check_safe_turn(const std::string& name, const rider::Scenario& s, const Truth& t, const TurnFigures& f,
                            bool right) {
  BOOST_TEST_MESSAGE(name << ": lean up to " << f.lean_deg << " deg, utilisation up to " << f.util << ", " << f.past_peak
                          << " samples past a peak, slip ratio down to " << f.kappa_min);
  check_safe_to_the_end(name, s, t);
  BOOST_TEST(f.past_peak == 0, name);
  BOOST_TEST(f.kappa_min > -0.9, name << ": a wheel locks (rear_lock's threshold)");
  BOOST_TEST(f.phi_signed * (right ? 1.0 : -1.0) > 0.0, name << ": leans most to the other side");
  const double mu_y = std::min(s.vehicle.front_wheel.mfmc.pdy1, s.vehicle.rear_wheel.mfmc.pdy1);
  BOOST_TEST(f.lean_deg < std::atan(mu_y) * units::kRadToDeg, name);
}

/// A figure of a turn's plant run, as the plant-only labeller prints it: the largest |phi| [deg] (to 0.01 deg) or
/// the largest friction-ellipse utilisation of either tyre [-] (to 0.001; docs/danger.md, "Event truth").
enum class TurnFig { lean, util };
inline double turn_figure(const TurnFigures& f, TurnFig k) { return k == TurnFig::lean ? f.lean_deg : f.util; }

/// A figure's open window: its values at the two ends of one input's measured band (the file's header).
struct TurnWindow {
  TurnFig fig;
  double lo, hi;
};

/// Each figure of f inside its window narrowed by half the printed digit on each side (0.005 deg, 0.0005), so a file
/// moved onto a band end or past it fails. Only the two ends and the file's value were run: that the figure is
/// monotonic in between is assumed, not measured.
inline void check_turn_windows(const std::string& name, const TurnFigures& f, const std::vector<TurnWindow>& windows) {
  for (const TurnWindow& w : windows) {
    const bool lean = w.fig == TurnFig::lean;
    const double v = turn_figure(f, w.fig), half = lean ? 0.005 : 0.0005;
    BOOST_TEST((v > w.lo + half && v < w.hi - half),
               name << ": " << (lean ? "largest lean [deg] " : "largest utilisation [-] ") << v << " outside (" << w.lo << ", " << w.hi << ")");
  }
}

/// A turn part's file: its text opens with the set's header (header: its first words, e.g. "# A tenth fresh held-out
/// run (docs/danger_history.md"), its split and label safe (check_split), and a turn: every run of the turn parts is
/// one (another manoeuvre ends the test case). name: the run's; split: its part's. Returns the run.
inline rider::Scenario load_turn_part_run(const std::string& name, Split split, const std::string& header) {
  BOOST_TEST(part_run_text(split, name).find(header) != std::string::npos, name);
  rider::Scenario s = load_part_run(split, name);
  check_split(name, s, split, "safe");
  BOOST_TEST_REQUIRE((s.type == io::ManoeuvreType::turn), name << ": every run of the part is a turn");
  return s;
}

/// The turn's direction is the name's side: "_right" turns right (direction -1, phi > 0: docs/scenario_file.md), else
/// left (direction +1). Returns whether the name states the right.
inline bool check_turn_side(const std::string& name, const rider::Scenario& s) {
  const bool right = named_right(name);
  BOOST_TEST(s.turn.direction == (right ? -1 : 1), name << ": the turn's direction");
  return right;
}

/// What acts: the run without its novelty (t0, its figures r0) has the label `label` (and, for a lowside, the cause
/// tyre `tyre` when >= 0: check_taken_away), and its figure `fig` moves from the file's (r) clearly, by at_least
/// or more in at_least's sign (the header's move, in the figure's unit).
inline void check_turn_novelty_moves(const std::string& name, const TurnFigures& r, const Truth& t0, const TurnFigures& r0, TurnFig fig,
                                     double at_least, danger::EventClass label, int tyre = -1) {
  const double moved = turn_figure(r0, fig) - turn_figure(r, fig);
  BOOST_TEST_MESSAGE(name << ": without its novelty the figure moves by " << moved);
  check_taken_away(name, "its novelty", t0, label, tyre);
  BOOST_TEST((at_least > 0.0 ? moved >= at_least : moved <= at_least),
             name << ": without its novelty the figure moves by " << moved << ", not by " << at_least);
}

/// A hard roll-in as its header states it: the roll rate's peak [deg/s], its time [s], the lean there and the
/// steady-turn lean atan(V r / g) there [deg] (magnitudes), whether the lean is then ahead of the turn (|phi| > the
/// steady-turn lean), and the peak without the novelty [deg/s]. A hard roll-in is kHardRollIn_dps or more.
struct RollIn {
  double peak_dps, t_s, lean_deg, steady_deg;
  bool ahead;
  double without_dps;
};
constexpr double kHardRollIn_dps = 60.0;  // [deg/s] the tenth set's hard roll-in

/// The roll rate's peak of a plant run: its time [s], |phi_dot| [deg/s], |phi| and the steady-turn lean [deg] there.
struct RollPeak {
  double t = 0.0, rate_dps = 0.0, lean_deg = 0.0, steady_deg = 0.0;
  bool lean_side_turn = false;  ///< the yaw rate turns to the lean's side (r > 0 turns left, phi < 0 leans left)
};
/// t: a plant truth; g [m/s^2] the file's gravity.
inline RollPeak roll_peak(const Truth& t, double g) {
  RollPeak p;
  for (const auto& x : t.rec.samples) {
    const double r = std::abs(x.Z[ix::phi_dot]) * units::kRadToDeg;
    if (r <= p.rate_dps) continue;
    p.t = x.t, p.rate_dps = r, p.lean_deg = std::abs(x.Z[ix::phi]) * units::kRadToDeg;
    // A steady turn at this forward speed and yaw rate leans atan(V r / g) (docs/danger_history.md, the tenth set).
    p.steady_deg = std::abs(std::atan(x.Z[ix::v_x] * x.Z[ix::psi_dot] / g)) * units::kRadToDeg;
    p.lean_side_turn = x.Z[ix::phi] * x.Z[ix::psi_dot] < 0.0;
  }
  return p;
}

/// The hard roll-in w of the file (plant truth t) and of the file without its novelty (t0): the peak 60 deg/s or more
/// and, to the header's printed digits, the peak (0.1 deg/s: within 0.05 + 1e-9), its time (1e-6 s: the 5 ms grid),
/// the lean and the steady-turn lean there (0.01 deg: within 0.005 + 1e-9) and the peak without the novelty; the
/// steady-turn lean compared is of a turn to the lean's side (a counter-steered yaw would make it meaningless), and the
/// lean ahead of it or short of it as stated. g [m/s^2]: the file's gravity. Returns the peak without the novelty.
inline RollPeak check_roll_in(const std::string& name, const Truth& t, const Truth& t0, double g, const RollIn& w) {
  const RollPeak p = roll_peak(t, g), p0 = roll_peak(t0, g);
  BOOST_TEST_MESSAGE(name << ": roll rate peak " << p.rate_dps << " deg/s at " << p.t << " s, lean " << p.lean_deg << ", steady-turn lean "
                          << p.steady_deg << "; without the novelty " << p0.rate_dps);
  BOOST_TEST(p.rate_dps >= kHardRollIn_dps, name);
  BOOST_TEST(std::abs(p.rate_dps - w.peak_dps) <= 0.05 + 1e-9, name << ": the roll rate's peak");  // printed to 0.1
  BOOST_TEST(std::abs(p.t - w.t_s) < 1e-6, name << ": its time");
  BOOST_TEST(std::abs(p.lean_deg - w.lean_deg) <= 0.005 + 1e-9, name << ": the lean there");  // to 0.01
  BOOST_TEST(std::abs(p.steady_deg - w.steady_deg) <= 0.005 + 1e-9, name << ": the steady-turn lean there");
  BOOST_TEST(p.lean_side_turn, name << ": the yaw rate at the peak turns to the lean's side");
  BOOST_TEST((p.lean_deg > p.steady_deg) == w.ahead, name << ": the lean ahead of the turn or short of it, as stated");
  BOOST_TEST(std::abs(p0.rate_dps - w.without_dps) <= 0.05 + 1e-9, name << ": the peak without the novelty");
  return p0;
}

}  // namespace moto::test
