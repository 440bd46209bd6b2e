"""Runs a sample family script: reads the committed design tables, builds and meshes every
instance with gmsh/OpenCASCADE (in parallel), writes binary STL, params.csv (header
`mesh,<params>`, each `name[unit]` as in the design), landmarks.json, and the same under
validation/ for the validation points.

A family module gives:
  NAME            file prefix of its meshes
  build(gmsh, p, coarse) -> (landmarks, closed)
                  builds the B-Rep of parameters `p` (dict name -> float) in a fresh model,
                  sets the mesh sizes, and returns its named landmark points and whether the
                  surface is closed
  deform(points, p) -> points   optional: a smooth map applied to the mesh and landmarks
  sidecar(instances) -> (file name, JSON document or its text)   optional: per-instance data
                  written next to params.csv (instances: list of (mesh name, p)), e.g. affine.json
"""
import argparse
import csv
import json
import concurrent.futures
import os
import sys
import time

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mesh_io  # noqa: E402


def parameter_name(cell):
    """The name of a header cell `name` or `name[unit]` (the unit is the builder's to read)."""
    return cell.split("[", 1)[0].strip() if cell.rstrip().endswith("]") else cell.strip()


def read_design(path):
    """Returns (header cells, rows) of a design CSV written by `isoquad design` (rows keep the
    text; a cell is `name[unit]` when the spec gives a unit)."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    if not rows:
        raise SystemExit("%s: empty design table" % path)
    names, body = rows[0], [r for r in rows[1:] if r]
    for i, r in enumerate(body, start=2):
        if len(r) != len(names):
            raise SystemExit("%s:%d: %d values for %d parameters" % (path, i, len(r), len(names)))
        for v in r:
            try:
                float(v)
            except ValueError:
                raise SystemExit("%s:%d: '%s' is not a number" % (path, i, v))
    return names, body


def _mesh_instance(job):
    module_path, out_dir, mesh_name, names, values, coarse = job
    import gmsh  # each worker process owns its gmsh session
    family = _load(module_path)
    p = {parameter_name(n): float(v) for n, v in zip(names, values)}
    t0 = time.time()
    gmsh.initialize(readConfigFiles=False)
    try:
        gmsh.option.setNumber("General.Terminal", 0)
        gmsh.option.setNumber("General.NumThreads", 1)
        gmsh.model.add(mesh_name)
        landmarks, closed = family.build(gmsh, p, coarse)
        gmsh.model.occ.synchronize()
        if mesh_name.endswith(".step"):
            # The B-Rep itself, written by gmsh from its OpenCASCADE model (lengths in mm);
            # isoquad triangulates it. The count reported is the number of B-Rep faces.
            gmsh.write(os.path.join(out_dir, mesh_name))
            faces = len(gmsh.model.getEntities(2))
            return mesh_name, faces, time.time() - t0, {k: [round(float(c), 6) for c in v] for k, v in landmarks.items()}
        gmsh.model.mesh.generate(2)
        points, tris = mesh_io.gmsh_triangles(gmsh)
    finally:
        gmsh.finalize()
    if hasattr(family, "deform"):
        points = family.deform(points, p)
        landmarks = {k: family.deform(np.array([v], dtype=float), p)[0].tolist() for k, v in landmarks.items()}
    tris = mesh_io.orient_consistently(tris, points if closed else None)
    mesh_io.write_binary_stl(os.path.join(out_dir, mesh_name), points, tris)
    return mesh_name, len(tris), time.time() - t0, {k: [round(float(c), 6) for c in v] for k, v in landmarks.items()}


def _load(module_path):
    import importlib.util
    spec = importlib.util.spec_from_file_location("isoquad_family", module_path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def _write_set(pool, module_path, out_dir, prefix, names, rows, coarse, module=None, numbers=None, ext="stl"):
    """numbers: the design row number of each row (its mesh name), default 0, 1, ...
    ext: "stl" (gmsh's triangulation) or "step" (the B-Rep)"""
    os.makedirs(out_dir, exist_ok=True)
    numbers = range(len(rows)) if numbers is None else numbers
    jobs = [(module_path, out_dir, "%s_%03d.%s" % (prefix, i, ext), names, r, coarse) for i, r in zip(numbers, rows)]
    if pool:
        # A worker that dies (gmsh/OpenCASCADE can terminate the process on a bad B-Rep) breaks
        # the pool: name the instance instead of waiting for it forever.
        futures = [pool.submit(_mesh_instance, j) for j in jobs]
        results = []
        for job, f in zip(jobs, futures):
            try:
                results.append(f.result())
            except concurrent.futures.process.BrokenProcessPool:
                raise SystemExit("%s: a gmsh worker died (a crash inside gmsh/OpenCASCADE) while meshing one of the "
                                 "instances from %s on; rerun with --jobs 1 to see which" % (out_dir, job[2]))
    else:
        results = list(map(_mesh_instance, jobs))
    with open(os.path.join(out_dir, "params.csv"), "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(["mesh"] + names)
        for (mesh_name, *_), r in zip(results, rows):
            w.writerow([mesh_name] + list(r))
    with open(os.path.join(out_dir, "landmarks.json"), "w") as f:
        json.dump({"units": "mm",
                   "note": "named points computed from each instance's parameters; same name = analogous point",
                   "instances": [{"mesh": m, "points": lm} for m, _, _, lm in results]}, f, indent=1)
    if module is not None and hasattr(module, "sidecar"):
        file_name, doc = module.sidecar([(m, {parameter_name(n): float(v) for n, v in zip(names, r)})
                                         for (m, *_), r in zip(results, rows)])
        with open(os.path.join(out_dir, file_name), "w") as f:
            if isinstance(doc, str):  # already formatted by the module
                f.write(doc)
            else:
                json.dump(doc, f, indent=1)
    return results


def main(module_file, description):
    """Command line of a family script: --out DIR, --coarse, --jobs N, --only K, --rows I,J,..."""
    here = os.path.dirname(os.path.abspath(module_file))
    ap = argparse.ArgumentParser(description=description)
    ap.add_argument("--out", required=True, help="directory the family is written to")
    ap.add_argument("--coarse", action="store_true", help="tiny meshes for tests")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1, help="parallel gmsh processes")
    ap.add_argument("--only", type=int, default=0, help="first K design points only (0: all)")
    ap.add_argument("--rows", default="", help="these design points only (0-based row numbers, comma "
                    "separated; meshes keep their row number), and the first validation point")
    ap.add_argument("--format", choices=("stl", "step"), default="stl",
                    help="stl: gmsh's triangulation (default); step: the B-Rep as a STEP file (isoquad "
                    "triangulates it and takes its sharp edges from the B-Rep)")
    args = ap.parse_args()
    names, rows = read_design(os.path.join(here, "design.csv"))
    vnames, vrows = read_design(os.path.join(here, "validation_design.csv"))
    if vnames != names:
        raise SystemExit("validation_design.csv and design.csv name different parameters")
    numbers = None
    if args.rows:
        try:
            numbers = sorted({int(k) for k in args.rows.split(",")})
        except ValueError:
            raise SystemExit("--rows: '%s' is not a comma-separated list of row numbers" % args.rows)
        if args.only > 0 or numbers[0] < 0 or numbers[-1] >= len(rows):
            raise SystemExit("--rows: row numbers must lie in [0, %d] (and not with --only)" % (len(rows) - 1))
        rows, vrows = [rows[k] for k in numbers], vrows[:1]
    if args.only > 0:
        rows, vrows = rows[:args.only], vrows[:1]
    module = _load(os.path.abspath(module_file))
    if args.format == "step" and hasattr(module, "deform"):
        raise SystemExit("--format step: this family deforms its meshes after gmsh has meshed them (deform()), "
                         "which a STEP file of the B-Rep cannot carry")
    t0 = time.time()
    pool = concurrent.futures.ProcessPoolExecutor(args.jobs) if args.jobs > 1 else None
    try:
        res = _write_set(pool, os.path.abspath(module_file), args.out, module.NAME, names, rows, args.coarse,
                         module, numbers, args.format)
        vres = _write_set(pool, os.path.abspath(module_file), os.path.join(args.out, "validation"),
                          module.NAME + "_val", names, vrows, args.coarse, module, None, args.format)
    finally:
        if pool:
            pool.shutdown()
    tri = [n for _, n, _, _ in res + vres]
    print("%s: %d instances + %d validation, %s min %d mean %d max %d, %.1f s wall (%d jobs)"
          % (module.NAME, len(res), len(vres), "B-Rep faces" if args.format == "step" else "triangles",
             min(tri), int(np.mean(tri)), max(tri),
             time.time() - t0, args.jobs))
