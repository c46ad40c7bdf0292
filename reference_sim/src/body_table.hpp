// Every mobilized body of a matter subsystem by index, looked up once (private to reference_sim).
// SimbodyMatterSubsystem::getMobilizedBody(index) checks the type of the subsystem's
// implementation with a dynamic_cast on every call in Debian's Simbody 3.7 (built without
// NDEBUG), and the force elements asked for their bodies ~30 times per realization
// (docs/simbody.md, "Cost of a realization"). The handles live in the subsystem (one heap
// object per body), so their addresses stay valid while the subsystem lives.
#pragma once

#include <vector>

#include <Simbody.h>

namespace moto::sim::detail {

class BodyTable {
 public:
  /// `matter` must have all its bodies already (construct after the topology is built) and
  /// outlive the table.
  explicit BodyTable(const SimTK::SimbodyMatterSubsystem& matter) {
    for (int i = 0; i < matter.getNumBodies(); ++i)
      bodies_.push_back(&matter.getMobilizedBody(SimTK::MobilizedBodyIndex(i)));
  }
  const SimTK::MobilizedBody& operator[](SimTK::MobilizedBodyIndex i) const { return *bodies_.at(i); }
  int size() const { return static_cast<int>(bodies_.size()); }  ///< bodies, Ground included

 private:
  std::vector<const SimTK::MobilizedBody*> bodies_;  ///< by MobilizedBodyIndex, Ground first
};

}  // namespace moto::sim::detail
