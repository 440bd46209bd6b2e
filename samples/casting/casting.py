#!/usr/bin/python3
"""Casting part family (MEG-IsoQuad paper, Table 2): a shaft-coupling flange.

Base disk (radius Rb, height Hb) fused with a hub (radius Rh, height Hh), a central bore
(radius Ri) through both and 4 bolt holes (radius 10, fixed) on a bolt circle of radius L
through the base: a closed B-Rep solid whose surface has genus 5 and sharp circular edges.
"""
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))

NAME = "casting"
R_BOLT = 10.0
BOLT_ANGLES = (45, 135, 225, 315)


def _ring_point(r, angle_deg, z):
    a = math.radians(angle_deg)
    return [r * math.cos(a), r * math.sin(a), z]


def landmarks(p):
    """Fixed-angle points on the sharp circles (angle 0 = +x unless said otherwise)."""
    L, Rb, Rh, Ri, Hb, Hh = (p[k] for k in ("L", "Rb", "Rh", "Ri", "Hb", "Hh"))
    lm = {}
    for a in (0, 90, 180, 270):
        lm["rim_bottom_%03d" % a] = _ring_point(Rb, a, 0)
        lm["rim_top_%03d" % a] = _ring_point(Rb, a, Hb)
        lm["hub_foot_%03d" % a] = _ring_point(Rh, a, Hb)
        lm["hub_top_%03d" % a] = _ring_point(Rh, a, Hh)
        lm["bore_top_%03d" % a] = _ring_point(Ri, a, Hh)
        lm["bore_bottom_%03d" % a] = _ring_point(Ri, a, 0)
    for i, a in enumerate(BOLT_ANGLES):
        c = _ring_point(L, a, 0)
        u = [math.cos(math.radians(a)), math.sin(math.radians(a))]
        for side, z in (("bottom", 0.0), ("top", Hb)):
            # The points of each bolt hole edge nearest to and farthest from the axis.
            lm["bolt%d_%s_in" % (i + 1, side)] = [c[0] - R_BOLT * u[0], c[1] - R_BOLT * u[1], z]
            lm["bolt%d_%s_out" % (i + 1, side)] = [c[0] + R_BOLT * u[0], c[1] + R_BOLT * u[1], z]
    return lm


def build(gmsh, p, coarse):
    occ = gmsh.model.occ
    L, Rb, Rh, Ri, Hb, Hh = (p[k] for k in ("L", "Rb", "Rh", "Ri", "Hb", "Hh"))
    if not (Ri < Rh < L - R_BOLT and L + R_BOLT < Rb and Hb < Hh):
        raise ValueError("casting: parameters give no valid flange: %s" % p)
    base = occ.addCylinder(0, 0, 0, 0, 0, Hb, Rb)
    hub = occ.addCylinder(0, 0, 0, 0, 0, Hh, Rh)
    body, _ = occ.fuse([(3, base)], [(3, hub)])
    tools = [(3, occ.addCylinder(0, 0, -1, 0, 0, Hh + 2, Ri))]
    for a in BOLT_ANGLES:
        x, y, _ = _ring_point(L, a, 0)
        tools.append((3, occ.addCylinder(x, y, -1, 0, 0, Hb + 2, R_BOLT)))
    part, _ = occ.cut(body, tools)
    occ.synchronize()
    if len([t for t in part if t[0] == 3]) != 1:
        raise RuntimeError("casting: boolean operations gave %d solids" % len(part))
    gmsh.option.setNumber("Mesh.MeshSizeFromCurvature", 15 if coarse else 0)
    gmsh.option.setNumber("Mesh.MeshSizeMax", 30.0 if coarse else 4.25)
    gmsh.option.setNumber("Mesh.MeshSizeMin", 0.5)
    gmsh.option.setNumber("Mesh.Algorithm", 6)
    return landmarks(p), True


if __name__ == "__main__":
    import family
    family.main(__file__, __doc__.splitlines()[0])
