#!/usr/bin/env python3
"""The rider's release bound of a rear-brake (or engine-brake) lowside, from the plant's truth alone.

A held rear brake in a lean ends in a lowside; the same brake released earlier may end safe or in a
highside. Up to the instant of a release the two runs are the same run (the same inputs, the same
motion, the same IMU samples), so no causal monitor that reads the machine's motion can tell them
apart before it. A monitor that warns "lowside" on the held run at a time t therefore warns it on
every variant released after t as well; if one of those variants is safe (a false warning) or a
highside (the wrong class first), the monitor fails on it. Hence, for a monitor that must be right on
every rider, the first lowside warning of the held run cannot come before the latest release whose
run is not a lowside, and

    lead <= t_impact(held) - t_release*,   t_release* = the latest release with another label.

This tool measures t_release* on the realistic plant: for each scenario it cuts the duration of its
rear-braking inputs ([[input]] tau_Br with a value > 0, or tau_D with a value < 0) so that the braking
ends at t_ref + d, d = 0, step, 2 step, ... up to the run's own end of braking or its impact, t_ref
being the first locked-rear sample (kappa_r <= -0.9) after the action's start or, without one, the
action's start;
and labels every variant with moto_danger_label (the realistic plant as `moto danger` runs it and
event_truth: no monitor, no estimator); after the latest release with another label it refines on the
5 ms sample grid up to the next coarse point. The bound printed is (impact - t* - 5 ms, impact - t*]:
its upper end is certain (the release at t* is not a lowside), its lower end assumes that no other
label hides in a window narrower than the step later on. One rear-braking action per file (others
are refused); its start is the labeller's, placed by the travelled station as the rider places it
(the rider's own speed loop may brake the rear before it: that is no release of the action).
docs/danger.md, "The rider's release bound (rear brakes)".

Usage (from the repository root):
    tools/danger_release_sweep.py [--labeller PATH] [--step S] [--jobs N] FILE.toml...
"""
import argparse
import os
import re
import subprocess
import sys
import tempfile
import tomllib

NUM = r'(-?[0-9.]+)'


def fail(msg):
    print('danger_release_sweep: ' + msg, file=sys.stderr)
    sys.exit(2)


def label(labeller, files, jobs):
    """{name: figures} from moto_danger_label's lines for files."""
    r = subprocess.run([labeller, '--jobs', str(jobs)] + files, capture_output=True, text=True)
    if r.returncode:
        fail(r.stderr.strip().splitlines()[0] if r.stderr.strip() else 'the labeller failed')
    out = {}
    for line in r.stdout.splitlines():
        name, rest = line.split(': ', 1)
        g = lambda pat: float(re.search(pat, rest).group(1))
        out[name] = {
            'label': rest.split(' | ')[0],
            'impact': g(r'impact ' + NUM + ' s'),
            'lock': g(r'rear lock ' + NUM + ' s'),
            'starts': [float(x) for x in re.search(r'rear-braking actions start ([-0-9. ]+) s', rest).group(1).split()]
            if 'rear-braking actions start -' not in rest else [],
        }
    return out


def braking_actions(spec):
    """Indices (in file order) of the scenario's [[input]] actions that brake the rear: tau_Br > 0 or tau_D < 0."""
    return [i for i, a in enumerate(spec.get('input', []))
            if (a.get('input') == 'tau_Br' and a.get('value', 0) > 0) or (a.get('input') == 'tau_D' and a.get('value', 0) < 0)]


def variant(text, spec, idx, root, extra, tag, tmp):
    """The scenario text with the durations of its rear-braking actions idx lengthened by extra [s]
    (negative: cut); None when less than one 200 Hz sample of braking would be left."""
    blocks = re.split(r'(?m)^\[\[input\]\]', text)  # the tables, not a comment's mention of them
    for i in idx:
        dur = float(spec['input'][i]['duration'])
        if dur + extra < 0.005:
            return None
        # block i + 1 is action i (block 0 is what precedes the first table)
        blocks[i + 1] = re.sub(r'(?m)^duration\s*=\s*\S+', 'duration = %.6f' % (dur + extra), blocks[i + 1], count=1)
    t = '[[input]]'.join(blocks)
    name = spec['scenario']['name'] + '__' + tag
    t = re.sub(r'(?m)^name\s*=\s*"[^"]+"', 'name = "%s"' % name, t, count=1)
    # the variant lives in a temporary directory: its vehicle files by absolute path
    t = re.sub(r'^(vehicle\w*\s*=\s*")(?!/)', lambda m: m.group(1) + root + '/', t, flags=re.M)
    f = os.path.join(tmp, name + '.toml')
    with open(f, 'w') as o:
        o.write(t)
    return name, f


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('--labeller', default='build/bin/moto_danger_label')
    ap.add_argument('--step', type=float, default=0.025, help='release grid [s] (default 0.025)')
    ap.add_argument('--jobs', type=int, default=2)
    ap.add_argument('files', nargs='+')
    a = ap.parse_args()
    if not (0.005 <= a.step <= 0.5):
        fail('--step: expected 0.005..0.5 s, got %g' % a.step)
    if not os.access(a.labeller, os.X_OK):
        fail('--labeller: %s is not an executable (build the target moto_danger_label)' % a.labeller)
    root = os.getcwd()
    base = label(a.labeller, a.files, a.jobs)
    print('| run | label | impact [s] | t_ref [s] | braking ends [s] | releases (d [ms] from t_ref: label) | latest other label | bound [ms] |')
    print('|---|---|---|---|---|---|---|---|')
    with tempfile.TemporaryDirectory() as tmp:
        for f in a.files:
            try:
                text = open(f).read()
                spec = tomllib.loads(text)
                name = spec['scenario']['name']
            except (OSError, tomllib.TOMLDecodeError, KeyError, TypeError) as ex:
                fail('%s: cannot read scenario.name (%s)' % (f, ex))
            idx = braking_actions(spec)
            if not idx:
                fail('%s: [[input]]: no rear brake (tau_Br > 0) or engine brake (tau_D < 0) to release' % f)
            if name not in base:
                fail('%s: the labeller printed no line for scenario %s' % (f, name))
            b = base[name]
            if len(idx) != 1 or len(b['starts']) != 1:
                fail('%s: [[input]]: exactly one rear-braking action (tau_Br > 0 or tau_D < 0) is supported, found %d'
                     % (f, len(idx)))
            start = b['starts'][0]  # [s] the action's first sample, placed by the travelled station as the rider does
            if start < 0.0:
                fail('%s: [[input]]: the rear-braking action never starts within the run' % f)
            # t_ref: the first locked-rear sample at or after the action's start, or without one the action's start
            # (the rider's own speed loop may brake the rear earlier: that is no release of this action).
            t_ref = b['lock'] if b['lock'] >= start else start
            dur = float(spec['input'][idx[0]]['duration'])
            end0 = start + dur  # the action's nominal end in log time
            t_end = min(end0, b['impact'])  # the run's own release, or its impact
            if t_ref >= t_end:
                fail('%s: the rear locks at %.4f s, at or after its brake ends or the impact (%.4f s): nothing to release'
                     % (f, t_ref, t_end))
            runs, d = [], (0.0 if t_ref > start else a.step)  # d = 0 at the action's start is no braking
            while t_ref + d < t_end - 1e-9:
                v = variant(text, spec, idx, root, (t_ref + d) - end0, 'd%04d' % round(d * 1000), tmp)
                if v:
                    runs.append((d, v))
                d += a.step
            lab = label(a.labeller, [v[1] for _, v in runs], a.jobs) if runs else {}
            seq = [(d, lab[v[0]]['label']) for d, v in runs]
            other = [d for d, l in seq if l != b['label']]
            if other:
                # Refine after the latest other label on the 5 ms sample grid, up to the next coarse point.
                d0 = max(other)
                fine = [(d0 + k * 0.005, variant(text, spec, idx, root, (t_ref + d0 + k * 0.005) - end0, 'r%04d' % round((d0 + k * 0.005) * 1000), tmp))
                        for k in range(1, int(round(a.step / 0.005))) if t_ref + d0 + k * 0.005 < t_end - 1e-9]
                fine = [(d, v) for d, v in fine if v]
                flab = label(a.labeller, [v[1] for _, v in fine], a.jobs) if fine else {}
                lab_of = dict(seq)
                for d, v in fine:
                    lab_of[d] = flab[v[0]]['label']
                    if flab[v[0]]['label'] != b['label']:
                        d0 = max(d0, d)
                t_star = t_ref + d0
                # The upper end is certain (a release at t_star is not a lowside); the lower end assumes no other
                # label in a window narrower than the coarse step later than the refined interval.
                bound = '%.0f..%.0f' % ((b['impact'] - t_star - 0.005) * 1e3, (b['impact'] - t_star) * 1e3)
                latest = '%.3f s (%s)' % (t_star, lab_of[d0])
            else:
                bound = '>= %.0f' % ((b['impact'] - t_ref) * 1e3)
                latest = 'none after t_ref'
            cells = ', '.join('%d: %s' % (round(d * 1e3), l) for d, l in seq)
            print('| %s | %s | %.4f | %.4f | %.4f | %s | %s | %s |' % (name, b['label'], b['impact'], t_ref, t_end, cells,
                                                                    latest, bound))
            sys.stdout.flush()


if __name__ == '__main__':
    main()
