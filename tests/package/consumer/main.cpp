// Consumer of the installed moto package: loads the installed vehicle file through moto::io and
// solves the 80 km/h straight-running equilibrium with moto::estimator. Exit 0 only if the
// results match the closed-form reference values of docs/model.md sec. 11.
#include <cmath>
#include <cstdio>
#include <string>

#include "moto/estimator/equilibrium.hpp"
#include "moto/estimator/units.hpp"
#include "moto/io/vehicle_loader.hpp"

int main() {
  const moto::VehicleParams p = moto::io::load_vehicle(std::string(MOTO_DATA_DIR) + "/vehicles/gsxr1000.toml");
  const moto::Equilibrium eq = moto::straight_running_equilibrium(p, moto::ModelConfig{}, moto::units::kph_to_mps(80.0));
  const double F_rx = eq.X(moto::ix::F_rx);  // [N] rear longitudinal force = drag
  const double tau_D = eq.u(moto::iu::tau_D);  // [N m] drive torque
  std::printf("moto consumer: %s, 80 km/h: F_rx = %.3f N, tau_D = %.3f N m\n", p.name.c_str(), F_rx, tau_D);
  // The references are printed to 4 significant digits (92.91 N, 27.59 N m): half a unit of the
  // last digit is the tolerance.
  const bool ok = std::fabs(F_rx - 92.91) <= 0.005 && std::fabs(tau_D - 27.59) <= 0.005;
  return ok ? 0 : 1;
}
