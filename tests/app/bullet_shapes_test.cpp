// The object's tetrahedra (tetrahedronApexes) stay inside its closed surface: on a box and on scanned YCB meshes
// simplified as the planner simplifies them, checked by brute-force parity against the mesh; Bullet's own
// decomposition (btCreateCompoundFromGimpactShape) fails the same check on the same meshes.
#include "physics/bullet_shapes.h"

#include <gtest/gtest.h>

#include <btBulletCollisionCommon.h>

#include <BulletCollision/CollisionShapes/btCompoundShape.h>
#include <BulletCollision/CollisionShapes/btTetrahedronShape.h>
#include <BulletCollision/CollisionShapes/btTriangleIndexVertexArray.h>
#include <BulletCollision/Gimpact/btCompoundFromGimpact.h>

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "settle/io/mesh_io.h"
#include "settle/shapes.h"
#include "settle/simplify.h"
#include "test_support.h"

namespace settle::physics {
namespace {

using Tetrahedron = std::array<Vec3, 4>;  // the triangle's corners, then the apex

Vec3 toEigen(const btVector3& v) { return Vec3(v.x(), v.y(), v.z()); }

std::vector<Tetrahedron> ours(const Mesh& mesh, double depth) {
  const MeshArrays arrays(mesh, Pose::Identity());
  const std::vector<btVector3> apexes = tetrahedronApexes(arrays, depth);
  std::vector<Tetrahedron> out;
  for (size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    out.push_back({mesh.vertices[tri[0]], mesh.vertices[tri[1]], mesh.vertices[tri[2]], toEigen(apexes[t])});
  }
  return out;
}

std::vector<Tetrahedron> bullets(const Mesh& mesh, double depth) {
  const MeshArrays arrays(mesh, Pose::Identity());
  btGImpactMeshShape gimpact(arrays.array.get());
  gimpact.updateBound();
  std::unique_ptr<btCompoundShape> compound(btCreateCompoundFromGimpactShape(&gimpact, btScalar(depth)));
  std::vector<Tetrahedron> out;
  for (int i = 0; i < compound->getNumChildShapes(); ++i) {
    const auto* tet = static_cast<const btBU_Simplex1to4*>(compound->getChildShape(i));
    Tetrahedron t;
    for (int k = 0; k < 4; ++k) {
      btVector3 v;
      tet->getVertex(k, v);
      t[size_t(k)] = toEigen(v);
    }
    out.push_back(t);
  }
  return out;
}

/// How many tetrahedra have a point outside the mesh farther than `tol` from its surface. The points: the apex,
/// the middles of the edges to it, the centres of the side faces and the tetrahedron's centre.
int stickingOut(const Mesh& mesh, const std::vector<Tetrahedron>& tetrahedra, double tol, double* worst) {
  int count = 0;
  for (const Tetrahedron& t : tetrahedra) {
    std::vector<Vec3> points = {t[3], (t[0] + t[1] + t[2] + t[3]) / 4};
    for (int k = 0; k < 3; ++k) {
      points.push_back((t[size_t(k)] + t[3]) / 2);
      points.push_back((t[size_t(k)] + t[size_t((k + 1) % 3)] + t[3]) / 3);
    }
    bool out = false;
    for (const Vec3& p : points) {
      if (test::insideClosedMesh(mesh, p)) continue;
      const double d = test::distanceToSurface(mesh, p);
      *worst = std::max(*worst, d);
      out = out || d > tol;
    }
    count += out;
  }
  return count;
}

TEST(Tetrahedra, InABoxEachSinksItsDepthOrHalfWayAcross) {
  const Mesh box = makeBox(Vec3(0, 0, 0), Vec3(0.1, 0.1, 0.004));  // 4 mm thick
  const std::vector<Tetrahedron> tets = ours(box, 0.003);
  ASSERT_EQ(tets.size(), box.triangles.size());
  for (const Tetrahedron& t : tets) {
    const Vec3 n = (t[1] - t[0]).cross(t[2] - t[0]).normalized();
    const double sunk = n.dot((t[0] + t[1] + t[2]) / 3 - t[3]);
    const bool flat_face = std::abs(n.z()) > 0.5;  // top or bottom: 4 mm across, so 2 mm deep
    EXPECT_NEAR(sunk, flat_face ? 0.002 : 0.003, 1e-6);
  }
  double worst = 0;
  EXPECT_EQ(stickingOut(box, tets, 1e-6, &worst), 0) << worst;
}

class TetrahedraOfAScan : public ::testing::TestWithParam<std::string> {};

TEST_P(TetrahedraOfAScan, StayInsideWhereBulletsStickOut) {
  SETTLE_REQUIRE_DATA();
  const Mesh mesh = simplifyMesh(loadMesh((test::dataDir() / "objects/ycb" / (GetParam() + ".obj")).string()), 1000);
  ASSERT_TRUE(mesh.stats.watertight) << "the parity check needs a closed mesh";
  const double tol = 5e-5;  // 0.05 mm: a fifth of the shake test's penetration limit
  double worst = 0;
  EXPECT_EQ(stickingOut(mesh, ours(mesh, 0.004), tol, &worst), 0) << "deepest outside: " << 1000 * worst << " mm";
  double bullet_worst = 0;
  EXPECT_GT(stickingOut(mesh, bullets(mesh, 0.004), tol, &bullet_worst), 0)
      << "the check no longer tells Bullet's decomposition apart; deepest outside " << 1000 * bullet_worst << " mm";
}

// Bullet caches a polyhedron's box with the margin it had when its points were added (4 cm by default): the
// object's pieces are cached 5 mm wide instead, so that each is tested against the triangles near it only (with 4 cm
// a dish-rack placement took 25 s, 1.2 s now).
TEST(Tetrahedra, EveryPieceLooksForContactsWithin5mm) {
  const Mesh box = scaledMesh(makeBox(Vec3(0, 0, 0), Vec3(0.1, 0.1, 0.1)), kWorldScale);  // Bullet's world
  const ObjectShapes object(box, box, ObjectShape::Tetrahedra, 1e-4 * kWorldScale, 0.004 * kWorldScale);
  const auto* compound = static_cast<const btCompoundShape*>(object.shape());
  ASSERT_EQ(compound->getNumChildShapes(), int(box.triangles.size()));
  for (int i = 0; i < compound->getNumChildShapes(); ++i) {
    const auto* tet = static_cast<const btBU_Simplex1to4*>(compound->getChildShape(i));
    btVector3 lo, hi, v, tight_lo(1e9, 1e9, 1e9), tight_hi(-1e9, -1e9, -1e9);
    tet->getAabb(btTransform::getIdentity(), lo, hi);
    for (int k = 0; k < 4; ++k) {
      tet->getVertex(k, v);
      tight_lo.setMin(v);
      tight_hi.setMax(v);
    }
    for (int a = 0; a < 3; ++a) {  // the search width and the margin, each side
      EXPECT_NEAR(tight_lo[a] - lo[a], 0.0051 * kWorldScale, 1e-5 * kWorldScale) << i;
      EXPECT_NEAR(hi[a] - tight_hi[a], 0.0051 * kWorldScale, 1e-5 * kWorldScale) << i;
    }
  }
}

// Two pieces the dish rack's judge met (session 23): a tetrahedron of a TomatoSoupCan's rim and one of a 4 mm wire's
// crest, whose vertex lies on the rim's facet (metres). Bullet's distance between them, margins 0.1 mm each: in a
// world of metres 3 mm apart, as if the rim hung above the wire; kWorldScale times larger, touching (-2 margins).
double bulletDistance(const Tetrahedron& a, const Tetrahedron& b, double scale) {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher(&config);
  btDbvtBroadphase broadphase;
  btCollisionWorld world(&dispatcher, &broadphase, &config);
  auto bt = [scale](const Vec3& v) { return btVector3(btScalar(v.x() * scale), btScalar(v.y() * scale), btScalar(v.z() * scale)); };
  btBU_Simplex1to4 pa(bt(a[0]), bt(a[1]), bt(a[2]), bt(a[3])), pb(bt(b[0]), bt(b[1]), bt(b[2]), bt(b[3]));
  pa.setMargin(btScalar(1e-4 * scale));
  pb.setMargin(btScalar(1e-4 * scale));
  btCollisionObject oa, ob;
  oa.setCollisionShape(&pa);
  ob.setCollisionShape(&pb);
  struct Nearest : btCollisionWorld::ContactResultCallback {
    double d = 1e9;
    btScalar addSingleResult(btManifoldPoint& cp, const btCollisionObjectWrapper*, int, int,
                             const btCollisionObjectWrapper*, int, int) override {
      d = std::min(d, double(cp.getDistance()));
      return 0;
    }
  } nearest;
  nearest.m_closestDistanceThreshold = btScalar(0.01 * scale);
  world.contactPairTest(&oa, &ob, nearest);
  return nearest.d / scale;
}

TEST(Tetrahedra, BulletsWorldIsLargeEnoughForItsDistancesToHoldAtMillimetres) {
  const Tetrahedron rim{Vec3(0.17438, 0.04628, -0.04613), Vec3(0.17306, 0.04443, -0.04698),
                        Vec3(0.17650, 0.05210, -0.04544), Vec3(0.17425, 0.04770, -0.04578)};
  const Tetrahedron crest{Vec3(0.17633, 0.04691, -0.04823), Vec3(0.17702, 0.04691, -0.04693),
                          Vec3(0.17535, 0.04891, -0.04582), Vec3(0.17712, 0.04858, -0.04746)};
  EXPECT_NEAR(bulletDistance(rim, crest, kWorldScale), -2e-4, 3e-5) << "touching: the two margins overlap";
  EXPECT_GT(bulletDistance(rim, crest, 1.0), 1e-3) << "Bullet in metres got these right: is kWorldScale still needed?";
}

// the two objects on which Bullet's tetrahedra made planned grasps look penetrating (session 5)
INSTANTIATE_TEST_SUITE_P(Ycb, TetrahedraOfAScan, ::testing::Values("GelatinBox", "Scissors"));

}  // namespace
}  // namespace settle::physics
