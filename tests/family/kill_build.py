#!/usr/bin/env python3
"""Kills `isoquad build` at many moments and checks that nothing under a final name is partial.

usage: kill_build.py ISOQUAD PARAMS_CSV WORKDIR

Two complete builds at two edge lengths first (their vertex counts tell the runs apart). Then
builds at alternating edge lengths, each stopped by SIGTERM, SIGINT or SIGKILL after its k-th
progress event (--json progress lines on stderr; k spread over every stage: input checks,
layout, meshing, snapshots, fit), so the moments are deterministic in the build's own terms.
After every run, every file under a final name must be complete and of one run:
  - the quads folder is absent or exactly its manifest: the same file names, the same sizes,
    every OBJ parses, all with the vertex count of the edge length of the run that the
    manifest names (build = host-pid-time), params.csv lists exactly the OBJs, layout.json parses;
  - the ROM is absent or `isoquad info --json` reads it and its vertex count is one run's;
  - SIGINT/SIGTERM: exit 128 + signal with a message saying what was left, and no temporary or
    staging folder of that run remains; SIGKILL: only hidden temporaries / staging may remain,
    and the next build removes the stale staging folder.
"""
import json
import os
import re
import signal
import subprocess
import sys

isoquad, csv, work = sys.argv[1], sys.argv[2], sys.argv[3]
os.makedirs(work, exist_ok=True)
quads, rom = os.path.join(work, "q"), os.path.join(work, "m.iqrom")
EDGES = ["0.06", "0.08"]
failures = []
expected = False  # during the self-check, where failures are wanted


def fail(msg):
    failures.append(msg)
    print(("(expected) " if expected else "FAIL: ") + msg)


def run(edge, sig=None, after=None):
    """Runs one build; sends `sig` after the `after`-th progress line. Returns (pid, rc, stderr)."""
    cmd = [isoquad, "build", csv, "-o", rom, "--quads-out", quads, "--threads", "2", "--json",
           "--edge-length", edge]
    p = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    lines, sent = [], False
    for line in p.stderr:
        lines.append(line)
        if sig is not None and not sent and line.startswith("{") and sum(l.startswith("{") for l in lines) >= after:
            p.send_signal(sig)
            sent = True
    rc = p.wait()
    return p.pid, rc, "".join(lines)


def obj_counts(path):
    """(vertices, faces) of an OBJ; (-1, -1) when a line does not parse (a truncated file)."""
    v = f = 0
    with open(path) as fh:
        for line in fh:
            parts = line.split()
            try:
                if parts[:1] == ["v"]:
                    [float(x) for x in parts[1:]]
                    v += 1 if len(parts) == 4 else -10**9
                elif parts[:1] == ["f"]:
                    [int(x) for x in parts[1:]]
                    f += 1 if len(parts) in (4, 5) else -10**9
            except ValueError:
                return -1, -1
    return (v, f) if v >= 0 and f >= 0 else (-1, -1)


def hidden_leftovers():
    """Temporaries (.NAME.iqtmp-HOST-PID-K.EXT) and staging folders (.q.iqbuild-HOST-PID) under work."""
    found = []
    for root, dirs, files in os.walk(work):
        for name in dirs + files:
            m = re.match(r"^\..*\.iq(?:tmp|build)-[^-]+-(\d+)", name)
            if m:
                found.append((os.path.join(root, name), int(m.group(1))))
    return found


def check_state(label, vertices_of_pid):
    """Every final name complete and of one run; returns the pid of the run owning the folder."""
    owner = None
    if os.path.exists(quads):
        try:
            with open(os.path.join(quads, "manifest.json")) as fh:
                man = json.load(fh)
        except Exception as e:
            fail(f"{label}: quads folder without a readable manifest: {e}")
            return None
        owner = int(man["build"].split("-")[-2])
        listed = {f["name"]: f["bytes"] for f in man["files"]}
        present = {n for n in os.listdir(quads) if n != "manifest.json"}
        if present != set(listed):
            fail(f"{label}: folder files {sorted(present ^ set(listed))} differ from the manifest")
        for n in present & set(listed):
            if os.path.getsize(os.path.join(quads, n)) != listed[n]:
                fail(f"{label}: {n} has {os.path.getsize(os.path.join(quads, n))} bytes, manifest {listed[n]}")
        objs = sorted(n for n in present if n.endswith(".obj"))
        counts = {n: obj_counts(os.path.join(quads, n)) for n in objs}
        want = vertices_of_pid.get(owner)
        if want is None:
            fail(f"{label}: the folder's manifest names build pid {owner}, not a run of this test")
        for n, (v, f) in counts.items():
            if v != want or f == 0:
                fail(f"{label}: {n} has {v} vertices / {f} faces, run {owner} writes {want} vertices")
        with open(os.path.join(quads, "params.csv")) as fh:
            rows = [l.split(",")[0] for l in fh.read().splitlines()[1:] if l.strip()]
        if sorted(rows) != objs:
            fail(f"{label}: params.csv rows {rows} are not the folder's OBJs {objs}")
        with open(os.path.join(quads, "layout.json")) as fh:
            json.load(fh)
    if os.path.exists(rom):
        info = subprocess.run([isoquad, "info", rom, "--json"], capture_output=True, text=True)
        if info.returncode != 0:
            fail(f"{label}: {rom} unreadable: {info.stderr.strip()}")
        else:
            v = json.loads(info.stdout)["vertices"]
            if v not in vertices_of_pid.values():
                fail(f"{label}: the ROM has {v} vertices, no run of this test writes that")
    return owner


vertices_of_pid, vertices_of_edge = {}, {}
for edge in EDGES:
    pid, rc, err = run(edge)
    if rc != 0:
        fail(f"complete build at edge length {edge}: rc {rc}\n{err}")
        sys.exit(1)
    first_obj = sorted(n for n in os.listdir(quads) if n.endswith(".obj"))[0]
    vertices_of_edge[edge] = obj_counts(os.path.join(quads, first_obj))[0]
    vertices_of_pid[pid] = vertices_of_edge[edge]
    check_state(f"complete build {edge}", vertices_of_pid)
events = sum(l.startswith("{") for l in err.splitlines())
if vertices_of_edge[EDGES[0]] == vertices_of_edge[EDGES[1]]:
    fail("both edge lengths give the same vertex count: the runs cannot be told apart")
print(f"complete builds: {vertices_of_edge} vertices, {events} progress events")

sigs = [signal.SIGTERM, signal.SIGKILL, signal.SIGINT, signal.SIGKILL, signal.SIGTERM, signal.SIGKILL,
        signal.SIGTERM, signal.SIGKILL, signal.SIGINT, signal.SIGTERM, signal.SIGKILL, signal.SIGTERM]
killed = set()
for i, sig in enumerate(sigs):
    # Spread over every stage, not on a fixed stride; from the first event on (the handler is
    # installed before it: a signal before that ends the process before it wrote anything).
    after = max(1, (i * events) // len(sigs) + (i % 3))
    edge = EDGES[i % 2]
    pid, rc, err = run(edge, sig, after)
    vertices_of_pid[pid] = vertices_of_edge[edge]
    label = f"run {i} ({signal.Signals(sig).name} after event {after}, edge {edge}, rc {rc})"
    tail = err.strip().splitlines()[-1] if err.strip() else ""
    print(label + ": " + tail[:200])
    if sig == signal.SIGKILL:
        killed.add(pid)
        if rc not in (-signal.SIGKILL, 0):
            fail(f"{label}: unexpected exit")
    elif rc != 0:
        if rc != 128 + sig:
            fail(f"{label}: exit {rc}, expected {128 + sig}\n{err}")
        if "interrupted" not in tail or not re.search(r"left as it was|was not created|nothing written|is complete", tail):
            fail(f"{label}: the message does not say what was left: {tail}")
    check_state(label, vertices_of_pid)
    for path, owner in hidden_leftovers():
        if owner not in killed:
            fail(f"{label}: {path} left behind by a run that was not SIGKILLed")

pid, rc, err = run(EDGES[0])
vertices_of_pid[pid] = vertices_of_edge[EDGES[0]]
if rc != 0:
    fail(f"final build: rc {rc}\n{err}")
if check_state("final build", vertices_of_pid) != pid:
    fail("final build: the folder is not the final build's")
for path, owner in hidden_leftovers():  # the final build rewrote every file: no stale temporary either
    fail(f"final build: {path} of killed run {owner} not removed")
# The checks themselves must be able to fail: a truncated OBJ, a file the manifest does not list
# and a foreign run's folder are each caught (then the failures they add are dropped).
if not failures:
    obj = os.path.join(quads, "disk_00.obj")
    for label, spoil in [
        ("truncated OBJ", lambda: os.truncate(obj, os.path.getsize(obj) // 2)),
        ("unlisted file", lambda: open(os.path.join(quads, "extra.obj"), "w").write("v 0 0 0\n")),
        ("unknown run", lambda: vertices_of_pid.pop(pid)),
    ]:
        run(EDGES[0])  # a fresh complete folder for each spoiling
        pid = int(json.load(open(os.path.join(quads, "manifest.json")))["build"].split("-")[-2])
        vertices_of_pid[pid] = vertices_of_edge[EDGES[0]]
        spoil()
        before, expected = len(failures), True
        check_state("self-check " + label, vertices_of_pid)
        expected = False
        caught = len(failures) > before
        del failures[before:]
        if not caught:
            fail(f"the state check does not catch a {label}")
        else:
            print(f"self-check: a {label} is caught")
print("FAILED" if failures else "kill test ok")
sys.exit(1 if failures else 0)
