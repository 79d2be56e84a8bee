// loadMesh / saveMesh on real files: the formats, the test data, units and up axis, every rejected case; and
// simplification of the YCB objects to the paper's 1000 triangles.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <string>
#include <unistd.h>

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>

#include "settle/error.h"
#include "settle/io/mesh_io.h"
#include "settle/simplify.h"
#include "test_support.h"

namespace settle {
namespace {
namespace fs = std::filesystem;

const fs::path kAssimpModels = "/usr/share/assimp/models";
const fs::path kOpenscadData = "/usr/share/openscad/testdata";

#define REQUIRE_DIR(dir) \
  if (!fs::exists(dir)) GTEST_SKIP() << (dir) << " is absent (Debian assimp-testmodels / openscad-testing-data)"

/// A scratch folder per test, removed afterwards.
class MeshIoTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = test::freshTempDir("settle_mesh_io_" + std::string(info->name()));
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& bytes) {
    const std::string path = (dir_ / name).string();
    std::ofstream(path, std::ios::binary) << bytes;
    return path;
  }
  fs::path dir_;
};

/// Loading path throws settle::Error whose one-line message names the file and contains `what`.
void expectRejected(const std::string& path, const std::string& what = "", const MeshLoadOptions& options = {}) {
  try {
    loadMesh(path, options);
    ADD_FAILURE() << path << " was accepted";
  } catch (const Error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(path), std::string::npos) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    if (!what.empty()) {
      EXPECT_NE(msg.find(what), std::string::npos) << msg;
    }
  }
}

std::string readAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(LoadMesh, EveryFormatLoads) {
  REQUIRE_DIR(kAssimpModels);
  struct Case {
    const char* file;
    size_t triangles;  // after cleaning; 0: just some
    bool watertight;
  };
  const Case cases[] = {
      {"OFF/Cube.off", 12, true},
      {"PLY/cube.ply", 12, true},
      {"PLY/cube_binary.ply", 12, true},
      {"OBJ/box.obj", 12, true},
      {"STL/Spider_ascii.stl", 0, false},
      {"STL/Spider_binary.stl", 0, false},
      {"glTF2/BoxTextured-glTF/BoxTextured.gltf", 12, true},
      {"glTF2/BoxTextured-glTF-Binary/BoxTextured.glb", 12, true},
      {"Collada/duck.dae", 0, false},
  };
  for (const Case& c : cases) {
    const std::string path = (kAssimpModels / c.file).string();
    SCOPED_TRACE(path);
    const Mesh m = loadMesh(path);
    EXPECT_EQ(m.name, path);
    EXPECT_FALSE(m.triangles.empty());
    if (c.triangles) {
      EXPECT_EQ(m.triangles.size(), c.triangles);
    }
    if (c.watertight) {
      EXPECT_TRUE(m.stats.watertight);
      EXPECT_EQ(m.vertices.size(), 8u) << "split corners are welded by position";
    }
    EXPECT_EQ(m.face_normals.size(), m.triangles.size());
    EXPECT_FALSE(m.bounds.isEmpty());
  }
  // ASCII and binary exports of one model agree
  const Mesh a = loadMesh((kAssimpModels / "STL/Spider_ascii.stl").string());
  const Mesh b = loadMesh((kAssimpModels / "STL/Spider_binary.stl").string());
  EXPECT_EQ(a.triangles.size(), b.triangles.size());
  test::expectNear(a.bounds.min(), b.bounds.min(), 1e-4 * a.diagonal());
}

TEST(LoadMesh, MergesMeshesWithTheirNodeTransforms) {
  REQUIRE_DIR(kAssimpModels);
  // the engine is many meshes placed by nodes; assimp's own pre-transform step is the independent answer
  for (const char* file : {"glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb", "Collada/duck.dae"}) {
    const std::string path = (kAssimpModels / file).string();
    SCOPED_TRACE(path);
    const Mesh m = loadMesh(path);
    Assimp::Importer importer;
    const aiScene* scene = importer.ReadFile(path, aiProcess_Triangulate | aiProcess_PreTransformVertices);
    ASSERT_NE(scene, nullptr);
    Eigen::AlignedBox3d box;
    size_t triangles = 0;
    for (unsigned i = 0; i < scene->mNumMeshes; ++i) {
      const aiMesh& mesh = *scene->mMeshes[i];
      for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
        if (mesh.mFaces[f].mNumIndices != 3) continue;
        ++triangles;
        for (int k = 0; k < 3; ++k) {
          const aiVector3D& p = mesh.mVertices[mesh.mFaces[f].mIndices[k]];
          box.extend(Vec3(p.x, p.y, p.z));
        }
      }
    }
    test::expectNear(m.bounds.min(), box.min(), 1e-5 * m.diagonal());
    test::expectNear(m.bounds.max(), box.max(), 1e-5 * m.diagonal());
    EXPECT_EQ(m.stats.input_triangles, triangles);
  }
}

TEST(LoadMesh, YcbObjectsLoadAndSimplifyToAboutAThousandTriangles) {
  SETTLE_REQUIRE_DATA();
  size_t count = 0;
  for (const auto& entry : fs::directory_iterator(test::dataDir() / "objects/ycb")) {
    if (entry.path().extension() != ".obj") continue;
    ++count;
    const std::string path = entry.path().string();
    SCOPED_TRACE(path);
    const Mesh m = loadMesh(path);
    EXPECT_EQ(m.triangles.size(), 15728u);
    // texture seams split vertices in the file; welding by position joins them
    EXPECT_GT(m.stats.welded_vertices, 0u);
    EXPECT_EQ(m.stats.watertight, m.stats.open_edges == 0 && m.stats.nonmanifold_edges == 0 &&
                                      m.stats.inconsistent_edges == 0);
    EXPECT_TRUE(m.stats.watertight) << "the YCB reconstructions are closed";
    const Mesh s = simplifyMesh(m, 1000);
    EXPECT_LE(s.triangles.size(), 1000u);
    EXPECT_GE(s.triangles.size(), 900u);
    if (m.stats.watertight) {
      EXPECT_TRUE(s.stats.watertight) << "open " << s.stats.open_edges << " non-manifold " << s.stats.nonmanifold_edges;
      EXPECT_EQ(s.stats.components, m.stats.components);
    }
    // the shape stays where it was
    EXPECT_LT((s.bounds.min() - m.bounds.min()).norm(), 0.05 * m.diagonal());
    EXPECT_LT((s.bounds.max() - m.bounds.max()).norm(), 0.05 * m.diagonal());
    EXPECT_EQ(s.name, m.name);
  }
  EXPECT_EQ(count, 8u);
}

TEST(Simplify, SmallMeshIsReturnedAsIs) {
  const Mesh box = makeBox(Vec3::Zero(), Vec3::Ones());
  const Mesh s = simplifyMesh(box, 1000);
  EXPECT_EQ(s.triangles, box.triangles);
  const Mesh sphere = makeSphere(1.0, 40, 40);
  const Mesh t = simplifyMesh(sphere, 200);
  EXPECT_LE(t.triangles.size(), 200u);
  EXPECT_GE(t.triangles.size(), 150u);
  EXPECT_TRUE(t.stats.watertight);
}

TEST(Simplify, NeverExceedsTheTarget) {
  // 300 separate cubes cannot all stay closed in 1000 triangles (a tetrahedron each is 1200): something smaller
  Mesh cubes;
  cubes.name = "cubes";
  for (int i = 0; i < 300; ++i) {
    const Mesh b = makeBox(Vec3(2 * i, 0, 0), Vec3(2 * i + 1, 1, 1));
    const auto base = static_cast<uint32_t>(cubes.vertices.size());
    cubes.vertices.insert(cubes.vertices.end(), b.vertices.begin(), b.vertices.end());
    for (const auto& t : b.triangles) cubes.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  }
  finalizeMesh(cubes);
  const Mesh plane = makePlane(1.0, 0.0, 40);
  const Mesh sphere = makeSphere(1.0, 60, 60);
  for (const Mesh* m : std::initializer_list<const Mesh*>{&cubes, &plane, &sphere})
    for (size_t target : {size_t{10}, size_t{100}, size_t{1000}, size_t{2500}}) {
      const Mesh s = simplifyMesh(*m, target);
      EXPECT_LE(s.triangles.size(), target) << m->name;
      EXPECT_GT(s.triangles.size(), 0u) << m->name;
    }
  // the plane keeps its outline: borders may move, but not away from the square
  const Mesh p = simplifyMesh(plane, 100);
  test::expectNear(p.bounds.min(), plane.bounds.min(), 1e-9);
  test::expectNear(p.bounds.max(), plane.bounds.max(), 1e-9);
  EXPECT_TRUE(simplifyMesh(sphere, 1000).stats.watertight);
}

TEST(LoadMesh, AreasLoad) {
  SETTLE_REQUIRE_DATA();
  const fs::path areas = test::dataDir() / "areas";
  const Mesh bin = loadMesh((areas / "busbin.stl").string());
  EXPECT_EQ(bin.stats.input_triangles, 3148u);
  EXPECT_NEAR(bin.bounds.sizes().x(), 0.47, 0.01);
  EXPECT_NEAR(bin.bounds.sizes().y(), 0.65, 0.01);
  EXPECT_NEAR(bin.bounds.sizes().z(), 0.19, 0.01);
  const Mesh top = loadMesh((areas / "countertop.stl").string());
  EXPECT_EQ(top.stats.input_triangles, 70u);
  const Mesh base = loadMesh((areas / "cabinetbase.stl").string());
  EXPECT_EQ(base.stats.input_triangles, 978u);
  const Mesh rack = loadMesh((areas / "dishwasher_rack_yup.stl").string());
  EXPECT_EQ(rack.stats.input_triangles, 19568u);
  for (const Mesh* m : {&bin, &top, &base, &rack}) {
    EXPECT_EQ(m->stats.watertight, m->stats.open_edges == 0 && m->stats.nonmanifold_edges == 0 &&
                                       m->stats.inconsistent_edges == 0)
        << m->name;
    std::printf("%s: %zu triangles, %zu open edges, %zu non-manifold, %zu components, watertight %s\n",
                m->name.c_str(), m->triangles.size(), m->stats.open_edges, m->stats.nonmanifold_edges,
                m->stats.components, m->stats.watertight ? "yes" : "no");
  }
}

TEST(LoadMesh, UpAxisAndScale) {
  SETTLE_REQUIRE_DATA();
  const std::string path = (test::dataDir() / "areas/dishwasher_rack_yup.stl").string();
  const Mesh raw = loadMesh(path);
  MeshLoadOptions yup;
  yup.up = 'y';
  const Mesh rack = loadMesh(path, yup);
  // (x, y, z) -> (x, -z, y): the file's height (y) becomes z
  EXPECT_NEAR(rack.bounds.sizes().z(), raw.bounds.sizes().y(), 1e-9);
  EXPECT_NEAR(rack.bounds.sizes().y(), raw.bounds.sizes().z(), 1e-9);
  EXPECT_NEAR(rack.bounds.max().z(), raw.bounds.max().y(), 1e-9);
  EXPECT_NEAR(rack.bounds.min().y(), -raw.bounds.max().z(), 1e-9);
  test::expectNear(rack.from_file.topLeftCorner<3, 3>(),
                   (Eigen::Matrix3d() << 1, 0, 0, 0, 0, -1, 0, 1, 0).finished(), 0.0);

  MeshLoadOptions xup;
  xup.up = 'x';
  const Mesh x = loadMesh(path, xup);
  EXPECT_NEAR(x.bounds.sizes().z(), raw.bounds.sizes().x(), 1e-9);
  EXPECT_NEAR(x.bounds.sizes().x(), raw.bounds.sizes().y(), 1e-9);

  MeshLoadOptions cm;
  cm.scale = 0.01;
  const Mesh small = loadMesh(path, cm);
  test::expectNear(small.bounds.min(), raw.bounds.min() * 0.01, 1e-12);
  test::expectNear(small.bounds.max(), raw.bounds.max() * 0.01, 1e-12);
  EXPECT_EQ(small.triangles.size(), raw.triangles.size());
  EXPECT_DOUBLE_EQ(small.from_file(0, 0), 0.01);
}

TEST(LoadMesh, RejectsBadOptions) {
  const std::string path = "whatever.obj";
  MeshLoadOptions o;
  o.up = 'w';
  expectRejected(path, "up axis", o);
  o = {};
  o.scale = -1;
  expectRejected(path, "scale", o);
  o.scale = 0;
  expectRejected(path, "scale", o);
  o.scale = std::nan("");
  expectRejected(path, "scale", o);
}

TEST_F(MeshIoTest, RejectsMissingFile) { expectRejected((dir_ / "no_such_mesh.stl").string(), "no such file"); }

TEST_F(MeshIoTest, RejectsDirectory) {
  fs::create_directories(dir_ / "folder.obj");
  expectRejected((dir_ / "folder.obj").string(), "directory");
}

TEST_F(MeshIoTest, RejectsEmptyFile) {
  expectRejected(write("empty.stl", ""), "empty");
  expectRejected(write("empty.obj", ""), "empty");
}

TEST_F(MeshIoTest, RejectsTruncatedBinaryStl) {
  REQUIRE_DIR(kAssimpModels);
  const std::string bytes = readAll((kAssimpModels / "STL/Spider_binary.stl").string());
  ASSERT_GT(bytes.size(), 1000u);
  expectRejected(write("cut.stl", bytes.substr(0, bytes.size() - 37)), "truncated binary STL");
  expectRejected(write("cut_whole_facets.stl", bytes.substr(0, bytes.size() - 500)), "truncated binary STL");
  expectRejected(write("header_only.stl", bytes.substr(0, 60)), "truncated binary STL");
  // a binary STL whose header starts with "solid" (as many exporters write): assimp would parse it as ASCII
  std::string solid = bytes;
  solid.replace(0, 6, "solid ");
  EXPECT_EQ(loadMesh(write("solid_header.stl", solid)).triangles.size(),
            loadMesh((kAssimpModels / "STL/Spider_binary.stl").string()).triangles.size());
  expectRejected(write("solid_cut.stl", solid.substr(0, solid.size() - 50)), "truncated binary STL");
}

TEST_F(MeshIoTest, RejectsNanAndInfinity) {
  const std::string cube = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";
  EXPECT_TRUE(loadMesh(write("good.obj", cube)).stats.watertight);
  std::string nan = cube;
  nan.replace(nan.find("v 1 0 0"), 7, "v nan 0 0");
  expectRejected(write("nan.obj", nan), "non-finite");
  std::string inf = cube;
  inf.replace(inf.find("v 0 1 0"), 7, "v 0 inf 0");
  expectRejected(write("inf.obj", inf), "non-finite");
  // a NaN vertex used only by a later face, which welding used to merge away into a "degenerate triangle"
  const std::string tail = cube + "v 5 nan 7\nf 1 2 5\n";
  expectRejected(write("nan_tail.obj", tail), "non-finite coordinate (NaN or infinity) in a vertex of face 5");
  const std::string ply =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
      "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n";
  expectRejected(write("nan.ply", ply), "in a vertex of face 1");
  // scaling a finite file into overflow is caught too
  std::string huge = cube;
  huge.replace(huge.find("v 1 0 0"), 7, "v 1e300 0 0");
  MeshLoadOptions o;
  o.scale = 1e10;
  expectRejected(write("huge.obj", huge), "", o);
}

TEST_F(MeshIoTest, RejectsRealFileWithInfinities) {
  REQUIRE_DIR(kAssimpModels);
  expectRejected((kAssimpModels / "glTF2/BoxWithInfinites-glTF-Binary/BoxWithInfinites.glb").string());
}

TEST_F(MeshIoTest, RejectsFilesThatAreNotMeshes) {
  std::mt19937 rng(7);
  std::string text;
  const char* words[] = {"lorem", "ipsum", "dolor", "sit", "amet", "12", "x", "\n"};
  for (int i = 0; i < 2000; ++i) text += std::string(words[rng() % 8]) + " ";
  expectRejected(write("notes.txt", text));
  expectRejected(write("notes.obj", text), "no triangles");
  expectRejected(write("notes.stl", text));
  expectRejected(write("notes.ply", text));
  expectRejected(write("notes.off", text));
  std::string noise(4096, '\0');
  for (char& c : noise) c = static_cast<char>(rng());
  expectRejected(write("noise.glb", noise));
  expectRejected(write("noise.dae", noise));
  // an OBJ with points and lines only has no surface
  expectRejected(write("lines.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2\nl 2 3\np 1\n"), "no triangles");
  // faces that all collapse
  expectRejected(write("flat.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n"), "degenerate");
}

TEST_F(MeshIoTest, RejectsMalformedOpenscadStl) {
  REQUIRE_DIR(kOpenscadData);
  // real malformed files from OpenSCAD's test suite
  expectRejected((kOpenscadData / "stl/empty.stl").string(), "empty file");
  expectRejected((kOpenscadData / "stl/empty2.stl").string(), "no triangles");     // "solid" ... "endsolid"
  expectRejected((kOpenscadData / "stl/unparseable.stl").string(), "cannot read");  // a number broken by a control byte
  expectRejected((kOpenscadData / "stl/invalidvertex.stl").string(), "cannot read");  // "vertex blah"
}

TEST_F(MeshIoTest, RejectsMalformedAssimpSamples) {
  REQUIRE_DIR(kAssimpModels);
  // an OFF whose only face is three collinear points
  expectRejected((kAssimpModels / "OFF/invalid.off").string(), "degenerate");
}

TEST(LoadMesh, OpenscadFilesThatAreOnlyOdd) {
  REQUIRE_DIR(kOpenscadData);
  // binary STL with a "solid" header, and a zero-area triangle: both load
  const Mesh bin = loadMesh((kOpenscadData / "scad/3D/features/import_bin_solid.stl").string());
  EXPECT_FALSE(bin.triangles.empty());
  const Mesh zero = loadMesh((kOpenscadData / "scad/bugs/issue1580-zero-area-triangle.stl").string());
  EXPECT_GT(zero.stats.degenerate_removed, 0u);
  const Mesh back = loadMesh((kOpenscadData / "scad/bugs/issue1580-back-to-back.stl").string());
  EXPECT_FALSE(back.triangles.empty());
}

TEST_F(MeshIoTest, TextCoordinatesKeepTheirDecimalValue) {
  // assimp reads float; "0.3" must still come back as the double 0.3, or exact contact tests drift by 1e-8
  const Mesh box = makeBox(Vec3(-0.05, -0.05, 0.0), Vec3(0.05, 0.05, 0.3));
  for (const char* name : {"box.obj", "box.ply"}) {
    const std::string path = (dir_ / name).string();
    saveMesh(box, path);
    const Mesh back = loadMesh(path);
    ASSERT_EQ(back.vertices.size(), 8u);
    EXPECT_EQ(back.bounds.min(), Vec3(-0.05, -0.05, 0.0)) << name;
    EXPECT_EQ(back.bounds.max(), Vec3(0.05, 0.05, 0.3)) << name;
  }
  const Mesh tet = loadMesh(write("tet.obj", "v 0.1 0.2 0.3\nv 1.7 0 0\nv 0 2.9 0\nv 0 0 -3.3\nf 1 2 3\nf 1 3 4\n"));
  EXPECT_EQ(tet.bounds.max(), Vec3(1.7, 2.9, 0.3));
  EXPECT_EQ(tet.bounds.min(), Vec3(0.0, 0.0, -3.3));
}

TEST_F(MeshIoTest, SaveLoadRoundTrip) {
  const Mesh sphere = makeSphere(0.3, 8, 12);
  for (const char* name : {"sphere.obj", "sphere.ply", "SPHERE.OBJ"}) {
    const std::string path = (dir_ / name).string();
    saveMesh(sphere, path);
    EXPECT_FALSE(fs::exists(path + ".tmp"));
    const Mesh back = loadMesh(path);
    ASSERT_EQ(back.vertices.size(), sphere.vertices.size()) << name;
    ASSERT_EQ(back.triangles.size(), sphere.triangles.size()) << name;
    EXPECT_TRUE(back.stats.watertight);
    EXPECT_EQ(back.stats.flipped_faces, 0u) << "written counter-clockwise from outside";
    // assimp reads in float and may reorder vertices: match every triangle by its corners' positions
    std::map<std::array<long, 9>, int> tris;
    auto key = [](const Mesh& m, const std::array<uint32_t, 3>& t) {
      std::array<long, 9> k{};
      // rotate so that the smallest corner comes first, keeping the orientation
      int s = 0;
      for (int i = 1; i < 3; ++i)
        if (std::lexicographical_compare(m.vertices[t[i]].data(), m.vertices[t[i]].data() + 3,
                                         m.vertices[t[s]].data(), m.vertices[t[s]].data() + 3))
          s = i;
      for (int i = 0; i < 3; ++i)
        for (int c = 0; c < 3; ++c) k[3 * i + c] = std::lround(m.vertices[t[(s + i) % 3]][c] * 1e5);
      return k;
    };
    for (const auto& t : sphere.triangles) ++tris[key(sphere, t)];
    for (const auto& t : back.triangles) --tris[key(back, t)];
    for (const auto& [k, n] : tris) EXPECT_EQ(n, 0) << name << ": a triangle changed";
    test::expectNear(back.bounds.min(), sphere.bounds.min(), 1e-6);
    test::expectNear(back.bounds.max(), sphere.bounds.max(), 1e-6);
  }
}

TEST_F(MeshIoTest, FailingSaveLeavesNothing) {
  const Mesh box = makeBox(Vec3::Zero(), Vec3::Ones());
  const std::string stl = (dir_ / "box.stl").string();
  EXPECT_THROW(saveMesh(box, stl), Error);
  EXPECT_FALSE(fs::exists(stl));
  EXPECT_FALSE(fs::exists(stl + ".tmp"));
  // into a missing folder
  const std::string missing = (dir_ / "no/such/folder/box.obj").string();
  EXPECT_THROW(saveMesh(box, missing), Error);
  EXPECT_FALSE(fs::exists(missing + ".tmp"));
  // over a directory: the rename fails after writing
  fs::create_directories(dir_ / "taken.ply" / "inside");
  const std::string taken = (dir_ / "taken.ply").string();
  try {
    saveMesh(box, taken);
    ADD_FAILURE() << "saved over a directory";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(taken), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(taken + ".tmp"));
  EXPECT_TRUE(fs::is_directory(taken));
  // an existing file is replaced whole
  const std::string path = (dir_ / "box.obj").string();
  saveMesh(makeSphere(1.0), path);
  saveMesh(box, path);
  EXPECT_EQ(loadMesh(path).triangles.size(), 12u);
}

}  // namespace
}  // namespace settle
