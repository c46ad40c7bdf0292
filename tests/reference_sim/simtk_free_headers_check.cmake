# ctest simtk_free_headers_check (cmake -DSOURCE_DIR=<repo> -P this file): fails when a header of a
# layer that must compile without Simbody (estimator/, bridge/, reference_sim/include: the public
# headers) includes a Simbody/SimTK header or a private moto/simbody/ header, directly. Those are
# the headers compiled with NDEBUG by every consumer; a Simbody header there would need -UNDEBUG
# in every consumer again (docs/architecture.md, "NDEBUG boundary").
if(NOT SOURCE_DIR)
  message(FATAL_ERROR "simtk_free_headers_check: pass -DSOURCE_DIR=<repository root>")
endif()
set(roots estimator bridge reference_sim/include)
# Simbody's public headers: Simbody.h, SimTKcommon*.h, SimTKmath.h, simbody/..., simmath/...,
# SimTKcommon/..., and our private layer moto/simbody/...
set(pattern "#[ \t]*include[ \t]*[<\"](Simbody\\.h|SimTK[A-Za-z]*(\\.h|/)|simbody/|simmath/|moto/simbody/)")
set(n_headers 0)
set(offenders "")
foreach(root ${roots})
  file(GLOB_RECURSE headers "${SOURCE_DIR}/${root}/*.hpp" "${SOURCE_DIR}/${root}/*.h")
  foreach(h ${headers})
    math(EXPR n_headers "${n_headers} + 1")
    file(STRINGS "${h}" hits REGEX "${pattern}")
    if(hits)
      file(RELATIVE_PATH rel "${SOURCE_DIR}" "${h}")
      list(APPEND offenders "${rel}: ${hits}")
    endif()
  endforeach()
endforeach()
if(n_headers LESS 20)
  message(FATAL_ERROR "simtk_free_headers_check: only ${n_headers} headers found under ${SOURCE_DIR}: wrong SOURCE_DIR?")
endif()
if(offenders)
  string(REPLACE ";" "\n  " lines "${offenders}")
  message(FATAL_ERROR "Simbody headers included outside reference_sim's private headers:\n  ${lines}")
endif()
message(STATUS "simtk_free_headers_check: ${n_headers} headers under ${roots}, none includes Simbody")
