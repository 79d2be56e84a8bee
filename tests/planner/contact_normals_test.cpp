#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "settle/area_faces.h"
#include "settle/backend.h"
#include "settle/contact_normals.h"
#include "settle/shapes.h"
#include "settle/stability.h"
#include "test_meshes.h"

namespace settle {
namespace {

using test::gridBox;
using test::ringedCan;

TEST(ObjectNormals, ASphereIsSmoothEverywhereAndItsNormalsPointOut) {
  const Mesh sphere = makeSphere(0.05, 16, 32);
  const ObjectNormals normals(sphere);
  for (size_t v = 0; v < sphere.vertices.size(); ++v) {
    EXPECT_TRUE(normals.smooth(v)) << v;
    // a UV sphere's vertex normal is radial within its facets' angle (the poles' fans included)
    EXPECT_GT(normals.normal(v).dot(sphere.vertices[v].normalized()), std::cos(3.0 * M_PI / 180)) << v;
  }
}

TEST(ObjectNormals, ABoxAndACylindersRimsHaveNoSmoothVertex) {
  const Mesh box = makeBox({0, 0, 0}, {0.1, 0.2, 0.3});
  const ObjectNormals box_normals(box);
  for (size_t v = 0; v < box.vertices.size(); ++v) EXPECT_FALSE(box_normals.smooth(v)) << v;
  const Mesh can = makeCylinder(0.05, 0.1, 32);
  const ObjectNormals can_normals(can);
  for (size_t v = 0; v < can.vertices.size(); ++v) {
    const Vec3& p = can.vertices[v];
    const bool on_rim = std::hypot(p.x(), p.y()) > 0.049;
    if (on_rim) EXPECT_FALSE(can_normals.smooth(v)) << v;
  }
}

TEST(ObjectNormals, OnlySmoothVerticesOnSharpFeaturesTakeTheObjectsNormal) {
  const Mesh sphere = makeSphere(0.05, 16, 32);
  const ObjectNormals normals(sphere);
  // the sphere turned and moved: its normals follow the pose
  Pose pose = Pose::Identity();
  pose.linear() = Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  pose.translation() = Vec3(0.3, -0.1, 0.2);
  const int v = 40;
  const Vec3 tilted = Vec3(1, 0, 1).normalized();  // a wire's facet
  Contacts contacts = {
      {pose * sphere.vertices[v], tilted, ContactKind::VertexFace, v, 0},   // on a wire: takes the sphere's
      {pose * sphere.vertices[v], tilted, ContactKind::VertexFace, v, 0},   // on a face of the area: keeps it
      {pose * sphere.vertices[v], tilted, ContactKind::FaceVertex, 3, 0},   // the object's face already
      {pose * sphere.vertices[v], tilted, ContactKind::EdgeEdge, 5, 0},     // edges keep their cross product
  };
  normals.useObjectSide(contacts, {false, true, false, false}, pose);
  const Vec3 expected = -(pose.linear() * normals.normal(v));
  EXPECT_LT((contacts[0].normal - expected).norm(), 1e-12);
  for (size_t i = 1; i < contacts.size(); ++i) EXPECT_LT((contacts[i].normal - tilted).norm(), 1e-12) << i;

  const Mesh box = makeBox({0, 0, 0}, {0.1, 0.1, 0.1});
  Contacts corner = {{box.vertices[0], tilted, ContactKind::VertexFace, 0, 0}};
  ObjectNormals(box).useObjectSide(corner, {false}, Pose::Identity());
  EXPECT_LT((corner[0].normal - tilted).norm(), 1e-12) << "a box's corner on a wire keeps the wire's facet";
}


// The pose laying `can` on its side, its axis along x, centred over the origin, a facet down at z = 0.
Pose lyingOnAFacet(const Mesh& can) {
  const Mat3 side = Eigen::AngleAxisd(M_PI / 2, Vec3::UnitY()).toRotationMatrix();  // its axis z along world x
  Vec3 down = Vec3::UnitZ();
  for (const Vec3& n : can.face_normals)
    if ((side * n).z() < down.z()) down = side * n;
  Pose pose = Pose::Identity();
  pose.linear() = Eigen::Quaterniond::FromTwoVectors(down, -Vec3::UnitZ()).toRotationMatrix() * side;
  const Mesh placed = transformed(can, pose);
  pose.translation() = -Vec3(placed.bounds.center().x(), placed.bounds.center().y(), placed.bounds.min().z());
  return pose;
}

// The contacts of the object at `pose` with rods of 4 mm square along y at the given x, their tops at z = 0.
Contacts onRods(const Mesh& object, const Pose& pose, std::initializer_list<double> xs) {
  BackendOptions o;
  o.tolerance = 1e-6;
  auto backend = makeCpuBackend(o);
  const MeshId id = backend->addMesh(object);
  Contacts all;
  for (double x : xs) {
    const MeshId rod = backend->addMesh(makeBox({x - 0.002, -0.1, -0.004}, {x + 0.002, 0.1, 0}));
    std::vector<Contacts> out(1);
    backend->contacts(std::vector<ContactQuery>{{id, rod, pose, Pose::Identity(), 1e-5}}, out);
    all.insert(all.end(), out[0].begin(), out[0].end());
  }
  return all;
}

double spread(const Contacts& cs, int axis) {
  double lo = INFINITY, hi = -INFINITY;
  for (const Contact& c : cs) lo = std::min(lo, c.point[axis]), hi = std::max(hi, c.point[axis]);
  return hi - lo;
}

TEST(ObjectNormals, SmoothSupportPutsACurvedSideOnAWireAtOnePointAcrossAndKeepsItsLength) {
  const Mesh can = ringedCan(0.05, 0.12, 20, 6);
  const Pose pose = lyingOnAFacet(can);
  const ObjectNormals normals(can);
  // a rod across the can's axis: the facet touches it along its width (2 r sin(pi / 20), 1.56 cm)
  const Contacts across = onRods(can, pose, {0.03});
  ASSERT_GE(across.size(), 2u);
  EXPECT_NEAR(spread(across, 1), 2 * 0.05 * std::sin(M_PI / 20), 1e-4);
  const Contacts point = normals.smoothSupport(across, std::vector<bool>(across.size(), false), pose);
  ASSERT_EQ(point.size(), across.size());
  EXPECT_LT(spread(point, 1), 1e-9) << "the smooth can touches the rod at one point across";
  EXPECT_GT(spread(across, 0), 0.003);
  EXPECT_NEAR(spread(point, 0), spread(across, 0), 1e-12) << "along its axis the can is straight: kept";
  for (size_t i = 0; i < point.size(); ++i) {
    EXPECT_EQ(point[i].normal, across[i].normal) << i;
    EXPECT_NEAR(point[i].point.z(), across[i].point.z(), 1e-12) << i;
  }
  // on faces of the area (level) nothing moves
  const Contacts on_faces = normals.smoothSupport(across, std::vector<bool>(across.size(), true), pose);
  for (size_t i = 0; i < across.size(); ++i) EXPECT_EQ(on_faces[i].point, across[i].point) << i;
}

TEST(ObjectNormals, SmoothSupportKeepsTheWidthOfAFlatOrNearlyFlatSide) {
  // a box whose faces have smooth vertices inside (a 4 x 4 grid), lying on a rod: flat, so its support stays as wide
  const Mesh box = gridBox(4, 0.02);
  const Pose pose(Eigen::Translation3d(0, 0, 0.02));
  const Contacts contacts = onRods(box, pose, {0.0});
  ASSERT_GE(contacts.size(), 5u);
  EXPECT_NEAR(spread(contacts, 1), 0.04, 1e-9);
  const Contacts kept = ObjectNormals(box).smoothSupport(contacts, std::vector<bool>(contacts.size(), false), pose);
  for (size_t i = 0; i < contacts.size(); ++i) EXPECT_EQ(kept[i].point, contacts[i].point) << i;

  // nearly flat: a drum 2 m across, its facets 1 degree apart (under the 3 degrees that count as curved)
  const Mesh drum = ringedCan(1.0, 0.12, 360, 6);
  const Pose lying = lyingOnAFacet(drum);
  const Contacts on_drum = onRods(drum, lying, {0.03});
  EXPECT_NEAR(spread(on_drum, 1), 2 * std::sin(M_PI / 360), 1e-4);
  const Contacts drum_kept =
      ObjectNormals(drum).smoothSupport(on_drum, std::vector<bool>(on_drum.size(), false), lying);
  for (size_t i = 0; i < on_drum.size(); ++i) EXPECT_EQ(drum_kept[i].point, on_drum[i].point) << i;
}

TEST(ObjectNormals, ACanLyingAcrossTwoRodsRollsOffThemAndStandsOnItsEnd) {
  // two parallel rods across the can's axis: its facet spans a rectangle of support, the round can a line
  const Mesh can = ringedCan(0.05, 0.12, 20, 6);
  const Pose pose = lyingOnAFacet(can);
  const Contacts contacts = onRods(can, pose, {-0.03, 0.03});
  const Vec3 com = pose * Vec3(0, 0, 0.06);
  StabilityParams params;
  params.tipping_angle = 3 * M_PI / 180;
  Stability s = analyseStability(contacts, com, {0, 0, -1}, params);
  ASSERT_TRUE(s.stable) << "the facet's width holds the faceted can";
  requireSmoothSupport(s, contacts, contacts, params);
  EXPECT_TRUE(s.stable) << "the same support: nothing changes";
  const Contacts smooth =
      ObjectNormals(can).smoothSupport(contacts, std::vector<bool>(contacts.size(), false), pose);
  requireSmoothSupport(s, contacts, smooth, params);
  EXPECT_FALSE(s.stable) << "the round can has no width of support across the rods: it rolls along them";
  EXPECT_NEAR(std::abs(s.failure_direction.y()), 1.0, 1e-9) << "it rolls across its axis (x), level";

  // standing on its end on the same rods it is a flat disc on them: stable either way
  const Pose standing(Eigen::Translation3d(0, 0, 0));
  const Contacts end_on = onRods(can, standing, {-0.03, 0.03});
  Stability upright = analyseStability(end_on, Vec3(0, 0, 0.06), {0, 0, -1}, params);
  ASSERT_TRUE(upright.stable);
  requireSmoothSupport(upright, end_on,
                       ObjectNormals(can).smoothSupport(end_on, std::vector<bool>(end_on.size(), false), standing),
                       params);
  EXPECT_TRUE(upright.stable);
}


// A square wire turned 45 degrees about its length (its crest an edge, as the dish rack's) and inclined 40 degrees:
// a smooth object touching the crest pushes across the wire, never along it.
TEST(AreaFaces, NormalsOnAnInclinedWiresCrestTurnAcrossTheWireNotAlongIt) {
  const Mat3 turn = (Eigen::AngleAxisd(-40 * M_PI / 180, Vec3::UnitY()) *
                     Eigen::AngleAxisd(M_PI / 4, Vec3::UnitX())).toRotationMatrix();
  Pose pose = Pose::Identity();
  pose.linear() = turn;
  const Mesh wire = transformed(makeBox({-0.05, -0.002, -0.002}, {0.05, 0.002, 0.002}), pose);
  const AreaFaces faces(wire, 0.001);
  const Vec3 along = turn * Vec3::UnitX(), crest = turn * Vec3(0, 0.002, 0.002);
  const Vec3 n1 = turn * Vec3::UnitY(), n2 = turn * Vec3::UnitZ();  // the two faces that meet at the crest
  ASSERT_GT(std::abs(along.z()), 0.6);  // inclined

  const Vec3 up(0, 0, 1);
  const Vec3 n = faces.nearestNormal(crest, up);
  EXPECT_NEAR(n.dot(along), 0, 1e-12) << "no push along the wire";
  EXPECT_LT((n - (up - up.dot(along) * along).normalized()).norm(), 1e-9) << "the nearest across it";
  EXPECT_GT(n.dot(n1), 0);  // between the two faces' normals
  EXPECT_GT(n.dot(n2), 0);

  // past the arc between the two faces (n1 turned away from n2): n1
  const double toward_n2 = (Eigen::AngleAxisd(M_PI / 2, along) * n1 - n2).norm() < 1e-9 ? 1 : -1;
  const Vec3 beyond = Eigen::AngleAxisd(-0.5 * toward_n2, along) * n1;
  EXPECT_LT((faces.nearestNormal(crest, beyond) - n1).norm(), 1e-9);

  // in the middle of a face, 2 mm from both its edges: that face's normal, whatever the object's says
  Vec3 down_face = n1.cross(along);
  if (down_face.dot(crest) > 0) down_face = -down_face;
  const Vec3 middle = crest + 0.002 * down_face;
  EXPECT_LT((faces.nearestNormal(middle, up) - n1).norm(), 1e-12);
  // off the wire: nothing to keep it to
  EXPECT_LT((faces.nearestNormal(crest + 0.01 * up, up) - up).norm(), 1e-12);
}

}  // namespace
}  // namespace settle
