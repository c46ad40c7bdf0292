// Steady-state tyre forces, docs/model.md sec. 8.4 (eq. (4c) made concrete): MF-MC (Pacejka 2002 sec. 11.5 as
// fitted by Evangelou 2004) with optional combined slip, and the `linear` law. Templates over the
// scalar so that the linearization can differentiate through them exactly.
#pragma once

#include "moto/estimator/model_config.hpp"
#include "moto/estimator/scalar.hpp"
#include "moto/estimator/vehicle_params.hpp"

namespace moto {

/// Steady-state tyre force in the contact frame (docs/model.md sec. 8.2): Fx along t (forward), Fy along n (left).
template <class T> struct TyreForce {
  T Fx;  ///< [N]
  T Fy;  ///< [N]
};

/// MF-MC pure-slip longitudinal force Fx0(kappa) [N] at load Fz [N] (docs/model.md sec. 8.4).
template <class T> T mfmc_fx0(const MfmcCoeffs& p, const T& Fz, const T& kappa) {
  using std::atan; using std::exp; using std::sin;
  const T dfz = (Fz - p.Fz0) / p.Fz0;
  const double Cx = p.pcx1;
  const T Dx = (p.pdx1 + p.pdx2 * dfz) * Fz;
  const T Kx = Fz * (p.pkx1 + p.pkx2 * dfz) * exp(p.pkx3 * dfz);
  const T Bx = Kx / (Cx * Dx);
  const T Ex = min_of(T(1.0), (p.pex1 + p.pex2 * dfz + p.pex3 * dfz * dfz) * (1.0 - p.pex4 * sgn_of(kappa)));
  const T Bk = Bx * kappa;
  return Dx * sin(Cx * atan(Bk - Ex * (Bk - atan(Bk))));
}

/// MF-MC pure-slip lateral force Fy0(beta, gamma) [N]; beta, gamma [rad], positive push to +n.
template <class T> T mfmc_fy0(const MfmcCoeffs& p, const T& Fz, const T& beta, const T& gamma) {
  using std::atan; using std::sin;
  const T dfz = (Fz - p.Fz0) / p.Fz0;
  const T g2 = gamma * gamma;
  const double Cy = p.pcy1, Cg = p.pcy2;
  const T Dy = p.pdy1 * Fz;  // pdy2 = pdy3 = 0 (docs/model.md sec. 8.4)
  const T Ky = p.pky1 * p.Fz0 * sin(p.pky2 * atan(Fz / ((p.pky3 + p.pky4 * g2) * p.Fz0))) / (1.0 + p.pky5 * g2);
  const T By = Ky / (Cy * Dy);
  const T Ey = min_of(T(1.0), p.pey1 + p.pey2 * g2 + p.pey4 * gamma * sgn_of(beta));
  const T Kg = (p.pky6 + p.pky7 * dfz) * Fz;
  const T Bg = Kg / (Cg * Dy);
  const T Eg = min_of(T(1.0), T(p.pey5));
  const T Bb = By * beta;
  const T Bgg = Bg * gamma;
  return Dy * sin(Cy * atan(Bb - Ey * (Bb - atan(Bb))) + Cg * atan(Bgg - Eg * (Bgg - atan(Bgg))));
}

/// Steady-state force for the configured law (docs/model.md sec. 8.4). Fz [N] > 0; kappa [-]; beta, gamma [rad].
template <class T>
TyreForce<T> steady_state_force(const WheelParams& w, TyreLaw law, bool combined_slip, const T& Fz,
                                const T& kappa, const T& beta, const T& gamma) {
  using std::atan; using std::cos;
  if (law == TyreLaw::linear) {
    return {w.linear.C_kappa * kappa * Fz, (w.linear.C_beta * beta + w.linear.C_gamma * gamma) * Fz};
  }
  const MfmcCoeffs& p = w.mfmc;
  T Fx = mfmc_fx0(p, Fz, kappa);
  T Fy = mfmc_fy0(p, Fz, beta, gamma);
  if (combined_slip) {
    const T Gx = max_of(T(0.0), cos(p.rcx1 * atan(p.rbx1 * cos(atan(p.rbx2 * kappa)) * beta)));
    const T Gy = max_of(T(0.0), cos(p.rcy1 * atan(p.rby1 * cos(atan(p.rby2 * (beta - p.rby3))) * kappa)));
    Fx = Fx * Gx;
    Fy = Fy * Gy;
  }
  return {Fx, Fy};
}

/// Slip stiffnesses of the MF-MC law at load Fz with zero slip (for reports and docs/model.md sec. 8 checks).
struct SlipStiffness {
  double Kx;  ///< [N]      dFx/dkappa
  double Ky;  ///< [N/rad]  dFy/dbeta
  double Kg;  ///< [N/rad]  dFy/dgamma
};
SlipStiffness mfmc_slip_stiffness(const MfmcCoeffs& p, double Fz);

}  // namespace moto
