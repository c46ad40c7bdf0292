#!/usr/bin/env bash
# ctest: `moto estimate` on real-log shapes (README, "Offline estimation"), each happy path and a
# refusal. Every refusal: exit 2, one line on stderr naming the file or option, and no output file.
#  1. moto design writes vehicle_hash into the gains, schedule and augmented JSON;
#  2. gain schedule: estimated with --initial-speed-kph, refused without it;
#  3. unmeasured input: a log without tau runs with --unmeasured-inputs tau (report names the
#     degraded states), is refused without it (the message names the option);
#  4. units: w_z in deg/s is converted; an unknown unit is refused listing the allowed ones;
#  5. jitter: refused naming --resample-hz, accepted with --resample-hz 200;
#  6. vehicle check: other parameters under the same name refused; same parameters under another
#     name warned; a gain without hash warned;
#  7. --truth: EST.metrics.json (display units) and EST.errors.png;
#  8. moto simulate --sensors without --scenario is refused.
# Usage: cli_estimate_test.sh <moto> <source root> <work dir>
set -euo pipefail
. "$(dirname "${BASH_SOURCE[0]}")/../support/cli_test_setup.sh"
veh=$src/data/vehicles/gsxr1000.toml
imu=$src/data/sensors/imu.toml
log=$src/data/logs/example_straight_80kph_imu.csv
truth=$src/data/logs/example_straight_80kph_imu_truth.csv

# refused <tag> <text expected in the one stderr line> <moto args...>: exit 2, one line, no $work/<tag>.*
refused() {
  local tag=$1 expect=$2
  shift 2
  local rc=0
  "$moto" "$@" > /dev/null 2> "$work/$tag.err" || rc=$?
  [ "$rc" -eq 2 ] || fail "$tag: exit $rc ($(cat "$work/$tag.err"))"
  [ "$(wc -l < "$work/$tag.err")" -eq 1 ] || fail "$tag: not one line: $(cat "$work/$tag.err")"
  grep -qF -- "$expect" "$work/$tag.err" || fail "$tag: '$expect' not in: $(cat "$work/$tag.err")"
  # outputs are $tag.csv, $tag.report.md, ... and their temporaries; inputs of a case end in .log
  ! ls "$work/$tag".* 2> /dev/null | grep -Ev "\.(err|log)$" | grep -q . || fail "$tag: output left: $(ls "$work/$tag".*)"
}
# col_edit <in> <out> <python expression on (header, rows)>: rewrite a CSV
col_edit() {
  python3 - "$1" "$2" "$3" <<'PY'
import sys
lines = open(sys.argv[1]).read().splitlines()
header, rows = lines[0].split(","), [l.split(",") for l in lines[1:]]
exec(sys.argv[3])
open(sys.argv[2], "w").write("\n".join([",".join(header)] + [",".join(r) for r in rows]) + "\n")
PY
}

# 1. hashes
"$moto" design --vehicle "$veh" --speed-kph 80 --sensors "$imu" --out "$work/gain.json" \
  --schedule-kph 60,80,100 --schedule-out "$work/schedule.json" > /dev/null
"$moto" design --vehicle "$veh" --speed-kph 80 --sensors "$imu" --augmentation "$src/data/augmentation/imu_aug.toml" \
  --out "$work/aug.json" > /dev/null
for f in gain schedule aug; do
  grep -Eq '"vehicle_hash": "crc64-xz:[0-9a-f]{16}"' "$work/$f.json" || fail "$f.json has no vehicle_hash"
done

# 2. schedule
"$moto" estimate --vehicle "$veh" --observer "$work/schedule.json" --log "$log" --initial-speed-kph 80 \
  --out "$work/sched.csv" > "$work/sched.txt"
grep -q "gain schedule 60..100 km/h (3 designs)" "$work/sched.txt" || fail "schedule: $(cat "$work/sched.txt")"
[ "$(wc -l < "$work/sched.csv")" -eq "$(wc -l < "$log")" ] || fail "schedule: rows"
refused sched_nospeed "--initial-speed-kph: required with a gain schedule" \
  estimate --vehicle "$veh" --observer "$work/schedule.json" --log "$log" --out "$work/sched_nospeed.csv"

# 3. unmeasured input
col_edit "$log" "$work/no_tau.log" 'c = header.index("tau [N m]"); header.pop(c); [r.pop(c) for r in rows]'
"$moto" estimate --vehicle "$veh" --observer "$work/gain.json" --log "$work/no_tau.log" --unmeasured-inputs tau \
  --out "$work/unm.csv" > /dev/null
grep -q "^### tau$" "$work/unm.report.md" || fail "report: no tau section"
grep -q "^- degraded states: .*F_fy" "$work/unm.report.md" || fail "report: $(grep degraded "$work/unm.report.md")"
grep -q "^- unmeasured inputs (held at u\*): tau$" "$work/unm.report.md" || fail "report: unmeasured line"
refused unm_undeclared "column 'tau': missing; allowed: a \`tau [N m]\` column, or the input declared unmeasured (moto estimate --unmeasured-inputs tau" \
  estimate --vehicle "$veh" --observer "$work/gain.json" --log "$work/no_tau.log" --out "$work/unm_undeclared.csv"
refused unm_bad "--unmeasured-inputs: 'steer' is not an input; allowed: tau, tau_D, tau_Bf, tau_Br" \
  estimate --vehicle "$veh" --observer "$work/gain.json" --log "$log" --unmeasured-inputs steer --out "$work/unm_bad.csv"

# 4. units
col_edit "$log" "$work/deg.log" '
import math
c = header.index("w_z [rad/s]"); header[c] = "w_z [deg/s]"
for r in rows: r[c] = repr(float(r[c]) * 180.0 / math.pi)'
"$moto" estimate --vehicle "$veh" --observer "$work/gain.json" --log "$work/deg.log" --out "$work/deg.csv" > /dev/null
grep -qF "unit converted: w_z [deg/s] -> [rad/s]" "$work/deg.report.md" || fail "units: report"
col_edit "$log" "$work/furlong.log" 'header[header.index("w_z [rad/s]")] = "w_z [rpm]"'
refused units_bad "column 'w_z': unit [rpm] in the header is unknown; allowed: [rad/s], [deg/s]" \
  estimate --vehicle "$veh" --observer "$work/gain.json" --log "$work/furlong.log" --out "$work/units_bad.csv"

# 5. jitter: every 7th sample 1.5 % late (bound 1 %)
col_edit "$log" "$work/jitter.log" '
for k, r in enumerate(rows):
    if k % 7 == 3: r[0] = repr(float(r[0]) + 0.015 * 0.005)'
refused jitter "resample the log to a uniform rate (moto estimate --resample-hz R)" \
  estimate --vehicle "$veh" --observer "$work/gain.json" --log "$work/jitter.log" --out "$work/jitter.csv"
"$moto" estimate --vehicle "$veh" --observer "$work/gain.json" --log "$work/jitter.log" --resample-hz 200 \
  --out "$work/resampled.csv" > "$work/resampled.txt"
grep -q "resampled onto 200 Hz (501 samples)" "$work/resampled.report.md" || fail "resample: report"
grep -q "discrete current-estimate observer" "$work/resampled.txt" || fail "resample: not on the discrete gain's grid"

# 6. vehicle check
sed 's/^mass = 257.06 /mass = 400.0 /' "$veh" > "$work/heavy_vehicle.toml"
grep -q "^mass = 400.0 " "$work/heavy_vehicle.toml" || fail "heavy.toml not edited"
refused heavy "vehicle_hash: the gain was designed on vehicle parameters crc64-xz:" \
  estimate --vehicle "$work/heavy_vehicle.toml" --observer "$work/gain.json" --log "$log" --out "$work/heavy.csv"
grep -qF "$work/gain.json: " "$work/heavy.err" && grep -qF "but $work/heavy_vehicle.toml has crc64-xz:" "$work/heavy.err" ||
  fail "heavy: message names both files: $(cat "$work/heavy.err")"
sed 's/^name = .*/name = "renamed copy"/' "$veh" > "$work/renamed.toml"
"$moto" estimate --vehicle "$work/renamed.toml" --observer "$work/gain.json" --log "$log" --out "$work/renamed.csv" \
  > /dev/null 2> "$work/renamed.txt"
grep -q "warning: .*the parameters are the same" "$work/renamed.txt" || fail "renamed: $(cat "$work/renamed.txt")"
# A gains file written before vehicle_hash existed: the shipped example without that key.
python3 -c 'import json, sys; g = json.load(open(sys.argv[1])); del g["vehicle_hash"]; json.dump(g, open(sys.argv[2], "w"))' \
  "$src/data/logs/example_gain_80kph_imu.json" "$work/old_gain.json" || fail "old gain not written"
"$moto" estimate --vehicle "$veh" --observer "$work/old_gain.json" --log "$log" \
  --out "$work/old.csv" > /dev/null 2> "$work/old.txt" || fail "old gain refused"
grep -q "warning: .*no vehicle_hash" "$work/old.txt" || fail "old gain: no warning: $(cat "$work/old.txt")"
# The shipped example carries the hash: the README's command runs without a warning.
"$moto" estimate --vehicle "$veh" --observer "$src/data/logs/example_gain_80kph_imu.json" --log "$log" \
  --out "$work/example.csv" > /dev/null 2> "$work/example.txt" || fail "shipped example gain refused"
! grep -q "warning" "$work/example.txt" || fail "shipped example gain warns: $(cat "$work/example.txt")"

# 7. truth
figure=""
command -v gnuplot > /dev/null || figure="--no-figure"
"$moto" estimate --vehicle "$veh" --observer "$work/gain.json" --log "$log" --truth "$truth" $figure \
  --out "$work/truth.csv" > /dev/null
python3 - "$work/truth.metrics.json" <<'PY' || fail "metrics JSON"
import json, sys
j = json.load(open(sys.argv[1]))
s = j["states"]
assert j["format"] == "moto.estimate_metrics" and j["final_window_s"] == 1.0, j
assert s["phi"]["unit"] == "deg" and s["v_x"]["unit"] == "km/h" and s["F_fy"]["unit"] == "N", s["phi"]
assert s["v_x"]["rmse"] == s["v_x"]["rmse_si"] * 3.6 and s["v_x"]["rmse"] > 0
assert s["v_y"]["unit"] == "m/s" and s["v_y"]["rmse"] == s["v_y"]["rmse_si"], s["v_y"]
PY
[ -n "$figure" ] || [ -s "$work/truth.errors.png" ] || fail "no error figure"
head -100 "$truth" > "$work/short_truth.log"
refused truth_short "short_truth.log: column 'time': covers 0 .. 0.49 s, but the estimate has t = 0.495 s" \
  estimate --vehicle "$veh" --observer "$work/gain.json" --log "$log" --truth "$work/short_truth.log" --out "$work/truth_short.csv"

# 8. simulate
refused sim "--sensors/--noise: the synthetic sensor log is written for --scenario runs" \
  simulate --vehicle "$veh" --sensors "$imu" --out "$work/sim.csv"
echo "cli_estimate_test: ok"
