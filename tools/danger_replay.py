#!/usr/bin/env python3
"""The danger monitor's warning logic replayed from a `moto danger` output directory (its summary.json
and every run's monitor.csv and truth.csv): a second implementation, in Python, of `warnings()` of
estimator/src/danger/monitor.cpp with its `WarningLatch` (estimator/include/moto/estimator/danger/
warning_latch.hpp) and of `judge()` of bridge/danger/src/monitor_pass.cpp (docs/danger.md, "Warnings"),
to screen a change of the monitor's rules on saved runs before a real run is made.

Usage (from the repository root; Python 3.11 or newer for tomllib, and numpy):

    python3 tools/danger_replay.py validate <moto danger --out directory> [--thresholds data/danger/thresholds.toml]
        [--set key=value ...]
    python3 tools/danger_replay.py screen <moto danger --out directory> [--thresholds ...] [--set key=value ...]

validate: replays every run's warnings in each pass (imu, ekf, ukf, truth) with the thresholds file's
values, compares them sample for sample with monitor.csv's own warning columns and, per dangerous or
safe run, the detection, lead (within 1e-9 s), first class, wrong-class flag, onsets and early
warnings with summary.json's (with --set: against a run made with those rules). One line per pass; exit code 1 if the ekf, ukf or truth pass differs on
any run or sample (the imu pass is reported, not judged: see below), else 0.

screen: the same replay with candidate keys set (absent: the shipped monitor), per pass: the classed
runs per class, the minimum and median lead per class and per split (summary.json's "tuning" and
"held_out"), the runs warned less than 150 ms ahead with the sub-condition that bound their warning,
and the false-warning onsets and runs on the safe runs with each safe run's closest margin to firing.
Keys (--set, repeatable):
  fall_needs_stops_beyond_impact=true  the fall rule's divergence branch also asks stops_beyond_impact
                                       (the roll, slowing as it does now, would not stop before the
                                       impact lean; docs/danger.md, "Indicators")
  class_hold=S                         after a warning's release no other class is raised for S seconds
                                       (one event, one class)
  highside_hold=S                      CL, a candidate (docs/danger.md, "Warnings"; [timing], absent = 0 = off,
                                       S in [0, 10] s as the monitor reads it): for S after the last sample a
                                       highside warning was up, with none up, no lowside or fall is raised
                                       (the thrown machine's way to the ground is the highside's)
  front_slide_roll_rate_deg_s=X        the front-slide branch's inward roll rate (the file's key, moved)
  fall_lean_min_deg=X                  the fall rules' lean gate (absent: [roll] lean_min_deg)
  slow_capsize_speed=V, slow_capsize_latency=S
                                       SC, the slow capsize (docs/danger.md, "Warnings"; [roll] and
                                       [timing] keys of the file, absent = 0 = off): below V m/s of the
                                       pass's speed column a growing, rolling lean whose roll would not stop
                                       before the impact lean, no tyre saturated within memory, held S s, is
                                       a fall at any roll imbalance; validated against a real run of all
                                       290 runs with the keys (exact in the ekf, ukf and truth passes)
  slip_min_speed=X                     SG: the slip gate raised from the file's (the runs' own) up to
                                       6 m/s: the past-peak flags below X m/s of the pass's speed column at
                                       a utilisation (_u_f, _u_r) under utilisation_sat are removed (below
                                       the grip deficit's 6.67 m/s no other test raises them), and the
                                       locked / spinning tests gated; validated against a real run of all
                                       290 runs at 2.5 m/s (exact in the ekf, ukf and truth passes)
  fall_lean_follow=F                   FL, a candidate (docs/danger.md, "Warnings"; [roll], absent = 0 = off, F in [0, 1]):
                                       the fall condition holds only while the lean column's rate, low-passed
                                       over fall_latency, is in the roll's direction at least F times the
                                       gyro's roll rate low-passed the same way (the lean follows its roll);
                                       validated against a real run of all 594 seen runs with the candidate
                                       file at 0.5 (exact in the ekf and truth passes; the ukf's two other
                                       runs differ with the shipped thresholds too)
  rear_lock_onset_lean_deg=X           LO (docs/danger.md, "Warnings"; [roll], absent = 0 = off): a rear lock
                                       whose first locked sample reads |phi| >= X rolling in to that side is
                                       held from its onset (the lock branch's other conditions stay); with
                                       LS's rear_lock_onset_imbalance_deg (a file key, absent = -90 = off,
                                       allowed only with LO on, as the monitor's reader allows it) only if
                                       that sample's roll imbalance is at least that; validated against a real
                                       run of the 292 library runs with FL, LO and LS (the tenth look's union
                                       file): exact in the truth and ukf passes, and in the ekf on 291 runs (the
                                       other differs by one sample with the shipped file too: the estimate
                                       passes' rear-load approximation, below)
and any other number of the thresholds file's [roll] or [timing] tables, or kappa_lock, kappa_spin and
lift_fraction of [friction], that this replay reads (by the file's names and units).

Inputs per pass and sample, from monitor.csv: <pass>_saturated_f/_r, _phi, _phi_dot, _roll_imbalance,
_force_imbalance, _time_to_impact, _stops_beyond_impact, _kappa_r and _speed (the slip-speed gate's
reading, slip_min_speed). One gate is not in monitor.csv: the rear's "loaded" test of its locked /
spinning flags (its load at least lift_fraction of the static load, `tyre_indicators()`). The replay
takes it from truth.csv's plant F_rz against the static rear load, the median of truth.csv's first
F_rz over the runs (every run starts upright at its cruising speed). For the truth-state pass that is
the monitor's own gate. For the estimate passes it is an approximation: each reads its own load
estimate, which is not saved. On a `moto danger` output of all 295 runs of scenarios/danger
(380 027 samples per pass) the ekf and ukf passes matched with it on every run and sample, an
empirical match, not an identity; the imu pass (whose rear load comes from its raw specific force)
differed on 30 runs (every rear lock or spin run; 1272 samples, 15 runs' detection, lead or class),
its warnings from 4 samples (the latency) after kappa_r crossed kappa_lock or kappa_spin. Its screen
figures are therefore approximate and validate does not judge it. A key that changes the saturation flags themselves (utilisation_sat,
deficit_sat, ...) cannot be replayed from these columns and is refused, as are front_slide_min and
fall_saturation_min set above 0 (rules this replay does not carry).

Bad input (a missing file, a column or key missing, an unknown --set key or value) is one line and
exit code 2.
"""
import argparse
import json
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import danger_tool_io  # noqa: E402  (bad input and the thresholds file, shared with the other danger tool)

try:
    import numpy as np  # noqa: E402
except ImportError:
    sys.stderr.write("danger_replay.py: needs numpy (Debian: python3-numpy, installed by scripts/setup.sh)\n")
    sys.exit(2)

DEG = math.pi / 180.0
PASSES = ("imu", "ekf", "ukf", "truth")
JUDGED = ("ekf", "ukf", "truth")  # the passes whose replay is exact (module docstring)
CLASSES = ("lowside", "highside", "fall")
WANT = {"lowside": 0, "highside": 1, "fall": 2}
LEAD_TOL = 1e-9  # s: leads are t_impact - t_k of the same printed sample times; differences are rounding only
SHORT_LEAD = 0.150  # s: the lead the runs under it are listed against (the musts line of docs/danger.md)
COLUMNS = ("saturated_f", "saturated_r", "phi", "phi_dot", "roll_imbalance", "force_imbalance", "time_to_impact",
           "stops_beyond_impact", "kappa_r", "speed", "warn_lowside", "warn_highside", "warn_fall", "u_f", "u_r")
# [roll] keys in degrees (or deg/s) and [timing] / [friction] keys in SI units the replay reads
ROLL_DEG = ("lean_min_deg", "roll_rate_deg_s", "roll_imbalance_deg", "front_force_imbalance_deg",
            "highside_roll_rate_deg_s", "front_slide_roll_rate_deg_s", "rear_lock_roll_rate_deg_s",
            "fall_stop_imbalance_deg", "impact_roll_deg", "rear_lock_onset_lean_deg", "rear_lock_onset_imbalance_deg")
ROLL_SI = ("horizon", "slow_capsize_speed", "fall_lean_follow")
TIMING = ("memory", "rear_slide_min", "rear_slide_lowside_memory", "rear_slide_lowside", "rear_lock_lowside",
          "rear_lock_class_bound", "common_slide", "latency", "fall_latency", "fall_turn_latency", "release",
          "slow_capsize_latency")
FRICTION = ("kappa_lock", "kappa_spin", "lift_fraction", "slip_min_speed")
OPTIONAL_ZERO = ("rear_slide_min", "rear_slide_lowside_memory", "rear_lock_class_bound", "fall_turn_latency",
                 "rear_lock_roll_rate_deg_s", "fall_stop_imbalance_deg", "highside_roll_rate_deg_s",
                 "front_slide_roll_rate_deg_s", "slip_min_speed",
                 "slow_capsize_speed", "slow_capsize_latency",
                 "fall_lean_follow", "rear_lock_onset_lean_deg")  # the file's optional keys, absent = 0 = off
OPTIONAL_OFF = {"rear_lock_onset_imbalance_deg": -90.0}  # optional keys whose absent (off) value is not 0
NOT_REPLAYED = ("front_slide_min", "fall_saturation_min", "rear_lock_lean_deg")  # rules this replay does not
# carry: must be absent or 0
CANDIDATES = {"fall_needs_stops_beyond_impact": "bool", "class_hold": "s", "fall_lean_min_deg": "deg",
              "highside_hold": "s"}
HIGHSIDE_HOLD_MAX = 10.0  # s: CL's highside_hold, the largest the monitor's reader allows (thresholds_loader.cpp)
# m/s: the largest slip gate replayed (SG): the grip deficit is read only at |v_x| >= sigma_y / deficit_max_lag
# = 0.2 m / 0.03 s = 6.67 m/s (data/vehicles/gsxr1000.toml, the thresholds file), so below it a saturation
# flag at a utilisation under utilisation_sat is the past-peak test's; 6 m/s keeps clear of that speed
SLIP_GATE_MAX = 6.0


def fail(msg):
    """Bad input: one line naming the file or option and what is allowed, exit code 2."""
    danger_tool_io.fail("danger_replay.py", msg)


def check_follow(where, x):
    """FL's fall_lean_follow is a fraction: the monitor's reader refuses it outside [0, 1]
    (bridge/danger/src/thresholds_loader.cpp), so a replay outside it would report a rule that cannot run."""
    if not 0.0 <= x <= 1.0:
        fail(f"{where} fall_lean_follow: {x:g} (allowed: a number in [0, 1], as the monitor reads it)")


def check_highside_hold(where, x):
    """CL's highside_hold: the monitor's reader refuses it outside [0, 10] s (bridge/danger/src/
    thresholds_loader.cpp), so a replay outside it would report a rule that cannot run."""
    if not 0.0 <= x <= HIGHSIDE_HOLD_MAX:
        fail(f"{where} highside_hold: {x:g} (allowed: a number in [0, {HIGHSIDE_HOLD_MAX:g}] s, as the monitor reads it)")


def load_thresholds(path):
    """The rules' values (angles in rad, times in s) from a thresholds file, by the monitor's names."""
    t = danger_tool_io.read_thresholds_toml(path, "danger_replay.py")
    thr = {}
    for table, keys in (("roll", ROLL_DEG + ROLL_SI), ("timing", TIMING), ("friction", FRICTION)):
        tab = t.get(table, {})
        for k in keys:
            v = tab.get(k, 0.0 if k in OPTIONAL_ZERO else OPTIONAL_OFF.get(k))
            if not isinstance(v, (int, float)) or isinstance(v, bool):
                fail(f"--thresholds: {path!r} [{table}] {k} is missing or not a number (allowed: a monitor "
                     "thresholds file with every key the monitor reads)")
            thr[k] = float(v) * (DEG if k in ROLL_DEG else 1.0)
    check_follow(f"--thresholds: {path!r} [roll]", thr["fall_lean_follow"])
    # LS without LO, refused as the monitor's reader refuses it (its off value -90 deg; 0 is on)
    if thr["rear_lock_onset_imbalance_deg"] > -90.0 * DEG and thr["rear_lock_onset_lean_deg"] <= 0.0:
        fail(f"--thresholds: {path!r} [roll] rear_lock_onset_imbalance_deg = "
             f"{thr['rear_lock_onset_imbalance_deg'] / DEG:g}: LS without LO (allowed: -90, off, while "
             "rear_lock_onset_lean_deg is absent or 0, as the monitor reads it)")
    for table in ("timing", "friction", "roll"):
        for k in NOT_REPLAYED:
            v = t.get(table, {}).get(k, 0.0)
            if k in t.get(table, {}) and v:
                fail(f"--thresholds: {path!r} [{table}] {k} = {v}: this replay does not carry that rule "
                     "(allowed: absent or 0)")
    # the candidate keys, absent = the shipped monitor; read from any table of the file, should a
    # monitor with them write them there (validate then replays the run's own rules)
    thr.update(fall_needs_stops_beyond_impact=False, class_hold=None, fall_lean_min_deg=None, highside_hold=None)
    # SG: the run's own slip gate and saturation utilisation (a higher --set slip_min_speed removes flags)
    thr["run_slip_min_speed"] = thr["slip_min_speed"]
    thr["utilisation_sat"] = float(t.get("friction", {}).get("utilisation_sat", 0.0))
    for table in ("roll", "timing", "friction"):
        for k, kind in CANDIDATES.items():
            if k not in t.get(table, {}):
                continue
            v = t[table][k]
            if kind == "bool" and isinstance(v, bool):
                thr[k] = v
            elif kind != "bool" and isinstance(v, (int, float)) and not isinstance(v, bool) and v >= 0:
                thr[k] = float(v) * (DEG if kind == "deg" else 1.0)
            else:
                fail(f"--thresholds: {path!r} [{table}] {k} = {v!r} (allowed: "
                     + ("true or false)" if kind == "bool" else "a number >= 0)"))
            if k == "highside_hold":
                check_highside_hold(f"--thresholds: {path!r} [{table}]", thr[k])
    return thr


def apply_sets(thr, sets):
    """--set key=value: a candidate key, or a number of the file's [roll] / [timing] keys the replay reads."""
    for s in sets:
        key, eq, val = s.partition("=")
        if not eq:
            fail(f"--set {s!r}: not key=value")
        if key in CANDIDATES and CANDIDATES[key] == "bool":
            if val not in ("true", "false"):
                fail(f"--set {key}: {val!r} (allowed: true or false)")
            thr[key] = val == "true"
            continue
        if key not in CANDIDATES and key not in ROLL_DEG + ROLL_SI + TIMING + FRICTION:
            fail(f"--set {key}: unknown or not replayable (allowed: {', '.join(CANDIDATES)}, a [roll] or [timing] "
                 f"key of the thresholds file, or {', '.join(FRICTION)}; the saturation flags' keys cannot be "
                 "replayed from monitor.csv)")
        try:
            x = float(val)
        except ValueError:
            fail(f"--set {key}: {val!r} is not a number")
        if not math.isfinite(x) or x < 0.0:
            fail(f"--set {key}: {val!r} (allowed: a finite number >= 0)")
        if key == "fall_lean_follow":
            check_follow("--set", x)
        if key == "highside_hold":
            check_highside_hold("--set", x)
        if key == "slip_min_speed" and not thr["run_slip_min_speed"] <= x <= SLIP_GATE_MAX:
            fail(f"--set slip_min_speed: {val!r} (allowed: from the thresholds file's {thr['run_slip_min_speed']:g} "
                 f"m/s, the runs' own gate, to {SLIP_GATE_MAX:g} m/s: a past-peak flag below the runs' gate was never "
                 "computed, and above the grip deficit's speed a flag may be the deficit's)")
        thr[key] = x * DEG if key in ROLL_DEG or key == "fall_lean_min_deg" else x
    return thr


def read_csv(path, need):
    """A CSV's columns by name (the header's name before its unit) as float arrays, only those in need."""
    try:
        with open(path) as f:
            head = [h.split(" [")[0] for h in f.readline().strip().split(",")]
        data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    except OSError as e:
        fail(f"cannot read {path!r}: {e.strerror} (allowed: a moto danger --out directory)")
    except ValueError:
        fail(f"{path!r}: a row that is not {len(head)} numbers (allowed: a moto danger CSV)")
    col = {h: i for i, h in enumerate(head)}
    miss = [c for c in need if c not in col]
    if miss or data.shape[0] < 2 or data.shape[1] != len(head):
        fail(f"{path!r}: no column {miss[0]!r}" if miss else f"{path!r}: fewer than two samples or ragged rows")
    return {c: data[:, col[c]] for c in need}


def load_runs(run_dir):
    """summary.json's runs (by scenario) with each run's monitor.csv and truth.csv columns."""
    path = os.path.join(run_dir, "summary.json")
    try:
        with open(path) as f:
            runs = json.load(f)["runs"]
    except OSError as e:
        fail(f"cannot read {path!r}: {e.strerror} (allowed: a moto danger --out directory)")
    except (ValueError, KeyError, TypeError):
        fail(f"{path!r}: not a moto danger summary.json (no 'runs' list)")
    need_m = ["time"] + [p + "_" + c for p in PASSES for c in COLUMNS]
    out = {}
    for r in runs:
        try:
            name = r["scenario"]
            r["label"], r["split"], r["t_impact_s"]  # noqa: B018  (present in every run)
        except (KeyError, TypeError):
            fail(f"{path!r}: a run without scenario, label, split or t_impact_s")
        d = os.path.join(run_dir, name)
        m = read_csv(os.path.join(d, "monitor.csv"), need_m)
        tr = read_csv(os.path.join(d, "truth.csv"), ["time", "F_rz"])
        if len(tr["time"]) != len(m["time"]) or np.any(np.abs(tr["time"] - m["time"]) > 1e-9):
            fail(f"{os.path.join(d, 'truth.csv')!r}: its samples are not monitor.csv's")
        out[name] = (r, m, tr)
    if not out:
        fail(f"{path!r}: no runs")
    return out


def samples_of(seconds, dt):
    """monitor.cpp's samples_of: max(1, lround(seconds / dt))."""
    x = seconds / dt
    return max(1, int(math.floor(x + 0.5)))  # lround for x >= 0


def sgn(x):
    return int(x > 0) - int(x < 0)


def replay(m, rear_load, f_rz_static, p, thr, dt):
    """The warnings (n, 3) of pass p and per sample the rules' sub-conditions (dict of bool lists).
    monitor.cpp `warnings()` (docs/danger.md, "Warnings"); roll indicators of `roll_indicators()`
    ("Indicators"): rolling = |phi_dot| >= roll_rate and time_to_impact <= horizon, diverging = rolling
    and roll_imbalance >= roll_imbalance_deg."""
    g = lambda c: m[p + "_" + c]  # noqa: E731
    n = len(m["time"])
    sat = np.stack([g("saturated_f") > 0.5, g("saturated_r") > 0.5], 1)
    # SG (docs/danger.md, "Warnings"): a slip gate above the run's own is a past-peak flag removed where the
    # reading's speed is below it and the utilisation below utilisation_sat (SLIP_GATE_MAX); a no-op at the
    # run's own gate
    if thr["slip_min_speed"] > thr.get("run_slip_min_speed", thr["slip_min_speed"]):
        below = g("speed") < thr["slip_min_speed"]
        for w, c in enumerate(("u_f", "u_r")):
            sat[:, w] &= ~(below & (g(c) < thr["utilisation_sat"]))
    phi, phid, rimb, fimb, tti, kr = (g(c) for c in ("phi", "phi_dot", "roll_imbalance", "force_imbalance",
                                                     "time_to_impact", "kappa_r"))
    sbi = g("stops_beyond_impact") > 0.5
    # tyre_indicators(): the rear's locked / spinning flags need it loaded and its slips read
    loaded = rear_load >= thr["lift_fraction"] * f_rz_static
    sread = g("speed") >= thr["slip_min_speed"]
    locked = loaded & sread & (kr <= -thr["kappa_lock"])
    spinning = loaded & sread & (kr >= thr["kappa_spin"])
    # DangerData::reset(): latch latencies, release, lock and capsize counts
    on = [samples_of(thr["latency"], dt), samples_of(thr["latency"], dt), samples_of(thr["fall_latency"], dt)]
    off = samples_of(thr["release"], dt)
    lock_needed = samples_of(thr["rear_lock_lowside"], dt)
    lock_bound = samples_of(thr["rear_lock_class_bound"], dt)
    capsize_needed = max(1, samples_of(thr["fall_turn_latency"], dt) - on[2] + 1)
    slow_needed = max(1, samples_of(thr["slow_capsize_latency"], dt) - on[2] + 1)  # SC, as capsize_needed
    speed = g("speed")
    hold_n = None if thr["class_hold"] is None else samples_of(thr["class_hold"], dt)
    # CL (monitor.cpp, highside_thrown): highside_hold in samples, off at 0 or absent
    throw_n = samples_of(thr["highside_hold"], dt) if thr["highside_hold"] else None
    fall_lean = thr["lean_min_deg"] if thr["fall_lean_min_deg"] is None else thr["fall_lean_min_deg"]
    mem = thr["memory"]
    # FL: the lean's and the gyro's roll rates low-passed over fall_latency (monitor.cpp, fall_lean_follows)
    g_follow = dt / (thr["fall_latency"] + dt)
    lp_lean = lp_roll = 0.0
    since = [1e9, 1e9]
    slide = [0.0, 0.0]
    lock_s = spin_s = caps = slow_s = 0
    rear_side = sat_side = 0
    rear_alone = held = onset_steep = False
    run = [0, 0, 0]
    act = [False, False, False]
    last_w, last_off = -1, -10**9
    W = np.zeros((n, 3), bool)
    tr = {k: [] for k in ("low", "high", "fall", "A", "B", "C", "D", "E", "fallD", "fallC", "leaning", "fleaning",
                          "not_rear_slide", "uncarried", "sat_f", "rolling", "diverging", "inward", "outward",
                          "recent_f", "long_rs", "rear_inward", "rear_held", "rate_front_slide", "sbi", "rear_slide",
                          "rate_highside", "growing", "unsat", "capsize", "slowcap_raw", "slowcap", "follows")}
    for k in range(n):
        s0 = bool(sat[k, 0])
        for w in (0, 1):  # the saturation memory, in monitor.cpp's order (front first)
            sw = bool(sat[k, w])
            if sw and since[w] > 0.0:
                sat_side = sgn(phi[k])
                slide[w] = 0.0
                if w == 1:
                    rear_alone = (not s0) and since[0] > mem
                    if since[1] > mem:
                        held = False
            if w == 0 and s0 and sat[k, 1] and slide[1] <= thr["common_slide"]:
                rear_alone = False  # common_slide: both tyres let go together (docs/danger.md, "Warnings")
            if sw:
                slide[w] += dt
            if w == 1 and sw and slide[1] >= thr["rear_slide_min"]:
                held = True  # rear_slide_held (docs/danger_history.md, "Monitor rules chosen on 85 runs")
            since[w] = 0.0 if sw else since[w] + dt
        lock_s = lock_s + 1 if locked[k] else 0
        spin_s = spin_s + 1 if spinning[k] else 0
        if lock_s == 1 or spin_s == 1:
            rear_side = sgn(phi[k])
        # LO, LS (monitor.cpp, steep_lock_onset, steep_lock_beyond_turn): judged at the lock's first locked
        # sample, lasting while the lock does
        if lock_s <= 1:
            onset_steep = (lock_s == 1 and thr["rear_lock_onset_lean_deg"] > 0.0 and
                           abs(phi[k]) >= thr["rear_lock_onset_lean_deg"] and phid[k] * sgn(phi[k]) > 0.0 and
                           (thr["rear_lock_onset_imbalance_deg"] <= -90.0 * DEG or
                            rimb[k] >= thr["rear_lock_onset_imbalance_deg"]))
        rate = abs(phid[k])
        rolling = rate >= thr["roll_rate_deg_s"] and tti[k] <= thr["horizon"]
        diverging = rolling and rimb[k] >= thr["roll_imbalance_deg"]
        leaning = abs(phi[k]) >= thr["lean_min_deg"]
        recent_f, recent_r = since[0] <= mem, since[1] <= mem
        d = sgn(phid[k])
        inward, outward = d != 0 and d == sat_side, d != 0 and d == -sat_side
        rear_slide = recent_r and rear_alone and held
        long_rs = recent_r and slide[1] >= thr["rear_slide_lowside"] and (
            thr["rear_slide_lowside_memory"] <= 0.0 or since[1] <= thr["rear_slide_lowside_memory"])
        # front_force_imbalance (docs/danger_history.md, "Leads and false warnings on the 35 tuning runs")
        uncarried = thr["front_force_imbalance_deg"] <= -90.0 * DEG or fimb[k] * sat_side >= thr["front_force_imbalance_deg"]
        # K: the lock deferred unless rolling in fast (docs/danger_history.md, "Monitor rules chosen on 193 runs")
        lock_decided = (thr["rear_lock_roll_rate_deg_s"] <= 0.0 or rate >= thr["rear_lock_roll_rate_deg_s"] or
                        (thr["rear_lock_class_bound"] > 0.0 and lock_s >= lock_bound))
        rear_held = bool(spinning[k]) or (lock_s >= lock_needed and lock_decided) or onset_steep
        rear_inward = d != 0 and d == rear_side
        # the front slide and the highside's snap rate (docs/danger_history.md, "Monitor rules chosen on 55 runs")
        rate_fs = rate >= thr["front_slide_roll_rate_deg_s"]
        front_slide = thr["front_slide_roll_rate_deg_s"] > 0.0 and s0 and inward and rolling and rate_fs and bool(sbi[k])
        bA = (not rear_slide) and uncarried and s0  # front saturated, the ground's force leaving the lean uncarried
        bB = (not rear_slide) and uncarried and diverging and inward and recent_f  # diverging to the front's side
        bC = (not rear_slide) and front_slide  # front slide
        bD = diverging and inward and long_rs  # long rear slide
        bE = rolling and rear_inward and rear_held  # rear locked or spinning
        lowside = leaning and (bA or bB or bC or bD or bE)
        rate_hs = rate >= thr["highside_roll_rate_deg_s"]
        highside = rear_slide and rolling and outward and rate_hs
        growing = phi[k] * phid[k] > 0.0
        unsat = (not recent_f) and (not recent_r)
        fleaning = abs(phi[k]) >= fall_lean
        # the capsize out of a steady turn (docs/danger_history.md, "Monitor rules chosen on 85 runs")
        capsize = (thr["fall_stop_imbalance_deg"] > 0.0 and fleaning and growing and rolling and bool(sbi[k]) and
                   rimb[k] >= thr["fall_stop_imbalance_deg"] and unsat)
        caps = caps + 1 if capsize else 0
        # SC, the slow capsize (docs/danger_history.md, "A slow-capsize fall rule"): below
        # slow_capsize_speed the capsize's condition at any roll imbalance, held slow_capsize_latency
        slowcap = (thr["slow_capsize_speed"] > 0.0 and speed[k] < thr["slow_capsize_speed"] and fleaning and
                   growing and rolling and bool(sbi[k]) and unsat)
        slow_s = slow_s + 1 if slowcap else 0
        fall_div = diverging and (not thr["fall_needs_stops_beyond_impact"] or bool(sbi[k]))  # candidate FS
        if k > 0:  # the first sample has no previous lean: both low-passes stay 0 there
            lp_lean += g_follow * ((phi[k] - phi[k - 1]) / dt - lp_lean)
            lp_roll += g_follow * (phid[k] - lp_roll)
        sr = sgn(phid[k])
        follows = thr["fall_lean_follow"] <= 0.0 or lp_lean * sr >= thr["fall_lean_follow"] * lp_roll * sr
        fall = fleaning and growing and unsat and follows and (fall_div or caps >= capsize_needed or slow_s >= slow_needed)
        cond = [lowside and not highside, highside, fall]
        # the first class raised holds (one event); candidate H: and for class_hold after its release
        anyw = act[0] or act[1] or act[2]
        block = last_w if (hold_n is not None and not anyw and last_w >= 0 and k - last_off <= hold_n) else -1
        # CL: within highside_hold of the last sample a highside was up, none up, only the highside
        thrown = throw_n is not None and not anyw and last_w == 1 and k - last_off <= throw_n
        for w in range(3):  # WarningLatch::update
            c = cond[w] and (not anyw or act[w]) and (block < 0 or w == block) and (not thrown or w == 1)
            if c != act[w]:
                run[w] += 1
                if run[w] >= (on[w] if c else off):
                    act[w] = c
                    run[w] = 0
            else:
                run[w] = 0
        for w in range(3):
            if act[w]:
                last_w, last_off = w, k
        W[k] = act
        for key, v in (("low", cond[0]), ("high", cond[1]), ("fall", cond[2]), ("A", leaning and bA),
                       ("B", leaning and bB), ("C", leaning and bC), ("D", leaning and bD), ("E", leaning and bE),
                       ("fallD", fall and fall_div), ("fallC", fall and not fall_div), ("leaning", leaning),
                       ("fleaning", fleaning), ("not_rear_slide", not rear_slide), ("uncarried", uncarried),
                       ("sat_f", s0), ("rolling", rolling), ("diverging", diverging), ("inward", inward),
                       ("outward", outward), ("recent_f", recent_f), ("long_rs", long_rs),
                       ("rear_inward", rear_inward), ("rear_held", rear_held), ("rate_front_slide", rate_fs),
                       ("sbi", bool(sbi[k])), ("rear_slide", rear_slide), ("rate_highside", rate_hs),
                       ("growing", growing), ("unsat", unsat), ("capsize", caps >= capsize_needed),
                       ("slowcap_raw", slowcap), ("slowcap", slow_s >= slow_needed),
                       ("follows", follows)):
            tr[key].append(bool(v))
    return W, tr


# sub-conditions of each branch whose latest rise is the binding gate (replay()'s trace keys)
GATES = {"A": ("leaning", "not_rear_slide", "uncarried", "sat_f"),
         "B": ("leaning", "not_rear_slide", "uncarried", "diverging", "inward", "recent_f"),
         "C": ("leaning", "not_rear_slide", "sat_f", "inward", "rolling", "rate_front_slide", "sbi"),
         "D": ("leaning", "diverging", "inward", "long_rs"),
         "E": ("leaning", "rolling", "rear_inward", "rear_held"),
         "high": ("rear_slide", "rolling", "outward", "rate_highside"),
         "fallD": ("fleaning", "growing", "unsat", "diverging", "sbi", "follows"),
         "fallC": ("fleaning", "growing", "unsat", "capsize", "slowcap", "follows")}


# the thresholds (or state) each trace key stands for, as the screen prints them
GATE_NAMES = {"leaning": "lean_min_deg", "fleaning": "lean_min_deg or fall_lean_min_deg (the fall lean gate)", "not_rear_slide": "no rear slide",
              "uncarried": "front_force_imbalance_deg", "sat_f": "the front's saturation flag",
              "rolling": "roll_rate_deg_s / horizon", "diverging": "roll_imbalance_deg (diverging)",
              "inward": "rolling in to the saturation's side", "outward": "rolling out",
              "recent_f": "front saturated within memory", "long_rs": "rear_slide_lowside (long rear slide)",
              "rear_inward": "rolling in to the rear's side", "rear_held": "rear_lock_lowside / K (rear held)",
              "rate_front_slide": "front_slide_roll_rate_deg_s", "sbi": "stops_beyond_impact",
              "rear_slide": "a rear slide of its own", "rate_highside": "highside_roll_rate_deg_s",
              "growing": "the lean growing", "unsat": "no tyre saturated within memory",
              "capsize": "fall_stop_imbalance_deg / fall_turn_latency (capsize)",
              "slowcap": "slow_capsize_speed / slow_capsize_latency (slow capsize)",
              "follows": "fall_lean_follow (the lean follows its roll)"}


def judge(W, t, r, arm):
    """bridge/danger/src/monitor_pass.cpp `judge()`: onsets from arm on, before the impact; before the
    cause onset they are early (false) warnings."""
    safe = r["label"] == "safe"
    t_stop = 1e300 if safe else r["t_impact_s"]
    tc = r.get("t_cause_s")
    t_c = -1e300 if safe else (tc if tc is not None and not r.get("cause_after_impact") else -1.0)
    want = WANT.get(r["label"], -1)
    d = dict(detected=False, lead=-1.0, first_class=-1, wrong=False, onsets=0, early=0, k_warn=-1)
    prev = [False] * 3
    for k in range(len(t)):
        if not t[k] < t_stop:
            break
        for w in range(3):
            on = bool(W[k, w]) and t[k] >= arm
            if on and not prev[w]:
                d["onsets"] += 1
                if t[k] < t_c:
                    d["early"] += 1
                else:
                    if d["first_class"] < 0:
                        d["first_class"] = w
                    if w == want and not d["detected"]:
                        d["detected"], d["lead"], d["k_warn"] = True, r["t_impact_s"] - t[k], k
                    if w != want:
                        d["wrong"] = True
            prev[w] = on
    return d


def binding(tr, d, want):
    """The branch true where the unbroken condition that raised the first correct warning began, and
    its sub-condition that became true last (the binding gate) with its time index."""
    key = ("low", "high", "fall")[want]
    kc = d["k_warn"]
    while kc > 0 and tr[key][kc - 1]:
        kc -= 1
    br = [b for b in (("A", "B", "C", "D", "E"), ("high",), ("fallD", "fallC"))[want] if tr[b][kc]]
    if not br:
        return "?", "?", kc
    best, kb = None, -1
    for g in GATES[br[0]]:
        if not tr[g][kc]:  # not part of the branch here (sbi of fallD without the FS key)
            continue
        j = kc
        while j > 0 and tr[g][j - 1]:
            j -= 1
        if j > kb:
            best, kb = g, j
    return "+".join(br), best, kb


def longest(mask):
    best = cur = 0
    for v in mask:
        cur = cur + 1 if v else 0
        best = max(best, cur)
    return best


class Replay:
    def __init__(self, run_dir, thr, arm):
        self.runs = load_runs(run_dir)
        self.thr, self.arm = thr, arm
        # the static rear load the loaded gate compares with (module docstring)
        self.f_rz_static = float(np.median([tr["F_rz"][0] for _, _, tr in self.runs.values()]))

    def dt(self, name):
        """The monitor's step 1 / sample_rate_hz (DangerModel::dt) from the log's whole-hertz rate."""
        t = self.runs[name][1]["time"]
        return 1.0 / round((len(t) - 1) / (t[-1] - t[0]))

    def one(self, name, p, thr=None):
        r, m, tr = self.runs[name]
        t = m["time"]
        W, trace = replay(m, tr["F_rz"], self.f_rz_static, p, thr or self.thr, self.dt(name))
        return W, trace, judge(W, t, r, self.arm)


def cmd_validate(rp):
    bad = False
    total = 0
    for p in PASSES:
        runs_ok = samp_bad = judge_bad = 0
        first = None
        for name in sorted(rp.runs):
            r, m, _ = rp.runs[name]
            W, _, d = rp.one(name, p)
            ref = np.stack([m[f"{p}_warn_{c}"] > 0.5 for c in CLASSES], 1)
            nb = int(np.count_nonzero((W != ref).any(1)))
            s = r["truth_states"] if p == "truth" else r["estimates"][p]
            jd = (s["detected"] != d["detected"] or s["first_class"] != d["first_class"] or
                  s["wrong_class"] != d["wrong"] or s["onsets"] != d["onsets"] or s["early"] != d["early"] or
                  (d["detected"] and abs(s["lead_s"] - d["lead"]) > LEAD_TOL))
            samp_bad += nb
            judge_bad += jd
            runs_ok += nb == 0 and not jd
            if (nb or jd) and first is None:
                first = name
            total += len(W)
        n = len(rp.runs)
        print(f"{p:5s}: {runs_ok}/{n} runs match (warning columns sample for sample and summary.json's detection, "
              f"lead, first class, wrong class, onsets, early); {samp_bad} samples differ, {judge_bad} runs' summary differs"
              + (f"; first: {first}" if first else "")
              + ("" if p in JUDGED else " (not judged: its rear's load gate is its own estimate's)"))
        bad |= p in JUDGED and runs_ok != n
    print(f"{total} samples replayed over {len(PASSES)} passes; static rear load {rp.f_rz_static:.2f} N")
    return 1 if bad else 0


def fms(x):
    return "-" if x is None else "%.2f" % (1000.0 * x)


def cmd_screen(rp, sets):
    thr = rp.thr
    shown = [f"{k}={'true' if v is True else '%g' % (v / DEG if CANDIDATES[k] == 'deg' else v)}"
             for k, v in thr.items() if k in CANDIDATES and v not in (None, False)]
    print("candidate keys: " + (", ".join(shown) or "none (the shipped monitor)") + "; --set: "
          + (" ".join(sets) or "none") + f"; front_slide_roll_rate_deg_s {thr['front_slide_roll_rate_deg_s'] / DEG:g}")
    for p in PASSES:
        res = {}
        for name in sorted(rp.runs):
            W, tr, d = rp.one(name, p)
            res[name] = (W, tr, d)
        note = "" if p in JUDGED else " (approximate: the rear's load gate from the plant)"
        print(f"== {p}{note}")
        for split in ("all", "tuning", "held_out"):
            parts = []
            for c in CLASSES + ("all",):
                rs = [n_ for n_ in rp.runs if rp.runs[n_][0]["label"] != "safe" and
                      (c == "all" or rp.runs[n_][0]["label"] == c) and (split == "all" or rp.runs[n_][0]["split"] == split)]
                cl = [n_ for n_ in rs if res[n_][2]["detected"] and res[n_][2]["first_class"] == WANT[rp.runs[n_][0]["label"]]
                      and not res[n_][2]["wrong"]]
                leads = [res[n_][2]["lead"] for n_ in rs if res[n_][2]["detected"]]
                parts.append(f"{c} {len(cl)}/{len(rs)} classed, lead min {fms(min(leads) if leads else None)} "
                             f"med {fms(float(np.median(leads)) if leads else None)} ms")
            print(f"  {split:8s}: " + "; ".join(parts))
        short = []
        for n_ in sorted(rp.runs):
            r = rp.runs[n_][0]
            W, tr, d = res[n_]
            if r["label"] == "safe" or not d["detected"] or d["lead"] >= SHORT_LEAD - LEAD_TOL:
                continue
            br, gate, kb = binding(tr, d, WANT[r["label"]])
            t = rp.runs[n_][1]["time"]
            short.append(f"{n_} ({r['split']}) {fms(d['lead'])} ms: {br}, {GATE_NAMES.get(gate, gate)} "
                         f"(true from {fms(r['t_impact_s'] - t[kb])} ms)")
        print(f"  under 150 ms ({len(short)}; rule, binding gate, ms before the impact):")
        for line in short:
            print("    " + line)
        safe = [n_ for n_ in sorted(rp.runs) if rp.runs[n_][0]["label"] == "safe"]
        fw = sum(res[n_][2]["onsets"] for n_ in safe)
        fired = [n_ for n_ in safe if res[n_][2]["onsets"]]
        print(f"  safe runs: {fw} false-warning onsets on {len(fired)} of {len(safe)} runs" +
              (": " + ", ".join(fired) if fired else ""))
        marg = []
        for n_ in safe:
            W, tr, d = res[n_]
            armed = rp.runs[n_][1]["time"] >= rp.arm
            lat = [samples_of(thr[k], rp.dt(n_)) for k in ("latency", "latency", "fall_latency")]
            row = []
            for w, key in enumerate(("low", "high", "fall")):
                others = W[:, [j for j in range(3) if j != w]].any(1)
                row.append(longest(np.array(tr[key]) & armed & ~others))
            i = max(range(3), key=lambda j: row[j] / lat[j])
            marg.append((row[i] / lat[i], n_, CLASSES[i], row[i], lat[i], bool(d["onsets"])))
        marg.sort(key=lambda x: -x[0])
        if thr["slow_capsize_speed"] > 0.0:  # SC's margin: its raw condition's longest unbroken run on a safe run
            sc = max((longest(np.array(res[n_][1]["slowcap_raw"]) & (rp.runs[n_][1]["time"] >= rp.arm)), n_) for n_ in safe)
            print(f"  slow capsize: longest unbroken condition on a safe run {sc[0]} samples ({sc[1]}); "
                  f"latency {samples_of(thr['slow_capsize_latency'], rp.dt(safe[0]))} samples")
        print("  safe runs' closest margins (longest unbroken condition after the arm time, no other warning up, / "
              "latency samples): " + "; ".join(f"{n_} {c} {a}/{b}{' FIRED' if f else ''}" for _, n_, c, a, b, f in marg))
    return 0


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("command", choices=("validate", "screen"))
    ap.add_argument("run_dir", help="a moto danger --out directory")
    ap.add_argument("--thresholds", default="data/danger/thresholds.toml")
    ap.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                    help="a candidate key or a replayed threshold (module docstring); repeatable")
    ap.add_argument("--arm-time", type=float, default=1.0, help="s: warnings before it are not counted "
                    "(DangerOptions::arm_time, the benchmark's arming)")
    a = ap.parse_args()
    thr = apply_sets(load_thresholds(a.thresholds), a.set)
    rp = Replay(a.run_dir, thr, a.arm_time)
    sys.exit(cmd_validate(rp) if a.command == "validate" else cmd_screen(rp, a.set))


if __name__ == "__main__":
    main()
