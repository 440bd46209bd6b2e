#!/usr/bin/env python3
"""Sweeps one parameter of an isoquad ROM from its min to its max (the others at their
defaults) and plots how far the shape moves from the design centre: the RMS and largest
vertex deviation along the sweep, next to the ROM's predicted uncertainty, and a deviation
map of the shape at the sweep's far end (quads coloured by their distance to the centre
shape, seen along the centre shape's thinnest principal axis).

usage: sweep.py MODEL.iqrom [--parameter NAME] [--steps N] --out sweep.png

Needs the isoquad Python package (pip install --no-build-isolation ./python, or
PYTHONPATH=python with ISOQUAD_LIBRARY=build/runtime/libisoquad_runtime.so) and matplotlib.
"""
import argparse

import matplotlib

matplotlib.use("Agg")  # no display: write the PNG only
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import PolyCollection  # noqa: E402

import isoquad  # noqa: E402


def label(p):
    return "%s [%s]" % (p.name, p.unit) if p.unit else p.name


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("model")
    ap.add_argument("--parameter", help="the parameter to sweep (default: the first)")
    ap.add_argument("--steps", type=int, default=21, help="points along the sweep (at least 2)")
    ap.add_argument("--out", required=True, help="PNG to write")
    a = ap.parse_args()
    if a.steps < 2:
        raise SystemExit("--steps must be at least 2")

    m = isoquad.Model(a.model)
    name = a.parameter or m.parameters[0].name
    if name not in m.parameter_names:
        raise SystemExit("%s has no parameter '%s'; its parameters are %s"
                         % (a.model, name, ", ".join(m.parameter_names)))
    d = m.parameter_names.index(name)
    p = m.parameters[d]
    length = m.length_unit or "length units"

    # The sweep as one (steps, D) batch: every row the defaults but column d.
    values = np.linspace(p.min, p.max, a.steps)
    points = np.tile(m.defaults, (a.steps, 1))
    points[:, d] = values
    shapes = m.eval_batch(points)                       # (steps, V, 3)
    centre, quads = m.eval()
    dev = np.linalg.norm(shapes - centre[None], axis=2)  # (steps, V)
    rms, worst = np.sqrt((dev ** 2).mean(axis=1)), dev.max(axis=1)
    unc = m.uncertainty_batch(points).total_rms if m.has_variance else None

    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(11, 4.4), dpi=100)
    ax1.plot(values, worst, "-o", ms=3, label="largest vertex deviation")
    ax1.plot(values, rms, "-o", ms=3, label="RMS vertex deviation")
    if unc is not None:
        ax1.plot(values, unc, "--", color="gray", label="predicted uncertainty (RMS)")
    ax1.axvline(p.default, color="k", lw=0.5)
    ax1.set_xlabel(label(p))
    ax1.set_ylabel("distance to the design centre [%s]" % length)
    ax1.set_title("sweep of %s, other parameters at their defaults" % name, fontsize=9)
    ax1.legend(fontsize=8)
    ax1.grid(alpha=0.3)

    # The far end of the sweep, projected on the centre shape's two largest principal axes and
    # painted back to front along the third.
    end = int(np.argmax(np.abs(values - p.default)))
    c0 = centre - centre.mean(axis=0)
    axes = np.linalg.svd(c0, full_matrices=False)[2]     # rows: principal directions
    xy = (shapes[end] - centre.mean(axis=0)) @ axes.T
    faces = np.asarray(quads, dtype=np.int64)
    order = np.argsort(xy[faces, 2].mean(axis=1))
    colour = dev[end][faces].mean(axis=1)
    pc = PolyCollection(xy[faces[order]][:, :, :2], array=colour[order], cmap="viridis",
                        edgecolors=(0, 0, 0, 0.15), linewidths=0.2)
    ax2.add_collection(pc)
    ax2.autoscale()
    ax2.set_aspect("equal")
    ax2.set_axis_off()
    fig.colorbar(pc, ax=ax2, label="distance to the design centre [%s]" % length)
    ax2.set_title("deviation map at %s = %g%s" % (name, values[end], " " + p.unit if p.unit else ""), fontsize=9)
    fig.tight_layout()
    fig.savefig(a.out)
    w, h = fig.canvas.get_width_height()
    unit = " " + p.unit if p.unit else ""
    print("%s from %g to %g%s: largest deviation %.4g %s (at %s = %g%s), RMS up to %.4g %s%s"
          % (label(p), p.min, p.max, unit, worst.max(), length, name, values[int(np.argmax(worst))], unit,
             rms.max(), length, "; predicted uncertainty up to %.4g %s" % (unc.max(), length) if unc is not None else ""))
    print("wrote %s (%d x %d px)" % (a.out, w, h))


if __name__ == "__main__":
    main()
