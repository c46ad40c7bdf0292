// The plant-truth checks every safe turn of the fresh sets' turn parts shares (docs/danger.md, "Event truth"):
// what a plant run shows (its largest lean and utilisation, the side it leaned to, its samples past a tyre's peak,
// its wheels' smallest slip ratio) and that it is a hard but safe turn to the side its name states. Test-only:
// include it in a Boost.Test module; used by danger_eighth_set_safe2_test and danger_ninth_set_safe2_test.
#pragma once

#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "moto/estimator/units.hpp"
#include "plant_truth.hpp"
#include "safe_run_check.hpp"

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

}  // namespace moto::test
