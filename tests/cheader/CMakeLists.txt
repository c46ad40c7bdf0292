# The C header written by io::write_gain_header compiles as C99 and its BIKE_step reproduces the
# C++ discrete observer (cheader_step_test.c states the tolerance). cheader_gen (C++) writes the
# header and a reference run at build time; the C program replays it under ctest.
enable_language(C)
add_executable(cheader_gen cheader_gen.cpp)
target_link_libraries(cheader_gen PRIVATE moto::estimator moto::estimator_io moto::warnings)
target_compile_definitions(cheader_gen PRIVATE MOTO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set(_moto_ch ${CMAKE_CURRENT_BINARY_DIR}/generated)
add_custom_command(OUTPUT ${_moto_ch}/bike_gain.h ${_moto_ch}/bike_reference.txt
                   COMMAND ${CMAKE_COMMAND} -E make_directory ${_moto_ch}
                   COMMAND cheader_gen ${_moto_ch}
                   DEPENDS cheader_gen ${PROJECT_SOURCE_DIR}/data/vehicles/gsxr1000.toml ${PROJECT_SOURCE_DIR}/data/sensors/imu.toml
                   COMMENT "Observer C header and C++ reference run for cheader_step_test")
add_executable(cheader_step_test cheader_step_test.c ${_moto_ch}/bike_gain.h)
set_target_properties(cheader_step_test PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF
                      RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
target_include_directories(cheader_step_test PRIVATE ${_moto_ch})
target_compile_options(cheader_step_test PRIVATE -Wall -Wextra -pedantic -Werror)
target_link_libraries(cheader_step_test PRIVATE m)
add_test(NAME cheader_step_test COMMAND cheader_step_test ${_moto_ch}/bike_reference.txt)
