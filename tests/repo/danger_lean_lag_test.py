#!/usr/bin/env python3
"""Test of tools/danger_lean_lag.py (docs/danger_history.md, "The suspension's heave and the filters'
f_z") on a constructed moto danger output directory whose lags are known by hand (200 Hz, 3 s).

- fixture_roll: the plant rolls at a constant 60 deg/s from 0.5 s (phi = 60 deg/s (t - 0.5)), so
  |phi| <= 50 deg until 1.333 s; the ekf pass's lean is the plant's 30 ms late (phi_hat(t) =
  phi(t - 0.03)), so its lag is 0.030 s on every counted sample; the ukf pass's is 10 ms late but
  reads 1 rad of lean error on the samples it flags saturated (front at 1.100..1.140 s, rear at
  1.200..1.220 s: 9 + 5 = 14 samples, which must not be counted). The counted samples: t > 1 s and
  phi <= 50 deg (t <= 1.3333 s): 1.005..1.330 s, 66 samples; the ukf's 66 - 14 = 52.
- fixture_slow: the plant rolls at 30 deg/s (below 40 deg/s) with both passes 1 s late: no sample.
- fixture_short: truth.csv stops at 1.2 s (a fall) while monitor.csv runs on with a 1 rad error in
  ekf: only the common rows count (1.005..1.200 s at 60 deg/s, 40 samples, lag 0.020 s).

Expected pooled (the lag's sample values: 0.030 x 66 and 0.020 x 40 for ekf; 0.010 x 52 + 0.010 x 40
for ukf): ekf 106 samples, median 30.0 ms, 10 % 20.0 ms, 90 % 30.0 ms; ukf 92 samples, all 10.0 ms.
Bad input: a missing directory and a missing column exit 2 with one line.
"""
import argparse
import math
import os
import subprocess
import sys
import tempfile

D2R = math.pi / 180.0
COLS = ["phi", "saturated_f", "saturated_r"]


def write_run(root, name, t_end_truth, rate, ekf_delay, ukf_delay, sat_f=(), sat_r=(), ekf_extra=None):
    d = os.path.join(root, name)
    os.makedirs(d)
    n = 601  # 0..3 s at 200 Hz
    times = [k / 200.0 for k in range(n)]
    phi = lambda t: rate * D2R * max(0.0, t - 0.5)
    with open(os.path.join(d, "monitor.csv"), "w") as f:
        f.write("time [s]," + ",".join(f"{p}_{c} [-]" for p in ("ekf", "ukf") for c in COLS) + "\n")
        for k, t in enumerate(times):
            e = phi(t - ekf_delay) + (ekf_extra(t) if ekf_extra else 0.0)
            sf = 1.0 if k in sat_f else 0.0
            sr = 1.0 if k in sat_r else 0.0
            u = phi(t - ukf_delay) - (1.0 if (sf or sr) else 0.0)
            f.write(f"{t!r},{e!r},0,0,{u!r},{sf},{sr}\n")
    with open(os.path.join(d, "truth.csv"), "w") as f:
        f.write("time [s],phi [rad],phi_dot [rad/s]\n")
        for t in times:
            if t > t_end_truth + 1e-9:
                break
            f.write(f"{t!r},{phi(t)!r},{(rate * D2R if t > 0.5 else 0.0)!r}\n")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--root", required=True)
    a = ap.parse_args()
    tool = os.path.join(a.root, "tools", "danger_lean_lag.py")
    failures = []
    with tempfile.TemporaryDirectory() as tmp:
        write_run(tmp, "fixture_roll", 3.0, 60.0, 0.03, 0.01, sat_f=set(range(220, 229)), sat_r=set(range(240, 245)))
        write_run(tmp, "fixture_slow", 3.0, 30.0, 1.0, 1.0)
        write_run(tmp, "fixture_short", 1.2, 60.0, 0.02, 0.01, ekf_extra=lambda t: 1.0 if t > 1.2 + 1e-9 else 0.0)
        r = subprocess.run([sys.executable, tool, tmp, "--passes", "ekf,ukf", "--per-run"], capture_output=True, text=True)
        out = r.stdout
        want = [
            "fixture_roll ekf: 66 samples, median 30.0 ms, 10..90 % 30.0..30.0 ms",
            "fixture_roll ukf: 52 samples, median 10.0 ms, 10..90 % 10.0..10.0 ms",
            "fixture_slow ekf: 0 samples",
            "fixture_short ekf: 40 samples, median 20.0 ms, 10..90 % 20.0..20.0 ms",
            "ekf: 106 samples, median 30.0 ms, 10..90 % 20.0..30.0 ms over 3 runs",
            "ukf: 92 samples, median 10.0 ms, 10..90 % 10.0..10.0 ms over 3 runs",
        ]
        if r.returncode != 0:
            failures.append(f"exit {r.returncode}: {r.stderr.strip()}")
        for w in want:
            if w not in out.splitlines():
                failures.append(f"missing line: {w}")
        # Bad input: one line on stderr, exit 2.
        for args, frag in (([os.path.join(tmp, "absent")], "not a directory"),
                           ([tmp, "--passes", "lin"], "no column 'lin_phi'")):
            b = subprocess.run([sys.executable, tool] + args, capture_output=True, text=True)
            if b.returncode != 2 or frag not in b.stderr or len(b.stderr.strip().splitlines()) != 1:
                failures.append(f"bad input {args[-1]}: exit {b.returncode}, stderr {b.stderr.strip()!r}")
    if failures:
        print("danger_lean_lag_test FAILED:\n  " + "\n  ".join(failures) + "\n--- output:\n" + out)
        return 1
    print("danger_lean_lag_test: ok")
    return 0


if __name__ == "__main__":
    sys.exit(main())
