#!/usr/bin/env python3
"""Lean lag of the danger passes in fast rolls (docs/danger_history.md, "The Kalman filters' lean lag in
fast rolls" and "The suspension's heave and the filters' f_z"), from a `moto danger` output directory.

Usage (from the repository root):

    python3 tools/danger_lean_lag.py <moto danger --out directory> [--runs a,b,...] [--passes ekf,ukf,imu]
        [--after-s 1.0] [--min-roll-rate-deg-s 40] [--max-lean-deg 50] [--per-run]

Per pass, the lag of a sample is -(phi_hat - phi) / phi_dot [s]: the pass's lean (monitor.csv's
`<pass>_phi`) behind the plant's (truth.csv's `phi`), over the plant's roll rate (`phi_dot`). It is
counted on the samples after --after-s with |phi_dot| >= --min-roll-rate-deg-s, |phi| <= --max-lean-deg
(the plant's) and neither of the pass's saturation flags (`<pass>_saturated_f`, `_r`) set: a fast roll
the pass reads unsaturated, where a lean that follows the plant's with a delay d gives a lag of d. The
two files are read up to the shorter one (truth.csv ends at the fall); their times must agree.
Prints, per pass, the samples counted over the runs and their median, 10 % and 90 % points [ms] (the
points interpolated linearly between order statistics). --runs: these run directories only
(default: every run directory that holds a monitor.csv). Standard library only. Bad input (a missing
directory, file or column, times that disagree, a bad option value) is one line and exit code 2.
"""
import argparse
import csv
import math
import os
import sys


def fail(msg):
    print(f"danger_lean_lag: {msg}", file=sys.stderr)
    sys.exit(2)


def read_csv(path, columns):
    """The named columns of a moto CSV (headers `name [unit]`), as lists of floats."""
    try:
        with open(path, newline="") as f:
            rows = csv.reader(f)
            head = [h.split(" [")[0] for h in next(rows)]
            idx = {}
            for c in columns:
                if c not in head:
                    fail(f"{path}: no column '{c}'")
                idx[c] = head.index(c)
            out = {c: [] for c in columns}
            for r in rows:
                for c in columns:
                    out[c].append(float(r[idx[c]]))
            return out
    except OSError as e:
        fail(f"{path}: cannot read ({e.strerror})")
    except (StopIteration, ValueError, IndexError):
        fail(f"{path}: not a moto CSV (a header and numeric rows)")


def run_lags(run_dir, passes, after_s, min_rate, max_lean):
    """{pass: [lag_s, ...]} of one run directory (rates in rad/s, angles in rad)."""
    cols = ["time"]
    for p in passes:
        cols += [f"{p}_phi", f"{p}_saturated_f", f"{p}_saturated_r"]
    m = read_csv(os.path.join(run_dir, "monitor.csv"), cols)
    t = read_csv(os.path.join(run_dir, "truth.csv"), ["time", "phi", "phi_dot"])
    n = min(len(m["time"]), len(t["time"]))
    for k in range(n):
        if abs(m["time"][k] - t["time"][k]) > 1e-9:  # the files' common 200 Hz grid, printed to 1e-16
            fail(f"{run_dir}: monitor.csv and truth.csv times differ at row {k + 1}")
    lags = {p: [] for p in passes}
    for k in range(n):
        phi, rate = t["phi"][k], t["phi_dot"][k]
        if t["time"][k] <= after_s or abs(rate) < min_rate or abs(phi) > max_lean:
            continue
        for p in passes:
            if m[f"{p}_saturated_f"][k] != 0.0 or m[f"{p}_saturated_r"][k] != 0.0:
                continue
            lags[p].append(-(m[f"{p}_phi"][k] - phi) / rate)
    return lags


def quantile(sorted_x, q):
    """Linear interpolation between order statistics (numpy's default percentile)."""
    pos = q * (len(sorted_x) - 1)
    lo = math.floor(pos)
    hi = min(lo + 1, len(sorted_x) - 1)
    return sorted_x[lo] + (pos - lo) * (sorted_x[hi] - sorted_x[lo])


def describe(x):
    if not x:
        return "0 samples"
    s = sorted(x)
    return (f"{len(s)} samples, median {1e3 * quantile(s, 0.5):.1f} ms, "
            f"10..90 % {1e3 * quantile(s, 0.1):.1f}..{1e3 * quantile(s, 0.9):.1f} ms")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("dir")
    ap.add_argument("--runs", default="")
    ap.add_argument("--passes", default="ekf,ukf,imu")
    ap.add_argument("--after-s", type=float, default=1.0)
    ap.add_argument("--min-roll-rate-deg-s", type=float, default=40.0)
    ap.add_argument("--max-lean-deg", type=float, default=50.0)
    ap.add_argument("--per-run", action="store_true")
    a = ap.parse_args()
    if not os.path.isdir(a.dir):
        fail(f"{a.dir}: not a directory")
    if not (a.min_roll_rate_deg_s > 0 and math.isfinite(a.min_roll_rate_deg_s)):
        fail(f"--min-roll-rate-deg-s {a.min_roll_rate_deg_s:g}: allowed a finite rate > 0 deg/s")
    if not (a.max_lean_deg > 0 and math.isfinite(a.max_lean_deg)):
        fail(f"--max-lean-deg {a.max_lean_deg:g}: allowed a finite lean > 0 deg")
    if not math.isfinite(a.after_s):
        fail(f"--after-s {a.after_s:g}: allowed a finite time [s]")
    passes = [p for p in a.passes.split(",") if p]
    if not passes:
        fail("--passes: allowed a comma-separated list of pass names (imu, ekf, ukf, truth)")
    if a.runs:
        runs = [r for r in a.runs.split(",") if r]
        for r in runs:
            if not os.path.isfile(os.path.join(a.dir, r, "monitor.csv")):
                fail(f"--runs {r}: no {os.path.join(a.dir, r, 'monitor.csv')}")
    else:
        runs = sorted(r for r in os.listdir(a.dir) if os.path.isfile(os.path.join(a.dir, r, "monitor.csv")))
        if not runs:
            fail(f"{a.dir}: no run directory with a monitor.csv")
    d2r = math.pi / 180.0
    pooled = {p: [] for p in passes}
    for r in runs:
        lags = run_lags(os.path.join(a.dir, r), passes, a.after_s, a.min_roll_rate_deg_s * d2r, a.max_lean_deg * d2r)
        for p in passes:
            pooled[p] += lags[p]
            if a.per_run:
                print(f"{r} {p}: {describe(lags[p])}")
    for p in passes:
        print(f"{p}: {describe(pooled[p])} over {len(runs)} runs")


if __name__ == "__main__":
    main()
