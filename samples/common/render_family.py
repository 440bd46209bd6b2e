#!/usr/bin/python3
"""Renders three instances of a generated family side by side to a small PNG (matplotlib,
flat-shaded triangles), for the family README.

usage: render_family.py OUT_DIR PNG [--instances I,J,K] [--elev E] [--azim A]
"""
import argparse
import csv
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from mpl_toolkits.mplot3d.art3d import Poly3DCollection  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mesh_io  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("out")
    ap.add_argument("png")
    ap.add_argument("--instances", default="0,1,2")
    ap.add_argument("--elev", type=float, default=25)
    ap.add_argument("--azim", type=float, default=-60)
    a = ap.parse_args()
    with open(os.path.join(a.out, "params.csv"), newline="") as f:
        rows = list(csv.DictReader(f))
    picks = [rows[int(i)] for i in a.instances.split(",")]
    meshes = [mesh_io.read_binary_stl(os.path.join(a.out, r["mesh"])) for r in picks]
    allp = np.vstack([m[0] for m in meshes])
    lo, hi = allp.min(axis=0), allp.max(axis=0)
    half = (hi - lo).max() / 2
    fig = plt.figure(figsize=(9, 3.2), dpi=100)
    light = np.array([0.3, -0.5, 0.8]) / np.linalg.norm([0.3, -0.5, 0.8])
    for k, ((pts, tris), row) in enumerate(zip(meshes, picks)):
        ax = fig.add_subplot(1, 3, k + 1, projection="3d")
        tri = pts[tris]
        n = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
        n /= np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-30)
        shade = 0.35 + 0.65 * np.abs(n @ light)  # two-sided: open surfaces show their inside
        colors = np.clip(np.outer(shade, [0.55, 0.7, 0.9]), 0, 1)
        ax.add_collection3d(Poly3DCollection(tri, facecolors=colors, edgecolors=(0, 0, 0, 0.15),
                                             linewidths=0.1))
        mid = (lo + hi) / 2
        ax.set_xlim(mid[0] - half, mid[0] + half)
        ax.set_ylim(mid[1] - half, mid[1] + half)
        ax.set_zlim(mid[2] - half, mid[2] + half)
        ax.set_box_aspect((1, 1, 1), zoom=1.45)
        ax.view_init(a.elev, a.azim)
        ax.set_axis_off()
        ax.set_title("%s (%d triangles)" % (row["mesh"], len(tris)), fontsize=8)
    fig.subplots_adjust(0, 0, 1, 0.93, 0, 0)
    fig.savefig(a.png)
    print("wrote", a.png)


if __name__ == "__main__":
    main()
