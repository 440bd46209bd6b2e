"""Blender reads the runtime's GLBs as the runtime says (docs/gltf.md, "How it is checked").

Run by Blender, headless:
  blender -b --factory-startup --python-exit-code 1 --python tests/blender/check_glb.py -- \
      MODEL.iqrom OUT_DIR [--render] [NAME=VALUE ...]
with ISOQUAD_LIBRARY naming the runtime library and PYTHONPATH holding the checkout's python/.

The runtime's own positions and normals come from the C API through the Python package. The
script writes the static GLB at the point and the morph GLB (at the design centre), imports
each with Blender's glTF importer, sets the shape-key values itself from the file's target
descriptions and the runtime's coefficients, and compares Blender's evaluated mesh (depsgraph,
world space) with the runtime. Blender turns glTF's +Y up back into its own +Z up, (x, y, z)
-> (x, -z, y); the runtime wrote the model's (x, y, z) as s (x, z, -y), so in Blender the
vertices must be the model's coordinates in metres, s (x, y, z), with the model's +Z up.
Prints one line per check; exits non-zero (through --python-exit-code) on the first failure.
"""
import json
import os
import struct
import sys

import bpy
import mathutils
import numpy as np

import isoquad

# Debian 12's Blender 3.4.1 glTF importer calls np.bool (gltf2_blender_mesh.py,
# set_poly_smoothing), an alias NumPy 1.24 removed: every import of a GLB with normals fails
# with "module 'numpy' has no attribute 'bool'". The alias meant the builtin bool; restore it
# for the importer (docs/gltf.md says what a user of that Blender does).
if "bool" not in vars(np):
    np.bool = bool

# float32 positions carry ~6e-8 relative error; a morphed shape is a sum over every target, so
# allow 1e-5 of the shape's size (the browser test's bound is 1e-6 for fewer terms).
POSITION_TOLERANCE = 1e-5
# Shading normals against the runtime's normals of the same surface, in degrees.
# The static GLB: Blender keeps the file's NORMAL as custom split normals, which it stores
# rounded to 16-bit coefficients: only that rounding may remain.
STATIC_SHADING_WORST_DEG = 0.5
# A morphed shape: Blender ignores the NORMAL displacements (see main) and carries the base's
# normals along with the deforming faces. "Clean shading": most of the surface (the median
# vertex) within 1 degree of the true normal, and no vertex off by more than 30 degrees (a
# bound on a visible highlight error, not fitted to one family; shading with the base's normals
# unchanged is 35 degrees off on the test's twisting tube).
MORPH_SHADING_MEDIAN_DEG = 1.0
MORPH_SHADING_WORST_DEG = 30.0


def fail(message):
    raise SystemExit("FAIL: " + message)


def glb_json(path):
    with open(path, "rb") as f:
        data = f.read()
    magic, _, _ = struct.unpack_from("<III", data, 0)
    length, kind = struct.unpack_from("<II", data, 12)
    if magic != 0x46546C67 or kind != 0x4E4F534A:
        fail("%s: not a GLB with a JSON chunk" % path)
    return json.loads(data[20:20 + length])


def import_glb(path):
    bpy.ops.wm.read_factory_settings(use_empty=True)
    bpy.ops.import_scene.gltf(filepath=path)
    meshes = [o for o in bpy.context.scene.objects if o.type == "MESH"]
    if len(meshes) != 1:
        fail("%s: Blender imported %d mesh objects, expected 1" % (path, len(meshes)))
    return meshes[0]


def evaluated(obj):
    """World-space vertex positions, per-loop shading normals, loop vertex indices and face
    normals of the object as Blender evaluates it (shape keys applied)."""
    depsgraph = bpy.context.evaluated_depsgraph_get()
    depsgraph.update()
    ev = obj.evaluated_get(depsgraph)
    me = ev.to_mesh()
    n = len(me.vertices)
    co = np.empty(n * 3, dtype=np.float64)
    me.vertices.foreach_get("co", co)
    mw = np.array(ev.matrix_world, dtype=np.float64)
    co = co.reshape(n, 3) @ mw[:3, :3].T + mw[:3, 3]
    me.calc_normals_split()  # the custom split normals when the mesh has them (Blender 3.x)
    nl = len(me.loops)
    loop_normals = np.empty(nl * 3, dtype=np.float64)
    loop_vertex = np.empty(nl, dtype=np.int64)
    me.loops.foreach_get("normal", loop_normals)
    me.loops.foreach_get("vertex_index", loop_vertex)
    vertex_normals = np.empty(n * 3, dtype=np.float64)
    me.vertices.foreach_get("normal", vertex_normals)
    rot = np.linalg.inv(mw[:3, :3]).T
    loop_normals = unit(loop_normals.reshape(nl, 3) @ rot.T)
    vertex_normals = unit(vertex_normals.reshape(n, 3) @ rot.T)
    custom = me.has_custom_normals
    ev.to_mesh_clear()
    return co, loop_normals, loop_vertex, vertex_normals, custom


def unit(v):
    return v / np.maximum(np.linalg.norm(v, axis=1, keepdims=True), 1e-30)


def angles_deg(a, b):
    return np.degrees(np.arccos(np.clip(np.sum(a * b, axis=1), -1.0, 1.0)))


def worst_angle_deg(a, b):
    return float(np.max(angles_deg(a, b)))


def spread(angles):
    return "worst %.2f, 99%% %.2f, median %.2f deg" % (np.max(angles), np.percentile(angles, 99), np.median(angles))


def compare_positions(what, got, want, size):
    if got.shape != want.shape:
        fail("%s: Blender has %d vertices, the runtime %d (the importer merged or dropped vertices)"
             % (what, len(got), len(want)))
    err = float(np.max(np.abs(got - want)))
    print("%s: %d vertices, max |Blender - runtime| = %.3g m (%.2g of the size %.4g m)"
          % (what, len(got), err, err / size, size))
    if err > POSITION_TOLERANCE * size:
        fail("%s: positions differ by %.3g m, more than %.0e of the size" % (what, err, POSITION_TOLERANCE))


def check_extent(what, got, want):
    lo, hi = got.min(axis=0), got.max(axis=0)
    dims = hi - lo
    want_dims = want.max(axis=0) - want.min(axis=0)
    print("%s: Blender dimensions (x, y, z) = (%.5g, %.5g, %.5g) m, runtime (%.5g, %.5g, %.5g) m, "
          "z (up) from %.5g to %.5g m" % ((what,) + tuple(dims) + tuple(want_dims) + (lo[2], hi[2])))
    if np.max(np.abs(dims - want_dims)) > POSITION_TOLERANCE * np.linalg.norm(want_dims):
        fail("%s: dimensions differ from the runtime's (true size in metres, model +Z up = Blender +Z)" % what)


def check_shading(what, obj_eval, runtime_normals, worst_deg, median_deg=None):
    co, loop_normals, loop_vertex, vertex_normals, custom = obj_eval
    shading = angles_deg(loop_normals, runtime_normals[loop_vertex])
    shaded = float(np.max(shading))
    geometric = angles_deg(vertex_normals, runtime_normals)
    print("%s: custom split normals %s; angle to the runtime's normals: shading normals (per loop) %s; "
          "Blender's own vertex normals of the evaluated mesh %s" % (what, "present" if custom else "absent",
                                                                   spread(shading), spread(geometric)))
    if shaded > worst_deg:
        fail("%s: Blender shades a vertex with a normal %.2f deg from the surface's (bound %g deg)"
             % (what, shaded, worst_deg))
    if median_deg is not None and np.median(shading) > median_deg:
        fail("%s: Blender's shading normals are %.2f deg from the surface's at the median vertex (bound %g deg)"
             % (what, np.median(shading), median_deg))
    return shaded


def weights_for(coefficients, targets):
    """The weight of each target at the runtime's coefficients, from the file's own description
    (docs/gltf.md: w = (c - c0) / (c1 - c0) on the target's side of c0, else 0)."""
    w = []
    for t in targets:
        c, c0, c1 = coefficients[t["mode"] - 1], t["coefficientAtWeight0"], t["coefficientAtWeight1"]
        on_side = (c - c0) * (c1 - c0) > 0
        w.append((c - c0) / (c1 - c0) if on_side else 0.0)
    return w


def point_text(point):
    return ", ".join("%s=%g" % kv for kv in point.items()) or "the design centre"


def render(obj, path, size_m, title):
    """A Workbench render (CPU through Mesa, no display needed) seen from the front-right and
    above, with the title and Blender's own dimensions of the object stamped in."""
    scene = bpy.context.scene
    scene.render.engine = "BLENDER_WORKBENCH"
    scene.display.shading.light = "STUDIO"
    scene.display.shading.color_type = "MATERIAL"
    scene.render.resolution_x, scene.render.resolution_y = 640, 480
    scene.render.film_transparent = False
    scene.world = bpy.data.worlds.new("w") if scene.world is None else scene.world
    co = evaluated(obj)[0]
    centre = (co.min(axis=0) + co.max(axis=0)) / 2
    cam_data = bpy.data.cameras.new("cam")
    cam_data.lens = 50
    cam = bpy.data.objects.new("cam", cam_data)
    scene.collection.objects.link(cam)
    # Seen from the front-right and a little above, Blender's +Z up: an upright part stands up.
    direction = mathutils.Vector((1.0, -1.6, 0.8)).normalized()
    cam.location = mathutils.Vector(centre) + direction * (2.2 * size_m)
    cam.rotation_euler = (-direction).to_track_quat("-Z", "Y").to_euler()
    cam_data.clip_start, cam_data.clip_end = size_m * 0.01, size_m * 100
    scene.camera = cam
    dims = co.max(axis=0) - co.min(axis=0)
    r = scene.render
    r.use_stamp = True
    for flag in ("date", "time", "render_time", "frame", "camera", "lens", "scene", "filename", "memory",
                 "marker", "frame_range", "sequencer_strip", "hostname"):
        if hasattr(r, "use_stamp_" + flag):
            setattr(r, "use_stamp_" + flag, False)
    r.use_stamp_note = True
    r.stamp_note_text = "%s | size %.4g x %.4g x %.4g m (x, y, z), +Z up" % ((title,) + tuple(dims))
    r.stamp_font_size = 14
    r.filepath = path
    bpy.ops.render.render(write_still=True)
    print("rendered %s" % path)


def main(argv):
    args = argv[argv.index("--") + 1:] if "--" in argv else []
    do_render = "--render" in args
    args = [a for a in args if a != "--render"]
    if len(args) < 2:
        fail("usage: ... -- MODEL.iqrom OUT_DIR [--render] [NAME=VALUE ...]")
    rom, out = args[0], args[1]
    os.makedirs(out, exist_ok=True)
    m = isoquad.Model(rom, range_policy="error")
    point = {}
    for a in args[2:]:
        name, _, value = a.partition("=")
        point[name] = float(value)
    s = m.metres_per_unit
    if s <= 0:
        fail("%s: length unit %r has no known scale; this check needs a ROM with a unit" % (rom, m.length_unit))
    print("%s: %d vertices, %d modes, unit %s (%g m), Blender %s"
          % (rom, m.vertex_count, m.mode_count, m.length_unit, s, bpy.app.version_string))

    # The runtime's shape in Blender's frame: the model's own axes (+Z up), in metres.
    at_point = m.eval(point)[0].astype(np.float64)
    at_centre = m.eval()[0].astype(np.float64)
    want_point, want_centre = s * at_point, s * at_centre
    size = float(np.linalg.norm(want_point.max(axis=0) - want_point.min(axis=0)))
    normals_point = m.normals(at_point).astype(np.float64)

    # Static GLB at the point.
    static = os.path.join(out, "static.glb")
    m.export_glb(static, point)
    obj = import_glb(static)
    ev = evaluated(obj)
    compare_positions("static", ev[0], want_point, size)
    check_extent("static", ev[0], want_point)
    check_shading("static", ev, normals_point, STATIC_SHADING_WORST_DEG)
    if do_render:
        render(obj, os.path.join(out, "blender_static.png"), size,
               "Blender %s, static GLB at %s" % (bpy.app.version_string, point_text(point)))

    # Morph GLB: base at the centre, shape keys set by this script.
    morph = os.path.join(out, "morph.glb")
    m.export_glb(morph, morph_targets=True)
    extras = glb_json(morph)["meshes"][0]["extras"]
    names, targets = extras["targetNames"], extras["targets"]
    obj = import_glb(morph)
    keys = obj.data.shape_keys
    if keys is None:
        fail("morph: Blender made no shape keys")
    blocks = [k for k in keys.key_blocks if k != keys.reference_key]
    if [k.name for k in blocks] != names:
        fail("morph: shape keys %s, the file's target names %s" % ([k.name for k in blocks][:4], names[:4]))
    print("morph: %d shape keys named as the file's targets (%s, %s, ...)" % (len(blocks), names[0], names[1]))
    for k in blocks:
        k.value = 0.0
    compare_positions("morph, all shape keys 0 (design centre)", evaluated(obj)[0], want_centre, size)
    centre_normals = evaluated(obj)[1]

    weights = weights_for(m.coefficients(point), targets)
    if min(weights) < 0 or max(weights) > 1:
        fail("morph: a weight at the point lies outside [0, 1]: %g .. %g" % (min(weights), max(weights)))
    for k, w in zip(blocks, weights):
        k.value = w
    if max(abs(k.value - w) for k, w in zip(blocks, weights)) > 1e-6:
        fail("morph: Blender clamped a shape-key value (slider range [0, 1])")
    ev = evaluated(obj)
    compare_positions("morph, shape keys at %s" % point, ev[0], want_point, size)
    check_extent("morph", ev[0], want_point)
    shaded = check_shading("morph", ev, normals_point, MORPH_SHADING_WORST_DEG, MORPH_SHADING_MEDIAN_DEG)
    # Blender's importer reads no NORMAL morph displacement (shape keys hold positions only): it
    # shades with the base's custom normals, carried along by the deformed faces. How far those
    # are from the centre's normals says how much the deformation moved them.
    moved = worst_angle_deg(ev[1], centre_normals)
    print("morph: shading normals moved by up to %.2f deg from the centre's as the shape keys deformed the mesh "
          "(runtime normals moved by up to %.2f deg)" % (moved, worst_angle_deg(normals_point, m.normals(at_centre))))
    if do_render:
        render(obj, os.path.join(out, "blender_morph.png"), size,
               "Blender %s, morph GLB, shape keys at %s" % (bpy.app.version_string, point_text(point)))
        for k in blocks:
            k.value = 0.0
        render(obj, os.path.join(out, "blender_morph_centre.png"), size,
               "Blender %s, morph GLB, all shape keys 0 (design centre)" % bpy.app.version_string)
    print("PASS: Blender %s reads the static and morph GLBs of %s as the runtime (worst shading angle %.1f deg)"
          % (bpy.app.version_string, os.path.basename(rom), shaded))


main(sys.argv)
