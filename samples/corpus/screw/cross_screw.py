#!/usr/bin/python3
"""Cross-recessed cheese-head screw: screw.py with a cross recess inside the head."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import screw  # noqa: E402

NAME = "crossscrew"


def build(gmsh, p, coarse):
    return screw.build_screw(gmsh, p, coarse, "cross")


if __name__ == "__main__":
    import family
    family.main(__file__, __doc__.splitlines()[0])
