# package_consumer: the install tree works for an outside project (find_package(moto),
# moto::estimator, moto::io). Installs into build/tests/package/work (removed and recreated).
add_test(NAME package_consumer
         COMMAND ${CMAKE_COMMAND} -DMOTO_BUILD_DIR=${PROJECT_BINARY_DIR}
                 -DCONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work
                 -DCXX_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}
                 "-DCONSUMER_CXX_FLAGS=${CMAKE_CXX_FLAGS}"
                 "-DCONSUMER_LINKER_FLAGS=${CMAKE_EXE_LINKER_FLAGS}"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/run_package_test.cmake)
# Installing needs the libraries built (ctest runs after the build). Serial: it compiles a
# project of its own; about 15 s on one core (bound: 300 s x MOTO_TEST_TIME_SCALE, tests/CMakeLists.txt).
moto_time_budget(package_seconds 300)
set_tests_properties(package_consumer PROPERTIES RUN_SERIAL TRUE TIMEOUT ${package_seconds})
