// finalizeMesh: welding, degenerate and duplicate removal, orientation, edges, features; the primitive shapes.
#include <cmath>
#include <map>
#include <set>
#include <tuple>

#include "settle/error.h"
#include "settle/mesh.h"
#include "settle/shapes.h"
#include "test_support.h"

namespace settle {
namespace {

using Tri = std::array<uint32_t, 3>;

/// The unit cube with each face's 4 corners as their own vertices: 24 vertices, 12 triangles, outward.
Mesh splitCube() {
  const Mesh box = makeBox(Vec3::Zero(), Vec3::Ones());
  Mesh m;
  m.name = "split cube";
  for (const Tri& t : box.triangles) {
    const auto base = static_cast<uint32_t>(m.vertices.size());
    for (uint32_t i : t) m.vertices.push_back(box.vertices[i]);
    m.triangles.push_back({base, base + 1, base + 2});
  }
  return m;
}

/// The unit cube as an indexed mesh, not finalized.
Mesh rawCube() {
  Mesh m = makeBox(Vec3::Zero(), Vec3::Ones());
  Mesh raw;
  raw.name = "cube";
  raw.vertices = m.vertices;
  raw.triangles = m.triangles;
  return raw;
}

/// The boundary of a set of unit voxels, two triangles per exposed face, outward.
Mesh voxels(const std::set<std::tuple<int, int, int>>& cells) {
  Mesh m;
  m.name = "voxels";
  std::map<std::tuple<int, int, int>, uint32_t> index;
  auto vertex = [&](int x, int y, int z) {
    auto [it, fresh] = index.try_emplace({x, y, z}, static_cast<uint32_t>(m.vertices.size()));
    if (fresh) m.vertices.emplace_back(x, y, z);
    return it->second;
  };
  for (const auto& [x, y, z] : cells)
    for (int axis = 0; axis < 3; ++axis)
      for (int s : {-1, 1}) {
        int n[3] = {0, 0, 0};
        n[axis] = s;
        if (cells.count({x + n[0], y + n[1], z + n[2]})) continue;
        // the face's corners, walked counter-clockwise about the outward normal
        const int u = (axis + 1) % 3, w = (axis + 2) % 3;
        int c[4][3];
        const int du[4] = {0, 1, 1, 0}, dw[4] = {0, 0, 1, 1};
        for (int k = 0; k < 4; ++k) {
          c[k][0] = x, c[k][1] = y, c[k][2] = z;
          c[k][axis] += (s > 0) ? 1 : 0;
          c[k][u] += du[k];
          c[k][w] += dw[k];
        }
        uint32_t q[4];
        for (int k = 0; k < 4; ++k) q[k] = vertex(c[k][0], c[k][1], c[k][2]);
        if (s > 0) {
          m.triangles.push_back({q[0], q[1], q[2]});
          m.triangles.push_back({q[0], q[2], q[3]});
        } else {
          m.triangles.push_back({q[0], q[2], q[1]});
          m.triangles.push_back({q[0], q[3], q[2]});
        }
      }
  return m;
}

const MeshEdge* findEdge(const Mesh& m, const Vec3& a, const Vec3& b) {
  for (const MeshEdge& e : m.edges) {
    const Vec3& p = m.vertices[e.v[0]];
    const Vec3& q = m.vertices[e.v[1]];
    if (((p - a).norm() < 1e-12 && (q - b).norm() < 1e-12) || ((p - b).norm() < 1e-12 && (q - a).norm() < 1e-12))
      return &e;
  }
  return nullptr;
}

size_t featureCount(const Mesh& m) {
  size_t n = 0;
  for (const MeshEdge& e : m.edges) n += e.feature;
  return n;
}

/// Every face normal points away from the centre (for convex shapes about it).
void expectOutward(const Mesh& m, const Vec3& centre) {
  for (size_t f = 0; f < m.triangles.size(); ++f) {
    const Vec3 c = (m.vertices[m.triangles[f][0]] + m.vertices[m.triangles[f][1]] + m.vertices[m.triangles[f][2]]) / 3;
    EXPECT_GT(m.face_normals[f].dot(c - centre), 0.0) << "face " << f;
    EXPECT_NEAR(m.face_normals[f].norm(), 1.0, 1e-12);
  }
}

double volume(const Mesh& m) {
  double v = 0;
  for (const Tri& t : m.triangles) v += m.vertices[t[0]].dot(m.vertices[t[1]].cross(m.vertices[t[2]])) / 6;
  return v;
}

TEST(FinalizeMesh, WeldsSplitCube) {
  Mesh m = splitCube();
  ASSERT_EQ(m.vertices.size(), 36u);  // 3 per triangle
  finalizeMesh(m);
  EXPECT_EQ(m.vertices.size(), 8u);
  EXPECT_EQ(m.stats.input_vertices, 36u);
  EXPECT_EQ(m.stats.welded_vertices, 28u);
  EXPECT_EQ(m.triangles.size(), 12u);
  EXPECT_EQ(m.edges.size(), 18u);
  EXPECT_EQ(m.stats.open_edges, 0u);
  EXPECT_EQ(m.stats.components, 1u);
  EXPECT_TRUE(m.stats.watertight);
  EXPECT_NEAR(volume(m), 1.0, 1e-12);
}

TEST(FinalizeMesh, Welds24VertexCubeTo8) {
  // the usual exporter layout: 4 vertices per face, shared by the face's two triangles
  Mesh m;
  m.name = "24-vertex cube";
  const Mesh box = makeBox(Vec3::Zero(), Vec3::Ones());
  for (size_t f = 0; f < 12; f += 2) {
    const Tri& a = box.triangles[f];
    const Tri& b = box.triangles[f + 1];
    std::vector<uint32_t> corners(a.begin(), a.end());
    for (uint32_t i : b)
      if (std::find(corners.begin(), corners.end(), i) == corners.end()) corners.push_back(i);
    ASSERT_EQ(corners.size(), 4u);
    const auto base = static_cast<uint32_t>(m.vertices.size());
    for (uint32_t i : corners) m.vertices.push_back(box.vertices[i]);
    auto local = [&](uint32_t i) {
      return base + static_cast<uint32_t>(std::find(corners.begin(), corners.end(), i) - corners.begin());
    };
    m.triangles.push_back({local(a[0]), local(a[1]), local(a[2])});
    m.triangles.push_back({local(b[0]), local(b[1]), local(b[2])});
  }
  ASSERT_EQ(m.vertices.size(), 24u);
  finalizeMesh(m);
  EXPECT_EQ(m.vertices.size(), 8u);
  EXPECT_EQ(m.stats.welded_vertices, 16u);
  EXPECT_TRUE(m.stats.watertight);
}

TEST(FinalizeMesh, WeldToleranceIsRelativeToTheDiagonal) {
  for (double unit : {1e-3, 1.0, 1e3}) {
    Mesh m = splitCube();
    for (Vec3& p : m.vertices) p *= unit;
    // move one copy of a corner by a fraction of the tolerance: still welded
    m.vertices[0] += Vec3(0.3e-7, 0, 0) * unit;
    finalizeMesh(m);
    EXPECT_EQ(m.vertices.size(), 8u) << unit;
    Mesh far = splitCube();
    for (Vec3& p : far.vertices) p *= unit;
    far.vertices[0] += Vec3(0, 0, 1e-4) * unit;  // far beyond: a ninth vertex, the cube is open there
    finalizeMesh(far);
    EXPECT_EQ(far.vertices.size(), 9u) << unit;
    EXPECT_FALSE(far.stats.watertight);
  }
}

TEST(FinalizeMesh, RemovesDegenerateAndDuplicateTriangles) {
  Mesh m = rawCube();
  const auto n = static_cast<uint32_t>(m.vertices.size());
  m.vertices.push_back(Vec3(0.5, 0, 0));          // on the edge from vertex 0 to vertex 1
  m.vertices.push_back(Vec3(0.25, 1e-13, 0));     // 1e-13 off that line: twice the area is below 1e-12 diag^2
  m.triangles.push_back({0, 0, 1});               // repeated index
  m.triangles.push_back({0, n, 1});               // collinear
  m.triangles.push_back({0, n + 1, 1});           // near-zero area
  m.triangles.push_back(m.triangles[0]);          // duplicate
  const Tri t = m.triangles[2];
  m.triangles.push_back({t[0], t[2], t[1]});      // back-to-back duplicate
  finalizeMesh(m);
  EXPECT_EQ(m.stats.input_triangles, 17u);
  EXPECT_EQ(m.stats.degenerate_removed, 3u);
  EXPECT_EQ(m.stats.duplicate_faces_removed, 2u);
  EXPECT_EQ(m.stats.unused_removed, 2u);
  EXPECT_EQ(m.triangles.size(), 12u);
  EXPECT_EQ(m.vertices.size(), 8u);
  EXPECT_TRUE(m.stats.watertight);
}

TEST(FinalizeMesh, OpenMeshReportsOpenEdges) {
  Mesh m = rawCube();
  m.triangles.resize(10);  // without the last face
  finalizeMesh(m);
  EXPECT_EQ(m.stats.open_edges, 4u);
  EXPECT_EQ(m.stats.nonmanifold_edges, 0u);
  EXPECT_FALSE(m.stats.watertight);
  size_t open = 0;
  for (const MeshEdge& e : m.edges)
    if (e.face[1] == -1) {
      ++open;
      EXPECT_TRUE(e.feature);
    }
  EXPECT_EQ(open, 4u);
}

TEST(FinalizeMesh, NonManifoldEdgeReported) {
  Mesh m;
  m.name = "fan";
  m.vertices = {Vec3(0, 0, 0), Vec3(0, 0, 1), Vec3(1, 0, 0), Vec3(-1, 1, 0), Vec3(-1, -1, 0)};
  m.triangles = {{0, 1, 2}, {0, 1, 3}, {0, 1, 4}};
  finalizeMesh(m);
  EXPECT_EQ(m.stats.nonmanifold_edges, 1u);
  EXPECT_EQ(m.stats.open_edges, 6u);
  EXPECT_EQ(m.stats.components, 1u);
  EXPECT_FALSE(m.stats.watertight);
  const MeshEdge* e = findEdge(m, Vec3(0, 0, 0), Vec3(0, 0, 1));
  ASSERT_NE(e, nullptr);
  EXPECT_TRUE(e->feature);
  EXPECT_GE(e->face[1], 0);
}

TEST(FinalizeMesh, FixesOneFlippedFace) {
  for (size_t bad : {size_t{0}, size_t{5}, size_t{11}}) {
    Mesh m = rawCube();
    std::swap(m.triangles[bad][1], m.triangles[bad][2]);
    finalizeMesh(m);
    EXPECT_EQ(m.stats.flipped_faces, 1u) << bad;
    EXPECT_TRUE(m.stats.watertight);
    expectOutward(m, Vec3::Constant(0.5));
  }
}

TEST(FinalizeMesh, TurnsInsideOutCubeOutward) {
  Mesh m = rawCube();
  for (Tri& t : m.triangles) std::swap(t[1], t[2]);
  finalizeMesh(m);
  EXPECT_EQ(m.stats.flipped_faces, 12u);
  EXPECT_TRUE(m.stats.watertight);
  expectOutward(m, Vec3::Constant(0.5));
  EXPECT_NEAR(volume(m), 1.0, 1e-12);
}

TEST(FinalizeMesh, OrientsOpenSurfaceByMajority) {
  Mesh plane = makePlane(1.0, 0.0, 4);
  Mesh m;
  m.name = "plane";
  m.vertices = plane.vertices;
  m.triangles = plane.triangles;
  std::swap(m.triangles[7][1], m.triangles[7][2]);
  finalizeMesh(m);
  EXPECT_EQ(m.stats.flipped_faces, 1u);
  for (const Vec3& n : m.face_normals) EXPECT_NEAR(n.z(), 1.0, 1e-12);
}

TEST(FinalizeMesh, CubeFeatureEdges) {
  Mesh m = makeBox(Vec3(-1, -2, -3), Vec3(1, 2, 3));
  ASSERT_EQ(m.edges.size(), 18u);
  EXPECT_EQ(featureCount(m), 12u);
  for (const MeshEdge& e : m.edges) {
    const Vec3 d = m.vertices[e.v[1]] - m.vertices[e.v[0]];
    const int axes = (std::abs(d.x()) > 0) + (std::abs(d.y()) > 0) + (std::abs(d.z()) > 0);
    EXPECT_EQ(e.feature, axes == 1) << "cube edges are features, face diagonals are flat";
    EXPECT_GE(e.face[1], 0);
  }
}

TEST(FinalizeMesh, ConcaveEdgeOfLShapeIsNotFeature) {
  // an L in the x-z plane, one voxel deep: the inner corner runs along y at x = 1, z = 1
  Mesh m = voxels({{0, 0, 0}, {1, 0, 0}, {0, 0, 1}});
  finalizeMesh(m);
  ASSERT_TRUE(m.stats.watertight);
  EXPECT_EQ(m.stats.flipped_faces, 0u);
  EXPECT_NEAR(volume(m), 3.0, 1e-12);
  const MeshEdge* concave = findEdge(m, Vec3(1, 0, 1), Vec3(1, 1, 1));
  ASSERT_NE(concave, nullptr);
  EXPECT_FALSE(concave->feature);
  const MeshEdge* convex = findEdge(m, Vec3(2, 0, 1), Vec3(2, 1, 1));
  ASSERT_NE(convex, nullptr);
  EXPECT_TRUE(convex->feature);
  const MeshEdge* flat = findEdge(m, Vec3(1, 0, 0), Vec3(1, 1, 0));  // across the bottom
  ASSERT_NE(flat, nullptr);
  EXPECT_FALSE(flat->feature);
  // 5 convex corners of the L along y, and the 8 unit edges round each L-shaped cap
  EXPECT_EQ(featureCount(m), 5u + 16u);
}

TEST(FinalizeMesh, StairHasTwoConcaveEdges) {
  Mesh m = voxels({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 0, 1}, {1, 0, 1}, {0, 0, 2}});
  finalizeMesh(m);
  ASSERT_TRUE(m.stats.watertight);
  for (int k : {1, 2}) {
    const MeshEdge* e = findEdge(m, Vec3(k, 0, 3 - k), Vec3(k, 1, 3 - k));
    ASSERT_NE(e, nullptr);
    EXPECT_FALSE(e->feature) << "inner step " << k;
  }
}

TEST(FinalizeMesh, RejectsBadInput) {
  Mesh empty;
  empty.name = "nothing.obj";
  EXPECT_THROW(
      {
        try {
          finalizeMesh(empty);
        } catch (const Error& e) {
          EXPECT_NE(std::string(e.what()).find("nothing.obj"), std::string::npos);
          throw;
        }
      },
      Error);
  Mesh nan = rawCube();
  nan.name = "nan-mesh";
  nan.vertices[3].y() = std::nan("");
  try {
    finalizeMesh(nan);
    ADD_FAILURE() << "NaN accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("nan-mesh"), std::string::npos);
  }
  Mesh inf = rawCube();
  inf.vertices[0].x() = INFINITY;
  EXPECT_THROW(finalizeMesh(inf), Error);
  Mesh range = rawCube();
  range.triangles[0][0] = 99;
  EXPECT_THROW(finalizeMesh(range), Error);
  Mesh flat;
  flat.name = "all degenerate";
  flat.vertices = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(2, 0, 0)};
  flat.triangles = {{0, 1, 2}};
  EXPECT_THROW(finalizeMesh(flat), Error);
}

TEST(FinalizeMesh, SeparateComponentsEachOutward) {
  Mesh a = rawCube();
  Mesh m = a;
  for (const Vec3& p : a.vertices) m.vertices.push_back(p + Vec3(3, 0, 0));
  for (Tri t : a.triangles) m.triangles.push_back({t[0] + 8, t[2] + 8, t[1] + 8});  // the second inside out
  finalizeMesh(m);
  EXPECT_EQ(m.stats.components, 2u);
  EXPECT_EQ(m.stats.flipped_faces, 12u);
  EXPECT_TRUE(m.stats.watertight);
  EXPECT_NEAR(volume(m), 2.0, 1e-12);
}

TEST(FinalizeMesh, ATwentyThousandTriangleSoupIsWeldedAndTurnedOutward) {
  const Mesh sphere = makeSphere(1.0, 100, 100);  // 19,800 triangles
  Mesh soup;
  soup.name = "soup";
  for (const Tri& t : sphere.triangles) {
    const auto base = static_cast<uint32_t>(soup.vertices.size());
    for (uint32_t i : t) soup.vertices.push_back(sphere.vertices[i]);
    soup.triangles.push_back({base, base + 2, base + 1});  // inside out too
  }
  Mesh m = soup;
  finalizeMesh(m);
  EXPECT_EQ(m.vertices.size(), sphere.vertices.size());
  EXPECT_EQ(m.triangles.size(), sphere.triangles.size());
  EXPECT_TRUE(m.stats.watertight);
  EXPECT_EQ(m.stats.flipped_faces, m.triangles.size());
  expectOutward(m, Vec3::Zero());
}

TEST(Shapes, AreClosedOutwardAndExact) {
  const Mesh box = makeBox(Vec3(0, 0, 0), Vec3(1, 2, 3));
  EXPECT_EQ(box.triangles.size(), 12u);
  EXPECT_EQ(box.stats.flipped_faces, 0u);
  EXPECT_TRUE(box.stats.watertight);
  EXPECT_NEAR(volume(box), 6.0, 1e-12);
  expectOutward(box, Vec3(0.5, 1, 1.5));

  const Mesh cyl = makeCylinder(0.5, 2.0, 24);
  EXPECT_EQ(cyl.triangles.size(), 4u * 24u);
  EXPECT_EQ(cyl.stats.flipped_faces, 0u);
  EXPECT_TRUE(cyl.stats.watertight);
  EXPECT_NEAR(volume(cyl), 0.5 * 24 * 0.25 * std::sin(2 * M_PI / 24) * 2.0, 1e-12);
  expectOutward(cyl, Vec3(0, 0, 1));

  const Mesh sphere = makeSphere(2.0, 12, 20);
  EXPECT_EQ(sphere.triangles.size(), 2u * 20u * 11u);
  EXPECT_EQ(sphere.stats.flipped_faces, 0u);
  EXPECT_TRUE(sphere.stats.watertight);
  EXPECT_EQ(sphere.stats.components, 1u);
  expectOutward(sphere, Vec3::Zero());
  EXPECT_NEAR(sphere.bounds.max().z(), 2.0, 1e-12);

  const Mesh plane = makePlane(2.0, 0.5, 3);
  EXPECT_EQ(plane.triangles.size(), 18u);
  EXPECT_EQ(plane.stats.open_edges, 12u);
  EXPECT_FALSE(plane.stats.watertight);
  EXPECT_EQ(featureCount(plane), 12u);  // interior edges are flat
  for (const Vec3& n : plane.face_normals) EXPECT_NEAR(n.z(), 1.0, 1e-12);
  EXPECT_NEAR(plane.bounds.min().z(), 0.5, 1e-15);
}

TEST(Mesh, CentroidAndTransform) {
  const Mesh box = makeBox(Vec3(1, 1, 1), Vec3(3, 5, 7));
  test::expectNear(vertexCentroid(box), Vec3(2, 3, 4), 1e-12);
  Pose pose = Pose::Identity();
  pose.linear() = Eigen::AngleAxisd(M_PI / 2, Vec3::UnitZ()).toRotationMatrix();
  pose.translation() = Vec3(10, 0, 0);
  const Mesh moved = transformed(box, pose);
  test::expectNear(vertexCentroid(moved), pose * Vec3(2, 3, 4), 1e-12);
  test::expectNear(moved.bounds.min(), Vec3(5, 1, 1), 1e-12);
  test::expectNear(moved.bounds.max(), Vec3(9, 3, 7), 1e-12);
  test::expectNear(moved.from_file, pose.matrix(), 1e-15);
  for (size_t f = 0; f < box.triangles.size(); ++f)
    test::expectNear(moved.face_normals[f], pose.linear() * box.face_normals[f], 1e-12);
  EXPECT_EQ(moved.edges.size(), box.edges.size());
}

}  // namespace
}  // namespace settle
