#pragma once
// The rolling-resistance prior as it acts on a vehicle (docs/observer.md sec. 11.7). The prior is the
// model's TOTAL rolling-resistance coefficient f_r0, a fallback for a vehicle file without one: it acts
// only when both wheels' f_r are 0 (the paper data set's "no rolling resistance"); a file's own f_r wins.
#include "moto/estimator/observer/augmentation.hpp"

namespace moto::obs {

/// True when a's resistance prior acts on vehicle p: a gives one (ResistancePrior::given) and
/// p.front_wheel.rolling_resistance == p.rear_wheel.rolling_resistance == 0 [-]. Then
/// with_resistance_prior(p, a) carries f_r0 on both wheels; otherwise it is p itself.
bool resistance_prior_acts(const VehicleParams& p, const Augmentation& a);

/// a as it acts on vehicle p: a itself when its prior acts (or it gives none), else a with the prior
/// off (ResistancePrior{}), so that nothing downstream (gains JSON version, C header note, report
/// text, the suite's claims rule and metrics.json) says a prior acted when the file's f_r won.
Augmentation prior_as_applied(const VehicleParams& p, Augmentation a);

}  // namespace moto::obs
