#!/usr/bin/env bash
# ctest: round trip of a synthetic sensor log through `moto estimate` against the paper suite.
#  1. `moto paper --only straight_80kph --plant jourdain`: the suite's `imu` setting (IMU set with
#     noise and bias, gain schedule 30..130 km/h, linear scheduled observer) and its metrics.json;
#  2. `moto simulate --scenario scenarios/paper/straight_80kph.toml --engine jourdain --sensors imu
#     --noise`: DIR/sensors.csv and DIR/truth.csv (default seed = the suite's);
#  3. `moto design ... --rate-hz 0 --schedule-kph 30,...,130 --schedule-out`: the suite's schedule
#     (same vehicle, sensors, weights, grid, continuous);
#  4. `moto estimate --observer schedule --truth` with the suite's initial estimate (80 km/h) and
#     final window (3 s).
# Tolerance: none. The stream is the suite's sample for sample (same plant run, same measurement
# at (X_k, u_k), same noise generator, seed and order; the log's 17 significant digits and the
# schedule JSON's shortest round-trip doubles read back bit for bit), the observer and metric code
# are the same, so every static error, RMSE and peak must be equal as doubles.
# Usage: cli_estimate_roundtrip_test.sh <moto> <source root> <work dir>
set -euo pipefail
. "$(dirname "${BASH_SOURCE[0]}")/../support/cli_test_setup.sh"
cd "$src"  # moto paper finds scenarios/paper from the working directory

"$moto" paper --only straight_80kph --plant jourdain --no-figures --quiet --out "$work/paper" > /dev/null
"$moto" simulate --scenario scenarios/paper/straight_80kph.toml --engine jourdain --sensors data/sensors/imu.toml \
  --noise --out "$work/sim" 2> "$work/simulate.txt"
grep -q "sensor log of 'imu' (noise and bias, seed 20241010)" "$work/simulate.txt" || fail "simulate: $(cat "$work/simulate.txt")"
[ "$(head -1 "$work/sim/sensors.csv")" = "time [s],f_x [m/s^2],f_y [m/s^2],f_z [m/s^2],w_x [rad/s],w_y [rad/s],w_z [rad/s],wheel_speed_front [rad/s],wheel_speed_rear [rad/s],tau [N m],tau_D [N m],tau_Bf [N m],tau_Br [N m]" ] ||
  fail "sensor log header: $(head -1 "$work/sim/sensors.csv")"
"$moto" design --vehicle data/vehicles/gsxr1000.toml --speed-kph 80 --sensors data/sensors/imu.toml \
  --weights data/weights/default.toml --rate-hz 0 --out "$work/gain.json" \
  --schedule-kph 30,40,50,60,70,80,90,100,110,120,130 --schedule-out "$work/schedule.json" > /dev/null
"$moto" estimate --vehicle data/vehicles/gsxr1000.toml --observer "$work/schedule.json" --log "$work/sim/sensors.csv" \
  --truth "$work/sim/truth.csv" --initial-speed-kph 80 --final-window-s 3 --no-figure --out "$work/est.csv" > "$work/est.txt"
grep -q "gain schedule 30..130 km/h (11 designs)" "$work/est.txt" || fail "estimate: $(cat "$work/est.txt")"

python3 - "$work/est.metrics.json" "$work/paper/straight_80kph/jourdain/imu/metrics.json" <<'PY'
import json, sys
mine = json.load(open(sys.argv[1]))["states"]
suite = json.load(open(sys.argv[2]))["states"]
bad = [f"{s}.{k}: {mine[s][k + '_si']!r} != {suite[s][k]!r}"
       for s in suite for k in ("static_error", "rmse", "peak_error") if mine[s][k + "_si"] != suite[s][k]]
if bad:
    sys.exit("FAIL: estimate differs from the suite: " + "; ".join(bad))
print("phi static error %.6g deg, v_x %.6g km/h (equal to the suite's)" % (mine["phi"]["static_error"], mine["v_x"]["static_error"]))
PY
echo "cli_estimate_roundtrip_test: ok"
