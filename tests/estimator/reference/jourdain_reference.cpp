// Test-only reference: the evaluation of eq. (5) as it stood before the Model/Data split
// (nested forward-mode AD through the Table 0 poses for partial velocities, a second-order jet for
// residual accelerations), kept unchanged so that the split pipeline and its fast Jacobian are
// checked against it (model_data_test.cpp, jacobian_test.cpp).
// Partial velocities d v_Oi / d v and d w_Oi / d v come from one forward-mode AD pass of the
// Table 0 kinematics along the 7 columns of dq/dv; velocities and residual accelerations
// (a_R = d^2 r / dt^2 at v_dot = 0, docs/model.md sec. 5 sign) from one second-order Taylor pass along the motion.
#include "jourdain_reference.hpp"

#include <cmath>
#include <Eigen/Geometry>

#include "moto/estimator/dual.hpp"
#include "moto/estimator/kinematics.hpp"
#include "moto/estimator/tyre.hpp"

namespace moto::reference {

namespace {

template <class T> using Mat37 = Eigen::Matrix<T, 3, 7>;

/// Axial vector of the skew-symmetric part of W (W = [w]x + symmetric).
template <class T> Vec3<T> vee(const Mat3<T>& W) {
  return Vec3<T>(T(0.5) * (W(2, 1) - W(1, 2)), T(0.5) * (W(0, 2) - W(2, 0)), T(0.5) * (W(1, 0) - W(0, 1)));
}
template <class T> Mat3<T> skew(const Vec3<T>& w) {
  Mat3<T> S;
  S << T(0.0), -w(2), w(1), w(2), T(0.0), -w(0), -w(1), w(0), T(0.0);
  return S;
}

/// Motion of one body at (q, v): everything eq. (5a)-(5c) needs.
template <class T> struct BodyMotion {
  Vec3<T> p_OBcm_O;   ///< [m] CoM position
  Mat3<T> R_OB;       ///< body to O
  Mat37<T> P_v;       ///< [-] partial velocities d v_OBcm_O / d v (3x7)
  Mat37<T> P_w;       ///< [-] partial angular velocities d w_OB_O / d v (3x7)
  Vec3<T> v_OBcm_O;   ///< [m/s] CoM velocity
  Vec3<T> a_R_O;      ///< [m/s^2] residual acceleration (v_dot = 0)
  Vec3<T> w_OB_O;     ///< [rad/s] angular velocity
  Vec3<T> g_R_O;      ///< [rad/s^2] residual angular acceleration (v_dot = 0)
};

/// dq/dt = Tq(psi) v; Tq is identity except the (x, y) block in the `body` formulation (docs/model.md sec. 2).
template <class T> Mat7<T> dq_dv(Formulation f, const T& psi) {
  using std::cos; using std::sin;
  Mat7<T> Tq = Mat7<T>::Identity();
  if (f == Formulation::body) {
    const T c = cos(psi), s = sin(psi);
    Tq(iq::x, 0) = c; Tq(iq::x, 1) = -s;
    Tq(iq::y, 0) = s; Tq(iq::y, 1) = c;
  }
  return Tq;
}

template <class T>
std::array<BodyMotion<T>, kNumBodies> body_motions(const VehicleParams& p, Formulation f, const Vec7<T>& q,
                                                   const Vec7<T>& v, const Mat7<T>& Tq) {
  using std::cos; using std::sin;
  std::array<BodyMotion<T>, kNumBodies> bm;

  // Pass 1: partial velocities. Table 0 makes two dependencies trivially exact: positions are
  // (x, y, 0) + f(psi, phi, delta), and each wheel's spin enters only as the last factor Ry(theta),
  // so d/dtheta moves no centre of mass and turns the wheel about its own axle. AD is therefore
  // seeded only along (psi, phi, delta); the x, y and spin columns are assembled from those facts.
  using D = Dual<T, 3>;
  Vec7<D> qd;
  for (int j = 0; j < 7; ++j) qd(j) = D(q(j));
  qd(iq::psi) = D::variable(q(iq::psi), 0);
  qd(iq::phi) = D::variable(q(iq::phi), 1);
  qd(iq::delta) = D::variable(q(iq::delta), 2);
  const BodyPoses<D> pd = body_poses(p, qd);
  for (int b = 0; b < kNumBodies; ++b) {
    Mat3<T> R;
    Eigen::Matrix<T, 3, 3> dp;  // columns d p / d(psi, phi, delta)
    for (int r = 0; r < 3; ++r) {
      bm[b].p_OBcm_O(r) = pd.p_OBcm_O[b](r).v;
      for (int k = 0; k < 3; ++k) dp(r, k) = pd.p_OBcm_O[b](r).d[k];
      for (int c = 0; c < 3; ++c) R(r, c) = pd.R_OB[b](r, c).v;
    }
    bm[b].R_OB = R;
    bm[b].P_v.setZero();
    bm[b].P_w.setZero();
    for (int k = 0; k < 7; ++k) {  // d p / d v_k = e_x Tq(x, k) + e_y Tq(y, k) + dp Tq(psi..delta, k)
      bm[b].P_v(0, k) += Tq(iq::x, k);
      bm[b].P_v(1, k) += Tq(iq::y, k);
    }
    for (int k = 0; k < 3; ++k) {
      Mat3<T> dR;
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) dR(r, c) = pd.R_OB[b](r, c).d[k];
      bm[b].P_v.col(iq::psi + k) += dp.col(k);
      bm[b].P_w.col(iq::psi + k) = vee<T>(dR * R.transpose());  // eq. (01): dR/dt R^T = [w]x
    }
  }
  bm[kFrontWheel].P_w.col(iq::thf) = bm[kFrontWheel].R_OB.col(1);  // spin about the own axle
  bm[kRearWheel].P_w.col(iq::thr) = bm[kRearWheel].R_OB.col(1);

  // Pass 2: second-order Taylor jet along the motion with v held constant.
  const Vec7<T> qdot = Tq * v;
  Vec7<T> qddot = Vec7<T>::Zero();
  if (f == Formulation::body) {  // d/dt(Tq) v, only the (x, y) block depends on psi
    const T c = cos(q(iq::psi)), s = sin(q(iq::psi)), r = v(iq::psi);
    qddot(iq::x) = -s * r * v(0) - c * r * v(1);
    qddot(iq::y) = c * r * v(0) - s * r * v(1);
  }
  using J = Jet<T>;
  Vec7<J> qj;
  for (int j = 0; j < 7; ++j) qj(j) = J(q(j), qdot(j), qddot(j));
  const BodyPoses<J> pj = body_poses(p, qj);
  for (int b = 0; b < kNumBodies; ++b) {
    Mat3<T> R1d, R2d;
    for (int r = 0; r < 3; ++r) {
      bm[b].v_OBcm_O(r) = pj.p_OBcm_O[b](r).f1;
      bm[b].a_R_O(r) = pj.p_OBcm_O[b](r).f2;
      for (int c = 0; c < 3; ++c) {
        R1d(r, c) = pj.R_OB[b](r, c).f1;
        R2d(r, c) = pj.R_OB[b](r, c).f2;
      }
    }
    const Mat3<T> Rt = bm[b].R_OB.transpose();
    bm[b].w_OB_O = vee<T>(R1d * Rt);
    // d/dt([w]x) = R'' R^T + R' R'^T; the second term is symmetric, so the skew part of R'' R^T is [gamma_R]x.
    bm[b].g_R_O = vee<T>(R2d * Rt);
  }
  return bm;
}

const RigidBodyParams& body_params(const VehicleParams& p, int b) {
  switch (b) {
    case kRearBody: return p.rear_body;
    case kRearWheel: return p.rear_wheel.body;
    case kFrontAssembly: return p.front_assembly;
    default: return p.front_wheel.body;
  }
}

/// Cholesky solve of the 7x7 SPD system M x = b (templated so AD passes through).
template <class T> Vec7<T> solve_spd(const Mat7<T>& M, const Vec7<T>& b) {
  using std::sqrt;
  Mat7<T> L = Mat7<T>::Zero();
  for (int j = 0; j < 7; ++j) {
    T d = M(j, j);
    for (int k = 0; k < j; ++k) d -= L(j, k) * L(j, k);
    L(j, j) = sqrt(d);
    for (int i = j + 1; i < 7; ++i) {
      T sum = M(i, j);
      for (int k = 0; k < j; ++k) sum -= L(i, k) * L(j, k);
      L(i, j) = sum / L(j, j);
    }
  }
  Vec7<T> y;
  for (int i = 0; i < 7; ++i) {
    T sum = b(i);
    for (int k = 0; k < i; ++k) sum -= L(i, k) * y(k);
    y(i) = sum / L(i, i);
  }
  Vec7<T> x;
  for (int i = 6; i >= 0; --i) {
    T sum = y(i);
    for (int k = i + 1; k < 7; ++k) sum -= L(k, i) * x(k);
    x(i) = sum / L(i, i);
  }
  return x;
}

}  // namespace

template <class T>
ModelEval<T> evaluate_model(const VehicleParams& p, const ModelConfig& cfg, const Vec7<T>& q, const Vec7<T>& v,
                            const TyreForces4<T>& F, const InputT<T>& u) {
  using std::abs; using std::asin; using std::cos; using std::sin; using std::sqrt; using std::tanh;
  const Mat7<T> Tq = dq_dv<T>(cfg.formulation, q(iq::psi));
  const auto bm = body_motions<T>(p, cfg.formulation, q, v, Tq);

  ModelEval<T> out;
  out.q_dot = Tq * v;
  out.M.setZero();
  out.Q_a.setZero();
  out.Q_r.setZero();
  const Vec3<T> z_O(T(0.0), T(0.0), T(1.0));
  for (int b = 0; b < kNumBodies; ++b) {
    const RigidBodyParams& rb = body_params(p, b);
    const BodyMotion<T>& m = bm[b];
    const Mat3<T> J_O = m.R_OB * rb.I_Bcm_B.template cast<T>() * m.R_OB.transpose();  // J~_i, eq. (5)
    out.M += rb.mass * (m.P_v.transpose() * m.P_v) + m.P_w.transpose() * J_O * m.P_w;  // (5a)
    const Vec3<T> Jw = J_O * m.w_OB_O;
    out.Q_r += rb.mass * (m.P_v.transpose() * m.a_R_O) + m.P_w.transpose() * (J_O * m.g_R_O + m.w_OB_O.cross(Jw));  // (5c)
    out.Q_a += m.P_v.transpose() * (z_O * T(-rb.mass * p.g));  // gravity, (5b)
  }

  // Aerodynamic drag at G_r along x_V (docs/model.md sec. 6), v_x = forward speed of V.
  const T cpsi = cos(q(iq::psi)), spsi = sin(q(iq::psi));
  const Vec3<T> x_V(cpsi, spsi, T(0.0));
  const Vec3<T> y_V(-spsi, cpsi, T(0.0));
  const T v_fwd = cfg.formulation == Formulation::body ? v(0) : T(cpsi * v(0) + spsi * v(1));
  const T drag = -0.5 * p.rho_air * p.C_d * p.A_v * v_fwd * abs(v_fwd);
  out.Q_a += bm[kRearBody].P_v.transpose() * (x_V * drag);

  // Torques (docs/model.md sec. 6).
  const T tau_steer = u(iu::tau) - p.K_delta * v(iq::delta);
  if (cfg.profile == ForceProfile::corrected) {
    const Vec3<T> k_s = bm[kFrontAssembly].R_OB.col(2);  // steering axis
    const Vec3<T> k_f = bm[kFrontWheel].R_OB.col(1);     // front axle (spin leaves y fixed)
    const Vec3<T> k_r = bm[kRearWheel].R_OB.col(1);      // rear axle
    // Equal and opposite pairs: generalized force (P_w,B - P_w,A)^T axis torque.
    out.Q_a += (bm[kFrontAssembly].P_w - bm[kRearBody].P_w).transpose() * (k_s * tau_steer);
    out.Q_a += (bm[kRearWheel].P_w - bm[kRearBody].P_w).transpose() * (k_r * u(iu::tau_D));
    const T sf = tanh(v(iq::thf) / cfg.brake_sign_speed), sr = tanh(v(iq::thr) / cfg.brake_sign_speed);
    out.Q_a += (bm[kFrontWheel].P_w - bm[kFrontAssembly].P_w).transpose() * (k_f * T(-u(iu::tau_Bf) * sf));
    out.Q_a += (bm[kRearWheel].P_w - bm[kRearBody].P_w).transpose() * (k_r * T(-u(iu::tau_Br) * sr));
  } else {  // Table 01 literally
    out.Q_a += bm[kFrontAssembly].P_w.transpose() * (z_O * tau_steer);
    out.Q_a += bm[kRearWheel].P_w.transpose() * (y_V * T(u(iu::tau_D) + u(iu::tau_Br)));
    out.Q_a += bm[kFrontWheel].P_w.transpose() * (y_V * u(iu::tau_Bf));
  }

  // Tyres (docs/model.md sec. 8): contact point, frame, slips, steady state, relaxation, applied force.
  const StaticLoads loads = static_loads(p);
  const Mat3<T> R_OV = Rz(q(iq::psi));
  for (int w = 0; w < 2; ++w) {
    const bool front = (w == kFront);
    const int wb = front ? kFrontWheel : kRearWheel;
    const int cb = front ? kFrontAssembly : kRearBody;
    const WheelParams& wp = front ? p.front_wheel : p.rear_wheel;
    const T Fx = F(front ? 0 : 1), Fy = F(front ? 2 : 3);
    TyreState<T>& ts = out.tyre[w];

    const Vec3<T>& C = bm[wb].p_OBcm_O;
    const Vec3<T> k_w = bm[wb].R_OB.col(1);
    // Toroidal tyre (docs/model.md sec. 8.1): the crown-centre circle of radius R - r_c, then r_c
    // straight down; r_c = 0 is the thin disc.
    const double r_c = wp.crown_radius;
    if (cfg.contact == ContactGeometry::exact) {  // lowest point of the disc
      const Vec3<T> d_raw = z_O - k_w * k_w.dot(z_O);
      ts.p_OP_O = C - d_raw * T((wp.radius - r_c) / sqrt(d_raw.squaredNorm()));
    } else {  // `paper` contact
      Mat3<T> R_down = R1(q(iq::phi));
      if (front) R_down = R_down * R3(q(iq::delta));
      ts.p_OP_O = C + R_OV * R_down * Vec3<T>(T(0.0), T(0.0), T(-(wp.radius - r_c)));
    }
    if (r_c != 0.0) ts.p_OP_O -= z_O * r_c;
    const Vec3<T> t_raw = k_w.cross(z_O);
    ts.t_O = t_raw / sqrt(t_raw.squaredNorm());
    ts.n_O = z_O.cross(ts.t_O);
    const Vec3<T> r_CP = ts.p_OP_O - C;
    ts.V_c_O = bm[wb].v_OBcm_O + bm[cb].w_OB_O.cross(r_CP);  // P fixed in the carrier, docs/model.md sec. 8
    ts.Omega = v(front ? iq::thf : iq::thr);
    const T V_cx = ts.V_c_O.dot(ts.t_O), V_cy = ts.V_c_O.dot(ts.n_O);
    ts.V_ref = max_of(T(abs(V_cx)), T(cfg.v_min));
    // Slip lever: the part of r_CP normal to the axle (R for the thin disc).
    const T R_P = r_c == 0.0 ? T(wp.radius) : T(sqrt(T(r_CP.squaredNorm() - r_CP.dot(k_w) * r_CP.dot(k_w))));
    ts.kappa = (ts.Omega * R_P - V_cx) / ts.V_ref;
    ts.beta = -V_cy / ts.V_ref;
    ts.gamma = -asin(k_w.dot(z_O));
    ts.Fz = T(front ? loads.F_fz : loads.F_rz);
    const TyreForce<T> ss = steady_state_force<T>(wp, cfg.tyre_law, cfg.combined_slip, ts.Fz, ts.kappa, ts.beta, ts.gamma);
    ts.Fx_ss = ss.Fx;
    ts.Fy_ss = ss.Fy;
    out.F_dot(front ? 0 : 1) = ts.V_ref / wp.sigma_x * (ss.Fx - Fx);  // eq. (9) as corrected
    out.F_dot(front ? 2 : 3) = ts.V_ref / wp.sigma_y * (ss.Fy - Fy);

    const Vec3<T> F_O = cfg.profile == ForceProfile::corrected
                            ? Vec3<T>(ts.t_O * Fx + ts.n_O * Fy + z_O * ts.Fz)
                            : Vec3<T>(x_V * Fx + y_V * Fy + z_O * ts.Fz);  // Table 01: V axes
    // Force at the wheel's material point P: v_P = v_C + w x r_CP = v_C - [r_CP]x w.
    const Mat37<T> P_vP = bm[wb].P_v - skew<T>(r_CP) * bm[wb].P_w;
    out.Q_a += P_vP.transpose() * F_O;
  }

  out.v_dot = solve_spd<T>(out.M, Vec7<T>(out.Q_a - out.Q_r));  // eq. (5)
  out.kinetic_energy = T(0.5) * v.dot(out.M * v);
  return out;
}

template <class T> StateT<T> h(const VehicleParams& p, const ModelConfig& cfg, const StateT<T>& X, const InputT<T>& u) {
  const Vec7<T> q = moto::coordinates_of<T>(X, T(0.0), T(0.0));
  const Vec7<T> v = X.template segment<7>(ix::v0);
  const TyreForces4<T> F = X.template segment<4>(ix::F_fx);
  const ModelEval<T> e = reference::evaluate_model<T>(p, cfg, q, v, F, u);
  StateT<T> Xdot;
  Xdot(ix::psi) = e.q_dot(iq::psi);
  Xdot(ix::phi) = e.q_dot(iq::phi);
  Xdot(ix::delta) = e.q_dot(iq::delta);
  Xdot.template segment<7>(ix::v0) = e.v_dot;
  Xdot.template segment<4>(ix::F_fx) = e.F_dot;
  return Xdot;
}

// Explicit instantiations: plain evaluation and the linearization's AD scalar.
template ModelEval<double> evaluate_model<double>(const VehicleParams&, const ModelConfig&, const Vec7<double>&,
                                                  const Vec7<double>&, const TyreForces4<double>&, const InputT<double>&);
template ModelEval<LinScalar> evaluate_model<LinScalar>(const VehicleParams&, const ModelConfig&, const Vec7<LinScalar>&,
                                                        const Vec7<LinScalar>&, const TyreForces4<LinScalar>&,
                                                        const InputT<LinScalar>&);
template StateT<double> h<double>(const VehicleParams&, const ModelConfig&, const StateT<double>&, const InputT<double>&);
template StateT<LinScalar> h<LinScalar>(const VehicleParams&, const ModelConfig&, const StateT<LinScalar>&,
                                        const InputT<LinScalar>&);

Linearization linearize(const VehicleParams& p, const ModelConfig& cfg, const State& X, const Input& u) {
  StateT<LinScalar> Xd;
  InputT<LinScalar> ud;
  for (int i = 0; i < ix::n; ++i) Xd(i) = LinScalar::variable(X(i), i);
  for (int i = 0; i < iu::n; ++i) ud(i) = LinScalar::variable(u(i), ix::n + i);
  const StateT<LinScalar> hd = reference::h<LinScalar>(p, cfg, Xd, ud);
  Linearization L;
  for (int r = 0; r < ix::n; ++r) {
    L.h0(r) = hd(r).v;
    for (int c = 0; c < ix::n; ++c) L.A(r, c) = hd(r).d[c];
    for (int c = 0; c < iu::n; ++c) L.B(r, c) = hd(r).d[ix::n + c];
  }
  return L;
}

}  // namespace moto::reference
