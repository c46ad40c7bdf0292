#!/usr/bin/env bash
# ctest: the rolling-resistance prior of data/augmentation/paper_aug.toml reaches the numbers `moto
# design --augmentation` writes (docs/observer.md sec. 11.7). The prior is the model's total rolling
# resistance f_r0, used only when the vehicle file gives none (both wheels' f_r = 0):
#  1. on the paper's data set (f_r = 0) the designed equilibrium's drive torque tau_D = u*[1] is higher
#     than that of the same file without its prior lines by R_r d0, d0 = f_r0 m g (the static loads'
#     sum), in the gains JSON (base.u_star), the C header (MOTO_OBS_U_STAR) and the scheduled header
#     (MOTO_SCHED_U_STAR, at each speed); the JSON is version 5 with augmentation.resistance_prior and
#     the headers carry the prior's note;
#  2. on a copy of that vehicle with f_r = 0.015 on both wheels the file's f_r wins: the shipped file
#     and the prior-free copy give the same JSON and headers byte for byte (version <= 4, no
#     resistance_prior, no note).
# Tolerance 1e-9 of R_r d0 (13.24 N m): the equilibrium solve's drive torque is the speed row's
# balance tau_D = R_r (D(v) + sum_k f_r,k F_kz) to round-off (1e-12 relative), and the prior changes
# nothing else in that row (v, hence D(v), is the design's; the loads' sum is m g).
# Usage: cli_augmentation_prior_test.sh <moto> <source root> <work dir>
set -euo pipefail
. "$(dirname "${BASH_SOURCE[0]}")/../support/cli_test_setup.sh"
veh=$src/data/vehicles/gsxr1000.toml
aug=$src/data/augmentation/paper_aug.toml
grep -v '^prior_rolling_resistance' "$aug" > "$work/paper_aug_no_prior.toml"
sed 's/^rolling_resistance = 0.0 /rolling_resistance = 0.015 /' "$veh" > "$work/gsxr1000_rolling.toml"
[ "$(grep -c '^rolling_resistance = 0.015 ' "$work/gsxr1000_rolling.toml")" -eq 2 ] || fail "vehicle copy: f_r not set on both wheels"
design() {  # design <vehicle> <augmentation> <tag>
  "$moto" design --vehicle "$1" --speed-kph 80 --sensors "$src/data/sensors/paper.toml" \
    --weights "$src/data/weights/default.toml" --augmentation "$2" --out "$work/$3.json" --header "$work/$3.h" \
    --schedule-kph 50,80,100 --schedule-header "$work/$3_sched.h" > /dev/null
}
design "$veh" "$aug" prior
design "$veh" "$work/paper_aug_no_prior.toml" none
design "$work/gsxr1000_rolling.toml" "$aug" rolling_prior
design "$work/gsxr1000_rolling.toml" "$work/paper_aug_no_prior.toml" rolling_none

python3 - "$work" "$veh" "$aug" <<'PY' || fail "drive torque with and without the prior"
import json, re, sys, tomllib
work, veh, aug = sys.argv[1:4]
v = tomllib.load(open(veh, "rb"))
a = tomllib.load(open(aug, "rb"))
f_r0 = a["disturbance"][0]["prior_rolling_resistance"]
m = sum(v[b]["mass"] for b in ("rear_body", "front_assembly", "front_wheel", "rear_wheel"))
d0 = f_r0 * m * v["environment"]["g"]                  # [N] the prior's resistance at the static loads
Rd0 = v["rear_wheel"]["radius"] * d0                   # [N m] 13.24
tol = 1e-9 * Rd0

def header(path, name):
    t = open(path).read()
    s = re.search(r"static const double " + name + r"\[[^=]*= \{(.*?)\};", t, re.S)
    assert s, path + ": no " + name
    body = re.sub(r"/\*.*?\*/", "", s.group(1), flags=re.S).replace("{", "").replace("}", "")
    return [float(x) for x in body.split(",") if x.strip()], t

def u(tag):
    j = json.load(open(f"{work}/{tag}.json"))
    h, ht = header(f"{work}/{tag}.h", "MOTO_OBS_U_STAR")
    s, st = header(f"{work}/{tag}_sched.h", "MOTO_SCHED_U_STAR")
    nu = len(j["base"]["u_star"])                      # the inputs, tau_D second (u*[1])
    return j, j["base"]["u_star"][1], h[1], s[1::nu], ht, st

jp, up, hp, sp, htp, stp = u("prior")
jn, un, hn, sn, htn, stn = u("none")
print(f"tau_D: prior {up!r}, none {un!r}, difference {up - un!r} N m, R_r d0 {Rd0!r}")
print(f"header: {hp!r} - {hn!r}; schedule: {sp} - {sn}")
assert jp["version"] == 5 and "resistance_prior" in jp["augmentation"], "prior: version 5 with resistance_prior"
assert jn["version"] <= 4 and "resistance_prior" not in jn["augmentation"], "none: no resistance_prior"
assert abs((up - un) - Rd0) < tol, f"gains JSON: {up - un} != {Rd0}"
assert abs((hp - hn) - Rd0) < tol + 1e-6 * abs(hp), f"header: {hp - hn} != {Rd0}"   # printed to its digits
assert len(sp) == 3 and all(abs((x - y) - Rd0) < tol + 1e-6 * abs(x) for x, y in zip(sp, sn)), "schedule header"
assert "Rolling-resistance prior f_r0" in htp and "Rolling-resistance prior f_r0" in stp, "prior: the headers' note"
assert "Rolling-resistance prior" not in htn and "Rolling-resistance prior" not in stn, "none: a note"
PY
# The vehicle file's own f_r wins: the shipped file designs exactly as the prior-free copy.
for ext in .json .h _sched.h; do
  cmp -s "$work/rolling_prior$ext" "$work/rolling_none$ext" || fail "vehicle with f_r: rolling_prior$ext differs from rolling_none$ext"
done
! grep -q "resistance_prior" "$work/rolling_prior.json" || fail "vehicle with f_r: the gains JSON names a prior"
! cmp -s "$work/rolling_prior.json" "$work/prior.json" || fail "the vehicle's f_r changed nothing"
echo "cli_augmentation_prior_test: passed"
