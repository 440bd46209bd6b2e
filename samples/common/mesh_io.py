"""Triangle meshes out of gmsh: consistent orientation and binary STL files.

gmsh orients each CAD face's triangles by that face's parametrisation, so neighbouring
faces may disagree; STL readers that build a half-edge mesh need one orientation.
"""
import struct
from collections import deque

import numpy as np


def gmsh_triangles(gmsh):
    """Returns (points Nx3 float64, triangles Mx3 int) of every 2-D triangle in the model."""
    tags, coords, _ = gmsh.model.mesh.getNodes()
    points = np.asarray(coords, dtype=np.float64).reshape(-1, 3)
    index = {int(t): i for i, t in enumerate(tags)}
    tris = []
    for dim, surf in gmsh.model.getEntities(2):
        types, _, nodes = gmsh.model.mesh.getElements(dim, surf)
        for etype, enodes in zip(types, nodes):
            if etype != 2:  # 3-node triangles only; the scripts never ask for other types
                raise RuntimeError("surface %d has element type %d, expected triangles" % (surf, etype))
            tris.append(np.asarray(enodes, dtype=np.int64).reshape(-1, 3))
    if not tris:
        raise RuntimeError("gmsh produced no triangles")
    tris = np.vstack(tris)
    tris = np.vectorize(index.__getitem__)(tris)
    used = np.unique(tris)
    remap = -np.ones(len(points), dtype=np.int64)
    remap[used] = np.arange(len(used))
    return points[used], remap[tris]


def orient_consistently(tris, closed_outward_points=None):
    """Returns the triangles flipped so that each edge is used once in each direction.

    Breadth-first over edge-adjacent triangles. When `closed_outward_points` is given the
    surface is closed and the result is turned so that its signed volume is positive.
    Raises RuntimeError on a non-manifold edge or a non-orientable surface.
    """
    tris = np.array(tris, dtype=np.int64)
    edge_faces = {}
    for f, (a, b, c) in enumerate(tris):
        for u, v in ((a, b), (b, c), (c, a)):
            edge_faces.setdefault((min(u, v), max(u, v)), []).append(f)
    for e, fs in edge_faces.items():
        if len(fs) > 2:
            raise RuntimeError("non-manifold edge %s shared by %d triangles" % (e, len(fs)))

    def has_directed(f, u, v):
        a, b, c = tris[f]
        return (a, b) == (u, v) or (b, c) == (u, v) or (c, a) == (u, v)

    done = np.zeros(len(tris), dtype=bool)
    for seed in range(len(tris)):
        if done[seed]:
            continue
        done[seed] = True
        queue = deque([seed])
        while queue:
            f = queue.popleft()
            a, b, c = tris[f]
            for u, v in ((a, b), (b, c), (c, a)):
                for g in edge_faces[(min(u, v), max(u, v))]:
                    if g == f:
                        continue
                    if not done[g]:
                        if has_directed(g, u, v):  # same direction: g disagrees with f
                            tris[g] = tris[g][::-1]
                        done[g] = True
                        queue.append(g)
                    elif has_directed(g, u, v):
                        raise RuntimeError("surface is not orientable")
    if closed_outward_points is not None:
        p = closed_outward_points
        vol = np.einsum("ij,ij->i", p[tris[:, 0]], np.cross(p[tris[:, 1]], p[tris[:, 2]])).sum() / 6
        if vol < 0:
            tris = tris[:, ::-1]
    return tris


def write_binary_stl(path, points, tris, header="isoquad sample (gmsh/OpenCASCADE)"):
    """Writes a binary STL (float32 coordinates, per-face normals)."""
    p = points.astype(np.float32)
    v0, v1, v2 = p[tris[:, 0]], p[tris[:, 1]], p[tris[:, 2]]
    n = np.cross(v1 - v0, v2 - v0)
    n /= np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-30)
    rec = np.zeros(len(tris), dtype=[("n", "<f4", 3), ("v", "<f4", (3, 3)), ("attr", "<u2")])
    rec["n"] = n
    rec["v"] = np.stack([v0, v1, v2], axis=1)
    with open(path, "wb") as f:
        f.write(header.encode()[:80].ljust(80, b"\0"))
        f.write(struct.pack("<I", len(tris)))
        f.write(rec.tobytes())


def read_binary_stl(path):
    """Returns (points, triangles) of a binary STL, vertices merged by exact position."""
    with open(path, "rb") as f:
        data = f.read()
    if len(data) < 84:
        raise RuntimeError("%s: truncated STL" % path)
    (n,) = struct.unpack_from("<I", data, 80)
    if len(data) != 84 + 50 * n:
        raise RuntimeError("%s: STL size does not match its %d triangles" % (path, n))
    rec = np.frombuffer(data, offset=84, count=n,
                        dtype=[("n", "<f4", 3), ("v", "<f4", (3, 3)), ("attr", "<u2")])
    corners = rec["v"].reshape(-1, 3)
    points, inverse = np.unique(corners, axis=0, return_inverse=True)
    return points.astype(np.float64), inverse.reshape(-1, 3)
