#!/usr/bin/python3
"""Checks that a filleted T-shape layout's hub square lies in the fillet band: its 4 irregular
nodes off the branch tube (radius 14 round z, where a square up the arm would sit) and below
the fillet's rim on the branch (the instance's junction_AAA landmarks).
Usage: check_square_on_fillet.py LAYOUT_JSON LANDMARKS_JSON MESH_NAME"""
import json
import math
import sys

layout, landmarks, mesh = json.load(open(sys.argv[1])), json.load(open(sys.argv[2])), sys.argv[3]
points = next(i["points"] for i in landmarks["instances"] if i["mesh"] == mesh)
rim_top = max(p[2] for k, p in points.items() if k.startswith("junction_"))
corners = [n["p"] for n in layout["nodes"] if n.get("irregular")]
bad = [p for p in corners if not (math.hypot(p[0], p[1]) > 14.3 and p[2] < rim_top)]
print("%d irregular nodes, radius from the branch axis %s, z %s (fillet rim top %.2f)"
      % (len(corners), ["%.2f" % math.hypot(p[0], p[1]) for p in corners], ["%.2f" % p[2] for p in corners], rim_top))
if len(corners) != 4 or bad:
    print("FAIL: the hub square is not in the fillet band")
    sys.exit(1)
print("hub square in the fillet band")
