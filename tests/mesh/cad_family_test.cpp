// CAD families through the family stages (layout on the reference, instances meshed with it):
// the features come from the B-Rep, so instances triangulated at other deflections and sizes,
// or read from IGES instead of STEP, take the reference's layout with one connectivity.
#include <gtest/gtest.h>

#include "cad_fixtures.h"
#include "family/build_instance.h"

using namespace isoquad;
using namespace cad_fixtures;

namespace {

ReadOptions cadRead(double deflection, double max_edge) {
  ReadOptions r;
  r.cad.deflection = deflection;
  r.cad.max_edge = max_edge;
  return r;
}

}  // namespace

TEST(CadFamily, InstancesAtOtherDeflectionsAndFromIgesShareTheLayout) {
  // Reference: a box with one side arched, coarse; instances: a longer one triangulated finer
  // (other points, other triangle count), and a taller one read from IGES.
  TriMesh ref = readInstanceMesh(archedBoxStep("family_ref.step", 20, 20, 10), {}, cadRead(3e-3, 0.08));
  LayoutRequest request;
  request.edge_length = 2.0;  // mm: a few hundred quads
  const FamilyLayout family = layoutReference(ref, request, "reference");
  const InstanceQuads q0 = meshInstance(ref, family, "reference", false);
  ASSERT_GT(q0.quads.quads.size(), 100u);

  TriMesh fine = readInstanceMesh(archedBoxStep("family_fine.step", 20, 24, 10), {}, cadRead(3e-4, 0.03));
  TriMesh iges = readInstanceMesh(archedBoxIges("family_iges.igs", 20, 20, 13), {}, cadRead(1e-3, 0.05));
  EXPECT_GT(fine.n_faces(), 3 * ref.n_faces());
  for (TriMesh* m : {&fine, &iges}) {
    const InstanceQuads q = meshInstance(*m, family, "instance", false);
    EXPECT_EQ(q.quads.positions.size(), q0.quads.positions.size());
    EXPECT_EQ(q.quads.quads, q0.quads.quads);
    EXPECT_EQ(q.quality.inverted, 0u);
  }
}
