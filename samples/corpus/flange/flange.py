#!/usr/bin/python3
"""Bolted flange family (the base of the flange_N*.py families): a base disk (radius Rb,
height Hb) with a hub (radius Rh, overall height Hh), a bore (radius Ri) through both and N
bolt holes (radius rb) on a bolt circle of radius L, the first at angle 0; optionally the hub
foot rounded by a fillet of radius FILLET (then smooth: no sharp circle where hub meets base).
Closed solid, genus N + 1. Run one of flange_3.py ... flange_8_fillet.py (each a family).
"""
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path[:0] = [os.path.join(HERE, "..", "..", "common"), os.path.join(HERE, "..")]
import parts  # noqa: E402

FILLET = 6.0
MARGIN = 3.0  # least wall between two features, mm


def landmarks(p, holes, fillet):
    L, Rb, Rh, Ri, Hb, Hh, rb = (p[k] for k in ("L", "Rb", "Rh", "Ri", "Hb", "Hh", "rb"))
    lm = {}
    for a in (0, 90, 180, 270):
        lm["rim_bottom_%03d" % a] = parts.ring(Rb, a, 0)
        lm["rim_top_%03d" % a] = parts.ring(Rb, a, Hb)
        # with a fillet: where the fillet meets the hub and the base top
        lm["hub_foot_%03d" % a] = parts.ring(Rh, a, Hb + fillet)
        lm["base_foot_%03d" % a] = parts.ring(Rh + fillet, a, Hb)
        lm["hub_top_%03d" % a] = parts.ring(Rh, a, Hh)
        lm["bore_top_%03d" % a] = parts.ring(Ri, a, Hh)
        lm["bore_bottom_%03d" % a] = parts.ring(Ri, a, 0)
    for i in range(holes):
        a = 360.0 * i / holes
        c = parts.ring(L, a, 0)
        for side, z in (("bottom", 0.0), ("top", Hb)):
            lm["bolt%d_%s_in" % (i + 1, side)] = parts.ring(L - rb, a, z)
            lm["bolt%d_%s_out" % (i + 1, side)] = parts.ring(L + rb, a, z)
            lm["bolt%d_%s_side" % (i + 1, side)] = parts.ring(rb, a + 90, z, c[0], c[1])
    return lm


def build_flange(gmsh, p, coarse, holes, fillet):
    occ = gmsh.model.occ
    L, Rb, Rh, Ri, Hb, Hh, rb = (p[k] for k in ("L", "Rb", "Rh", "Ri", "Hb", "Hh", "rb"))
    parts.need(Ri + MARGIN < Rh and Rh + fillet + MARGIN < L - rb and L + rb + MARGIN < Rb and Hb + fillet < Hh
               and 2 * rb + MARGIN < 2 * L * math.sin(math.pi / holes), "flange", p)
    base = occ.addCylinder(0, 0, 0, 0, 0, Hb, Rb)
    hub = occ.addCylinder(0, 0, 0, 0, 0, Hh, Rh)
    body, _ = occ.fuse([(3, base)], [(3, hub)])
    occ.synchronize()
    body = parts.one_solid(body, "flange")
    if fillet > 0:
        foot = parts.circle_curves(gmsh, Rh, Hb)
        if not foot:
            raise RuntimeError("flange: the hub foot circle was not found")
        body = parts.one_solid(occ.fillet([body[0][1]], foot, [fillet]), "flange fillet")
    tools = [(3, occ.addCylinder(0, 0, -1, 0, 0, Hh + 2, Ri))]
    for i in range(holes):
        x, y, _ = parts.ring(L, 360.0 * i / holes, 0)
        tools.append((3, occ.addCylinder(x, y, -1, 0, 0, Hb + 2, rb)))
    part, _ = occ.cut(body, tools)
    parts.finish(gmsh, part, "flange", coarse, 4.0, 25.0)
    return landmarks(p, holes, fillet), True
