#!/usr/bin/python3
"""Revolved cover family: a cap of outer radius R and height H, hollow underneath (side wall
w thick, top tt thick), with a round recess (radius rr, depth dr) in its top, a rectangular
groove (GROOVE_W wide, gd deep) round its side wall at height GROOVE_AT * (H - tt), and its
outer top rim rounded with radius FILLET (tangent to the top and the side: no sharp curve
there). One profile revolved about z: a closed solid of genus 0 whose sharp curves are all
circles.
"""
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path[:0] = [os.path.join(HERE, "..", "..", "common"), os.path.join(HERE, "..")]
import parts  # noqa: E402

NAME = "cover"
GROOVE_W, GROOVE_AT, FILLET = 3.0, 0.5, 3.0
MARGIN = 1.5


def profile(p):
    """The (r, z) outline, counter-clockwise, starting on the axis under the top."""
    R, H, w, tt, rr, dr, gd = (p[k] for k in ("R", "H", "w", "tt", "rr", "dr", "gd"))
    zg = GROOVE_AT * (H - tt)
    return [(0, H - tt), (R - w, H - tt), (R - w, 0), (R, 0), (R, zg - GROOVE_W / 2), (R - gd, zg - GROOVE_W / 2),
            (R - gd, zg + GROOVE_W / 2), (R, zg + GROOVE_W / 2), (R, H), (rr, H), (rr, H - dr), (0, H - dr)]


def landmarks(p):
    R, H, dr = p["R"], p["H"], p["dr"]
    prof = profile(p)
    names = ["cavity_ceiling", "cavity_wall_foot", "skirt_outer_bottom", "groove_low", "groove_floor_low",
             "groove_floor_high", "groove_high"]
    lm = {}
    for a in (0, 90, 180, 270):
        for n, (r, z) in zip(names, prof[1:8]):
            lm["%s_%03d" % (n, a)] = parts.ring(r, a, z)
        lm["rim_top_%03d" % a] = parts.ring(R - FILLET, a, H)  # where the fillet meets the top
        lm["rim_side_%03d" % a] = parts.ring(R, a, H - FILLET)
        lm["recess_top_%03d" % a] = parts.ring(p["rr"], a, H)
        lm["recess_floor_%03d" % a] = parts.ring(p["rr"], a, H - dr)
    lm["recess_centre"] = [0.0, 0.0, H - dr]
    lm["cavity_centre"] = [0.0, 0.0, prof[0][1]]
    return lm


def build(gmsh, p, coarse):
    occ = gmsh.model.occ
    R, H, w, tt, rr, dr, gd = (p[k] for k in ("R", "H", "w", "tt", "rr", "dr", "gd"))
    zg = GROOVE_AT * (H - tt)
    parts.need(gd + MARGIN < w and dr + MARGIN < tt and rr + FILLET + MARGIN < R and zg > GROOVE_W / 2 + MARGIN
               and zg + GROOVE_W / 2 + MARGIN < H - FILLET, "cover", p)
    pts = [occ.addPoint(r, 0, z) for r, z in profile(p)]
    face = occ.addPlaneSurface([occ.addCurveLoop([occ.addLine(pts[i], pts[(i + 1) % len(pts)])
                                                  for i in range(len(pts))])])
    body = [t for t in occ.revolve([(2, face)], 0, 0, 0, 0, 0, 1, 2 * math.pi) if t[0] == 3]
    occ.remove([(2, face)], recursive=True)  # the profile would stay as a stray face
    occ.synchronize()
    rim = parts.circle_curves(gmsh, R, H)
    if not rim:
        raise RuntimeError("cover: the outer top rim was not found")
    part = occ.fillet([body[0][1]], rim, [FILLET])
    parts.finish(gmsh, part, "cover", coarse, 2.0, 8.0)
    return landmarks(p), True


if __name__ == "__main__":
    import family
    family.main(__file__, __doc__.splitlines()[0])
