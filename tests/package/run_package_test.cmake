# cmake -P script behind the `package_consumer` test: install the build tree into a fresh temporary
# prefix, then configure, build and run tests/package/consumer against that prefix only.
# Inputs (-D): MOTO_BUILD_DIR, CONSUMER_DIR, WORK_DIR, [CXX_LAUNCHER], [CONSUMER_CXX_FLAGS],
# [CONSUMER_LINKER_FLAGS] (the build's own: a consumer of a sanitizer build must link the runtimes).
foreach(v MOTO_BUILD_DIR CONSUMER_DIR WORK_DIR)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "run_package_test.cmake: -D${v}=... is required")
  endif()
endforeach()
file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)

function(run step)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${step} failed (${rc}):\n${out}\n${err}")
  endif()
  message(STATUS "${step}: ok\n${out}")
endfunction()

run("install" ${CMAKE_COMMAND} --install ${MOTO_BUILD_DIR} --prefix ${prefix})
file(GLOB_RECURSE config ${prefix}/*/motoConfig.cmake)
if(NOT config)
  message(FATAL_ERROR "install tree lacks motoConfig.cmake")
endif()
get_filename_component(config_dir ${config} DIRECTORY)
foreach(f include/moto/estimator/equilibrium.hpp include/moto/io/vehicle_loader.hpp share/moto/vehicles/gsxr1000.toml)
  if(NOT EXISTS ${prefix}/${f})
    message(FATAL_ERROR "install tree lacks ${f}")
  endif()
endforeach()
set(launcher "")
if(CXX_LAUNCHER)
  set(launcher -DCMAKE_CXX_COMPILER_LAUNCHER=${CXX_LAUNCHER})
endif()
# CMAKE_PREFIX_PATH names only the temporary prefix (the system keeps Eigen, Boost, toml++, json).
run("configure consumer" ${CMAKE_COMMAND} -S ${CONSUMER_DIR} -B ${WORK_DIR}/build -DCMAKE_BUILD_TYPE=Release
    -DCMAKE_PREFIX_PATH=${prefix} -Dmoto_DIR=${config_dir} ${launcher}
    "-DCMAKE_CXX_FLAGS=${CONSUMER_CXX_FLAGS}" "-DCMAKE_EXE_LINKER_FLAGS=${CONSUMER_LINKER_FLAGS}")
run("build consumer" ${CMAKE_COMMAND} --build ${WORK_DIR}/build)
run("run consumer" ${WORK_DIR}/build/consumer)
