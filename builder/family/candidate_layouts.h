#pragma once
// Candidate layouts (issue 16, item 2; docs/layout.md "Candidate layouts"): in every region of
// the reference where more than one construction applies (decompose.h RegionChoice), each is
// laid out, the whole layout embedded and meshed (trial_mesh.h), and the best trial mesh kept;
// with --layout auto the general construction is a candidate for the whole mesh too. The
// scores and the choice go to layout.json; the decomposition record holds the chosen schemes,
// so instances replay or transport the choice and nothing is chosen again on them.
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "decompose/decompose.h"
#include "family/trial_mesh.h"

namespace isoquad {

// One candidate's trial mesh, or why it has none.
struct CandidateScore {
  std::string construction;  // the scheme's name ("four-cuboid", "sectors", ...; "templates", "general")
  std::string failure;       // empty: scored
  double sj_min = 0, sj_mean = 0;
  size_t quads = 0, irregular_nodes = 0;
  // Distortion, recorded (not ranked): the quads' largest and mean |corner angle - 90| in degrees.
  double angle_dev_max = 0, angle_dev_mean = 0;
  double seconds = 0;  // layout + trial mesh
  bool meshed = false;  // a trial was made (false: chosen by rule or forced without scoring)
  bool ok() const { return failure.empty(); }
};

// The candidates of one region, in the order tried (the template's first).
struct RegionCandidates {
  std::string region;       // RegionChoice::key; "mesh" for --layout auto's whole-mesh choice
  std::string description;  // the region as messages name it
  std::vector<CandidateScore> candidates;
  std::string chosen;
  // "scored" (the best trial mesh), "forced" (the family config's), "rule" (scoring off: the
  // template's scheme, its fallback where it refuses).
  std::string how;
};

// True when trial a is better than trial b: a scored candidate beats a failed one; of two
// scored, the higher minimum scaled Jacobian wins unless the minima differ by less than
// kScaledJacobianTie, then the higher mean. Equal: false (the one tried first stays).
bool betterTrial(const CandidateScore& a, const CandidateScore& b);
// Minima closer than this are a tie: a quad's scaled Jacobian is the sine of its worst corner
// angle, and 0.01 is under 1 degree there for corners between 20 and 70 degrees (noise of the
// counts and the patch maps, not a better layout).
inline constexpr double kScaledJacobianTie = 0.01;

// The most combinations meshed one by one (each a whole trial mesh of the reference, about a
// second at 20k triangles): four regions with two candidates each.
inline constexpr size_t kExhaustiveTrials = 16;

struct CandidateRequest {
  std::string layout = "templates";  // templates, general or auto (LayoutRequest::layout)
  bool transport = false;            // instances get the layout by the transport (general needs it)
  bool score = true;                 // false: no trial meshes, the templates' rules choose
  TrialSizing sizing;
};

struct ChosenLayout {
  Result<LayoutCurves> curves;
  std::shared_ptr<EmbeddedLayout> embedded;  // the kept curves embedded, when a trial did it
  std::string construction = "templates";    // templates or general
  std::string note;                          // auto: why the general construction was taken
  std::vector<RegionCandidates> regions;
};

// The reference's layout curves, each region's construction chosen as above: every
// combination of the regions' candidates is meshed when there are at most kExhaustiveTrials
// and the template's layout exists (a region's construction sets the nodes on its loops, so
// two regions may work only together); else the regions are taken one at a time in the
// builder's order, the others at their current choice (one pass of coordinate descent:
// 1 + sum(n_i - 1) trial meshes). The options' region_constructions are the config's forced
// choices, never changed.
ChosenLayout chooseLayout(TriMesh& mesh, const DecomposeOptions& options, const CandidateRequest& request);

// layout.json's family.candidates; a file without it (written before candidates) reads as none.
nlohmann::json candidatesToJson(const std::vector<RegionCandidates>& regions);
Result<std::vector<RegionCandidates>> candidatesFromJson(const nlohmann::json& j, const std::string& source);
// One line per region for the CLI: "pant loops 0,1,3: hub-ring (scored; four-cuboid 0.41/0.93, ...)".
std::vector<std::string> candidateLines(const std::vector<RegionCandidates>& regions);

}  // namespace isoquad
