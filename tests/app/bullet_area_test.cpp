// The judge's area shape (physics/bullet_area.h): which triangles become tetrahedra, the normals its contacts may
// take, and what that changes: a can resting on a facet across two thin rods stays in Bullet.
#include "physics/bullet_area.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "physics/bullet_check.h"
#include "settle/shapes.h"
#include "test_support.h"

namespace settle::physics {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

btVector3 bt(const Vec3& v) { return btVector3(btScalar(v.x()), btScalar(v.y()), btScalar(v.z())); }

// The shape is built in Bullet's world, kWorldScale times the scene (bullet_shapes.h): meshes and points in metres
// go in through these.
constexpr double kS = kWorldScale;
AreaShape areaShape(const Mesh& metres, bool pieces = true) {
  return AreaShape(scaledMesh(metres, kS), 0.0001 * kS, 0.004 * kS, pieces);
}
btVector3 at(double x, double y, double z) { return btVector3(btScalar(x * kS), btScalar(y * kS), btScalar(z * kS)); }

/// The index of a triangle of `mesh` whose normal is `normal` and whose centroid is nearest `near`.
int faceTowards(const Mesh& mesh, const Vec3& normal, const Vec3& near) {
  int best = -1;
  double distance = 1e300;
  for (size_t f = 0; f < mesh.triangles.size(); ++f) {
    if (mesh.face_normals[f].dot(normal) < 0.999) continue;
    const auto& t = mesh.triangles[f];
    const Vec3 c = (mesh.vertices[t[0]] + mesh.vertices[t[1]] + mesh.vertices[t[2]]) / 3;
    if ((c - near).norm() < distance) distance = (c - near).norm(), best = int(f);
  }
  return best;
}

TEST(AreaShape, ClosedSolidsBecomePiecesOpenSheetsStayAMesh) {
  const Mesh box = makeBox(Vec3(-0.1, -0.1, -0.02), Vec3(0.1, 0.1, 0));
  const AreaShape solid = areaShape(box);
  EXPECT_EQ(solid.meshTriangles(), 0u);
  // every triangle split to edges of 2 cm at most: the 20 cm faces into many pieces
  EXPECT_GT(solid.pieceCount(), 100u);

  const AreaShape sheet = areaShape(makePlane(0.1));  // no inside: nothing to sink a piece into
  EXPECT_EQ(sheet.pieceCount(), 0u);
  EXPECT_EQ(sheet.meshTriangles(), makePlane(0.1).triangles.size());

  const AreaShape as_mesh = areaShape(box, /*pieces=*/false);
  EXPECT_EQ(as_mesh.pieceCount(), 0u);
  EXPECT_EQ(as_mesh.meshTriangles(), box.triangles.size());

  // a box and a sheet together: each part as it should be
  const AreaShape both = areaShape(test::merged({box, makePlane(0.1, 0.05)}));
  EXPECT_GT(both.pieceCount(), 100u);
  EXPECT_EQ(both.meshTriangles(), makePlane(0.1).triangles.size());
}

TEST(AreaShape, ContactNormalsAreTheSurfacesNotThePiecesInnerFaces) {
  const Mesh box = makeBox(Vec3(-0.1, -0.1, -0.02), Vec3(0.1, 0.1, 0));
  const AreaShape area = areaShape(box);
  const int top = faceTowards(box, Vec3::UnitZ(), Vec3(0.05, 0, 0));
  ASSERT_GE(top, 0);
  // in the middle of the top face, any normal Bullet found (a piece's inner face leans 30-70 degrees) is the face's
  for (const Vec3& found : {Vec3(0.6, 0, 0.8), Vec3(-0.5, 0.5, -0.7), Vec3(0, 0, 1)}) {
    btVector3 n = bt(found.normalized());
    ASSERT_TRUE(area.surfaceNormal(top, at(0.02, 0.01, 0), n));
    EXPECT_NEAR(n.z(), 1.0, 1e-6);
  }
  // at the box's edge x = 0.1 (convex, 90 degrees), normals between the top's and the side's are kept
  const int near_edge = faceTowards(box, Vec3::UnitZ(), Vec3(0.1, 0.05, 0));
  const btVector3 on_edge = at(0.0995, 0.05, 0);
  btVector3 between = bt(Vec3(1, 0, 1).normalized());
  ASSERT_TRUE(area.surfaceNormal(near_edge, on_edge, between));
  EXPECT_NEAR(between.x(), std::sqrt(0.5), 1e-6);
  EXPECT_NEAR(between.z(), std::sqrt(0.5), 1e-6);
  // one past the side's is the side's; one away from the edge is the top's
  btVector3 beyond = bt(Vec3(1, 0, -0.3).normalized());
  ASSERT_TRUE(area.surfaceNormal(near_edge, on_edge, beyond));
  EXPECT_NEAR(beyond.x(), 1.0, 1e-6);
  btVector3 away = bt(Vec3(-1, 0, 1).normalized());
  ASSERT_TRUE(area.surfaceNormal(near_edge, on_edge, away));
  EXPECT_NEAR(away.z(), 1.0, 1e-6);
  // 2 cm from the edge the edge's normals are no longer allowed
  btVector3 far = bt(Vec3(1, 0, 1).normalized());
  ASSERT_TRUE(area.surfaceNormal(near_edge, at(0.08, 0.05, 0), far));
  EXPECT_NEAR(far.z(), 1.0, 1e-6);

  // an open sheet's triangles have no known outside: Bullet's internal-edge map decides
  const Mesh plane = makePlane(0.1);
  const AreaShape sheet = areaShape(plane);
  btVector3 n(0, 0, -1);
  EXPECT_FALSE(sheet.surfaceNormal(0, btVector3(0, 0, 0), n));
  EXPECT_EQ(n.z(), btScalar(-1));
}

TEST(AreaShape, CanOnAFacetAcrossTwoThinRodsStays) {
  // Physically at rest: a flat facet across two level 4 mm rods. As a triangle mesh Bullet rolls it off (5 of 24
  // variations held; tests/bench/RESULTS.md, session 22): thin triangles push a piece lying across them sideways.
  const double r = 0.002, radius = 0.033;
  for (double gap : {0.02, 0.03}) {
    std::vector<Mesh> rods;
    for (double x : {-gap, gap}) {
      Pose p = Pose::Identity();
      p.translate(Vec3(x, 0.15, -r));
      p.rotate(Eigen::AngleAxisd(std::numbers::pi / 2, Vec3::UnitX()));
      rods.push_back(transformed(makeCylinder(r, 0.3, 16), p));
    }
    for (int facets : {32, 48}) {
      BulletParams params;
      params.triangles = 0;
      BulletScene scene(makeCylinder(radius, 0.1, facets), test::merged(rods), params);
      // the can's axis along x across the rods, a facet down: its distance from the axis is r cos(pi / facets)
      Pose pose = Pose::Identity();
      pose.translate(Vec3(-0.05, 0, radius * std::cos(std::numbers::pi / facets)));
      pose.rotate(Eigen::AngleAxisd(std::numbers::pi / facets - std::numbers::pi / 2, Vec3::UnitX()));
      pose.rotate(Eigen::AngleAxisd(std::numbers::pi / 2, Vec3::UnitY()));
      const HoldResult h = scene.hold(pose, Vec3(0, 0, -1));
      EXPECT_TRUE(h.held) << "gap " << gap << " facets " << facets << ": moved " << h.moved << " turned "
                          << h.turned / kDeg;
      EXPECT_LT(h.turned, 1 * kDeg) << "gap " << gap << " facets " << facets;
    }
  }
}

}  // namespace
}  // namespace settle::physics
