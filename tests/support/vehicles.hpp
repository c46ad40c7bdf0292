#pragma once

#include "moto/io/vehicle_loader.hpp"
#include "test_paths.hpp"

namespace moto::test {
/// The default data set (Table 1 + thin-disc wheels + MF-MC), loaded once per call site.
inline const VehicleParams& gsxr1000() {
  static const VehicleParams p = io::load_vehicle(source_path("data/vehicles/gsxr1000.toml"));
  return p;
}
/// Table 1 literally (wheel tensors diag(0, J, 0)); Jourdain model only.
inline const VehicleParams& gsxr1000_paper() {
  static const VehicleParams p = io::load_vehicle(source_path("data/vehicles/gsxr1000_paper.toml"));
  return p;
}
/// The default data set with rolling resistance on: f_r = 0.015 per tyre, the realistic plant's
/// value (data/vehicles/gsxr1000_realistic.toml), smoothing speed 0.1 m/s (docs/model.md sec. 8.6).
inline const VehicleParams& gsxr1000_rolling() {
  static const VehicleParams p = [] {
    VehicleParams q = gsxr1000();
    q.name += " + rolling resistance";
    q.front_wheel.rolling_resistance = q.rear_wheel.rolling_resistance = 0.015;
    return q;
  }();
  return p;
}
/// The default data set with toroidal tyres (docs/model.md sec. 3, 8.1): the realistic plant's crown
/// radii, 0.06 m front and 0.09 m rear (data/vehicles/gsxr1000_realistic.toml).
inline const VehicleParams& gsxr1000_round() {
  static const VehicleParams p = [] {
    VehicleParams q = gsxr1000();
    q.name += " + round tyres";
    q.front_wheel.crown_radius = 0.06;
    q.rear_wheel.crown_radius = 0.09;
    return q;
  }();
  return p;
}
/// Round tyres and rolling resistance together: gsxr1000_round()'s crowns (0.06 / 0.09 m) with
/// gsxr1000_rolling()'s f_r = 0.015 per tyre, so the rolling-resistance moment's lever (R, not R_P:
/// docs/model.md sec. 8.6) is exercised where R_P != R.
inline const VehicleParams& gsxr1000_round_rolling() {
  static const VehicleParams p = [] {
    VehicleParams q = gsxr1000_round();
    q.name += " + rolling resistance";
    q.front_wheel.rolling_resistance = q.rear_wheel.rolling_resistance = gsxr1000_rolling().front_wheel.rolling_resistance;
    return q;
  }();
  return p;
}
}  // namespace moto::test
