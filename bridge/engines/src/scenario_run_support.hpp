// Pieces shared by the two Simbody scenario runs (run_simbody on `matched`, run_realistic on
// `realistic`): the rider policy set-up and the input bookkeeping of the sampled-data loop.
// Internal to moto::engines.
#pragma once

#include <string>
#include <vector>

#include "moto/rider/scenario.hpp"

namespace moto::engines::detail {

/// The scenario's policy and its input at t = 0. The policy is asked once at t = 0 for the
/// initial input; the simulator asks again at its first control instant, so a fresh policy is
/// returned to keep the rider's internal state (integrators) identical to the Jourdain run.
struct ScenarioPolicy {
  InputPolicy policy;
  Input u0;
};
inline ScenarioPolicy scenario_policy(const rider::Scenario& s, const ModelConfig& cfg, const FullState& Z0) {
  ScenarioPolicy p;
  p.policy = rider::make_policy(s, cfg);
  p.u0 = p.policy(0.0, Z0);
  p.policy = rider::make_policy(s, cfg);
  return p;
}

/// A sample at a control instant is recorded before the rider acts there (the simulators apply
/// the rider at the start of the next chunk), so the sampled u at t_k is the input of
/// [t_k-1, t_k). The truth log's u is the input applied from t_k on (as in the Jourdain log):
/// shift by one, and ask the policy once more for the last row of a completed run (the Jourdain
/// engine does the same). After a fall or a failure the last row keeps the input in force.
inline void shift_inputs_to_applied(std::vector<rider::TruthRow>& rows, const std::vector<FullState>& Z,
                                    SimStatus status, InputPolicy& policy) {
  for (std::size_t k = 0; k + 1 < rows.size(); ++k) rows[k].u = rows[k + 1].u;
  if (!rows.empty() && status == SimStatus::completed) rows.back().u = policy(rows.back().t, Z.back());
}

/// Fills the sample count and end time of the status from the rows.
inline void finish_status(rider::RunStatus& st, const std::vector<rider::TruthRow>& rows) {
  st.samples = rows.size();
  st.t_end = rows.empty() ? 0.0 : rows.back().t;
}

}  // namespace moto::engines::detail
