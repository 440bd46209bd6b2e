#!/usr/bin/python3
"""Filleted T-shape family: the T-shape (t_shape.py, same parameters and design tables) with
its junction rounded by a fillet of radius 8 mm, so the pant has no sharp curve at all: a
smooth hub, where the Gaussian curvature concentrates in the fillet band instead of on a
crease. Landmarks `junction_AAA` lie on the fillet's rim on the branch tube.
"""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import t_shape  # noqa: E402

NAME = "tshapefillet"
FILLET = 8.0


def build(gmsh, p, coarse):
    return t_shape.build_tee(gmsh, p, coarse, fillet=FILLET)


if __name__ == "__main__":
    import family
    family.main(__file__, __doc__.splitlines()[0])
