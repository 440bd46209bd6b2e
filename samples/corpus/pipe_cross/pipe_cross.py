#!/usr/bin/python3
"""Pipe cross family: a main tube (radius R) from x = -A to A crossed by a branch tube
(radius r < R) from y = -B to B, both straight, their two junction curves rounded with
fillets of radius f; the four arm ends are open. Genus 0, 4 boundaries, smooth (no sharp
curve: the fillets meet both tubes tangentially).
"""
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path[:0] = [os.path.join(HERE, "..", "..", "common"), os.path.join(HERE, "..")]
import parts  # noqa: E402

NAME = "pipecross"
MARGIN = 2.0


def landmarks(p):
    R, r, A, B, f = (p[k] for k in ("R", "r", "A", "B", "f"))
    lm = {}
    for a in (0, 90, 180, 270):
        # arm end rims: angle from +y (main arms) or from +x (branch arms) towards +z
        for sx in (-1, 1):
            y, z = parts.ring(R, a, 0)[:2]
            lm["main%s_rim_%03d" % ("-+"[sx > 0], a)] = [sx * A, y, z]
        for sy in (-1, 1):
            x, z = parts.ring(r, a, 0)[:2]
            lm["branch%s_rim_%03d" % ("-+"[sy > 0], a)] = [x, sy * B, z]
    for sx in (-1, 1):  # main tube's top and bottom lines, halfway out
        lm["main%s_top" % "-+"[sx > 0]] = [sx * A / 2, 0.0, R]
        lm["main%s_bottom" % "-+"[sx > 0]] = [sx * A / 2, 0.0, -R]
    return lm


def build(gmsh, p, coarse):
    occ = gmsh.model.occ
    R, r, A, B, f = (p[k] for k in ("R", "r", "A", "B", "f"))
    parts.need(r + f + MARGIN < R and R + f + MARGIN < B and r + f + MARGIN < A, "pipe_cross", p)
    main = occ.addCylinder(-A, 0, 0, 2 * A, 0, 0, R)
    branch = occ.addCylinder(0, -B, 0, 0, 2 * B, 0, r)
    body, _ = occ.fuse([(3, main)], [(3, branch)])
    occ.synchronize()
    body = parts.one_solid(body, "pipe_cross")
    # the junction curves: on the main tube's surface, within the branch's reach
    junction = parts.curves_near(gmsh, lambda q: abs(q[:, 0]).max() < r + 1e-6 and abs(q[:, 1]).max() < R + 1e-6
                                 and abs(q[:, 1]).min() > 1e-3)
    if len(junction) < 2:
        raise RuntimeError("pipe_cross: %d junction curves found, expected 2 or more" % len(junction))
    body = parts.one_solid(occ.fillet([body[0][1]], junction, [f]), "pipe_cross fillet")
    occ.synchronize()
    parts.open_tubes(gmsh, body, [(-A, 0, 0), (A, 0, 0), (0, -B, 0), (0, B, 0)], "pipe_cross")
    parts.mesh_sizes(gmsh, coarse, 4.0, 20.0)
    return landmarks(p), False


if __name__ == "__main__":
    import family
    family.main(__file__, __doc__.splitlines()[0])
