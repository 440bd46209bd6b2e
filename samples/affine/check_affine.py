#!/usr/bin/python3
"""Checks a generated affine family (affine.py) without the C++ tools, in OUT_DIR and its
validation/ folder:
  - params.csv has the expected number of instances (--instances N, validation: at least one);
  - affine.json stores a 3 x 3 matrix for exactly the meshes of params.csv, equal to the one
    of the instance's parameters (affine.matrix), with det > 0;
  - each mesh is its A times the base part: A^-1 maps the STL's bounding box onto the plate's
    [-50, 50] x [-30, 30] x [0, 7], and the 8 corner landmarks (A times the plate's corners)
    are vertices of the mesh;
  - the triangulations differ: no instance's vertices, mapped back by A^-1, are the
    reference's (instance 0's) mapped back (gmsh meshed each instance on its own).

usage: check_affine.py OUT_DIR [--instances N]
Prints "affine family ok" and exits 0 when all pass, prints each FAIL and exits 1 otherwise.
"""
import argparse
import csv
import json
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "common"))
sys.path.insert(0, HERE)
import affine  # noqa: E402
import family  # noqa: E402
import mesh_io  # noqa: E402
import plate  # noqa: E402  (affine puts samples/plate on the path)


def check_set(d, expect, failures):
    with open(os.path.join(d, "params.csv"), newline="") as f:
        rows = list(csv.DictReader(f))
    if expect is not None and len(rows) != expect:
        failures.append("%s: %d instances, expected %d" % (d, len(rows), expect))
    if not rows:
        failures.append("%s: no instance" % d)
        return []
    with open(os.path.join(d, "affine.json")) as f:
        mats = json.load(f)["matrices"]
    if sorted(mats) != sorted(r["mesh"] for r in rows):
        failures.append("%s: affine.json names %s, params.csv %s" % (d, sorted(mats), sorted(r["mesh"] for r in rows)))
        return []
    with open(os.path.join(d, "landmarks.json")) as f:
        marks = {i["mesh"]: i["points"] for i in json.load(f)["instances"]}
    base = affine.BASE
    lo = np.array([-plate.LENGTH / 2, -plate.WIDTH / 2, 0.0])
    hi = np.array([plate.LENGTH / 2, plate.WIDTH / 2, base["thickness"]])
    out = []
    for r in rows:
        mesh = r["mesh"]
        a = np.asarray(mats[mesh], float)
        want = affine.matrix({family.parameter_name(k): float(v) for k, v in r.items() if k != "mesh"})
        if a.shape != (3, 3) or not np.allclose(a, want, atol=1e-9) or np.linalg.det(a) <= 0:
            failures.append("%s/%s: stored A %s, its parameters give %s" % (d, mesh, a.tolist(), want.tolist()))
            continue
        pts, tris = mesh_io.read_binary_stl(os.path.join(d, mesh))
        back = pts @ np.linalg.inv(a).T
        if not (np.allclose(back.min(axis=0), lo, atol=1e-4) and np.allclose(back.max(axis=0), hi, atol=1e-4)):
            failures.append("%s/%s: A^-1 maps the mesh onto the box %s..%s, not the plate's %s..%s"
                            % (d, mesh, back.min(axis=0).round(4).tolist(), back.max(axis=0).round(4).tolist(),
                               lo.tolist(), hi.tolist()))
        corners = [v for k, v in marks[mesh].items() if k.startswith("corner_")]
        far = max(np.linalg.norm(pts - np.asarray(c), axis=1).min() for c in corners)
        if len(corners) != 8 or far > 1e-4:
            failures.append("%s/%s: %d corner landmarks, farthest %.2g from a mesh vertex" % (d, mesh, len(corners), far))
        out.append((mesh, len(tris), back))
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("out")
    ap.add_argument("--instances", type=int, default=None, help="expected design instance count")
    args = ap.parse_args()
    failures = []
    inst = check_set(args.out, args.instances, failures)
    val = check_set(os.path.join(args.out, "validation"), None, failures)
    if inst:
        ref_mesh, ref_tris, ref_back = inst[0]
        same = []
        for mesh, ntri, back in inst[1:] + val:
            if ntri == ref_tris and len(back) == len(ref_back):
                # same counts: a mere copy of the reference would map back onto its vertices
                d = np.sqrt(((np.sort(back, axis=0) - np.sort(ref_back, axis=0)) ** 2).sum(axis=1)).max()
                if d < 1e-3:
                    same.append(mesh)
        if same:
            failures.append("%s: the triangulation of %s is the reference's mapped by A" % (args.out, ", ".join(same)))
        counts = [n for _, n, _ in inst + val]
        print("%s: %d instances + %d validation, triangles %d..%d (%d distinct counts), every A stored"
              % (args.out, len(inst), len(val), min(counts), max(counts), len(set(counts))))
    for f in failures:
        print("FAIL: " + f)
    if failures:
        sys.exit(1)
    print("affine family ok")


if __name__ == "__main__":
    main()
