# ctest script: report.md describes the augmentation files actually loaded (obs::describe,
# estimator/include/moto/estimator/observer/augmentation_text.hpp), not the defaults.
# One short scenario on the jourdain plant, run three times from the source tree:
#  1. defaults: the imu+aug sentence names data/augmentation/imu_aug.toml's states (w_x, w_z, f_y
#     biases, no w_y, no f_z), its time-varying gain (the file gives prior_std) and no adaptation;
#  2. --imu-augmentation AUG (data/augmentation/exploratory/imu_aug_adaptive_wy_fz.toml: the same
#     states plus gyro_bias_y and accel_bias_z, with [adaptation]): the sentence names AUG, the
#     biases w_x, w_y, w_z, f_y, f_z, and the adaptive process noise; paper+aug's is unchanged;
#  3. --paper-augmentation PAPER_AUG (tests/bridge/data/paper_aug_yaw_bias.toml: resistance_total plus
#     gyro_bias_z, with prior_std): paper+aug's sentence names PAPER_AUG, the psi_dot bias (the paper
#     set's channel, no w_z) and that prior_std is not used (steady gain); imu+aug's is the default.
# With the shipped paper_aug.toml (cases 1 and 2) its rolling-resistance prior acts (the paper's data
# set has f_r = 0) on a plant whose f_r is 0, outside the prior's range: paper+aug's claim cell names
# the mismatch (the summary table as its note 1 and the cell's mark) and Limitations has the plant's bullet (report_claims.cpp, report.cpp; docs/observer.md
# sec. 11.7); PAPER_AUG has no prior, so case 3 has neither.
# In every case, ekf+aug's and ukf+aug's observer strings (metrics.json) and report.md's sentence on
# them name the IMU channel of each disturbance kind their default bias file
# (data/augmentation/kalman_imu_bias_calibrated.toml, SuiteOptions::kalman_bias_augmentation) lists
# (read from the file here: accel_bias_<a> acts on f_<a>, gyro_bias_<a> on w_<a>), by obs::describe
# of the augmentation the filters' model loaded.
# Usage: cmake -DMOTO=<moto> -DOUT=<scratch dir> -DAUG=<augmentation file> -DPAPER_AUG=<paper-set
#        augmentation file> [-DTIMEOUT=s] -P cli_paper_report_text.cmake
include(${CMAKE_CURRENT_LIST_DIR}/cli_paper_cases.cmake)  # moto_paper_case, TIMEOUT
set(paper_aug_default "`paper+aug`: the corrected observer with the disturbance states of `data/augmentation/paper_aug.toml` (a total resistance state about a rolling-resistance prior f_r0 = 0.015, range 0.01..0.02);")
set(paper_aug_given "${paper_aug_default}")
set(paper_aug_paper "`paper+aug`: the corrected observer with the disturbance states of `${PAPER_AUG}` (a total resistance state and the psi_dot bias; prior_std not used (steady gain));")
set(tail "and the longitudinal specific-force offset, f_x bias plus g times a static pitch), time-varying gain (Riccati recursion from the augmentation's prior_std, docs/observer.md sec. 11.1)")
set(expect_default "those of `data/augmentation/imu_aug.toml` (front and rear resistances, the w_x, w_z, f_y biases ${tail}, gyro biases from a 10 s standstill calibration before the ride (sec. 11.9), designed with")
set(expect_given "those of `${AUG}` (front and rear resistances, the w_x, w_y, w_z, f_y, f_z biases ${tail}, adaptive process noise (NIS window, docs/observer.md sec. 11.2), designed with")
set(expect_paper "${expect_default}")
set(adaptive "adaptive process noise")
# The channels of the Kalman bias file's kinds, "the <channels> biases" in describe's words.
set(kalman_file kalman_imu_bias_calibrated.toml)
file(STRINGS "${CMAKE_CURRENT_LIST_DIR}/../../data/augmentation/${kalman_file}" kinds REGEX "^kind *= *\"")
set(kalman_channels "")
foreach(line IN LISTS kinds)
  string(REGEX REPLACE "^kind *= *\"([a-z]+)_bias_([xyz])\".*" "\\1 \\2" kind "${line}")
  string(REPLACE "accel " "f_" kind "${kind}")
  string(REPLACE "gyro " "w_" kind "${kind}")
  if(NOT kind MATCHES "^[fw]_[xyz]$")
    message(FATAL_ERROR "${kalman_file}: '${line}' is not an IMU bias kind this test reads")
  endif()
  list(APPEND kalman_channels "${kind}")
endforeach()
list(LENGTH kalman_channels n_kalman)
if(n_kalman LESS 1)
  message(FATAL_ERROR "${kalman_file}: no disturbance kind read")
endif()
set(extra_default "")
set(extra_given --imu-augmentation "${AUG}")
set(extra_paper --paper-augmentation "${PAPER_AUG}")
foreach(case default given paper)
  moto_paper_case(${case} stdout ${extra_${case}})
  file(READ "${OUT}/${case}/report.md" md)
  string(FIND "${md}" "${expect_${case}}" at)
  string(FIND "${md}" "${paper_aug_${case}}" at_paper)
  if(at EQUAL -1 OR at_paper EQUAL -1)
    message(FATAL_ERROR "${case}: report.md lacks '${expect_${case}}' or '${paper_aug_${case}}'")
  endif()
  string(REGEX MATCH "`ekf\\+aug`, `ukf\\+aug`: the filters with random-walk states for [^(]*" kalman_md "${md}")
  foreach(setting ekf+aug ukf+aug)
    file(READ "${OUT}/${case}/straight_50kph/jourdain/${setting}/metrics.json" j)
    string(JSON text_${setting} GET "${j}" observer)
  endforeach()
  foreach(text "${kalman_md}" "${text_ekf+aug}" "${text_ukf+aug}")
    foreach(ch IN LISTS kalman_channels)
      string(FIND "${text}" "${ch}" at_ch)
      if(at_ch EQUAL -1 OR text STREQUAL "")
        message(FATAL_ERROR "${case}: the Kalman bias text '${text}' does not name ${ch} (a kind of ${kalman_file})")
      endif()
    endforeach()
  endforeach()
  string(FIND "${md}" "(prior f_r0 = 0.015 against the plant's f_r = 0, outside 0.01..0.02: a model mismatch, docs/observer.md sec. 11.7), " at_cell)
  # ... and the summary table's note, the same words once, under the table (its only note here)
  string(FIND "${md}" "\n- ¹ prior f_r0 = 0.015 against the plant's f_r = 0, outside 0.01..0.02: a model mismatch, docs/observer.md sec. 11.7\n" at_note)
  string(FIND "${md}" "| **no**¹ " at_mark)
  string(FIND "${md}" "- On the `jourdain` plant, the `paper+aug` observer's rolling-resistance prior f_r0 = 0.015" at_limit)
  if(case STREQUAL "paper")
    if(NOT at_cell EQUAL -1 OR NOT at_limit EQUAL -1 OR NOT at_note EQUAL -1 OR NOT at_mark EQUAL -1)
      message(FATAL_ERROR "${case}: report.md names a prior mismatch for a file without a prior")
    endif()
  elseif(at_cell EQUAL -1 OR at_limit EQUAL -1 OR at_note EQUAL -1 OR at_mark EQUAL -1)
    message(FATAL_ERROR "${case}: report.md lacks paper+aug's prior-mismatch cell, its summary note and mark, or its Limitations bullet")
  endif()
  string(FIND "${md}" "${adaptive}" at_adaptive)
  if(NOT case STREQUAL "given" AND NOT at_adaptive EQUAL -1)
    message(FATAL_ERROR "${case}: report.md names an adaptation imu_aug.toml does not have")
  endif()
endforeach()
