#!/usr/bin/python3
"""Flange with 6 bolt holes, sharp hub foot: flange.py with holes=6, fillet=0 mm."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import flange  # noqa: E402

NAME = "flange6"


def build(gmsh, p, coarse):
    return flange.build_flange(gmsh, p, coarse, holes=6, fillet=0.0)


if __name__ == "__main__":
    import family
    family.main(__file__, __doc__.splitlines()[0])
