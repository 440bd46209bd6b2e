#!/usr/bin/python3
"""T-shape family (MEG-IsoQuad paper, Table 1): a tee of three tube arms, arm ends open.

A main tube (radius 20) runs from arm end 1 to arm end 2 through the junction; a branch
tube (radius 14) leaves it upwards to arm end 3. Each arm follows a cubic Bezier path that
leaves the junction along its nominal axis and reaches its displaced end along that axis, so
the arms bend smoothly as the ends move. The two tubes are B-Rep pipes fused by
OpenCASCADE; the end caps are removed, leaving a genus-0 surface with 3 boundaries and one
sharp closed curve where the arms meet. Parameters X_i, Y_i, Z_i: displacement of arm end i.
"""
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))

NAME = "tshape"
R_MAIN, R_BRANCH, ARM, HANDLE = 20.0, 14.0, 100.0, 40.0
STRAIGHT = 35.0  # filleted tee only: straight arm length at the junction
# Nominal arm ends and the axis each arm leaves the junction along.
NOMINAL = [((-ARM, 0, 0), (-1, 0, 0)), ((ARM, 0, 0), (1, 0, 0)), ((0, 0, ARM), (0, 0, 1))]
RIM_ANGLES = (0, 90, 180, 270)
# Landmarks of the junction region whose position no parameter changes: the main tube's circle
# in the plane x = 0 (angle from +y towards +z), on its lower half, away from the branch.
HUB_ANGLES = (0, 180, 225, 270, 315)


def arm_ends(p):
    return [np.add(NOMINAL[i][0], (p["X%d" % (i + 1)], p["Y%d" % (i + 1)], p["Z%d" % (i + 1)]))
            for i in range(3)]


def _bezier_path(occ, start, direction, end):
    d = np.asarray(direction, float)
    ctrl = [np.asarray(start, float), start + HANDLE * d, end - HANDLE * d, np.asarray(end, float)]
    return occ.addBezier([occ.addPoint(*c) for c in ctrl])


def _disk(occ, centre, normal, radius):
    """A disk of `radius` at `centre` facing `normal` (the x or z axis)."""
    disk = occ.addDisk(0, 0, 0, radius, radius)
    if abs(normal[0]) > 0.5:
        occ.rotate([(2, disk)], 0, 0, 0, 0, 1, 0, math.pi / 2)
    occ.translate([(2, disk)], *centre)
    return disk


def _rim_points(prefix, centre, normal, radius):
    """Fixed-angle points on an arm end circle: angle from +y (x arms) or +x (branch)."""
    out = {}
    for a in RIM_ANGLES:
        c, s = math.cos(math.radians(a)), math.sin(math.radians(a))
        off = (0, radius * c, radius * s) if abs(normal[0]) > 0.5 else (radius * c, radius * s, 0)
        out["%s_rim_%03d" % (prefix, a)] = (np.asarray(centre) + off).tolist()
    return out


def _junction_points(gmsh, curves):
    """Points of the junction curve at fixed angles around the branch axis (z)."""
    samples = []
    for c in curves:
        lo, hi = gmsh.model.getParametrizationBounds(1, c)
        t = np.linspace(lo[0], hi[0], 2001)
        samples.append(np.asarray(gmsh.model.getValue(1, c, t)).reshape(-1, 3))
    # Only the branch/main intersection, which lies on the main tube's upper half (z > 0 where
    # the branch leaves along +z). This drops the main pipe's own x = 0 seam (its two Bezier
    # pieces meet there; it reaches down to z = -R_MAIN), which also lies near the junction and
    # would otherwise win the 90/270 degree landmarks on some instances.
    samples = [s for s in samples if s[:, 2].min() > 0.0]
    if not samples:
        raise RuntimeError("T-shape: no branch junction curve found")
    pts = np.vstack(samples)
    ang = np.degrees(np.arctan2(pts[:, 1], pts[:, 0])) % 360
    out = {}
    for a in RIM_ANGLES:
        k = int(np.argmin(np.abs((ang - a + 180) % 360 - 180)))
        out["junction_%03d" % a] = pts[k].tolist()
    return out


def _hub_points():
    """Fixed points of the junction region: the main tube's section at the junction, the circle
    x = 0, y^2 + z^2 = R_MAIN^2, at angles z <= 0 (from +y towards +z). Both main-run paths pass
    through the origin along +x (tangent there on every instance: the sharp tee's two Bezier
    pieces meet at the origin with their handles on the x axis, the filleted tee is straight for
    STRAIGHT mm), so the pipe's section there is this same circle whatever the parameters. On the
    sharp tee the path bends as soon as it leaves the origin, by an amount set by the arm ends,
    so no other point of the main tube is fixed; z <= 0 keeps the points clear of the branch
    (whose path also bends with its end) and of the fillet."""
    out = {}
    for a in HUB_ANGLES:
        c, s = math.cos(math.radians(a)), math.sin(math.radians(a))
        out["hub_%03d" % a] = [0.0, round(R_MAIN * c, 9) + 0.0, round(R_MAIN * s, 9) + 0.0]  # no -0.0
    return out


def _fillet_rim(gmsh, fillet):
    """The fillet's rim on the branch: the circle where the fillet meets the branch tube's
    straight part (radius R_BRANCH round z, below the top of the fillet)."""
    rim = []
    for _, c in gmsh.model.getEntities(1):
        xmin, ymin, zmin, xmax, ymax, zmax = gmsh.model.getBoundingBox(1, c)
        if zmin < 0 or zmax > R_MAIN + fillet + 2:
            continue
        lo, hi = gmsh.model.getParametrizationBounds(1, c)
        xyz = np.asarray(gmsh.model.getValue(1, c, np.linspace(lo[0], hi[0], 9))).reshape(-1, 3)
        if np.abs(np.hypot(xyz[:, 0], xyz[:, 1]) - R_BRANCH).max() < 0.1:
            rim.append(c)
    return rim


def _straight_junction_wires(occ, e1, e2, e3):
    """The filleted tee's arm paths: straight for STRAIGHT mm from the junction, then a cubic
    Bezier to the displaced end (leaving and arriving along the nominal axis). OpenCASCADE's
    fillet failed or left slivers where the sharp tee's Bezier arcs, or their face seam at
    x = 0, met the fillet."""
    def bezier(a, b, d):
        h = np.linalg.norm(b - a) / 3  # handles a third of the chord: no loop when an end moves inwards
        return occ.addBezier([occ.addPoint(*map(float, c)) for c in (a, a + h * d, b - h * d, b)])

    x, z = np.array([1.0, 0, 0]), np.array([0, 0, 1.0])
    a, b, c = -STRAIGHT * x, STRAIGHT * x, STRAIGHT * z
    pa, pb = occ.addPoint(*a), occ.addPoint(*b)
    main = occ.addWire([bezier(np.asarray(e1, float), a, x), occ.addLine(pa, pb), bezier(b, np.asarray(e2, float), x)])
    branch = occ.addWire([occ.addLine(occ.addPoint(0, 0, 0), occ.addPoint(*c)), bezier(c, np.asarray(e3, float), z)])
    return main, branch


def build(gmsh, p, coarse):
    return build_tee(gmsh, p, coarse, fillet=0.0)


def _junction_curves(gmsh):
    """The curves between two different faces near the junction, on the main tube's upper half."""
    out = []
    for _, c in gmsh.model.getEntities(1):
        up, _ = gmsh.model.getAdjacencies(1, c)
        if len(set(up)) != 2:
            continue
        xmin, ymin, zmin, xmax, ymax, zmax = gmsh.model.getBoundingBox(1, c)
        if max(abs(xmin), abs(xmax), abs(ymin), abs(ymax), abs(zmin), abs(zmax)) < R_MAIN + 5:
            out.append(c)
    return out


def build_tee(gmsh, p, coarse, fillet):
    """The tee of parameters p; fillet > 0 rounds the junction with a fillet of that radius
    (t_shape_fillet.py): the junction is then a smooth band, no sharp curve."""
    occ = gmsh.model.occ
    e1, e2, e3 = arm_ends(p)
    if fillet > 0:
        main_wire, branch_wire = _straight_junction_wires(occ, e1, e2, e3)
    else:
        # Main run: E1 -> junction -> E2, tangent +x at the junction (one G1 wire, one pipe).
        ctrl1 = [e1, e1 + (HANDLE, 0, 0), (-HANDLE, 0, 0), (0, 0, 0)]
        ctrl2 = [(0, 0, 0), (HANDLE, 0, 0), e2 - (HANDLE, 0, 0), e2]
        pts1 = [occ.addPoint(*map(float, c)) for c in ctrl1]
        pts2 = [pts1[-1]] + [occ.addPoint(*map(float, c)) for c in ctrl2[1:]]
        main_wire = occ.addWire([occ.addBezier(pts1), occ.addBezier(pts2)])
        branch_wire = occ.addWire([_bezier_path(occ, np.zeros(3), (0, 0, 1), e3)])
    main = occ.addPipe([(2, _disk(occ, e1, (1, 0, 0), R_MAIN))], main_wire)
    profile = _disk(occ, (0, 0, 0), (0, 0, 1), R_BRANCH)
    if fillet > 0:  # the branch pipe's seam off the main axis plane: OCC's fillet piece there folded
        occ.rotate([(2, profile)], 0, 0, 0, 0, 0, 1, math.pi / 4)
    branch = occ.addPipe([(2, profile)], branch_wire)
    fused, _ = occ.fuse([t for t in main if t[0] == 3], [t for t in branch if t[0] == 3])
    occ.synchronize()
    vols = [t for t in fused if t[0] == 3]
    if len(vols) != 1:
        raise RuntimeError("T-shape: fusing the arms gave %d volumes, expected 1" % len(vols))
    if fillet > 0:
        vols = [t for t in occ.fillet([v[1] for v in vols], _junction_curves(gmsh), [fillet]) if t[0] == 3]
        occ.synchronize()
        if len(vols) != 1:
            raise RuntimeError("T-shape: the fillet gave %d volumes, expected 1" % len(vols))
    faces = gmsh.model.getBoundary(vols, oriented=False)
    caps = []
    for _, f in faces:
        com = np.asarray(occ.getCenterOfMass(2, f))
        if min(np.linalg.norm(com - e) for e in (e1, e2, e3)) < 1.0:
            caps.append((2, f))
    if len(caps) != 3:
        raise RuntimeError("T-shape: found %d end caps, expected 3" % len(caps))
    # Keep only the fused solid's faces minus the caps (the pipes' profile disks and the
    # solid itself would otherwise be meshed too).
    keep = {f for _, f in faces} - {f for _, f in caps}
    occ.remove(gmsh.model.getEntities(3))
    occ.remove([(2, f) for _, f in gmsh.model.getEntities(2) if f not in keep])
    occ.synchronize()
    # The junction curve: the curves between two different faces, all near the junction; with a
    # fillet, its rim on the branch (the fillet faces' boundary curves on the branch cylinder).
    if fillet > 0:
        junction = _fillet_rim(gmsh, fillet)
    else:
        junction = _junction_curves(gmsh)
    if not junction:
        raise RuntimeError("T-shape: no junction curve found")
    landmarks = _junction_points(gmsh, junction)
    landmarks.update(_hub_points())
    for i, e in enumerate((e1, e2, e3)):
        landmarks.update(_rim_points("end%d" % (i + 1), e, NOMINAL[i][1], R_BRANCH if i == 2 else R_MAIN))
    # Size from curvature keeps the tubes round; coarse meshes still need ~14 segments
    # around a tube or the dihedral angles of the facets look like sharp edges.
    gmsh.option.setNumber("Mesh.MeshSizeFromCurvature", 15 if coarse else 24)
    gmsh.option.setNumber("Mesh.MeshSizeMax", 20.0 if coarse else 5.0)
    gmsh.option.setNumber("Mesh.MeshSizeMin", 0.5)
    gmsh.option.setNumber("Mesh.Algorithm", 6)
    return landmarks, False


if __name__ == "__main__":
    import family
    family.main(__file__, __doc__.splitlines()[0])
