#!/usr/bin/env bash
# ctest: `moto design --augmentation` writes the augmented gains JSON (format
# "moto.augmented_gain", moto/io/augmented_gain_io.hpp) and `moto estimate` recognises it:
#  1. design imu+aug at 80 km/h, the file has the augmented format;
#  2. estimate on the 200 Hz example log (data/logs/example_straight_80kph_imu.csv): the discrete
#     augmented observer (every logged period is the design's 5 ms), one estimate row per log row
#     with the header of the base estimate, the five disturbance estimates reported; the file's
#     prior_std (imu_aug.toml) runs the time-varying gain from the carried Qd, Rd (with the file's
#     adaptive process noise); a bad [adaptation] is refused (exit 2); a copy of
#     imu_aug.toml without prior_std runs the steady discrete gain;
#  3. --augmentation with --schedule-out (the 14-state schedule JSON) is refused (exit 2, one line,
#     nothing written); its C headers are tested in tests/cheader/cli_header_test.sh.
# Usage: cli_augmented_test.sh <moto> <source root> <work dir>
set -euo pipefail
moto=$1
src=$2
work=$3
rm -rf "$work"
mkdir -p "$work"
veh=$src/data/vehicles/gsxr1000.toml
imu=$src/data/sensors/imu.toml
log=$src/data/logs/example_straight_80kph_imu.csv
fail() { echo "FAIL: $*" >&2; exit 1; }

"$moto" design --vehicle "$veh" --speed-kph 80 --sensors "$imu" --weights "$src/data/weights/default.toml" \
  --augmentation "$src/data/augmentation/imu_aug.toml" --out "$work/aug.json" > "$work/design.txt"
grep -q '"format": "moto.augmented_gain"' "$work/aug.json" || fail "aug.json is not an augmented gains JSON"
grep -q "20 states" "$work/design.txt" || fail "design summary: $(cat "$work/design.txt")"

"$moto" estimate --vehicle "$veh" --observer "$work/aug.json" --log "$log" --out "$work/est.csv" > "$work/est.txt"
grep -q "augmented 'imu+aug', every logged period is the design's dt; discrete" "$work/est.txt" ||
  fail "form: $(cat "$work/est.txt")"
# imu_aug.toml gives prior_std: the file carries Qd, Rd, P and estimate runs the time-varying gain.
grep -q "time-varying (Riccati) gain from the file's prior_std" "$work/est.txt" || fail "time-varying: $(cat "$work/est.txt")"
grep -q '"prior_std": 30.0' "$work/aug.json" && grep -q '"Qd": ' "$work/aug.json" || fail "aug.json lacks prior_std or Qd"
# and its [adaptation] (docs/observer.md sec. 11.2): carried by the file, run by estimate.
grep -q '"adaptation": {' "$work/aug.json" || fail "aug.json lacks the adaptation"
grep -q "adaptive process noise" "$work/est.txt" || fail "adaptive: $(cat "$work/est.txt")"
grep -q "final disturbance estimates: resistance_front .* accel_bias_y .* m/s^2" "$work/est.txt" ||
  fail "disturbances: $(cat "$work/est.txt")"
[ "$(wc -l < "$work/est.csv")" -eq "$(wc -l < "$log")" ] || fail "estimate rows differ from log rows"
"$moto" estimate --vehicle "$veh" --observer "$src/data/logs/example_gain_80kph_imu.json" --log "$log" \
  --out "$work/base.csv" > /dev/null
[ "$(head -1 "$work/est.csv")" = "$(head -1 "$work/base.csv")" ] || fail "estimate header differs from the base one"
! grep -qi "nan\|inf" "$work/est.csv" || fail "non-finite estimate"

# The steady on-grid path end to end: imu_aug.toml without its prior_std lines (a scratch copy here)
# designs a file with no prior, and estimate runs the steady discrete gain (no time-varying note).
# ([adaptation], docs/observer.md sec. 11.2, needs prior_std: cut as well.)
grep -v '^prior_std' "$src/data/augmentation/imu_aug.toml" | sed '/^\[adaptation\]/,$d' > "$work/imu_aug_steady.toml"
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
sed '/^\[adaptation\]/,$d' "$src/data/augmentation/imu_aug.toml" > "$work/bad_adaptation.toml"
printf '[adaptation]\nfloor = 2.0\nwindow = 1.0\nfall_time = 1.0\n' >> "$work/bad_adaptation.toml"
rc=0
"$moto" design --vehicle "$veh" --speed-kph 80 --sensors "$imu" --augmentation "$work/bad_adaptation.toml" \
  --out "$work/refused_a.json" 2> "$work/err_a.txt" || rc=$?
[ "$rc" -eq 2 ] || fail "exit $rc for a bad [adaptation]"
[ "$(wc -l < "$work/err_a.txt")" -eq 1 ] && grep -q "bad_adaptation.toml.*adaptation.floor" "$work/err_a.txt" ||
  fail "adaptation refusal: $(cat "$work/err_a.txt")"
[ ! -e "$work/refused_a.json" ] || fail "a refused design wrote a file"
echo "cli_augmented_test: ok"
