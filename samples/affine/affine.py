#!/usr/bin/python3
"""Affine family (exact vertex analogy): ONE CAD part, the genus-2 plate of plate.py at its
design centre (100 x 60 x 7 slab, two holes of radius 6.5, 35 apart), mapped by x -> A x with
A = [[sx, shear*sy, 0], [0, sy, 0], [0, 0, sz]] (scale the axes, then shear x along y). The
B-Rep itself is transformed (OpenCASCADE affineTransform) before gmsh meshes it, with mesh
sizes in absolute mm, so every instance has its own triangulation. The analogous point of a
point q of instance j on instance i is exactly A_i A_j^-1 q; affine.json stores every A.
"""
import json
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "common"))
sys.path.insert(0, os.path.join(HERE, "..", "plate"))
import plate  # noqa: E402

NAME = "affine"
BASE = {"r1": 6.5, "r2": 6.5, "sep": 35.0, "thickness": 7.0}  # plate.py's design centre


def matrix(p):
    """A (3 x 3) of the parameters: diag(sx, sy, sz), then x += shear * y."""
    sx, sy, sz, k = p["sx"], p["sy"], p["sz"], p["shear"]
    if min(sx, sy, sz) <= 0:
        raise ValueError("affine: scales must be positive: %s" % p)
    return np.array([[sx, k * sy, 0.0], [0.0, sy, 0.0], [0.0, 0.0, sz]])


def build(gmsh, p, coarse):
    a = matrix(p)
    landmarks, closed = plate.build(gmsh, BASE, coarse)  # also sets plate's absolute mesh sizes
    occ = gmsh.model.occ
    occ.affineTransform(gmsh.model.getEntities(3), np.hstack([a, np.zeros((3, 1))]).ravel().tolist())
    occ.synchronize()
    if len(gmsh.model.getEntities(3)) != 1 or len(gmsh.model.getEntities(2)) != 8:
        raise RuntimeError("affine: the transformed plate has %d solids, %d faces (expected 1, 8)"
                           % (len(gmsh.model.getEntities(3)), len(gmsh.model.getEntities(2))))
    return {k: (a @ np.asarray(v, float)).tolist() for k, v in landmarks.items()}, closed


def sidecar(instances):
    """affine.json: mesh name -> A (3 x 3, as its rows) of every instance of this set, one line each."""
    head = {"note": "x_instance = A x_base for every point of the base part; A as its 3 rows; the analogous "
                    "point of q on instance i is A_j A_i^-1 q on instance j",
            "base": {"script": "plate/plate.py", "params": BASE}}
    lines = ['  %s: %s' % (json.dumps(mesh), json.dumps([[round(float(c), 12) for c in row] for row in matrix(p)]))
             for mesh, p in instances]
    text = json.dumps(head, indent=1)[:-2] + ',\n "matrices": {\n' + ",\n".join(lines) + "\n }\n}\n"
    json.loads(text)  # well formed
    return "affine.json", text


if __name__ == "__main__":
    import family
    family.main(__file__, __doc__.splitlines()[0])
