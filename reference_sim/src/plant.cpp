// Simbody model of the four-body motorcycle (docs/model.md sec. 1, Table 0) and the maps between Simbody's
// (q, u, z) and the project's X (docs/model.md sec. 1). See plant.hpp for the topology and the speed map.
#include "moto/simbody/plant.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "actuator_force_element.hpp"
#include "moto/reference_sim/inertia_check.hpp"
#include "simtk_convert.hpp"
#include "gravity_element.hpp"
#include "simtk_support.hpp"
#include "tyre_force_element.hpp"

namespace moto::sim {

using SimTK::MobilizedBody;
using SimTK::Rotation;
using SimTK::Transform;
using SimTK::Vec3;

namespace {

/// Rigid body of Table 1 data b with its mass centre at p_BoBcm_B [m] of the body frame.
SimTK::Body::Rigid rigid(const RigidBodyParams& b, const Vec3& p_BoBcm_B) {
  return SimTK::Body::Rigid(detail::mass_properties(b.mass, p_BoBcm_B, b.I_Bcm_B));
}

void check_config(const ModelConfig& cfg) {
  if (cfg.profile != ForceProfile::corrected)
    throw std::invalid_argument("moto reference plant: only the `corrected` force profile is modelled (docs/model.md sec. 6)");
  if (cfg.contact != ContactGeometry::exact)
    throw std::invalid_argument("moto reference plant: only the `exact` contact geometry is modelled (docs/model.md sec. 8.1)");
  if (!(cfg.v_min > 0.0) || !(cfg.brake_sign_speed > 0.0))
    throw std::invalid_argument("moto reference plant: v_min and brake_sign_speed must be positive");
}

}  // namespace

struct Plant::Impl {
  VehicleParams p;
  ModelConfig cfg;
  detail::SimbodySystem sys;
  SimTK::MultibodySystem& system = sys.system;
  SimTK::SimbodyMatterSubsystem& matter = sys.matter;
  SimTK::GeneralForceSubsystem& forces = sys.forces;
  PlantBodies bodies;
  std::shared_ptr<PlantStaticLoads> loads = std::make_shared<PlantStaticLoads>();
  const TyreForceElement* tyre = nullptr;      // owned by `forces`
  const ActuatorForceElement* act = nullptr;   // owned by `forces`
  std::array<int, 7> u_of_v{};  // Simbody mobility index of v_i (v order = [x, y, psi, phi, delta, thf, thr] slots)
  std::array<int, 7> q_of_q{};  // Simbody coordinate index of q_i
  SimTK::State model_state;     // default state realized to Model

  Impl(const VehicleParams& params, const ModelConfig& config) : p(params), cfg(config) {
    const double eps = p.eps;
    const Rotation R2(-eps, SimTK::YAxis);           // docs/model.md sec. 1: about y by -eps
    const Rotation x_to_z(SimTK::Pi / 2, SimTK::YAxis);  // Pin z along the parent's x (roll)
    const Rotation y_to_z(-SimTK::Pi / 2, SimTK::XAxis); // Pin z along the parent's y (axles)

    // V: massless carriage, Planar (rotation about z, x, y in ground axes; docs/simbody.md).
    MobilizedBody::Planar carriage(matter.Ground(), Transform(), SimTK::Body::Massless(), Transform());
    // G_r: roll phi about x_V through the rear crown line K = V + r_c,r z (docs/model.md sec. 3; thin
    // disc r_c,r = 0: at ground level); R_Vr = R1(phi). Both joint frames sit at K, so the rear-body
    // frame is V upright and its points keep their Table 0 places ([0, 0, h], [-l_r, 0, R_r], R2 [a, 0, 0]).
    const Vec3 p_VK_V(0, 0, p.rear_wheel.crown_radius);
    MobilizedBody::Pin rear(carriage, Transform(x_to_z, p_VK_V), rigid(p.rear_body, Vec3(0, 0, p.h)),
                            Transform(x_to_z, p_VK_V));
    // R_r: spin theta_r about the rear axle (body y) at [-l_r, 0, R_r].
    MobilizedBody::Pin rear_wheel(rear, Transform(y_to_z, Vec3(-p.l_r, 0, p.rear_wheel.radius)),
                                  rigid(p.rear_wheel.body, Vec3(0)), Transform(y_to_z));
    // G_f: steer delta about the steering axis z of R2(eps), through R2(eps)[a, 0, 0].
    MobilizedBody::Pin front(rear, Transform(R2, R2 * Vec3(p.a, 0, 0)),
                             rigid(p.front_assembly, Vec3(p.e, 0, p.f)), Transform());
    // R_f: spin theta_f about the front axle (G_f frame y) at [c, 0, -s].
    MobilizedBody::Pin front_wheel(front, Transform(y_to_z, Vec3(p.c, 0, -p.s)),
                                   rigid(p.front_wheel.body, Vec3(0)), Transform(y_to_z));
    bodies = {carriage.getMobilizedBodyIndex(), rear.getMobilizedBodyIndex(), rear_wheel.getMobilizedBodyIndex(),
              front.getMobilizedBodyIndex(), front_wheel.getMobilizedBodyIndex()};

    detail::add_force<detail::GravityElement>(forces, matter, p.g);  // docs/model.md sec. 1: g along -z
    tyre = detail::add_force<TyreForceElement>(forces, forces, matter, bodies, p, cfg, loads);
    act = detail::add_force<ActuatorForceElement>(forces, forces, matter, bodies, p, cfg);
    model_state = sys.model_state();

    const MobilizedBody& V = matter.getMobilizedBody(bodies.carriage);
    const MobilizedBody* pins[5] = {nullptr, &matter.getMobilizedBody(bodies.rear_body),
                                    &matter.getMobilizedBody(bodies.front_assembly),
                                    &matter.getMobilizedBody(bodies.front_wheel),
                                    &matter.getMobilizedBody(bodies.rear_wheel)};
    // Planar order is (psi, x, y); project order is (x, y, psi).
    const int u0 = V.getFirstUIndex(model_state), q0 = V.getFirstQIndex(model_state);
    u_of_v[iq::x] = u0 + 1; u_of_v[iq::y] = u0 + 2; u_of_v[iq::psi] = u0;
    q_of_q[iq::x] = q0 + 1; q_of_q[iq::y] = q0 + 2; q_of_q[iq::psi] = q0;
    const int pin_slot[5] = {-1, iq::phi, iq::delta, iq::thf, iq::thr};
    for (int i = 1; i < 5; ++i) {
      u_of_v[pin_slot[i]] = pins[i]->getFirstUIndex(model_state);
      q_of_q[pin_slot[i]] = pins[i]->getFirstQIndex(model_state);
    }

    // eq. (10) with l_m from the machine's mass centre at upright (all q = 0), docs/model.md sec. 7.
    *loads = detail::eq10_loads(system, matter, model_state, p);
  }
};

Plant::Plant(const VehicleParams& p, const ModelConfig& cfg) {
  require_simbody_compatible(p);  // docs/model.md sec. 16, docs/simbody.md: before Simbody sees the data
  require_crowns_in_range(p);  // docs/model.md sec. 8.1
  check_config(cfg);
  impl_ = std::make_unique<Impl>(p, cfg);
}
Plant::~Plant() = default;
Plant::Plant(Plant&&) noexcept = default;
Plant& Plant::operator=(Plant&&) noexcept = default;

const VehicleParams& Plant::params() const { return impl_->p; }
const ModelConfig& Plant::config() const { return impl_->cfg; }
const PlantStaticLoads& Plant::static_loads() const { return *impl_->loads; }
const SimTK::MultibodySystem& Plant::system() const { return impl_->system; }
const SimTK::SimbodyMatterSubsystem& Plant::matter() const { return impl_->matter; }
const PlantBodies& Plant::bodies() const { return impl_->bodies; }

SimTK::State Plant::make_state(const State& X, const Input& u, const PlantPose& pose) const {
  SimTK::State s = impl_->model_state;
  set_state(s, X, pose);
  set_inputs(s, u);
  return s;
}

void Plant::set_state(SimTK::State& s, const State& X, const PlantPose& pose) const {
  const auto& qi = impl_->q_of_q;
  const auto& ui = impl_->u_of_v;
  SimTK::Vector& q = s.updQ();
  q[qi[iq::x]] = pose.x;
  q[qi[iq::y]] = pose.y;
  q[qi[iq::psi]] = X[ix::psi];
  q[qi[iq::phi]] = X[ix::phi];
  q[qi[iq::delta]] = X[ix::delta];
  q[qi[iq::thf]] = pose.theta_f;
  q[qi[iq::thr]] = pose.theta_r;
  // docs/model.md sec. 2 `body`: (x_dot, y_dot) = R_OV (v_x, v_y).
  const double c = std::cos(X[ix::psi]), sn = std::sin(X[ix::psi]);
  SimTK::Vector& u = s.updU();
  u[ui[iq::x]] = c * X[ix::v_x] - sn * X[ix::v_y];
  u[ui[iq::y]] = sn * X[ix::v_x] + c * X[ix::v_y];
  for (int i = iq::psi; i < iq::n; ++i) u[ui[i]] = X[ix::v0 + i];
  impl_->tyre->setRelaxedForces(s, detail::tyre_forces_of(X));
}

Vec7<double> Plant::get_q(const SimTK::State& s) const {
  Vec7<double> q;
  for (int i = 0; i < iq::n; ++i) q[i] = s.getQ()[impl_->q_of_q[i]];
  return q;
}

Vec7<double> Plant::get_v_body(const SimTK::State& s) const {
  const auto& ui = impl_->u_of_v;
  const SimTK::Vector& u = s.getU();
  const double psi = s.getQ()[impl_->q_of_q[iq::psi]];
  const double c = std::cos(psi), sn = std::sin(psi);
  Vec7<double> v;
  v[0] = c * u[ui[iq::x]] + sn * u[ui[iq::y]];   // v_x
  v[1] = -sn * u[ui[iq::x]] + c * u[ui[iq::y]];  // v_y
  for (int i = iq::psi; i < iq::n; ++i) v[i] = u[ui[i]];
  return v;
}

State Plant::get_X(const SimTK::State& s) const {
  const Vec7<double> q = get_q(s);
  State X;
  X[ix::psi] = q[iq::psi];
  X[ix::phi] = q[iq::phi];
  X[ix::delta] = q[iq::delta];
  X.segment<7>(ix::v0) = get_v_body(s);
  detail::set_tyre_forces(X, impl_->tyre->getRelaxedForces(s));
  return X;
}

FullState Plant::get_full(const SimTK::State& s) const {
  FullState Z;
  Z.head<ix::n>() = get_X(s);
  const PlantPose pose = get_pose(s);
  Z[ifull::x] = pose.x;
  Z[ifull::y] = pose.y;
  return Z;
}

PlantPose Plant::get_pose(const SimTK::State& s) const {
  const Vec7<double> q = get_q(s);
  return {q[iq::x], q[iq::y], q[iq::thf], q[iq::thr]};
}

void Plant::set_inputs(SimTK::State& s, const Input& u) const {
  impl_->act->setInputs(s, detail::to_vec4(u));
}

Input Plant::get_inputs(const SimTK::State& s) const {
  return detail::to_input(impl_->act->getInputs(s));
}

Eigen::Matrix<double, 7, 7> Plant::speed_map(const SimTK::State& s) const {
  const auto& ui = impl_->u_of_v;
  const double psi = s.getQ()[impl_->q_of_q[iq::psi]];
  const double c = std::cos(psi), sn = std::sin(psi);
  Eigen::Matrix<double, 7, 7> T = Eigen::Matrix<double, 7, 7>::Zero();
  T(ui[iq::x], 0) = c;
  T(ui[iq::x], 1) = -sn;
  T(ui[iq::y], 0) = sn;
  T(ui[iq::y], 1) = c;
  for (int i = iq::psi; i < iq::n; ++i) T(ui[i], i) = 1.0;
  return T;
}

Eigen::Matrix<double, 7, 7> Plant::simbody_mass_matrix(const SimTK::State& s) const {
  impl_->system.realize(s, SimTK::Stage::Position);
  SimTK::Matrix M;
  impl_->matter.calcM(s, M);
  Eigen::Matrix<double, 7, 7> Ms;
  for (int i = 0; i < 7; ++i)
    for (int j = 0; j < 7; ++j) Ms(i, j) = M(i, j);
  return Ms;
}

Mat7<double> Plant::mass_matrix(const SimTK::State& s) const {
  const Eigen::Matrix<double, 7, 7> T = speed_map(s);
  return T.transpose() * simbody_mass_matrix(s) * T;
}

Vec7<double> Plant::v_dot(const SimTK::State& s) const {
  impl_->system.realize(s, SimTK::Stage::Acceleration);
  const auto& ui = impl_->u_of_v;
  const SimTK::Vector& ud = s.getUDot();
  const Vec7<double> v = get_v_body(s);
  const double psi = s.getQ()[impl_->q_of_q[iq::psi]];
  const double c = std::cos(psi), sn = std::sin(psi);
  const double psi_dot = v[iq::psi];
  Vec7<double> vd;
  vd[0] = c * ud[ui[iq::x]] + sn * ud[ui[iq::y]] + psi_dot * v[1];   // v_x_dot (plant.hpp)
  vd[1] = -sn * ud[ui[iq::x]] + c * ud[ui[iq::y]] - psi_dot * v[0];  // v_y_dot
  for (int i = iq::psi; i < iq::n; ++i) vd[i] = ud[ui[i]];
  return vd;
}

Eigen::Vector4d Plant::tyre_force_rates(const SimTK::State& s) const {
  impl_->system.realize(s, SimTK::Stage::Dynamics);
  const SimTK::Vec4 r = impl_->tyre->getRelaxedForceRates(s);
  return Eigen::Vector4d(r[0], r[1], r[2], r[3]);
}

std::array<ContactSample, 2> Plant::contacts(const SimTK::State& s) const {
  impl_->system.realize(s, SimTK::Stage::Velocity);
  return impl_->tyre->evaluate(s);
}

ActuatorSample Plant::actuators(const SimTK::State& s) const {
  impl_->system.realize(s, SimTK::Stage::Velocity);
  return impl_->act->evaluate(s);
}

State Plant::x_dot(const SimTK::State& s) const {
  State Xd;
  const Vec7<double> v = get_v_body(s);
  Xd[ix::psi] = v[iq::psi];
  Xd[ix::phi] = v[iq::phi];
  Xd[ix::delta] = v[iq::delta];
  Xd.segment<7>(ix::v0) = v_dot(s);
  Xd.segment<4>(ix::F_fx) = tyre_force_rates(s);
  return Xd;
}

double Plant::kinetic_energy(const SimTK::State& s) const {
  return detail::kinetic_energy(impl_->system, impl_->matter, s);
}
double Plant::potential_energy(const SimTK::State& s) const { return detail::potential_energy(impl_->system, s); }

}  // namespace moto::sim
