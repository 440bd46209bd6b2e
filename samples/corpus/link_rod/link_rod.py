#!/usr/bin/python3
"""Link rod family: a flat link of thickness t whose outline is the convex hull of two
rounded ends, radius R1 at the origin and R2 at distance C along x (two arcs joined by their
outer tangents, tangentially: no corners), with a hole of radius r1 (r2) in each end, on the
arc's centre. Closed solid, genus 2, 6 sharp closed curves (outline and holes, top and
bottom), no corners.
"""
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path[:0] = [os.path.join(HERE, "..", "..", "common"), os.path.join(HERE, "..")]
import parts  # noqa: E402

NAME = "linkrod"
MARGIN = 3.0


def landmarks(p):
    R1, R2, C, t, r1, r2 = (p[k] for k in ("R1", "R2", "C", "t", "r1", "r2"))
    th = math.degrees(math.acos((R1 - R2) / C))  # tangent points' angle from +x
    lm = {}
    for z, zn in ((0.0, "bottom"), (t, "top")):
        for a, an in ((180, "far"), (th, "tan_up"), (-th, "tan_low")):
            lm["end1_%s_%s" % (an, zn)] = parts.ring(R1, a, z)
        for a, an in ((0, "far"), (th, "tan_up"), (-th, "tan_low")):
            lm["end2_%s_%s" % (an, zn)] = parts.ring(R2, a, z, C, 0)
        for a in (0, 90, 180, 270):
            lm["hole1_%s_%03d" % (zn, a)] = parts.ring(r1, a, z)
            lm["hole2_%s_%03d" % (zn, a)] = parts.ring(r2, a, z, C, 0)
    return lm


def build(gmsh, p, coarse):
    occ = gmsh.model.occ
    R1, R2, C, t, r1, r2 = (p[k] for k in ("R1", "R2", "C", "t", "r1", "r2"))
    parts.need(R2 <= R1 and R1 + R2 + MARGIN < C and r1 + MARGIN < R1 and r2 + MARGIN < R2, "link_rod", p)
    body = parts.prism(occ, parts.hull_of_circles(occ, (0, 0), R1, (C, 0), R2, 0.0), t)
    tools = [(3, occ.addCylinder(0, 0, -1, 0, 0, t + 2, r1)), (3, occ.addCylinder(C, 0, -1, 0, 0, t + 2, r2))]
    part, _ = occ.cut(body, tools)
    parts.finish(gmsh, part, "link_rod", coarse, 1.6, 10.0)
    return landmarks(p), True


if __name__ == "__main__":
    import family
    family.main(__file__, __doc__.splitlines()[0])
