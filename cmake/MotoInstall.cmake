# Install rules and the exported CMake package `moto`: an outside project does
#   find_package(moto 0.1 REQUIRED)
#   target_link_libraries(app PRIVATE moto::estimator)   # model, tyres, observers (Eigen only)
#   target_link_libraries(app PRIVATE moto::io)          # vehicle/sensor/weights/gain files
# Exported: moto::estimator, moto::io (alias moto::estimator_io). The Simbody plants are not
# exported (their headers need the consumer to build with -UNDEBUG and C++17, docs/simbody.md).
# Tested by tests/package (install into a temporary prefix, build a consumer against it).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(MOTO_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/moto CACHE STRING "Where motoConfig.cmake goes")

# Build-tree include paths must not leak into the exported targets: keep them for the build,
# point installed consumers at <prefix>/include.
foreach(tgt moto_estimator moto_estimator_io)
  get_target_property(_moto_inc ${tgt} INTERFACE_INCLUDE_DIRECTORIES)
  set_property(TARGET ${tgt} PROPERTY INTERFACE_INCLUDE_DIRECTORIES
               "$<BUILD_INTERFACE:${_moto_inc}>" "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>")
endforeach()
set_target_properties(moto_estimator PROPERTIES EXPORT_NAME estimator)
set_target_properties(moto_estimator_io PROPERTIES EXPORT_NAME io)
set_target_properties(moto_warnings PROPERTIES EXPORT_NAME warnings)
if(NOT TARGET moto::io)
  add_library(moto::io ALIAS moto_estimator_io)
endif()

# moto_warnings is a link-only dependency of the static libraries, so it is exported too.
install(TARGETS moto_estimator moto_estimator_io moto_warnings EXPORT motoTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/estimator/include/moto ${PROJECT_SOURCE_DIR}/estimator/io/include/moto
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.hpp")
# realistic_params_loader.hpp (moto::io) includes this Eigen-only header of the realistic plant.
install(FILES ${PROJECT_SOURCE_DIR}/reference_sim/include/moto/reference_sim/realistic_params.hpp
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/moto/reference_sim)
# gsxr1000.toml names gsxr1000_realistic.toml as its [realistic] companion (docs/vehicle_file.md).
install(FILES ${PROJECT_SOURCE_DIR}/data/vehicles/gsxr1000.toml ${PROJECT_SOURCE_DIR}/data/vehicles/gsxr1000_paper.toml
              ${PROJECT_SOURCE_DIR}/data/vehicles/gsxr1000_realistic.toml
        DESTINATION ${CMAKE_INSTALL_DATADIR}/moto/vehicles)
install(EXPORT motoTargets NAMESPACE moto:: DESTINATION ${MOTO_INSTALL_CMAKEDIR})

configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/motoConfig.cmake.in
  ${PROJECT_BINARY_DIR}/motoConfig.cmake INSTALL_DESTINATION ${MOTO_INSTALL_CMAKEDIR}
  PATH_VARS CMAKE_INSTALL_DATADIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/motoConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/motoConfig.cmake ${PROJECT_BINARY_DIR}/motoConfigVersion.cmake
        DESTINATION ${MOTO_INSTALL_CMAKEDIR})
