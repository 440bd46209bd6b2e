#!/usr/bin/python3
"""Builds the corpus of part families (families.txt) and writes the table of docs/corpus.md.

For each family: generate it (coarse unless --full), check its topology with
samples/common/check_family.py, inspect it with `isoquad inspect --family --json`, then
measure it with bench/family/measure_family.sh (`isoquad build` with default settings and no
family config, landmark drift, validation instances) once per --transfer. Nothing is tuned
per family: a family that does not build is reported with the first line of its error.

Each family's figures are kept in OUT/results/NAME.json; --doc writes the table of every
family measured in OUT so far, so a rerun of a few (--families) updates their rows only.

usage: build_corpus.py --build-dir BUILD [--out DIR] [--full] [--families a,b] [--jobs 2]
                       [--transfers replay,transport] [--doc docs/corpus.md]
"""
import argparse
import csv
import datetime
import json
import os
import re
import shlex
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))
PYTHON = "/usr/bin/python3"  # Debian's python: the only one with the gmsh module


def read_families(path=os.path.join(HERE, "families.txt")):
    """[(name, script, genus, boundaries, curves, corners)] of families.txt."""
    out = []
    with open(path) as f:
        for n, line in enumerate(f, start=1):
            line = line.split("#", 1)[0].split()
            if not line:
                continue
            if len(line) != 6:
                raise SystemExit("%s:%d: expected 6 fields (name script genus boundaries curves corners)" % (path, n))
            out.append((line[0], line[1]) + tuple(int(v) for v in line[2:]))
    return out


def run(cmd, log):
    """Runs cmd, appends its command line and output to the open file log; (rc, output)."""
    r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    log.write("$ %s\n%s\n" % (" ".join(shlex.quote(c) for c in cmd), r.stdout))
    log.flush()
    return r.returncode, r.stdout


def first_error(text):
    """The first line that says what went wrong, paths shortened to their file names."""
    for line in text.splitlines():
        if "error" in line.lower() or line.startswith(("FAIL", "Traceback", "ValueError", "RuntimeError")):
            line = re.sub(r"^isoquad \w+: error: ", "", line.strip())
            return re.sub(r"/\S*/", "", line)
    lines = [l for l in text.splitlines() if l.strip()]
    return re.sub(r"/\S*/", "", lines[-1].strip()) if lines else "no output"


def topology_of(report):
    """(genus, boundary loops, sharp non-boundary curves, corners) of the inspect report's first
    instance, or None."""
    for inst in report.get("instances") or []:
        ins = inst.get("inspect") or {}
        t, f = ins.get("topology") or {}, ins.get("features") or {}
        if t:
            sharp = [c for c in f.get("curves") or [] if not c.get("boundary")]
            return (t.get("genus"), len(t.get("boundary_loops") or []), len(sharp), f.get("corners"))
    return None


def quality(reports):
    """((SJ min over the instances, mean of their SJ means), (distance max, mean of the means)
    or None when a report has no distance) of per-instance quality reports (`isoquad build
    --json` instances, `isoquad mesh --report-json`)."""
    n = len(reports)
    sj = (min(i["scaled_jacobian_min"] for i in reports), sum(i["scaled_jacobian_mean"] for i in reports) / n)
    if not all("distance_max_rel" in i for i in reports):
        return sj, None
    return sj, (max(i["distance_max_rel"] for i in reports), sum(i["distance_mean_rel"] for i in reports) / n)


def parse_measure(out_dir, text, meshes):
    """Figures of one measure_family.sh run (its stdout `text`, its files in out_dir) on the
    design instances `meshes`: built, SJ, distance, drift, wall seconds, reason."""
    instances = len(meshes)
    res = {"built": None, "total": instances, "sj": None, "dist": None, "drift": None, "vdrift": None,
           "vdist": None, "wall": None, "reason": "", "transfer": set()}
    timing = ""
    try:
        with open(os.path.join(out_dir, "build.time")) as f:
            timing = f.read()
    except OSError:
        pass
    m = re.search(r"Elapsed \(wall clock\) time \(h:mm:ss or m:ss\): (?:(\d+):)?(\d+):([\d.]+)", timing)
    if m:
        res["wall"] = int(m.group(1) or 0) * 3600 + int(m.group(2)) * 60 + float(m.group(3))
    summary = None
    try:
        with open(os.path.join(out_dir, "build.txt")) as f:
            summary = json.loads(f.read() or "null")
    except (OSError, ValueError):
        pass
    if summary and summary.get("instances"):
        inst = summary["instances"]
        res["built"] = res["total"] = len(inst)
        res["sj"], res["dist"] = quality(inst)
        res["transfer"] = {i.get("transfer", "?") for i in inst}
    if not (summary and summary.get("instances")):
        # a failed build: the instances it did mesh are the quad files it wrote
        quads = os.path.join(out_dir, "quads")
        written = set(os.listdir(quads)) if os.path.isdir(quads) else set()
        res["built"] = sum(1 for m in meshes if os.path.splitext(m)[0] + ".obj" in written)
        errors = [l for l in timing.splitlines() if l.startswith("isoquad build: error:")]
        failed = re.search(r"isoquad build: (\d+) of (\d+) instances failed", timing)
        reason = first_error(errors[0] if errors else timing) if timing else "no build output"
        res["reason"] = ("%s of %s failed; first: %s" % (failed.group(1), failed.group(2), reason) if failed
                         else reason)
    drifts = re.findall(r"^drift max ([\d.naif]+) mean ([\d.naif]+) edge lengths(?: \(worst: (\S+))?", text, re.M)
    if drifts:
        res["drift"], res["drift_worst"] = (float(drifts[0][0]), float(drifts[0][1])), drifts[0][2]
    if len(drifts) > 1:
        res["vdrift"] = (float(drifts[1][0]), float(drifts[1][1]))
    vd = re.findall(r"^quads: .* distance max ([\d.e+-]+)% mean ([\d.e+-]+)% of diag", text, re.M)
    if vd:
        res["vdist"] = (max(float(a) for a, _ in vd) / 100, sum(float(b) for _, b in vd) / len(vd) / 100)
    if summary and summary.get("instances") and not res["reason"] and "== validation drift" not in text:
        # the build passed, the validation instances did not: say where it stopped
        tail = text.split("== validation instances", 1)[-1]
        res["reason"] = "validation: " + first_error(tail)
    return res


def full_build(m):
    """Whether a measure run built every design instance (and so wrote a ROM)."""
    return bool(m) and bool(m.get("total")) and m.get("built") == m.get("total") and not m.get("reason")


def fmt_pair(p, f="%.3f"):
    return "—" if p is None else (f + " / " + f) % tuple(p)


def table(rows, transfers):
    head = ("| family | topology: genus, boundaries, sharp curves, corners | python check | transfer | built | "
            "SJ min / mean | distance max / mean (of diag) | drift max / mean (edge lengths; design (worst "
            "landmark) · validation) | validation distance max / mean | s / instance (wall) | reason when not built |")
    lines = [head, "|" + "---|" * head.count(" | ") + "---|"]
    for r in rows:
        for k, t in enumerate(transfers):
            m = r["measure"].get(t) or {}
            built = "—" if m.get("built") is None else "%d/%d" % (m["built"], m["total"] or 0)
            if m.get("transfer") and t not in m["transfer"]:
                built += " (as %s)" % ",".join(sorted(m["transfer"]))
            drift = fmt_pair(m.get("drift"), "%.2f")
            if m.get("drift_worst"):
                drift += " (%s)" % m["drift_worst"]
            if m.get("vdrift"):
                drift += " · " + fmt_pair(m["vdrift"], "%.2f")
            per = "—" if not m.get("wall") or not m.get("total") else "%.2f" % (m["wall"] / m["total"])
            topo = r["topology"] if k == 0 else ""
            dagger = " †" if m.get("quality_of") else ""
            cells = [r["name"] if k == 0 else "", topo, r["check"] if k == 0 else "", t, built,
                     fmt_pair(m.get("sj")) + dagger, fmt_pair(m.get("dist"), "%.1e") + dagger, drift,
                     fmt_pair(m.get("vdist"), "%.1e"), per, (m.get("reason") or "").replace("|", "\\|")]
            lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines)


def built_quality(iq, fam, mdir, m):
    """SJ and distance of the instances a failed build did mesh (their quads are in quads/):
    each meshed again with the build's layout.json by `isoquad mesh --report-json`, since
    `isoquad build` prints its quality table only when every instance builds."""
    layout = os.path.join(mdir, "quads", "layout.json")
    if m["sj"] is not None or not m["built"] or not os.path.exists(layout):
        return
    reps = []
    for obj in sorted(os.listdir(os.path.join(mdir, "quads"))):
        stem, ext = os.path.splitext(obj)
        if ext != ".obj" or not os.path.exists(os.path.join(fam, stem + ".stl")):
            continue
        r = subprocess.run([iq, "mesh", os.path.join(fam, stem + ".stl"), "--layout", layout, "-o",
                            os.path.join(mdir, "built_" + obj), "--report-json", "--quiet"],
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        try:
            reps.append(json.loads(r.stdout))
        except ValueError:
            pass
    if reps:
        m["sj"], m["dist"] = quality(reps)
        m["quality_of"] = len(reps)


def measure_family(a, iq, log, entry, transfers):
    """Generates, checks, inspects and measures one family; returns its result row."""
    name, script, g, b, c, k = entry
    fam = os.path.join(a.out, "families", name)
    row = {"name": name, "measure": {}, "topology": "", "check": "",
           "measured_at": datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M")}
    subprocess.run(["rm", "-rf", fam])
    rc, out = run([PYTHON, os.path.join(HERE, script), "--out", fam, "--jobs", str(a.jobs)]
                        + ([] if a.full else ["--coarse"]), log)
    if rc != 0:
        row["check"] = "generation failed: " + first_error(out)
        return row
    tri = re.search(r"triangles min (\d+) mean (\d+) max (\d+)", out)
    rc, out = run([PYTHON, os.path.join(ROOT, "samples", "common", "check_family.py"), fam, "--genus", str(g),
                   "--boundaries", str(b), "--feature-curves", str(c), "--feature-corners", str(k)], log)
    row["check"] = "ok" if rc == 0 else "FAIL: " + first_error(out)
    r = subprocess.run([iq, "inspect", "--family", os.path.join(fam, "params.csv"), "--json"],
                       stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        report = json.loads(r.stdout)
        topo = topology_of(report)
        row["topology"] = ("%s, %s, %s, %s" % topo if topo else "?") + (
            "" if report.get("consistent") else " (inspect: family NOT consistent)")
        if topo and topo != (g, b, c, k):
            row["topology"] += " (families.txt expects %d, %d, %d, %d)" % (g, b, c, k)
    except ValueError:
        row["topology"] = "inspect failed: " + first_error(r.stderr)
    if tri:
        row["topology"] += "; %s–%s tri" % (tri.group(1), tri.group(3))
    with open(os.path.join(fam, "params.csv"), newline="") as f:
        meshes = [r["mesh"] for r in csv.DictReader(f)]
    for t in transfers:
        mdir = os.path.join(a.out, "measure", name, t)
        subprocess.run(["rm", "-rf", mdir])
        _, out = run(["bash", os.path.join(ROOT, "bench", "family", "measure_family.sh"), fam, mdir,
                      a.build_dir, "--", "--json", "--transfer", t] + (["--layout", a.layout] if a.layout else []), log)
        os.makedirs(mdir, exist_ok=True)  # measure_family.sh stops before making it when a tool is missing
        with open(os.path.join(mdir, "measure.txt"), "w") as f:
            f.write(out)
        m = parse_measure(mdir, out, meshes)
        built_quality(iq, fam, mdir, m)
        m["transfer"] = sorted(m["transfer"])
        row["measure"][t] = m
        print("%-16s %-9s built %s/%s  %s" % (name, t, m["built"], m["total"], m["reason"][:100]), flush=True)
    return row


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--build-dir", required=True, help="CMake build dir with isoquad, family_drift, quad_distance")
    ap.add_argument("--out", default="out/corpus")
    ap.add_argument("--full", action="store_true", help="full-size meshes (default: --coarse)")
    ap.add_argument("--families", default="", help="comma-separated names (default: all of families.txt)")
    ap.add_argument("--jobs", type=int, default=2, help="parallel gmsh processes per family")
    ap.add_argument("--transfers", default="replay,transport")
    ap.add_argument("--layout", default="", help="isoquad build --layout: templates, general or auto (default: isoquad's)")
    ap.add_argument("--table-only", action="store_true", help="measure nothing: only the table of OUT/results/")
    ap.add_argument("--doc", default="", help="write the table of every family measured in --out (its results/) "
                    "into this markdown file, below its marker line (e.g. docs/corpus.md)")
    a = ap.parse_args()
    iq = os.path.join(a.build_dir, "builder", "cli", "isoquad")
    if not os.access(iq, os.X_OK):
        raise SystemExit("build_corpus: %s is not built" % iq)
    families = read_families()
    if a.families:
        want = a.families.split(",")
        unknown = sorted(set(want) - {f[0] for f in families})
        if unknown:
            raise SystemExit("build_corpus: no family %s in families.txt" % ", ".join(unknown))
    transfers = a.transfers.split(",")
    results = os.path.join(a.out, "results")
    os.makedirs(results, exist_ok=True)
    with open(os.path.join(a.out, "corpus.log"), "a") as log:
        for entry in families:
            if a.table_only or (a.families and entry[0] not in want):
                continue
            row = measure_family(a, iq, log, entry, transfers)
            row["mode"], row["command"] = "full" if a.full else "coarse", command_line()
            row["isoquad"] = isoquad_identity(a.build_dir, iq)
            with open(os.path.join(results, entry[0] + ".json"), "w") as f:
                json.dump(row, f, indent=1)
    rows = []
    for entry in families:  # every family measured so far, in families.txt order
        try:
            with open(os.path.join(results, entry[0] + ".json")) as f:
                rows.append(json.load(f))
        except OSError:
            pass
    text = table(rows, transfers)
    print(text)
    if a.doc:
        write_doc(a, rows, transfers, text)


def isoquad_identity(build_dir, iq):
    """'source commit C, binary of <time> UTC' of the isoquad used (its build dir's CMake source)."""
    commit = "?"
    try:
        with open(os.path.join(build_dir, "CMakeCache.txt")) as f:
            src = next((l.split("=", 1)[1].strip() for l in f if l.startswith("CMAKE_HOME_DIRECTORY")), None)
        if src:
            commit = subprocess.run(["git", "-C", src, "rev-parse", "--short", "HEAD"], stdout=subprocess.PIPE,
                                    stderr=subprocess.DEVNULL, text=True).stdout.strip() or "?"
    except OSError:
        pass
    built = datetime.datetime.fromtimestamp(os.path.getmtime(iq), datetime.timezone.utc)
    return "source at commit %s, binary of %s UTC" % (commit, built.strftime("%Y-%m-%d %H:%M"))


def command_line():
    argv = [PYTHON, os.path.relpath(os.path.abspath(sys.argv[0]), ROOT)] + sys.argv[1:]
    return " ".join(shlex.quote(x) for x in argv)


def write_doc(a, rows, transfers, text):
    cpu = "?"
    try:
        with open("/proc/cpuinfo") as f:
            cpu = next((l.split(":", 1)[1].strip() for l in f if l.startswith("model name")), "?")
    except OSError:
        pass
    marker = "<!-- build_corpus.py writes below this line -->\n"
    try:
        with open(a.doc) as f:
            head = f.read().split(marker, 1)[0]
    except OSError:
        head = "# Corpus of part families\n\n"
    when = sorted(r["measured_at"] for r in rows)
    commands = sorted({"%s  # %s meshes" % (r["command"], r["mode"]) for r in rows})
    binaries = sorted({r.get("isoquad", "?") for r in rows})
    full = [r["name"] for r in rows if any(full_build(r["measure"].get(t)) for t in transfers)]
    with open(a.doc, "w") as f:
        f.write(head + marker)
        f.write("\n## Measured\n\n%s to %s UTC (family start times), %s, %d cores shared with other "
                "engineers' builds (seconds vary with their load), isoquad from `%s` (Release; %s). Commands, "
                "run from the repository root:\n\n```sh\n%s\n```\n\n"
                % (when[0], when[-1], cpu, os.cpu_count(), os.path.abspath(a.build_dir), "; ".join(binaries),
                   "\n".join(commands)))
        f.write("**%d of %d families build every instance** with at least one transfer%s.\n\n"
                % (len(full), len(rows), (": " + ", ".join(full)) if full else ""))
        f.write("*built* counts design instances; *SJ* and *distance* of a build that failed on some instances "
                "are those of the instances it did mesh, remeshed with its layout.json (`isoquad mesh "
                "--report-json`), marked †; drift and validation figures exist only for builds that wrote a ROM.\n\n")
        f.write(text + "\n")


if __name__ == "__main__":
    main()
