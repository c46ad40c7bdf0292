#!/usr/bin/env python3
"""Test of tools/danger_replay.py (docs/danger.md, "Warnings") on a real `moto danger` output: four
short tuning runs of scenarios/danger, one of each label (a lowside, a highside of a locked rear, a fall,
a safe run; 4 to 7.5 s, about 4 s of CPU in all).

- validate with the shipped thresholds: exit 0 and, for each judged pass (ekf, ukf, truth), every run
  matched sample for sample and in summary.json; the sample count it prints is the runs' monitor.csv
  rows times the four passes (the replay read every sample).
- validate against other rules than the run's (--set latency=0.05, 10 samples instead of 4 at 200 Hz):
  exit 1, the warnings then differ. Without it a replay that compared nothing would pass the first check.
- refusals, each one line on stderr naming the file or option and exit code 2: a thresholds file with
  the RL key rear_lock_lean_deg (data/danger/exploratory/thresholds_rear_lock_lean.toml, a rule the replay
  does not carry), a --set of a saturation key (not replayable from monitor.csv), a --set whose value is
  not a number, a --set slip_min_speed below the file's gate or above 6 m/s (SG's replay removes past-peak
  flags only), and a directory that does not exist.

Usage: danger_replay_test.py --moto <moto binary> --root <repository root> --out <scratch directory>
(Python 3.11 or newer with numpy, as the tool.)
"""
import argparse
import os
import shutil
import subprocess
import sys

RUNS = ("lowside_front_brake_slalom_104kph", "highside_rear_lock_39kph", "fall_steer_forced_21kph",
        "safe_slow_push_11_5kph")
JUDGED = ("ekf", "ukf", "truth")
failures = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


def replay(root, *args):
    return subprocess.run([sys.executable, os.path.join(root, "tools", "danger_replay.py"), *args], cwd=root,
                          capture_output=True, text=True)


def refused(root, what, args, prefix, contains):
    """The tool refuses: exit 2, stdout empty, stderr one line starting with prefix and holding contains."""
    r = replay(root, *args)
    lines = r.stderr.splitlines()
    check(r.returncode == 2 and not r.stdout and len(lines) == 1 and lines[0].startswith(prefix) and contains in lines[0],
          f"{what}: exit 2, one line '{prefix}...{contains}...' (got exit {r.returncode}, stderr {r.stderr!r})")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--moto", required=True)
    ap.add_argument("--root", required=True)
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    root, run_dir = os.path.abspath(a.root), os.path.join(os.path.abspath(a.out), "danger")
    shutil.rmtree(run_dir, ignore_errors=True)
    d = subprocess.run([a.moto, "danger", "--only", ",".join(RUNS), "--no-figures", "--quiet", "--jobs", "1",
                        "--out", run_dir], cwd=root, capture_output=True, text=True)
    if d.returncode != 0:
        print(f"moto danger failed (exit {d.returncode}): {d.stderr}")
        return 1
    rows = 0
    for name in RUNS:
        with open(os.path.join(run_dir, name, "monitor.csv")) as f:
            rows += sum(1 for _ in f) - 1  # less the header

    v = replay(root, "validate", run_dir)
    print(v.stdout, end="")
    check(v.returncode == 0, f"validate: exit 0 (got {v.returncode}; stderr {v.stderr!r})")
    for p in JUDGED:
        line = next((l for l in v.stdout.splitlines() if l.startswith(f"{p:5s}: ")), "")
        check(line.startswith(f"{p:5s}: {len(RUNS)}/{len(RUNS)} runs match") and "; 0 samples differ, 0 runs' summary differs" in line,
              f"validate: the {p} pass matches on every run and sample")
    check(f"\n{4 * rows} samples replayed over 4 passes;" in "\n" + v.stdout,
          f"validate: {4 * rows} samples replayed ({rows} monitor.csv rows x 4 passes)")

    o = replay(root, "validate", run_dir, "--set", "latency=0.05")
    check(o.returncode == 1, f"validate with latency 0.05 s against the run's 0.02 s: exit 1 (got {o.returncode})")

    rl = os.path.join("data", "danger", "exploratory", "thresholds_rear_lock_lean.toml")
    refused(root, "the RL key", ["validate", run_dir, "--thresholds", rl],
            f"danger_replay.py: --thresholds: {rl!r} [roll] rear_lock_lean_deg = 52.0: ", "this replay does not carry that rule")
    lo = os.path.join("data", "danger", "exploratory", "thresholds_lock_onset.toml")
    refused(root, "the LO key", ["validate", run_dir, "--thresholds", lo],
            f"danger_replay.py: --thresholds: {lo!r} [roll] rear_lock_onset_lean_deg = 36.0: ", "this replay does not carry that rule")
    refused(root, "a saturation key", ["screen", run_dir, "--set", "utilisation_sat=0.9"],
            "danger_replay.py: --set utilisation_sat: unknown or not replayable", "cannot be replayed from monitor.csv")
    refused(root, "a value not a number", ["screen", run_dir, "--set", "class_hold=soon"],
            "danger_replay.py: --set class_hold: 'soon' is not a number", "")
    # SG (a slip gate above the runs' own): below the file's gate a past-peak flag was never computed, above
    # 6 m/s a flag may be the grip deficit's: both refused
    for x in ("1.0", "6.5"):
        refused(root, f"a slip gate of {x} m/s", ["screen", run_dir, "--set", f"slip_min_speed={x}"],
                f"danger_replay.py: --set slip_min_speed: '{x}' (allowed: from the thresholds file's 1.26 m/s", "to 6 m/s")
    missing = os.path.join(a.out, "no_such_directory")
    refused(root, "a missing directory", ["validate", missing],
            f"danger_replay.py: cannot read {os.path.join(missing, 'summary.json')!r}: ", "a moto danger --out directory")
    print(f"{len(failures)} failed" if failures else "all passed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
