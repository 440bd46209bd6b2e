#pragma once
// Quads carried by the map (`--param carried`; design brief decision 8, "analogy by the map"):
// the reference is meshed once with its own layout and patch maps, each of its quad vertices
// placed on the reference surface, and an instance's quads are those points' images through
// the transport's region-wise map (transport.h, transportPoints). Vertex i of every instance is
// then the image of one reference point, so analogy is the map's alone (a region that does not
// change keeps its vertices where the map keeps it), where patch maps re-spread each patch's
// grid over the instance's patch (its vertices slide when the patch's far end moves).
// Connectivity is the reference's by construction. Needs the transport.
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "quads/quad_mesh.h"
#include "surface/surface_point.h"

namespace isoquad {

struct FamilyLayout;
struct TransportReport;

struct ReferenceQuads {
  QuadMesh quads;                // the reference's, by its patch maps
  std::vector<SurfacePoint> at;  // per vertex, its place on the family's reference mesh
};

// Made on first use and shared by the copies of one family layout (a build meshes its
// instances on several threads).
struct ReferenceQuadsOnce {
  std::once_flag once;
  std::shared_ptr<const ReferenceQuads> quads;
  std::string error;
};

// Returns the family's reference quads (made once); throws LayoutError when the family has no
// transport or the reference cannot be meshed.
const ReferenceQuads& referenceQuads(const FamilyLayout& family);

// Returns the reference's quads carried onto `instance`; throws LayoutError naming `name` and
// the point when the map gives one no image.
QuadMesh carriedQuads(const FamilyLayout& family, TriMesh& instance, const std::string& name, TransportReport* report);

}  // namespace isoquad
