// Contact points after a motion: kinds, normals and de-duplication.
#include "backend_fixture.h"
#include "test_support.h"

namespace settle::test {
namespace {

class ContactPoints : public BackendTest {};

TEST_P(ContactPoints, CubeOnCubeFaceToFace) {
  // A small cube centred on a big one: its 4 bottom corners on the big top face; nothing else.
  const MeshId big = backend_->addMesh(makeBox({-0.5, -0.5, -1}, {0.5, 0.5, 0}));
  const MeshId small = backend_->addMesh(makeBox({-0.1, -0.1, 0}, {0.1, 0.1, 0.2}));
  const Contacts c = contacts(small, big, Pose::Identity());
  ASSERT_EQ(c.size(), 4u);
  for (const Contact& k : c) {
    EXPECT_EQ(k.kind, ContactKind::VertexFace);
    EXPECT_NEAR(k.normal.z(), 1.0, 1e-12);
    EXPECT_NEAR(std::abs(k.point.x()), 0.1, 1e-12);
  }
  // Lifted beyond the tolerance: none; within it: all four.
  EXPECT_TRUE(contacts(small, big, translation(0, 0, 3 * kTol)).empty());
  EXPECT_EQ(contacts(small, big, translation(0, 0, 0.5 * kTol)).size(), 4u);
}

TEST_P(ContactPoints, OverhangingCubeTouchesTheRimWithEdges) {
  // Shifted so that it overhangs a corner of the big box: two of its corners, two corners of the big box's rim
  // under its face (face_vertex), and its bottom edges crossing the rim (edge_edge).
  const MeshId big = backend_->addMesh(makeBox({-0.5, -0.5, -1}, {0.5, 0.5, 0}));
  const MeshId small = backend_->addMesh(makeBox({-0.1, -0.1, 0}, {0.1, 0.1, 0.2}));
  const Contacts c = contacts(small, big, translation(0.45, 0.45, 0) * rotation(0.3, {0, 0, 1}));
  int kinds[3] = {0, 0, 0};
  for (const Contact& k : c) {
    kinds[static_cast<int>(k.kind)]++;
    EXPECT_NEAR(k.point.z(), 0.0, 1e-9);
    EXPECT_GT(k.normal.z(), 0.5);
    EXPECT_LE(k.point.x(), 0.5 + 1e-9);
    EXPECT_LE(k.point.y(), 0.5 + 1e-9);
  }
  EXPECT_GE(kinds[0], 1);  // its corner(s) over the big top face
  EXPECT_EQ(kinds[1], 1);  // the big box's corner under its face
  EXPECT_EQ(kinds[2], 2);  // two bottom edges crossing the two rim edges
}

TEST_P(ContactPoints, VertexOnASharedEdgeIsReportedOnce) {
  // The plane's diagonal runs under the cube's corner at the origin when the cube is turned 45 degrees.
  const MeshId plane = backend_->addMesh(makePlane(1.0));
  Mesh tetra;
  tetra.vertices = {{0, 0, 0}, {0.1, 0, 0.1}, {0, 0.1, 0.1}, {-0.1, -0.1, 0.1}};
  tetra.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  finalizeMesh(tetra);
  const MeshId tip = backend_->addMesh(tetra);
  const Contacts c = contacts(tip, plane, Pose::Identity());
  ASSERT_EQ(c.size(), 1u);
  EXPECT_NEAR(c[0].point.norm(), 0.0, 1e-12);
  EXPECT_NEAR(c[0].normal.z(), 1.0, 1e-12);
}

SETTLE_BACKENDS(ContactPoints);

}  // namespace
}  // namespace settle::test
