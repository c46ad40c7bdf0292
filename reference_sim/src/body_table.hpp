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

  /// Reads every body's first Q and U index from s (Stage::Model realized for the matter
  /// subsystem: call from the element's realizeModel). MobilizedBody::getOneQ / getOneU /
  /// applyOneMobilityForce look them up (findMobilizerQs/Us, checked casts) on every call.
  void index_coordinates(const SimTK::State& s) const {
    q0_.clear();
    u0_.clear();
    for (const SimTK::MobilizedBody* b : bodies_) {
      q0_.push_back(b->getFirstQIndex(s));
      u0_.push_back(b->getFirstUIndex(s));
    }
  }
  /// Coordinate, speed of body i's one-dof mobilizer (Pin [rad], [rad/s]; Slider [m], [m/s]), the
  /// values MobilizedBody::getOneQ(s, 0) / getOneU(s, 0) return.
  double q(const SimTK::State& s, SimTK::MobilizedBodyIndex i) const { return s.getQ()[q0_.at(i)]; }
  double u(const SimTK::State& s, SimTK::MobilizedBodyIndex i) const { return s.getU()[u0_.at(i)]; }
  /// Adds f to the one mobility of body i, as MobilizedBody::applyOneMobilityForce(s, 0, f, ...).
  void add_mobility_force(SimTK::MobilizedBodyIndex i, double f, SimTK::Vector& mobility_forces) const {
    mobility_forces[u0_.at(i)] += f;
  }

 private:
  std::vector<const SimTK::MobilizedBody*> bodies_;  ///< by MobilizedBodyIndex, Ground first
  mutable std::vector<SimTK::QIndex> q0_;            ///< first Q of each body (index_coordinates)
  mutable std::vector<SimTK::UIndex> u0_;            ///< first U of each body
};

/// Adds the force F_O [N] (ground axes) at the station p_BS_B [m] (body axes) of body b to the body forces [N m, N]
/// (ground axes, about the body origin), on the rotation R_OB the caller holds (applyForceToBodyPoint looks it and the
/// body count up again, each a checked cast: docs/simbody.md sec. 6). The expressions are those of Simbody's MobilizedBody
/// (Simbody 3.7), compiled without FMA on both sides; realistic_plant_lookups_test compares with the library call (==).
inline void add_force_at_station(SimTK::MobilizedBodyIndex b, const SimTK::Rotation& R_OB, const SimTK::Vec3& p_BS_B,
                                 const SimTK::Vec3& F_O, SimTK::Vector_<SimTK::SpatialVec>& body_forces) {
  body_forces[b] += SimTK::SpatialVec((R_OB * p_BS_B) % F_O, F_O);
}

/// Adds the torque M_O [N m] (ground axes) on body b: Simbody's MobilizedBody::applyBodyTorque without its check of the
/// body count (the same test is the guard).
inline void add_body_torque(SimTK::MobilizedBodyIndex b, const SimTK::Vec3& M_O,
                            SimTK::Vector_<SimTK::SpatialVec>& body_forces) {
  body_forces[b][0] += M_O;
}

}  // namespace moto::sim::detail
