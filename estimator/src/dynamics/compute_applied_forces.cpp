// Stage 4 of docs/model.md sec. 15: the non-tyre part of eq. (5b) (docs/model.md sec. 6):
// gravity, aerodynamic drag, steering damper and the four input torques, with d Q_a / d u.
#include "moto/estimator/dynamics/algorithms.hpp"

#include <cmath>

#include "moto/estimator/dynamics/cross.hpp"

namespace moto {

namespace {

/// d Q_a / d u (7x4). `corrected`: each torque is an equal and opposite pair about a joint axis k
/// between bodies A and B, generalized force (P_w,B - P_w,A)^T k; B's partial angular velocities
/// differ from A's only in that joint's column, which is k, so the force is (k.k) e_joint.
/// `paper` (Table 01): torques on one body each, about z_O or y_V.
template <class T> void input_directions(const Model& m, Data<T>& d) {
  using std::tanh;
  d.G_u.setZero();
  const auto& b = d.body;
  if (m.cfg.profile == ForceProfile::corrected) {
    const Vec3<T> k_f = b[kFrontAssembly].R_OB.col(1), k_r = b[kRearBody].R_OB.col(1);  // axles
    const T sf = tanh(d.v(iq::thf) / m.cfg.brake_sign_speed), sr = tanh(d.v(iq::thr) / m.cfg.brake_sign_speed);
    d.G_u(iq::delta, iu::tau) = d.k_s_O.dot(d.k_s_O);   // steering torque, rear body -> front assembly
    d.G_u(iq::thr, iu::tau_D) = k_r.dot(k_r);           // drive, rear body -> rear wheel
    d.G_u(iq::thf, iu::tau_Bf) = -sf * k_f.dot(k_f);    // brakes oppose the spin (smooth sign)
    d.G_u(iq::thr, iu::tau_Br) = -sr * k_r.dot(k_r);
  } else {
    const Vec3<T> z_O(T(0.0), T(0.0), T(1.0));
    d.G_u.col(iu::tau) = b[kFrontAssembly].P_w.transpose() * z_O;
    d.G_u.col(iu::tau_D) = b[kRearWheel].P_w.transpose() * d.y_V_O;
    d.G_u.col(iu::tau_Bf) = b[kFrontWheel].P_w.transpose() * d.y_V_O;
    d.G_u.col(iu::tau_Br) = d.G_u.col(iu::tau_D);
  }
}

}  // namespace

template <class T> void compute_applied_forces(const Model& m, Data<T>& d, const InputT<T>& u) {
  using std::abs;
  d.Q_a.setZero();
  for (int i = 0; i < kNumBodies; ++i)  // gravity along -z_O: P_v^T (0, 0, -m g)
    for (int k = 0; k < kPvCols; ++k) d.Q_a(k) -= d.body[i].P_v(2, k) * (m.mass[i] * m.g);
  // Drag at G_r along x_V, from the forward speed of V (docs/model.md sec. 6).
  const T v_fwd = m.cfg.formulation == Formulation::body ? d.v(0) : T(d.x_V_O(0) * d.v(0) + d.x_V_O(1) * d.v(1));
  const T drag = -m.drag_coefficient * v_fwd * abs(v_fwd);
  d.F_drag = drag;
  add_transpose_times(d.body[kRearBody].P_v, 0, kPvCols, Vec3<T>(d.x_V_O * drag), d.Q_a);
  input_directions(m, d);
  const T tau_steer = u(iu::tau) - m.K_delta * d.v(iq::delta);  // rider torque and damper
  d.Q_a += d.G_u.col(iu::tau) * tau_steer;
  for (int k = iu::tau_D; k < iu::n; ++k) d.Q_a += d.G_u.col(k) * u(k);
}

template void compute_applied_forces<double>(const Model&, Data<double>&, const InputT<double>&);
template void compute_applied_forces<LinScalar>(const Model&, Data<LinScalar>&, const InputT<LinScalar>&);
template void compute_applied_forces<JacScalar>(const Model&, Data<JacScalar>&, const InputT<JacScalar>&);

}  // namespace moto
