#!/usr/bin/python3
"""Ventricle-like cycle: a SYNTHETIC stand-in for the paper's scanned heart ventricle (no
medical data is used or available). A smooth cup with disk topology, open at the valve plane:
a B-Rep truncated ellipsoid of revolution (an elliptic arc revolved by OpenCASCADE) whose
size follows a cardiac-like volume curve over `phase` (percent of the cycle, 0 =
end-diastole), meshed by gmsh, then squeezed to an elliptic cross-section, twisted about its
long axis (apex against base) by a cardiac-like twist curve and roughened by a small seeded
smooth noise field so it looks like a segmented scan. No sharp features.
"""
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))

NAME = "ventricle"
A0, C0, FLAT = 27.0, 50.0, 0.85  # end-diastolic radius and half long axis (mm); y/x ratio
Z_VALVE = 0.2                     # valve plane at z = Z_VALVE * c (the cup is cut there)
# Knots (cycle fraction, value) of the volume (fraction of end-diastolic volume) and of the
# apex-to-base twist (degrees): ejection to end-systole at 35%, rapid filling, diastasis,
# atrial kick back to end-diastole at 100%. Between knots a cosine ease (C1).
VOLUME_KNOTS = [(0.0, 1.0), (0.35, 0.45), (0.55, 0.80), (0.85, 0.86), (1.0, 1.0)]
TWIST_KNOTS = [(0.0, 0.0), (0.35, 12.0), (0.5, 3.0), (1.0, 0.0)]
NOISE_MM, NOISE_WAVES = 0.25, 16


def _ease(knots, t):
    for (t0, v0), (t1, v1) in zip(knots, knots[1:]):
        if t0 <= t <= t1:
            s = (t - t0) / (t1 - t0)
            return v0 + (v1 - v0) * (1 - math.cos(math.pi * s)) / 2
    raise ValueError("phase outside the cycle")


def shape(p):
    """Returns (a, b, c, twist_deg) of the cup at this phase."""
    t = p["phase"] / 100.0
    v = _ease(VOLUME_KNOTS, t)
    a = A0 * v ** 0.4  # the short axes shrink more than the long one: a*b*c ~ volume
    return a, FLAT * a, C0 * v ** 0.2, _ease(TWIST_KNOTS, t)


def landmarks(p):
    a, _, c, _ = shape(p)
    lm = {"apex": [0.0, 0.0, -c]}
    ring = math.sqrt(1 - Z_VALVE ** 2)
    for ang in (0, 90, 180, 270):
        co, si = math.cos(math.radians(ang)), math.sin(math.radians(ang))
        # On the circular cup; deform() squeezes y like the mesh.
        lm["valve_%03d" % ang] = [a * ring * co, a * ring * si, Z_VALVE * c]
        lm["equator_%03d" % ang] = [a * co, a * si, 0.0]
    return lm


def deform(points, p):
    """The y squeeze to the elliptic section, seeded smooth noise along the ellipsoid
    normal, then the twist (base fixed)."""
    return deform_twisted(points, p, 0.0, shape(p)[3])


def deform_twisted(points, p, base_deg, apex_deg):
    """deform() with the sections turned about the long axis by base_deg at the valve plane
    and apex_deg at the apex, linearly in z in between (ventricle_twist.py turns the base too)."""
    a, b, c, _ = shape(p)
    rng = np.random.default_rng(int(round(p["phase"] * 1000)) + 1)
    k = rng.normal(size=(NOISE_WAVES, 3))
    k *= (2 * math.pi / rng.uniform(8, 30, size=NOISE_WAVES) / np.linalg.norm(k, axis=1))[:, None]
    phi = rng.uniform(0, 2 * math.pi, NOISE_WAVES)
    amp = NOISE_MM / math.sqrt(NOISE_WAVES / 2)
    x = np.asarray(points, float) * np.array([1.0, b / a, 1.0])
    n = x / np.array([a * a, b * b, c * c])
    n /= np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-12)
    x = x + (amp * np.sin(x @ k.T + phi).sum(axis=1))[:, None] * n
    # Rotation about the long axis from base_deg at the valve plane to apex_deg at the apex.
    z_valve, z_apex = Z_VALVE * c, -c
    base = np.radians(base_deg)
    th = base + (np.radians(apex_deg) - base) * np.clip((z_valve - x[:, 2]) / (z_valve - z_apex), 0, 1)
    co, si = np.cos(th), np.sin(th)
    return np.stack([co * x[:, 0] - si * x[:, 1], si * x[:, 0] + co * x[:, 1], x[:, 2]], axis=1)


def build(gmsh, p, coarse):
    occ = gmsh.model.occ
    if not 0 <= p["phase"] <= 100:
        raise ValueError("ventricle: phase %g outside [0, 100]" % p["phase"])
    a, b, c, _ = shape(p)
    # The cup is a surface of revolution of an elliptic arc (axial half-axis c, radius a)
    # from the valve plane to the apex; the elliptic cross-section (b = FLAT * a) comes from
    # deform(), an affine squeeze of y: OCC keeps the revolved surface analytic, which gmsh
    # meshes much faster than the B-spline a dilated sphere turns into.
    arc = occ.addEllipse(0, 0, 0, c, a, -1, math.acos(Z_VALVE), math.pi)
    occ.rotate([(1, arc)], 0, 0, 0, 0, 1, 0, -math.pi / 2)
    occ.revolve([(1, arc)], 0, 0, 0, 0, 0, 1, 2 * math.pi)
    occ.synchronize()
    if len(gmsh.model.getEntities(2)) != 1:
        raise RuntimeError("ventricle: revolving the profile gave %d faces" % len(gmsh.model.getEntities(2)))
    gmsh.option.setNumber("Mesh.MeshSizeFromCurvature", 0)
    # A size that follows the cup's extent keeps the triangle count near-constant over the
    # cycle (like a scan resampled to a fixed vertex budget).
    scale = math.sqrt(a * c / (A0 * C0))
    gmsh.option.setNumber("Mesh.MeshSizeMax", (4.5 if coarse else 1.88) * scale)
    gmsh.option.setNumber("Mesh.MeshSizeMin", 0.3)
    gmsh.option.setNumber("Mesh.Algorithm", 6)
    return landmarks(p), False


if __name__ == "__main__":
    import family
    family.main(__file__, __doc__.splitlines()[0])
