#!/usr/bin/env bash
# ctest: `moto design --augmentation` writes the augmented gains JSON (format
# "moto.augmented_gain", moto/io/augmented_gain_io.hpp) and `moto estimate` recognises it:
#  1. design imu+aug at 80 km/h, the file has the augmented format;
#  2. estimate on the 200 Hz example log (data/logs/example_straight_80kph_imu.csv): the discrete
#     augmented observer (every logged period is the design's 5 ms), one estimate row per log row
#     with the header of the base estimate, the five disturbance estimates reported; the file's
#     prior_std (imu_aug.toml) runs the time-varying gain from the carried Qd, Rd on the fixed Qd
#     (format version 1); the opt-in imu_aug_adaptive.toml writes version 2 with its adaptation and
#     estimate runs it; a bad [adaptation] (floor outside (0, 1), window beyond 60 s or below the
#     design's dt, an input trigger without its hold or with a negative one) and a gains JSON with a bad or non-finite window are refused (exit 2, one line
#     naming file and key); a copy of imu_aug.toml without prior_std runs the steady discrete gain;
#  3. --augmentation with --schedule-out (the 14-state schedule JSON) is refused (exit 2, one line,
#     nothing written); its C headers are tested in tests/cheader/cli_header_test.sh;
#  4. imu_aug.toml's [calibration] (docs/observer.md sec. 11.9) is not carried by the gains file: the
#     design's summary says so.
# Usage: cli_augmented_test.sh <moto> <source root> <work dir>
set -euo pipefail
. "$(dirname "${BASH_SOURCE[0]}")/../support/cli_test_setup.sh"
veh=$src/data/vehicles/gsxr1000.toml
imu=$src/data/sensors/imu.toml
log=$src/data/logs/example_straight_80kph_imu.csv

"$moto" design --vehicle "$veh" --speed-kph 80 --sensors "$imu" --weights "$src/data/weights/default.toml" \
  --augmentation "$src/data/augmentation/imu_aug.toml" --out "$work/aug.json" > "$work/design.txt"
grep -q '"format": "moto.augmented_gain"' "$work/aug.json" || fail "aug.json is not an augmented gains JSON"
grep -q "20 states" "$work/design.txt" || fail "design summary: $(cat "$work/design.txt")"
grep -q "\[calibration\] (the standstill gyro calibration) is not in the gains file" "$work/design.txt" ||
  fail "design summary lacks the calibration note: $(cat "$work/design.txt")"

"$moto" estimate --vehicle "$veh" --observer "$work/aug.json" --log "$log" --out "$work/est.csv" > "$work/est.txt"
grep -q "augmented 'imu+aug', every logged period is the design's dt; discrete" "$work/est.txt" ||
  fail "form: $(cat "$work/est.txt")"
# imu_aug.toml gives prior_std: the file carries Qd, Rd, P and estimate runs the time-varying gain.
grep -q "time-varying gain (Riccati recursion from the augmentation's prior_std" "$work/est.txt" || fail "time-varying: $(cat "$work/est.txt")"
# The form line lists imu_aug.toml's states by the IMU set's channels (obs::describe).
grep -qF "; disturbance states: front and rear resistances, the w_x, w_z, f_y biases and the longitudinal specific-force offset, f_x bias plus g times a static pitch" "$work/est.txt" ||
  fail "disturbance states: $(cat "$work/est.txt")"
grep -q '"prior_std": 30.0' "$work/aug.json" && grep -q '"Qd": ' "$work/aug.json" || fail "aug.json lacks prior_std or Qd"
# The shipped file has no [adaptation]: the fixed Qd, format version 1.
! grep -q '"adaptation"' "$work/aug.json" && grep -q '"version": 1' "$work/aug.json" || fail "imu_aug.toml: adaptation or version"
! grep -q "adaptive process noise" "$work/est.txt" || fail "the shipped file ran the adaptation: $(cat "$work/est.txt")"
# The opt-in file (docs/observer.md sec. 11.2): version 2 carrying the adaptation, run by estimate.
"$moto" design --vehicle "$veh" --speed-kph 80 --sensors "$imu" --weights "$src/data/weights/default.toml" \
  --augmentation "$src/data/augmentation/imu_aug_adaptive.toml" --out "$work/aug_ad.json" > /dev/null
grep -q '"adaptation": {' "$work/aug_ad.json" && grep -q '"version": 2' "$work/aug_ad.json" ||
  fail "aug_ad.json lacks the adaptation or version 2"
"$moto" estimate --vehicle "$veh" --observer "$work/aug_ad.json" --log "$log" --out "$work/est_ad.csv" > "$work/est_ad.txt"
grep -q "adaptive process noise" "$work/est_ad.txt" || fail "adaptive: $(cat "$work/est_ad.txt")"
! cmp -s "$work/est.csv" "$work/est_ad.csv" || fail "the adaptive and fixed-Qd estimates are identical"
# Off the design's grid (every other row: 10 ms) the continuous form runs and says what it drops.
awk 'NR == 1 || NR % 2 == 0' "$log" > "$work/log_10ms.csv"
"$moto" estimate --vehicle "$veh" --observer "$work/aug_ad.json" --log "$work/log_10ms.csv" --out "$work/est_10ms.csv" \
  > "$work/est_10ms.txt"
grep -q "continuous; prior_std and adaptation not used (continuous form)" "$work/est_10ms.txt" ||
  fail "off-grid: $(cat "$work/est_10ms.txt")"
grep -q "final disturbance estimates: resistance_front .* accel_bias_y .* m/s^2" "$work/est.txt" ||
  fail "disturbances: $(cat "$work/est.txt")"
[ "$(wc -l < "$work/est.csv")" -eq "$(wc -l < "$log")" ] || fail "estimate rows differ from log rows"
"$moto" estimate --vehicle "$veh" --observer "$src/data/logs/example_gain_80kph_imu.json" --log "$log" \
  --out "$work/base.csv" > /dev/null
[ "$(head -1 "$work/est.csv")" = "$(head -1 "$work/base.csv")" ] || fail "estimate header differs from the base one"
! grep -qi "nan\|inf" "$work/est.csv" || fail "non-finite estimate"

# The steady on-grid path end to end: imu_aug.toml without its prior_std lines (a scratch copy here)
# designs a file with no prior, and estimate runs the steady discrete gain (no time-varying note).
grep -v -e '^prior_std' -e '^\[calibration\]' -e '^standstill_s' "$src/data/augmentation/imu_aug.toml" > "$work/imu_aug_steady.toml"
"$moto" design --vehicle "$veh" --speed-kph 80 --sensors "$imu" --weights "$src/data/weights/default.toml" \
  --augmentation "$work/imu_aug_steady.toml" --out "$work/aug_steady.json" > /dev/null
"$moto" estimate --vehicle "$veh" --observer "$work/aug_steady.json" --log "$log" --out "$work/est_steady.csv" \
  > "$work/est_steady.txt"
grep -q "augmented 'imu+aug', every logged period is the design's dt; discrete" "$work/est_steady.txt" ||
  fail "steady form: $(cat "$work/est_steady.txt")"
! grep -q "time-varying" "$work/est_steady.txt" || fail "a prior-free file ran the time-varying gain"
[ "$(wc -l < "$work/est_steady.csv")" -eq "$(wc -l < "$log")" ] || fail "steady estimate rows differ from log rows"
! grep -qi "nan\|inf" "$work/est_steady.csv" || fail "non-finite steady estimate"
! cmp -s "$work/est.csv" "$work/est_steady.csv" || fail "the steady and time-varying estimates are identical"

rc=0
"$moto" design --vehicle "$veh" --speed-kph 80 --sensors "$imu" --augmentation "$src/data/augmentation/imu_aug.toml" \
  --out "$work/refused.json" --header "$work/refused.h" --schedule-kph 50,80 --schedule-out "$work/refused_s.json" \
  2> "$work/err.txt" || rc=$?
[ "$rc" -eq 2 ] || fail "exit $rc for --augmentation with --schedule-out"
[ "$(wc -l < "$work/err.txt")" -eq 1 ] && grep -q "^moto design: --augmentation: " "$work/err.txt" ||
  fail "refusal: $(cat "$work/err.txt")"
[ ! -e "$work/refused.json" ] && [ ! -e "$work/refused.h" ] && [ ! -e "$work/refused_s.json" ] ||
  fail "a refused design wrote a file"
# A malformed [adaptation] (floor outside (0, 1)) is refused: exit 2, one line naming file and key.
# The same for a window beyond the 60 s cap (1e300 would overflow N = window / dt) and one below the
# design's dt = 5 ms (N = 0 samples).
# The input trigger (sec. 11.3): input_threshold without input_hold, and a negative hold, likewise.
# The fall after an alarm (sec. 11.6): alarm_fall_time 0 or negative, likewise.
for bad in "floor = 2.0|window = 1.0|adaptation.floor" "floor = 0.01|window = 1e300|adaptation.window" \
           "floor = 0.01|window = 0.001|adaptation.window" \
           "floor = 0.01|window = 0.5\ninput_threshold = 0.3|adaptation.input_hold" \
           "floor = 0.01|window = 0.5\ninput_threshold = 0.3\ninput_hold = -1.0|adaptation.input_hold" \
           "floor = 0.01|window = 0.5\nalarm_fall_time = 0.0|adaptation.alarm_fall_time" \
           "floor = 0.01|window = 0.5\nalarm_fall_time = -2.0|adaptation.alarm_fall_time"; do
  IFS='|' read -r fl wi key <<< "$bad"
  cp "$src/data/augmentation/imu_aug.toml" "$work/bad_adaptation.toml"
  printf '\n[adaptation]\n%s\n%b\nfall_time = 1.0\n' "$fl" "$wi" >> "$work/bad_adaptation.toml"
  rc=0
  "$moto" design --vehicle "$veh" --speed-kph 80 --sensors "$imu" --augmentation "$work/bad_adaptation.toml" \
    --out "$work/refused_a.json" 2> "$work/err_a.txt" || rc=$?
  [ "$rc" -eq 2 ] || fail "exit $rc for a bad [adaptation] ($wi)"
  [ "$(wc -l < "$work/err_a.txt")" -eq 1 ] && grep -q "bad_adaptation.toml.*$key" "$work/err_a.txt" ||
    fail "adaptation refusal ($wi): $(cat "$work/err_a.txt")"
  [ ! -e "$work/refused_a.json" ] || fail "a refused design wrote a file"
done
# A gains JSON with a window of 1e300 s (finite: the cap names the key) or 1e999 (beyond the double
# range: refused at parsing, naming the file): exit 2, one line.
for w in 1e300 1e999; do
  sed "s/\"window\": 0.5/\"window\": $w/" "$work/aug_ad.json" > "$work/bad_window.json"
  grep -q "\"window\": $w" "$work/bad_window.json" || fail "sed did not set the window"
  rc=0
  "$moto" estimate --vehicle "$veh" --observer "$work/bad_window.json" --log "$log" --out "$work/refused.csv" \
    2> "$work/err_w.txt" > /dev/null || rc=$?
  [ "$rc" -eq 2 ] || fail "exit $rc for a gains JSON window $w"
  [ "$(wc -l < "$work/err_w.txt")" -eq 1 ] && grep -q "bad_window.json" "$work/err_w.txt" || fail "window $w: $(cat "$work/err_w.txt")"
  [ "$w" = 1e999 ] || grep -q "augmentation.adaptation.window" "$work/err_w.txt" || fail "window $w: $(cat "$work/err_w.txt")"
  [ ! -e "$work/refused.csv" ] || fail "a refused estimate wrote a file"
done
echo "cli_augmented_test: ok"
