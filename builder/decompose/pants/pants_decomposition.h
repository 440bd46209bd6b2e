#pragma once
// Geometry-aware pants decomposition of a genus-0 surface with n >= 3 boundary loops (paper,
// Algorithms 1-3): repeatedly cut off the pant bounded by two boundaries w_i, w_j and a cycle
// w_ij homotopic to w_i o w_j, chosen over all pairs by a global criterion, until three
// boundaries remain. Result: n - 2 pants, each checked to be genus 0 with 3 boundaries.
//
// Curves are edge paths (Dijkstra on edges, a first version of the paper's exact shortest
// paths), on the input or, when it is too coarse for a cycle to pass between two boundaries,
// on its midpoint subdivision (up to twice; the surface is unchanged, so the cycles map back
// onto the input as points on its edges and faces). Shortest edge cycles hug the boundaries at
// one edge and may leave a later step no room: each level is retried with cycles kept off
// boundary-adjacent vertices (a deviation from "shortest", reported). Algorithm 3's cycles cross faces (partial
// line inverse mapping) and are returned as general surface curves.
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "mesh/tri_mesh.h"
#include "surface/cut.h"
#include "surface/result.h"
#include "surface/surface_point.h"

namespace isoquad {

// How the cycle w_ij is chosen, among the candidates of one pair and across pairs.
enum class PantsCriterion {
  Length,   // the shortest cycle
  Balance,  // the pant whose area is nearest to (area left) / (pants left): even-sized pants
  // The least curved cycle as a space curve (total turning, pants_criteria.h): planar, convex
  // sections win, whatever their length.
  Curvature,
  // The cycle the surface's mirror planes map closest onto itself (summed over the planes,
  // pants_criteria.h); error when the surface has no mirror plane.
  Symmetry,
};

struct PantsStep {
  int a = -1, b = -1;  // boundary ids cut off together (ids: input loops 0..n-1, then cycles n, n+1, ...)
  int cycle = -1;      // id of the new boundary w_ab
  bool forced = false; // the cycle passes through given feature points (Algorithm 3)
};

// A step made first, in the given order: boundaries a and b (ids as in PantsStep) cut off by
// the Algorithm 3 cycle through the input vertices `vertices`.
struct ForcedCycle {
  int a = -1, b = -1;
  std::vector<int> vertices;
};

// The choices made on the reference, to replay on other instances of a family.
struct PantsRecord {
  PantsCriterion criterion = PantsCriterion::Length;
  std::vector<Vec3> centroids;  // reference boundary loop i's centroid (length-weighted)
  std::vector<double> lengths;  // and its length
  std::vector<PantsStep> steps;
};

struct PantsDecomposition {
  std::vector<std::vector<int>> boundaries;  // input boundary loop i (vertex loop), matched to the record on replay
  std::vector<SurfaceCurve> cycles;          // cycle of step k (id n + k) on the input mesh
  std::vector<double> cycle_lengths;
  CutMesh cut;                               // the input cut along all cycles: one patch per pant
  std::vector<std::vector<int>> pant_loops;  // per patch: the 3 boundary ids around it
  PantsRecord record;
  int subdivisions = 0;                      // midpoint subdivisions the input needed (coarse meshes)
  bool kept_off_boundaries = false;          // shortest cycles left no room: cycles avoid boundary-adjacent vertices
};

// Returns the decomposition of a connected genus-0 mesh with >= 3 boundary loops, each step's
// pair chosen by `criterion`; error if the mesh has the wrong topology or a cycle cannot be traced.
// `forced` steps come first (paper Fig. 5: a decomposition guided by feature points).
Result<PantsDecomposition> decomposePants(const TriMesh& mesh, PantsCriterion criterion = PantsCriterion::Length,
                                          const std::vector<ForcedCycle>& forced = {});
// Returns the decomposition of an instance making the record's choices (boundaries matched by
// nearest centroid and length; forced steps through `forced_points`, the instance's input
// vertices for each forced step in order); error naming `instance` when it cannot follow.
// `boundary_ids` (optional): per loop of boundary_loops(mesh), its record id, instead of the
// matching (the two sides of a cut handle loop have the same centroid and length).
Result<PantsDecomposition> replayPants(const TriMesh& mesh, const PantsRecord& record, const std::string& instance,
                                       const std::vector<std::vector<int>>& forced_points = {},
                                       const std::vector<int>& boundary_ids = {});

// Algorithm 2: returns a simple cycle homotopic to w_i o w_j (i, j index boundary_loops(mesh))
// on a genus-0 mesh: the best, by `criterion`, of the shortest edge paths that close across
// the slicing path gamma at each of its interior points.
Result<SurfaceCurve> homotopicCycle(const TriMesh& mesh, int i, int j, PantsCriterion criterion = PantsCriterion::Length);
// Algorithm 3: returns a cycle homotopic to w_i o w_j through the given interior vertices (in
// the order of the square map's v), built by partial line inverse mapping in the square map of
// the sliced cylinder; error if a point lies on the slicing paths.
Result<SurfaceCurve> featureCycle(const TriMesh& mesh, int i, int j, const std::vector<int>& feature_vertices);

// Returns the record as JSON: {"criterion", "boundaries": [{"centroid", "length"}], "steps": [[a, b, cycle, forced]]}.
nlohmann::json pantsRecordToJson(const PantsRecord& r);
// Returns the record read from JSON; error naming `source` on a missing field or inconsistent steps.
Result<PantsRecord> pantsRecordFromJson(const nlohmann::json& j, const std::string& source);

// Returns the name of a criterion ("length", "balance", "curvature", "symmetry").
std::string criterionName(PantsCriterion c);
// Returns the criterion named `name`, or false if there is none.
bool parseCriterion(const std::string& name, PantsCriterion& out);

}  // namespace isoquad
