#!/usr/bin/env python3
"""Test of tools/danger_margins.py (docs/danger_history.md, "Monitor rules chosen on 85 runs", "How the
variants were run") on a constructed moto danger output directory whose counts are known by hand,
with the shipped thresholds (data/danger/thresholds.toml: lean_min 10 deg, roll_rate 20 deg/s,
horizon 1 s, roll_imbalance 10 deg, fall_stop_imbalance 2 deg, memory 1.5 s, rear_slide_min 0.03 s,
rear_slide_lowside 0.3 s, fall_turn_latency 0.2 s, slip_min_speed 1.26 m/s, front_slide_min absent
(0), common_slide 0.1 s, rear_lock_roll_rate 100 deg/s, rear_lock_class_bound 0.5 s, fall_saturation_min
absent (0); 200 Hz). Every run's monitor.csv speed column (the filter's |v_x|, what the
gate reads) is 10 m/s but where said; every run's truth.csv has the plant's v_x 10 m/s everywhere, so
a tool reading the plant's speed instead of the column's finds no sample below the gate.

- safe_fixture (4 s): rear saturations with the front gripping at samples 10..13 (4) and 20..28
  (9); then, more than memory later, the capsize condition (lean 0.5 rad, rolling on at 1 rad/s,
  the impact 0.2 s away, the roll not stopping) at 400..424 with a roll imbalance of 3 deg (25
  samples, the longest), 430..434 at 2.2 deg (5, gated, within 20 % of 2 deg) and 440..442 at 1.7
  deg (3, ungated, within 20 %): 33 samples of the ungated condition, 8 within 20 % on 1 run.
  S: the first rear saturation (10..13) at |v_x| 0.45 m/s, below 1.2 x 1.26 = 1.512 m/s: 4 safe samples
  on 1 run, the lowest speed of a saturated safe sample 0.450 m/s at 0.050 s. F: the front
  saturated at 22..23, 2 samples after the onset of the rear's 20..28 (0.01 s <= common_slide): one
  front episode of 2 samples on the safe runs.
- safe_lock (4 s): the rear saturated at 100..169 (70 samples, 0.35 s >= rear_slide_lowside) at
  lean -0.5 rad, then from 226 (57 samples after its last saturated sample, 0.285 s) the machine
  rolling in at -1 rad/s with a roll imbalance of 0.3 rad, not stopping: Q's branch starts at 0.285
  s; the capsize condition is shut there (the rear saturated within memory): its longest is 0.
- safe_front (4 s): the front saturated at 50..59 (10 samples) with the rear saturated at 55..57,
  its onset within the front's episode (a front episode spanning a rear onset); the front at
  500..502 (3 samples) ended 7 samples (0.035 s, within memory) before the rear's onset at 510..512
  (before a rear onset). Neither rear onset is a rear slide of its own (W unchanged); F: two more
  safe front episodes, 3 (2.500 s) and 10 (0.250 s). With front_slide_min 0.015 s (3 samples, a
  second run on a copy of the thresholds file): the 3-sample episode lies on it (within 20 %: 1),
  the 2-sample one 33 % and the 10-sample one 233 % away.
- lowside_fixture (EKF and UKF classed lowside, first warning at 1.5 s, sample 300): the capsize
  condition at 100..111 (12 samples) before it and at 320..359 (40) after it: 12 counted. S: the
  rear saturated at 290..291 at |v_x| 0.3 m/s, before the warning: 2 dangerous samples on 1 run; no
  front episode (F: none on the dangerous runs).
- K and G (docs/danger_history.md, "Monitor rules chosen on 193 runs"): safe_lock's rear locked (kappa_r -1)
  at 180..240 (61 samples) at lean -0.5 rad, the lock's side -1, rolling in at -1 rad/s from 226:
  the lock condition (locked 50 samples, rear_lock_lowside 0.25 s) at 229..240, 12 safe samples,
  largest inward roll rate 57.3 deg/s, longest lock 61. highside_fixture (a lowside first, so counted
  to its end): the rear locked at 100..179 (80 samples) at lean 0.5 rad, rolling in at 1 rad/s, at 1.8
  rad/s (103.1 deg/s) from 170: the condition at 149..179 (31 samples); with rear_lock_roll_rate 100
  deg/s and rear_lock_class_bound 0.5 s (100 samples, shipped) only at 170..179 (10 samples: the lock
  never reaches 100); with rear_lock_roll_rate 0 (K off, a third run on a copy of the thresholds
  file) at all 31. G: 8 unbroken saturation episodes on the
  safe runs (3 safe_fixture, 1 safe_lock, 4 safe_front); safe_front's capsize condition at 520..530
  (lean 0.5 rad, 1 rad/s, 3 deg: the fall condition without its saturation bar) follows its front's
  500..502 and rear's 510..512 (3 samples each) within memory, its rear's 55..57 (3) not; with
  fall_saturation_min 0.015 s (3 samples, the third run) all three lie on it, two followed by the fall
  condition. None of these samples moves a count above (the capsize condition at 520..530 is shut by
  the saturations within memory; the locks saturate nothing).
Both filter columns carry the same data, so both print the same figures.
"""
import argparse
import json
import os
import re
import subprocess
import sys
import tempfile

DT = 0.005
FIELDS = ["saturated_f", "saturated_r", "phi", "phi_dot", "roll_imbalance", "time_to_impact", "stops_beyond_impact",
          "kappa_r"]
DEG = 3.141592653589793 / 180.0


def quiet():
    return {"saturated_f": 0, "saturated_r": 0, "phi": 0.5, "phi_dot": 0.0, "roll_imbalance": 0.0,
            "time_to_impact": 1e9, "stops_beyond_impact": 0, "kappa_r": 0.0}


def capsize(imbalance_deg):
    return dict(quiet(), phi_dot=1.0, roll_imbalance=imbalance_deg * DEG, time_to_impact=0.2, stops_beyond_impact=1)


def safe_fixture(k):
    if 10 <= k <= 13 or 20 <= k <= 28:
        return dict(quiet(), saturated_r=1, saturated_f=int(22 <= k <= 23))
    if 400 <= k <= 424:
        return capsize(3.0)
    if 430 <= k <= 434:
        return capsize(2.2)
    if 440 <= k <= 442:
        return capsize(1.7)
    return quiet()


def safe_lock(k):
    s = dict(quiet(), phi=-0.5)
    if 100 <= k <= 169:
        s["saturated_r"] = 1
    if 226 <= k <= 240:
        s.update(phi_dot=-1.0, roll_imbalance=0.3, time_to_impact=0.2, stops_beyond_impact=1)
    if 180 <= k <= 240:
        s["kappa_r"] = -1.0
    return s


def safe_front(k):
    s = capsize(3.0) if 520 <= k <= 530 else quiet()
    return dict(s, saturated_f=int(50 <= k <= 59 or 500 <= k <= 502), saturated_r=int(55 <= k <= 57 or 510 <= k <= 512))


def highside_fixture(k):
    if 100 <= k <= 179:
        return dict(quiet(), kappa_r=-1.0, phi_dot=1.8 if k >= 170 else 1.0, time_to_impact=0.2)
    return quiet()


def lowside_fixture(k):
    if 290 <= k <= 291:
        return dict(quiet(), saturated_r=1)
    return capsize(3.0) if 100 <= k <= 111 or 320 <= k <= 359 else quiet()


SPEED = {"safe_fixture": lambda k: 0.45 if 10 <= k <= 13 else 10.0, "safe_lock": lambda k: 10.0, "safe_front": lambda k: 10.0,
         "lowside_fixture": lambda k: 0.3 if 290 <= k <= 291 else 10.0, "highside_fixture": lambda k: 10.0}


def write_run(out, name, fn, n):
    os.makedirs(os.path.join(out, name))
    # The pass blocks, then (last, as moto danger writes them) each pass's speed column.
    cols = ["time [s]"] + [f"{c}_{f} [-]" for c in ("ekf", "ukf") for f in FIELDS] + ["ekf_speed [m/s]", "ukf_speed [m/s]"]
    with open(os.path.join(out, name, "monitor.csv"), "w") as f:
        f.write(",".join(cols) + "\n")
        for k in range(n):
            s = fn(k)
            f.write(",".join([repr(k * DT)] + [repr(float(s[x])) for _ in (0, 1) for x in FIELDS] +
                             [repr(SPEED[name](k))] * 2) + "\n")
    with open(os.path.join(out, name, "truth.csv"), "w") as f:
        f.write("time [s],v_x [m/s]\n")
        for k in range(n):
            f.write(f"{k * DT!r},10.0\n")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--root", required=True, help="the repository root")
    a = ap.parse_args()
    with tempfile.TemporaryDirectory() as out:
        write_run(out, "safe_fixture", safe_fixture, 800)
        write_run(out, "safe_lock", safe_lock, 800)
        write_run(out, "safe_front", safe_front, 800)
        write_run(out, "lowside_fixture", lowside_fixture, 400)
        write_run(out, "highside_fixture", highside_fixture, 400)
        est_safe = {"detected": False, "first_class": -1, "first_warning_s": -1.0}
        est_low = {"detected": True, "first_class": 0, "first_warning_s": 300 * DT}
        est_high = {"detected": False, "first_class": 0, "first_warning_s": 180 * DT}  # a lowside first
        runs = [{"scenario": "safe_fixture", "label": "safe", "estimates": {"ekf": est_safe, "ukf": est_safe}},
                {"scenario": "safe_lock", "label": "safe", "estimates": {"ekf": est_safe, "ukf": est_safe}},
                {"scenario": "safe_front", "label": "safe", "estimates": {"ekf": est_safe, "ukf": est_safe}},
                {"scenario": "lowside_fixture", "label": "lowside", "estimates": {"ekf": est_low, "ukf": est_low}},
                {"scenario": "highside_fixture", "label": "highside", "estimates": {"ekf": est_high, "ukf": est_high}}]
        with open(os.path.join(out, "summary.json"), "w") as f:
            json.dump({"observers": ["ekf", "ukf"], "runs": runs}, f)
        r = subprocess.run([sys.executable, os.path.join(a.root, "tools", "danger_margins.py"), out, "--thresholds",
                            os.path.join(a.root, "data", "danger", "thresholds.toml")],
                           capture_output=True, text=True)
        # A nonzero front_slide_min: the shipped file with front_slide_min 0.015 s added to [timing].
        with open(os.path.join(a.root, "data", "danger", "thresholds.toml")) as f:
            text = f.read()
        if "\n[timing]\n" not in text:
            print("danger_margins_test: the thresholds file has no [timing] table")
            return 1
        with open(os.path.join(out, "f3.toml"), "w") as f:
            f.write(text.replace("\n[timing]\n", "\n[timing]\nfront_slide_min = 0.015\n", 1))
        r3 = subprocess.run([sys.executable, os.path.join(a.root, "tools", "danger_margins.py"), out, "--thresholds",
                             os.path.join(out, "f3.toml"), "--columns", "ekf"], capture_output=True, text=True)
        # K off and G set: the shipped file with rear_lock_roll_rate_deg_s 0 and fall_saturation_min
        # 0.015 s added to [timing].
        k_text, n_k = re.subn(r"\nrear_lock_roll_rate_deg_s = [0-9.]+", "\nrear_lock_roll_rate_deg_s = 0.0", text)
        if n_k != 1:
            print("danger_margins_test: the thresholds file has no rear_lock_roll_rate_deg_s line")
            return 1
        with open(os.path.join(out, "kg.toml"), "w") as f:
            f.write(k_text.replace("\n[timing]\n", "\n[timing]\nfall_saturation_min = 0.015\n", 1))
        r4 = subprocess.run([sys.executable, os.path.join(a.root, "tools", "danger_margins.py"), out, "--thresholds",
                             os.path.join(out, "kg.toml"), "--columns", "ekf"], capture_output=True, text=True)
        # Bad input: an unknown column is refused with one line naming the option and the allowed
        # passes (the fixture's ekf and ukf; no truth_states in it), exit code 2, no traceback.
        bad = subprocess.run([sys.executable, os.path.join(a.root, "tools", "danger_margins.py"), out, "--thresholds",
                              os.path.join(a.root, "data", "danger", "thresholds.toml"), "--columns", "ekf,ekff"],
                             capture_output=True, text=True)
    want_err = f"danger_margins.py: --columns: 'ekff' is not a pass of {os.path.join(out, 'summary.json')} (allowed: ekf, ukf)\n"
    if bad.returncode != 2 or bad.stderr != want_err or bad.stdout:
        print(f"danger_margins_test: --columns ekff: rc {bad.returncode}, want 2; stderr {bad.stderr!r}, want {want_err!r}")
        return 1
    if r.returncode != 0:
        print(r.stdout, r.stderr)
        return 1
    want = []
    for col in ("ekf", "ukf"):
        want += [
            f"[{col}] H2: gate 2 deg, fall_turn_latency 40 samples",
            "  longest capsize condition, safe runs: 25 safe_fixture, 0 safe_lock, 0 safe_front",
            "  longest before the first correct warning, lowsides and highsides: 12 lowside_fixture, 0 highside_fixture",
            "  safe samples of the ungated condition: 33; roll_imbalance within 20 % of the gate: 8 on 1 runs",
            f"[{col}] W: rear_slide_min 6 samples; shortest rear-alone episodes on safe runs: "
            "4 (safe_fixture 0.050 s), 9 (safe_fixture 0.100 s), 70 (safe_lock 0.500 s)",
            f"[{col}] Q: long-slide branch starts, time since the rear's last saturation [s]: safe (min per run) "
            "0.285 safe_lock; dangerous (max per run, of the runs it holds on) ",
            f"[{col}] S: slip_min_speed 1.26 m/s; saturated samples below 1.512 m/s: safe 4 on 1 runs, dangerous "
            "before the first correct warning 2 on 1 runs (lowside_fixture); lowest speed of a saturated safe "
            "sample: 0.450 m/s (safe_fixture 0.050 s)",
            f"[{col}] F: front_slide_min 0 samples; safe: 3 front episodes in the rear-slide judgement, shortest "
            "2 (safe_fixture 0.110 s), 3 (safe_front 2.500 s), 10 (safe_front 0.250 s); within 20 % of 0 samples: 0",
            f"[{col}] F: front_slide_min 0 samples; dangerous, before the first correct warning: 0 front episodes "
            "in the rear-slide judgement, shortest ; within 20 % of 0 samples: 0",
            f"[{col}] K: rear_lock_roll_rate 100 deg/s, rear_lock_class_bound 100 samples; safe: 12 samples of the lock "
            "condition, largest inward roll rate 57.3 deg/s, longest lock 61",
            f"[{col}] K: highsides with the lock condition before their first correct warning: 1; largest inward roll "
            "rate, longest lock, longest run with K (latency 4): 103.1 deg/s 80 10 highside_fixture",
            f"[{col}] G: fall_saturation_min 0 samples; safe: 8 saturation episodes; within 20 % of 0 samples: 0, of "
            "them followed within memory by the fall condition: 0",
        ]
    got = r.stdout.split("\n")[:-1]
    bad = [(w, g) for w, g in zip(want, got) if w != g]
    if len(got) != len(want) or bad:
        print("danger_margins_test: output differs from the hand counts")
        for w, g in bad:
            print(f"  want: {w}\n  got:  {g}")
        if len(got) != len(want):
            print(f"  {len(got)} lines, want {len(want)}:\n" + r.stdout)
        return 1
    want3 = ("[ekf] F: front_slide_min 3 samples; safe: 3 front episodes in the rear-slide judgement, shortest "
             "2 (safe_fixture 0.110 s), 3 (safe_front 2.500 s), 10 (safe_front 0.250 s); within 20 % of 3 samples: 1 "
             "(3 safe_front 2.500 s)")
    got3 = [l for l in r3.stdout.split("\n") if l.startswith("[ekf] F:")][:1]
    if r3.returncode != 0 or got3 != [want3]:
        print(f"danger_margins_test: front_slide_min 0.015 s: rc {r3.returncode}\n  want: {want3}\n  got:  {got3}\n{r3.stderr}")
        return 1
    want4 = ["[ekf] K: rear_lock_roll_rate 0 deg/s, rear_lock_class_bound 100 samples; safe: 12 samples of the lock "
             "condition, largest inward roll rate 57.3 deg/s, longest lock 61",
             "[ekf] K: highsides with the lock condition before their first correct warning: 1; largest inward roll "
             "rate, longest lock, longest run with K (latency 4): 103.1 deg/s 80 31 highside_fixture",
             "[ekf] G: fall_saturation_min 3 samples; safe: 8 saturation episodes; within 20 % of 3 samples: 3, of "
             "them followed within memory by the fall condition: 2 (3 safe_front 2.500 s) (3 safe_front 2.550 s)"]
    got4 = [l for l in r4.stdout.split("\n") if l.startswith(("[ekf] K:", "[ekf] G:"))]
    if r4.returncode != 0 or got4 != want4:
        print(f"danger_margins_test: K off, G set: rc {r4.returncode}\n  want: {want4}\n  got:  {got4}\n{r4.stderr}")
        return 1
    print("danger_margins_test: every count as derived by hand")
    return 0


if __name__ == "__main__":
    sys.exit(main())
