// The per-wheel summary (moto/reference_sim/sim_types.hpp) of a plant's full contact record
// (ContactSample of `matched`, RealisticContact of `realistic`): private to reference_sim.
#pragma once

#include "moto/reference_sim/sim_types.hpp"

namespace moto::sim::detail {

/// Copies the contact point and the load and slip quantities (no arithmetic: bitwise the record's).
template <class Contact>
ContactSummary summary_of(const Contact& c) {
  ContactSummary s;
  s.p_OP_O = Eigen::Vector3d(c.p_OP_O[0], c.p_OP_O[1], c.p_OP_O[2]);
  s.Fz = c.Fz;
  s.kappa = c.kappa;
  s.beta = c.beta;
  s.gamma = c.gamma;
  return s;
}

}  // namespace moto::sim::detail
