// isoquad inspect: checks, topology, sharp features and curvature of meshes or of a family.
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include "cli/args.h"
#include "cli/cad_options.h"
#include "cli/commands.h"
#include "decompose/feature_regions.h"
#include "decompose/loops.h"
#include "decompose/pants/pants_decomposition.h"
#include "family/family_check.h"
#include "mesh/inspect_mesh.h"
#include "mesh/mesh_error.h"
#include "mesh/topology.h"
#include "util/atomic_file.h"
#include "util/parameter_header.h"
#include "util/progress.h"

namespace isoquad::cli {
namespace {

void printChecks(const MeshSummary& s, FILE* out) {
  bool any = false;
  for (const auto& i : s.checks.issues) {
    std::fprintf(out, "  %-9s %s: %s%s%s\n", any ? "" : "checks", i.error ? "error" : "warning", i.what.c_str(),
                 i.example.empty() ? "" : ", e.g. ", i.example.c_str());
    any = true;
  }
  if (!any) std::fprintf(out, "  checks    ok\n");
  for (const auto& line : s.repairs.lines()) std::fprintf(out, "  repaired  %s\n", line.c_str());
}

void printSummary(const MeshSummary& s, FILE* out) {
  std::fprintf(out, "%s  (%s, %.3f s)\n", s.path.c_str(), s.read.format.c_str(), s.seconds);
  std::fprintf(out, "  read      %zu vertices in file, %zu merged, %zu unreferenced dropped\n",
               s.read.file_vertices, s.read.merged_vertices, s.read.unreferenced_vertices);
  printChecks(s, out);
  if (!s.analysed) {
    std::fprintf(out, "  (no topology: the defects above leave no valid mesh)\n");
    return;
  }
  const Topology& t = s.topology;
  std::fprintf(out, "  topology  V=%zu E=%zu F=%zu components=%d chi=%ld genus=%ld boundaries=%zu orientable=%s\n",
               t.vertices, t.edges, t.faces, t.components, t.euler, t.genus, t.boundaries.size(),
               t.orientable ? "yes" : "no");
  if (!t.boundaries.empty()) {
    std::fprintf(out, "  loops    ");
    for (const auto& b : t.boundaries) std::fprintf(out, " %zu edges/%.4g long", b.edges, b.length);
    std::fprintf(out, "\n");
  }
  if (s.read.cad) {
    const cad::CadSummary& c = *s.read.cad;
    std::fprintf(out, "  b-rep     %zu faces, %zu edges (", c.faces, c.edges);
    for (int k = 0; k < cad::kEdgeKinds; ++k)
      std::fprintf(out, "%s%zu %s", k ? ", " : "", c.edges_by_kind[size_t(k)], cad::edgeKindName(cad::EdgeKind(k)));
    std::fprintf(out, "), %zu vertices; %s%s; %zu feature edges\n", c.vertices,
                 c.solids ? "a solid" : "a shell", c.sewn ? " (sewn from loose faces)" : "", s.brep_feature_edges);
    std::fprintf(out, "  unit      %s (the file states %s%s)\n", c.unit.empty() ? "none" : c.unit.c_str(),
                 c.file_unit.empty() ? "no unit" : c.file_unit.c_str(),
                 c.scale != 1 ? (", coordinates scaled by " + std::to_string(c.scale)).c_str() : "");
    std::fprintf(out, "  triangles deflection %.4g, longest edge %.4g, read %.3f s, triangulated %.3f s\n", c.deflection,
                 c.max_edge, c.seconds_read, c.seconds_mesh);
  }
  const FeatureGraph& g = s.features;
  size_t closed = 0;
  for (const auto& c : g.curves) closed += c.closed;
  std::fprintf(out, "  features  %zu sharp edges, %zu boundary edges, %zu curves (%zu closed), %zu corners (%zu sharp turns)",
               g.sharp_edges, g.boundary_edges, g.curves.size(), closed, g.corners.size(), g.turn_corners);
  for (const auto& [d, n] : g.corner_degrees) std::fprintf(out, " %zux deg %d", n, d);
  std::fprintf(out, "\n");
  // The feature decision's notes (feature_decision.h): the first few, then how many more.
  auto lines = [&](const char* label, const std::vector<std::string>& v) {
    const size_t shown = std::min<size_t>(v.size(), 5);
    for (size_t i = 0; i < shown; ++i) std::fprintf(out, "  %-9s %s\n", label, v[i].c_str());
    if (v.size() > shown) std::fprintf(out, "  %-9s ... and %zu more (--json lists all)\n", label, v.size() - shown);
  };
  lines("note", g.notes);
  lines("dangling", g.dangling);
  if (s.curvature.fitted + s.curvature.failed)
    std::fprintf(out, "  curvature k1 in [%.4g, %.4g], k2 in [%.4g, %.4g], %zu vertices fitted, %zu failed\n",
                 s.curvature.k1_min, s.curvature.k1_max, s.curvature.k2_min, s.curvature.k2_max,
                 s.curvature.fitted, s.curvature.failed);
}

// Errors go to stderr whatever the output mode, each naming the file.
void printErrors(const MeshSummary& s, const std::string& prefix) {
  for (const auto& i : s.checks.issues)
    if (i.error)
      std::fprintf(stderr, "isoquad inspect: error: %s%s: %s%s%s\n", prefix.c_str(), s.path.c_str(), i.what.c_str(),
                   i.example.empty() ? "" : ", e.g. ", i.example.c_str());
}

int runFamily(const Args& args, const InspectOptions& options, bool json, bool quiet) {
  Progress progress = Progress::fromFlags(quiet, json);
  FamilyReport r = checkFamily(args.get("family"), options, progress);
  int bad = 0;
  for (const auto& p : r.table_problems)
    std::fprintf(stderr, "isoquad inspect: error: %s: %s\n", r.table.csv_path.c_str(), p.c_str());
  for (size_t k = 0; k < r.instances.size(); ++k) {
    const auto& i = r.instances[k];
    std::string who = "instance " + std::to_string(k + 1) + " (row " + std::to_string(i.instance.row) + ", " + i.instance.mesh_cell + "): ";
    if (!i.ok()) ++bad;
    if (!i.error.empty()) {
      std::fprintf(stderr, "isoquad inspect: error: %s%s\n", who.c_str(), i.error.c_str());
      continue;
    }
    printErrors(i.summary, who);
    for (const auto& d : i.differences)
      std::fprintf(stderr, "isoquad inspect: error: %s%s differs from the reference: %s\n", who.c_str(),
                   i.summary.path.c_str(), d.c_str());
  }
  if (json) {
    std::cout << toJson(r).dump(2) << "\n";
  } else if (!quiet) {
    std::printf("family %s: %zu instances, parameters:", r.table.csv_path.c_str(), r.instances.size());
    for (size_t k = 0; k < r.table.parameter_names.size(); ++k)
      std::printf(" %s", parameterHeader(r.table.parameter_names[k], r.table.parameter_units[k]).c_str());
    std::printf("\n%4s  %-28s %7s %7s %4s %3s %3s %7s %6s  %s\n", "row", "mesh", "V", "F", "chi", "g", "b", "corners",
                "curves", "status");
    for (const auto& i : r.instances) {
      const auto& s = i.summary;
      std::string status = !i.error.empty() ? "unreadable"
                           : !s.analysed    ? "invalid mesh"
                           : !s.ok()        ? "check errors"
                           : !i.differences.empty() ? "differs: " + i.differences.front()
                                                    : "ok";
      if (s.analysed)
        std::printf("%4zu  %-28s %7zu %7zu %4ld %3ld %3zu %7zu %6zu  %s\n", i.instance.row, i.instance.mesh_cell.c_str(),
                    s.topology.vertices, s.topology.faces, s.topology.euler, s.topology.genus,
                    s.topology.boundaries.size(), s.features.corners.size(), s.features.curves.size(), status.c_str());
      else
        std::printf("%4zu  %-28s %7s %7s %4s %3s %3s %7s %6s  %s\n", i.instance.row, i.instance.mesh_cell.c_str(), "-",
                    "-", "-", "-", "-", "-", "-", status.c_str());
    }
    if (bad == 0 && r.table_problems.empty())
      std::printf("consistent: every instance matches the reference %s\n",
                  r.table.instances[r.reference].mesh_cell.c_str());
    else if (bad == 0)
      std::printf("NOT consistent: the instances match the reference, the table has %zu problems (above)\n",
                  r.table_problems.size());
    else
      std::printf("NOT consistent: %d of %zu instances fail or differ from the reference\n", bad, r.instances.size());
  }
  return bad || !r.table_problems.empty() ? 1 : 0;
}


// --pants-out: a distinct colour per pant (golden-angle hues), grey outside every pant.
std::array<int, 3> pantColour(int k) {
  double h = std::fmod(k * 0.618033988749895, 1.0) * 6.0, x = 1.0 - std::abs(std::fmod(h, 2.0) - 1.0);
  double rgb[6][3] = {{1, x, 0}, {x, 1, 0}, {0, 1, x}, {0, x, 1}, {x, 0, 1}, {1, 0, x}};
  const double* c = rgb[int(h) % 6];
  return {int(40 + 200 * c[0]), int(40 + 200 * c[1]), int(40 + 200 * c[2])};
}

// ASCII PLY with per-face colours (no existing writer colours faces); pant[f] < 0: grey.
bool writePantsPly(const TriMesh& mesh, const std::vector<int>& pant, const std::string& path) try {
  AtomicFile file(path);
  std::ofstream out(file.temp());
  if (!out) return false;
  out << "ply\nformat ascii 1.0\nelement vertex " << mesh.n_vertices()
      << "\nproperty double x\nproperty double y\nproperty double z\nelement face " << mesh.n_faces()
      << "\nproperty list uchar int vertex_indices\nproperty uchar red\nproperty uchar green\nproperty uchar blue\n"
         "end_header\n";
  out.precision(17);
  for (auto v : mesh.vertices()) {
    const Vec3& p = mesh.point(v);
    out << p[0] << " " << p[1] << " " << p[2] << "\n";
  }
  for (auto f : mesh.faces()) {
    out << 3;
    for (auto v : mesh.fv_range(f)) out << " " << v.idx();
    std::array<int, 3> c = pant[f.idx()] < 0 ? std::array<int, 3>{160, 160, 160} : pantColour(pant[f.idx()]);
    out << " " << c[0] << " " << c[1] << " " << c[2] << "\n";
  }
  out.close();
  if (!out) return false;
  file.commit();
  return true;
} catch (const std::exception&) {
  return false;
}

// One surface to decompose: the whole mesh or a feature region, keyed across instances by the
// reference ids of the loops around it ("whole" for the whole mesh).
struct PantsPiece {
  std::string key, what;
  const TriMesh* surface = nullptr;
  std::vector<int> to_input;  // surface face -> input face
};

struct PantsInput {
  LoadedMesh loaded;
  std::vector<MeshLoop> loops;  // matched to the reference's order when there is one
  FeatureRegions regions;
  std::vector<PantsPiece> pieces;
};

// Reads `file` and lists its pieces with >= 3 loops; loops are matched to `ref` when given.
std::string pantsPieces(const std::string& file, const InspectOptions& options, const std::vector<MeshLoop>* ref,
                        PantsInput& in) {
  LoadOptions lo = options.load;
  lo.self_intersections = false;
  in.loaded = loadMesh(file, lo);
  if (!in.loaded.mesh) return "no valid triangle mesh";
  TriMesh& mesh = *in.loaded.mesh;
  Topology t = computeTopology(mesh);
  if (t.genus == 0 && t.components == 1 && t.boundaries.size() >= 3) {
    PantsPiece p{"whole", "whole surface", &mesh, std::vector<int>(mesh.n_faces())};
    for (size_t f = 0; f < p.to_input.size(); ++f) p.to_input[f] = int(f);
    in.pieces.push_back(std::move(p));
    return "";
  }
  FeatureGraph fg = detectSharpFeatures(mesh, options.features);
  auto loops = meshLoops(mesh, fg);
  if (!loops) return loops.error;
  in.loops = std::move(loops.value);
  if (ref) {
    // Not matchLoops (nearest centroid only): a casting's rim and bore circles share their
    // centroid, so the size (length / 2 pi) is part of the distance, as in replayPants.
    if (in.loops.size() != ref->size())
      return std::to_string(in.loops.size()) + " loops, the reference has " + std::to_string(ref->size());
    std::vector<MeshLoop> ordered(ref->size());
    std::vector<int> taken(in.loops.size(), -1);
    for (size_t r = 0; r < ref->size(); ++r) {
      double best = 1e300;
      int bi = -1;
      for (size_t i = 0; i < in.loops.size(); ++i) {
        if (in.loops[i].sharp != (*ref)[r].sharp) continue;
        double d = (in.loops[i].centroid - (*ref)[r].centroid).norm() +
                   std::abs(in.loops[i].length - (*ref)[r].length) / (2 * M_PI);
        if (d < best) best = d, bi = int(i);
      }
      if (bi < 0 || taken[bi] >= 0)
        return "cannot match loop " + std::to_string(r) + " of the reference to one of this mesh's loops";
      taken[bi] = int(r);
      ordered[r] = in.loops[bi];
    }
    in.loops = std::move(ordered);
  }
  std::vector<SurfaceCurve> sharp;
  for (const auto& l : in.loops)
    if (l.sharp) sharp.push_back(loopCurve(l));
  auto regions = featureRegions(mesh, in.loops, sharp);
  if (!regions) return regions.error;
  in.regions = std::move(regions.value);
  auto names = describeRegions(in.regions, in.loops);
  for (size_t k = 0; k < in.regions.regions.size(); ++k) {
    const Region& g = in.regions.regions[k];
    if (!g.kind.is(RegionClass::Pant) && !g.kind.is(RegionClass::LoopsN)) continue;
    const Patch& P = in.regions.cut.patches[g.patch];
    PantsPiece p{"", names[k], &P.mesh, std::vector<int>(P.mesh.n_faces())};
    std::vector<int> ids;
    for (const RegionLoop& l : g.loops) ids.push_back(l.mesh_loop);
    std::sort(ids.begin(), ids.end());
    for (int i : ids) p.key += std::to_string(i) + ",";
    for (size_t f = 0; f < p.to_input.size(); ++f) p.to_input[f] = in.regions.cut.refined.face_origin[P.face_refined[f]];
    in.pieces.push_back(std::move(p));
  }
  if (in.pieces.empty())
    return "neither a genus-0 surface with >= 3 boundaries nor any feature region with >= 3 loops (" +
           std::to_string(t.boundaries.size()) + " boundaries, genus " + std::to_string(t.genus) + ")";
  return "";
}

// Pants of the whole mesh (genus 0, >= 3 boundaries) or of each region of >= 3 loops between
// its closed sharp curves, chosen on `file`, or on `reference` and replayed on `file`; writes
// `out`. Returns 0, or 1 after printing the error.
int inspectPants(const std::string& file, const InspectOptions& options, const std::string& criterion_name,
                 const std::string& reference, const std::string& out, bool quiet) {
  auto fail = [&](const std::string& where, const std::string& why) {
    std::fprintf(stderr, "isoquad inspect: error: %s: --pants-out: %s\n", where.c_str(), why.c_str());
    return 1;
  };
  PantsCriterion criterion;
  if (!parseCriterion(criterion_name, criterion)) return fail(file, "unknown --pants-criterion '" + criterion_name + "'");
  std::map<std::string, PantsRecord> records;
  PantsInput ref;
  if (!reference.empty()) {
    if (auto e = pantsPieces(reference, options, nullptr, ref); !e.empty()) return fail(reference, e);
    for (const PantsPiece& p : ref.pieces) {
      auto d = decomposePants(*p.surface, criterion);
      if (!d) return fail(reference, p.what + ": " + d.error);
      records[p.key] = d.value.record;
    }
  }
  PantsInput in;
  if (auto e = pantsPieces(file, options, reference.empty() ? nullptr : &ref.loops, in); !e.empty())
    return fail(file, e);
  std::vector<int> pant(in.loaded.mesh->n_faces(), -1);
  int next = 0;
  for (const PantsPiece& p : in.pieces) {
    auto t0 = std::chrono::steady_clock::now();
    Result<PantsDecomposition> d;
    if (reference.empty()) {
      d = decomposePants(*p.surface, criterion);
    } else {
      auto r = records.find(p.key);
      if (r == records.end()) return fail(file, p.what + ": the reference has no such region");
      d = replayPants(*p.surface, r->second, p.what);
    }
    double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (!d) return fail(file, d.error);
    const PantsDecomposition& r = d.value;
    for (const Patch& P : r.cut.patches) {
      for (int f : P.face_refined) pant[p.to_input[r.cut.refined.face_origin[f]]] = next;
      ++next;
    }
    if (quiet) continue;
    std::printf("  pants     %s: %zu pants (each genus 0, 3 boundaries), %s in %.2f s%s%s; steps:", p.what.c_str(),
                r.cut.patches.size(), reference.empty() ? "chosen" : "replayed", s,
                r.subdivisions ? (", on the " + std::to_string(r.subdivisions) + "x subdivision").c_str() : "",
                r.kept_off_boundaries ? ", cycles kept off the boundaries" : "");
    for (size_t k = 0; k < r.record.steps.size(); ++k)
      std::printf(" {%d,%d}->%d (%.4g long)", r.record.steps[k].a, r.record.steps[k].b, r.record.steps[k].cycle,
                  r.cycle_lengths[k]);
    std::printf("\n");
  }
  if (!writePantsPly(*in.loaded.mesh, pant, out)) return fail(file, "cannot write " + out);
  if (!quiet) std::printf("  pants     %d pants written to %s\n", next, out.c_str());
  return 0;
}
}  // namespace

int runInspect(int argc, char** argv) {
  Args args("inspect", "[options] FILE... | --family params.csv",
            "Read meshes (STL, OBJ, PLY, OFF, glTF/GLB, or CAD files: STEP, IGES, BREP), check them (truncation, NaN/Inf, zero-area and\n"
            "duplicate faces, duplicate vertices, non-manifold edges and vertices, orientation,\n"
            "components, self-intersections) and report topology (V, E, F, components, boundary loops,\n"
            "chi, genus, orientability), the sharp-feature graph and principal curvatures. CAD files are\n"
            "triangulated and their sharp features are the B-Rep's crease edges (docs/step.md).\n"
            "With --family, check that every instance of params.csv has the reference's topology and\n"
            "feature-graph structure. Exit 0 if all is well, 1 on bad input data, 2 on a bad command line.\n"
            "Polygons with more than 3 corners are triangulated (fan) and reported, or refused with --strict.");
  args.positional("FILE...", "meshes to inspect", 0, -1);
  args.option("family", "CSV", "inspect a family: params.csv with header mesh,<p1>,... (paths relative to it)");
  args.flag("json", "print JSON (schema in docs/inspect.md) instead of the table; progress as JSON lines on stderr");
  args.flag("quiet", "no table and no progress; errors still go to stderr");
  args.option("angle", "DEG", "dihedral angle above which a curve is sharp (docs/features.md)", "35");
  args.option("band", "DEG", "hysteresis half-width round --angle: with --family, an instance's curve within it takes\n"
              "the reference's decision; an open curve ending inside a face within it or below is dropped", "10");
  args.option("dangling-length", "FRAC", "an open curve ending inside a face shorter than FRAC of the diagonal is dropped", "0.02");
  args.option("match-distance", "FRAC", "with --family: an instance's curve is the reference's when it lies within FRAC of\n"
              "the reference's diagonal of it (after the bounding-box map)", "0.05");
  args.option("corner-angle", "DEG", "turn angle along a feature curve above which a vertex is a corner", "45");
  args.option("merge-tolerance", "DIST", "also merge vertices closer than DIST (mesh formats); reports how many");
  addCadOptions(args, "CAD input: convert coordinates to mm, m or in (default: the file's unit; mesh files state none)");
  args.flag("repair", "merge duplicate vertices, drop duplicate/degenerate faces, fix orientation; says what changed");
  args.option("output", "OUT", "with --repair and one FILE: write the repaired mesh to OUT (.stl .obj .off .ply)");
  args.option("component", "WHICH", "of a mesh with several connected components, inspect this one: largest or N\n"
              "(the N-th largest by area; default: report the components as an error)");
  args.flag("strict", "refuse non-triangle faces instead of triangulating them");
  args.flag("no-self-intersections", "skip the self-intersection check (the slowest check)");
  args.flag("no-curvature", "skip the principal curvature fit");
  args.option("pants-out", "PLY", "with one FILE: pants decomposition (whole genus-0 surface with >= 3 boundaries, or\n"
              "each feature region with >= 3 loops) as a PLY with one face colour per pant");
  args.option("pants-criterion", "NAME", "how cycles are chosen: length (shortest), balance (even pant areas), curvature (least turning) or symmetry (mapped onto itself by the mirror planes)", "length");
  args.option("pants-reference", "MESH", "with --pants-out: make the choices on MESH and replay them on FILE");
  std::string error;
  if (int code = args.parseOrExit(argc, argv); code >= 0) return code;
  InspectOptions options;
  double angle = 0, corner = 0, tol = 0;
  if (!args.getDouble("angle", angle, error) || !args.getDouble("corner-angle", corner, error) ||
      (args.has("merge-tolerance") && !args.getDouble("merge-tolerance", tol, error))) {
    std::fprintf(stderr, "isoquad inspect: %s\n", error.c_str());
    return 2;
  }
  if (!readCadOptions(args, options.load.read.cad, error)) {
    std::fprintf(stderr, "isoquad inspect: %s\n", error.c_str());
    return 2;
  }
  double band = 0, dangling = 0, match = 0;
  if (!args.getDouble("band", band, error) || !args.getDouble("dangling-length", dangling, error) ||
      !args.getDouble("match-distance", match, error)) {
    std::fprintf(stderr, "isoquad inspect: %s\n", error.c_str());
    return 2;
  }
  if (angle <= 0 || angle >= 180 || corner <= 0 || corner >= 180 || tol < 0) {
    std::fprintf(stderr, "isoquad inspect: --angle and --corner-angle must be in (0, 180), --merge-tolerance >= 0\n");
    return 2;
  }
  if (!(band >= 0) || !(dangling >= 0) || !(match > 0)) {
    std::fprintf(stderr, "isoquad inspect: --band and --dangling-length must be >= 0, --match-distance > 0\n");
    return 2;
  }
  options.features.sharp_band_deg = band;
  options.features.dangling_min_length = dangling;
  options.features.match_distance = match;
  const auto& files = args.positionals();
  const bool family = args.has("family");
  if (family == !files.empty()) {
    std::fprintf(stderr, "isoquad inspect: give either FILE... or --family params.csv (see 'isoquad inspect --help')\n");
    return 2;
  }
  if (args.has("output") && (!args.has("repair") || files.size() != 1)) {
    std::fprintf(stderr, "isoquad inspect: --output needs --repair and exactly one FILE\n");
    return 2;
  }
  if (args.has("pants-out") && files.size() != 1) {
    std::fprintf(stderr, "isoquad inspect: --pants-out needs exactly one FILE\n");
    return 2;
  }
  options.features.sharp_angle_deg = angle;
  options.features.corner_turn_deg = corner;
  options.load.read.merge_tolerance = tol;
  options.load.repair = args.has("repair");
  options.load.strict = args.has("strict");
  if (args.has("component") && !parseComponentChoice(args.get("component"), options.load.component, error)) {
    std::fprintf(stderr, "isoquad inspect: %s\n", error.c_str());
    return 2;
  }
  options.load.self_intersections = !args.has("no-self-intersections");
  options.curvature = !args.has("no-curvature");
  options.repaired_out = args.get("output");
  const bool json = args.has("json"), quiet = args.has("quiet");

  if (family) {
    try {
      return runFamily(args, options, json, quiet);
    } catch (const MeshError& e) {
      std::fprintf(stderr, "isoquad inspect: error: %s\n", e.what());
      return 1;
    }
  }
  Progress progress = Progress::fromFlags(quiet, json);
  int status = 0;
  nlohmann::json all = nlohmann::json::array();
  for (size_t k = 0; k < files.size(); ++k) {
    progress.report("inspect", k + 1, files.size(), files[k]);
    try {
      MeshSummary s = inspectMesh(files[k], options);
      if (!s.ok()) status = 1;
      printErrors(s, "");
      if (json) all.push_back(toJson(s));
      else if (!quiet) printSummary(s, stdout);
      if (!options.repaired_out.empty() && !quiet)
        std::fprintf(stderr, "isoquad inspect: wrote the repaired mesh to %s\n", options.repaired_out.c_str());
    } catch (const MeshError& e) {
      status = 1;
      std::fprintf(stderr, "isoquad inspect: error: %s\n", e.what());
      if (json) all.push_back({{"file", files[k]}, {"ok", false}, {"error", e.what()}});
    }
  }
  if (files.size() > 1) progress.done("inspect", std::to_string(files.size()) + " files");
  if (args.has("pants-out") && status == 0) {
    try {
      status = inspectPants(files[0], options, args.get("pants-criterion"), args.get("pants-reference"),
                            args.get("pants-out"), quiet || json);
    } catch (const MeshError& e) {
      std::fprintf(stderr, "isoquad inspect: error: %s\n", e.what());
      status = 1;
    }
  }
  if (json) std::cout << nlohmann::json{{"meshes", all}}.dump(2) << "\n";
  return status;
}

}  // namespace isoquad::cli
