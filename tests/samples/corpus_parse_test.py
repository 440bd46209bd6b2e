#!/usr/bin/python3
"""Checks how samples/corpus/build_corpus.py reads a measure_family.sh run into its table: a
build that wrote every instance (the quality summary, drift and validation lines), one that
failed on some instances (built counted from the quad files, reason = the first error), one
refused on the reference, and the table row of each. Canned files, no isoquad needed.
Prints "corpus parse ok" or FAIL lines.
"""
import json
import os
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "samples", "corpus"))
import build_corpus as bc  # noqa: E402

TIME = "\tElapsed (wall clock) time (h:mm:ss or m:ss): 0:03.00\n"
fails = []


def check(what, got, want):
    if got != want:
        fails.append("%s: got %r, expected %r" % (what, got, want))


def measure_dir(root, name, build_txt, build_time, objs):
    d = os.path.join(root, name)
    os.makedirs(os.path.join(d, "quads"))
    with open(os.path.join(d, "build.txt"), "w") as f:
        f.write(build_txt)
    with open(os.path.join(d, "build.time"), "w") as f:
        f.write(build_time + TIME)
    for o in objs:
        open(os.path.join(d, "quads", o), "w").close()
    return d


def main():
    meshes = ["p_000.stl", "p_001.stl", "p_002.stl"]
    inst = [{"scaled_jacobian_min": sj, "scaled_jacobian_mean": 0.9 + sj / 10, "distance_max_rel": 1e-3 * (k + 1),
             "distance_mean_rel": 1e-5, "transfer": "replay", "mesh": m}
            for k, (m, sj) in enumerate(zip(meshes, (0.5, 0.4, 0.6)))]
    with tempfile.TemporaryDirectory() as root:
        ok = measure_dir(root, "ok", json.dumps({"instances": inst}), "", [])
        text = ("drift max 2.50 mean 0.40 edge lengths (worst: rim_090 at p_001)\n"
                "quads: a.obj vs a.stl: distance max 0.2000% mean 0.0100% of diag 10\n"
                "== validation drift (each validation instance against the family's reference instance)\n"
                "drift max 1.00 mean 0.30 edge lengths (worst: rim_000 at p_val_000)\n")
        m = bc.parse_measure(ok, text, meshes)
        check("ok built", (m["built"], m["total"], m["reason"]), (3, 3, ""))
        check("ok SJ", tuple(round(v, 9) for v in m["sj"]), (0.4, 0.95))
        check("ok distance max", m["dist"][0], 3e-3)
        check("ok drift", (m["drift"], m["drift_worst"], m["vdrift"]), ((2.5, 0.4), "rim_090", (1.0, 0.3)))
        check("ok validation distance", m["vdist"], (2e-3, 1e-4))
        check("ok wall", m["wall"], 3.0)
        check("ok full build", bc.full_build(m), True)

        part = measure_dir(root, "part", "", "isoquad build: error: p_001.stl: 2 quads are inverted\n"
                           "isoquad build: error: p_002.stl: 1 quads are inverted\n"
                           "isoquad build: 2 of 3 instances failed; no ROM written\n", ["p_000.obj", "layout.obj"])
        m = bc.parse_measure(part, "", meshes)
        check("partial built", (m["built"], m["total"]), (1, 3))
        check("partial reason", m["reason"], "2 of 3 failed; first: p_001.stl: 2 quads are inverted")
        check("partial full build", bc.full_build(m), False)

        ref = measure_dir(root, "ref", "", "isoquad build: error: /x/y/p_001.stl: region 1: no template\n", [])
        m = bc.parse_measure(ref, "", meshes)
        check("refused", (m["built"], m["reason"], m["sj"]), (0, "p_001.stl: region 1: no template", None))

        row = {"name": "fam", "topology": "1, 0, 2, 0", "check": "ok",
               "measure": {"replay": bc.parse_measure(ok, text, meshes), "transport": m}}
        lines = bc.table([row], ["replay", "transport"]).splitlines()
        check("table rows", len(lines), 4)
        check("table replay row", lines[2].split(" | ")[4:6], ["3/3", "0.400 / 0.950"])
        check("table transport reason", lines[3].split(" | ")[-1], "p_001.stl: region 1: no template |")
    for f in fails:
        print("FAIL", f)
    print("corpus parse ok" if not fails else "%d failures" % len(fails))
    sys.exit(1 if fails else 0)


if __name__ == "__main__":
    main()
