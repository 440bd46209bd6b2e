#!/usr/bin/python3
"""Screw families (the base of slotted_screw.py and cross_screw.py): a cheese head (radius Rh,
height k) on a plain shank (radius r, length Ls, no thread), the shank's tip chamfered at 45
degrees by TIP * r. The head has either a straight slot (width w, depth dp) right across it,
or a cross recess: two crossing slots of width w and depth dp, each CROSS * Rh from the axis
at both ends (inside the head). Closed solid, genus 0.
"""
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path[:0] = [os.path.join(HERE, "..", "..", "common"), os.path.join(HERE, "..")]
import parts  # noqa: E402

TIP = 0.3
CROSS = 0.65
MARGIN = 0.8


def landmarks(p, recess):
    Rh, k, r, Ls, w, dp = (p[n] for n in ("Rh", "k", "r", "Ls", "w", "dp"))
    lm = {}
    for a in (45, 135, 225, 315):  # off the slot and recess
        lm["head_top_%03d" % a] = parts.ring(Rh, a, k)
        lm["head_bottom_%03d" % a] = parts.ring(Rh, a, 0)
        lm["shank_top_%03d" % a] = parts.ring(r, a, 0)
        lm["tip_%03d" % a] = parts.ring(r - TIP * r, a, -Ls)
        lm["tip_edge_%03d" % a] = parts.ring(r, a, -Ls + TIP * r)
    half = Rh if recess == "slot" else CROSS * Rh
    arms = ((1, 0), (-1, 0)) if recess == "slot" else ((1, 0), (-1, 0), (0, 1), (0, -1))
    for i, (ux, uy) in enumerate(arms):
        for sgn, side in ((1, "l"), (-1, "r")):
            # top edges of the slot walls, halfway out, and the slot floor there
            x, y = ux * half / 2 - uy * sgn * w / 2, uy * half / 2 + ux * sgn * w / 2
            lm["arm%d_top_%s" % (i + 1, side)] = [x, y, k]
            lm["arm%d_floor_%s" % (i + 1, side)] = [x, y, k - dp]
        if recess == "cross":  # the end wall's top and floor middle points
            lm["arm%d_end_top" % (i + 1)] = [ux * half, uy * half, k]
            lm["arm%d_end_floor" % (i + 1)] = [ux * half, uy * half, k - dp]
    return lm


def build_screw(gmsh, p, coarse, recess):
    occ = gmsh.model.occ
    Rh, k, r, Ls, w, dp = (p[n] for n in ("Rh", "k", "r", "Ls", "w", "dp"))
    parts.need(r + MARGIN < Rh and dp + MARGIN < k and w + MARGIN < r and TIP * r < Ls
               and (recess == "slot" or CROSS * Rh > w / 2 + MARGIN), "screw", p)
    c = TIP * r
    head = occ.addCylinder(0, 0, 0, 0, 0, k, Rh)
    shank = occ.addCylinder(0, 0, -Ls + c, 0, 0, Ls - c + 0.5, r)
    tip = occ.addCone(0, 0, -Ls, 0, 0, c, r - c, r)
    body, _ = occ.fuse([(3, head)], [(3, shank), (3, tip)])
    if recess == "slot":
        tools = [(3, occ.addBox(-Rh - 1, -w / 2, k - dp, 2 * Rh + 2, w, dp + 1))]
    else:
        a = CROSS * Rh
        tools = [(3, occ.addBox(-a, -w / 2, k - dp, 2 * a, w, dp + 1)),
                 (3, occ.addBox(-w / 2, -a, k - dp, w, 2 * a, dp + 1))]
    part, _ = occ.cut(body, tools)
    parts.finish(gmsh, part, "screw", coarse, 0.42, 1.6, 0.08)
    return landmarks(p, recess), True
