// Shared by the model tests (jourdain_test, model_data_test, jacobian_test, normal_load_transfer_test):
// the scales of the 18 linearization variables and of a Jacobian row, the configurations to sweep,
// random model arguments (q, v, F, u) in physical ranges, and the body table lookup.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "moto/estimator/jourdain.hpp"
#include "random_states.hpp"

namespace moto::test {

/// Typical variation of each of the 18 variables (X then u), in their units.
inline Eigen::Matrix<double, 18, 1> variable_scales() {
  Eigen::Matrix<double, 18, 1> s;
  s << 1, 1, 1, 30, 1, 1, 1, 1, 100, 100, 1000, 1000, 1000, 1000, 30, 300, 300, 300;
  return s;
}

/// Row scale of [A B] in the units of h_i: max_j |J_ij s_j| + |h_i|.
inline double row_scale(const Eigen::Matrix<double, 14, 18>& J, const State& h0, int r) {
  return J.row(r).transpose().cwiseProduct(variable_scales()).cwiseAbs().maxCoeff() + std::abs(h0(r));
}

/// The 8 combinations of formulation x profile x contact; with `both_tyre_laws`, 16 (x MF-MC/linear).
inline std::vector<ModelConfig> all_configs(bool both_tyre_laws = false) {
  std::vector<ModelConfig> out;
  for (auto f : {Formulation::body, Formulation::inertial})
    for (auto pr : {ForceProfile::corrected, ForceProfile::paper})
      for (auto c : {ContactGeometry::exact, ContactGeometry::paper})
        for (auto law : {TyreLaw::mfmc, TyreLaw::linear}) {
          if (law == TyreLaw::linear && !both_tyre_laws) continue;
          ModelConfig cfg;
          cfg.formulation = f;
          cfg.profile = pr;
          cfg.contact = c;
          cfg.tyre_law = law;
          out.push_back(cfg);
        }
  return out;
}
inline std::string name_of(const ModelConfig& c) {
  return std::string(to_string(c.formulation)) + "/" + to_string(c.profile) + "/" + to_string(c.contact) + "/" +
         to_string(c.tyre_law);
}

/// Arguments of evaluate_model: q with x, y in +-50 m and spin angles in +-3 rad, the rest from StateSampler.
struct Sample {
  Vec7<double> q, v;
  TyreForces4<double> F;
  Input u;
};
inline Sample sample(StateSampler& s) {
  const State X = s.state();
  Sample r;
  r.q = coordinates_of<double>(X, s.uniform(-50, 50), s.uniform(-50, 50));
  r.q(iq::thf) = s.uniform(-3, 3);
  r.q(iq::thr) = s.uniform(-3, 3);
  r.v = X.segment<7>(ix::v0);
  r.F = X.segment<4>(ix::F_fx);
  r.u = s.input();
  return r;
}

/// Mass and central inertia of body b (BodyIndex).
inline const RigidBodyParams& body(const VehicleParams& p, int b) {
  switch (b) {
    case kRearBody: return p.rear_body;
    case kRearWheel: return p.rear_wheel.body;
    case kFrontAssembly: return p.front_assembly;
    default: return p.front_wheel.body;
  }
}

}  // namespace moto::test
