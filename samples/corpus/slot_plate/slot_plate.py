#!/usr/bin/python3
"""Plate with an oblong slot: a box L x W x t (sharp edges: 12 straight curves, 8 corners)
with a through slot (two half circles of radius ws / 2 joined tangentially by straight sides,
centres ls apart, along x, centred at (SLOT_X * L, 0)). Closed solid, genus 1, 14 sharp
curves (the slot's two outlines are smooth closed curves), 8 corners.
"""
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path[:0] = [os.path.join(HERE, "..", "..", "common"), os.path.join(HERE, "..")]
import parts  # noqa: E402

NAME = "slotplate"
SLOT_X = 0.1
MARGIN = 3.0


def landmarks(p):
    L, W, t, ls, ws = (p[k] for k in ("L", "W", "t", "ls", "ws"))
    x0, r = SLOT_X * L - ls / 2, ws / 2
    lm = {}
    for z, zn in ((0.0, "bottom"), (t, "top")):
        for sx in (-1, 1):
            for sy in (-1, 1):
                lm["corner%s%s_%s" % ("-+"[sx > 0], "-+"[sy > 0], zn)] = [sx * L / 2, sy * W / 2, z]
        lm["slot_end1_%s" % zn] = [x0 - r, 0.0, z]
        lm["slot_end2_%s" % zn] = [x0 + ls + r, 0.0, z]
        for k, f in enumerate((0.0, 0.5, 1.0)):  # along both straight sides
            lm["slot_side%d_up_%s" % (k, zn)] = [x0 + f * ls, r, z]
            lm["slot_side%d_low_%s" % (k, zn)] = [x0 + f * ls, -r, z]
    return lm


def build(gmsh, p, coarse):
    occ = gmsh.model.occ
    L, W, t, ls, ws = (p[k] for k in ("L", "W", "t", "ls", "ws"))
    x0, r = SLOT_X * L - ls / 2, ws / 2
    parts.need(ls > MARGIN and x0 - r > -L / 2 + MARGIN and x0 + ls + r < L / 2 - MARGIN and r + MARGIN < W / 2,
               "slot_plate", p)
    slab = occ.addBox(-L / 2, -W / 2, 0, L, W, t)
    slot = parts.prism(occ, parts.hull_of_circles(occ, (x0, 0), r, (x0 + ls, 0), r, -1.0), t + 2)
    part, _ = occ.cut([(3, slab)], slot)
    parts.finish(gmsh, part, "slot_plate", coarse, 2.2, 12.0)
    return landmarks(p), True


if __name__ == "__main__":
    import family
    family.main(__file__, __doc__.splitlines()[0])
