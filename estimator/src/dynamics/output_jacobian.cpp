// Output Jacobians from the linearization of h (dynamics/output_jacobian.hpp).
#include "moto/estimator/dynamics/output_jacobian.hpp"

namespace moto {

void seed_state_and_rate(const State& X, const Linearization& lin, bool needs_rates, StateT<LinScalar>& Xd,
                         StateT<LinScalar>& hd) {
  for (int i = 0; i < ix::n; ++i) Xd(i) = LinScalar::variable(X(i), i);
  for (int r = 0; r < ix::n; ++r) {
    hd(r) = LinScalar(needs_rates ? lin.h0(r) : 0.0);
    if (!needs_rates) continue;
    for (int c = 0; c < ix::n; ++c) hd(r).d[c] = lin.A(r, c);
    for (int c = 0; c < iu::n; ++c) hd(r).d[ix::n + c] = lin.B(r, c);
  }
}

OutputLinearization outputs_from_linearization(const VehicleParams& p, const ModelConfig& cfg, const SensorSet& set,
                                               const State& X, const Linearization& lin) {
  StateT<LinScalar> Xd, hd;
  const bool needs_rates = set.needs_state_derivative(cfg);
  seed_state_and_rate(X, lin, needs_rates, Xd, hd);
  const VecX<LinScalar> y = output_map<LinScalar>(p, cfg, set, Xd, hd);
  OutputLinearization L;
  const int m = set.size();
  L.y0.resize(m);
  L.C.resize(m, ix::n);
  L.D.resize(m, iu::n);
  for (int r = 0; r < m; ++r) {
    L.y0(r) = y(r).v;
    for (int c = 0; c < ix::n; ++c) L.C(r, c) = y(r).d[c];
    for (int c = 0; c < iu::n; ++c) L.D(r, c) = y(r).d[ix::n + c];
  }
  return L;
}

}  // namespace moto
