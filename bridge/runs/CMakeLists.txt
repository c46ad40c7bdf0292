# moto::runs — the plant layer: one interface (Plant::run(scenario, options) -> RunRecord, plant.hpp)
# behind a registry keyed by PlantKind, the run record and its truth log, the trajectory check.
# The Jourdain plant is always built; the Simbody plants (matched, realistic) with MOTO_WITH_SIMBODY,
# through the SimTK-free facades of moto/reference_sim/ (no Simbody header, no -UNDEBUG here:
# docs/architecture.md, "NDEBUG boundary").
add_library(moto_runs
  src/plant_kind.cpp
  src/run_record.cpp
  src/truth_log.cpp
  src/plant.cpp
  src/jourdain_plant.cpp
  src/jourdain_plant_noise.cpp
  src/trajectory_check.cpp
  src/realistic_params_path.cpp
)
add_library(moto::runs ALIAS moto_runs)
target_include_directories(moto_runs PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(moto_runs PUBLIC moto::rider moto::estimator moto::estimator_io PRIVATE moto::warnings)
target_compile_features(moto_runs PUBLIC cxx_std_17)
if(MOTO_WITH_SIMBODY)
  target_sources(moto_runs PRIVATE src/matched_plant.cpp src/realistic_plant.cpp src/realistic_drive_torque.cpp)
  target_link_libraries(moto_runs PUBLIC moto::reference_sim moto::realistic_sim)
  # PUBLIC: the availability of the Simbody plants is visible to consumers (their CLI options).
  target_compile_definitions(moto_runs PUBLIC MOTO_HAVE_SIMBODY)
endif()
