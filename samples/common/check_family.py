#!/usr/bin/python3
"""Checks a generated family without the C++ tools: every mesh (and validation mesh) read
back from its STL, vertices merged by exact position, must be one manifold, consistently
oriented component with the expected genus and boundary count, and every instance must
have the same landmark names.

usage: check_family.py OUT_DIR --genus G --boundaries B
Exit 0 when all pass, 1 naming each failing instance otherwise.
"""
import argparse
import csv
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mesh_io  # noqa: E402
from topology import topology  # noqa: E402


def check_dir(d, genus, boundaries, failures):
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
        if bad:
            failures.append("%s: %s" % (path, "; ".join(bad)))
    return len(rows), tri


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("out")
    ap.add_argument("--genus", type=int, required=True)
    ap.add_argument("--boundaries", type=int, required=True)
    a = ap.parse_args()
    failures = []
    n, tri = check_dir(a.out, a.genus, a.boundaries, failures)
    nv, vtri = check_dir(os.path.join(a.out, "validation"), a.genus, a.boundaries, failures)
    for f in failures:
        print("FAIL", f)
    allt = tri + vtri
    print("%s: %d instances + %d validation, genus %d, %d boundaries expected; triangles %d..%d; %s"
          % (a.out, n, nv, a.genus, a.boundaries, min(allt), max(allt),
             "all consistent" if not failures else "%d failures" % len(failures)))
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
