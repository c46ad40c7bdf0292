# Tests of the Simbody plants, one executable and one ctest entry per file, named after the source
# they test (<source>[_<aspect>]_test). Every target drives the Simbody classes directly
# (moto/simbody/*.hpp) through moto::reference_sim_internal, which carries the private include
# directory and -UNDEBUG: a test built with NDEBUG against the Debian Simbody library segfaults in
# realizeTopology (docs/reference_sim.md). moto::estimator_io: vehicle files and the
# realistic-params loader.
function(moto_add_sim_test name)
  moto_add_test(NAME ${name} SOURCES ${name}.cpp LIBS moto::reference_sim_internal moto::estimator_io ${ARGN})
endfunction()

# Matched plant.
moto_add_sim_test(plant_geometry_test)
moto_add_sim_test(crosscheck_test)
moto_add_sim_test(inertia_check_test)
moto_add_sim_test(plant_equilibrium_test)
moto_add_sim_test(plant_mass_matrix_test)
moto_add_sim_test(plant_energy_test)
moto_add_sim_test(simulator_test)
# Round (toroidal) tyres on the matched plant; r_c = 0 bit for bit the thin-disc plant.
moto_add_sim_test(plant_crown_test)

# Realistic plant.
function(moto_add_realistic_test name)
  moto_add_sim_test(${name} ${ARGN})
endfunction()
moto_add_realistic_test(realistic_plant_loads_test)
moto_add_realistic_test(realistic_plant_energy_test)
# Which radius the compliant tyre uses in the slips and as the lever arm (docs/observer.md sec. 12).
moto_add_realistic_test(realistic_tyre_radius_test)
moto_add_realistic_test(realistic_simulator_lane_change_test moto::runs moto::rider)
moto_time_scaled(realistic_simulator_lane_change_test)  # its real-time assert
# Integrator settings of the realistic plant: step cap, slip bound of the default accuracy, the settling switch.
moto_add_realistic_test(realistic_integration_test moto::runs moto::rider)
# The straight-running drive torque solved from the plant's laws against its long settling.
moto_add_realistic_test(realistic_drive_torque_test moto::runs moto::rider)
moto_add_realistic_test(realistic_plant_turn_test moto::rider)
moto_add_realistic_test(realistic_simulator_falls_test moto::runs moto::rider)
# The fall instant localized within the step: roll limit and touch point, against a reference and across step caps.
moto_add_realistic_test(realistic_fall_instant_test moto::runs moto::rider)
# Sensor signals from the plants' own kinematics; drives both plants through moto::runs.
moto_add_realistic_test(plant_sensors_test moto::runs)
# Budgets of the Simbody runs and the status line of a stopped run's truth log.
moto_add_realistic_test(sampled_loop_budget_test moto::runs moto::rider)
# The facade's measure on one object reusing its scratch State: the same bits as a fresh object's.
moto_add_realistic_test(realistic_simulation_measure_test)
# The force elements' and the fall check's single look-ups against the Simbody calls, bit for bit.
moto_add_realistic_test(realistic_plant_lookups_test)

# No header of estimator/, bridge/ or reference_sim/include includes a Simbody header (the NDEBUG
# boundary of docs/architecture.md): a source scan, no build needed.
add_test(NAME simtk_free_headers_check
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/simtk_free_headers_check.cmake)
