#!/usr/bin/env python3
"""Modes of straight running over speed (the plot of `moto modes --plot`) with the Python module.

  PYTHONPATH=build/python python3 python/examples/modes_plot.py [--vehicle FILE] [--out modes.png]

Left: real parts (growth rate) [1/s], the stability boundary Re = 0 marked; right: frequencies
[Hz], both against speed in km/h, one colour per named mode. An SVG is written beside the PNG.
"""
import argparse
import os

import matplotlib
import matplotlib.pyplot as plt
import numpy as np

import moto

HERE = os.path.dirname(os.path.abspath(__file__))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--vehicle", default=os.path.join(HERE, "..", "..", "data", "vehicles", "gsxr1000.toml"))
    ap.add_argument("--out", default="modes.png")
    ap.add_argument("--kph", default="10:150:2", help="start:stop:step in km/h")
    a = ap.parse_args()
    start, stop, step = (float(x) for x in a.kph.split(":"))
    kph = np.arange(start, stop + 1e-9, step)
    p = moto.load_vehicle(a.vehicle)
    ma = moto.modal_analysis(p, list(kph / 3.6))
    # Wheel-spin and tyre-relaxation roots are hundreds of 1/s: plot the modes a rider feels.
    shown = [m for m in ma.modes if m.subsystem == "lateral" and np.max(np.abs(m.eigenvalues)) < 200.0]
    colours = matplotlib.colormaps["tab10"].colors
    fig, (ax_re, ax_f) = plt.subplots(1, 2, figsize=(11, 4.5), constrained_layout=True)
    for i, m in enumerate(shown):
        c = colours[i % len(colours)]
        ax_re.plot(kph, m.eigenvalues.real, color=c, lw=2, label=m.name)
        ax_f.plot(kph, np.abs(m.eigenvalues.imag) / (2 * np.pi), color=c, lw=2, label=m.name)
        if m.two_root:  # the other root of the pair (differs where the pair has split into two real roots)
            ax_re.plot(kph, m.partner.real, color=c, lw=1.2, ls=":")
    ax_re.axhline(0.0, color="k", lw=1, ls="--", label="Re = 0 (stability boundary)")
    ax_re.set(xlabel="speed [km/h]", ylabel="Re(lambda) [1/s]", title=p.name + ": growth rate")
    ax_f.set(xlabel="speed [km/h]", ylabel="frequency [Hz]", title="frequency")
    for ax in (ax_re, ax_f):
        ax.grid(alpha=0.3)
        ax.set_xlim(kph[0], kph[-1])
    ax_re.legend(loc="center left", bbox_to_anchor=(1.0, 0.5), fontsize=9)
    fig.savefig(a.out, dpi=120)
    fig.savefig(os.path.splitext(a.out)[0] + ".svg")
    print("wrote %s (%d modes, %d speeds)" % (a.out, len(shown), len(kph)))


if __name__ == "__main__":
    main()
