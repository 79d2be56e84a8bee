// The scene layer without GL: which elements a scene becomes, in which colours, where; cameras; mesh preparation;
// image comparison.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>

#include "render/test_scenes.h"
#include "settle/error.h"
#include "settle/render/camera.h"
#include "settle/render/image.h"
#include "settle/render/mesh_geometry.h"
#include "test_support.h"

namespace settle::render {
namespace {

TEST(DrawList, CubeOnPlaneHasEveryElementInItsColour) {
  const DrawList list = buildDrawList(test::cubeOnPlane());
  ASSERT_EQ(list.meshes.size(), 2u);
  const MeshItem* object = list.findMesh("object");
  const MeshItem* area = list.findMesh("area");
  ASSERT_TRUE(object && area);
  EXPECT_EQ(object->color, palette::kObject);
  EXPECT_TRUE(object->xray);  // shows through the area
  EXPECT_EQ(area->color, palette::kArea);
  EXPECT_FALSE(area->xray);
  test::expectNear(object->transform.matrix(), Eigen::Matrix4d::Identity(), 0);

  // 4 contacts + centre of mass + its projection
  ASSERT_EQ(list.points.size(), 6u);
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(list.points[i].color, palette::kVertexFace);
    EXPECT_NEAR(list.points[i].position.z(), 0.0, 1e-12);
    EXPECT_NEAR(std::abs(list.points[i].position.x()), 0.05, 1e-12);
    EXPECT_NEAR(std::abs(list.points[i].position.y()), 0.05, 1e-12);
    // the normal arrow starts at the contact and points up
    EXPECT_EQ(list.arrows[i].origin, list.points[i].position);
    EXPECT_GT(list.arrows[i].vector.normalized().z(), 1 - 1e-12);
    EXPECT_EQ(list.arrows[i].color, palette::kVertexFace);
  }
  EXPECT_EQ(list.points[4].color, palette::kCom);
  test::expectNear(list.points[4].position, Vec3(0, 0, 0.05), 1e-12);
  EXPECT_EQ(list.points[5].color, palette::kComProjection);

  ASSERT_EQ(list.polygons.size(), 1u);
  EXPECT_EQ(list.polygons[0].points.size(), 4u);
  EXPECT_EQ(list.polygons[0].color, palette::kSupport);

  // gravity arrow last, pointing down, beside the scene
  ASSERT_EQ(list.arrows.size(), 5u);
  EXPECT_EQ(list.arrows.back().color, palette::kGravity);
  EXPECT_LT(list.arrows.back().vector.normalized().z(), -1 + 1e-12);
  EXPECT_GT(list.arrows.back().origin.x(), 0.15);

  ASSERT_TRUE(list.grid);
  test::expectNear(list.grid->normal, Vec3(0, 0, 1), 1e-12);
  EXPECT_LE(list.grid->center.z(), 0.0);  // at the scene's lowest point
  EXPECT_GT(list.grid->half_count * list.grid->spacing, 0.15);

  const std::vector<std::string> expected = {
      "object", "area", "contact vertex_face", "support polygon", "centre of mass", "com projection", "gravity"};
  ASSERT_EQ(list.legend.size(), expected.size());
  for (size_t i = 0; i < expected.size(); ++i) EXPECT_EQ(list.legend[i].text, expected[i]);
}

TEST(DrawList, ContactKindsHaveDistinctColoursAndLegendEntries) {
  SceneContent c = test::cubeOnPlane();
  c.contacts[1].kind = ContactKind::FaceVertex;
  c.contacts[2].kind = ContactKind::EdgeEdge;
  const DrawList list = buildDrawList(c);
  EXPECT_EQ(list.points[0].color, palette::kVertexFace);
  EXPECT_EQ(list.points[1].color, palette::kFaceVertex);
  EXPECT_EQ(list.points[2].color, palette::kEdgeEdge);
  EXPECT_NE(palette::kVertexFace, palette::kFaceVertex);
  EXPECT_NE(palette::kFaceVertex, palette::kEdgeEdge);
  int contact_entries = 0;
  for (const LegendEntry& e : list.legend) contact_entries += e.text.rfind("contact ", 0) == 0;
  EXPECT_EQ(contact_entries, 3);
}

// What a step moved, where it began: see-through meshes of their own colour and legend, only where given.
TEST(DrawList, WhereTheStepBeganIsFaintAndSeeThrough) {
  SceneContent c;
  c.object = PlacedMesh{std::make_shared<const Mesh>(makeBox({0, 0, 0}, {1, 1, 1}))};
  const DrawList plain = buildDrawList(c);
  EXPECT_EQ(
      std::count_if(plain.meshes.begin(), plain.meshes.end(), [](const MeshItem& m) { return m.name == "before"; }), 0);
  Pose up = Pose::Identity();
  up.translation() = Vec3(0, 0, 2);
  c.before = {PlacedMesh{c.object->mesh, up}};
  const DrawList list = buildDrawList(c);
  const auto it =
      std::find_if(list.meshes.begin(), list.meshes.end(), [](const MeshItem& m) { return m.name == "before"; });
  ASSERT_NE(it, list.meshes.end());
  EXPECT_TRUE(it->transparent);
  EXPECT_LT(it->color.a, 0.5f);
  EXPECT_EQ(it->color, palette::kBefore);
  EXPECT_LT((it->transform.matrix() - up.matrix()).norm(), 1e-15);
  EXPECT_TRUE(std::any_of(list.legend.begin(), list.legend.end(),
                          [](const LegendEntry& e) { return e.text == "before the step"; }));
}

TEST(DrawList, AHighlightIsALargerSphereInItsOwnColourWithItsLabel) {
  DrawList list;
  addContacts(list, {{Vec3(0, 0, 0), Vec3::UnitZ(), ContactKind::VertexFace}}, 0.1);
  addHighlight(list, Vec3(0.01, 0.02, 0.03), "contact 0", 0.1);
  ASSERT_EQ(list.points.size(), 2u);
  const PointItem& h = list.points.back();
  EXPECT_EQ(h.position, Vec3(0.01, 0.02, 0.03));
  EXPECT_DOUBLE_EQ(h.radius, 2 * list.points.front().radius);  // twice a contact's, so it rings the one it marks
  EXPECT_EQ(h.color, palette::kHighlight);
  EXPECT_TRUE(h.xray);
  ASSERT_EQ(list.labels.size(), 1u);
  EXPECT_EQ(list.labels.front().text, "contact 0");
  EXPECT_GT(list.labels.front().anchor.z(), h.position.z());  // above the sphere, not hidden in it
}

// Each contact's cone: `edges` lines from the contact at atan(mu) about its normal and the ring through their ends.
TEST(DrawList, FrictionConesOpenAtTheFrictionAngleAboutEachNormal) {
  const Contacts contacts = {{Vec3(0, 0, 0), Vec3::UnitZ(), ContactKind::VertexFace},
                             {Vec3(0.1, 0, 0), Vec3(1, 1, 0).normalized(), ContactKind::EdgeEdge}};
  DrawList list;
  addFrictionCones(list, contacts, {0.2, 8}, 0.1);
  ASSERT_EQ(list.lines.size(), 2u * 2 * 8);
  for (size_t c = 0; c < contacts.size(); ++c)
    for (int k = 0; k < 8; ++k) {
      const LineItem& edge = list.lines[c * 16 + 2 * k];
      const LineItem& ring = list.lines[c * 16 + 2 * k + 1];
      EXPECT_EQ(edge.a, contacts[c].point);
      const Vec3 d = edge.b - edge.a;
      EXPECT_NEAR(std::acos(d.normalized().dot(contacts[c].normal)), std::atan(0.2), 1e-12) << c << " " << k;
      EXPECT_EQ(ring.a, edge.b);  // the ring joins the edges' ends, one to the next
      EXPECT_LT((ring.b - list.lines[c * 16 + (2 * k + 2) % 16].b).norm(), 1e-12);
      EXPECT_EQ(edge.color, palette::kFrictionCone);
    }
  ASSERT_EQ(list.legend.size(), 1u);
  EXPECT_EQ(list.legend[0].text, "friction cone, mu 0.2");
  // built with the picture only when asked for
  SceneContent c = test::cubeOnPlane();
  const size_t without = buildDrawList(c).lines.size();
  c.friction_cones = FrictionCones{0.5, 6};
  EXPECT_EQ(buildDrawList(c).lines.size(), without + c.contacts.size() * 12);
}

TEST(DrawList, MotionMarkers) {
  SceneContent c = test::cubeOnPlane();
  c.failure_direction = DirectionMarker{Vec3(0, 0, 0), Vec3(2, 0, 0)};
  c.translation_direction = DirectionMarker{Vec3(0, 0, 0.1), Vec3(0, 0, -1)};
  c.rotation_axis = DirectionMarker{Vec3(0.05, 0, 0), Vec3(0, 3, 0)};
  const DrawList list = buildDrawList(c);
  const double size = markerSize(c);
  EXPECT_NEAR(size, std::sqrt(3.0) * 0.1, 1e-12);  // the cube's diagonal, not the plane's
  ASSERT_EQ(list.arrows.size(), 7u);
  EXPECT_EQ(list.arrows[4].color, palette::kFailure);
  test::expectNear(list.arrows[4].vector.normalized(), Vec3(1, 0, 0), 1e-12);
  EXPECT_EQ(list.arrows[5].color, palette::kTranslation);
  test::expectNear(list.arrows[5].vector.normalized(), Vec3(0, 0, -1), 1e-12);
  const LineItem& axis = list.lines.back();
  EXPECT_EQ(axis.color, palette::kRotationAxis);
  test::expectNear((axis.a + axis.b) / 2, Vec3(0.05, 0, 0), 1e-12);  // through its point
  test::expectNear((axis.b - axis.a).normalized(), Vec3(0, 1, 0), 1e-12);
}

TEST(DrawList, ObjectPoseIsTheTransform) {
  SceneContent c = test::cubeOnPlane();
  c.object->pose.translation() = Vec3(0.3, -0.2, 0.1);
  const DrawList list = buildDrawList(c);
  test::expectNear(list.findMesh("object")->transform.matrix(), c.object->pose.matrix(), 0);
  EXPECT_GE(list.bounds().max().x(), 0.35 - 1e-9);
  EXPECT_GT(list.arrows.back().origin.x(), 0.35);  // the gravity arrow moves aside with it
}

TEST(DrawList, SideGravityTiltsTheGrid) {
  SceneContent c = test::cubeOnPlane();
  c.gravity = Vec3(5, 0, 0);
  const DrawList list = buildDrawList(c);
  test::expectNear(list.grid->normal, Vec3(-1, 0, 0), 1e-12);
  EXPECT_GE(list.grid->center.x(), 0.15 - 1e-9);  // the lowest point along +x
  test::expectNear(list.arrows.back().vector.normalized(), Vec3(1, 0, 0), 1e-12);
}

TEST(DrawList, YupCentimetreMeshStandsUpInMetres) {
  const DrawList list = buildDrawList(
      test::yupCentimetreScene(std::filesystem::path(::testing::TempDir()) / ("yup_" + std::to_string(::getpid()))));
  const MeshItem* object = list.findMesh("object");
  ASSERT_TRUE(object);
  Eigen::AlignedBox3d box;
  for (const Vec3& v : object->mesh->vertices) box.extend(object->transform * v);
  EXPECT_NEAR(box.sizes().z(), 0.12, 1e-9);
  EXPECT_NEAR(box.sizes().x(), 0.10, 1e-9);
  EXPECT_NEAR(box.sizes().y(), 0.10, 1e-9);
}

TEST(SceneBuilder, Helpers) {
  EXPECT_DOUBLE_EQ(niceSpacing(1.0), 0.1);
  EXPECT_DOUBLE_EQ(niceSpacing(0.3), 0.02);
  EXPECT_DOUBLE_EQ(niceSpacing(0.65), 0.05);
  test::expectNear(projectAlongGravity(Vec3(1, 2, 3), Vec3(0, 0, -2), Vec3(0, 0, 0.5), Vec3(0, 0, 1)), Vec3(1, 2, 0.5),
                   1e-12);
  Grid g;
  g.half_count = 2;
  EXPECT_EQ(gridLines(g).size(), 10u);
}

TEST(Camera, EveryViewFramesTheBounds) {
  const Eigen::AlignedBox3d box(Vec3(-0.2, -0.3, 0), Vec3(0.25, 0.3, 0.2));
  for (CameraView view : {CameraView::Iso, CameraView::Front, CameraView::Side, CameraView::Top, CameraView::Fit}) {
    const Camera cam = frameCamera(box, view, 16.0 / 9.0);
    for (int i = 0; i < 8; ++i) {
      const Eigen::Vector3d p = cam.project(box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(i)), 1280, 720);
      EXPECT_GE(p.x(), 0) << cameraViewName(view);
      EXPECT_LE(p.x(), 1280) << cameraViewName(view);
      EXPECT_GE(p.y(), 0) << cameraViewName(view);
      EXPECT_LE(p.y(), 720) << cameraViewName(view);
      EXPECT_GT(p.z(), -1);
      EXPECT_LT(p.z(), 1);
    }
  }
  // Z is up in the image except from the top, where Y is
  const Camera front = frameCamera(box, CameraView::Front, 1.0);
  EXPECT_LT(front.project(Vec3(0, 0, 0.2), 100, 100).y(), front.project(Vec3(0, 0, 0), 100, 100).y());
  const Camera top = frameCamera(box, CameraView::Top, 1.0);
  EXPECT_LT(top.project(Vec3(0, 0.3, 0), 100, 100).y(), top.project(Vec3(0, -0.3, 0), 100, 100).y());
}

TEST(Camera, ParsesViewsAndRejectsOthers) {
  EXPECT_EQ(parseCameraView("top"), CameraView::Top);
  EXPECT_EQ(parseCameraView("fit"), CameraView::Fit);
  try {
    parseCameraView("fisheye");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("--camera"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("fisheye"), std::string::npos);
  }
}

TEST(MeshGeometry, BoxIsFlatWithTwelveCreases) {
  const Mesh box = makeBox({0, 0, 0}, {1, 2, 3});
  const MeshGeometry g = prepareMeshGeometry(box);
  EXPECT_EQ(g.triangleCount(), 12u);
  EXPECT_EQ(g.edgeCount(), 12u);  // the face diagonals are flat
  for (size_t i = 0; i < g.normals.size(); i += 3) {
    const Vec3 n(g.normals[i], g.normals[i + 1], g.normals[i + 2]);
    EXPECT_NEAR(n.cwiseAbs().maxCoeff(), 1.0, 1e-6);  // axis-aligned: not smoothed across the creases
  }
}

TEST(MeshGeometry, SphereIsSmoothWithoutCreases) {
  const Mesh sphere = makeSphere(1.0, 16, 32);
  const MeshGeometry g = prepareMeshGeometry(sphere);
  EXPECT_EQ(g.edgeCount(), 0u);
  for (size_t i = 0; i < g.normals.size(); i += 3) {
    const Vec3 n(g.normals[i], g.normals[i + 1], g.normals[i + 2]);
    const Vec3 p(g.positions[i], g.positions[i + 1], g.positions[i + 2]);
    EXPECT_GT(n.dot(p.normalized()), 0.99);
  }
}

TEST(MeshGeometry, OpenPlaneDrawsItsBoundary) {
  const MeshGeometry g = prepareMeshGeometry(makePlane(1.0, 0.0, 2));
  EXPECT_EQ(g.edgeCount(), 8u);
}

TEST(Image, ComparisonCountsDifferingPixels) {
  Image a{4, 3, std::vector<uint8_t>(4 * 3 * 4, 100)};
  Image b = a;
  EXPECT_EQ(compareImages(a, b, 0).differing, 0u);
  b.rgba[4 * 5 + 1] = 180;  // one pixel, green channel
  b.rgba[4 * 7 + 2] = 110;  // below the threshold
  const ImageDiff d = compareImages(a, b, 20);
  EXPECT_EQ(d.differing, 1u);
  EXPECT_EQ(d.max_difference, 80);
  Image c{5, 3, std::vector<uint8_t>(5 * 3 * 4, 100)};
  EXPECT_FALSE(compareImages(a, c, 20).same_size);
}

TEST(Image, PngRoundTripAndErrors) {
  Image a{3, 2, {}};
  for (int i = 0; i < 3 * 2 * 4; ++i) a.rgba.push_back(uint8_t(i * 10));
  for (size_t i = 3; i < a.rgba.size(); i += 4) a.rgba[i] = 255;
  const std::string path = ::testing::TempDir() + "/roundtrip_" + std::to_string(::getpid()) + ".png";
  writePng(a, path);
  EXPECT_EQ(readPng(path).rgba, a.rgba);
  EXPECT_THROW(writePng(a, "/nonexistent-folder/x.png"), Error);
  EXPECT_FALSE(std::filesystem::exists("/nonexistent-folder/x.png"));
  EXPECT_THROW(readPng("/nonexistent-folder/x.png"), Error);
}

}  // namespace
}  // namespace settle::render
