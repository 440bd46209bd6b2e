#!/usr/bin/python3
"""Y-junction (lateral) family: a straight main tube (radius R) from x = -A to A and a branch
tube (radius r < R) leaving it from the origin at angle beta (degrees) from +x in the xz
plane, Bl long, the junction rounded with a fillet of radius f; the three arm ends are
open. Genus 0, 3 boundaries, smooth (no sharp curve).
"""
import math
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path[:0] = [os.path.join(HERE, "..", "..", "common"), os.path.join(HERE, "..")]
import parts  # noqa: E402

NAME = "yjunction"
MARGIN = 2.0


def _axis(p):
    b = math.radians(p["beta"])
    return np.array([math.cos(b), 0.0, math.sin(b)])


def landmarks(p):
    R, r, A, Bl = (p[k] for k in ("R", "r", "A", "Bl"))
    u = _axis(p)
    v = np.array([-u[2], 0.0, u[0]])  # in the xz plane, normal to the branch axis
    end = Bl * u
    lm = {}
    for a in (0, 90, 180, 270):
        c, s = math.cos(math.radians(a)), math.sin(math.radians(a))
        for sx in (-1, 1):  # angle from +y towards +z
            lm["main%s_rim_%03d" % ("-+"[sx > 0], a)] = [sx * A, R * c, R * s]
        # branch end: angle from +y towards v
        lm["branch_rim_%03d" % a] = (end + r * (c * np.array([0, 1.0, 0]) + s * v)).tolist()
    for sx in (-1, 1):
        lm["main%s_bottom" % "-+"[sx > 0]] = [sx * A / 2, 0.0, -R]
    lm["main_bottom_mid"] = [0.0, 0.0, -R]
    return lm


def build(gmsh, p, coarse):
    occ = gmsh.model.occ
    R, r, A, Bl, f = (p[k] for k in ("R", "r", "A", "Bl", "f"))
    u = _axis(p)
    reach = (R + r) / math.tan(math.radians(p["beta"])) + r + f  # the junction's extent along x
    parts.need(r + f + MARGIN < R and reach + MARGIN < A and (R + f + MARGIN) / u[2] < Bl
               and 30 <= p["beta"] <= 90, "y_junction", p)
    main = occ.addCylinder(-A, 0, 0, 2 * A, 0, 0, R)
    branch = occ.addCylinder(0, 0, 0, *(Bl * u), r)
    body, _ = occ.fuse([(3, main)], [(3, branch)])
    occ.synchronize()
    body = parts.one_solid(body, "y_junction")
    junction = parts.curves_near(gmsh, lambda q: np.abs(np.hypot(q[:, 1], q[:, 2]) - R).max() < 1e-4
                                 and q[:, 2].min() > 0 and np.abs(q[:, 0]).max() < A - 1)
    if not junction:
        raise RuntimeError("y_junction: no junction curve found")
    body = parts.one_solid(occ.fillet([body[0][1]], junction, [f]), "y_junction fillet")
    occ.synchronize()
    parts.open_tubes(gmsh, body, [(-A, 0, 0), (A, 0, 0), tuple(Bl * u)], "y_junction")
    parts.mesh_sizes(gmsh, coarse, 4.0, 20.0)
    return landmarks(p), False


if __name__ == "__main__":
    import family
    family.main(__file__, __doc__.splitlines()[0])
