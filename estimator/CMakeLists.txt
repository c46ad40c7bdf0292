# moto::estimator — the Jourdain four-body model, tyre law and observer design. Eigen only.
add_library(moto_estimator
  src/model_config.cpp
  src/state.cpp
  src/vehicle_params.cpp
  src/tyre.cpp
  src/kinematics.cpp
  src/jourdain.cpp
  src/simulate.cpp
  src/simulate_rosenbrock.cpp
  src/full_jacobian.cpp
  src/equilibrium.cpp
  src/sensors.cpp
  src/suspension_pitch.cpp
  src/state_scales.cpp
  src/dynamics/model.cpp
  src/dynamics/compute_kinematics.cpp
  src/dynamics/compute_mass_matrix.cpp
  src/dynamics/inverse_dynamics.cpp
  src/dynamics/compute_applied_forces.cpp
  src/dynamics/compute_tyre_forces.cpp
  src/dynamics/forward_dynamics.cpp
  src/dynamics/jacobian.cpp
  src/dynamics/output_jacobian.cpp
)
add_library(moto::estimator ALIAS moto_estimator)
target_include_directories(moto_estimator PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(moto_estimator PUBLIC Eigen3::Eigen Boost::headers PRIVATE moto::warnings)
target_compile_features(moto_estimator PUBLIC cxx_std_17)

# moto::estimator_io — TOML loaders for vehicle data (toml++). Kept apart so the model stays Eigen-only.
add_subdirectory(io)
target_sources(moto_estimator PRIVATE src/modes.cpp src/mode_naming.cpp)
target_sources(moto_estimator PRIVATE src/observer/weights.cpp src/observer/observability_report.cpp src/observer/design.cpp src/observer/schedule.cpp src/observer/observer.cpp
                                      src/observer/held_zoh_step.cpp)
target_sources(moto_estimator PRIVATE src/linear/care.cpp src/linear/dare.cpp src/linear/discretize.cpp src/linear/observability.cpp)
# One Riccati driver for both equations (docs/linear_algebra.md sec. 2, 3).
target_sources(moto_estimator PRIVATE src/linear/riccati_core.cpp src/linear/riccati_checks.cpp src/linear/riccati_initial.cpp)
# Extended and unscented Kalman filters on a generic sampled model (docs/observer.md "Kalman filters").
target_sources(moto_estimator PRIVATE src/observer/kalman_model.cpp src/observer/kalman_heave_model.cpp src/observer/kalman_augmented_model.cpp src/observer/exp_discretize.cpp src/observer/small_product.cpp src/observer/ekf.cpp
                                      src/observer/ukf.cpp src/observer/kalman_observer.cpp src/observer/nis_health.cpp)
# Danger monitor: friction utilisation, grip deficit, roll divergence, warnings (docs/danger.md).
target_sources(moto_estimator PRIVATE src/danger/monitor.cpp src/danger/tyre_peak.cpp)
# Augmented observers: disturbance states, their design and runtimes (docs/observer.md sec. 11).
target_sources(moto_estimator PRIVATE src/observer/augmentation.cpp src/observer/augmented_design.cpp src/observer/augmented_observer.cpp src/observer/augmented_tv_observer.cpp src/observer/normal_loads.cpp
                                      src/observer/augmentation_text.cpp src/observer/lateral_modes.cpp
                                      src/observer/tv_static_response.cpp)
