#!/usr/bin/python3
"""Held-out error of `isoquad rom` kriging vs the POD + sklearn GPR baseline on the same
snapshots and mode count. usage: compare_sklearn.py ISOQUAD BASELINE_SCRIPT DIR [rom options]"""
import json
import subprocess
import sys

isoquad, baseline, d = sys.argv[1:4]
extra = sys.argv[4:]
modes = "8"
ours = json.loads(subprocess.run([isoquad, "rom", f"{d}/train.csv", "-o", f"{d}/cmp.iqrom", "--modes", modes,
                                  "--validate", f"{d}/test.csv", "--json", "--quiet"] + extra,
                                 check=True, capture_output=True, text=True).stdout)
base = json.loads(subprocess.run(["/usr/bin/python3", baseline, f"{d}/train.csv", f"{d}/test.csv", "--modes", modes,
                                  "--json"], check=True, capture_output=True, text=True).stdout)
v = ours["validation"]
print(f"isoquad kriging {' '.join(extra)}: RMS {v['rms']:.6g} max {v['max']:.6g}")
print(f"sklearn baseline:            RMS {base['rms']:.6g} max {base['max']:.6g}")
if not v["rms"] <= base["rms"]:
    print("FAIL: kriging held-out RMS is worse than the sklearn baseline")
    sys.exit(1)
