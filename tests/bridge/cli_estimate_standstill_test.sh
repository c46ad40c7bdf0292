#!/usr/bin/env bash
# ctest: `moto estimate --standstill` (docs/observer.md sec. 11.9, README "Offline estimation") on the example
# log with noise and bias and its standstill record (moto_make_example_log --noise-seed --standstill):
#  1. the calibrated run's static lean error against --truth is smaller than the uncalibrated one's by
#     about v b_z / g (the yaw-gyro bias read as a turn, sec. 11.8), the bounds derived below;
#  2. the report and --json name the calibration (T, the biases, their prior std);
#  3. without --standstill the run is the uncalibrated one, byte for byte; the same inputs twice give
#     byte-identical files;
#  4. refusals, exit 2, one line naming the file or option, nothing written: a plain gains JSON, a log off
#     the design's grid (continuous form), a NaN cell, a record too short, a turning wheel, a jittered time
#     (the record's own advice, not --resample-hz), an empty --standstill.
# Usage: cli_estimate_standstill_test.sh <moto> <source root> <work dir> <moto_make_example_log>
set -euo pipefail
. "$(dirname "${BASH_SOURCE[0]}")/../support/cli_test_setup.sh"
make_log=$4
veh=$src/data/vehicles/gsxr1000.toml
imu=$src/data/sensors/imu.toml

"$moto" design --vehicle "$veh" --speed-kph 80 --sensors "$imu" --weights "$src/data/weights/imu_aug.toml" \
  --augmentation "$src/data/augmentation/imu_aug.toml" --out "$work/aug.json" > "$work/design.txt"
grep -q "moto estimate calibrates from a logged standstill record with --standstill FILE" "$work/design.txt" ||
  fail "design note: $(cat "$work/design.txt")"
"$make_log" --scenario "$src/scenarios/straight_80kph.toml" --sensors "$imu" --duration 10 --rate-hz 200 \
  --noise-seed 20261217 --standstill "$work/still.csv" --out "$work/log.csv" --truth "$work/truth.csv" 2> /dev/null
[ "$(wc -l < "$work/still.csv")" -eq 2001 ] || fail "standstill record rows: $(wc -l < "$work/still.csv")"

gain=$work/aug.json
est() {  # est NAME [options...]: estimate with $gain on the noisy log with --truth
  local name=$1
  shift
  "$moto" estimate --vehicle "$veh" --observer "$gain" --log "$work/log.csv" --truth "$work/truth.csv" \
    --no-figure --out "$work/$name.csv" "$@"
}
est plain > "$work/plain.txt"
est plain_json --json > "$work/plain.json"
est cal --standstill "$work/still.csv" > "$work/cal.txt"
est cal_json --standstill "$work/still.csv" --json > "$work/cal.json"
est cal2 --standstill "$work/still.csv" > /dev/null
est plain2 > /dev/null
# (the metrics name their estimate file, the one line allowed to differ)
cmp -s "$work/cal.csv" "$work/cal2.csv" &&
  cmp -s <(grep -v '"estimate": ' "$work/cal.metrics.json") <(grep -v '"estimate": ' "$work/cal2.metrics.json") ||
  fail "calibrated run not deterministic"
cmp -s "$work/plain.csv" "$work/plain2.csv" || fail "uncalibrated run not deterministic"
! cmp -s "$work/plain.csv" "$work/cal.csv" || fail "the calibration changed nothing"
grep -q "^standstill calibration: gyro biases from a 10 s standstill record .*still.csv (2000 samples at 200 Hz): gyro_bias_x .* rad/s (prior std 0.000193[0-9]*), gyro_bias_z .* rad/s (prior std 0.000193[0-9]*)$" "$work/cal.txt" ||
  fail "summary: $(cat "$work/cal.txt")"
grep -q "^- standstill calibration: gyro biases from a 10 s standstill record" "$work/cal.report.md" || fail "report lacks the calibration"
! grep -q "standstill calibration" "$work/plain.report.md" "$work/plain.txt" && ! grep -q "standstill_calibration" "$work/plain.json" || fail "the uncalibrated run names a calibration"

# Expected fall of the static lean error (sec. 11.9): the yaw-gyro bias b_z = 0.0015 rad/s of imu.toml
# reads as a turn of lean v b_z / g = 22.22 * 0.0015 / 9.81 = 3.40e-3 rad = 0.195 deg at 80 km/h
# (k v b_z / g with the gyroscopic share k in [1.0, 1.03], sec. 11.8); the calibration takes it to its own
# error, the mean's N / sqrt(T) = 6.3e-5 rad/s, a lean of 0.0082 deg at one sigma. Bounds: the fall
# within [1.0 * 0.195 - 4 sigma - 0.01, 1.03 * 0.195 + 4 sigma + 0.01] deg (0.01 deg the tie margin of
# standstill_calibration_test), and |calibrated| < |uncalibrated|.
cat > "$work/check_fall.py" <<'PY'
import json, math, sys
plain = json.load(open(sys.argv[1]))["states"]["phi"]["static_error"]
cal = json.load(open(sys.argv[2]))["states"]["phi"]["static_error"]
v, g, bz, N, T = 80 / 3.6, 9.81, 0.0015, 2e-4, 10.0
lean = math.degrees(v * bz / g)
sigma = math.degrees(v * N / math.sqrt(T) / g)
fall = abs(plain) - abs(cal)
lo, hi = 1.0 * lean - 4 * sigma - 0.01, 1.03 * lean + 4 * sigma + 0.01
print("phi static error: uncalibrated %.4f deg, calibrated %.4f deg, fall %.4f deg (v b_z / g = %.4f, allowed %.4f..%.4f)"
      % (plain, cal, fall, lean, lo, hi))
if not abs(cal) < abs(plain):
    sys.exit("FAIL: the calibrated lean error is not smaller")
if not lo <= fall <= hi:
    sys.exit("FAIL: the fall of the lean error is outside its bounds")
PY
python3 "$work/check_fall.py" "$work/plain.metrics.json" "$work/cal.metrics.json"
python3 - "$work/cal.json" <<'PY'
import json, math, sys
j = json.load(open(sys.argv[1]))
N, T = 2e-4, 10.0
c = j["standstill_calibration"]
# T = n / f_s, f_s = 1 / the median of the logged periods (17-digit times: ~1e-14 relative from 10 s)
if abs(c["duration_s"] - 10.0) > 1e-9 or c["samples"] != 2000 or [s["name"] for s in c["states"]] != ["gyro_bias_x", "gyro_bias_z"]:
    sys.exit("FAIL: --json calibration: %r" % c)
prior = math.sqrt(N * N / T + 1e-8 * T / 3)  # sqrt(N^2 / T + q T / 3), imu_aug.toml's q
for s, b in zip(c["states"], (0.002, 0.0015)):  # imu.toml's w_x, w_z biases: the means within 5 N / sqrt(T)
    if abs(s["prior_std"] - prior) > 1e-9 * prior or abs(s["mean"] - b) > 5 * N / math.sqrt(T):
        sys.exit("FAIL: --json state %r (prior %g, bias %g)" % (s, prior, b))
PY

# The steady discrete gain (imu_aug.toml without prior_std, a scratch copy): the means start the states,
# there is no prior to set (the summary says so, --json has no prior_std); the fall has the same bounds.
grep -v -e '^prior_std' -e '^\[calibration\]' -e '^standstill_s' "$src/data/augmentation/imu_aug.toml" > "$work/steady.toml"
"$moto" design --vehicle "$veh" --speed-kph 80 --sensors "$imu" --weights "$src/data/weights/imu_aug.toml" \
  --augmentation "$work/steady.toml" --out "$work/steady.json" > /dev/null
gain=$work/steady.json
est steady_plain > /dev/null
est steady_cal --standstill "$work/still.csv" > "$work/steady_cal.txt"
est steady_json --standstill "$work/still.csv" --json > "$work/steady_cal.json"
grep -q "gyro_bias_z [0-9.e-]* rad/s; the steady gain has no prior, so only the means start the states$" "$work/steady_cal.txt" ||
  fail "steady summary: $(cat "$work/steady_cal.txt")"
grep -q '"mean"' "$work/steady_cal.json" && ! grep -q '"prior_std"' "$work/steady_cal.json" || fail "steady --json: $(cat "$work/steady_cal.json")"
python3 "$work/check_fall.py" "$work/steady_plain.metrics.json" "$work/steady_cal.metrics.json"

refused() {  # refused NAME REGEX [options...]: exit 2, one stderr line matching REGEX, no output file
  local name=$1 regex=$2
  shift 2
  rc=0
  "$moto" estimate --vehicle "$veh" --out "$work/$name.csv" "$@" > "$work/$name.out" 2> "$work/$name.err" || rc=$?
  [ "$rc" -eq 2 ] || fail "$name: exit $rc: $(cat "$work/$name.err")"
  [ "$(wc -l < "$work/$name.err")" -eq 1 ] && grep -Eq "^moto estimate: $regex" "$work/$name.err" || fail "$name: $(cat "$work/$name.err")"
  ! ls "$work/$name".* 2> /dev/null | grep -qv "\.\(out\|err\)$" || fail "$name: wrote $(ls "$work/$name".*)"
}
refused plain_gain "--standstill: observer: .* is not an augmented gains JSON" \
  --observer "$src/data/logs/example_gain_80kph_imu.json" --log "$work/log.csv" --standstill "$work/still.csv"
awk 'NR == 1 || NR % 2 == 0' "$work/log.csv" > "$work/log_10ms.csv"
refused off_grid "--standstill: log: the log is not on the design's sample grid" \
  --observer "$work/aug.json" --log "$work/log_10ms.csv" --standstill "$work/still.csv"
awk -F, -v OFS=, 'NR == 1000 { $7 = "nan" } { print }' "$work/still.csv" > "$work/still_nan.csv"
refused nan "[^:]*still_nan.csv: " --observer "$work/aug.json" --log "$work/log.csv" --standstill "$work/still_nan.csv"
head -n 101 "$work/still.csv" > "$work/still_short.csv"
refused short "[^:]*still_short.csv: time \[s\]: 100 samples over 0.5 s; allowed: at least 201 samples" \
  --observer "$work/aug.json" --log "$work/log.csv" --standstill "$work/still_short.csv"
awk -F, -v OFS=, 'NR > 1 { $9 = $9 + 1.0 } { print }' "$work/still.csv" > "$work/still_rolling.csv"
refused rolling "[^:]*still_rolling.csv: wheel_speed_rear \[rad/s\]: mean .* the wheel turns" \
  --observer "$work/aug.json" --log "$work/log.csv" --standstill "$work/still_rolling.csv"
awk -F, -v OFS=, 'NR == 500 { $1 = $1 + 0.002 } { print }' "$work/still.csv" > "$work/still_jitter.csv"
refused jitter "[^:]*still_jitter.csv: row 500, column 'time': .*; the standstill record's times must be uniform \(--resample-hz applies to --log only\)$" \
  --observer "$work/aug.json" --log "$work/log.csv" --standstill "$work/still_jitter.csv"
refused empty "--standstill: empty file name; allowed: a standstill record CSV$" \
  --observer "$work/aug.json" --log "$work/log.csv" --standstill ""
echo "cli_estimate_standstill_test: ok"
