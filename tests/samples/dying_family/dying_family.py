#!/usr/bin/python3
"""A family whose second instance kills its gmsh worker (as a crash inside OpenCASCADE does):
family.py must stop naming it, not wait for it forever (tests/samples/CMakeLists.txt)."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "samples", "common"))

NAME = "dying"


def build(gmsh, p, coarse):
    if p["a"] == 2:
        os._exit(3)  # no exception, no cleanup: the process is gone
    gmsh.model.occ.addSphere(0, 0, 0, 1.0)
    gmsh.model.occ.synchronize()
    gmsh.option.setNumber("Mesh.MeshSizeMax", 0.5)
    return {}, True


if __name__ == "__main__":
    import family
    family.main(__file__, __doc__.splitlines()[0])
