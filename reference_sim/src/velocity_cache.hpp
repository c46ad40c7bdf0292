// A lazy Simbody cache entry of a force element (private to reference_sim): a value of type T
// that depends on q and u only (Stage::Velocity), computed on first use after each change of q or
// u and then shared by every caller at that state (docs/simbody.md, "Cost of a realization": the
// tyre kinematics were evaluated twice per realization, once for the forces and once for the
// relaxation rates). Z states and discrete variables (the relaxed forces, the inputs) invalidate
// only Stage::Dynamics, so T must not depend on them.
#pragma once

#include <Simbody.h>

namespace moto::sim::detail {

template <class T>
class VelocityCache {
 public:
  /// Allocates the entry in `sub`'s part of s (call from the element's realizeTopology); `sub`
  /// must outlive the cache.
  void allocate(const SimTK::Subsystem& sub, SimTK::State& s) {
    sub_ = &sub;
    ix_ = sub.allocateLazyCacheEntry(s, SimTK::Stage::Velocity, new SimTK::Value<T>());
  }

  /// The value at s (its subsystem realized to Velocity at least): compute(T&) fills it when it is
  /// not current.
  template <class Compute>
  const T& get(const SimTK::State& s, Compute&& compute) const {
    // static_cast, not Value<T>::updDowncast: the entry is ours and was allocated as Value<T>, and
    // the checked downcast is a dynamic_cast in a build without NDEBUG (the Simbody headers' rule).
    auto& v = static_cast<SimTK::Value<T>&>(sub_->updCacheEntry(s, ix_));
    if (!sub_->isCacheValueRealized(s, ix_)) {
      compute(v.upd());
      sub_->markCacheValueRealized(s, ix_);
    }
    return v.get();
  }

 private:
  const SimTK::Subsystem* sub_ = nullptr;
  SimTK::CacheEntryIndex ix_;
};

}  // namespace moto::sim::detail
