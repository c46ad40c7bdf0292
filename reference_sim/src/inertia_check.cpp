// docs/model.md sec. 16, docs/simbody.md: refuse non-rigid-body inertias (the `paper` data set) before Simbody sees them.
#include "moto/reference_sim/inertia_check.hpp"

#include <Eigen/Eigenvalues>
#include <sstream>
#include <stdexcept>

namespace moto::sim {
namespace {

std::string tensor_text(const Eigen::Matrix3d& I) {
  std::ostringstream os;
  os.precision(6);
  os << "[" << I(0, 0) << " " << I(0, 1) << " " << I(0, 2) << "; " << I(1, 0) << " " << I(1, 1) << " "
     << I(1, 2) << "; " << I(2, 0) << " " << I(2, 1) << " " << I(2, 2) << "]";
  return os.str();
}

/// "vehicle 'name' from file" (or "(unnamed)", without the file when it has none), for the messages.
std::string vehicle_label(const VehicleParams& p) {
  return "vehicle '" + (p.name.empty() ? std::string("(unnamed)") : p.name) + "'" +
         (p.source_file.empty() ? std::string() : " from " + p.source_file);
}

}  // namespace

std::string explain_inertia_defect(const Eigen::Matrix3d& I) {
  if (moto::is_rigid_body_inertia(I)) return {};
  std::ostringstream os;
  os.precision(6);
  const double asym = (I - I.transpose()).cwiseAbs().maxCoeff();
  if (asym > 1e-12 * I.cwiseAbs().maxCoeff()) {
    os << "it is not symmetric (largest |I_ij - I_ji| = " << asym << " kg m^2)";
    return os.str();
  }
  // Principal moments, ascending: a rigid body needs I1 >= 0 and I1 + I2 >= I3 (triangle inequality).
  const Eigen::Vector3d m = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I).eigenvalues();
  if (m(0) < 0.0) {
    os << "a principal moment is negative (" << m(0) << " kg m^2)";
  } else {
    os << "its principal moments (" << m(0) << ", " << m(1) << ", " << m(2)
       << ") kg m^2 violate the triangle inequality I1 + I2 >= I3 (" << m(0) + m(1) << " < " << m(2)
       << ")";
  }
  return os.str();
}

void require_simbody_compatible(const VehicleParams& p) {
  struct Named {
    const char* name;
    const char* what;
    const RigidBodyParams* body;
  };
  const Named bodies[] = {{"G_r", "rear body", &p.rear_body},
                          {"R_r", "rear wheel", &p.rear_wheel.body},
                          {"G_f", "front assembly", &p.front_assembly},
                          {"R_f", "front wheel", &p.front_wheel.body}};
  for (const Named& b : bodies) {
    if (!(b.body->mass > 0.0)) {
      std::ostringstream os;
      os << "moto reference plant: " << vehicle_label(p) << ": body " << b.name << " ("
         << b.what << ") has non-positive mass " << b.body->mass << " kg";
      throw std::runtime_error(os.str());
    }
    const std::string why = explain_inertia_defect(b.body->I_Bcm_B);
    if (!why.empty()) {
      std::ostringstream os;
      os << "moto reference plant: " << vehicle_label(p) << ": body " << b.name << " ("
         << b.what << ") has inertia " << tensor_text(b.body->I_Bcm_B)
         << " kg m^2 about its centre of mass, which is not a rigid-body inertia: " << why
         << ". Simbody only accepts physical inertias (docs/model.md sec. 16, docs/simbody.md); Table 1's wheels diag(0, J, 0) are "
            "accepted by the Jourdain model only. Use the default data set with thin-disc wheels "
            "diag(J/2, J, J/2).";
      throw std::runtime_error(os.str());
    }
  }
}

void require_crowns_in_range(const VehicleParams& p) {
  // docs/model.md sec. 8.1: the torus needs 0 <= r_c < R, as the Jourdain model requires (the vehicle
  // loader refuses the same range first; this guards plants built from code).
  const struct {
    const char* key;
    const WheelParams* w;
  } wheels[] = {{"front_wheel.crown_radius", &p.front_wheel}, {"rear_wheel.crown_radius", &p.rear_wheel}};
  for (const auto& k : wheels)
    if (!(k.w->crown_radius >= 0.0 && k.w->crown_radius < k.w->radius)) {
      std::ostringstream os;
      os << "moto reference plant: " << vehicle_label(p) << ": " << k.key << " = " << k.w->crown_radius
         << " m; allowed: [0, radius = " << k.w->radius << " m) (docs/model.md sec. 8.1)";
      throw std::invalid_argument(os.str());
    }
}

void require_no_vehicle_crown(const VehicleParams& p) {
  // The realistic plant builds its toroidal tyres from its own file (front_tyre / rear_tyre.crown_radius,
  // docs/realistic_plant.md), so a crown on its Jourdain vehicle would be silently dropped and the plant
  // would no longer be the vehicle it was given. The matched plant honours the key (docs/reference_sim.md "Round tyres").
  const struct {
    const char* key;
    double r_c;
  } crowns[] = {{"front_wheel.crown_radius", p.front_wheel.crown_radius}, {"rear_wheel.crown_radius", p.rear_wheel.crown_radius}};
  for (const auto& c : crowns) {
    if (c.r_c != 0.0) {
      std::ostringstream os;
      os << "moto realistic plant: " << vehicle_label(p) << ": " << c.key << " = " << c.r_c
         << " m, but the realistic plant takes its toroidal tyres from its own file (front_tyre.crown_radius, "
            "rear_tyre.crown_radius; docs/realistic_plant.md); only the Jourdain model and the matched plant read this key "
            "(docs/model.md sec. 8.1): leave it out (0)";
      throw std::runtime_error(os.str());
    }
  }
}

}  // namespace moto::sim
