// Vertex cones (geo::VertexCone): the cull that drops vertices moving into their own solid, and every vertex inside a
// flat region. It must never change an answer: on real meshes at random poses near contact, translations and rotations
// answer the same with the cones as with every vertex tested (the kd-tree path itself is held to brute force by the
// property test).
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "bench/fcl_stepping.h"
#include "settle/backend.h"
#include "settle/geometry/queries.h"
#include "settle/io/mesh_io.h"
#include "settle/mesh_data.h"
#include "settle/shapes.h"
#include "settle/simplify.h"
#include "geo_support.h"
#include "test_meshes.h"
#include "test_support.h"

namespace settle {
namespace {

namespace fs = std::filesystem;

using test::rigid;
using test::gridBox;
using test::v3;

geo::FirstContact translate(const geo::MeshView& m, const geo::MeshView& f, const TranslationQuery& q, double tol) {
  const Pose m2f = q.fixed_pose.inverse() * q.moving_pose;
  return geo::translateFirstContact<geo::KdSearch>(m, f, rigid(m2f), rigid(m2f.inverse()),
                                                   v3(q.fixed_pose.linear().transpose() * q.direction),
                                                   v3(q.moving_pose.linear().transpose() * q.direction),
                                                   q.max_distance, tol);
}

geo::FirstContact rotate(const geo::MeshView& m, const geo::MeshView& f, const RotationQuery& q, double tol) {
  const Pose m2f = q.fixed_pose.inverse() * q.moving_pose;
  const Pose fi = q.fixed_pose.inverse(), mi = q.moving_pose.inverse();
  return geo::rotateFirstContact<geo::KdSearch>(m, f, rigid(m2f), rigid(m2f.inverse()), v3(fi * q.axis_point),
                                                v3(fi.linear() * q.axis), v3(mi * q.axis_point),
                                                v3(mi.linear() * q.axis), q.max_angle, tol);
}

bool same(const geo::FirstContact& a, const geo::FirstContact& b) {
  if (a.hit != b.hit) return false;
  return std::abs(a.amount - b.amount) <= std::max(1e-9 * std::max(std::abs(a.amount), std::abs(b.amount)), 1e-12);
}


TEST(VertexCone, FlatVerticesNeverLead) {
  const Mesh box = gridBox(4);
  ASSERT_TRUE(box.stats.watertight);
  ASSERT_EQ(box.vertices.size(), 98u);  // 8 corners, 12 x 3 on the edges, 6 x 9 inside the faces
  const MeshData data(box, 1e-6);
  const geo::MeshView& view = data.view();
  std::mt19937_64 rng(3);
  int flat = 0;
  for (uint32_t i = 0; i < box.vertices.size(); ++i) {
    const Vec3& p = box.vertices[i];
    const int on_faces = (std::abs(std::abs(p.x()) - 1) < 1e-12) + (std::abs(std::abs(p.y()) - 1) < 1e-12) +
                         (std::abs(std::abs(p.z()) - 1) < 1e-12);
    const Vec3 out = p.normalized();  // out of the box, at every vertex
    if (on_faces == 1) {
      ++flat;
      EXPECT_FALSE(geo::vertexCanLead(view, i, v3(out))) << "vertex " << i << " inside a face";
      for (int k = 0; k < 20; ++k) EXPECT_FALSE(geo::vertexCanLead(view, i, v3(bench::randomUnit(rng))));
    } else {
      EXPECT_TRUE(geo::vertexCanLead(view, i, v3(out))) << "vertex " << i << " on an edge or corner of the box";
    }
  }
  EXPECT_EQ(flat, 54);
  // a box of 12 triangles has no vertex inside a face: its corners keep their cones
  const Mesh cube = makeBox(Vec3(-1, -1, -1), Vec3(1, 1, 1));
  const MeshData plain(cube, 1e-6);
  for (uint32_t i = 0; i < cube.vertices.size(); ++i)
    EXPECT_TRUE(geo::vertexCanLead(plain.view(), i, v3(cube.vertices[i]))) << "corner " << i;
}

TEST(VertexCone, CubeCornerDropsOnlyMotionsIntoTheCube) {
  const Mesh cube = makeBox(Vec3(-1, -1, -1), Vec3(1, 1, 1));
  const MeshData data(cube, 1e-6);
  ASSERT_NE(data.view().vertex_cones, nullptr);
  uint32_t corner = 0;
  for (uint32_t i = 0; i < cube.vertices.size(); ++i)
    if (cube.vertices[i].isApproxToConstant(1.0)) corner = i;
  ASSERT_TRUE(cube.vertices[corner].isApproxToConstant(1.0));
  const geo::MeshView& v = data.view();
  EXPECT_FALSE(geo::vertexCanLead(v, corner, {-1, -1, -1}));   // into the cube, against all three faces
  EXPECT_FALSE(geo::vertexCanLead(v, corner, {-1, -0.9, -0.8}));
  EXPECT_TRUE(geo::vertexCanLead(v, corner, {1, 1, 1}));       // out of it
  EXPECT_TRUE(geo::vertexCanLead(v, corner, {-1, 0, 0}));      // along two faces: grazing is never dropped
  EXPECT_TRUE(geo::vertexCanLead(v, corner, {-1, -1, 0.05}));  // the top face meets it
  EXPECT_TRUE(geo::vertexCanLead(v, corner, {0, 0, 0}));
}

TEST(VertexCone, OpenMeshesKeepEveryVertex) {
  const MeshData plane(makePlane(1.0), 1e-6);
  EXPECT_EQ(plane.view().vertex_cones, nullptr);
  EXPECT_TRUE(plane.vertexCones().empty());
}

TEST(VertexCone, CubeTippedOnAPlaneStillLandsOnItsSide) {
  // The cube's top corners turn into the cube's body seen from some faces; its side face must still land at 90 deg.
  const Mesh cube = makeBox(Vec3(0, 0, 0), Vec3(1, 1, 1));
  const Mesh plane = makePlane(5.0);
  const double tol = 1e-6;
  const MeshData m(cube, tol), f(plane, tol);
  RotationQuery q;
  q.moving_pose = Pose::Identity();
  q.fixed_pose = Pose::Identity();
  q.axis_point = Vec3(1, 0, 0);
  q.axis = Vec3(0, 1, 0);  // right hand about +y through the bottom edge x = 1: the cube tips toward +x
  q.max_angle = 3.0;
  const geo::FirstContact r = rotate(m.view(), f.view(), q, tol);
  ASSERT_TRUE(r.hit);
  EXPECT_NEAR(r.amount, std::acos(-1.0) / 2, 1e-9);
}

TEST(VertexCone, RealMeshesAnswerAsWithoutTheCull) {
  SETTLE_REQUIRE_DATA();
  const fs::path data = test::dataDir();
  const Mesh bin = simplifyMesh(loadMesh((data / "areas/busbin.stl").string()), 1000);
  ASSERT_TRUE(bin.stats.watertight);  // so both meshes carry cones and both passes are culled
  std::vector<fs::path> objects;
  for (const auto& e : fs::directory_iterator(data / "objects/ycb"))
    if (e.path().extension() == ".obj") objects.push_back(e.path());
  std::sort(objects.begin(), objects.end());
  ASSERT_FALSE(objects.empty());
  size_t queries = 0, culled_meshes = 0;
  for (const fs::path& obj : objects) {
    const Mesh object = simplifyMesh(loadMesh(obj.string()), 1000);
    const double tol = defaultTolerance(object, bin);
    const MeshData m(object, tol), f(bin, tol);
    culled_meshes += m.view().vertex_cones != nullptr;
    geo::MeshView m_all = m.view(), f_all = f.view();
    m_all.vertex_cones = nullptr;
    f_all.vertex_cones = nullptr;
    const bench::FclMesh fcl_object(object), fcl_bin(bin);
    std::mt19937_64 rng(7);
    const auto starts = bench::sampleNearContact(object, bin, fcl_object, fcl_bin, 60, tol, rng);
    for (const auto& s : starts) {
      // Both ways round, so each mesh's cones are used on the moving side and on the fixed side.
      const TranslationQuery t = bench::randomTranslation(s, object, 0, 1, rng);
      EXPECT_TRUE(same(translate(m.view(), f.view(), t, tol), translate(m_all, f_all, t, tol))) << obj.stem();
      const RotationQuery r = bench::randomRotation(s, object, 0, 1, rng);
      const geo::FirstContact with = rotate(m.view(), f.view(), r, tol), without = rotate(m_all, f_all, r, tol);
      EXPECT_TRUE(same(with, without)) << obj.stem() << ": " << with.amount << " vs " << without.amount;
      RotationQuery back = r;  // the bin turning about the same axis the other way round, against the object
      back.moving_pose = r.fixed_pose;
      back.fixed_pose = r.moving_pose;
      back.axis = -r.axis;
      EXPECT_TRUE(same(rotate(f.view(), m.view(), back, tol), rotate(f_all, m_all, back, tol))) << obj.stem();
      queries += 3;
    }
  }
  EXPECT_GE(culled_meshes, objects.size() / 2) << "too few watertight objects: the test would not test the cull";
  EXPECT_GE(queries, 900u);
}


// Meshes with flat regions inside (a grid box, the Schunk SDH's CAD fingers, a third of whose vertices lie inside flat
// faces) against YCB objects: the same answers with the flat vertices dropped as with every vertex tested, each mesh
// moving and fixed.
TEST(VertexCone, FlatRegionsAnswerAsWithEveryVertex) {
  SETTLE_REQUIRE_DATA();
  const fs::path data = test::dataDir();
  const fs::path sdh = data / "grippers/schunk_description/meshes/sdh";
  std::vector<Mesh> parts{gridBox(6)};
  for (Vec3& v : parts[0].vertices) v = v.cwiseProduct(Vec3(0.02, 0.03, 0.05));  // at a finger's size
  finalizeMesh(parts[0]);
  for (const char* f : {"finger.stl", "finger_tip.stl"}) parts.push_back(loadMesh((sdh / f).string()));
  size_t queries = 0, flat = 0;
  for (const char* obj : {"MustardBottle", "CrackerBox", "PowerDrill"}) {
    const Mesh object = simplifyMesh(loadMesh((data / "objects/ycb" / (std::string(obj) + ".obj")).string()), 1000);
    for (const Mesh& part : parts) {
      ASSERT_TRUE(part.stats.watertight) << part.name;
      const double tol = defaultTolerance(part, object);
      const MeshData m(part, tol), f(object, tol);
      for (const geo::VertexCone& c : m.vertexCones()) flat += c.sin_half < -1;
      geo::MeshView m_all = m.view(), f_all = f.view();
      m_all.vertex_cones = nullptr;
      f_all.vertex_cones = nullptr;
      const bench::FclMesh fcl_part(part), fcl_object(object);
      std::mt19937_64 rng(11);
      for (const auto& s : bench::sampleNearContact(part, object, fcl_part, fcl_object, 40, tol, rng)) {
        const TranslationQuery t = bench::randomTranslation(s, part, 0, 1, rng);
        EXPECT_TRUE(same(translate(m.view(), f.view(), t, tol), translate(m_all, f_all, t, tol))) << part.name;
        const RotationQuery r = bench::randomRotation(s, part, 0, 1, rng);
        const geo::FirstContact with = rotate(m.view(), f.view(), r, tol), without = rotate(m_all, f_all, r, tol);
        EXPECT_TRUE(same(with, without)) << part.name << " on " << obj << ": " << with.amount << " vs "
                                         << without.amount;
        RotationQuery back = r;  // the object turning the other way round against the part
        back.moving_pose = r.fixed_pose;
        back.fixed_pose = r.moving_pose;
        back.axis = -r.axis;
        EXPECT_TRUE(same(rotate(f.view(), m.view(), back, tol), rotate(f_all, m_all, back, tol))) << part.name;
        queries += 3;
      }
    }
  }
  EXPECT_GE(flat, 3u * (150 + 60)) << "the parts should have flat vertices to drop";
  EXPECT_GE(queries, 900u);
}

}  // namespace
}  // namespace settle
