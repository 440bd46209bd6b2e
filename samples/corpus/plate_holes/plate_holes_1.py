#!/usr/bin/python3
"""Rounded-corner plate with 1 hole: plate_holes.py with N = 1 (genus 1)."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import plate_holes  # noqa: E402

NAME = "plateholes1"


def build(gmsh, p, coarse):
    return plate_holes.build_plate(gmsh, p, coarse, 1)


if __name__ == "__main__":
    import family
    family.main(__file__, __doc__.splitlines()[0])
