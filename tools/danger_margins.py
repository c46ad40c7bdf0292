#!/usr/bin/env python3
"""Margins of criterion (3) of docs/danger_history.md, "Monitor rules chosen on 85 runs", re-derived from a
`moto danger` output directory (its summary.json and every run's monitor.csv).

Usage (from the repository root, on a run with the new keys absent, i.e. every rule of that
section off, so that each rule's condition is counted as the unchanged monitor saw it):

    python3 tools/danger_margins.py <moto danger --out directory> [--thresholds data/danger/thresholds.toml]
        [--columns ekf,ukf]

The thresholds file gives the rules' values (gate, latencies, memory); the monitor's own state
(time since each tyre's last saturation, the rear slide's onset and time, the side of the last
saturation onset) is rebuilt from monitor.csv's saturation flags the way estimator/src/danger/
monitor.cpp's `warnings` does. Python 3.11 or newer (tomllib), standard library only. Bad input
(a missing file, an unknown column, a thresholds file without the keys) is one line and exit code 2.
Prints, per column:

H2 (capsize, fall_stop_imbalance_deg and fall_turn_latency): the capsize condition without its
gate (leaning, the lean growing, rolling, stops_beyond_impact, no tyre saturated within memory)
and with it; the longest unbroken run of the gated condition on each safe run and on each lowside
and highside before its first warning when that warning is of the run's class (else to the end);
the safe samples of the ungated condition whose roll_imbalance lies within 20 % of the gate.

W (rear_slide_min): the rear saturation episodes begun with the front neither saturated nor
saturated within memory (a rear slide of its own), their lengths in samples on the safe runs.

Q (rear_slide_lowside_memory): the long rear slide's lowside branch without the new gate (leaning,
diverging, rolling in to the side of the last saturation onset, the rear's slide at least
rear_slide_lowside long and the rear saturated within memory); the time since the rear's last
saturated sample: on the safe runs at the first sample of each stretch of it, the smallest per run;
on the dangerous runs at every sample it holds (the whole log, to the impact), the largest per run.

S (slip_min_speed, docs/danger_history.md "Monitor rules chosen on 128 runs"): the samples with a tyre
saturated at a speed below 1.2 slip_min_speed (20 % above the gate), on the safe runs and on the
dangerous runs before their first correct warning, and the lowest speed of a saturated sample on a
safe run. The speed is the one the gate reads, the largest of the column's |v_x| and wheel rim speeds
(monitor.csv's `<col>_speed`);
a monitor.csv without that column (written before it) is counted as a run without a speed.

F (front_slide_min, the same section): the front saturation episodes that enter the rear-slide
judgement (begun within common_slide of a rear onset, the rear saturated; saturated at a rear
onset; or ended within memory before a rear onset), their lengths in samples on the safe runs and on the dangerous runs.

K (rear_lock_roll_rate_deg_s and rear_lock_class_bound, docs/danger_history.md "Monitor rules chosen on 193
runs"): the rear-lock lowside's condition without K (leaning, rolling in to the side leaned at the
lock's onset, the rear locked, kappa_r <= -kappa_lock at a speed the slip gate reads, for
rear_lock_lowside); on the safe runs its samples, their largest inward roll rate and longest lock; on
the highsides, before their first correct warning (else to the impact), the largest inward roll rate
and longest lock of its samples, and the longest unbroken run of the condition with K (the rate
reached or the lock held the bound), against the latency. The wheel's load (lift_fraction) is not in
monitor.csv: every wheel counts as loaded.

G (fall_saturation_min, the same section): the unbroken saturation episodes of either tyre, their
lengths in samples, on the safe runs; those within 20 % of fall_saturation_min, and of them those
followed within memory by the fall condition without its saturation bar (leaning, the lean growing,
diverging, or the capsize condition's other parts), the episodes the threshold decides.
"""
import argparse
import csv
import json
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import danger_tool_io  # noqa: E402  (bad input and the thresholds file, shared with the other danger tool)

DEG = math.pi / 180.0
CLASS_OF = {"lowside": 0, "highside": 1, "fall": 2}


def fail(msg):
    """Bad input: one line naming the file or option and what is allowed, exit code 2."""
    danger_tool_io.fail("danger_margins.py", msg)


def load_thresholds(path):
    t = danger_tool_io.read_thresholds_toml(path, "danger_margins.py")
    try:
        return thresholds_of(t)
    except (KeyError, TypeError, AttributeError) as e:
        fail(f"--thresholds: {path!r} lacks or mistypes {e}: [roll] needs lean_min_deg, roll_rate_deg_s, "
             "horizon, roll_imbalance_deg, [timing] memory, common_slide, rear_slide_lowside, all numbers, "
             "and a [friction] table")


def thresholds_of(t):
    """The rules' values from a parsed thresholds file (angles in rad, times in s)."""
    r, tm = t["roll"], t["timing"]
    return {
        "lean_min": r["lean_min_deg"] * DEG,
        "roll_rate": r["roll_rate_deg_s"] * DEG,
        "horizon": r["horizon"],
        "roll_imbalance": r["roll_imbalance_deg"] * DEG,
        "gate": r.get("fall_stop_imbalance_deg", 0.0) * DEG,
        "memory": tm["memory"],
        "common_slide": tm["common_slide"],
        "front_slide_min": tm.get("front_slide_min", 0.0),
        "slip_min_speed": t["friction"].get("slip_min_speed", 0.0),
        "rear_slide_min": tm.get("rear_slide_min", 0.0),
        "rear_slide_lowside": tm["rear_slide_lowside"],
        "fall_turn_latency": tm.get("fall_turn_latency", 0.0),
        "kappa_lock": t["friction"]["kappa_lock"],
        "rear_lock_lowside": tm["rear_lock_lowside"],
        "latency": tm["latency"],
        "rear_lock_roll_rate": r.get("rear_lock_roll_rate_deg_s", 0.0) * DEG,
        "rear_lock_class_bound": tm.get("rear_lock_class_bound", 0.0),
        "fall_saturation_min": tm.get("fall_saturation_min", 0.0),
    }


def sgn(x):
    return (x > 0) - (x < 0)


def read_column(path, col):
    """monitor.csv's rows of one column as dicts of floats (keys without the column prefix and unit)."""
    try:
        with open(path, newline="") as f:
            rows = list(csv.reader(f))
    except OSError as e:
        fail(f"cannot read {path!r}: {e.strerror} (allowed: a moto danger --out directory)")
    head = [h.split(" [")[0] for h in rows[0]] if rows else []
    pre = col + "_"
    idx = {h[len(pre):]: i for i, h in enumerate(head) if h.startswith(pre)}
    if "time" not in head or not idx or len(rows) < 2:
        fail(f"{path!r}: no 'time' column, no '{pre}*' columns or fewer than two samples "
             "(allowed: a moto danger monitor.csv)")
    t_i = head.index("time")
    try:
        return [dict({k: float(r[i]) for k, i in idx.items()}, time=float(r[t_i])) for r in rows[1:]]
    except (ValueError, IndexError):
        fail(f"{path!r}: a row that is not {len(head)} numbers (allowed: a moto danger monitor.csv)")


def walk(rows, thr):
    """Per sample: the monitor's saturation memory rebuilt and the rules' conditions (no latency)."""
    dt = rows[1]["time"] - rows[0]["time"]
    front_eps = front_episodes(rows, thr, dt)
    since = [1e9, 1e9]
    slide_r = 0.0
    side = 0
    episode = None  # [start index, length, rear alone]
    out = []
    for i, s in enumerate(rows):
        sat = [s["saturated_f"] > 0.5, s["saturated_r"] > 0.5]
        rear_alone_onset = None
        for k in (0, 1):
            if sat[k] and since[k] > 0.0:  # onset
                side = sgn(s["phi"])
                if k == 1:
                    slide_r = 0.0
                    rear_alone_onset = not sat[0] and since[0] > thr["memory"]
            if k == 1 and sat[1]:
                slide_r += dt
            since[k] = 0.0 if sat[k] else since[k] + dt
        if rear_alone_onset is not None:
            episode = [i, 0, rear_alone_onset]
        ended = None
        if sat[1] and episode is not None:
            episode[1] += 1
        elif episode is not None:
            ended, episode = episode, None
        phi, rate = s["phi"], s["phi_dot"]
        leaning = abs(phi) >= thr["lean_min"]
        rolling = abs(rate) >= thr["roll_rate"] and s["time_to_impact"] <= thr["horizon"]
        recent = [since[0] <= thr["memory"], since[1] <= thr["memory"]]
        capsize_base = (leaning and phi * rate > 0.0 and rolling and s["stops_beyond_impact"] > 0.5
                        and not recent[0] and not recent[1])
        diverging = rolling and s["roll_imbalance"] >= thr["roll_imbalance"]
        inward = sgn(rate) != 0 and sgn(rate) == side
        long_branch = leaning and diverging and inward and recent[1] and slide_r >= thr["rear_slide_lowside"]
        out.append({"time": s["time"], "capsize_base": capsize_base, "imbalance": s["roll_imbalance"],
                    "long_branch": long_branch, "since_r": since[1], "ended": ended})
    if episode is not None:
        out[-1]["ended"] = episode
    lock_walk(rows, thr, dt, out)
    return out, dt, front_eps


def lock_walk(rows, thr, dt, out):
    """K and G: per sample, the rear-lock lowside's condition without K ("lock_base"), its inward roll
    rate and lock length, the condition with K ("lock_k"); the fall condition without its saturation
    bar ("fall_free"). monitor.cpp's `warnings` rebuilt from monitor.csv (every wheel loaded)."""
    lock, side = 0, 0
    n_lock = max(1, round(thr["rear_lock_lowside"] / dt))
    n_bound = max(1, round(thr["rear_lock_class_bound"] / dt))
    for s, x in zip(rows, out):
        read = "speed" not in s or s["speed"] >= thr["slip_min_speed"]
        lock = lock + 1 if read and s["kappa_r"] <= -thr["kappa_lock"] else 0
        if lock == 1:
            side = sgn(s["phi"])
        phi, rate = s["phi"], s["phi_dot"]
        leaning = abs(phi) >= thr["lean_min"]
        rolling = abs(rate) >= thr["roll_rate"] and s["time_to_impact"] <= thr["horizon"]
        base = leaning and rolling and sgn(rate) != 0 and sgn(rate) == side and lock >= n_lock
        decided = (thr["rear_lock_roll_rate"] <= 0.0 or abs(rate) >= thr["rear_lock_roll_rate"] or
                   (thr["rear_lock_class_bound"] > 0.0 and lock >= n_bound))
        growing = phi * rate > 0.0
        capsize_free = leaning and growing and rolling and s["stops_beyond_impact"] > 0.5 and thr["gate"] > 0.0 and \
            s["roll_imbalance"] >= thr["gate"]
        diverging = rolling and s["roll_imbalance"] >= thr["roll_imbalance"]
        x.update(lock_base=base, lock_k=base and decided, lock=lock, rate_in=abs(rate),
                 fall_free=leaning and growing and (diverging or capsize_free))


def saturation_episodes(rows, w, thr, dt):
    """G: (length in samples, start index, followed within memory by the free fall condition) of
    each tyre's unbroken saturations."""
    eps = []
    n_mem = round(thr["memory"] / dt)
    for key in ("saturated_f", "saturated_r"):
        sat = [r[key] > 0.5 for r in rows]
        i = 0
        while i < len(rows):
            if not sat[i]:
                i += 1
                continue
            j = i
            while j < len(rows) and sat[j]:
                j += 1
            eps.append((j - i, i, any(x["fall_free"] for x in w[i:j + n_mem])))
            i = j
    return eps


def front_episodes(rows, thr, dt):
    """F: (start index, length in samples) of the front's unbroken saturations that enter the
    rear-slide judgement: begun with the rear saturated within common_slide of its onset, saturated
    at a rear onset (the onset's "front saturated now"), or ended within memory before a rear onset."""
    sat_f = [s["saturated_f"] > 0.5 for s in rows]
    sat_r = [s["saturated_r"] > 0.5 for s in rows]
    rear_on = [i for i in range(len(rows)) if sat_r[i] and (i == 0 or not sat_r[i - 1])]
    eps, i = [], 0
    while i < len(rows):
        if not sat_f[i]:
            i += 1
            continue
        j = i
        while j < len(rows) and sat_f[j]:
            j += 1
        on_before = [r for r in rear_on if r <= i]
        common = bool(on_before) and all(sat_r[on_before[-1]:i + 1]) and (i - on_before[-1]) * dt <= thr["common_slide"] + 0.5 * dt
        before_rear = any(j - 1 < r and (r - (j - 1)) * dt <= thr["memory"] for r in rear_on)
        spanning = any(i < r <= j - 1 for r in rear_on)
        if common or before_rear or spanning:
            eps.append((i, j - i))
        i = j
    return eps


def longest(flags):
    best = cur = 0
    for f in flags:
        cur = cur + 1 if f else 0
        best = max(best, cur)
    return best


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("out", help="a moto danger --out directory (summary.json, <run>/monitor.csv)")
    ap.add_argument("--thresholds", default="data/danger/thresholds.toml")
    ap.add_argument("--columns", default="ekf,ukf")
    a = ap.parse_args()
    thr = load_thresholds(a.thresholds)
    summary = os.path.join(a.out, "summary.json")
    try:
        with open(summary) as f:
            runs = sorted(json.load(f)["runs"], key=lambda r: r["scenario"])
    except OSError as e:
        fail(f"cannot read {summary!r}: {e.strerror} (allowed: a moto danger --out directory)")
    except (ValueError, KeyError, TypeError) as e:
        fail(f"{summary!r} is not a moto danger summary (a 'runs' list of scenario, label, estimates): {e}")
    # The columns: the passes every run has in its estimates, and truth when every run has truth_states.
    allowed = sorted(set.intersection(*(set(r["estimates"]) for r in runs))) if runs else []
    if runs and all("truth_states" in r for r in runs):
        allowed.append("truth")
    columns = a.columns.split(",")
    for col in columns:
        if col not in allowed:
            fail(f"--columns: {col!r} is not a pass of {summary} (allowed: {', '.join(allowed)})")
    gate = thr["gate"]
    for col in columns:
        near, base_n, near_runs = 0, 0, set()
        cap_safe, cap_danger, episodes, q_safe, q_danger = [], [], [], [], []
        s_near, s_low, f_safe, f_danger, no_speed = [], [], [], [], 0
        k_safe, k_high, g_eps = [], [], []
        for run in runs:
            name, label = run["scenario"], run["label"]
            est = run["estimates"][col] if col in run["estimates"] else run["truth_states"]
            rows = read_column(os.path.join(a.out, name, "monitor.csv"), col)
            w, dt, f_eps = walk(rows, thr)
            own = label != "safe" and est["detected"] and est["first_class"] == CLASS_OF[label]
            t_end = est["first_warning_s"] if own else math.inf
            before = [x for x in w if x["time"] < t_end - 0.5 * dt]
            gated = [x["capsize_base"] and x["imbalance"] >= gate for x in before]
            n_before = len(before)
            (f_safe if label == "safe" else f_danger).extend(
                (n, name, rows[i0]["time"]) for i0, n in f_eps if label == "safe" or i0 < n_before)
            if "speed" not in rows[0]:
                no_speed += 1
            else:
                for r in rows[:n_before]:
                    v = r["speed"]  # [m/s] the column's |v_x|, what slip_min_speed gates
                    if not (r["saturated_f"] > 0.5 or r["saturated_r"] > 0.5):
                        continue
                    if abs(v) < 1.2 * thr["slip_min_speed"]:
                        s_near.append((label, name, r["time"], abs(v)))
                    if label == "safe":
                        s_low.append((abs(v), name, r["time"]))
            lk = [x for x in before if x["lock_base"]]
            if label == "safe":
                k_safe.extend((x["rate_in"], x["lock"], name, x["time"]) for x in lk)
                g_eps.extend((n, name, rows[i0]["time"], fall) for n, i0, fall in saturation_episodes(rows, w, thr, dt))
            elif label == "highside" and lk:
                k_high.append((max(x["rate_in"] for x in lk), max(x["lock"] for x in lk),
                               longest([x["lock_k"] for x in before]), name))
            if label == "safe":
                cap_safe.append((longest(gated), name))
                for x in w:
                    if x["capsize_base"]:
                        base_n += 1
                        if abs(x["imbalance"] - gate) <= 0.2 * gate:
                            near += 1
                            near_runs.add(name)
                    if x["ended"] is not None and x["ended"][2]:
                        episodes.append((x["ended"][1], name, rows[x["ended"][0]]["time"]))
            elif label in ("lowside", "highside"):
                cap_danger.append((longest(gated), name))
            if label == "safe":
                starts = [x["since_r"] for j, x in enumerate(w) if x["long_branch"] and (j == 0 or not w[j - 1]["long_branch"])]
                if starts:
                    q_safe.append((min(starts), name))
            else:
                held = [x["since_r"] for x in w if x["long_branch"]]
                if held:
                    q_danger.append((max(held), name))
        n_lat = round(thr["fall_turn_latency"] / dt)
        print(f"[{col}] H2: gate {gate / DEG:g} deg, fall_turn_latency {n_lat} samples")
        print(f"  longest capsize condition, safe runs: " +
              ", ".join(f"{n} {r}" for n, r in sorted(cap_safe, reverse=True)[:3]))
        print(f"  longest before the first correct warning, lowsides and highsides: " +
              ", ".join(f"{n} {r}" for n, r in sorted(cap_danger, reverse=True)[:3]))
        print(f"  safe samples of the ungated condition: {base_n}; roll_imbalance within 20 % of the gate: "
              f"{near} on {len(near_runs)} runs")
        n_min = round(thr["rear_slide_min"] / dt)
        short = sorted(episodes)[:12]
        print(f"[{col}] W: rear_slide_min {n_min} samples; shortest rear-alone episodes on safe runs: " +
              ", ".join(f"{n} ({r} {t:.3f} s)" for n, r, t in short))
        print(f"[{col}] Q: long-slide branch starts, time since the rear's last saturation [s]: safe (min per run) " +
              ", ".join(f"{s:.3f} {r}" for s, r in sorted(q_safe)[:4]) + "; dangerous (max per run, of the runs it holds on) " +
              ", ".join(f"{s:.3f} {r}" for s, r in sorted(q_danger, reverse=True)[:4]))
        v_gate = thr["slip_min_speed"]
        near_safe = [x for x in s_near if x[0] == "safe"]
        near_danger = [x for x in s_near if x[0] != "safe"]
        print(f"[{col}] S: slip_min_speed {v_gate:g} m/s; saturated samples below {1.2 * v_gate:g} m/s: safe "
              f"{len(near_safe)} on {len({x[1] for x in near_safe})} runs, dangerous before the first correct "
              f"warning {len(near_danger)} on {len({x[1] for x in near_danger})} runs "
              f"({', '.join(sorted({x[1] for x in near_danger}))}); lowest speed of a saturated safe sample: " +
              (f"{min(s_low)[0]:.3f} m/s ({min(s_low)[1]} {min(s_low)[2]:.3f} s)" if s_low else "none") +
              (f"; {no_speed} runs without a '{col}_speed' column" if no_speed else ""))
        n_f = round(thr["front_slide_min"] / dt)
        for what, eps in (("safe", f_safe), ("dangerous, before the first correct warning", f_danger)):
            near_f = [e for e in eps if abs(e[0] - n_f) <= 0.2 * n_f]
            print(f"[{col}] F: front_slide_min {n_f} samples; {what}: {len(eps)} front episodes in the rear-slide "
                  f"judgement, shortest " + ", ".join(f"{n} ({r} {t:.3f} s)" for n, r, t in sorted(eps)[:6]) +
                  f"; within 20 % of {n_f} samples: {len(near_f)}" +
                  "".join(f" ({n} {r} {t:.3f} s)" for n, r, t in near_f[:6]))
        n_lat = max(1, round(thr["latency"] / dt))
        rate, n_bound = thr["rear_lock_roll_rate"], round(thr["rear_lock_class_bound"] / dt)
        print(f"[{col}] K: rear_lock_roll_rate {rate / DEG:g} deg/s, rear_lock_class_bound {n_bound} samples; safe: "
              f"{len(k_safe)} samples of the lock condition" +
              (f", largest inward roll rate {max(k_safe)[0] / DEG:.1f} deg/s, longest lock {max(x[1] for x in k_safe)}"
               if k_safe else ""))
        print(f"[{col}] K: highsides with the lock condition before their first correct warning: {len(k_high)}; "
              f"largest inward roll rate, longest lock, longest run with K (latency {n_lat}): " +
              ", ".join(f"{r / DEG:.1f} deg/s {n} {m} {name}" for r, n, m, name in sorted(k_high, reverse=True)[:12]))
        n_g = round(thr["fall_saturation_min"] / dt)
        near_g = [e for e in g_eps if abs(e[0] - n_g) <= 0.2 * n_g]
        print(f"[{col}] G: fall_saturation_min {n_g} samples; safe: {len(g_eps)} saturation episodes; within 20 % of "
              f"{n_g} samples: {len(near_g)}, of them followed within memory by the fall condition: "
              f"{sum(1 for e in near_g if e[3])}" +
              "".join(f" ({n} {r} {t:.3f} s)" for n, r, t, fall in near_g if fall)[:600])
    return 0


if __name__ == "__main__":
    sys.exit(main())
