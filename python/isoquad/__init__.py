"""isoquad: evaluate reduced order models of shape families (.iqrom) with the C runtime.

    import isoquad
    m = isoquad.Model("family.iqrom")
    positions, quads = m.eval(height=2.5)

See docs/packaging.md in the isoquad repository.
"""
from ._library import LibraryNotFound, version_string as _version_string, lib as _lib, path as library_path
from .model import IsoquadError, IsoquadWarning, Mesh, Model, Parameter, Uncertainty

__version__ = "1.1.0"
#: The version of the runtime library loaded (library_path says which file).
runtime_version = _version_string(_lib.iq_version())

__all__ = ["Model", "Parameter", "Mesh", "Uncertainty", "IsoquadError", "IsoquadWarning", "LibraryNotFound",
           "library_path", "runtime_version"]
