"""Shared B-Rep helpers of the corpus families (samples/corpus/*/): the pieces several parts
are made of, the checks every build ends with, and the mesh sizes. The command line, design
tables and output files are samples/common/family.py's.
"""
import math

import numpy as np


def ring(r, deg, z, cx=0.0, cy=0.0):
    """The point at angle `deg` (from +x) on the circle of radius r round (cx, cy) at height z."""
    a = math.radians(deg)
    return [cx + r * math.cos(a), cy + r * math.sin(a), z]


def one_solid(tags, what):
    """The single volume of a boolean's result, or a RuntimeError naming the part."""
    vols = [t for t in tags if t[0] == 3]
    if len(vols) != 1:
        raise RuntimeError("%s: the boolean operations gave %d solids, expected 1" % (what, len(vols)))
    return vols


def need(ok, what, p):
    """Refuses parameters that would change the part's topology (say which part and values)."""
    if not ok:
        raise ValueError("%s: parameters outside the family's topology: %s" % (what, p))


def mesh_sizes(gmsh, coarse, size_full, size_coarse, size_min=0.3):
    """Sizes from curvature keep round features round: coarse meshes still get ~15 segments
    per circle, since coarser facets meet at dihedral angles above the 35 degree sharp-edge
    threshold of `isoquad inspect` and would read as sharp features."""
    gmsh.option.setNumber("Mesh.MeshSizeFromCurvature", 15 if coarse else 24)
    gmsh.option.setNumber("Mesh.MeshSizeMax", size_coarse if coarse else size_full)
    gmsh.option.setNumber("Mesh.MeshSizeMin", size_min)
    gmsh.option.setNumber("Mesh.Algorithm", 6)


def finish(gmsh, tags, what, coarse, size_full, size_coarse, size_min=0.3):
    """The end of every closed part's build: the model synchronised, the boolean's result
    checked to be one solid, the mesh sizes set."""
    gmsh.model.occ.synchronize()
    one_solid(tags, what)
    mesh_sizes(gmsh, coarse, size_full, size_coarse, size_min)


def curves_near(gmsh, test):
    """Tags of the model's curves whose 9 sample points all satisfy test(xyz array 9x3)."""
    out = []
    for _, c in gmsh.model.getEntities(1):
        lo, hi = gmsh.model.getParametrizationBounds(1, c)
        xyz = np.asarray(gmsh.model.getValue(1, c, np.linspace(lo[0], hi[0], 9))).reshape(-1, 3)
        if test(xyz):
            out.append(c)
    return out


def circle_curves(gmsh, r, z, cx=0.0, cy=0.0, tol=0.05):
    """The curves lying on the horizontal circle of radius r round (cx, cy) at height z."""
    return curves_near(gmsh, lambda q: np.abs(np.hypot(q[:, 0] - cx, q[:, 1] - cy) - r).max() < tol
                       and np.abs(q[:, 2] - z).max() < tol)


def hull_of_circles(occ, c1, r1, c2, r2, z):
    """A plane surface at height z: the convex hull of two disks (centres c1, c2 in xy, radii
    r1 >= r2, not nested), bounded by two arcs and their two outer tangent lines, which meet
    the arcs tangentially (a smooth outline without corners). r1 == r2 gives a stadium."""
    c1, c2 = np.asarray(c1, float), np.asarray(c2, float)
    d = c2 - c1
    dist = float(np.linalg.norm(d))
    u = d / dist
    v = np.array([-u[1], u[0]])
    th = math.acos((r1 - r2) / dist)  # tangent points at angle +-th from the centre line

    def at(c, r, ang):  # point of circle (c, r) at angle ang from the direction u
        return occ.addPoint(*(c + r * (math.cos(ang) * u + math.sin(ang) * v)), z)

    o1, o2 = occ.addPoint(*c1, z), occ.addPoint(*c2, z)
    t1u, t1l, far1 = at(c1, r1, th), at(c1, r1, -th), at(c1, r1, math.pi)
    t2u, t2l, far2 = at(c2, r2, th), at(c2, r2, -th), at(c2, r2, 0.0)
    # Each arc split at its far point: gmsh's arcs must span less than half a turn.
    loop = [occ.addLine(t2u, t1u), occ.addCircleArc(t1u, o1, far1), occ.addCircleArc(far1, o1, t1l),
            occ.addLine(t1l, t2l), occ.addCircleArc(t2l, o2, far2), occ.addCircleArc(far2, o2, t2u)]
    return occ.addPlaneSurface([occ.addCurveLoop(loop)])


def prism(occ, surface, height):
    """The solid swept by a plane surface (facing +z) up by `height`."""
    out = occ.extrude([(2, surface)], 0, 0, height)
    return [t for t in out if t[0] == 3]


def open_tubes(gmsh, vols, cap_centres, what, tol=1.0):
    """Removes the solid and its end caps (faces whose centre of mass lies within tol of one
    of cap_centres), leaving the open tube surface; refuses a count other than one cap each."""
    occ = gmsh.model.occ
    faces = gmsh.model.getBoundary(vols, oriented=False)
    caps = [f for _, f in faces
            if min(np.linalg.norm(np.asarray(occ.getCenterOfMass(2, f)) - np.asarray(c, float))
                   for c in cap_centres) < tol]
    if len(caps) != len(cap_centres):
        raise RuntimeError("%s: found %d end caps, expected %d" % (what, len(caps), len(cap_centres)))
    keep = {f for _, f in faces} - set(caps)
    occ.remove(gmsh.model.getEntities(3))
    occ.remove([(2, f) for _, f in gmsh.model.getEntities(2) if f not in keep])
    occ.synchronize()
