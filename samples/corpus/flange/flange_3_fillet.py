#!/usr/bin/python3
"""Flange with 3 bolt holes and a filleted hub foot: flange.py with holes=3, fillet=6 mm."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import flange  # noqa: E402

NAME = "flange3fillet"


def build(gmsh, p, coarse):
    return flange.build_flange(gmsh, p, coarse, holes=3, fillet=flange.FILLET)


if __name__ == "__main__":
    import family
    family.main(__file__, __doc__.splitlines()[0])
