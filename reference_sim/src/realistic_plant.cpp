// The realistic Simbody plant: topology, mass split, static sag, state maps. See
// realistic_plant.hpp, docs/realistic_plant.md and docs/notation.md sec. 7 (Simbody names).
#include "moto/simbody/realistic_plant.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "moto/reference_sim/inertia_check.hpp"
#include "realistic_actuator_element.hpp"
#include "realistic_suspension_element.hpp"
#include "realistic_tyre_element.hpp"
#include "simtk_convert.hpp"
#include "gravity_element.hpp"
#include "simtk_support.hpp"

namespace moto::sim {

using SimTK::MobilizedBody;
using SimTK::Rotation;
using SimTK::Transform;
using SimTK::Vec3;

namespace {

using detail::to_vec3;

/// Parallel-axis term m ((r.r) 1 - r r^T) [kg m^2] of mass m [kg] at r [m].
Eigen::Matrix3d shift(double m, const Eigen::Vector3d& r) {
  return m * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose());
}

/// A body split into a part (given) and the remainder, so that part + remainder = whole exactly.
struct SplitBody {
  double mass;                ///< [kg]
  Eigen::Vector3d com;        ///< [m] in the frame of the whole's data
  Eigen::Matrix3d I_central;  ///< [kg m^2] about com
};
SplitBody remainder(const RigidBodyParams& whole, const Eigen::Vector3d& com_whole, const RigidBodyParams& part,
                    const Eigen::Vector3d& com_part, const std::string& what) {
  SplitBody r;
  r.mass = whole.mass - part.mass;
  r.com = (whole.mass * com_whole - part.mass * com_part) / r.mass;
  r.I_central = whole.I_Bcm_B + shift(whole.mass, com_whole - r.com) - part.I_Bcm_B - shift(part.mass, com_part - r.com);
  r.I_central = 0.5 * (r.I_central + r.I_central.transpose()).eval();
  if (!is_rigid_body_inertia(r.I_central))
    throw std::runtime_error("realistic plant: " + what + " minus its unsprung part is not a rigid-body inertia");
  return r;
}

SimTK::Body::Rigid rigid(double m, const Eigen::Vector3d& p_BoBcm_B, const Eigen::Matrix3d& I_Bcm_B) {
  return SimTK::Body::Rigid(detail::mass_properties(m, to_vec3(p_BoBcm_B), I_Bcm_B));
}

/// Nominal (Table 0) geometry of the suspension and the mass split of docs/realistic_plant.md:
/// the lower fork out of the front assembly, the swing arm out of the rear body.
struct NominalLayout {
  Eigen::Vector3d p_GfAxle_Gf;  ///< [m] front axle in the steering frame (from the steering-axis point)
  Eigen::Vector3d p_GroPivot_Gr;  ///< [m] swing-arm pivot, rear-body frame
  Eigen::Vector3d arm_dir;      ///< [-] unit pivot -> rear axle, rear-body axes
  Eigen::Vector3d p_GroAcm_Gr;  ///< [m] swing-arm mass centre, rear-body frame
  SplitBody upper_front, upper_rear;
};
NominalLayout nominal_layout(const RealisticParams& p) {
  const VehicleParams& v = p.vehicle;
  NominalLayout n;
  n.p_GfAxle_Gf = Eigen::Vector3d(v.c, 0, -v.s);
  n.upper_front = remainder(v.front_assembly, Eigen::Vector3d(v.e, 0, v.f), p.fork.lower,
                            n.p_GfAxle_Gf + p.fork.p_GfLcm_Gf, "front assembly");
  const double L = p.swing_arm.length, a0 = p.swing_arm.static_angle;
  const Eigen::Vector3d p_GroAxle_Gr(-v.l_r, 0, v.rear_wheel.radius);
  n.p_GroPivot_Gr = p_GroAxle_Gr + L * Eigen::Vector3d(std::cos(a0), 0, std::sin(a0));
  n.arm_dir = Eigen::Vector3d(-std::cos(a0), 0, -std::sin(a0));
  n.p_GroAcm_Gr = n.p_GroPivot_Gr + p.swing_arm.com_fraction * L * n.arm_dir;
  n.upper_rear = remainder(v.rear_body, Eigen::Vector3d(0, 0, v.h), p.swing_arm.arm, n.p_GroAcm_Gr, "rear body");
  return n;
}

/// The mobilized bodies (realistic_plant.hpp topology); Welds instead of the fork Slider and the
/// arm Pin without cfg.suspension.
RealisticBodies build_bodies(SimTK::SimbodyMatterSubsystem& matter, const RealisticParams& p,
                             const RealisticConfig& cfg, const NominalLayout& n) {
  const VehicleParams& v = p.vehicle;
  const Rotation R2(-v.eps, SimTK::YAxis);
  const Rotation y_to_z(-SimTK::Pi / 2, SimTK::XAxis);  // Pin z along the parent's y (axles)
  const Rotation x_to_z(-SimTK::Pi / 2, SimTK::YAxis);  // Slider x along the parent's z: Ry(-90) x = z
  const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
  // G_r on a Free mobilizer: body frame = rear-body frame (origin Gro).
  MobilizedBody::Free rear(matter.Ground(), Transform(),
                           rigid(n.upper_rear.mass, n.upper_rear.com, n.upper_rear.I_central), Transform());
  MobilizedBody::Pin front(rear, Transform(R2, R2 * Vec3(v.a, 0, 0)),
                           rigid(n.upper_front.mass, n.upper_front.com, n.upper_front.I_central), Transform());
  // Lower fork frame: steering-frame orientation, origin at the axle.
  const SimTK::Body::Rigid lower_body = rigid(p.fork.lower.mass, p.fork.p_GfLcm_Gf, p.fork.lower.I_Bcm_B);
  const Vec3 axle_f = to_vec3(n.p_GfAxle_Gf);
  const SimTK::MobilizedBodyIndex lower_ix =
      cfg.suspension
          ? MobilizedBody::Slider(front, Transform(x_to_z, axle_f), lower_body, Transform(x_to_z)).getMobilizedBodyIndex()
          : MobilizedBody::Weld(front, Transform(axle_f), lower_body, Transform()).getMobilizedBodyIndex();
  MobilizedBody::Pin front_wheel(matter.updMobilizedBody(lower_ix), Transform(y_to_z),
                                 rigid(v.front_wheel.body.mass, zero, v.front_wheel.body.I_Bcm_B), Transform(y_to_z));
  // Swing arm frame: rear-body orientation, origin at the pivot.
  const SimTK::Body::Rigid arm_body =
      rigid(p.swing_arm.arm.mass, n.p_GroAcm_Gr - n.p_GroPivot_Gr, p.swing_arm.arm.I_Bcm_B);
  const Vec3 pivot = to_vec3(n.p_GroPivot_Gr);
  const SimTK::MobilizedBodyIndex arm_ix =
      cfg.suspension
          ? MobilizedBody::Pin(rear, Transform(y_to_z, pivot), arm_body, Transform(y_to_z)).getMobilizedBodyIndex()
          : MobilizedBody::Weld(rear, Transform(pivot), arm_body, Transform()).getMobilizedBodyIndex();
  MobilizedBody::Pin rear_wheel(matter.updMobilizedBody(arm_ix),
                                Transform(y_to_z, to_vec3(p.swing_arm.length * n.arm_dir)),
                                rigid(v.rear_wheel.body.mass, zero, v.rear_wheel.body.I_Bcm_B), Transform(y_to_z));
  return {rear.getMobilizedBodyIndex(), front.getMobilizedBodyIndex(), lower_ix,
          front_wheel.getMobilizedBodyIndex(), arm_ix, rear_wheel.getMobilizedBodyIndex()};
}

/// Static sag: the springs carry the eq. (10) loads at the nominal pose (docs/realistic_plant.md,
/// static balance). Throws std::invalid_argument when a sag is outside its stroke.
SuspensionGeometry static_sag(const RealisticParams& p, const PlantStaticLoads& loads, const Eigen::Vector3d& pivot) {
  const VehicleParams& v = p.vehicle;
  SuspensionGeometry geo;
  geo.p_GroPivot_Gr = to_vec3(pivot);
  const double m_unsprung_f = p.fork.lower.mass + v.front_wheel.body.mass;  // [kg]
  geo.fork_static_force = (loads.F_fz - m_unsprung_f * v.g) * std::cos(v.eps);
  geo.fork_sag = (geo.fork_static_force - p.fork.preload) / p.fork.stiffness;
  geo.arm_static_force = std::cos(p.swing_arm.static_angle) *
                         (loads.F_rz - v.rear_wheel.body.mass * v.g - p.swing_arm.arm.mass * v.g * p.swing_arm.com_fraction);
  geo.arm_sag = (geo.arm_static_force - p.swing_arm.preload) / p.swing_arm.stiffness;
  if (!(geo.fork_sag >= 0.0 && geo.fork_sag <= p.fork.travel))
    throw std::invalid_argument("realistic plant: fork static sag " + std::to_string(geo.fork_sag) +
                                " m outside the stroke [0, travel] (" + p.source_file + ": fork.preload)");
  if (!(geo.arm_sag >= 0.0 && geo.arm_sag <= p.swing_arm.travel))
    throw std::invalid_argument("realistic plant: swing-arm static sag " + std::to_string(geo.arm_sag) +
                                " m outside the stroke [0, travel] (" + p.source_file + ": swing_arm.preload)");
  return geo;
}

void check_config(const RealisticConfig& cfg) {
  if (cfg.model.profile != ForceProfile::corrected || cfg.model.contact != ContactGeometry::exact)
    throw std::invalid_argument("moto realistic plant: only the `corrected` profile with its own toroidal contact is modelled");
  if (!(cfg.model.v_min > 0.0) || !(cfg.model.brake_sign_speed > 0.0) || !(cfg.law_min_load > 0.0))
    throw std::invalid_argument("moto realistic plant: v_min, brake_sign_speed and law_min_load must be positive");
}

}  // namespace

struct RealisticPlant::Impl {
  RealisticParams p;
  RealisticConfig cfg;
  detail::SimbodySystem sys;
  RealisticBodies bodies;
  PlantStaticLoads loads;
  SuspensionGeometry geo;
  const RealisticTyreElement* tyre = nullptr;        // owned by sys.forces
  const RealisticSuspensionElement* susp = nullptr;  // owned by sys.forces
  const RealisticActuatorElement* act = nullptr;     // owned by sys.forces
  SimTK::State model_state;                          // default state realized to Model

  Impl(const RealisticParams& params, const RealisticConfig& config) : p(params), cfg(config) {
    const NominalLayout layout = nominal_layout(p);
    bodies = build_bodies(sys.matter, p, cfg, layout);
    // eq. (10) loads at the nominal pose (all q = 0: Free at identity, i.e. the matched upright pose).
    sys.system.realizeTopology();
    loads = detail::eq10_loads(sys.system, sys.matter, sys.system.getDefaultState(), p.vehicle);
    geo = static_sag(p, loads, layout.p_GroPivot_Gr);

    detail::add_force<detail::GravityElement>(sys.forces, sys.matter, p.vehicle.g);  // first, as Force::Gravity was
    tyre = detail::add_force<RealisticTyreElement>(sys.forces, sys.forces, sys.matter, bodies, p, cfg, loads.F_fz,
                                                   loads.F_rz);
    susp = detail::add_force<RealisticSuspensionElement>(sys.forces, sys.matter, bodies, p, cfg, geo);
    act = detail::add_force<RealisticActuatorElement>(sys.forces, sys.forces, sys.matter, bodies, p, cfg);
    model_state = sys.model_state();
  }

  const MobilizedBody& mb(SimTK::MobilizedBodyIndex i) const { return sys.matter.getMobilizedBody(i); }
};

RealisticPlant::RealisticPlant(const RealisticParams& p, const RealisticConfig& cfg) {
  require_simbody_compatible(p.vehicle);
  require_no_vehicle_crown(p.vehicle);  // its crowns are those of its own file
  check_config(cfg);
  impl_ = std::make_unique<Impl>(p, cfg);
}
RealisticPlant::~RealisticPlant() = default;
RealisticPlant::RealisticPlant(RealisticPlant&&) noexcept = default;
RealisticPlant& RealisticPlant::operator=(RealisticPlant&&) noexcept = default;

const RealisticParams& RealisticPlant::params() const { return impl_->p; }
const RealisticConfig& RealisticPlant::config() const { return impl_->cfg; }
const PlantStaticLoads& RealisticPlant::static_loads() const { return impl_->loads; }
const SuspensionGeometry& RealisticPlant::suspension_geometry() const { return impl_->geo; }
const SimTK::MultibodySystem& RealisticPlant::system() const { return impl_->sys.system; }
const SimTK::SimbodyMatterSubsystem& RealisticPlant::matter() const { return impl_->sys.matter; }
const RealisticBodies& RealisticPlant::bodies() const { return impl_->bodies; }

RealisticPose RealisticPlant::settled_pose() const {
  const VehicleParams& v = impl_->p.vehicle;
  const double d_f = impl_->loads.F_fz / impl_->p.front_tyre.radial_stiffness;
  const double d_r = impl_->loads.F_rz / impl_->p.rear_tyre.radial_stiffness;
  RealisticPose pose;
  // Both axles lowered by their deflections: mu = (d_f - d_r)/wheelbase (nose down), and the rear
  // axle height z0 + l_r sin(mu) + R_r cos(mu) = R_r - d_r.
  pose.pitch = std::asin((d_f - d_r) / (v.l_f + v.l_r));
  pose.heave_Gro = -d_r - v.l_r * std::sin(pose.pitch) + v.rear_wheel.radius * (1.0 - std::cos(pose.pitch));
  return pose;
}

SimTK::State RealisticPlant::make_state(const State& X, const Input& u, const RealisticPose& pose) const {
  SimTK::State s = impl_->model_state;
  set_state(s, X, pose);
  set_inputs(s, u);
  return s;
}

void RealisticPlant::set_state(SimTK::State& s, const State& X, const RealisticPose& pose) const {
  const Impl& m = *impl_;
  const double psi = X[ix::psi], phi = X[ix::phi], mu = pose.pitch;
  Rotation R_OGr;
  R_OGr.setRotationFromThreeAnglesThreeAxes(SimTK::BodyRotationSequence, psi, SimTK::ZAxis, phi, SimTK::XAxis, mu,
                                        SimTK::YAxis);
  const Vec3 x_h(std::cos(psi), std::sin(psi), 0), y_h(-std::sin(psi), std::cos(psi), 0), z(0, 0, 1);
  const Vec3 e2(-std::sin(psi) * std::cos(phi), std::cos(psi) * std::cos(phi), std::sin(phi));
  const Vec3 w_OGr_O = X[ix::psi_dot] * z + X[ix::phi_dot] * x_h + pose.pitch_rate * e2;
  const Vec3 v_OGro_O = X[ix::v_x] * x_h + X[ix::v_y] * y_h + pose.heave_Gro_rate * z;
  const MobilizedBody::Free& rear = static_cast<const MobilizedBody::Free&>(m.mb(m.bodies.rear_body));
  rear.setQToFitTransform(s, Transform(R_OGr, Vec3(pose.x, pose.y, pose.heave_Gro)));
  rear.setUToFitAngularVelocity(s, w_OGr_O);
  rear.setUToFitLinearVelocity(s, v_OGro_O);
  m.mb(m.bodies.front_assembly).setOneQ(s, 0, X[ix::delta]);
  m.mb(m.bodies.front_assembly).setOneU(s, 0, X[ix::delta_dot]);
  m.mb(m.bodies.front_wheel).setOneQ(s, 0, pose.theta_f);
  m.mb(m.bodies.front_wheel).setOneU(s, 0, X[ix::thf_dot]);
  m.mb(m.bodies.rear_wheel).setOneQ(s, 0, pose.theta_r);
  m.mb(m.bodies.rear_wheel).setOneU(s, 0, X[ix::thr_dot]);
  if (m.cfg.suspension) {
    m.mb(m.bodies.lower_fork).setOneQ(s, 0, pose.fork);
    m.mb(m.bodies.lower_fork).setOneU(s, 0, pose.fork_rate);
    m.mb(m.bodies.swing_arm).setOneQ(s, 0, pose.arm);
    m.mb(m.bodies.swing_arm).setOneU(s, 0, pose.arm_rate);
  }
  m.tyre->setRelaxedForces(s, detail::tyre_forces_of(X));
}

namespace {
/// phi [rad] of R_OGr = Rz(psi) Rx(phi) Ry(mu) (header).
double roll_of(const Rotation& R_OGr) { return std::asin(std::max(-1.0, std::min(1.0, R_OGr.asMat33()(2, 1)))); }
/// psi, phi, mu [rad] of R_OGr = Rz(psi) Rx(phi) Ry(mu) (header).
Vec3 attitude(const Rotation& R_OGr) {
  const SimTK::Mat33& R = R_OGr.asMat33();
  return Vec3(std::atan2(-R(0, 1), R(1, 1)), roll_of(R_OGr), std::atan2(-R(2, 0), R(2, 2)));
}
}  // namespace

double RealisticPlant::roll(const SimTK::State& s) const {
  const Impl& m = *impl_;
  m.sys.system.realize(s, SimTK::Stage::Position);
  return roll_of(m.mb(m.bodies.rear_body).getBodyRotation(s));
}

State RealisticPlant::get_X(const SimTK::State& s) const {
  const Impl& m = *impl_;
  m.sys.system.realize(s, SimTK::Stage::Velocity);
  const MobilizedBody& rear = m.mb(m.bodies.rear_body);
  const Vec3 att = attitude(rear.getBodyRotation(s));
  const double psi = att[0], phi = att[1];
  const Vec3 x_h(std::cos(psi), std::sin(psi), 0), y_h(-std::sin(psi), std::cos(psi), 0);
  const Vec3& w_OGr_O = rear.getBodyAngularVelocity(s);
  const double w1 = SimTK::dot(w_OGr_O, x_h), w2 = SimTK::dot(w_OGr_O, y_h), w3 = w_OGr_O[2];
  const double mu_dot = w2 / std::cos(phi);
  const Vec3& v_OGro_O = rear.getBodyOriginVelocity(s);
  State X;
  X[ix::psi] = psi;
  X[ix::phi] = phi;
  X[ix::delta] = m.mb(m.bodies.front_assembly).getOneQ(s, 0);
  X[ix::v_x] = SimTK::dot(v_OGro_O, x_h);
  X[ix::v_y] = SimTK::dot(v_OGro_O, y_h);
  X[ix::psi_dot] = w3 - mu_dot * std::sin(phi);
  X[ix::phi_dot] = w1;
  X[ix::delta_dot] = m.mb(m.bodies.front_assembly).getOneU(s, 0);
  X[ix::thf_dot] = m.mb(m.bodies.front_wheel).getOneU(s, 0);
  X[ix::thr_dot] = m.mb(m.bodies.rear_wheel).getOneU(s, 0);
  detail::set_tyre_forces(X, m.tyre->getRelaxedForces(s));
  return X;
}

FullState RealisticPlant::get_full(const SimTK::State& s) const {
  FullState Z;
  Z.head<ix::n>() = get_X(s);
  const Vec3& p_OGro_O = impl_->mb(impl_->bodies.rear_body).getBodyOriginLocation(s);
  Z[ifull::x] = p_OGro_O[0];  // V is the ground projection of Gro
  Z[ifull::y] = p_OGro_O[1];
  return Z;
}

RealisticPose RealisticPlant::get_pose(const SimTK::State& s) const {
  const Impl& m = *impl_;
  m.sys.system.realize(s, SimTK::Stage::Velocity);
  const MobilizedBody& rear = m.mb(m.bodies.rear_body);
  const Vec3 att = attitude(rear.getBodyRotation(s));
  const Vec3& p_OGro_O = rear.getBodyOriginLocation(s);
  const Vec3& w_OGr_O = rear.getBodyAngularVelocity(s);
  const Vec3 y_h(-std::sin(att[0]), std::cos(att[0]), 0);
  RealisticPose pose;
  pose.x = p_OGro_O[0];
  pose.y = p_OGro_O[1];
  pose.heave_Gro = p_OGro_O[2];
  pose.pitch = att[2];
  pose.heave_Gro_rate = rear.getBodyOriginVelocity(s)[2];
  pose.pitch_rate = SimTK::dot(w_OGr_O, y_h) / std::cos(att[1]);
  pose.theta_f = m.mb(m.bodies.front_wheel).getOneQ(s, 0);
  pose.theta_r = m.mb(m.bodies.rear_wheel).getOneQ(s, 0);
  if (m.cfg.suspension) {
    pose.fork = m.mb(m.bodies.lower_fork).getOneQ(s, 0);
    pose.fork_rate = m.mb(m.bodies.lower_fork).getOneU(s, 0);
    pose.arm = m.mb(m.bodies.swing_arm).getOneQ(s, 0);
    pose.arm_rate = m.mb(m.bodies.swing_arm).getOneU(s, 0);
  }
  return pose;
}

RealisticExtras RealisticPlant::get_extras(const SimTK::State& s) const {
  const Impl& m = *impl_;
  RealisticExtras e;
  const RealisticPose pose = get_pose(s);
  e.pitch = pose.pitch;
  e.heave_Gr = m.mb(m.bodies.rear_body).findStationLocationInGround(s, Vec3(0, 0, m.p.vehicle.h))[2];
  const SuspensionSample su = m.susp->evaluate(s);
  e.fork_travel = su.fork_travel;
  e.arm_travel = su.arm_travel;
  e.arm_angle = m.p.swing_arm.static_angle - pose.arm;
  const auto c = contacts(s);
  e.F_fz = c[0].Fz;
  e.F_rz = c[1].Fz;
  return e;
}

void RealisticPlant::set_inputs(SimTK::State& s, const Input& u) const {
  impl_->act->setInputs(s, detail::to_vec4(u));
}

Input RealisticPlant::get_inputs(const SimTK::State& s) const {
  return detail::to_input(impl_->act->getInputs(s));
}

std::array<RealisticContact, 2> RealisticPlant::contacts(const SimTK::State& s) const {
  impl_->sys.system.realize(s, SimTK::Stage::Velocity);
  return impl_->tyre->evaluate(s);
}

SuspensionSample RealisticPlant::suspension(const SimTK::State& s) const {
  impl_->sys.system.realize(s, SimTK::Stage::Velocity);
  return impl_->susp->evaluate(s);
}

RealisticActuatorSample RealisticPlant::actuators(const SimTK::State& s) const {
  impl_->sys.system.realize(s, SimTK::Stage::Velocity);
  return impl_->act->evaluate(s);
}

double RealisticPlant::kinetic_energy(const SimTK::State& s) const {
  return detail::kinetic_energy(impl_->sys.system, impl_->sys.matter, s);
}
double RealisticPlant::potential_energy(const SimTK::State& s) const {
  return detail::potential_energy(impl_->sys.system, s);
}

SimTK::Vec3 RealisticPlant::mass_centre(const SimTK::State& s) const {
  impl_->sys.system.realize(s, SimTK::Stage::Position);
  return impl_->sys.matter.calcSystemMassCenterLocationInGround(s);
}

SimTK::Vec3 RealisticPlant::mass_centre_acceleration(const SimTK::State& s) const {
  impl_->sys.system.realize(s, SimTK::Stage::Acceleration);
  return impl_->sys.matter.calcSystemMassCenterAccelerationInGround(s);
}

std::pair<double, int> RealisticPlant::lowest_touch_point(const SimTK::State& s) const {
  const Impl& m = *impl_;
  m.sys.system.realize(s, SimTK::Stage::Position);
  // MobilizedBody::findStationLocationInGround of each point on one look-up of the pose (docs/simbody.md sec. 6).
  const Transform& X_OGr = m.mb(m.bodies.rear_body).getBodyTransform(s);
  std::pair<double, int> best{std::numeric_limits<double>::infinity(), -1};
  for (std::size_t i = 0; i < m.p.touch_points.size(); ++i) {
    const double z = (X_OGr * to_vec3(m.p.touch_points[i].p_GroP_Gr))[2];
    if (z < best.first) best = {z, static_cast<int>(i)};
  }
  return best;
}

}  // namespace moto::sim
