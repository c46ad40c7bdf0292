// A danger scenario's plant truth, as `moto danger` runs it (docs/danger.md, "Event truth"): the
// realistic plant's record with kRealisticSettleTime and event_truth on it; and a truth log's extra
// column by name. For the plant-truth tests of the danger scenarios; no monitor is involved.
#pragma once

#include <cstddef>
#include <string>

#include "moto/danger/event_truth.hpp"
#include "moto/rider/scenario.hpp"
#include "moto/runs/realistic_plant.hpp"

namespace moto::test {

/// The plant's record of a scenario and its event truth.
struct Truth {
  runs::RunRecord rec;  ///< the realistic plant's record (state, inputs, contact extras)
  danger::EventTruth e;  ///< event_truth on rec: label, cause, impact, per-sample saturations
};

/// Runs s on the realistic plant as `moto danger` does. s: a loaded danger scenario.
inline Truth plant_truth(const rider::Scenario& s) {
  runs::RealisticSettings st;
  st.settle_time = runs::kRealisticSettleTime;
  Truth t{runs::RealisticPlant(st).run(s, {}), {}};
  t.e = danger::event_truth(t.rec, s.vehicle);
  return t;
}

/// The index of rec's extra column called name (e.g. road_mu_f, road_mu_r); -1 if absent.
inline int extra_column(const runs::RunRecord& rec, const std::string& name) {
  for (std::size_t i = 0; i < rec.extra_columns.size(); ++i)
    if (rec.extra_columns[i].name == name) return static_cast<int>(i);
  return -1;
}

}  // namespace moto::test
