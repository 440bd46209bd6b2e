#!/usr/bin/python3
"""Hex nut family: a hexagonal prism (width across flats s, height m) chamfered at both ends
by a cone at CHAMFER degrees to the end face starting on the circle of diameter CHAMFER_D * s
(as ISO 4032 nuts), with a plain bore of diameter d. Closed solid, genus 1. The chamfer cone
cuts each side face in an arc; two arcs and the hexagon's vertical edge meet at each of the
12 corners. The chamfer circle on each end face is smooth: the cone meets the face at
CHAMFER = 30 degrees, below the 35 degree sharp-edge threshold, like a real nut's.
"""
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path[:0] = [os.path.join(HERE, "..", "..", "common"), os.path.join(HERE, "..")]
import parts  # noqa: E402

NAME = "hexnut"
CHAMFER = 30.0   # degrees between the chamfer cone and the end face
CHAMFER_D = 0.95  # chamfer circle diameter / width across flats
MARGIN = 1.5


def _corner_height(p):
    """Height above the end face at which the chamfer cone meets a hexagon corner."""
    s = p["s"]
    return (s / math.sqrt(3) - CHAMFER_D * s / 2) * math.tan(math.radians(CHAMFER))


def landmarks(p):
    s, m, d = p["s"], p["m"], p["d"]
    rc, h = s / math.sqrt(3), _corner_height(p)
    lm = {}
    for k in range(6):
        a = 30 + 60 * k  # hexagon corners
        lm["corner%d_bottom" % k] = parts.ring(rc, a, h)
        lm["corner%d_top" % k] = parts.ring(rc, a, m - h)
        lm["flat%d_mid" % k] = parts.ring(s / 2, a + 30, m / 2)  # middle of each side face
    for a in (0, 90, 180, 270):
        lm["bore_bottom_%03d" % a] = parts.ring(d / 2, a, 0)
        lm["bore_top_%03d" % a] = parts.ring(d / 2, a, m)
    return lm


def build(gmsh, p, coarse):
    occ = gmsh.model.occ
    s, m, d = p["s"], p["m"], p["d"]
    rc, h = s / math.sqrt(3), _corner_height(p)
    parts.need(d / 2 + MARGIN < CHAMFER_D * s / 2 and 2 * h + MARGIN < m, "hex_nut", p)
    hexagon = [occ.addPoint(*parts.ring(rc, 30 + 60 * k, 0)) for k in range(6)]
    loop = occ.addCurveLoop([occ.addLine(hexagon[k], hexagon[(k + 1) % 6]) for k in range(6)])
    prism = parts.prism(occ, occ.addPlaneSurface([loop]), m)
    # The chamfer body: a solid of revolution whose profile rises from the chamfer circle at
    # CHAMFER degrees to beyond the corners, both ends.
    r0, r1 = CHAMFER_D * s / 2, rc + 1.0
    rise = (r1 - r0) * math.tan(math.radians(CHAMFER))
    prof = [(0, 0), (r0, 0), (r1, rise), (r1, m - rise), (r0, m), (0, m)]
    pts = [occ.addPoint(x, 0, z) for x, z in prof]
    face = occ.addPlaneSurface([occ.addCurveLoop([occ.addLine(pts[i], pts[(i + 1) % len(pts)])
                                                  for i in range(len(pts))])])
    body = [t for t in occ.revolve([(2, face)], 0, 0, 0, 0, 0, 1, 2 * math.pi) if t[0] == 3]
    occ.remove([(2, face)], recursive=True)  # the profile would stay as a stray face
    nut, _ = occ.intersect(prism, body)
    part, _ = occ.cut(nut, [(3, occ.addCylinder(0, 0, -1, 0, 0, m + 2, d / 2))])
    parts.finish(gmsh, part, "hex_nut", coarse, 0.6, 3.0, 0.1)
    return landmarks(p), True


if __name__ == "__main__":
    import family
    family.main(__file__, __doc__.splitlines()[0])
