#!/usr/bin/python3
"""Writes the benchmark family of bench/rom/rom_bench.cpp as OBJ files + params.csv, for a
timed `isoquad rom` run including file reading: make_big_family.py DIR N D [GRID=144]."""
import os
import sys

import numpy as np

d, n, D = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
g = int(sys.argv[4]) if len(sys.argv) > 4 else 144
os.makedirs(d, exist_ok=True)
rng = np.random.default_rng(7)
P = rng.random((n, D))
u, v = np.meshgrid(np.arange(g + 1) / g, np.arange(g + 1) / g)
u, v = u.ravel(), v.ravel()
ids = np.arange((g + 1) * (g + 1)).reshape(g + 1, g + 1)
quads = np.stack([ids[:-1, :-1], ids[:-1, 1:], ids[1:, 1:], ids[1:, :-1]], axis=-1).reshape(-1, 4) + 1
face_text = "".join(f"f {a} {b} {c} {e}\n" for a, b, c, e in quads)
with open(f"{d}/params.csv", "w") as csv:
    csv.write("mesh," + ",".join(f"p{k}" for k in range(D)) + "\n")
    for i, p in enumerate(P):
        z = sum(0.1 / (k + 1) * np.sin(np.pi * (k + 1) * u + 2 * p[k]) * np.cos(np.pi * v * (1 + p[(k + 1) % D]))
                for k in range(D))
        xyz = np.stack([u * (1 + 0.2 * p[0]), v * (1 + 0.1 * p[1] ** 2), z], axis=1)
        with open(f"{d}/s{i}.obj", "w") as f:
            f.write("".join(f"v {a:.9g} {b:.9g} {c:.9g}\n" for a, b, c in xyz))
            f.write(face_text)
        csv.write(f"s{i}.obj," + ",".join(f"{x:.17g}" for x in p) + "\n")
