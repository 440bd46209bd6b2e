"""Finds libisoquad_runtime and declares the C functions of isoquad.h for ctypes.

Lookup order (the first that exists is loaded; a failure to load it is an error, not a reason
to try the next):
  1. $ISOQUAD_LIBRARY, a path to the library;
  2. a copy inside this package (bundled by `pip install`, see setup.py);
  3. the checkout's build tree, when this package is imported from python/ in the source;
  4. the system loader's search path (an installed prefix: LD_LIBRARY_PATH, ldconfig).
"""
import ctypes
import os

from ctypes import Structure, c_char, c_char_p, c_double, c_int, c_long, c_size_t, c_uint, c_void_p

#: The runtime major version this package speaks (isoquad.h IQ_VERSION_MAJOR).
API_MAJOR = 1

_NAME = "libisoquad_runtime.so"
_HERE = os.path.dirname(os.path.abspath(__file__))


class LibraryNotFound(ImportError):
    """The isoquad runtime library could not be found or loaded."""


class Error(Structure):
    _fields_ = [("status", c_int), ("message", c_char * 256)]


class OpenOptions(Structure):
    _fields_ = [("allocator", c_void_p), ("borrow_memory", c_int), ("skip_checksum", c_int)]


class ParameterInfo(Structure):
    _fields_ = [("name", c_char_p), ("unit", c_char_p), ("min", c_double), ("max", c_double),
                ("default_value", c_double), ("period", c_double)]


class EvalOptions(Structure):
    _fields_ = [("range_policy", c_int)]


class Uncertainty(Structure):
    _fields_ = [("kriging_rms", c_double), ("truncation_rms", c_double), ("total_rms", c_double)]


class ExportOptions(Structure):
    # iq_export_options, every field: the runtime reads the whole struct, so a missing tail
    # field would be read from whatever memory follows.
    _fields_ = [("range_policy", c_int), ("animate", c_int), ("animate_parameter", c_size_t),
                ("keyframes", c_uint), ("duration_seconds", c_double),
                ("frame", c_int), ("model_up", c_int), ("metres_per_unit", c_double)]


def _candidates():
    """(description, path or soname) in lookup order."""
    env = os.environ.get("ISOQUAD_LIBRARY")
    if env:
        return [("$ISOQUAD_LIBRARY", env)]
    out = [("next to the package", os.path.join(_HERE, _NAME))]
    tree = os.path.normpath(os.path.join(_HERE, "..", "..", "build", "runtime", _NAME))
    out.append(("the checkout's build tree", tree))
    out.append(("the system loader", "%s.%d" % (_NAME, API_MAJOR)))
    return out


def _load():
    tried = []
    for where, path in _candidates():
        is_path = os.sep in path
        if is_path and not os.path.isfile(path):
            tried.append("%s: %s (no such file)" % (where, path))
            continue
        try:
            return ctypes.CDLL(path), path
        except OSError as e:
            if is_path or where == "$ISOQUAD_LIBRARY":
                raise LibraryNotFound("isoquad: cannot load the runtime library %s (%s): %s" % (path, where, e))
            tried.append("%s: %s (%s)" % (where, path, e))
    raise LibraryNotFound(
        "isoquad: the runtime library %s was not found. Tried:\n  %s\n"
        "Build it (cmake --build build --target isoquad_runtime), then set ISOQUAD_LIBRARY to its path, "
        "reinstall this package from a checkout with a build (pip install --no-build-isolation ./python), "
        "or install isoquad into a prefix on the loader path (docs/packaging.md)." % (_NAME, "\n  ".join(tried)))


def _declare(lib):
    # Every pointer is passed as an address (c_void_p: numpy's .ctypes.data, ctypes.addressof):
    # converting arguments costs ~0.2 us a call instead of ~2 us with POINTER types.
    P = c_void_p
    sigs = {
        "iq_status_message": (c_char_p, [c_int]),
        "iq_version": (c_uint, []),
        "iq_open_file": (c_int, [c_char_p, P, P, P]),
        "iq_close": (None, [P]),
        "iq_parameter_count": (c_size_t, [P]),
        "iq_vertex_count": (c_size_t, [P]),
        "iq_quad_count": (c_size_t, [P]),
        "iq_triangle_count": (c_size_t, [P]),
        "iq_mode_count": (c_size_t, [P]),
        "iq_snapshot_count": (c_size_t, [P]),
        "iq_has_variance": (c_int, [P]),
        "iq_is_quantized": (c_int, [P]),
        "iq_length_unit": (c_char_p, [P]),
        "iq_metres_per_length_unit": (c_double, [P]),
        "iq_get_parameter": (c_int, [P, c_size_t, P]),
        "iq_find_parameter": (c_long, [P, c_char_p]),
        "iq_default_parameters": (c_int, [P, P, c_size_t]),
        "iq_get_quads": (c_int, [P, P, c_size_t]),
        "iq_get_triangles": (c_int, [P, P, c_size_t]),
        "iq_eval_coefficients": (c_int, [P, P, c_size_t, P, P, c_size_t, P]),
        "iq_eval": (c_int, [P, P, c_size_t, P, P, c_size_t, P, c_size_t, P]),
        "iq_explain_eval": (c_int, [P, P, c_size_t, P, P]),
        "iq_compute_normals": (c_int, [P, P, c_size_t, P, c_size_t]),
        "iq_eval_uncertainty": (c_int, [P, P, c_size_t, P, P, P]),
        "iq_write_glb_file": (c_int, [P, P, c_size_t, P, c_char_p]),
        "iq_write_morph_glb_file": (c_int, [P, P, c_size_t, P, c_char_p]),
        "iq_write_obj_file": (c_int, [P, P, c_size_t, P, c_char_p]),
    }
    for name, (res, args) in sigs.items():
        f = getattr(lib, name)
        f.restype, f.argtypes = res, args
    return lib


def version_string(v):
    """IQ_VERSION (major*1000 + minor*10 + patch) as 'major.minor.patch'."""
    return "%d.%d.%d" % (v // 1000, v % 1000 // 10, v % 10)


lib, path = _load()
_declare(lib)
_major = lib.iq_version() // 1000
if _major != API_MAJOR:
    raise LibraryNotFound("isoquad: %s is runtime %s; this package needs major version %d" %
                          (path, version_string(lib.iq_version()), API_MAJOR))
