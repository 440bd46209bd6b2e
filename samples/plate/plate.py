#!/usr/bin/python3
"""Genus-2 plate family (MEG-IsoQuad paper, Fig. 4): a 100 x 60 slab of thickness
`thickness` with two round through-holes of radii r1 and r2, centred `sep` apart on the
long axis. A closed B-Rep solid (box minus two cylinders): genus 2, 12 straight sharp edges
meeting at 8 corners, and 4 sharp hole circles.
"""
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))

NAME = "plate"
LENGTH, WIDTH = 100.0, 60.0


def landmarks(p):
    r1, r2, sep, t = p["r1"], p["r2"], p["sep"], p["thickness"]
    lm = {}
    for sx in (-1, 1):
        for sy in (-1, 1):
            for sz, zname in ((0, "bottom"), (1, "top")):
                lm["corner_%s%s_%s" % ("-+"[sx > 0], "-+"[sy > 0], zname)] = [
                    sx * LENGTH / 2, sy * WIDTH / 2, sz * t]
    for name, cx, r in (("hole1", -sep / 2, r1), ("hole2", sep / 2, r2)):
        for a in (0, 90, 180, 270):
            c, s = math.cos(math.radians(a)), math.sin(math.radians(a))
            for z, zname in ((0.0, "bottom"), (t, "top")):
                lm["%s_%s_%03d" % (name, zname, a)] = [cx + r * c, r * s, z]
    return lm


def build(gmsh, p, coarse):
    occ = gmsh.model.occ
    r1, r2, sep, t = p["r1"], p["r2"], p["sep"], p["thickness"]
    if not (r1 > 0 and r2 > 0 and t > 0 and r1 + r2 < sep and sep / 2 + max(r1, r2) < LENGTH / 2
            and max(r1, r2) < WIDTH / 2):
        raise ValueError("plate: parameters give overlapping or open holes: %s" % p)
    slab = occ.addBox(-LENGTH / 2, -WIDTH / 2, 0, LENGTH, WIDTH, t)
    holes = [(3, occ.addCylinder(-sep / 2, 0, -1, 0, 0, t + 2, r1)),
             (3, occ.addCylinder(sep / 2, 0, -1, 0, 0, t + 2, r2))]
    part, _ = occ.cut([(3, slab)], holes)
    occ.synchronize()
    if len([x for x in part if x[0] == 3]) != 1:
        raise RuntimeError("plate: boolean cut gave %d solids" % len(part))
    gmsh.option.setNumber("Mesh.MeshSizeFromCurvature", 15 if coarse else 24)
    gmsh.option.setNumber("Mesh.MeshSizeMax", 12.0 if coarse else 2.8)
    gmsh.option.setNumber("Mesh.MeshSizeMin", 0.3)
    gmsh.option.setNumber("Mesh.Algorithm", 6)
    return landmarks(p), True


if __name__ == "__main__":
    import family
    family.main(__file__, __doc__.splitlines()[0])
