"""isoquad.Model over the C runtime, checked against the analytic families the fixture ROMs
were fitted to (tests/runtime/support/families.cpp) and against the runtime's own outputs."""
import json
import math
import os
import subprocess
import re
import struct
import sys

import numpy as np
import pytest

import isoquad

# The open tube of tests/runtime/support/families.h: `around` x `rows` vertices.
AROUND, ROWS = 16, 5


def tube(radius, height, twist=0.0):
    """Vertex positions of families.cpp's tube (row-major, row l at z = height * l / (rows-1))."""
    out = []
    for l in range(ROWS):
        u = l / (ROWS - 1)
        for j in range(AROUND):
            a = 2 * math.pi * j / AROUND + twist * u
            out.append((radius * math.cos(a), radius * math.sin(a), height * u))
    return np.array(out)


@pytest.fixture
def cylinder(rom_dir):
    with isoquad.Model(os.path.join(rom_dir, "cylinder.iqrom")) as m:
        yield m


@pytest.fixture
def twist(rom_dir):
    with isoquad.Model(os.path.join(rom_dir, "twist.iqrom")) as m:
        yield m


def test_versions_agree():
    here = os.path.dirname(os.path.abspath(__file__))
    with open(os.path.join(here, "..", "pyproject.toml")) as f:
        assert re.search(r'^version = "([^"]+)"', f.read(), re.M).group(1) == isoquad.__version__
    assert isoquad.runtime_version == isoquad.__version__
    assert os.path.isfile(isoquad.library_path)


def test_parameters_have_names_ranges_and_units(cylinder):
    assert [p.name for p in cylinder.parameters] == ["radius", "height"]
    r, h = cylinder.parameters
    assert (r.unit, r.min, r.max, r.default, r.period) == ("mm", 1, 2, 1.5, 0)
    assert (h.unit, h.min, h.max, h.default) == ("mm", 1, 3, 2)
    assert cylinder.length_unit == "mm"
    assert cylinder.metres_per_unit == 0.001
    assert cylinder.vertex_count == AROUND * ROWS
    assert "radius [mm]" in repr(cylinder)


def test_units_from_the_params_csv_header(units_rom):
    # tests/rom/make_family.cpp writes the header mesh,height[mm],position[mm],stretch
    m = isoquad.Model(units_rom)
    assert [(p.name, p.unit) for p in m.parameters] == [("height", "mm"), ("position", "mm"), ("stretch", "")]
    assert m.length_unit == "mm"
    with pytest.raises(isoquad.IsoquadError, match=r"'height' = 5 mm is outside its range \[0\.2[0-9]*, 0\.9[0-9]*\] mm"):
        isoquad.Model(units_rom, range_policy="error").eval(height=5)


def test_eval_is_the_analytic_cylinder(cylinder):
    positions, quads = cylinder.eval(radius=1.2, height=2.5)
    assert positions.dtype == np.float32 and positions.shape == (AROUND * ROWS, 3)
    np.testing.assert_allclose(positions, tube(1.2, 2.5), atol=1e-5)
    assert quads.dtype == np.uint32 and quads.shape == ((ROWS - 1) * AROUND, 4)
    assert quads.max() < cylinder.vertex_count
    # The first quad of families.cpp: a, b, b + around, a + around.
    assert quads[0].tolist() == [0, 1, 1 + AROUND, AROUND]


def test_points_by_name_sequence_or_dict(cylinder):
    a = cylinder.eval(height=2.5).positions
    b = cylinder.eval([1.5, 2.5]).positions
    c = cylinder.eval({"height": 2.5}).positions
    np.testing.assert_array_equal(a, b)
    np.testing.assert_array_equal(a, c)
    np.testing.assert_allclose(cylinder.eval().positions, tube(1.5, 2.0), atol=1e-5)


def test_bad_points_name_what_is_wrong(cylinder):
    with pytest.raises(ValueError, match=r"no parameter 'width'; its parameters are radius \[mm\] in \[1, 2\], height"):
        cylinder.eval(width=1)
    with pytest.raises(ValueError, match="3 parameter values given, .* has 2"):
        cylinder.eval([1, 2, 3])
    with pytest.raises(isoquad.IsoquadError, match="parameter 'radius' is nan"):
        cylinder.eval(radius=float("nan"))


def test_range_policies(rom_dir):
    path = os.path.join(rom_dir, "cylinder.iqrom")
    with pytest.warns(isoquad.IsoquadWarning, match=r"clamped into the range: 'height' = 5 mm \(range \[1, 3\] mm\)"):
        clamped = isoquad.Model(path).eval(height=5).positions
    np.testing.assert_allclose(clamped, tube(1.5, 3.0), atol=1e-5)
    with pytest.warns(isoquad.IsoquadWarning, match="extrapolated"):
        far = isoquad.Model(path, range_policy="extrapolate").eval(height=3.5).positions
    np.testing.assert_allclose(far, tube(1.5, 3.5), atol=1e-4)  # the family is linear: exact outside too
    with pytest.raises(isoquad.IsoquadError) as e:
        isoquad.Model(path, range_policy="error").eval(height=5)
    assert e.value.status == 5 and "range policy: error" in str(e.value)
    with pytest.raises(ValueError, match="range_policy"):
        isoquad.Model(path, range_policy="wrap")


def test_batch_equals_one_by_one(twist):
    rng = np.random.default_rng(3)
    lo = np.array([p.min for p in twist.parameters])
    hi = np.array([p.max for p in twist.parameters])
    P = lo + (hi - lo) * rng.random((7, 2))
    batch = twist.eval_batch(P)
    assert batch.shape == (7, twist.vertex_count, 3) and batch.dtype == np.float32
    for i in range(len(P)):
        np.testing.assert_array_equal(batch[i], twist.eval(P[i]).positions)
    u = twist.uncertainty_batch(P)
    for i in range(len(P)):
        assert u.total_rms[i] == twist.uncertainty(P[i]).total_rms
    with pytest.raises(ValueError, match=r"points must be an \(n, 2\) array"):
        twist.eval_batch(np.zeros((3, 3)))
    with pytest.warns(isoquad.IsoquadWarning, match="1 of 2 points were clamped"):
        twist.eval_batch([[1.5, 0.5], [9, 0.5]])


def test_twist_is_close_to_its_family_inside_the_box(twist):
    # Kriging on a 5x5 grid of a nonlinear family: close, not exact, between the grid points.
    err = np.abs(twist.eval(radius=1.3, twist=0.9).positions - tube(1.3, 2.0, 0.9)).max()
    assert err < 0.02 * 1.3


def test_uncertainty(twist, rom_dir):
    inside = twist.uncertainty(radius=1.3, twist=0.9)
    assert inside.total_rms > 0 and math.isfinite(inside.total_rms)
    assert inside.total_rms == pytest.approx(math.hypot(inside.kriging_rms, inside.truncation_rms))
    # At a training point (a grid corner) the kriging variance vanishes.
    assert twist.uncertainty(radius=1, twist=0).kriging_rms < 1e-3 * inside.kriging_rms + 1e-9
    rbf = isoquad.Model(os.path.join(rom_dir, "twist_rbf.iqrom"))
    assert not rbf.has_variance
    with pytest.raises(isoquad.IsoquadError) as e:
        rbf.uncertainty()
    assert e.value.status == 11


def test_normals_point_outwards(cylinder):
    positions, _ = cylinder.eval()
    n = cylinder.normals(positions)
    radial = positions[:, :2] / np.linalg.norm(positions[:, :2], axis=1, keepdims=True)
    np.testing.assert_allclose(np.linalg.norm(n, axis=1), 1, atol=1e-5)
    assert abs(np.abs((n[:, :2] * radial).sum(axis=1)) - 1).max() < 1e-3  # the side's normal is radial


def test_exports(cylinder, tmp_path):
    glb, morph, obj = tmp_path / "a.glb", tmp_path / "m.glb", tmp_path / "a.obj"
    cylinder.export_glb(glb, {"height": 2.5})
    cylinder.export_glb(morph, morph_targets=True, animate="height", keyframes=5)
    cylinder.export_obj(obj, radius=1.2, height=2.5)
    for f in (glb, morph):
        assert f.read_bytes()[:4] == b"glTF"
    assert b'"animations"' in morph.read_bytes() and b'"animations"' not in glb.read_bytes()
    v = np.array([[float(t) for t in line.split()[1:]] for line in obj.read_text().splitlines()
                  if line.startswith("v ")])
    np.testing.assert_allclose(v, tube(1.2, 2.5), atol=1e-5)
    with pytest.raises(ValueError, match="animate needs morph_targets"):
        cylinder.export_glb(glb, animate="height")
    with pytest.raises(isoquad.IsoquadError, match="no_such_dir"):
        cylinder.export_glb(tmp_path / "no_such_dir" / "x.glb")


def glb_json(path):
    data = path.read_bytes()
    (length,) = struct.unpack_from("<I", data, 12)
    return json.loads(data[20:20 + length])


def test_glb_frames(cylinder, tmp_path):
    # The default frame is glTF's (+Y up, metres); the options reach the runtime intact.
    positions, _ = cylinder.eval(height=2.5)
    cases = {"gltf": ({}, 0.001, "glTF"), "model": ({"frame": "model"}, 1.0, "model"),
             "scaled": ({"metres_per_unit": 0.01}, 0.01, "glTF")}
    for name, (options, scale, frame) in cases.items():
        path = tmp_path / (name + ".glb")
        cylinder.export_glb(path, {"height": 2.5}, **options)
        doc = glb_json(path)
        extras = doc["nodes"][0]["extras"]
        assert extras["frame"] == frame
        if frame == "glTF":
            assert extras["metresPerUnit"] == pytest.approx(scale)
        box = doc["accessors"][doc["meshes"][0]["primitives"][0]["attributes"]["POSITION"]]
        want = positions if frame == "model" else scale * positions[:, [0, 2, 1]] * [1, 1, -1]
        np.testing.assert_allclose(box["max"], want.max(axis=0), rtol=1e-5, atol=1e-7)
        np.testing.assert_allclose(box["min"], want.min(axis=0), rtol=1e-5, atol=1e-7)
    with pytest.raises(ValueError, match="frame must be"):
        cylinder.export_glb(tmp_path / "x.glb", frame="blender")
    with pytest.raises(ValueError, match="up must be"):
        cylinder.export_glb(tmp_path / "x.glb", up="x")


def test_bad_files_are_refused_with_the_runtimes_message(rom_dir, tmp_path):
    with pytest.raises(isoquad.IsoquadError, match="missing.iqrom") as e:
        isoquad.Model(tmp_path / "missing.iqrom")
    assert e.value.status == 6
    with pytest.raises(isoquad.IsoquadError, match="checksum mismatch") as e:
        isoquad.Model(os.path.join(rom_dir, "twist_corrupt.iqrom"))
    assert e.value.status == 13


def test_closed_model_is_an_error_not_a_crash(rom_dir):
    m = isoquad.Model(os.path.join(rom_dir, "cylinder.iqrom"))
    m.close()
    m.close()
    with pytest.raises(ValueError, match="closed"):
        m.eval()


def test_library_not_found_says_what_was_tried(tmp_path):
    env = dict(os.environ, ISOQUAD_LIBRARY=str(tmp_path / "nope.so"))
    r = subprocess.run([sys.executable, "-c", "import isoquad"], env=env, capture_output=True, text=True)
    assert r.returncode != 0
    assert "LibraryNotFound" in r.stderr and "nope.so (no such file)" in r.stderr
