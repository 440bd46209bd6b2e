#!/usr/bin/python3
"""Twisting ventricle (synthetic): the ventricle cycle of ventricle.py (same cup, volume curve,
noise and design tables) with its elliptic sections turned strongly over the phase: the valve
plane (base) turns by up to BASE_PEAK degrees about the long axis, the apex the other way by
up to APEX_PEAK, linearly in z in between (a 60 degree twist at end-systole). Landmarks are
defined on the untwisted cup and carried by the same map as the mesh, so they move with the
material: their drift measures whether quad vertices follow the twist.
"""
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import ventricle  # noqa: E402

NAME = "ventricletwist"
BASE_PEAK, APEX_PEAK = 45.0, -15.0  # degrees at end-systole (phase 35)
# Rotation of the base and of the apex (degrees) over the cycle: the sections wring during
# ejection, untwist fast in early filling and are back at 0 at end-diastole (cosine ease, C1).
BASE_KNOTS = [(0.0, 0.0), (0.35, BASE_PEAK), (0.55, 0.25 * BASE_PEAK), (1.0, 0.0)]
APEX_KNOTS = [(0.0, 0.0), (0.35, APEX_PEAK), (0.55, 0.25 * APEX_PEAK), (1.0, 0.0)]
MID_Z = -0.5  # the mid ring of landmarks at z = MID_Z * c (before the twist)


def rotation(p):
    """(base_deg, apex_deg) at this phase."""
    t = p["phase"] / 100.0
    return ventricle._ease(BASE_KNOTS, t), ventricle._ease(APEX_KNOTS, t)


def landmarks(p):
    a, _, c, _ = ventricle.shape(p)
    lm = ventricle.landmarks(p)
    r = a * math.sqrt(1 - MID_Z ** 2)
    for ang in (0, 90, 180, 270):
        co, si = math.cos(math.radians(ang)), math.sin(math.radians(ang))
        lm["mid_%03d" % ang] = [r * co, r * si, MID_Z * c]
    return lm


def deform(points, p):
    return ventricle.deform_twisted(points, p, *rotation(p))


def build(gmsh, p, coarse):
    _, closed = ventricle.build(gmsh, p, coarse)
    return landmarks(p), closed


if __name__ == "__main__":
    import family
    family.main(__file__, __doc__.splitlines()[0])
