#!/usr/bin/python3
"""Checks a generated family without the C++ tools: every mesh (and validation mesh) read
back from its STL, vertices merged by exact position, must be one manifold, consistently
oriented component with the expected genus and boundary count, and every instance must
have the same landmark names and the expected sharp-feature graph (curve and corner counts).
With --landmark-tolerance T, every landmark must also lie within T median edge lengths of its
mesh (landmarks are computed from the parameters: this catches a wrong formula).

usage: check_family.py OUT_DIR --genus G --boundaries B --feature-curves C --feature-corners K
                       [--landmark-tolerance T]
Exit 0 when all pass, 1 naming each failing instance otherwise.
"""
import argparse
import csv
import json
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mesh_io  # noqa: E402
from topology import feature_graph, topology  # noqa: E402


def distance_to_triangles(q, points, tris):
    """Distance from point q to the nearest of the triangles (exact: the nearest of the plane
    projection when it falls inside and the three edges)."""
    a, b, c = points[tris[:, 0]], points[tris[:, 1]], points[tris[:, 2]]
    n = np.cross(b - a, c - a)
    n /= np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-30)
    h = np.einsum("ij,ij->i", q - a, n)
    foot = q - h[:, None] * n
    inside = np.ones(len(tris), dtype=bool)
    for p0, p1 in ((a, b), (b, c), (c, a)):  # the foot on the inner side of every edge
        inside &= np.einsum("ij,ij->i", np.cross(p1 - p0, foot - p0), n) >= 0
    best = np.where(inside, np.abs(h), np.inf)
    for p0, p1 in ((a, b), (b, c), (c, a)):
        e = p1 - p0
        t = np.clip(np.einsum("ij,ij->i", q - p0, e) / np.maximum(np.einsum("ij,ij->i", e, e), 1e-30), 0, 1)
        best = np.minimum(best, np.linalg.norm(q - (p0 + t[:, None] * e), axis=1))
    return float(best.min())


def check_dir(d, genus, boundaries, expect_features, failures, landmark_tolerance=None):
    params = os.path.join(d, "params.csv")
    with open(params, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        failures.append("%s: no instance" % params)
    with open(os.path.join(d, "landmarks.json")) as f:
        lm = json.load(f)["instances"]
    names = [sorted(i["points"]) for i in lm]
    if any(n != names[0] for n in names) or not names[0]:
        failures.append("%s: landmark names differ across instances (or are empty)" % d)
    tri = []
    points_of = {i["mesh"]: i["points"] for i in lm}
    for r in rows:
        path = os.path.join(d, r["mesh"])
        pts, tris = mesh_io.read_binary_stl(path)
        t = topology(tris)
        tri.append(t["faces"])
        bad = []
        if t["components"] != 1:
            bad.append("%d components" % t["components"])
        if t["non_manifold_edges"]:
            bad.append("%d non-manifold edges" % t["non_manifold_edges"])
        if t["orientation_conflicts"]:
            bad.append("%d edges with inconsistent orientation" % t["orientation_conflicts"])
        if t["genus"] != genus or t["boundary_loops"] != boundaries:
            bad.append("genus %d boundaries %d, expected genus %d boundaries %d"
                       % (t["genus"], t["boundary_loops"], genus, boundaries))
        graph = feature_graph(pts, tris)
        if graph[:2] != expect_features:
            bad.append("sharp-feature graph has %d curves and %d corners, expected %d and %d"
                       % (graph[0], graph[1], expect_features[0], expect_features[1]))
        if landmark_tolerance is not None:
            edge = float(np.median(np.linalg.norm(pts[tris[:, 1]] - pts[tris[:, 0]], axis=1)))
            for name, q in sorted(points_of.get(r["mesh"], {}).items()):
                dist = distance_to_triangles(np.asarray(q, float), pts, tris)
                if dist > landmark_tolerance * edge:
                    bad.append("landmark %s lies %.3g from the surface (%.2f median edges)" % (name, dist, dist / edge))
        if bad:
            failures.append("%s: %s" % (path, "; ".join(bad)))
    return len(rows), tri


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("out")
    ap.add_argument("--genus", type=int, required=True)
    ap.add_argument("--boundaries", type=int, required=True)
    ap.add_argument("--feature-curves", type=int, required=True,
                    help="expected sharp curves (dihedral > 35 degrees, as isoquad inspect, boundaries not counted)")
    ap.add_argument("--feature-corners", type=int, required=True)
    ap.add_argument("--landmark-tolerance", type=float, default=None,
                    help="also require every landmark within this many median edge lengths of its mesh")
    a = ap.parse_args()
    failures = []
    n, tri = check_dir(a.out, a.genus, a.boundaries,
                       (a.feature_curves, a.feature_corners), failures, a.landmark_tolerance)
    nv, vtri = check_dir(os.path.join(a.out, "validation"), a.genus, a.boundaries,
                         (a.feature_curves, a.feature_corners), failures, a.landmark_tolerance)
    for f in failures:
        print("FAIL", f)
    allt = tri + vtri
    print("%s: %d instances + %d validation, genus %d, %d boundaries expected; triangles %d..%d; %s"
          % (a.out, n, nv, a.genus, a.boundaries, min(allt), max(allt),
             "all consistent" if not failures else "%d failures" % len(failures)))
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
