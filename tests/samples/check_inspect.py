#!/usr/bin/python3
"""Runs `isoquad inspect --family PARAMS --json` on a generated sample family and checks its
report: the family is consistent, every instance is ok, one component, the expected genus
and boundary count, and the expected number of sharp (non-boundary) feature curves and
corners in every instance. The JSON layout is the one of docs/inspect.md (family object
with `consistent` and `instances[].inspect.{topology,features}`).

usage: check_inspect.py ISOQUAD PARAMS_CSV --genus G --boundaries B --curves C --corners K
Exit 0 pass, 1 fail, 77 (CTest skip) while `isoquad inspect` is still a placeholder.
"""
import argparse
import json
import subprocess
import sys


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("isoquad")
    ap.add_argument("params")
    for k in ("genus", "boundaries", "curves", "corners"):
        ap.add_argument("--" + k, type=int, required=True)
    a = ap.parse_args()
    run = subprocess.run([a.isoquad, "inspect", "--family", a.params, "--json"],
                         capture_output=True, text=True)
    if "not implemented yet" in run.stderr:
        print("isoquad inspect is not implemented in this build: skipped")
        sys.exit(77)
    try:
        report = json.loads(run.stdout)
    except json.JSONDecodeError as e:
        print("exit %d, stdout is not JSON (%s); stderr:\n%s" % (run.returncode, e, run.stderr[-2000:]))
        sys.exit(1)
    fails = []
    if run.returncode != 0:
        fails.append("isoquad inspect exited %d" % run.returncode)
    if report.get("consistent") is not True:
        fails.append("family not reported consistent")
    instances = report.get("instances") or []
    if not instances:
        fails.append("no instances in the report")
    for inst in instances:
        name = inst.get("mesh")
        if not inst.get("ok"):
            fails.append("%s: not ok: error=%s differences=%s" % (name, inst.get("error"), inst.get("differences")))
            continue
        t = (inst.get("inspect") or {}).get("topology") or {}
        f = (inst.get("inspect") or {}).get("features") or {}
        got = (t.get("components"), t.get("genus"), len(t.get("boundary_loops") or []))
        if got != (1, a.genus, a.boundaries):
            fails.append("%s: components/genus/boundaries %s, expected (1, %d, %d)" % (name, got, a.genus, a.boundaries))
        sharp = [c for c in f.get("curves") or [] if not c.get("boundary")]
        if (len(sharp), f.get("corners")) != (a.curves, a.corners):
            fails.append("%s: %d sharp curves and %s corners, expected %d and %d"
                         % (name, len(sharp), f.get("corners"), a.curves, a.corners))
    for m in fails:
        print("FAIL", m)
    print("%s: %d instances checked by isoquad inspect, %s" % (a.params, len(instances),
          "all as expected" if not fails else "%d failures" % len(fails)))
    sys.exit(1 if fails else 0)


if __name__ == "__main__":
    main()
