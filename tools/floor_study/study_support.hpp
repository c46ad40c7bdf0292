// Helpers of the floor study (floor_study.cpp): the scenario and plant configurations of the
// convergence test, the matched and realistic runs, trajectory distances and load diagnostics.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "moto/io/realistic_params_loader.hpp"
#include "moto/simbody/realistic_start.hpp"
#include "moto/runs/realistic_plant.hpp"
#include "moto/reference_sim/initial_state.hpp"
#include "moto/simbody/plant.hpp"
#include "moto/simbody/realistic_plant.hpp"
#include "moto/simbody/realistic_simulator.hpp"
#include "moto/simbody/simulator.hpp"
#include "moto/rider/replay.hpp"
#include "moto/rider/rider.hpp"
#include "moto/rider/scenario.hpp"

#ifndef MOTO_SOURCE_DIR
#define MOTO_SOURCE_DIR "."
#endif

using namespace moto;
using V3 = SimTK::Vec3;

namespace floor_study {

inline const std::string kSrc = MOTO_SOURCE_DIR;

struct Traj {
  std::vector<double> t;
  std::vector<FullState> Z;
  std::vector<Input> u;
  std::vector<double> Ffz, Frz, pitch, heave;  // realistic only
  std::vector<double> Qd, Qphi;                 // generalized forces of the load deviation (when computed)
  double F_fz0 = 0, F_rz0 = 0;                  // eq. (10)
};

rider::Scenario base_scenario() { return rider::load_scenario(kSrc + "/scenarios/lane_change_100kph.toml"); }

inline sim::RealisticParams conv_params(const rider::Scenario& sc, double scale) {
  sim::RealisticParams p = sim::load_realistic_params(kSrc + "/data/vehicles/gsxr1000_realistic.toml", sc.vehicle);
  p.front_tyre.crown_radius = p.rear_tyre.crown_radius = 0.0;
  p.C_L = 0.0;
  p.p_GroCp_Gr = Eigen::Vector3d(0, 0, p.vehicle.h);
  p.front_tyre.radial_stiffness *= scale;
  p.rear_tyre.radial_stiffness *= scale;
  p.front_tyre.radial_damping *= std::sqrt(scale);
  p.rear_tyre.radial_damping *= std::sqrt(scale);
  p.fall_roll = sc.fall_roll;
  return p;
}

inline sim::RealisticConfig conv_config() {
  sim::RealisticConfig cfg;
  cfg.suspension = false;
  cfg.rolling_resistance = false;
  cfg.static_law_loads = true;
  return cfg;
}

inline sim::SimulatorOptions sim_options(const rider::Scenario& sc, double accuracy) {
  sim::SimulatorOptions o;
  o.sample_period = 1.0 / sc.sample_rate;
  o.control_period = 1.0 / sc.sample_rate;
  o.accuracy = accuracy;
  return o;
}

inline std::shared_ptr<rider::Rider> make_rider(const rider::Scenario& sc) {
  return std::make_shared<rider::Rider>(sc.vehicle, ModelConfig{}, rider::rider_target(sc), sc.rider);
}

// Generalized force on the steer mobility (and on `roll_body`'s first mobility if valid) of a vertical
// force dF applied to body `wheel` at ground point P. s realized to Position.
inline double gen_force(const SimTK::SimbodyMatterSubsystem& m, const SimTK::State& s, SimTK::MobilizedBodyIndex wheel,
                 const V3& P, double dF, SimTK::MobilizedBodyIndex steer_body, double* q_roll = nullptr,
                 SimTK::MobilizedBodyIndex roll_body = SimTK::MobilizedBodyIndex()) {
  SimTK::Vector_<SimTK::SpatialVec> bf(m.getNumBodies(), SimTK::SpatialVec(V3(0), V3(0)));
  const auto& W = m.getMobilizedBody(wheel);
  W.applyForceToBodyPoint(s, W.findStationAtGroundPoint(s, P), V3(0, 0, dF), bf);
  SimTK::Vector f;
  m.multiplyBySystemJacobianTranspose(s, bf, f);
  if (q_roll && roll_body.isValid()) *q_roll = m.getMobilizedBody(roll_body).getOneFromUPartition(s, 0, f);
  return m.getMobilizedBody(steer_body).getOneFromUPartition(s, 0, f);
}

// Roll moment about the heading x axis through the ground point O of a vertical force dF at P.
inline double roll_moment(const V3& P, const V3& O, double psi, double dF) {
  const V3 xh(std::cos(psi), std::sin(psi), 0);
  return SimTK::dot(SimTK::cross(P - O, V3(0, 0, dF)), xh);
}

inline double interp(const Traj& r, const std::vector<double>& v, double t) {
  if (r.t.empty()) return 0;
  if (t <= r.t.front()) return v.front();
  if (t >= r.t.back()) return v.back();
  const double dt = r.t[1] - r.t[0];
  const std::size_t i = std::min<std::size_t>(static_cast<std::size_t>((t - r.t.front()) / dt), r.t.size() - 2);
  const double a = (t - r.t[i]) / (r.t[i + 1] - r.t[i]);
  return v[i] + a * (v[i + 1] - v[i]);
}

// ---- matched ------------------------------------------------------------------------------------
// extra_tau(t, plant, state realized to Position) added to the rider's tau; replay replaces the rider.
using ExtraTau = std::function<double(double, const sim::Plant&, const SimTK::State&)>;

inline Traj run_matched(const rider::Scenario& sc, double accuracy, const ExtraTau& extra = {},
                 const rider::Replay* replay = nullptr) {
  sim::Plant plant(sc.vehicle);
  sim::Simulator simr(plant, sim_options(sc, accuracy));
  const auto start = sim::straight_running_start(sc.vehicle, ModelConfig{}, sc.speed);
  simr.initialize(start.Z, start.u);
  auto r = make_rider(sc);
  const sim::Rider cb = [&](double t, const FullState& Z, const Input&) {
    Input u = replay ? (*replay)(t, Z) : (*r)(t, Z);
    if (extra) {
      SimTK::State s = simr.state();
      plant.system().realize(s, SimTK::Stage::Position);
      u[iu::tau] += extra(t, plant, s);
    }
    return u;
  };
  const auto samples = simr.run(sc.duration, cb);
  Traj out;
  out.F_fz0 = plant.static_loads().F_fz;
  out.F_rz0 = plant.static_loads().F_rz;
  for (const auto& x : samples) {
    out.t.push_back(x.t);
    out.Z.push_back(x.X);
    out.u.push_back(x.u);
  }
  return out;
}

// ---- realistic ----------------------------------------------------------------------------------
enum class RMode { rider, compensate, replay };

// control_period < the sample period: the rider still recomputes only at its own sample instants
// (rider::Rider holds u between them), the compensation is refreshed every control period.
inline Traj run_real(const rider::Scenario& sc, double scale, double accuracy, RMode mode = RMode::rider,
              const rider::Replay* replay = nullptr, double control_period = 0.0) {
  const sim::RealisticParams p = conv_params(sc, scale);
  const sim::RealisticPlant plant(p, conv_config());
  sim::SimulatorOptions so = sim_options(sc, accuracy);
  if (control_period > 0) so.control_period = control_period;
  sim::RealisticSimulator simr(plant, so);
  const auto st = moto::sim::realistic_straight_start(plant, sc.speed);
  simr.initialize(st.Z, st.u, st.pose);
  auto r = make_rider(sc);
  const double F0[2] = {plant.static_loads().F_fz, plant.static_loads().F_rz};
  const auto& m = plant.matter();
  const auto& b = plant.bodies();
  std::vector<double> qd_log, qphi_log;
  const sim::Rider cb = [&](double t, const FullState& Z, const Input&) {
    Input u = (mode == RMode::replay) ? (*replay)(t, Z) : (*r)(t, Z);
    if (mode == RMode::compensate) {
      SimTK::State s = simr.state();
      plant.system().realize(s, SimTK::Stage::Velocity);
      const auto c = plant.contacts(s);
      const double qd = gen_force(m, s, b.front_wheel, c[0].p_OP_O, c[0].Fz - F0[0], b.front_assembly);
      u[iu::tau] -= qd;
    }
    return u;
  };
  const auto run = simr.run(sc.duration, cb);
  if (run.status != SimStatus::completed) std::printf("  ! realistic run status %d: %s\n", int(run.status), run.message.c_str());
  Traj out;
  out.F_fz0 = F0[0];
  out.F_rz0 = F0[1];
  for (const auto& x : run.samples) {
    out.t.push_back(x.t);
    out.Z.push_back(x.Z);
    out.u.push_back(x.u);
    out.Ffz.push_back(x.extra.F_fz);
    out.Frz.push_back(x.extra.F_rz);
    out.pitch.push_back(x.extra.pitch);
    out.heave.push_back(x.extra.heave_Gr);
    // generalized forces of the load deviation at this sample, realistic geometry
    const double dFf = x.contact[0].Fz - F0[0], dFr = x.contact[1].Fz - F0[1];
    const V3 O(x.Z[ifull::x], x.Z[ifull::y], 0);
    const Eigen::Vector3d& Pf = x.contact[0].p_OP_O;
    const Eigen::Vector3d& Pr = x.contact[1].p_OP_O;
    out.Qphi.push_back(roll_moment(V3(Pf[0], Pf[1], Pf[2]), O, x.Z[ix::psi], dFf) +
                       roll_moment(V3(Pr[0], Pr[1], Pr[2]), O, x.Z[ix::psi], dFr));
  }
  return out;
}

// ---- distance (as the test) ---------------------------------------------------------------------
struct Dist {
  double d = 0, ey = 0, ephi = 0, epsi = 0, t_ey = 0, t_ephi = 0;
};
inline Dist distance(const Traj& a, const Traj& ref, double t_from = -1.0, double t_to = 1e9) {
  Dist r;
  double phimax = 0, psimax = 0;
  for (std::size_t i = 0; i < ref.Z.size(); ++i) {
    phimax = std::max(phimax, std::abs(ref.Z[i][ix::phi]));
    psimax = std::max(psimax, std::abs(ref.Z[i][ix::psi]));
  }
  for (std::size_t i = 0; i < std::min(a.Z.size(), ref.Z.size()); ++i) {
    if (ref.t[i] < t_from - 1e-9 || ref.t[i] > t_to + 1e-9) continue;
    const double ey = std::abs(a.Z[i][ifull::y] - ref.Z[i][ifull::y]);
    const double ephi = std::abs(a.Z[i][ix::phi] - ref.Z[i][ix::phi]);
    if (ey > r.ey) r.ey = ey, r.t_ey = ref.t[i];
    if (ephi > r.ephi) r.ephi = ephi, r.t_ephi = ref.t[i];
    r.epsi = std::max(r.epsi, std::abs(a.Z[i][ix::psi] - ref.Z[i][ix::psi]));
  }
  r.d = r.ey / 3.5 + r.ephi / phimax + r.epsi / psimax;
  return r;
}
inline void print_dist(const char* label, const Dist& d) {
  std::printf("  %-44s distance %.4f  max|dy| %6.2f mm (t %.2f)  max|dphi| %6.3f mrad (t %.2f)  max|dpsi| %6.3f mrad\n",
              label, d.d, d.ey * 1e3, d.t_ey, d.ephi * 1e3, d.t_ephi, d.epsi * 1e3);
}

// Steering torque the matched plant would see if its front normal force were the realistic run's
// (dynamic - static) at time t, at matched's own geometry.
// part: 0 = all of dF, 1 = only its straight-running mean (t in [0.5, 1]), 2 = only dF - that mean.
inline double straight_mean(const Traj& r) {
  double m = 0;
  int n = 0;
  for (std::size_t i = 0; i < r.t.size(); ++i)
    if (r.t[i] >= 0.5 && r.t[i] <= 1.0) m += r.Ffz[i] - r.F_fz0, ++n;
  return m / n;
}
inline ExtraTau inject_from(const Traj& real, int part = 0) {
  const double m = straight_mean(real);
  return [&real, part, m](double t, const sim::Plant& plant, const SimTK::State& s) {
    const double dall = interp(real, real.Ffz, t) - real.F_fz0;
    const double dF = part == 0 ? dall : part == 1 ? m : dall - m;
    const auto c = plant.contacts(s);
    return gen_force(plant.matter(), s, plant.bodies().front_wheel, c[0].p_OP_O, dF, plant.bodies().front_assembly);
  };
}

inline void print_loads(const char* label, const Traj& r, const sim::Plant& mplant, const Traj& mref) {
  double dfmax = 0, drmax = 0, dfpre = 0, qdmax = 0, qphimax = 0, qphim = 0, tdf = 0;
  for (std::size_t i = 0; i < r.t.size(); ++i) {
    const double df = r.Ffz[i] - r.F_fz0, dr = r.Frz[i] - r.F_rz0;
    if (std::abs(df) > dfmax) dfmax = std::abs(df), tdf = r.t[i];
    drmax = std::max(drmax, std::abs(dr));
    if (r.t[i] < 1.0) dfpre = std::max(dfpre, std::abs(df));
    qphimax = std::max(qphimax, std::abs(r.Qphi[i]));
    if (i < mref.Z.size()) {
      // same load deviation applied at matched's geometry
      SimTK::State s = mplant.make_state(mref.Z[i].head<ix::n>(), mref.u[i], sim::PlantPose{mref.Z[i][ifull::x], mref.Z[i][ifull::y]});
      mplant.system().realize(s, SimTK::Stage::Velocity);
      const auto c = mplant.contacts(s);
      double qphi = 0;
      const double qd = gen_force(mplant.matter(), s, mplant.bodies().front_wheel, c[0].p_OP_O, df,
                                  mplant.bodies().front_assembly, &qphi, mplant.bodies().rear_body);
      qdmax = std::max(qdmax, std::abs(qd));
      qphim = std::max(qphim, std::abs(qphi));
    }
  }
  double taumax = 0;
  for (const auto& u : mref.u) taumax = std::max(taumax, std::abs(u[iu::tau]));
  double mf = 0, mr = 0, dfman = 0, dfman_dev = 0;
  int n = 0;
  for (std::size_t i = 0; i < r.t.size(); ++i)
    if (r.t[i] >= 0.5 && r.t[i] <= 1.0) mf += r.Ffz[i] - r.F_fz0, mr += r.Frz[i] - r.F_rz0, ++n;
  mf /= n, mr /= n;
  for (std::size_t i = 0; i < r.t.size(); ++i)
    if (r.t[i] >= 1.0) {
      dfman = std::max(dfman, std::abs(r.Ffz[i] - r.F_fz0));
      dfman_dev = std::max(dfman_dev, std::abs(r.Ffz[i] - r.F_fz0 - mf));
    }
  std::printf("  %s: straight running (mean t in [0.5, 1]) dF_fz %+.2f N, dF_rz %+.2f N; during the manoeuvre (t >= 1) "
              "max|dF_fz| %.2f N, max|dF_fz - straight| %.2f N\n", label, mf, mr, dfman, dfman_dev);
  std::printf("  %s: F_fz0 %.1f N, F_rz0 %.1f N; max|dF_fz| %.2f N (t %.2f; %.2f N before t = 1 s), max|dF_rz| %.2f N\n"
              "     steer torque of dF_fz at matched geometry max %.4f N m (rider max|tau| %.2f N m); roll moment: "
              "matched-geometry %.4f N m, realistic about heading axis through O %.4f N m\n",
              label, r.F_fz0, r.F_rz0, dfmax, tdf, dfpre, drmax, qdmax, taumax, qphim, qphimax);
}

}  // namespace floor_study
