# ctest script: `moto paper` records which input file each setting used (metrics.json "inputs",
# --json "inputs"), and a non-default --imu-augmentation reaches the imu+aug observer.
# One short scenario on the jourdain plant, run twice from the source tree (the default inputs):
#  1. defaults: imu+aug's metrics.json names data/augmentation/imu_aug.toml, no adaptation record;
#  2. --imu-augmentation AUG (data/augmentation/imu_aug_adaptive.toml: the same states plus the
#     opt-in [adaptation], docs/observer.md sec. 11.2): imu+aug's metrics.json names AUG with a
#     16-hex-digit hash differing from the default's, carries the adaptation record only that file
#     gives, and its F_fx static error differs from the default's (a different observer ran);
#     the imu setting (no augmentation) names no augmentation file, and --json names AUG too.
# Usage: cmake -DMOTO=<moto> -DOUT=<scratch dir> -DAUG=<augmentation file> [-DTIMEOUT=s] -P cli_paper_inputs.cmake
if(NOT DEFINED TIMEOUT)
  set(TIMEOUT 120)
endif()
set(run paper --only straight_50kph --plant jourdain --no-figures --quiet --json)
set(m straight_50kph/jourdain)
foreach(case default given)
  file(REMOVE_RECURSE "${OUT}/${case}")
  set(extra "")
  if(case STREQUAL "given")
    set(extra --imu-augmentation "${AUG}")
  endif()
  execute_process(COMMAND "${MOTO}" ${run} ${extra} --out "${OUT}/${case}" RESULT_VARIABLE rc OUTPUT_VARIABLE json_${case}
                  ERROR_VARIABLE err TIMEOUT ${TIMEOUT})
  if(NOT rc STREQUAL "0")
    message(FATAL_ERROR "moto ${run} ${extra}: exit ${rc}: ${err}")
  endif()
  file(READ "${OUT}/${case}/${m}/imu+aug/metrics.json" aug_${case})
  file(READ "${OUT}/${case}/${m}/imu/metrics.json" imu_${case})
  string(JSON file_${case} GET "${aug_${case}}" inputs imu_augmentation file)
  string(JSON hash_${case} GET "${aug_${case}}" inputs imu_augmentation fnv1a64)
  string(JSON ffx_${case} GET "${aug_${case}}" states F_fx static_error)
  string(JSON adapt_${case} ERROR_VARIABLE no_adapt_${case} GET "${aug_${case}}" adaptation)
  string(LENGTH "${hash_${case}}" hash_length)  # CMake regexes have no {16}
  if(NOT hash_${case} MATCHES "^[0-9a-f]+$" OR NOT hash_length EQUAL 16)
    message(FATAL_ERROR "${case}: imu+aug inputs.imu_augmentation.fnv1a64 '${hash_${case}}' is not 16 hex digits")
  endif()
  string(JSON imu_aug_in ERROR_VARIABLE imu_has_no_aug GET "${imu_${case}}" inputs imu_augmentation)
  string(JSON imu_weights GET "${imu_${case}}" inputs weights file)
  if(NOT imu_has_no_aug OR NOT imu_weights STREQUAL "data/weights/default.toml")
    message(FATAL_ERROR "${case}: the imu setting's inputs name an augmentation or not its weights: ${imu_${case}}")
  endif()
endforeach()
if(NOT file_default STREQUAL "data/augmentation/imu_aug.toml" OR NOT no_adapt_default)
  message(FATAL_ERROR "default: imu+aug names '${file_default}' (expected data/augmentation/imu_aug.toml) or has an adaptation record")
endif()
if(NOT file_given STREQUAL "${AUG}" OR hash_given STREQUAL hash_default OR no_adapt_given)
  message(FATAL_ERROR "--imu-augmentation ${AUG}: imu+aug names '${file_given}' (${hash_given}; default ${hash_default}), adaptation: '${adapt_given}'")
endif()
if(ffx_given STREQUAL ffx_default)
  message(FATAL_ERROR "--imu-augmentation ${AUG}: the F_fx static error ${ffx_given} N equals the default's: the file did not reach the observer")
endif()
string(JSON json_file GET "${json_given}" inputs imu_augmentation file)
if(NOT json_file STREQUAL "${AUG}")
  message(FATAL_ERROR "--json: inputs.imu_augmentation.file '${json_file}', expected ${AUG}")
endif()
message(STATUS "imu+aug F_fx static error: default ${ffx_default} N (${file_default}), given ${ffx_given} N (${file_given})")
