"""isoquad.Model: one .iqrom file opened through the C runtime."""
import os
import warnings
from ctypes import addressof as _ref, c_uint, c_void_p
from typing import NamedTuple

import numpy as np

from . import _library as _c

_lib = _c.lib
_POLICIES = {"clamp": 0, "extrapolate": 1, "error": 2}
_FRAMES = {"gltf": 0, "model": 1}  # IQ_FRAME_GLTF, IQ_FRAME_MODEL
_UP_AXES = {"z": 0, "y": 1}        # IQ_UP_Z, IQ_UP_Y
_CLAMPED, _EXTRAPOLATED = 1, 2  # IQ_EVAL_CLAMPED, IQ_EVAL_EXTRAPOLATED
_IO_ERROR = 6                   # IQ_ERR_IO
if _c.ctypes.sizeof(_c.Uncertainty) != 3 * 8:
    raise ImportError("isoquad: iq_uncertainty is not three doubles on this platform")
# iq_export_options on x86-64/aarch64: int, int, size_t, unsigned, double, two enums, double.
if _c.ctypes.sizeof(_c.ExportOptions) != 48:
    raise ImportError("isoquad: iq_export_options does not have the layout this package declares")


class IsoquadError(RuntimeError):
    """A runtime call failed; `status` is the iq_status code, the message names the fault."""

    def __init__(self, message, status):
        super().__init__(message)
        self.status = status


class IsoquadWarning(UserWarning):
    """A point was clamped into (or extrapolated outside) the parameter box."""


class Parameter(NamedTuple):
    name: str
    unit: str       # "" when the ROM gives none
    min: float
    max: float
    default: float
    period: float   # 0: not cyclic


class Mesh(NamedTuple):
    positions: np.ndarray  # (V, 3) float32
    quads: np.ndarray      # (Q, 4) uint32, counter-clockwise


class Uncertainty(NamedTuple):
    """Predicted RMS error in length units (arrays of n values for a batch)."""
    kriging_rms: float
    truncation_rms: float
    total_rms: float


def _status_message(status):
    return _lib.iq_status_message(status).decode()


def _at(array):
    """The address of a C-contiguous numpy array's first element."""
    return array.ctypes.data


class Model:
    """A reduced order model. `range_policy` says what eval does with a point outside the
    parameter box: "clamp" (default, with an IsoquadWarning), "extrapolate" (warning too) or
    "error" (IsoquadError). The model is read-only; evaluations may run in parallel threads
    (ctypes releases the GIL during each call)."""

    def __init__(self, path, range_policy="clamp"):
        if range_policy not in _POLICIES:
            raise ValueError("range_policy must be one of %s, not %r" % (", ".join(_POLICIES), range_policy))
        self.path = os.fspath(path)
        self.range_policy = range_policy
        self._m = c_void_p()
        err = _c.Error()
        status = _lib.iq_open_file(os.fsencode(self.path), None, _ref(self._m), _ref(err))
        if status != 0:
            self._m = c_void_p()
            raise IsoquadError(err.message.decode(errors="replace"), status)
        m = self._m
        self.vertex_count = _lib.iq_vertex_count(m)
        self.quad_count = _lib.iq_quad_count(m)
        self.triangle_count = _lib.iq_triangle_count(m)
        self.mode_count = _lib.iq_mode_count(m)
        self.snapshot_count = _lib.iq_snapshot_count(m)
        self.has_variance = bool(_lib.iq_has_variance(m))
        self.quantized = bool(_lib.iq_is_quantized(m))
        self.length_unit = _lib.iq_length_unit(m).decode()
        # Metres per length unit (the scale of the default glTF frame); 0.0 when the unit is
        # empty or unknown.
        self.metres_per_unit = _lib.iq_metres_per_length_unit(m)
        params = []
        info = _c.ParameterInfo()
        for d in range(_lib.iq_parameter_count(m)):
            _lib.iq_get_parameter(m, d, _ref(info))
            params.append(Parameter(info.name.decode(), info.unit.decode(), info.min, info.max,
                                    info.default_value, info.period))
        self.parameters = tuple(params)
        self._index = {p.name: d for d, p in enumerate(params)}
        quads = np.empty((self.quad_count, 4), dtype=np.uint32)
        triangles = np.empty((self.triangle_count, 3), dtype=np.uint32)
        _lib.iq_get_quads(m, _at(quads), quads.size)
        _lib.iq_get_triangles(m, _at(triangles), triangles.size)
        quads.flags.writeable = triangles.flags.writeable = False
        self.quads, self.triangles = quads, triangles

    # ---- lifetime ----
    def close(self):
        """Releases the model (also done when it is garbage collected)."""
        if getattr(self, "_m", None) and self._m.value:
            _lib.iq_close(self._m)
            self._m = c_void_p()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def __del__(self):
        try:
            self.close()
        except Exception:  # interpreter shutdown may have torn down the library binding first
            pass

    def __repr__(self):
        ps = ", ".join("%s%s" % (p.name, " [%s]" % p.unit if p.unit else "") for p in self.parameters)
        return "<isoquad.Model %s: %d vertices, %d quads, %d modes; %s>" % (
            self.path, self.vertex_count, self.quad_count, self.mode_count, ps)

    def _model(self):
        if not self._m.value:
            raise ValueError("the model %s is closed" % self.path)
        return self._m

    # ---- parameter points ----
    @property
    def parameter_names(self):
        return tuple(p.name for p in self.parameters)

    @property
    def defaults(self):
        """The default point (D values, float64)."""
        return np.array([p.default for p in self.parameters], dtype=np.float64)

    def point(self, point=None, /, **values):
        """The D parameter values (float64) of `point` (a sequence of D numbers, a dict
        name -> value, or None for the defaults) with `values` set by name."""
        D = len(self.parameters)
        if point is None:
            x = self.defaults
        elif isinstance(point, dict):
            x = self.defaults
            values = {**point, **values}
        else:
            x = np.array(point, dtype=np.float64).reshape(-1)
            if x.size != D:
                raise ValueError("%d parameter values given, %s has %d (%s)" % (
                    x.size, self.path, D, ", ".join(self.parameter_names)))
        for name, v in values.items():
            if name not in self._index:
                raise ValueError("%s has no parameter %r; its parameters are %s" % (
                    self.path, name, self._describe_parameters()))
            x[self._index[name]] = float(v)
        return np.ascontiguousarray(x, dtype=np.float64)

    def _describe_parameters(self):
        return ", ".join("%s%s in [%g, %g]" % (p.name, " [%s]" % p.unit if p.unit else "", p.min, p.max)
                         for p in self.parameters)

    def _options(self):
        return _c.EvalOptions(_POLICIES[self.range_policy])

    def _check(self, status, x, options):
        """Raises IsoquadError with the runtime's explanation of a failed eval at x."""
        if status == 0:
            return
        err = _c.Error()
        _lib.iq_explain_eval(self._model(), _at(x), x.size, _ref(options), _ref(err))
        message = err.message.decode(errors="replace") if err.status == status else _status_message(status)
        raise IsoquadError(message, status)

    def _warn(self, flags, x, options):
        if flags & (_CLAMPED | _EXTRAPOLATED):
            err = _c.Error()
            _lib.iq_explain_eval(self._model(), _at(x), x.size, _ref(options), _ref(err))
            warnings.warn(err.message.decode(errors="replace"), IsoquadWarning, stacklevel=3)

    # ---- evaluation ----
    def eval(self, point=None, /, **values):
        """Returns Mesh(positions (V, 3) float32, quads (Q, 4) uint32) at the point (see
        `point`: unset parameters take their defaults)."""
        x = self.point(point, **values)
        positions = np.empty((self.vertex_count, 3), dtype=np.float32)
        options, flags = self._options(), c_uint(0)
        status = _lib.iq_eval(self._model(), _at(x), x.size, _ref(options),
                              _at(positions), positions.size, None, 0, _ref(flags))
        self._check(status, x, options)
        self._warn(flags.value, x, options)
        return Mesh(positions, self.quads)

    def normals(self, positions):
        """Area-weighted unit vertex normals (V, 3) float32 of positions with this topology."""
        p = np.ascontiguousarray(positions, dtype=np.float32)
        if p.shape != (self.vertex_count, 3):
            raise ValueError("positions must be (%d, 3), not %s" % (self.vertex_count, p.shape))
        n = np.empty_like(p)
        status = _lib.iq_compute_normals(self._model(), _at(p), p.size, _at(n), n.size)
        if status != 0:
            raise IsoquadError(_status_message(status), status)
        return n

    def coefficients(self, point=None, /, **values):
        """The K mode coefficients (float64) at the point."""
        x = self.point(point, **values)
        c = np.empty(self.mode_count, dtype=np.float64)
        options, flags = self._options(), c_uint(0)
        status = _lib.iq_eval_coefficients(self._model(), _at(x), x.size, _ref(options),
                                           _at(c), c.size, _ref(flags))
        self._check(status, x, options)
        return c

    def eval_batch(self, points):
        """Positions (n, V, 3) float32 at the n rows of `points` (an (n, D) array). One C call
        per row straight into the one output array: n evaluations plus about a microsecond of
        Python per row (docs/packaging.md). Points outside the box follow range_policy; one
        warning says how many were clamped or extrapolated."""
        P = self._batch_points(points)
        n, D = P.shape
        out = np.empty((n, self.vertex_count, 3), dtype=np.float32)
        options, flags = self._options(), c_uint(0)
        m, per_row, moved = self._model(), self.vertex_count * 3, 0
        p0, pstep, o0, ostep = _at(P), P.strides[0], _at(out), out.strides[0]
        opt, fl = _ref(options), _ref(flags)
        for i in range(n):
            status = _lib.iq_eval(m, p0 + i * pstep, D, opt, o0 + i * ostep, per_row, None, 0, fl)
            if status != 0:
                self._batch_error(i, status, P[i], options)
            moved += (flags.value & (_CLAMPED | _EXTRAPOLATED)) != 0
        if moved:
            warnings.warn("%d of %d points were %s the parameter box" % (
                moved, n, "clamped into" if self.range_policy == "clamp" else "extrapolated outside"),
                IsoquadWarning, stacklevel=2)
        return out

    def _batch_error(self, i, status, row, options):
        try:
            self._check(status, np.ascontiguousarray(row), options)
        except IsoquadError as e:
            raise IsoquadError("row %d: %s" % (i, e), status) from None

    def _batch_points(self, points):
        P = np.ascontiguousarray(points, dtype=np.float64)
        D = len(self.parameters)
        if P.ndim == 1 and D == 1:
            P = P.reshape(-1, 1)
        if P.ndim != 2 or P.shape[1] != D:
            raise ValueError("points must be an (n, %d) array (%s), not %s" % (
                D, ", ".join(self.parameter_names), P.shape))
        return P

    def uncertainty(self, point=None, /, **values):
        """Uncertainty(kriging_rms, truncation_rms, total_rms) at the point, in length units;
        IsoquadError for a model without kriging variance data (an RBF model)."""
        x = self.point(point, **values)
        u, options, flags = _c.Uncertainty(), self._options(), c_uint(0)
        status = _lib.iq_eval_uncertainty(self._model(), _at(x), x.size, _ref(options),
                                          _ref(u), _ref(flags))
        self._check(status, x, options)
        return Uncertainty(u.kriging_rms, u.truncation_rms, u.total_rms)

    def uncertainty_batch(self, points):
        """Uncertainty of arrays (n values each) at the n rows of an (n, D) array."""
        P = self._batch_points(points)
        n, D = P.shape
        out = np.empty((n, 3), dtype=np.float64)
        options, flags = self._options(), c_uint(0)
        m, p0, pstep, o0, ostep = self._model(), _at(P), P.strides[0], _at(out), out.strides[0]
        opt, fl = _ref(options), _ref(flags)
        # iq_uncertainty is three doubles (checked at import): a row of `out` is one.
        for i in range(n):
            status = _lib.iq_eval_uncertainty(m, p0 + i * pstep, D, opt, o0 + i * ostep, fl)
            if status != 0:
                self._batch_error(i, status, P[i], options)
        return Uncertainty(out[:, 0], out[:, 1], out[:, 2])

    # ---- export ----
    def export_glb(self, path, point=None, /, *, morph_targets=False, animate=None, keyframes=0, duration=0.0,
                   frame="gltf", up="z", metres_per_unit=0.0, **values):
        """Writes a GLB at the point: the shape (quads split into triangles, normals), or with
        morph_targets=True the whole ROM as morph targets with weights set for the point and,
        with animate=NAME, an animation sweeping that parameter (keyframes, duration seconds;
        0: the runtime's defaults). frame="gltf" (default) writes glTF's frame, +Y up in metres,
        from a model whose up axis is `up` ("z" or "y") and whose scale is its length unit or
        `metres_per_unit` (> 0); frame="model" writes the coordinates as stored (docs/gltf.md).
        A parameter named like one of these options is given in `point` as a dict."""
        if animate is not None and not morph_targets:
            raise ValueError("animate needs morph_targets=True")
        if frame not in _FRAMES:
            raise ValueError("frame must be one of %s, not %r" % (", ".join(_FRAMES), frame))
        if up not in _UP_AXES:
            raise ValueError("up must be one of %s, not %r" % (", ".join(_UP_AXES), up))
        if not metres_per_unit >= 0:
            raise ValueError("metres_per_unit must be >= 0 (0: from the length unit), not %r" % (metres_per_unit,))
        x = self.point(point, **values)
        o = _c.ExportOptions(_POLICIES[self.range_policy], 0, 0, int(keyframes), float(duration),
                             _FRAMES[frame], _UP_AXES[up], float(metres_per_unit))
        if animate is not None:
            if animate not in self._index:
                raise ValueError("animate: %s has no parameter %r; its parameters are %s" % (
                    self.path, animate, self._describe_parameters()))
            o.animate, o.animate_parameter = 1, self._index[animate]
        write = _lib.iq_write_morph_glb_file if morph_targets else _lib.iq_write_glb_file
        self._export(write, path, x, o)

    def export_obj(self, path, point=None, /, **values):
        """Writes a Wavefront OBJ at the point: vertices in model order, quads kept."""
        x = self.point(point, **values)
        self._export(_lib.iq_write_obj_file, path, x, _c.ExportOptions(_POLICIES[self.range_policy]))

    def _export(self, write, path, x, o):
        path = os.fspath(path)
        status = write(self._model(), _at(x), x.size, _ref(o), os.fsencode(path))
        if status == 0:
            return
        if status == _IO_ERROR:
            raise IsoquadError("%s: %s" % (path, _status_message(status)), status)
        try:
            self._check(status, x, self._options())
        except IsoquadError as e:
            raise IsoquadError("%s: %s" % (path, e), status) from None
