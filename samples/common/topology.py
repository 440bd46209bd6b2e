"""Topology of a triangle mesh: V, E, F, components, boundary loops, genus.

An independent check of the sample families (the C++ `isoquad inspect` is the main one).
"""
import numpy as np


def topology(tris):
    """Returns a dict: vertices, edges, faces, components, boundary_loops, euler, genus,
    non_manifold_edges, orientation_conflicts (edges used twice in the same direction)."""
    tris = np.asarray(tris)
    used = np.unique(tris)
    directed = {}
    for a, b, c in tris:
        for u, v in ((a, b), (b, c), (c, a)):
            directed[(u, v)] = directed.get((u, v), 0) + 1
    undirected = {}
    for (u, v), k in directed.items():
        key = (min(u, v), max(u, v))
        undirected[key] = undirected.get(key, 0) + k
    non_manifold = sum(1 for k in undirected.values() if k > 2)
    conflicts = sum(1 for k in directed.values() if k > 1)
    # Components by union-find over the vertices of each triangle.
    parent = {int(v): int(v) for v in used}

    def find(x):
        while parent[x] != x:
            parent[x] = parent[parent[x]]
            x = parent[x]
        return x

    for a, b, c in tris:
        for u, v in ((a, b), (a, c)):
            ru, rv = find(int(u)), find(int(v))
            if ru != rv:
                parent[ru] = rv
    components = len({find(int(v)) for v in used})
    # Boundary loops: boundary edges chained by their vertices.
    boundary = [e for e, k in undirected.items() if k == 1]
    adj = {}
    for u, v in boundary:
        adj.setdefault(u, []).append(v)
        adj.setdefault(v, []).append(u)
    seen, loops = set(), 0
    for start in adj:
        if start in seen:
            continue
        loops += 1
        stack = [start]
        while stack:
            x = stack.pop()
            if x in seen:
                continue
            seen.add(x)
            stack.extend(adj[x])
    V, E, F = len(used), len(undirected), len(tris)
    chi = V - E + F
    genus = (2 * components - chi - loops) // 2 if components else 0
    return {"vertices": V, "edges": E, "faces": F, "components": components,
            "boundary_loops": loops, "euler": chi, "genus": genus,
            "non_manifold_edges": non_manifold, "orientation_conflicts": conflicts}


def feature_graph(points, tris, angle_deg=35.0):
    """Returns (curves, corners, corner_degrees) of the sharp-edge graph: edges whose
    faces' normals differ by more than `angle_deg` (boundary edges are not counted), chained
    into curves between corners (vertices with a sharp valence other than 2); closed chains
    without a corner count as one curve each."""
    p, tris = np.asarray(points), np.asarray(tris)
    n = np.cross(p[tris[:, 1]] - p[tris[:, 0]], p[tris[:, 2]] - p[tris[:, 0]])
    n /= np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-30)
    faces_of = {}
    for f, (a, b, c) in enumerate(tris):
        for u, v in ((a, b), (b, c), (c, a)):
            faces_of.setdefault((min(u, v), max(u, v)), []).append(f)
    cos_t = np.cos(np.radians(angle_deg))
    sharp = [e for e, fs in faces_of.items() if len(fs) == 2 and n[fs[0]] @ n[fs[1]] < cos_t]
    adj = {}
    for u, v in sharp:
        adj.setdefault(u, []).append(v)
        adj.setdefault(v, []).append(u)
    corners = {v for v, nb in adj.items() if len(nb) != 2}
    used, curves = set(), 0
    for start in list(corners) + [v for v in adj if v not in corners]:
        for nxt in adj[start]:
            e = (min(start, nxt), max(start, nxt))
            if e in used:
                continue
            curves += 1
            prev, cur = start, nxt
            used.add(e)
            while cur not in corners and cur != start:
                a, b = adj[cur]
                step = b if a == prev else a
                e = (min(cur, step), max(cur, step))
                if e in used:
                    break
                used.add(e)
                prev, cur = cur, step
    return curves, len(corners), sorted(len(adj[v]) for v in corners)
