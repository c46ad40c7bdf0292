#!/usr/bin/env python3
"""Test of tools/danger_replay.py (docs/danger.md, "Warnings") on a real `moto danger` output: four
short tuning runs, one of each label (a lowside, a highside of a locked rear, a fall, a safe run; 4 to
7.5 s, about 4 s of CPU in all): one of the library (scenarios/danger), three of the fifth fresh set, retired
since 2026-12-18 (scenarios/danger_retired), copied into one scratch scenario directory that `moto danger`
runs.

- validate with the shipped thresholds: exit 0 and, for each judged pass (ekf, ukf, truth), every run
  matched sample for sample and in summary.json; the sample count it prints is the runs' monitor.csv
  rows times the four passes (the replay read every sample).
- validate two safe runs where FL acts (FL_RUNS, 5.3 and 5 s long, retired runs of
  scenarios/danger_retired) made with FL's candidate file (fall_lean_follow, read from the file) against a
  replay with that file: every judged pass matched; with FL off (--set fall_lean_follow=0): the ekf and
  ukf passes differ on both, so FL changes those runs and the first check tells FL on from off; and the
  four runs above, made with the shipped file (FL on since the tenth look), replayed with FL off: the ekf
  and ukf passes match on all four (FL changes nothing there).
- validate the safe run where FS acts (FS_RUNS, 6 s, a retired run of scenarios/danger_retired) made with the candidate
  file FW2 (data/danger/exploratory/thresholds_fw2.toml: the shipped file plus fall_needs_stops_beyond_impact,
  read from the file) against a replay with that file: every judged pass matched; with FS off (--set
  fall_needs_stops_beyond_impact=false) the ekf, ukf and truth passes differ (the shipped monitor's false fall
  comes back), so FS changes that run and the first check tells FS on from off.
- validate a lowside where LO and LS act (LO_RUNS, made with the shipped file, where they are on since the
  tenth look): every judged pass matched; with LO off (--set rear_lock_onset_lean_deg=0), and with LS
  asking 60 deg of roll imbalance at the onset (--set rear_lock_onset_imbalance_deg=60), the ekf and ukf
  passes differ.
- validate against other rules than the run's (--set latency=0.05, 10 samples instead of 4 at 200 Hz):
  exit 1, the warnings then differ. Without it a replay that compared nothing would pass the first check.
- refusals, each one line on stderr naming the file or option and exit code 2: a thresholds file with
  the RL key rear_lock_lean_deg (data/danger/exploratory/thresholds_rear_lock_lean.toml, a rule the replay
  does not carry), LS's key without LO's (as the monitor's reader refuses it), a --set of a saturation key (not replayable from monitor.csv), a --set whose value is
  not a number, fall_lean_follow above 1 (--set and a file: the monitor's reader allows [0, 1]), a --set
  slip_min_speed below the file's gate or above 6 m/s (SG's replay removes past-peak flags only), and a
  directory that does not exist.
- SG's flag removal (--set slip_min_speed above the runs' gate), on a short synthetic record in the
  format the tool reads (none of the four runs reads below 2.5 m/s; the slowest, 3.1 m/s): see
  slip_gate_removal().
- FL's low-passes (gain, start, the gate's sign) by hand, on a short synthetic record of a roll reversal
  (the monitor test's closed form; on real runs a wrong gain still gives the same warnings): see
  fl_low_pass_record().
- CL (highside_hold, a candidate): a highside whose second stage the shipped monitor warns lowside
  (CL_RUNS), made with CL's candidate file: every judged pass matched by the replay with that file, and
  with CL off (--set highside_hold=0) the ekf, ukf and truth passes differ; highside_hold above 10 s
  refused from --set and from a file (the monitor's reader allows [0, 10] s): see cl_highside_hold().

Usage: danger_replay_test.py --moto <moto binary> --root <repository root> --out <scratch directory>
(Python 3.11 or newer with numpy, as the tool.)
"""
import argparse
import os
import shutil
import json
import subprocess
import sys
import tomllib

RUNS = ("lowside_front_brake_slalom_104kph", "highside_rear_lock_39kph", "fall_steer_forced_21kph",
        "safe_slow_push_11_5kph")
# where each of RUNS lives: the library, or the retired runs for the fifth fresh set's three
RUNS_DIRS = {"lowside_front_brake_slalom_104kph": "danger_retired", "highside_rear_lock_39kph": "danger_retired",
             "fall_steer_forced_21kph": "danger", "safe_slow_push_11_5kph": "danger_retired"}
# FL's check runs two safe runs where the candidate acts (its gate shuts false falls in the ekf and ukf
# passes; the ninth fresh set's, retired since its look); on RUNS FL changes nothing, so RUNS alone could
# not tell FL on from off
FL_RUNS = ("safe_chicane_bar_push_44p628kph", "safe_turn_in_step_early_push_71p622kph")
FL_DIR = os.path.join("scenarios", "danger_retired")  # where FL_RUNS live
FL_ACTS = ("ekf", "ukf")  # the passes whose warnings FL changes on FL_RUNS
# LO's check runs a lowside of the tenth fresh set (retired since its look) where the shipped LO and LS act (the
# rider's own rear lock at 40 deg of lean in a hard turn-in, short of the turn: classed by the ekf and ukf with
# LO, missed without it at the tenth look)
LO_RUNS = ("lowside_rider_rear_brake_hard_turn_in_63p3151kph_right",)
LO_DIR = os.path.join("scenarios", "danger_retired")  # where LO_RUNS live
# FS's check (the candidate FW2) runs the 140 km/h turn-in whose weave the shipped monitor's divergence branch
# reads as a fall in every judged pass, and FS shuts (docs/danger_history.md, "The tuning runs' last false warnings")
FS_RUNS = ("safe_turn_in_dry_140kph",)
FS_DIR = os.path.join("scenarios", "danger_retired")  # where FS_RUNS live (the fifth fresh set's, retired since 2026-12-18)
FS_ACTS = ("ekf", "ukf", "truth")  # the passes whose warnings FS changes on FS_RUNS
LO_ACTS = ("ekf", "ukf")  # the passes whose warnings LO changes on LO_RUNS
# CL's check runs a highside of a retired set whose second stage (the thrown machine's front saturating or rear
# spinning on its way down) the shipped monitor warns lowside after the highside's release, in every pass
CL_RUNS = ("highside_rear_lock_92_5kph",)
CL_DIR = os.path.join("scenarios", "danger_retired")  # where CL_RUNS live
CL_ACTS = ("ekf", "ukf", "truth")  # the passes whose warnings CL changes on CL_RUNS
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


def write_fall_records(root, out, dir_name, rate, n_rec, t_cause_k, records):
    """A moto danger --out directory written here, in the format the tool reads: for each (name, k_warn,
    at) of records a fall run of n_rec samples at rate whose every pass has the columns at(k) gives
    (the tool's COLUMNS), its fall warned from sample k_warn (None: no warning), and summary.json to
    match. Returns the directory."""
    d = os.path.join(os.path.abspath(out), dir_name)
    shutil.rmtree(d, ignore_errors=True)
    sys.path.insert(0, os.path.join(root, "tools"))
    import danger_replay  # noqa: E402  (the columns the tool reads, per pass: its COLUMNS and PASSES)
    cols, passes = danger_replay.COLUMNS, danger_replay.PASSES
    runs = []
    for name, k_warn, at in records:
        os.makedirs(os.path.join(d, name))
        rows = [[k / rate] + [at(k)[c] for p in passes for c in cols] for k in range(n_rec)]
        with open(os.path.join(d, name, "monitor.csv"), "w") as f:
            f.write(",".join(["time [s]"] + [f"{p}_{c} [-]" for p in passes for c in cols]) + "\n")
            f.writelines(",".join(repr(x) for x in r) + "\n" for r in rows)
        with open(os.path.join(d, name, "truth.csv"), "w") as f:
            f.write("time [s],F_rz [N]\n")
            f.writelines(f"{k / rate!r},1000.0\n" for k in range(n_rec))
        t_impact = (n_rec - 20) / rate  # s, after the warning, within the record
        res = dict(detected=k_warn is not None, lead_s=t_impact - k_warn / rate if k_warn is not None else -1.0,
                   first_class=2 if k_warn is not None else -1, wrong_class=False, onsets=int(k_warn is not None),
                   early=0)
        runs.append(dict(scenario=name, label="fall", split="tuning", t_impact_s=t_impact, t_cause_s=t_cause_k / rate,
                         cause_after_impact=False, truth_states=res, estimates={p: res for p in passes if p != "truth"}))
    with open(os.path.join(d, "summary.json"), "w") as f:
        json.dump({"runs": runs}, f)
    return d


def slip_gate_removal(root, out):
    """SG (docs/danger_history.md, "Saturation readings the plant does not have"): validate of a record
    written here, three fall runs at 200 Hz, 2 s, every pass alike. Upright and still to sample A = 220
    (1.1 s, after the 1 s arm time); from A a lean of 0.52 rad growing at 1 rad/s, 0.3 s from the impact
    lean, 0.3 rad of roll imbalance (rolling and diverging: the fall rule's divergence branch), every
    speed 2 m/s, both tyres' utilisation 0.3. Each run has both tyres' saturation flag at sample A only:
      sg_below_gate      at 2 m/s and utilisation 0.3: under --set slip_min_speed=2.5 both flags are
                         removed, the fall is raised after fall_latency, at sample A + n - 1
                         (n = fall_latency x 200 Hz samples of the latch, the first one included);
      sg_at_utilisation  at utilisation_sat exactly (the removal asks a utilisation below it): kept;
      sg_at_gate         at 2.5 m/s exactly (the removal asks a speed below the gate): kept.
    A kept flag is a tyre saturated within memory: no fall within the record (it ends 0.9 s after A,
    within the 1.5 s memory), and nothing else (one sample is no rear slide, the force imbalance 0
    carries the lean, no lock). The record's warning columns and summary.json are those; validate
    with the --set matches them (exit 0), and without it (the runs' own 1.26 m/s gate, the flags read)
    sg_below_gate's fall is not raised: exit 1, so the flags matter. A replay without the removal, or
    whose removal forgets either tyre, the utilisation or the strict speed test, fails the first. The
    record's lean column is held at 0.52 rad (its growth is the gyro column's alone), so FL, on in the
    shipped file, would shut the fall: both validates run with --set fall_lean_follow=0 (FL off)."""
    with open(os.path.join(root, "data", "danger", "thresholds.toml"), "rb") as f:
        thr = tomllib.load(f)
    rate, n_rec, A, gate = 200, 400, 220, 2.5  # Hz, samples, the lean's first sample, m/s (the --set)
    u_sat = thr["friction"]["utilisation_sat"]
    n_fall = round(thr["timing"]["fall_latency"] * rate)  # the fall latch's samples (samples_of)
    check(thr["friction"]["slip_min_speed"] < 2.0 < gate <= 6.0 and (n_rec - A) / rate < thr["timing"]["memory"],
          "SG record: the speed 2 m/s between the runs' gate and the --set one; the record within memory of A")
    def columns(u_flag, v_flag, k_warn):
        def at(k):
            lean = k >= A
            return dict(saturated_f=float(k == A), saturated_r=float(k == A), phi=0.52 if lean else 0.0,
                        phi_dot=1.0 if lean else 0.0, roll_imbalance=0.3 if lean else 0.0, force_imbalance=0.0,
                        time_to_impact=0.3 if lean else 10.0, stops_beyond_impact=float(lean), kappa_r=0.0,
                        speed=v_flag if k == A else 2.0, warn_lowside=0.0, warn_highside=0.0,
                        warn_fall=float(k_warn is not None and k >= k_warn), u_f=u_flag if k == A else 0.3,
                        u_r=u_flag if k == A else 0.3)
        return at
    d = write_fall_records(root, out, "sg_record", rate, n_rec, A, [
        ("sg_below_gate", A + n_fall - 1, columns(0.3, 2.0, A + n_fall - 1)),
        ("sg_at_utilisation", None, columns(u_sat, 2.0, None)), ("sg_at_gate", None, columns(0.3, gate, None))])

    g = replay(root, "validate", d, "--set", f"slip_min_speed={gate}", "--set", "fall_lean_follow=0")
    print(g.stdout, end="")
    check(g.returncode == 0 and all(f"{p:5s}: 3/3 runs match" in g.stdout for p in JUDGED),
          f"SG record, --set slip_min_speed={gate}: every run matched in every judged pass, exit 0 (got "
          f"{g.returncode}; stderr {g.stderr!r})")
    o = replay(root, "validate", d, "--set", "fall_lean_follow=0")
    check(o.returncode == 1 and all(f"{p:5s}: 2/3 runs match" in o.stdout and "first: sg_below_gate" in o.stdout
                                    for p in JUDGED),
          f"SG record at the runs' own gate: sg_below_gate alone differs (its flags read), exit 1 (got {o.returncode})")


def fl_low_pass_record(root, out):
    """FL's low-passes by hand (the closed form of tests/estimator/danger/monitor_test.cpp's reversal case):
    validate of a record written here, two fall runs at 200 Hz, 2 s, every pass alike, 20 m/s. A lean
    P = 0.52 + c x 0.22 rad held still to sample A = 110 (close enough to the start that a replay updating
    at sample 0, from the record's last lean, still carries it; the fall at R + 47 = 201 is after the 1 s
    arm time); from A + 1 to R = A + 44
    the gyro rolls at 1 rad/s towards upright (phi_dot -1, roll imbalance -0.3 rad: not growing) and the
    lean shrinks at c rad/s to 0.52 rad at R; from R + 1 both reverse (phi_dot +1, the lean growing at c,
    0.3 rad of roll imbalance, 0.3 s from the impact lean: rolling and diverging, the fall's divergence
    branch). With fall_lean_follow 0.5 the two low-passes (gain a = dt / (fall_latency + dt) = 1 / 31)
    start the reversal at -(1 - (1 - a)^44) = -0.7637 of the roll (times c for the lean) and turn past 0
    at j = 18 more samples (1.7637 (1 - a)^j: 1.0101 at 17, 0.9775 at 18), so the gate shuts for c >= 0.5
    until R + 18 and opens for c < 0.5 only while they point the old way (17 samples):
      fl_follows  c 1:   the fall raised at R + 18 + n - 1 = R + 47 (n = fall_latency x 200 Hz = 30);
      fl_lags     c 0.4: no fall;
      fl_equal    c 0.5, the gyro's column written as exactly twice the lean's finite difference (the
                  replay's (phi_k - phi_k-1) / dt): the lean's low-pass is then exactly half the roll's at
                  every sample (scaling by 2 is exact in binary), the gate's comparison an equality, which
                  passes (the monitor's >=): the fall at R + n, as with FL off (before the 1 s arm time, so
                  summary.json's judging counts it from the arm time; monitor.csv's column carries it from
                  R + n); a replay comparing with > raises none.
    validate with --set fall_lean_follow=0.5 matches all three (exit 0); with --set fall_lean_follow=0 (FL
    off) the fall is raised at R + n = R + 30 in each: exit 1, only fl_equal matches. K = 44 puts the turn where a gain of
    dt / fall_latency (3 % more) turns at 17 (1.0319 at 16, 0.9975 at 17): that replay, one whose
    low-passes update at the record's first sample, or a 2 x gain, fails the first (each tried)."""
    with open(os.path.join(root, "data", "danger", "thresholds.toml"), "rb") as f:
        thr = tomllib.load(f)
    rate, n_rec, A, K = 200, 400, 110, 44  # Hz, samples, the reversal's start, samples rolling to upright
    R, n_fall = A + K, round(thr["timing"]["fall_latency"] * rate)
    check(n_fall == 30 and thr["roll"].get("fall_lean_follow") == 0.5,
          "FL record: the shipped fall_latency is 30 samples (the docstring's 18 and 47) and FL at 0.5 in the file")

    def columns(c, k_warn):
        def at(k):
            back, out_ = A < k <= R, k > R  # rolling towards upright, out of the reversal
            # [rad] P held to A, shrinking to 0.52 at R, then growing at c rad/s
            phi = 0.52 + c * (K - max(0, k - A)) / rate if k <= R else 0.52 + c * (k - R) / rate
            return dict(saturated_f=0.0, saturated_r=0.0, phi=phi, phi_dot=-1.0 if back else 1.0 if out_ else 0.0,
                        roll_imbalance=-0.3 if back else 0.3 if out_ else 0.0, force_imbalance=0.0,
                        time_to_impact=0.3 if out_ else 10.0, stops_beyond_impact=float(out_), kappa_r=0.0,
                        speed=20.0, warn_lowside=0.0, warn_highside=0.0,
                        warn_fall=float(k_warn is not None and k >= k_warn), u_f=0.3, u_r=0.3)
        return at

    def equal_columns(k_warn):
        base, dt = columns(0.5, k_warn), 1.0 / rate  # dt: the replay's 1 / (the log's whole-hertz rate)

        def at(k):
            row = base(k)
            row["phi_dot"] = 0.0 if k == 0 else 2.0 * ((base(k)["phi"] - base(k - 1)["phi"]) / dt)
            return row
        return at
    d = write_fall_records(root, out, "fl_record", rate, n_rec, R, [
        ("fl_follows", R + 18 + n_fall - 1, columns(1.0, R + 18 + n_fall - 1)), ("fl_lags", None, columns(0.4, None)),
        # fl_equal's fall at R + 30 = 184 is before the 1 s arm time (sample 200): monitor.csv carries it from
        # there, summary.json's judging counts its onset at the arm time (the judging's arming)
        ("fl_equal", rate, equal_columns(R + n_fall))])
    g = replay(root, "validate", d, "--set", "fall_lean_follow=0.5")
    print(g.stdout, end="")
    check(g.returncode == 0 and all(f"{p:5s}: 3/3 runs match" in g.stdout for p in JUDGED),
          f"FL record, --set fall_lean_follow=0.5: the three runs matched in every judged pass, exit 0 (got "
          f"{g.returncode}; stderr {g.stderr!r})")
    o = replay(root, "validate", d, "--set", "fall_lean_follow=0")
    check(o.returncode == 1 and all(f"{p:5s}: 1/3 runs match" in o.stdout for p in JUDGED),
          f"FL record with FL off: only fl_equal matches (the fall at R + 30 in each), exit 1 (got {o.returncode})")


def rule_on_off(root, moto, run_dir, tag, name, runs, acts, off, thresholds=None, scenarios=None):
    """One rule's on/off check: `runs` made by `moto danger` with `thresholds` (None: the shipped file) from
    `scenarios` (None: the library) into run_dir + "_" + tag; the replay, reading the file, must match that run
    on every judged pass and sample, and with the rule turned off (`off`, a --set key=value) it must differ in
    each pass of `acts` on every run: so the first check tells the rule on from off. Returns the run's directory."""
    out = run_dir + "_" + tag
    shutil.rmtree(out, ignore_errors=True)
    args = [moto, "danger"] + (["--scenarios", scenarios] if scenarios else []) + [
        "--only", ",".join(runs), "--no-figures", "--quiet", "--jobs", "1"]
    args += (["--thresholds", thresholds] if thresholds else []) + ["--out", out]
    d = subprocess.run(args, cwd=root, capture_output=True, text=True)
    check(d.returncode == 0, f"moto danger for {name}: exit 0 (got {d.returncode}; {d.stderr!r})")
    file_args = ["--thresholds", thresholds] if thresholds else []
    n = len(runs)
    v = replay(root, "validate", out, *file_args)
    print(v.stdout, end="")
    check(v.returncode == 0, f"validate for {name}: exit 0 (got {v.returncode}; stderr {v.stderr!r})")
    for p in JUDGED:
        line = next((l for l in v.stdout.splitlines() if l.startswith(f"{p:5s}: ")), "")
        check(line.startswith(f"{p:5s}: {n}/{n} runs match") and "; 0 samples differ, 0 runs' summary differs" in line,
              f"validate for {name}: the {p} pass matches the run made with it on every run and sample")
    o = replay(root, "validate", out, *file_args, "--set", off)
    print(o.stdout, end="")
    check(o.returncode == 1, f"validate for {name} with --set {off}: exit 1 (got {o.returncode})")
    for p in acts:
        line = next((l for l in o.stdout.splitlines() if l.startswith(f"{p:5s}: ")), "")
        check(line.startswith(f"{p:5s}: 0/{n} runs match") and "; 0 samples differ" not in line,
              f"validate for {name} with --set {off}: the {p} pass differs on every run (the rule changes it; got {line!r})")
    return out


def cl_highside_hold(root, moto, run_dir, out):
    """CL (docs/danger.md, "Warnings"): CL_RUNS made with CL's candidate file; the replay reads highside_hold
    from the file and must match that run on every judged pass, and with CL off (--set highside_hold=0) differ
    in the passes CL acts on (so the first check tells CL on from off); highside_hold above the reader's 10 s
    refused from --set and from a file."""
    cl = os.path.join("data", "danger", "exploratory", "thresholds_cl.toml")
    rule_on_off(root, moto, run_dir, "cl", "the CL file", CL_RUNS, CL_ACTS, "highside_hold=0", cl, CL_DIR)
    refused(root, "CL above 10 s", ["screen", run_dir, "--set", "highside_hold=10.5"],
            "danger_replay.py: --set highside_hold: 10.5 (allowed: a number in [0, 10] s", "as the monitor reads it")
    cl_bad = os.path.join(out, "thresholds_cl_above_10.toml")
    with open(os.path.join(root, cl)) as f:
        text = f.read()
    with open(cl_bad, "w") as f:
        f.write(text.replace("\nhighside_hold = 0.5 ", "\nhighside_hold = 10.5 ", 1))
    refused(root, "CL above 10 s in a file", ["validate", run_dir, "--thresholds", cl_bad],
            f"danger_replay.py: --thresholds: {cl_bad!r} [timing] highside_hold: 10.5 (allowed: a number in [0, 10] s",
            "as the monitor reads it")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--moto", required=True)
    ap.add_argument("--root", required=True)
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    root, run_dir = os.path.abspath(a.root), os.path.join(os.path.abspath(a.out), "danger")
    shutil.rmtree(run_dir, ignore_errors=True)
    runs_dir = os.path.join(os.path.abspath(a.out), "runs_scenarios")  # RUNS' files, from their two directories
    shutil.rmtree(runs_dir, ignore_errors=True)
    os.makedirs(runs_dir)
    for name in RUNS:
        shutil.copy(os.path.join(root, "scenarios", RUNS_DIRS[name], name + ".toml"), runs_dir)
    d = subprocess.run([a.moto, "danger", "--scenarios", runs_dir, "--only", ",".join(RUNS), "--no-figures", "--quiet",
                        "--jobs", "1", "--out", run_dir], cwd=root, capture_output=True, text=True)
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

    # FL (docs/danger.md, "Warnings"): FL_RUNS made with the candidate file's fall_lean_follow; the replay
    # reads the key from the file and must match that run on every judged pass, and replayed with the
    # shipped file instead (FL off) it must differ in the passes FL acts on: FL changes those runs
    fl = os.path.join("data", "danger", "exploratory", "thresholds_false_warnings.toml")
    rule_on_off(root, a.moto, run_dir, "fl", "the FL file", FL_RUNS, FL_ACTS, "fall_lean_follow=0", fl, FL_DIR)
    o = replay(root, "validate", run_dir, "--set", "fall_lean_follow=0")
    print(o.stdout, end="")
    for p in FL_ACTS:
        line = next((l for l in o.stdout.splitlines() if l.startswith(f"{p:5s}: ")), "")
        # RUNS, made with the shipped file (FL on), replayed with FL off: FL does nothing there
        check(line.startswith(f"{p:5s}: {len(RUNS)}/{len(RUNS)} runs match") and "; 0 samples differ, 0 runs' summary differs" in line,
              f"validate of the shipped run with FL off: the {p} pass matches on every run (FL changes nothing there; got {line!r})")

    # FS (docs/danger.md, "Warnings"; the candidate FW2): FS_RUNS made with FW2's file; the replay reads the key from
    # the file and must match that run on every judged pass, and with FS off it must differ where FS acts
    fw2 = os.path.join("data", "danger", "exploratory", "thresholds_fw2.toml")
    rule_on_off(root, a.moto, run_dir, "fs", "the FW2 file", FS_RUNS, FS_ACTS, "fall_needs_stops_beyond_impact=false", fw2,
                FS_DIR)

    # LO and LS (docs/danger.md, "Warnings"; on in the shipped file): LO_RUNS made with the shipped file; the
    # replay must match them on every judged pass, and with LO off (--set rear_lock_onset_lean_deg=0) differ in
    # the passes LO acts on: LO changes that run, so the first check tells LO on from off
    lo_dir = rule_on_off(root, a.moto, run_dir, "lo", "the LO run", LO_RUNS, LO_ACTS, "rear_lock_onset_lean_deg=0",
                         None, LO_DIR)
    # LS gates LO: asking a roll imbalance of 60 deg at the lock's onset (the key's range end) shuts LO there
    o = replay(root, "validate", lo_dir, "--set", "rear_lock_onset_imbalance_deg=60")
    for p in LO_ACTS:
        line = next((l for l in o.stdout.splitlines() if l.startswith(f"{p:5s}: ")), "")
        check(line.startswith(f"{p:5s}: 0/1 runs match") and "; 0 samples differ" not in line,
              f"validate of the LO run with LS at 60 deg: the {p} pass differs (LS gates LO; got {line!r})")

    o = replay(root, "validate", run_dir, "--set", "latency=0.05")
    check(o.returncode == 1, f"validate with latency 0.05 s against the run's 0.02 s: exit 1 (got {o.returncode})")

    rl = os.path.join("data", "danger", "exploratory", "thresholds_rear_lock_lean.toml")
    refused(root, "the RL key", ["validate", run_dir, "--thresholds", rl],
            f"danger_replay.py: --thresholds: {rl!r} [roll] rear_lock_lean_deg = 52.0: ", "this replay does not carry that rule")
    # LS's key without LO's (LO's line taken out of the shipped file): refused as the monitor's reader
    # refuses it, 0 deg being on (its off value is -90 deg)
    ls = os.path.join(a.out, "thresholds_ls_alone.toml")
    with open(os.path.join(root, "data", "danger", "thresholds.toml")) as f:
        text = f.read()
    at = text.index("\nrear_lock_onset_lean_deg = ")
    with open(ls, "w") as f:
        f.write(text[:at] + text[text.index("\n", at + 1):])
    refused(root, "LS without LO", ["validate", run_dir, "--thresholds", ls],
            f"danger_replay.py: --thresholds: {ls!r} [roll] rear_lock_onset_imbalance_deg = 0: LS without LO",
            "(allowed: -90, off, while rear_lock_onset_lean_deg is absent or 0")
    # FL outside [0, 1], refused as the monitor's reader refuses it: from --set and from a file
    refused(root, "FL above 1", ["screen", run_dir, "--set", "fall_lean_follow=1.5"],
            "danger_replay.py: --set fall_lean_follow: 1.5 (allowed: a number in [0, 1]", "as the monitor reads it")
    fl_bad = os.path.join(a.out, "thresholds_fl_above_1.toml")
    with open(fl_bad, "w") as f:
        f.write(text.replace("\nfall_lean_follow = 0.5 ", "\nfall_lean_follow = 1.5 ", 1))
    refused(root, "FL above 1 in a file", ["validate", run_dir, "--thresholds", fl_bad],
            f"danger_replay.py: --thresholds: {fl_bad!r} [roll] fall_lean_follow: 1.5 (allowed: a number in [0, 1]",
            "as the monitor reads it")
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
    slip_gate_removal(root, a.out)
    fl_low_pass_record(root, a.out)
    cl_highside_hold(root, a.moto, run_dir, a.out)
    print(f"{len(failures)} failed" if failures else "all passed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
