// Reference layout and per-instance replay: decompose -> embed -> counts -> maps -> quads.
#include "family/build_instance.h"

#include <chrono>

#include "family/candidate_layouts.h"
#include "family/carried_quads.h"
#include "layout/arc_counts.h"
#include "layout/layout_checks.h"
#include "mesh/brep_tags.h"
#include "mesh/feature_decision.h"
#include "mesh/load_mesh.h"
#include "mesh/mesh_error.h"
#include "mesh/topology.h"
#include "param/global_layout_maps.h"
#include "param/layout_embedding.h"
#include "quads/extract_quads.h"

namespace isoquad {

namespace {

std::shared_ptr<EmbeddedLayout> embed(TriMesh& mesh, const LayoutCurves& curves, const std::string& name) {
  auto e = embedLayout(mesh, curves);
  if (!e) throw LayoutError(name + ": " + e.error);
  return e.value;
}

// The curves themselves (nodes, arcs as polylines; no patches), to look at when they could not
// be embedded.
QuadLayout bareCurves(const TriMesh& mesh, const LayoutCurves& curves) {
  QuadLayout l;
  for (const SurfacePoint& n : curves.nodes) l.nodes.push_back({position(mesh, n)});
  for (const CurveArc& a : curves.arcs) {
    LayoutArc arc;
    arc.polyline = positions(mesh, a.curve);
    arc.from = a.from, arc.to = a.to, arc.sharp = a.sharp;
    l.arcs.push_back(std::move(arc));
  }
  return l;
}

// Where the first folded quad is (its patch and centre), for the error message.
std::string firstFold(const QuadMesh& quads) {
  for (size_t q = 0; q < quads.quads.size(); ++q) {
    std::array<Vec3, 4> c;
    for (int k = 0; k < 4; ++k) {
      const auto& p = quads.positions[quads.quads[q][size_t(k)]];
      c[size_t(k)] = Vec3(p[0], p[1], p[2]);
    }
    if (quadScaledJacobian(c) > 0) continue;
    const Vec3 m = 0.25 * (c[0] + c[1] + c[2] + c[3]);
    return ", the first in patch " + (quads.quad_patch.empty() ? std::string("?") : std::to_string(quads.quad_patch[q])) + " at (" +
           std::to_string(m[0]) + ", " + std::to_string(m[1]) + ", " + std::to_string(m[2]) + ")";
  }
  return "";
}

}  // namespace

TriMesh readInstanceMesh(const std::string& path, const ComponentChoice& component, const ReadOptions& read) {
  LoadOptions o;
  o.component = component;
  o.read = read;
  o.self_intersections = false;  // `isoquad inspect` runs it; it would dominate meshing time
  LoadedMesh m = loadMesh(path, o);
  if (!m.mesh) throw MeshError(path, "no valid triangle mesh could be built (run 'isoquad inspect " + path + "')");
  for (const CheckIssue& i : m.checks.issues)
    if (i.error) throw MeshError(path, i.what + (i.example.empty() ? "" : ", e.g. " + i.example));
  return std::move(*m.mesh);
}

FamilyLayout layoutReference(TriMesh& mesh, const LayoutRequest& request, const std::string& name,
                             std::vector<std::string>* regions) {
  // Sharpness is decided once, on the reference: every instance takes its decisions on the
  // curves within the hysteresis band (mesh/feature_decision.h). A reference read from CAD has
  // none to make: its B-Rep edges decide, on every instance alike (mesh/brep_features.h).
  DecomposeOptions options = request.options;
  if (!options.features.reference && !brepTags(mesh))
    options.features.reference = featureReference(mesh, options.features);
  if (request.layout != "templates" && request.layout != "general" && request.layout != "auto")
    throw LayoutError(name + ": unknown layout construction \"" + request.layout + "\" (known: templates, general, auto)");
  CandidateRequest want;
  want.layout = request.layout;
  want.transport = request.transfer == "transport";
  want.score = request.candidates;
  want.sizing.faces = request.faces;
  want.sizing.edge_length = request.edge_length ? *request.edge_length : 0.01 * boundingBoxDiagonal(mesh);
  ChosenLayout chosen = chooseLayout(mesh, options, want);
  if (!chosen.curves) throw LayoutError(name + ": " + chosen.curves.error);
  const LayoutCurves& curves = chosen.curves.value;
  if (regions) *regions = curves.regions;
  auto e = chosen.embedded ? chosen.embedded : embed(mesh, curves, name);
  FamilyLayout f;
  f.layout = e->layout;
  f.record = curves.record;
  f.options = options;
  f.feature_notes = curves.feature_notes;
  f.construction = chosen.construction;
  f.construction_note = chosen.note;
  f.candidates = std::move(chosen.regions);
  f.component = request.component;
  f.reference = name;
  if (request.transfer != "transport" && request.transfer != "replay")
    throw LayoutError(name + ": unknown transfer \"" + request.transfer + "\" (known: transport, replay)");
  f.transfer = request.transfer;
  if (!knownMapStrain(request.map_strain))
    throw LayoutError(name + ": unknown map strain \"" + request.map_strain + "\" (known: l2, l1)");
  f.map_strain = request.map_strain;
  if (!knownLoopTurn(request.loop_turn))
    throw LayoutError(name + ": unknown loop turn \"" + request.loop_turn + "\" (known: position, shape)");
  f.loop_turn = request.loop_turn;
  if (!knownParam(request.param))
    throw LayoutError(name + ": unknown parameterization \"" + request.param + "\" (known: patch-maps, global, global-refined, global-opt, carried)");
  if (request.param == "carried" && request.transfer != "transport")
    throw LayoutError(name + ": --param carried carries the reference's quads by the transport's map: it needs --transfer transport");
  f.param = request.param;
  if (request.faces) {
    setCounts(f.layout, countsForFaceCount(f.layout, *request.faces));
    f.edge_length = 0;
  } else {
    f.edge_length = want.sizing.edge_length;
    setCounts(f.layout, countsForEdgeLength(f.layout, f.edge_length));
  }
  requireValidLayout(f.layout, name, layoutChecksFor(mesh));
  if (e->flipped) throw LayoutError(name + ": " + std::to_string(e->flipped) + " triangles flip in the patch maps");
  if (f.transfer == "transport") prepareFamilyTransport(f, mesh, curves);
  return f;
}

namespace {

InstanceQuads finish(InstanceQuads out, const TriMesh& mesh, const std::string& name, bool distance,
                     std::chrono::steady_clock::time_point t0);

InstanceQuads meshWith(TriMesh& mesh, const FamilyLayout& family, const std::string& name, bool distance,
                       QuadLayout* embedded, bool fair) {
  auto t0 = std::chrono::steady_clock::now();
  InstanceQuads out;
  out.name = name;
  out.input_triangles = mesh.n_faces();
  if (family.param == "carried") {
    // No layout of its own: the reference's quads through the map (carried_quads.h).
    out.transfer = "transport";
    out.param = family.param;
    out.quads = carriedQuads(family, mesh, name, &out.transport);
    out.layout = family.layout;
    if (embedded) *embedded = family.layout;
    return finish(std::move(out), mesh, name, distance, t0);
  }
  Result<LayoutCurves> curves;
  if (family.transport) {
    out.transfer = "transport";
    curves = transportLayout(*family.transport, mesh, &out.transport, fair);
    out.transport.faired = fair;
    if (!curves) throw LayoutError(name + ": layout transport failed: " + curves.error);
  } else {
    out.transfer = "replay";
    curves = decomposeReplay(mesh, family.options, family.record);
    if (!curves) throw LayoutError(name + ": layout replay failed: " + curves.error);
  }
  std::shared_ptr<EmbeddedLayout> e;
  try {
    e = embed(mesh, curves.value, name);
  } catch (const LayoutError&) {
    if (embedded) *embedded = bareCurves(mesh, curves.value);
    throw;
  }
  if (embedded) *embedded = e->layout;
  applyReferenceCounts(family.layout, e->layout, name);
  requireValidLayout(e->layout, name, layoutChecksFor(mesh));
  out.flipped = e->flipped;
  std::vector<PatchMap> maps;
  ExtractOptions extract;
  out.param = family.param;
  Result<std::shared_ptr<GlobalLayoutMaps>> g;  // the maps point into it: alive until the quads are extracted
  if (globalParam(family.param)) {
    GlobalSolveOptions go;
    go.refine_round_cones = family.param == "global-refined";
    g = globalLayoutMaps(e, go);
    if (!g) throw LayoutError(name + ": " + g.error);
    if (family.param == "global-opt") {
      // Nodes and free arcs moved where the parameterization puts them (the graph unchanged).
      OptimizedEmbedding opt = optimizeEmbedding(mesh, curves.value, e, g.value, family.layout);
      e = opt.embedded, g.value = opt.maps;
      out.embedding = std::move(opt.report);
      if (embedded) *embedded = e->layout;
    }
    for (size_t p = 0; p < e->layout.patches.size(); ++p) maps.push_back(g.value->patchMap(int(p)));
    extract.arc_points_from_maps = true;
    out.param_folds = g.value->report.folds;
    out.param_cones = g.value->report.cones;
    out.param_pinned = g.value->report.seamless.pinned_coordinates;
    out.param_faces = g.value->report.faces;
    out.param_seconds = g.value->report.seconds;
  } else if (family.param == "patch-maps") {
    for (size_t p = 0; p < e->layout.patches.size(); ++p) maps.push_back(e->patchMap(int(p)));
  } else {
    throw LayoutError(name + ": unknown parameterization \"" + family.param + "\" (known: patch-maps, global, global-refined, global-opt, carried)");
  }
  try {
    out.quads = extractQuads(e->layout, maps, extract);
  } catch (const LayoutError& err) {
    throw LayoutError(name + ": " + err.what());  // the instance named: extraction's messages name only the patch
  }
  out.layout = e->layout;
  return finish(std::move(out), mesh, name, distance, t0);
}

// The instance's quads measured (time, quality, irregular vertices, distance); a folded quad
// refused by name.
InstanceQuads finish(InstanceQuads out, const TriMesh& mesh, const std::string& name, bool distance,
                     std::chrono::steady_clock::time_point t0) {
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  out.quality = elementQuality(out.quads);
  // A folded quad is a wrong mesh, whatever the rest of the report says: refuse it by name.
  if (out.quality.inverted)
    throw LayoutError(name + ": " + std::to_string(out.quality.inverted) +
                      " quads are inverted (scaled Jacobian <= 0): the layout folds on this instance" + firstFold(out.quads));
  out.irregular = irregularVertices(out.quads, layoutBoundaryCorners(out.layout));
  for (const LayoutNode& n : out.layout.nodes) out.irregular_nodes += n.irregular;
  if (distance) out.distance = twoSidedDistance(out.quads, mesh);
  return out;
}

}  // namespace

InstanceQuads meshInstance(TriMesh& mesh, const FamilyLayout& family, const std::string& name, bool distance,
                           QuadLayout* embedded) {
  if (!family.transport || family.param == "carried") return meshWith(mesh, family, name, distance, embedded, false);
  // The faired arcs (arc_fairing.h) mend the map's kinks, but can also pull an arc towards a
  // node it passes: the layout as transported is meshed too, and the one whose worst quad is
  // better (higher scaled-Jacobian minimum) is kept; where the faired one does not cut the
  // instance into quad patches, the transported one. The report says which (transport.faired).
  QuadLayout faired_layout, plain_layout;
  InstanceQuads faired;
  try {
    faired = meshWith(mesh, family, name, false, embedded ? &faired_layout : nullptr, true);
  } catch (const LayoutError&) {
    return meshWith(mesh, family, name, distance, embedded, false);
  }
  // Where the map was affine along every arc the fairing moved none: the layout as transported
  // is the same one, and meshing it again would only double the time.
  if (faired.transport.moved == 0) {
    if (embedded) *embedded = std::move(faired_layout);
    if (distance) faired.distance = twoSidedDistance(faired.quads, mesh);
    return faired;
  }
  try {
    InstanceQuads plain = meshWith(mesh, family, name, false, embedded ? &plain_layout : nullptr, false);
    if (plain.quality.sj_min > faired.quality.sj_min) faired = std::move(plain), faired_layout = std::move(plain_layout);
  } catch (const LayoutError&) {
  }
  if (embedded) *embedded = std::move(faired_layout);
  if (distance) faired.distance = twoSidedDistance(faired.quads, mesh);
  return faired;
}

}  // namespace isoquad
