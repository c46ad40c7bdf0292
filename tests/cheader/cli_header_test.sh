#!/usr/bin/env bash
# ctest: the C headers `moto design` writes (docs/observer.md sec. 7) compile as C99 with -pedantic
# -Werror and hold the equilibrium as an exact fixed point (z = 0, du = 0, dy = 0 give z = 0 bit
# for bit, and at a grid speed the blend weights are exactly 0 and 1):
#  1. --header and --schedule-kph 50,80,100 --schedule-header: the 14-state fixed and scheduled
#     headers (MOTO_OBS_NZ 14; MOTO_SCHED_NS 3);
#  2. --augmentation imu_aug.toml with both: the augmented headers (20 states, NA 6), with the note
#     that the prior_std start (and, for imu_aug_adaptive.toml, the adaptation) is not in the header;
#     imu_aug.toml without prior_std (the steady gain with the calibration): the calibration note alone;
#  3. --schedule-header without --schedule-kph is refused (exit 2, one line, nothing written).
# The step arithmetic itself is checked against the C++ runtimes by cheader_step_test.
# Usage: cli_header_test.sh <moto> <source root> <work dir> <C compiler>
set -euo pipefail
. "$(dirname "${BASH_SOURCE[0]}")/../support/cli_test_setup.sh"
cc=$4
common=(design --vehicle "$src/data/vehicles/gsxr1000.toml" --speed-kph 80 --sensors "$src/data/sensors/imu.toml"
        --weights "$src/data/weights/default.toml" --schedule-kph 50,80,100)

"$moto" "${common[@]}" --out "$work/g.json" --header "$work/g.h" --schedule-header "$work/s.h" > /dev/null
"$moto" "${common[@]}" --augmentation "$src/data/augmentation/imu_aug.toml" --out "$work/a.json" \
  --header "$work/a.h" --schedule-header "$work/as.h" > /dev/null
for want in "g.h:#define MOTO_OBS_NZ 14" "s.h:#define MOTO_SCHED_NS 3" "s.h:#define MOTO_SCHED_NZ 14" \
            "a.h:#define MOTO_OBS_NZ 20" "a.h:#define MOTO_OBS_NA 6" "as.h:#define MOTO_SCHED_NZ 20" \
            "g.h: \* Memory: constant arrays" "as.h: \* Cost per step"; do
  grep -q "${want#*:}" "$work/${want%%:*}" || fail "${want%%:*} lacks '${want#*:}'"
done
# The header's note on what it cannot carry (c_header_emit.cpp, steady_gain_note): imu_aug.toml's
# prior_std (the time-varying start), and with the opt-in imu_aug_adaptive.toml its adaptation too.
grep -q "Steady gain L only: the time-varying (Riccati) start from the augmentation's prior_std .* is not representable" \
  "$work/a.h" || fail "a.h lacks the prior_std note"
! grep -q "adaptive process-noise" "$work/a.h" || fail "a.h names an adaptation imu_aug.toml does not have"
# imu_aug.toml's [calibration] (docs/observer.md sec. 11.9) is named as not in the header; the opt-in file has none.
grep -q "Nor is the standstill gyro calibration" "$work/a.h" || fail "a.h lacks the calibration note"
"$moto" "${common[@]}" --augmentation "$src/data/augmentation/imu_aug_adaptive.toml" --out "$work/ad.json" \
  --header "$work/ad.h" --schedule-header "$work/ads.h" > /dev/null
grep -q "prior_std (docs/observer.md sec. 11.1) and its adaptive process-noise scale (sec. 11.2) are not representable" \
  "$work/ad.h" || fail "ad.h lacks the adaptation note"
! grep -q "standstill gyro calibration" "$work/ad.h" || fail "ad.h names a calibration imu_aug_adaptive.toml does not have"
# The steady gain with the calibration (imu_aug.toml without prior_std, docs/observer.md sec. 11.12): the
# header carries no prior_std note, and says the calling code starts the gyro-bias entries of z itself.
grep -v '^prior_std' "$src/data/augmentation/imu_aug.toml" > "$work/steady_cal.toml"
"$moto" "${common[@]}" --augmentation "$work/steady_cal.toml" --out "$work/sc.json" --header "$work/sc.h" \
  --schedule-header "$work/scs.h" > "$work/sc.txt"
! grep -q "Steady gain L only" "$work/sc.h" || fail "sc.h names a prior_std steady_cal.toml does not have"
grep -q "The standstill gyro calibration (\[calibration\], sec. 11.9, 11.12) is not in this header" "$work/sc.h" ||
  fail "sc.h lacks the calibration note"
grep -q "mean of the gyro channels over 10 s" "$work/sc.h" || fail "sc.h lacks the calibration's standstill time"
grep -q "starts the gyro biases at 0$" "$work/sc.txt" || fail "the design summary names a prior_std: $(cat "$work/sc.txt")"

# Fixed form: prior X* (z = 0), u = U_STAR, y = Y_STAR for 10 samples: X_hat == X_STAR exactly.
cat > "$work/fixed.c" <<'C'
#include <stdio.h>
#include HEADER
int main(void) {
  double z[MOTO_OBS_NZ] = {0}, X_hat[MOTO_OBS_NX];
  int k, i;
  MOTO_OBS_start(z, MOTO_OBS_U_STAR, MOTO_OBS_Y_STAR, X_hat);
  for (k = 1; k < 10; ++k) MOTO_OBS_step(z, MOTO_OBS_U_STAR, MOTO_OBS_U_STAR, MOTO_OBS_Y_STAR, X_hat);
  for (i = 0; i < MOTO_OBS_NX; ++i)
    if (X_hat[i] != MOTO_OBS_X_STAR[i]) return printf("state %d moved\n", i), 1;
  return 0;
}
C
# Scheduled form: prior X* of the 80 km/h grid point, its u*, y*: xs stays there, speed 80 km/h.
cat > "$work/sched.c" <<'C'
#include <stdio.h>
#include HEADER
int main(void) {
  double xs[MOTO_SCHED_NZ] = {0}, v;
  int k, i;
  for (i = 0; i < MOTO_SCHED_NX; ++i) xs[i] = MOTO_SCHED_X_STAR[1][i];
  v = MOTO_SCHED_start(xs, MOTO_SCHED_U_STAR[1], MOTO_SCHED_Y_STAR[1]);
  for (k = 1; k < 10; ++k) v = MOTO_SCHED_step(xs, MOTO_SCHED_U_STAR[1], MOTO_SCHED_U_STAR[1], MOTO_SCHED_Y_STAR[1]);
  if (v != MOTO_SCHED_SPEEDS[1]) return printf("speed %.17g\n", v), 1;
  for (i = 0; i < MOTO_SCHED_NZ; ++i)
    if (xs[i] != (i < MOTO_SCHED_NX ? MOTO_SCHED_X_STAR[1][i] : 0.0)) return printf("state %d moved\n", i), 1;
  return 0;
}
C
for pair in fixed:g.h fixed:a.h sched:s.h sched:as.h; do
  prog=${pair%%:*} h=${pair#*:}
  "$cc" -std=c99 -pedantic -Wall -Wextra -Werror -O2 "-DHEADER=\"$work/$h\"" "$work/$prog.c" -o "$work/$prog.bin" ||
    fail "$h does not compile as C99"
  "$work/$prog.bin" || fail "$h: the equilibrium is not a fixed point"
done

rc=0
"$moto" design --vehicle "$src/data/vehicles/gsxr1000.toml" --speed-kph 80 --sensors "$src/data/sensors/imu.toml" \
  --out "$work/refused.json" --schedule-header "$work/refused.h" 2> "$work/err.txt" || rc=$?
[ "$rc" -eq 2 ] || fail "exit $rc for --schedule-header without --schedule-kph"
[ "$(wc -l < "$work/err.txt")" -eq 1 ] && grep -q "^moto design: --schedule-out and --schedule-header need" "$work/err.txt" ||
  fail "refusal: $(cat "$work/err.txt")"
[ ! -e "$work/refused.json" ] && [ ! -e "$work/refused.h" ] || fail "a refused design wrote a file"
echo "cli_header_test: ok"
