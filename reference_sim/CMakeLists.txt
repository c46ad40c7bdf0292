# moto::reference_sim — the `matched` Simbody plant: four-body motorcycle with the `corrected`
# force profile and `exact` contact geometry (docs/reference_sim.md), integrator loop with a
# sampled-data rider, and the instantaneous cross-check against the Jourdain model. The private
# support layer shared with the realistic plant (src/simtk_*.hpp, sampled_loop, input_actuator,
# relaxed_tyre_element) is compiled here once.
#
# Never compile Simbody headers with NDEBUG (the Debian library's StateImpl layout differs), and
# compile them as C++17 (docs/reference_sim.md). -UNDEBUG is PUBLIC so that every consumer that
# includes our headers (which include Simbody.h) gets it too; it comes after the NDEBUG define of
# CMAKE_CXX_FLAGS_<CONFIG> on the command line, so it wins.
add_library(moto_reference_sim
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
)
add_library(moto::reference_sim ALIAS moto_reference_sim)
target_include_directories(moto_reference_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(moto_reference_sim
  PUBLIC moto::estimator SimTKsimbody SimTKmath SimTKcommon
  PRIVATE moto::warnings)
target_compile_options(moto_reference_sim PUBLIC -UNDEBUG)
target_compile_features(moto_reference_sim PUBLIC cxx_std_17)
set_target_properties(moto_reference_sim PROPERTIES CXX_EXTENSIONS OFF)

# moto::realistic_sim — the `realistic` plant (docs/realistic_plant.md): free rear body, fork and
# swing arm, compliant toroidal tyres, its simulator with fall detection. No file formats: its data
# file is read by moto::estimator_io (moto/io/realistic_params_loader.hpp). Same flags as above;
# the private headers of src/ come from moto::reference_sim's sources directory.
add_library(moto_realistic_sim
  src/realistic_tyre_element.cpp
  src/road_friction.cpp
  src/realistic_suspension_element.cpp
  src/realistic_actuator_element.cpp
  src/realistic_plant.cpp
  src/realistic_simulator.cpp
  src/realistic_plant_sensors.cpp
  src/realistic_start.cpp
)
add_library(moto::realistic_sim ALIAS moto_realistic_sim)
target_include_directories(moto_realistic_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(moto_realistic_sim PUBLIC moto::reference_sim moto::estimator PRIVATE moto::warnings)
target_compile_options(moto_realistic_sim PUBLIC -UNDEBUG)
target_compile_features(moto_realistic_sim PUBLIC cxx_std_17)
set_target_properties(moto_realistic_sim PROPERTIES CXX_EXTENSIONS OFF)
