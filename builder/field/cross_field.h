#pragma once
// A 4-symmetry direction field (cross field) on a triangle mesh: aligned to its sharp features
// and boundary (hard constraints), singular exactly at prescribed vertices with prescribed
// indices, otherwise as smooth as those allow. Method: a trivial connection (Crane, Desbrun,
// Schröder 2010, "Trivial connections on discrete surfaces") -- the least-norm adjustment of
// the Levi-Civita connection whose holonomy round every vertex is the prescribed index and
// which carries each feature face's direction to the next one's -- then the field is its
// parallel transport. README.md says why this method and how each step is done.
//
// Representation (what an aligned global parameterization consumes):
//  - direction[f]: a unit vector in face f's plane; the cross is {u, n x u, -u, -n x u} with
//    n the face's unit normal (counter-clockwise seen from outside). Feature faces: u is along
//    the face's constraint edge (its longest feature edge).
//  - per edge e, with h0 = mesh.halfedge_handle(e, 0), B = face(h0), A = face(opposite(h0)):
//      u_B = Rot_B(matching[e] * 90deg + rotation[e]) (T_AB u_A)
//    T_AB unfolds A's plane onto B's about e (Levi-Civita transport across the edge), Rot_B
//    rotates counter-clockwise about B's normal. matching[e] in 0..3 is the period jump,
//    rotation[e] the field's turn across e relative to transport (radians; smoothness energy =
//    sum of weight * rotation^2). Off features, rotation is the trivial connection's
//    adjustment, so the matchings carry exactly the prescribed indices even where the field
//    must turn 45deg or more across an edge (a cone on a vertex with few edges); on feature
//    edges it is the nearest-quarter remainder. Boundary edges: matching -1, rotation 0.
//  - singularity index of a vertex (quarter turns): interior, (angle defect + sum of the
//    rotations crossed counter-clockwise round it) / 90deg; boundary, 2 - the quarter turns the
//    field makes through its corner. A regular quad-mesh vertex of valence k has index 4 - k
//    (interior) or 3 - k (boundary, counting its two boundary edges).
#include <string>
#include <vector>

#include "mesh/tri_mesh.h"
#include "surface/result.h"

namespace isoquad {

struct PrescribedSingularity {
  int vertex = -1;
  int index4 = 0;  // index in quarter turns: +1 for a valence-3 interior node, -1 for valence 5
};

// index4 of the quad-mesh vertex a layout node of `valence` arcs becomes.
inline int singularityIndexOfValence(int valence, bool on_boundary) {
  return (on_boundary ? 3 : 4) - valence;
}

// The quarter turns the field makes through one sector of a feature or boundary vertex (the
// fan of faces between two consecutive feature edges): the number of quads meant to meet
// there. Entries naming the same sector add up (one per quad corner, say); sectors not named
// take their angle's nearest count (90deg per quarter).
struct PrescribedCorner {
  int vertex = -1;
  int face = -1;      // any face of the sector, incident to `vertex`
  int quarters = 0;
};

struct CrossFieldInput {
  std::vector<char> feature_edge;  // per edge, 1 = sharp feature; empty = none (boundary edges always count)
  // At most one per vertex. On a feature vertex the index is reached by changing its sectors'
  // counts, each quarter where it costs the least angle (for a node on a straight feature the
  // side is then arbitrary: name it with `corners` instead).
  std::vector<PrescribedSingularity> singularities;
  std::vector<PrescribedCorner> corners;  // not on a vertex that also has a singularity
};

struct CrossFieldOptions {
  // Regions that no feature orients (a closed smooth surface, or one cut off by no feature)
  // keep one free rotation; it is set to best match the principal curvature directions where
  // those are reliable: at a vertex whose anisotropy |k1 - k2| is above `reliable_contrast`
  // times its RMS variation over the vertex's one-ring (the jet fit's noise) and above
  // `min_anisotropy` per mean edge length (the two principal normal turns over one edge
  // differ by more than that many radians).
  bool align_curvature = true;
  double reliable_contrast = 3.0;
  double min_anisotropy = 1e-3;
  // Global consistency rounds (one holonomy row per region and round: 2g + b - 1 per region).
  int max_rounds = 200;
};

enum class SingularityKind { Prescribed, FeatureCorner, Unexpected };

struct Singularity {
  int vertex = -1;
  int index4 = 0;     // the field's index (quarter turns)
  int expected4 = 0;  // prescribed, or the feature/boundary corner's own (0 elsewhere)
  SingularityKind kind = SingularityKind::Unexpected;  // Unexpected when index4 != expected4
};

struct CrossFieldReport {
  size_t regions = 0;              // face regions between features
  size_t free_regions = 0;         // regions no feature orients
  size_t curvature_faces = 0;      // faces of free regions with a reliable curvature direction
  size_t global_rows = 0;          // holonomy rows added for cycles and feature-to-feature paths
  int rounds = 0;
  double energy = 0;               // sum over edges of weight * rotation^2 (weight |e| / |dual e|)
  double max_rotation = 0;         // max |rotation[e]| over non-feature interior edges (rad)
  double alignment_max = 0;        // max angle between a feature edge and its faces' crosses (rad)
  double constraint_alignment_max = 0;  // the same over constraint edges only (0 up to rounding)
  std::vector<Singularity> singularities;  // every vertex of non-zero index or unexpected index
  size_t unexpected = 0;           // singularities of kind Unexpected
  // Read by nearest quarter turns (rotation wrapped to +-45deg, as a viewer or a field
  // without matchings would), the field shows an index other than expected at these vertices:
  // next to a cone its edges cannot resolve (|rotation| >= 45deg somewhere, counted here).
  std::vector<int> seen_elsewhere;
  size_t ambiguous_edges = 0;
};

struct CrossField {
  std::vector<Vec3> direction;     // per face, see above
  std::vector<int> matching;       // per edge
  std::vector<double> rotation;    // per edge
  std::vector<int> constraint_edge;  // per face: its aligned feature edge, -1 for free faces
  CrossFieldReport report;
};

// The cross field of `mesh` (a manifold, oriented triangle mesh). Errors: feature_edge of the
// wrong size, a prescribed vertex out of range or repeated, a prescription the topology
// refuses (per region between features, the indices and the corner indices of its features
// and boundary must sum to its Euler characteristic: the message names the region and the
// sums), a prescribed corner index a one-triangle corner cannot take, a singular solve.
Result<CrossField> computeCrossField(const TriMesh& mesh, const CrossFieldInput& input,
                                     const CrossFieldOptions& options = {});

// Per edge 1 for every edge marked by detectSharpFeatures (mesh/sharp_features.h), else 0.
std::vector<char> sharpFeatureEdges(const TriMesh& mesh);

}  // namespace isoquad
