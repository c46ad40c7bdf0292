// Stage 6 of docs/model.md sec. 15 (the solve of eq. (5)), the whole pipeline, and h of eq. (40c).
#include "moto/estimator/dynamics/algorithms.hpp"

#include <cstring>

#include "moto/estimator/dynamics/h_workspace.hpp"
#include "moto/estimator/dynamics/spd_solve.hpp"

namespace moto {

namespace {
/// The solve of solve_accelerations with the factor d.L of d.M already in place.
template <class T> void solve_with_factor(Data<T>& d) {
  d.v_dot = cholesky_solve(d.L, Vec7<T>(d.Q_a - d.Q_r));  // eq. (5)
  d.kinetic_energy = T(0.5) * d.v.dot(d.M * d.v);
}

/// X_dot of eq. (40c) from the stages' results (the tail of h).
template <class T> const StateT<T>& write_state_derivative(Data<T>& d) {
  d.X_dot(ix::psi) = d.q_dot(iq::psi);
  d.X_dot(ix::phi) = d.q_dot(iq::phi);
  d.X_dot(ix::delta) = d.q_dot(iq::delta);
  d.X_dot.template segment<7>(ix::v0) = d.v_dot;
  d.X_dot.template segment<4>(ix::F_fx) = d.F_dot;
  return d.X_dot;
}
}  // namespace

template <class T> void solve_accelerations(const Model&, Data<T>& d) {
  d.L = cholesky_factor(d.M);
  solve_with_factor(d);
}

template <class T>
void forward_dynamics(const Model& m, Data<T>& d, const Vec7<T>& q, const Vec7<T>& v, const TyreForces4<T>& F,
                      const InputT<T>& u) {
  compute_kinematics(m, d, q, v);
  compute_mass_matrix(m, d);
  compute_velocity_terms(m, d);
  compute_applied_forces(m, d, u);
  compute_tyre_forces(m, d, F);
  solve_accelerations(m, d);
}

template <class T> Vec7<T> coordinates_of(const StateT<T>& X, const T& x, const T& y) {
  Vec7<T> q;
  q << x, y, X(ix::psi), X(ix::phi), X(ix::delta), T(0.0), T(0.0);
  return q;
}

template <class T> const StateT<T>& h(const Model& m, Data<T>& d, const StateT<T>& X, const InputT<T>& u) {
  forward_dynamics<T>(m, d, coordinates_of<T>(X, T(0.0), T(0.0)), X.template segment<7>(ix::v0),
                      X.template segment<4>(ix::F_fx), u);
  return write_state_derivative(d);
}

// h_workspace.hpp: forward_dynamics' stages in its order, the configuration ones only on a new q,
// the speeds ones (rates, Q_r, applied forces, contacts) only on a new q, v or u.
const State& h(const Model& m, HWorkspace& w, const State& X, const Input& u) {
  Data<double>& d = w.d;
  const Vec7<double> q = coordinates_of<double>(X, 0.0, 0.0);
  const Vec7<double> v = X.segment<7>(ix::v0);
  const bool keep =
      w.configured && w.model == &m && std::memcmp(q.data(), d.q.data(), sizeof(double) * iq::n) == 0;
  const bool keep_rates = keep && w.rates_valid && std::memcmp(v.data(), d.v.data(), sizeof(double) * iq::n) == 0 &&
                          std::memcmp(u.data(), w.u.data(), sizeof(double) * iu::n) == 0;
  if (keep) {
    ++w.kept;
  } else {
    w.configured = false;  // until L is in place (a throw below leaves it false)
    compute_configuration(m, d, q);
  }
  if (keep_rates) {
    ++w.kept_rates;
  } else {
    w.rates_valid = false;  // until the stages below are saved
    compute_rates(m, d, v);
  }
  if (!keep) compute_mass_matrix(m, d);
  if (keep_rates) {  // d holds the rates and Q_r of (q, v); Q_a and the tyres as the stages left them
    d.Q_a = w.Q_a_applied;
    d.tyre = w.contacts;
  } else {
    compute_velocity_terms(m, d);
    compute_applied_forces(m, d, u);
    compute_contacts(m, d);
    w.Q_a_applied = d.Q_a;
    w.contacts = d.tyre;
    w.u = u;
    w.law.valid[0] = w.law.valid[1] = false;  // new contacts: no law result applies
    w.rates_valid = true;
  }
  compute_tyre_forces_at_contacts(m, d, TyreForces4<double>(X.segment<4>(ix::F_fx)), &w.law);
  if (!keep) d.L = cholesky_factor(d.M);
  solve_with_factor(d);
  w.model = &m;
  w.configured = true;
  return write_state_derivative(d);
}

#define MOTO_INSTANTIATE_FORWARD_DYNAMICS(T)                                                                   \
  template void solve_accelerations<T>(const Model&, Data<T>&);                                                \
  template void forward_dynamics<T>(const Model&, Data<T>&, const Vec7<T>&, const Vec7<T>&, const TyreForces4<T>&, \
                                    const InputT<T>&);                                                         \
  template Vec7<T> coordinates_of<T>(const StateT<T>&, const T&, const T&);                                    \
  template const StateT<T>& h<T>(const Model&, Data<T>&, const StateT<T>&, const InputT<T>&);
MOTO_INSTANTIATE_FORWARD_DYNAMICS(double)
MOTO_INSTANTIATE_FORWARD_DYNAMICS(LinScalar)
MOTO_INSTANTIATE_FORWARD_DYNAMICS(JacScalar)
#undef MOTO_INSTANTIATE_FORWARD_DYNAMICS

}  // namespace moto
