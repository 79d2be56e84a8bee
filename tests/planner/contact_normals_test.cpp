#include <gtest/gtest.h>

#include <cmath>

#include "settle/contact_normals.h"
#include "settle/shapes.h"

namespace settle {
namespace {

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

}  // namespace
}  // namespace settle
