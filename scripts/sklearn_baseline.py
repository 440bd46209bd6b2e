#!/usr/bin/python3
"""POD + scikit-learn GaussianProcessRegressor baseline for `isoquad rom`.

Fits, on the same snapshots, a mean-centred POD with K modes and one GaussianProcessRegressor
per mode (ConstantKernel * anisotropic RBF, parameters normalised by the training ranges,
5 optimiser restarts), then reports the vertex RMS / max error at held-out instances.

usage: /usr/bin/python3 scripts/sklearn_baseline.py train.csv test.csv --modes K [--json]
(Debian's python3-sklearn works only with /usr/bin/python3.)
"""
import argparse
import csv
import json
import os
import sys

import numpy as np
from sklearn.gaussian_process import GaussianProcessRegressor
from sklearn.gaussian_process.kernels import RBF, ConstantKernel


def read_mesh(path):
    """Vertex positions (N x 3) of an OBJ or ascii PLY file, in file order."""
    with open(path) as f:
        lines = f.read().splitlines()
    if path.lower().endswith(".obj"):
        return np.array([[float(t) for t in l.split()[1:4]] for l in lines if l.startswith("v ")])
    count, start = 0, 0
    for i, l in enumerate(lines):
        if l.startswith("element vertex"):
            count = int(l.split()[2])
        if l.strip() == "end_header":
            start = i + 1
            break
    return np.array([[float(t) for t in l.split()[:3]] for l in lines[start:start + count]])


def read_table(path):
    with open(path) as f:
        rows = [r for r in csv.reader(f) if r and not r[0].startswith("#")]
    names = [n.strip() for n in rows[0][1:]]
    base = os.path.dirname(path)
    meshes = [os.path.join(base, r[0].strip()) for r in rows[1:]]
    params = np.array([[float(v) for v in r[1:]] for r in rows[1:]])
    return names, meshes, params


def snapshots(meshes):
    return np.stack([read_mesh(m).reshape(-1) for m in meshes], axis=1)  # 3N x n


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("train")
    ap.add_argument("test")
    ap.add_argument("--modes", type=int, required=True)
    ap.add_argument("--json", action="store_true")
    a = ap.parse_args()
    names, train_meshes, P = read_table(a.train)
    test_names, test_meshes, Q = read_table(a.test)
    Q = Q[:, [test_names.index(n) for n in names]]
    X = snapshots(train_meshes)
    mean = X.mean(axis=1, keepdims=True)
    U, s, Vt = np.linalg.svd(X - mean, full_matrices=False)
    K = a.modes
    modes = U[:, :K]
    coeffs = (Vt[:K].T * s[:K])  # n x K
    lo, hi = P.min(axis=0), P.max(axis=0)
    x_train, x_test = (P - lo) / (hi - lo), (Q - lo) / (hi - lo)
    D = P.shape[1]
    pred = np.zeros((Q.shape[0], K))
    for k in range(K):
        kernel = ConstantKernel(1.0, (1e-6, 1e6)) * RBF(length_scale=np.full(D, 0.5), length_scale_bounds=(1e-2, 1e2))
        gp = GaussianProcessRegressor(kernel=kernel, alpha=1e-8, normalize_y=True, n_restarts_optimizer=5,
                                      random_state=0)
        gp.fit(x_train, coeffs[:, k])
        pred[:, k] = gp.predict(x_test)
    Y = mean + modes @ pred.T  # 3N x m
    T = snapshots(test_meshes)
    err = np.linalg.norm((Y - T).reshape(-1, 3, T.shape[1]).transpose(0, 2, 1).reshape(-1, 3), axis=1)
    rms, mx = float(np.sqrt(np.mean(err ** 2))), float(err.max())
    if a.json:
        print(json.dumps({"baseline": "sklearn GaussianProcessRegressor ConstantKernel*RBF(anisotropic)",
                          "modes": K, "rms": rms, "max": mx}))
    else:
        print(f"sklearn POD+GPR baseline, {K} modes: held-out vertex RMS {rms:.6g}, max {mx:.6g}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
