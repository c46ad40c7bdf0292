# ctest script: `moto paper` records which input file each setting used (metrics.json "inputs",
# --json "inputs"), and a non-default --imu-augmentation reaches the imu+aug observer.
# One short scenario on the jourdain plant, run twice from the source tree (the default inputs):
#  1. defaults: imu+aug's metrics.json names data/augmentation/imu_aug.toml, no adaptation record;
#  2. --imu-augmentation AUG (data/augmentation/imu_aug_adaptive.toml: the same states plus the
#     opt-in [adaptation], docs/observer.md sec. 11.2): imu+aug's metrics.json names AUG with a
#     16-hex-digit hash differing from the default's, carries the adaptation record only that file
#     gives (its resets by cause: input_resets 0, nis_resets + input_resets = resets), and its F_fx static error differs from the default's (a different observer ran);
#     the imu setting (no augmentation) names no augmentation file, and --json names AUG too;
#  3. --imu-augmentation a byte copy of the default file under another name: the copy's path
#     with the default's hash (a hash of the content, not of the path).
# And in run 1, each setting's inputs are exactly the files its observer is built from (the
# settings table's inputs column, bridge/suite/src/settings.cpp) plus the run's scenario and vehicle
# files (suite::scenario_inputs: the jourdain plant reads no [realistic] companion), the latter
# named by their paths below the working directory, one hash each in every setting and report.md.
# Usage: cmake -DMOTO=<moto> -DOUT=<scratch dir> -DAUG=<augmentation file> [-DTIMEOUT=s] -P cli_paper_inputs.cmake
include(${CMAKE_CURRENT_LIST_DIR}/cli_paper_cases.cmake)  # moto_paper_case, TIMEOUT
set(m straight_50kph/jourdain)
set(copy_path "${OUT}/copy_of_imu_aug.toml")
file(MAKE_DIRECTORY "${OUT}")
file(COPY_FILE "${CMAKE_CURRENT_LIST_DIR}/../../data/augmentation/imu_aug.toml" "${copy_path}")
set(extra_default "")
set(extra_given --imu-augmentation "${AUG}")
set(extra_copy --imu-augmentation "${copy_path}")
foreach(case default given copy)
  moto_paper_case(${case} json_${case} --json ${extra_${case}})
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
# The adaptation record's resets by cause (docs/observer.md sec. 11.3): the opt-in file has no input
# trigger, so input_resets = 0 and nis_resets = resets (the suite refuses a run whose two do not sum).
string(JSON resets_given GET "${adapt_given}" resets)
string(JSON nis_resets_given GET "${adapt_given}" nis_resets)
string(JSON input_resets_given GET "${adapt_given}" input_resets)
math(EXPR resets_sum "${nis_resets_given} + ${input_resets_given}")
if(NOT input_resets_given EQUAL 0 OR NOT resets_sum EQUAL resets_given)
  message(FATAL_ERROR "--imu-augmentation ${AUG}: adaptation resets ${resets_given}, nis_resets ${nis_resets_given}, input_resets ${input_resets_given} (expected input 0, nis + input = resets)")
endif()
if(ffx_given STREQUAL ffx_default)
  message(FATAL_ERROR "--imu-augmentation ${AUG}: the F_fx static error ${ffx_given} N equals the default's: the file did not reach the observer")
endif()
if(NOT file_copy STREQUAL "${copy_path}" OR NOT hash_copy STREQUAL hash_default)
  message(FATAL_ERROR "a copy of the default file: imu+aug names '${file_copy}' with hash ${hash_copy}; expected ${copy_path} with the default's ${hash_default}")
endif()
# Each setting's inputs (run 1): the keys, sorted.
set(expect_paper "paper_sensors;scenario;vehicle;weights")
set(expect_corrected "paper_sensors;scenario;vehicle;weights")
set(expect_paper+aug "paper_augmentation;paper_sensors;scenario;vehicle;weights")
set(expect_imu "imu_sensors;scenario;vehicle;weights")
set(expect_imu+aug "imu_aug_weights;imu_augmentation;imu_sensors;scenario;vehicle")
set(expect_ekf "imu_sensors;kalman_weights;scenario;vehicle")
set(expect_ukf "imu_sensors;kalman_weights;scenario;vehicle")
set(expect_ekf+aug "imu_sensors;kalman_bias_augmentation;kalman_weights;scenario;vehicle")
set(expect_ukf+aug "imu_sensors;kalman_bias_augmentation;kalman_weights;scenario;vehicle")
foreach(setting paper corrected paper+aug imu imu+aug ekf ukf ekf+aug ukf+aug)
  file(READ "${OUT}/default/${m}/${setting}/metrics.json" j)
  string(JSON n LENGTH "${j}" inputs)
  set(keys "")
  math(EXPR last "${n} - 1")
  foreach(i RANGE ${last})
    string(JSON k MEMBER "${j}" inputs ${i})
    list(APPEND keys "${k}")
  endforeach()
  list(SORT keys)
  if(NOT keys STREQUAL "${expect_${setting}}")
    message(FATAL_ERROR "${setting}: inputs '${keys}', expected '${expect_${setting}}'")
  endif()
  foreach(k scenario vehicle)
    string(JSON ${k}_file GET "${j}" inputs ${k} file)
    string(JSON h GET "${j}" inputs ${k} fnv1a64)
    if(NOT DEFINED ${k}_hash)
      set(${k}_hash "${h}")
    endif()
    if(NOT h STREQUAL "${${k}_hash}")
      message(FATAL_ERROR "${setting}: inputs.${k} hash ${h} differs from another setting's ${${k}_hash}")
    endif()
  endforeach()
  if(NOT scenario_file STREQUAL "scenarios/paper/straight_50kph.toml" OR NOT vehicle_file STREQUAL "data/vehicles/gsxr1000.toml")
    message(FATAL_ERROR "${setting}: inputs name scenario '${scenario_file}', vehicle '${vehicle_file}'")
  endif()
endforeach()
file(READ "${OUT}/default/report.md" report)
foreach(item "scenario `scenarios/paper/straight_50kph.toml` (${scenario_hash})"
             "vehicle `data/vehicles/gsxr1000.toml` (${vehicle_hash})")
  string(FIND "${report}" "${item}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "report.md's input files lack '${item}'")
  endif()
endforeach()
string(JSON json_file GET "${json_given}" inputs imu_augmentation file)
if(NOT json_file STREQUAL "${AUG}")
  message(FATAL_ERROR "--json: inputs.imu_augmentation.file '${json_file}', expected ${AUG}")
endif()
message(STATUS "imu+aug F_fx static error: default ${ffx_default} N (${file_default}), given ${ffx_given} N (${file_given})")
