#!/usr/bin/env bash
# ctest: `moto modes` grid options and plot (docs/modes.md):
#  1. --speeds-kph 36:72:18 with two --vehicle files and --json: an array of two analyses, each on
#     the grid 10, 15, 20 m/s (36 / 3.6 etc., to 1e-12 m/s: one division by 3.6 each);
#  2. --speeds 10:20:5 (the SI form, unchanged): one object, the same eigenvalues as the first
#     vehicle of 1. (to 1e-9 of |lambda|: the grids agree to round-off);
#  3. --plot: PNG (8-byte signature) and SVG beside it, the SVG naming the tracked modes, both
#     vehicles and the marked stability boundary.
# Usage: cli_modes_test.sh <moto> <source root> <work dir>
set -euo pipefail
. "$(dirname "${BASH_SOURCE[0]}")/../support/cli_test_setup.sh"
a=$src/data/vehicles/gsxr1000.toml
b=$src/data/vehicles/gsxr1000_paper.toml

"$moto" modes --vehicle "$a" --vehicle "$b" --speeds-kph 36:72:18 --json --plot "$work/modes.png" > "$work/kph.json" \
  2> "$work/kph.err"
"$moto" modes --vehicle "$a" --speeds 10:20:5 --json > "$work/mps.json"
python3 - "$work/kph.json" "$work/mps.json" <<'PY' || fail "JSON check"
import json, sys
kph = json.load(open(sys.argv[1])); mps = json.load(open(sys.argv[2]))
assert isinstance(kph, list) and len(kph) == 2, "two vehicles: an array of two"
assert isinstance(mps, dict), "one vehicle: one object"
assert kph[0]["file"] != kph[1]["file"]
for r in kph:
    assert all(abs(v - w) < 1e-12 for v, w in zip(r["speeds"], [10.0, 15.0, 20.0])) and len(r["speeds"]) == 3, r["speeds"]
ma = {m["name"]: m["eigenvalues"] for m in mps["modes"]}
for m in kph[0]["modes"]:
    for (re1, im1), (re2, im2) in zip(m["eigenvalues"], ma[m["name"]]):
        mag = max(1.0, abs(complex(re2, im2)))
        assert abs(complex(re1 - re2, im1 - im2)) < 1e-9 * mag, (m["name"], re1, im1, re2, im2)
PY
head -c 8 "$work/modes.png" | od -An -tx1 | grep -q "89 50 4e 47 0d 0a 1a 0a" || fail "modes.png is not a PNG"
head -c 5 "$work/modes.svg" | grep -q "<?xml" || fail "modes.svg is not an SVG"
tail -c 20 "$work/modes.svg" | grep -q "</svg>" || fail "modes.svg is incomplete"
for word in capsize weave wobble gsxr1000_paper "unstable"; do
  grep -q "$word" "$work/modes.svg" || fail "modes.svg lacks '$word'"
done
grep -q "modes.svg" "$work/kph.err" || fail "stderr does not name the SVG: $(cat "$work/kph.err")"
echo "cli_modes_test: ok"
