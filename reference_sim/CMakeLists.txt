# moto::reference_sim — the `matched` Simbody plant: four-body motorcycle with the `corrected`
# force profile and `exact` contact geometry (docs/reference_sim.md), integrator loop with a
# sampled-data rider, and the instantaneous cross-check against the Jourdain model. The private
# support layer shared with the realistic plant (src/simtk_*.hpp, sampled_loop, input_actuator,
# relaxed_tyre_element) is compiled here once.
#
# NDEBUG boundary (docs/architecture.md): Simbody headers must never be compiled with NDEBUG (the
# Debian library's StateImpl layout differs) and must be compiled as C++17 (docs/reference_sim.md).
# They appear only in the private headers of internal/ (moto/simbody/*.hpp) and src/; the public
# headers of include/ (moto/reference_sim/*.hpp) are free of Simbody types (facades with pimpl).
# So -UNDEBUG and the Simbody libraries are PRIVATE here: consumers of moto::reference_sim and
# moto::realistic_sim compile with the build type's NDEBUG like moto::estimator. -UNDEBUG comes
# after the NDEBUG define of CMAKE_CXX_FLAGS_<CONFIG> on the command line, so it wins.
#
# moto_simbody_headers (INTERFACE, private to this directory) carries internal/, -UNDEBUG and the
# Simbody libraries for the plants' own sources. moto::reference_sim_internal (end of this file)
# adds both plant libraries, for the code that drives the Simbody classes directly:
# tests/reference_sim, bench's Simbody benchmarks and tools/. Nothing above reference_sim in the
# layers links it.
add_library(moto_simbody_headers INTERFACE)
target_include_directories(moto_simbody_headers INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/internal)
target_link_libraries(moto_simbody_headers INTERFACE SimTKsimbody SimTKmath SimTKcommon)
target_compile_options(moto_simbody_headers INTERFACE -UNDEBUG)
target_compile_features(moto_simbody_headers INTERFACE cxx_std_17)

add_library(moto_reference_sim
  src/run_budget.cpp
  src/gravity_element.cpp
  src/sampled_loop.cpp
  src/relaxed_tyre_element.cpp
  src/inertia_check.cpp
  src/tyre_force_element.cpp
  src/actuator_force_element.cpp
  src/plant.cpp
  src/simulator.cpp
  src/crosscheck.cpp
  src/initial_state.cpp
  src/plant_sensors.cpp
  src/matched_simulation.cpp
)
add_library(moto::reference_sim ALIAS moto_reference_sim)
target_include_directories(moto_reference_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(moto_reference_sim
  PUBLIC moto::estimator
  PRIVATE moto_simbody_headers moto::warnings)
target_compile_features(moto_reference_sim PUBLIC cxx_std_17)
set_target_properties(moto_reference_sim PROPERTIES CXX_EXTENSIONS OFF)

# moto::realistic_sim — the `realistic` plant (docs/realistic_plant.md): free rear body, fork and
# swing arm, compliant toroidal tyres, its simulator with fall detection. No file formats: its data
# file is read by moto::estimator_io (moto/io/realistic_params_loader.hpp). Same flags as above;
# the private headers of src/ are included relative to the sources.
add_library(moto_realistic_sim
  src/realistic_tyre_element.cpp
  src/road_friction.cpp
  src/realistic_suspension_element.cpp
  src/realistic_actuator_element.cpp
  src/realistic_plant.cpp
  src/realistic_simulator.cpp
  src/fall_instant.cpp
  src/realistic_plant_sensors.cpp
  src/realistic_start.cpp
  src/realistic_simulation.cpp
)
add_library(moto::realistic_sim ALIAS moto_realistic_sim)
target_include_directories(moto_realistic_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(moto_realistic_sim PUBLIC moto::reference_sim moto::estimator
                      PRIVATE moto_simbody_headers moto::warnings)
target_compile_features(moto_realistic_sim PUBLIC cxx_std_17)
set_target_properties(moto_realistic_sim PROPERTIES CXX_EXTENSIONS OFF)

add_library(moto_reference_sim_internal INTERFACE)
add_library(moto::reference_sim_internal ALIAS moto_reference_sim_internal)
target_link_libraries(moto_reference_sim_internal INTERFACE moto_simbody_headers moto::reference_sim moto::realistic_sim)
