#!/usr/bin/python3
"""Checks a generated family without the C++ tools: every mesh (and validation mesh) read
back from its STL, vertices merged by exact position, must be one manifold, consistently
oriented component with the expected genus and boundary count, and every instance must
have the same landmark names and the expected sharp-feature graph (curve and corner counts).

usage: check_family.py OUT_DIR --genus G --boundaries B --feature-curves C --feature-corners K
Exit 0 when all pass, 1 naming each failing instance otherwise.
"""
import argparse
import csv
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mesh_io  # noqa: E402
from topology import feature_graph, topology  # noqa: E402


def check_dir(d, genus, boundaries, expect_features, failures):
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
    a = ap.parse_args()
    failures = []
    n, tri = check_dir(a.out, a.genus, a.boundaries,
                      (a.feature_curves, a.feature_corners), failures)
    nv, vtri = check_dir(os.path.join(a.out, "validation"), a.genus, a.boundaries,
                      (a.feature_curves, a.feature_corners), failures)
    for f in failures:
        print("FAIL", f)
    allt = tri + vtri
    print("%s: %d instances + %d validation, genus %d, %d boundaries expected; triangles %d..%d; %s"
          % (a.out, n, nv, a.genus, a.boundaries, min(allt), max(allt),
             "all consistent" if not failures else "%d failures" % len(failures)))
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
