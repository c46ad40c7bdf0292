# The C headers written by io::write_gain_header, write_augmented_gain_header and
# write_schedule_gain_header compile as C99 and their steps reproduce the C++ discrete observers
# (cheader_step_test.c states the tolerance). cheader_gen (C++) writes the headers and reference
# runs at build time; the C program replays them under ctest, one entry per header.
enable_language(C)
add_executable(cheader_gen cheader_gen.cpp)
target_link_libraries(cheader_gen PRIVATE moto::estimator moto::estimator_io moto::warnings)
target_compile_definitions(cheader_gen PRIVATE MOTO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set(_moto_ch ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(_moto_ch_headers ${_moto_ch}/bike_gain.h ${_moto_ch}/bike_aug.h ${_moto_ch}/bike_sched.h ${_moto_ch}/bike_aug_sched.h)
set(_moto_ch_modes fixed aug sched aug_sched)
set(_moto_ch_refs)
foreach(_mode IN LISTS _moto_ch_modes)
  list(APPEND _moto_ch_refs ${_moto_ch}/${_mode}_reference.txt)
endforeach()
add_custom_command(OUTPUT ${_moto_ch_headers} ${_moto_ch_refs}
                   COMMAND ${CMAKE_COMMAND} -E make_directory ${_moto_ch}
                   COMMAND cheader_gen ${_moto_ch}
                   DEPENDS cheader_gen ${PROJECT_SOURCE_DIR}/data/vehicles/gsxr1000.toml ${PROJECT_SOURCE_DIR}/data/sensors/imu.toml
                           ${PROJECT_SOURCE_DIR}/data/weights/default.toml ${PROJECT_SOURCE_DIR}/data/augmentation/imu_aug.toml
                   COMMENT "Observer C headers and C++ reference runs for cheader_step_test")
add_executable(cheader_step_test cheader_step_test.c ${_moto_ch_headers})
set_target_properties(cheader_step_test PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF
                      RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
target_include_directories(cheader_step_test PRIVATE ${_moto_ch})
target_compile_options(cheader_step_test PRIVATE -Wall -Wextra -pedantic -Werror)
target_link_libraries(cheader_step_test PRIVATE m)
# cheader_step_test keeps its name for the fixed 14-state header; one entry per further header.
add_test(NAME cheader_step_test COMMAND cheader_step_test fixed ${_moto_ch}/fixed_reference.txt)
foreach(_mode aug sched aug_sched)
  add_test(NAME cheader_${_mode}_test COMMAND cheader_step_test ${_mode} ${_moto_ch}/${_mode}_reference.txt)
endforeach()
# The headers `moto design --header / --schedule-header [--augmentation]` writes compile as C99 and
# hold the equilibrium exactly (cli_header_test.sh).
add_test(NAME cli_header_test
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_header_test.sh $<TARGET_FILE:moto> ${PROJECT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/cli_header_test ${CMAKE_C_COMPILER})
# Refusals (non-finite entries, mixed sample times, continuous designs) and labels of the writers.
moto_add_test(NAME cheader_writer_test SOURCES cheader_writer_test.cpp LIBS moto::estimator_io)
