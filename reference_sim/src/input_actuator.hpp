// The part of the two actuator force elements that is the same (private to reference_sim): the
// rider inputs u = [tau, tau_D, tau_Bf, tau_Br] [N m] held as a discrete state variable of the
// force subsystem (a rider changes them between samples: piecewise constant; setting them
// invalidates Stage::Dynamics), the steering torque with the damper and the smooth-sign brake
// torque of docs/model.md sec. 6. Each plant's element adds where the torques and the aerodynamic forces act.
#pragma once

#include <cmath>

#include <Simbody.h>

#include "body_table.hpp"

namespace moto::sim::detail {

class InputActuatorElement : public SimTK::Force::Custom::Implementation {
 public:
  /// `forces` and `matter` must outlive the element (members of the plant's system); every body
  /// of `matter` must exist (BodyTable).
  InputActuatorElement(const SimTK::GeneralForceSubsystem& forces, const SimTK::SimbodyMatterSubsystem& matter)
      : forces_(&forces), matter_(&matter), body_table_(matter) {}

  /// Allocates the input variable (zero inputs by default).
  void realizeTopology(SimTK::State& s) const override {
    input_ix_ = forces_->allocateDiscreteVariable(s, SimTK::Stage::Dynamics, new SimTK::Value<SimTK::Vec4>(SimTK::Vec4(0)));
  }
  void realizeModel(SimTK::State& s) const override { body_table_.index_coordinates(s); }
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0.0; }
  /// Simbody's hook: the actuators apply body and mobility forces only (applyForces).
  void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& body_forces, SimTK::Vector_<SimTK::Vec3>&,
                 SimTK::Vector& mobility_forces) const final {
    applyForces(s, body_forces, mobility_forces);
  }

  /// Inputs [tau, tau_D, tau_Bf, tau_Br] [N m].
  void setInputs(SimTK::State& s, const SimTK::Vec4& u) const {
    SimTK::Value<SimTK::Vec4>::updDowncast(forces_->updDiscreteVariable(s, input_ix_)) = u;
  }
  const SimTK::Vec4& getInputs(const SimTK::State& s) const {
    // static_cast: the variable is ours, allocated as Value<Vec4> (the checked downcast is a
    // dynamic_cast without NDEBUG, once per realization).
    return static_cast<const SimTK::Value<SimTK::Vec4>&>(forces_->getDiscreteVariable(s, input_ix_)).get();
  }

 protected:
  /// Adds the actuator torques and forces at state s (Velocity stage) to the Simbody force vectors.
  virtual void applyForces(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                           SimTK::Vector& mobility_forces) const = 0;
  const SimTK::MobilizedBody& body(SimTK::MobilizedBodyIndex i) const { return body_table_[i]; }
  /// Generalized speed of a one-dof mobilizer (Pin: [rad/s]).
  double speed(const SimTK::State& s, SimTK::MobilizedBodyIndex i) const { return body_table_.u(s, i); }
  /// Torque or force f [N m or N] on the one mobility of body i (and its reaction on the parent).
  void add_mobility_force(SimTK::MobilizedBodyIndex i, double f, SimTK::Vector& mobility_forces) const {
    body_table_.add_mobility_force(i, f, mobility_forces);
  }

  const SimTK::GeneralForceSubsystem* forces_;
  const SimTK::SimbodyMatterSubsystem* matter_;

 private:
  BodyTable body_table_;
  mutable SimTK::DiscreteVariableIndex input_ix_;
};

/// [N m] rider torque tau minus the steering damper K_delta [N m s/rad] at delta_dot [rad/s] (docs/model.md sec. 6).
inline double steer_torque(double tau, double K_delta, double delta_dot) { return tau - K_delta * delta_dot; }

/// [N m] brake torque of magnitude tau_B >= 0 opposing the spin Omega [rad/s] relative to the
/// caliper's body, with the smooth sign tanh(Omega / w_s) (docs/model.md sec. 6; ModelConfig::brake_sign_speed).
inline double brake_torque(double tau_B, double Omega, double w_s) { return -tau_B * std::tanh(Omega / w_s); }

}  // namespace moto::sim::detail
