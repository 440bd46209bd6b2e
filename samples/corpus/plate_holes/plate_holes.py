#!/usr/bin/python3
"""Rounded-corner plate family (the base of plate_holes_N.py): a slab L x W, thickness t, its
four vertical edges rounded with radius rc (a smooth outline: no corners), with N round
through-holes of different sizes; hole k has radius r * SCALE[k] at (FX[k] * L, FY[k] * W).
Closed solid, genus N, 2 + 2N sharp closed curves, no corners.
"""
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path[:0] = [os.path.join(HERE, "..", "..", "common"), os.path.join(HERE, "..")]
import parts  # noqa: E402

MARGIN = 3.0  # least wall between two holes or a hole and the outline, mm
# Hole layouts (centre as fractions of L and W, radius as a multiple of r) per hole count.
LAYOUTS = {
    1: [(0.0, 0.0, 1.0)],
    3: [(-0.3, 0.0, 0.7), (0.0, 0.0, 1.0), (0.3, 0.05, 0.5)],
    5: [(0.0, 0.0, 1.0), (-0.32, -0.25, 0.6), (0.32, -0.25, 0.45), (0.32, 0.25, 0.75), (-0.32, 0.25, 0.5)],
}


def holes(p, n):
    return [(fx * p["L"], fy * p["W"], s * p["r"]) for fx, fy, s in LAYOUTS[n]]


def landmarks(p, n):
    L, W, t, rc = p["L"], p["W"], p["t"], p["rc"]
    lm = {}
    for sx in (-1, 1):
        for sy in (-1, 1):
            tag = "-+"[sx > 0] + "-+"[sy > 0]
            # the middle of each rounded corner's arc, and where it meets the long side
            cx, cy = sx * (L / 2 - rc), sy * (W / 2 - rc)
            for z, zn in ((0.0, "bottom"), (t, "top")):
                lm["corner%s_%s" % (tag, zn)] = parts.ring(rc, math.degrees(math.atan2(sy, sx)), z, cx, cy)
                lm["side%s_%s" % (tag, zn)] = [cx, sy * W / 2, z]
    for k, (x, y, r) in enumerate(holes(p, n)):
        for a in (0, 90, 180, 270):
            for z, zn in ((0.0, "bottom"), (t, "top")):
                lm["hole%d_%s_%03d" % (k + 1, zn, a)] = parts.ring(r, a, z, x, y)
    return lm


def build_plate(gmsh, p, coarse, n):
    occ = gmsh.model.occ
    L, W, t, rc = p["L"], p["W"], p["t"], p["rc"]
    hs = holes(p, n)
    ok = t > 0 and 0 < rc < W / 2 - MARGIN
    for i, (x, y, r) in enumerate(hs):
        ok = ok and abs(x) + r + MARGIN < L / 2 - rc * 0.3 and abs(y) + r + MARGIN < W / 2
        ok = ok and all(((x - x2) ** 2 + (y - y2) ** 2) ** 0.5 > r + r2 + MARGIN for x2, y2, r2 in hs[:i])
    parts.need(ok, "plate_holes", p)
    slab = parts.prism(occ, occ.addRectangle(-L / 2, -W / 2, 0, L, W, roundedRadius=rc), t)
    tools = [(3, occ.addCylinder(x, y, -1, 0, 0, t + 2, r)) for x, y, r in hs]
    part, _ = occ.cut(slab, tools)
    parts.finish(gmsh, part, "plate_holes", coarse, 2.5, 12.0)
    return landmarks(p, n), True
