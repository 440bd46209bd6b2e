# Draws an `isoquad layout|mesh --lines-out` OBJ (v + l records) as a PNG a person can check:
# the arcs in black, the nodes (arc ends) in red, from given views (elevation,azimuth degrees;
# default 30,-60 and 90,-90); `top` keeps only the arcs on the topmost plane (a plate's top face).
# Usage: /usr/bin/python3 scripts/draw_layout_lines.py LINES.obj OUT.png [EL,AZ ...] [top]
import sys
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
from mpl_toolkits.mplot3d.art3d import Line3DCollection
import numpy as np
path, out = sys.argv[1], sys.argv[2]
args = [a for a in sys.argv[3:] if a != "top"]
top = "top" in sys.argv[3:]
views = [(30, -60), (90, -90)] if not args else [tuple(map(float, v.split(","))) for v in args]
V, L = [], []
for line in open(path):
    p = line.split()
    if not p: continue
    if p[0] == "v": V.append([float(x) for x in p[1:4]])
    elif p[0] == "l": L.append([int(x) - 1 for x in p[1:]])
V = np.array(V)
segs, ends = [], set()
zt = V[:, 2].max() - 1e-3 * (V.max(0) - V.min(0)).max()
for l in L:
    if top and min(V[i][2] for i in l) < zt: continue
    for a, b in zip(l[:-1], l[1:]): segs.append([V[a], V[b]])
    ends.add(l[0]); ends.add(l[-1])
fig = plt.figure(figsize=(6 * len(views), 6))
for i, (el, az) in enumerate(views):
    ax = fig.add_subplot(1, len(views), i + 1, projection="3d")
    ax.add_collection3d(Line3DCollection(segs, colors="k", linewidths=0.6))
    E = V[sorted(ends)]
    ax.scatter(E[:, 0], E[:, 1], E[:, 2], s=6, c="r")
    lo, hi = V.min(0), V.max(0); c = (lo + hi) / 2; r = (hi - lo).max() / 2
    ax.set_xlim(c[0] - r, c[0] + r); ax.set_ylim(c[1] - r, c[1] + r); ax.set_zlim(c[2] - r, c[2] + r)
    ax.view_init(el, az); ax.set_axis_off()
plt.tight_layout(); plt.savefig(out, dpi=90)
