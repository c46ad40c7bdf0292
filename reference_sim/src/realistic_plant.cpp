// The realistic Simbody plant (issue 6): topology, mass split, static sag, state maps. See
// realistic_plant.hpp and docs/realistic_plant.md.
#include "moto/reference_sim/realistic_plant.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "moto/reference_sim/inertia_check.hpp"
#include "simtk_support.hpp"

namespace moto::sim {

using SimTK::MobilizedBody;
using SimTK::Rotation;
using SimTK::Transform;
using SimTK::Vec3;

namespace {

using detail::to_inertia;  // simtk_support.hpp
Vec3 simtk(const Eigen::Vector3d& v) { return Vec3(v[0], v[1], v[2]); }

/// Parallel-axis term m ((r.r) 1 - r r^T).
Eigen::Matrix3d shift(double m, const Eigen::Vector3d& r) {
  return m * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose());
}

/// A body split into a part (given) and the remainder, so that part + remainder = whole exactly.
struct SplitBody {
  double mass;
  Eigen::Vector3d com;
  Eigen::Matrix3d I_central;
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

SimTK::MassProperties mass_props(double m, const Eigen::Vector3d& com, const Eigen::Matrix3d& I) {
  return SimTK::MassProperties(m, simtk(com), to_inertia(I).shiftFromMassCenter(simtk(com), m));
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
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter;
  SimTK::GeneralForceSubsystem forces;
  RealisticBodies bodies;
  PlantStaticLoads loads;
  SuspensionGeometry geo;
  const RealisticTyreElement* tyre = nullptr;
  const RealisticSuspensionElement* susp = nullptr;
  const RealisticActuatorElement* act = nullptr;
  SimTK::State model_state;

  Impl(const RealisticParams& params, const RealisticConfig& config)
      : p(params), cfg(config), system(), matter(system), forces(system) {
    forces.setNumberOfThreads(1);
    const VehicleParams& v = p.vehicle;
    const Rotation R2(-v.eps, SimTK::YAxis);
    const Rotation y_to_z(-SimTK::Pi / 2, SimTK::XAxis);  // Pin z along the parent's y (axles)
    const Rotation x_to_z(-SimTK::Pi / 2, SimTK::YAxis);  // Slider x along the parent's z: Ry(-90) x = z

    // Nominal geometry (Table 0) and the mass split.
    const Eigen::Vector3d axle_f_Gf(v.c, 0, -v.s);  // front axle in the steering frame
    const Eigen::Vector3d com_f_Gf(v.e, 0, v.f);
    const Eigen::Vector3d com_lower_Gf = axle_f_Gf + p.fork.p_GfLcm_Gf;
    const SplitBody upper_f = remainder(v.front_assembly, com_f_Gf, p.fork.lower, com_lower_Gf, "front assembly");
    const double L = p.swing_arm.length, a0 = p.swing_arm.static_angle;
    const Eigen::Vector3d axle_r(-v.l_r, 0, v.rear_wheel.radius);
    const Eigen::Vector3d pivot = axle_r + L * Eigen::Vector3d(std::cos(a0), 0, std::sin(a0));
    const Eigen::Vector3d arm_dir(-std::cos(a0), 0, -std::sin(a0));  // pivot -> axle
    const Eigen::Vector3d com_arm = pivot + p.swing_arm.com_fraction * L * arm_dir;
    const SplitBody upper_r = remainder(v.rear_body, Eigen::Vector3d(0, 0, v.h), p.swing_arm.arm, com_arm, "rear body");
    geo.p_OrPivot_Gr = simtk(pivot);

    // G_r on a Free mobilizer: body frame = rear-body frame (origin O_r).
    MobilizedBody::Free rear(matter.Ground(), Transform(),
                             SimTK::Body::Rigid(mass_props(upper_r.mass, upper_r.com, upper_r.I_central)), Transform());
    MobilizedBody::Pin front(rear, Transform(R2, R2 * Vec3(v.a, 0, 0)),
                             SimTK::Body::Rigid(mass_props(upper_f.mass, upper_f.com, upper_f.I_central)), Transform());
    // Lower fork frame: steering-frame orientation, origin at the axle.
    const SimTK::Body::Rigid lower_body(
        mass_props(p.fork.lower.mass, p.fork.p_GfLcm_Gf, p.fork.lower.I_Bcm_B));
    const SimTK::MobilizedBodyIndex lower_ix =
        cfg.suspension
            ? MobilizedBody::Slider(front, Transform(x_to_z, simtk(axle_f_Gf)), lower_body, Transform(x_to_z))
                  .getMobilizedBodyIndex()
            : MobilizedBody::Weld(front, Transform(simtk(axle_f_Gf)), lower_body, Transform()).getMobilizedBodyIndex();
    MobilizedBody::Pin front_wheel(matter.updMobilizedBody(lower_ix), Transform(y_to_z), SimTK::Body::Rigid(mass_props(
                                       v.front_wheel.body.mass, Eigen::Vector3d::Zero(), v.front_wheel.body.I_Bcm_B)),
                                   Transform(y_to_z));
    // Swing arm frame: rear-body orientation, origin at the pivot.
    const SimTK::Body::Rigid arm_body(mass_props(p.swing_arm.arm.mass, com_arm - pivot, p.swing_arm.arm.I_Bcm_B));
    const SimTK::MobilizedBodyIndex arm_ix =
        cfg.suspension
            ? MobilizedBody::Pin(rear, Transform(y_to_z, simtk(pivot)), arm_body, Transform(y_to_z)).getMobilizedBodyIndex()
            : MobilizedBody::Weld(rear, Transform(simtk(pivot)), arm_body, Transform()).getMobilizedBodyIndex();
    MobilizedBody::Pin rear_wheel(matter.updMobilizedBody(arm_ix), Transform(y_to_z, simtk(L * arm_dir)),
                                  SimTK::Body::Rigid(mass_props(v.rear_wheel.body.mass, Eigen::Vector3d::Zero(),
                                                                v.rear_wheel.body.I_Bcm_B)),
                                  Transform(y_to_z));
    bodies = {rear.getMobilizedBodyIndex(), front.getMobilizedBodyIndex(), lower_ix,
              front_wheel.getMobilizedBodyIndex(), arm_ix, rear_wheel.getMobilizedBodyIndex()};

    // spec 4 loads at the nominal pose (all q = 0: Free at identity, i.e. the matched upright pose).
    {
      SimTK::MultibodySystem& sys = system;
      sys.realizeTopology();
      SimTK::State s0 = sys.getDefaultState();
      sys.realize(s0, SimTK::Stage::Position);
      const Vec3 com = matter.calcSystemMassCenterLocationInGround(s0);
      loads.m = matter.calcSystemMass(s0);
      loads.l_m = com[0];
      loads.h_m = com[2];
      const double wb = v.l_r + v.l_f;
      loads.F_fz = loads.m * v.g * (v.l_r + loads.l_m) / wb;
      loads.F_rz = loads.m * v.g * (v.l_f - loads.l_m) / wb;
    }
    // Static sag: springs carry the eq. (10) loads at the nominal pose (docs: static balance).
    const double m_unsprung_f = p.fork.lower.mass + v.front_wheel.body.mass;
    geo.fork_static_force = (loads.F_fz - m_unsprung_f * v.g) * std::cos(v.eps);
    geo.fork_sag = (geo.fork_static_force - p.fork.preload) / p.fork.stiffness;
    geo.arm_static_force = std::cos(a0) * (loads.F_rz - v.rear_wheel.body.mass * v.g -
                                           p.swing_arm.arm.mass * v.g * p.swing_arm.com_fraction);
    geo.arm_sag = (geo.arm_static_force - p.swing_arm.preload) / p.swing_arm.stiffness;
    if (!(geo.fork_sag >= 0.0 && geo.fork_sag <= p.fork.travel))
      throw std::invalid_argument("realistic plant: fork static sag " + std::to_string(geo.fork_sag) +
                                  " m outside the stroke [0, travel] (" + p.source_file + ": fork.preload)");
    if (!(geo.arm_sag >= 0.0 && geo.arm_sag <= p.swing_arm.travel))
      throw std::invalid_argument("realistic plant: swing-arm static sag " + std::to_string(geo.arm_sag) +
                                  " m outside the stroke [0, travel] (" + p.source_file + ": swing_arm.preload)");

    SimTK::Force::Gravity(forces, matter, -SimTK::ZAxis, v.g);
    auto* t = new RealisticTyreElement(forces, matter, bodies, p, cfg, loads.F_fz, loads.F_rz);
    SimTK::Force::Custom(forces, t);
    tyre = t;
    auto* su = new RealisticSuspensionElement(matter, bodies, p, cfg, geo);
    SimTK::Force::Custom(forces, su);
    susp = su;
    auto* a = new RealisticActuatorElement(forces, matter, bodies, p, cfg);
    SimTK::Force::Custom(forces, a);
    act = a;

    system.realizeTopology();
    model_state = system.getDefaultState();
    system.realizeModel(model_state);
  }

  const MobilizedBody& mb(SimTK::MobilizedBodyIndex i) const { return matter.getMobilizedBody(i); }
};

RealisticPlant::RealisticPlant(const RealisticParams& p, const RealisticConfig& cfg) {
  require_simbody_compatible(p.vehicle);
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
const SimTK::MultibodySystem& RealisticPlant::system() const { return impl_->system; }
const SimTK::SimbodyMatterSubsystem& RealisticPlant::matter() const { return impl_->matter; }
const RealisticBodies& RealisticPlant::bodies() const { return impl_->bodies; }

RealisticPose RealisticPlant::settled_pose() const {
  const VehicleParams& v = impl_->p.vehicle;
  const double d_f = impl_->loads.F_fz / impl_->p.front_tyre.radial_stiffness;
  const double d_r = impl_->loads.F_rz / impl_->p.rear_tyre.radial_stiffness;
  RealisticPose pose;
  // Both axles lowered by their deflections: mu = (d_f - d_r)/wheelbase (nose down), and the rear
  // axle height z0 + l_r sin(mu) + R_r cos(mu) = R_r - d_r.
  pose.pitch = std::asin((d_f - d_r) / (v.l_f + v.l_r));
  pose.heave = -d_r - v.l_r * std::sin(pose.pitch) + v.rear_wheel.radius * (1.0 - std::cos(pose.pitch));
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
  Rotation R;
  R.setRotationFromThreeAnglesThreeAxes(SimTK::BodyRotationSequence, psi, SimTK::ZAxis, phi, SimTK::XAxis, mu,
                                        SimTK::YAxis);
  const Vec3 x_h(std::cos(psi), std::sin(psi), 0), y_h(-std::sin(psi), std::cos(psi), 0), z(0, 0, 1);
  const Vec3 e2(-std::sin(psi) * std::cos(phi), std::cos(psi) * std::cos(phi), std::sin(phi));
  const Vec3 w = X[ix::psi_dot] * z + X[ix::phi_dot] * x_h + pose.pitch_rate * e2;
  const Vec3 vel = X[ix::v_x] * x_h + X[ix::v_y] * y_h + pose.heave_rate * z;
  const MobilizedBody::Free& rear = static_cast<const MobilizedBody::Free&>(m.mb(m.bodies.rear_body));
  rear.setQToFitTransform(s, Transform(R, Vec3(pose.x, pose.y, pose.heave)));
  rear.setUToFitAngularVelocity(s, w);
  rear.setUToFitLinearVelocity(s, vel);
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
  m.tyre->setRelaxedForces(s, SimTK::Vec4(X[ix::F_fx], X[ix::F_rx], X[ix::F_fy], X[ix::F_ry]));
}

namespace {
/// psi, phi, mu of R = Rz(psi) Rx(phi) Ry(mu) (header).
Vec3 attitude(const Rotation& Rot) {
  const SimTK::Mat33& R = Rot.asMat33();
  const double phi = std::asin(std::max(-1.0, std::min(1.0, R(2, 1))));
  return Vec3(std::atan2(-R(0, 1), R(1, 1)), phi, std::atan2(-R(2, 0), R(2, 2)));
}
}  // namespace

State RealisticPlant::get_X(const SimTK::State& s) const {
  const Impl& m = *impl_;
  m.system.realize(s, SimTK::Stage::Velocity);
  const MobilizedBody& rear = m.mb(m.bodies.rear_body);
  const Vec3 att = attitude(rear.getBodyRotation(s));
  const double psi = att[0], phi = att[1];
  const Vec3 x_h(std::cos(psi), std::sin(psi), 0), y_h(-std::sin(psi), std::cos(psi), 0);
  const Vec3& w = rear.getBodyAngularVelocity(s);
  const double w1 = SimTK::dot(w, x_h), w2 = SimTK::dot(w, y_h), w3 = w[2];
  const double mu_dot = w2 / std::cos(phi);
  const Vec3& vel = rear.getBodyOriginVelocity(s);
  State X;
  X[ix::psi] = psi;
  X[ix::phi] = phi;
  X[ix::delta] = m.mb(m.bodies.front_assembly).getOneQ(s, 0);
  X[ix::v_x] = SimTK::dot(vel, x_h);
  X[ix::v_y] = SimTK::dot(vel, y_h);
  X[ix::psi_dot] = w3 - mu_dot * std::sin(phi);
  X[ix::phi_dot] = w1;
  X[ix::delta_dot] = m.mb(m.bodies.front_assembly).getOneU(s, 0);
  X[ix::thf_dot] = m.mb(m.bodies.front_wheel).getOneU(s, 0);
  X[ix::thr_dot] = m.mb(m.bodies.rear_wheel).getOneU(s, 0);
  const SimTK::Vec4 F = m.tyre->getRelaxedForces(s);
  for (int i = 0; i < 4; ++i) X[ix::F_fx + i] = F[i];
  return X;
}

FullState RealisticPlant::get_full(const SimTK::State& s) const {
  FullState Z;
  Z.head<ix::n>() = get_X(s);
  const Vec3& O = impl_->mb(impl_->bodies.rear_body).getBodyOriginLocation(s);
  Z[ifull::x] = O[0];
  Z[ifull::y] = O[1];
  return Z;
}

RealisticPose RealisticPlant::get_pose(const SimTK::State& s) const {
  const Impl& m = *impl_;
  m.system.realize(s, SimTK::Stage::Velocity);
  const MobilizedBody& rear = m.mb(m.bodies.rear_body);
  const Vec3 att = attitude(rear.getBodyRotation(s));
  const Vec3& O = rear.getBodyOriginLocation(s);
  const Vec3& w = rear.getBodyAngularVelocity(s);
  const Vec3 y_h(-std::sin(att[0]), std::cos(att[0]), 0);
  RealisticPose pose;
  pose.x = O[0];
  pose.y = O[1];
  pose.heave = O[2];
  pose.pitch = att[2];
  pose.heave_rate = rear.getBodyOriginVelocity(s)[2];
  pose.pitch_rate = SimTK::dot(w, y_h) / std::cos(att[1]);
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
  e.heave = m.mb(m.bodies.rear_body).findStationLocationInGround(s, Vec3(0, 0, m.p.vehicle.h))[2];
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
  impl_->act->setInputs(s, SimTK::Vec4(u[iu::tau], u[iu::tau_D], u[iu::tau_Bf], u[iu::tau_Br]));
}

Input RealisticPlant::get_inputs(const SimTK::State& s) const {
  const SimTK::Vec4& u = impl_->act->getInputs(s);
  return Input(u[0], u[1], u[2], u[3]);
}

std::array<RealisticContact, 2> RealisticPlant::contacts(const SimTK::State& s) const {
  impl_->system.realize(s, SimTK::Stage::Velocity);
  return impl_->tyre->evaluate(s);
}

SuspensionSample RealisticPlant::suspension(const SimTK::State& s) const {
  impl_->system.realize(s, SimTK::Stage::Velocity);
  return impl_->susp->evaluate(s);
}

RealisticActuatorSample RealisticPlant::actuators(const SimTK::State& s) const {
  impl_->system.realize(s, SimTK::Stage::Velocity);
  return impl_->act->evaluate(s);
}

double RealisticPlant::kinetic_energy(const SimTK::State& s) const {
  impl_->system.realize(s, SimTK::Stage::Velocity);
  return impl_->matter.calcKineticEnergy(s);
}

double RealisticPlant::potential_energy(const SimTK::State& s) const {
  impl_->system.realize(s, SimTK::Stage::Dynamics);
  return impl_->system.calcPotentialEnergy(s);
}

SimTK::Vec3 RealisticPlant::mass_centre(const SimTK::State& s) const {
  impl_->system.realize(s, SimTK::Stage::Position);
  return impl_->matter.calcSystemMassCenterLocationInGround(s);
}

SimTK::Vec3 RealisticPlant::mass_centre_acceleration(const SimTK::State& s) const {
  impl_->system.realize(s, SimTK::Stage::Acceleration);
  return impl_->matter.calcSystemMassCenterAccelerationInGround(s);
}

std::pair<double, int> RealisticPlant::lowest_touch_point(const SimTK::State& s) const {
  const Impl& m = *impl_;
  m.system.realize(s, SimTK::Stage::Position);
  const MobilizedBody& rear = m.mb(m.bodies.rear_body);
  std::pair<double, int> best{std::numeric_limits<double>::infinity(), -1};
  for (std::size_t i = 0; i < m.p.touch_points.size(); ++i) {
    const double z = rear.findStationLocationInGround(s, simtk(m.p.touch_points[i].p_OrP_Gr))[2];
    if (z < best.first) best = {z, static_cast<int>(i)};
  }
  return best;
}

}  // namespace moto::sim
