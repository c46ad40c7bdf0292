#!/usr/bin/env bash
# ctest: `moto observability --augmentation FILE` (docs/observer.md sec. 4 and 11), the report of the
# augmented pair after the base one, in text and with --json, on the facts of
# tests/estimator/observer/augmentation_test.cpp:
#  1. paper set, random-walk resistances per axle and the roll- and yaw-gyro biases
#     (tests/bridge/data/paper_aug_random_walk.toml) at 50, 80, 100 km/h: both resistances NOT
#     detectable, the biases observable, the pair not detectable, while the base pair without its
#     decoupled states is detectable (so a report of the base pair in their place fails here);
#     the random-walk total resistance: the pair not detectable, no disturbance named (share < 1 %);
#  2. imu set, data/augmentation/imu_aug.toml (resistances per axle, w_x, w_z, f_y, f_x biases) at 30,
#     50, 80, 100, 130 km/h: every disturbance observable and detectable, the pair detectable;
#  3. paper set, the resistances Gauss-Markov (tests/bridge/data/paper_aug_gauss_markov.toml): their
#     stable own modes are unobservable, yet detectable, and so is the pair (a random walk's eigenvalue
#     0 needs observability, a Gauss-Markov state only detectability);
#  4. the JSON: the augmentation object's keys, each disturbance's keys, the Gramian object's keys as
#     the base report's, one weakest-direction entry per augmented state; the base report's keys kept;
#  5. the base report is the one without --augmentation (the file has no rolling-resistance prior),
#     and --help names the option.
#  6. an unknown key refused (one line naming file, key and the keys allowed; exit 2). The other refusals
#     (a missing file, a kind without its channel): tests/bridge/CMakeLists.txt, rows observability_augmentation_*.
# Usage: cli_observability_augmented_test.sh <moto> <source root> <work dir>
set -euo pipefail
. "$(dirname "${BASH_SOURCE[0]}")/../support/cli_test_setup.sh"
veh=$src/data/vehicles/gsxr1000.toml
paper=$src/data/sensors/paper.toml
imu=$src/data/sensors/imu.toml
rw=$src/tests/bridge/data/paper_aug_random_walk.toml
gm=$src/tests/bridge/data/paper_aug_gauss_markov.toml
imu_aug=$src/data/augmentation/imu_aug.toml

obs() { "$moto" observability --vehicle "$veh" "$@"; }
# row NAME VERDICT FILE: the disturbance's row in the text report ends with VERDICT.
row() { grep -Eq "^  $1 .* $2\$" "$3" || fail "$3: no row '$1 ... $2': $(sed -n '/^augmented pair/,$p' "$3")"; }
line() { grep -qxF "$1" "$2" || fail "$2: no line '$1': $(sed -n '/^augmented pair/,$p' "$2")"; }

# JSON check: check_json FILE EXPECT (JSON text: per disturbance kind [not in_unobservable_mode, not
# in_undetectable_mode], the pair's detectable, the base pair's detectable_without_decoupled_states).
check_json() {
  python3 - "$1" "$2" <<'PY' || fail "JSON $1"
import json, sys
j = json.load(open(sys.argv[1]))
want = json.loads(sys.argv[2])
a = j["augmentation"]
keys = {"detectable", "unobservable_disturbances", "undetectable_disturbances", "unobservable_states", "decoupled_states",
        "decoupled_state_names", "gramian_lambda_min", "disturbance_information", "gramian", "disturbances",
        "name", "file", "states", "resistance_prior_acts"}
assert set(a) == keys, sorted(set(a) ^ keys)
assert set(a["gramian"]) == set(j["gramian"]), (sorted(a["gramian"]), sorted(j["gramian"]))
assert len(a["gramian"]["weakest_direction_scaled"]) == a["states"] == 14 + len(a["disturbances"])
assert a["gramian"]["lambda_min"] == a["gramian_lambda_min"]
for k in ("modes", "unobservable_states", "decoupled_states", "detectable", "gramian", "sensor_set",
          "reference_slowest_pole"):
    assert k in j, k
assert a["decoupled_state_names"] == ["psi"] and a["decoupled_states"] == [0], a["decoupled_states"]
dkeys = {"kind", "unit", "process", "time_constant", "eigenvalue", "in_unobservable_mode", "in_undetectable_mode",
         "information"}
got = {}
for d in a["disturbances"]:
    assert set(d) == dkeys, sorted(set(d) ^ dkeys)
    assert d["process"] == ("random_walk" if d["time_constant"] == 0 else "gauss_markov"), d
    assert d["eigenvalue"] == (0.0 if d["time_constant"] == 0 else -1.0 / d["time_constant"]), d
    got[d["kind"]] = [not d["in_unobservable_mode"], not d["in_undetectable_mode"]]
assert got == want["states"], (got, want["states"])
assert a["undetectable_disturbances"] == [k for k, v in want["states"].items() if not v[1]], a["undetectable_disturbances"]
assert a["unobservable_disturbances"] == [k for k, v in want["states"].items() if not v[0]], a["unobservable_disturbances"]
assert a["detectable"] == want["detectable"], a["detectable"]
assert j["detectable_without_decoupled_states"] == want["base_detectable"], j["detectable_without_decoupled_states"]
PY
}

# 1. Paper set: the resistances are not detectable.
for kph in 50 80 100; do
  t=$work/paper_rw_$kph.txt
  obs --speed-kph $kph --sensors "$paper" --augmentation "$rw" > "$t"
  row resistance_front "NOT DETECTABLE" "$t"
  row resistance_rear "NOT DETECTABLE" "$t"
  row gyro_bias_x observable "$t"
  row gyro_bias_z observable "$t"
  line "undetectable disturbances        resistance_front, resistance_rear" "$t"
  line "detectable (augmented pair)      no" "$t"
  obs --speed-kph $kph --sensors "$paper" --augmentation "$rw" --json > "$work/paper_rw_$kph.json"
  check_json "$work/paper_rw_$kph.json" '{"states": {"resistance_front": [false, false], "resistance_rear": [false, false],
    "gyro_bias_x": [true, true], "gyro_bias_z": [true, true]}, "detectable": false, "base_detectable": true}'
done

# 1b. The random-walk total resistance: the pair is not detectable, but its unobservable direction carries
# < 1 % on the resistance (analyze_augmented's share rule): the report names no disturbance, says so,
# and lists the direction's states (the wheel speeds and v_x, the resistance-for-speed family).
printf '[augmentation]\nversion = 1\nname = "total"\n[[disturbance]]\nkind = "resistance_total"\nprocess_weight = 10.0\n' \
  > "$work/total_rw.toml"
t=$work/paper_total_rw.txt
obs --speed-kph 80 --sensors "$paper" --augmentation "$work/total_rw.toml" > "$t"
row resistance_total "not named \(share < 1 %\)" "$t"
line "undetectable disturbances        none" "$t"
line "detectable (augmented pair)      no" "$t"
grep -Eq "^unobservable states +.*v_x" "$t" || fail "$t: unobservable states lack v_x"

# 2. IMU set with imu_aug.toml: per-axle resistances and the chosen biases are detectable.
for kph in 30 50 80 100 130; do
  t=$work/imu_aug_$kph.txt
  obs --speed-kph $kph --sensors "$imu" --augmentation "$imu_aug" > "$t"
  for k in resistance_front resistance_rear gyro_bias_x gyro_bias_z accel_bias_y accel_bias_x; do row $k observable "$t"; done
  line "undetectable disturbances        none" "$t"
  line "detectable (augmented pair)      yes" "$t"
  obs --speed-kph $kph --sensors "$imu" --augmentation "$imu_aug" --json > "$work/imu_aug_$kph.json"
  check_json "$work/imu_aug_$kph.json" '{"states": {"resistance_front": [true, true], "resistance_rear": [true, true],
    "gyro_bias_x": [true, true], "gyro_bias_z": [true, true], "accel_bias_y": [true, true], "accel_bias_x": [true, true]},
    "detectable": true, "base_detectable": true}'
done

# 3. Paper set, Gauss-Markov resistances: unobservable but detectable (stable own modes).
t=$work/paper_gm.txt
obs --speed-kph 80 --sensors "$paper" --augmentation "$gm" > "$t"
row resistance_front "unobservable, detectable \(stable mode\)" "$t"
row resistance_rear "unobservable, detectable \(stable mode\)" "$t"
line "undetectable disturbances        none" "$t"
line "detectable (augmented pair)      yes" "$t"
obs --speed-kph 80 --sensors "$paper" --augmentation "$gm" --json > "$work/paper_gm.json"
check_json "$work/paper_gm.json" '{"states": {"resistance_front": [false, true], "resistance_rear": [false, true]},
  "detectable": true, "base_detectable": true}'

# 5. The base report is unchanged by --augmentation; --help names the option.
obs --speed-kph 80 --sensors "$imu" > "$work/imu_plain.txt"
n=$(wc -l < "$work/imu_plain.txt")
head -n "$n" "$work/imu_aug_80.txt" | cmp -s - "$work/imu_plain.txt" ||
  fail "the base report differs with --augmentation: $(head -n "$n" "$work/imu_aug_80.txt" | diff - "$work/imu_plain.txt")"
"$moto" observability --help | grep -q -- "--augmentation" || fail "--help does not name --augmentation"
# 6. An unknown key: one line naming the file, the key and the keys allowed; exit 2, nothing on stdout.
sed 's/^name = "imu+aug"$/&\nbogus_key = 1/' "$imu_aug" > "$work/unknown_key.toml"
grep -q '^bogus_key = 1$' "$work/unknown_key.toml" || fail "the edit of imu_aug.toml did not apply"
rc=0
obs --speed-kph 80 --sensors "$imu" --augmentation "$work/unknown_key.toml" > "$work/uk.out" 2> "$work/uk.err" || rc=$?
[ "$rc" = 2 ] && [ ! -s "$work/uk.out" ] && [ "$(wc -l < "$work/uk.err")" = 1 ] || fail "unknown key: rc $rc, $(cat "$work/uk.err")"
grep -qxF "moto observability: $work/unknown_key.toml: augmentation.bogus_key: unknown key; allowed in [augmentation]: version, name" \
  "$work/uk.err" || fail "unknown key: $(cat "$work/uk.err")"
echo "cli_observability_augmented_test: ok"
