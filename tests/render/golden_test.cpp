// Golden images: fixed scenes rendered with OSMesa at 320x240 and compared with tests/images/*.png.
// Regenerate after an intended change with:  SETTLE_UPDATE_GOLDEN=1 ctest -L render   (then look at the PNGs).
// A pixel differs when one channel moves by more than kChannelThreshold; a picture fails above kMaxDiffering pixels,
// loose enough for llvmpipe's rasterisation to change between versions, tight enough that a missing marker fails
// (the tests below that remove or move one element prove it).
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <memory>

#include <gtest/gtest.h>

#include "render/test_scenes.h"
#include "settle/error.h"
#include "settle/render/gl/renderer.h"
#include "test_support.h"

namespace settle::render {
namespace {

namespace fs = std::filesystem;

constexpr int kWidth = 320, kHeight = 240;
constexpr int kChannelThreshold = 64;
constexpr size_t kMaxDiffering = 40;  // 0.05% of the pixels

class GoldenTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    context_ = createContext("osmesa");
    renderer_ = std::make_unique<Renderer>(*context_);
  }
  static void TearDownTestSuite() {
    renderer_.reset();
    context_.reset();
  }

  static Image render(const DrawList& list, CameraView view = CameraView::Fit) {
    return renderer_->render(list, frameCamera(list.bounds(), view, double(kWidth) / kHeight), {kWidth, kHeight, 4});
  }

  static fs::path goldenPath(const std::string& name) {
    return fs::path(SETTLE_SOURCE_DIR) / "tests" / "images" / (name + ".png");
  }

  static ImageDiff compareWithGolden(const Image& image, const std::string& name) {
    return compareImages(image, readPng(goldenPath(name).string()), kChannelThreshold);
  }

  /// Passes when the image matches tests/images/NAME.png; writes it there under SETTLE_UPDATE_GOLDEN=1.
  static void expectGolden(const Image& image, const std::string& name) {
    const fs::path golden = goldenPath(name);
    if (std::getenv("SETTLE_UPDATE_GOLDEN")) {
      writePng(image, golden.string());
      std::printf("updated %s\n", golden.c_str());
      return;
    }
    ASSERT_TRUE(fs::exists(golden)) << golden << " is missing: run with SETTLE_UPDATE_GOLDEN=1 to create it";
    const Image reference = readPng(golden.string());
    const ImageDiff diff = compareImages(image, reference, kChannelThreshold);
    if (diff.differing > kMaxDiffering) {  // leave the evidence beside the test's working directory
      writePng(image, (fs::current_path() / (name + ".actual.png")).string());
      if (diff.same_size) writePng(diffImage(image, reference), (fs::current_path() / (name + ".diff.png")).string());
    }
    EXPECT_TRUE(diff.same_size);
    EXPECT_LE(diff.differing, kMaxDiffering) << name << ": " << diff.differing << " pixels differ (max channel "
                                             << diff.max_difference << "); see " << name << ".actual.png";
  }

  static std::unique_ptr<GlContext> context_;
  static std::unique_ptr<Renderer> renderer_;
};

std::unique_ptr<GlContext> GoldenTest::context_;
std::unique_ptr<Renderer> GoldenTest::renderer_;

TEST_F(GoldenTest, CubeOnPlane) { expectGolden(render(buildDrawList(test::cubeOnPlane())), "cube_on_plane"); }

TEST_F(GoldenTest, CubeOnPlaneFromAbove) {
  expectGolden(render(buildDrawList(test::cubeOnPlane()), CameraView::Top), "cube_on_plane_top");
}

TEST_F(GoldenTest, YupCentimetres) {
  expectGolden(render(buildDrawList(test::yupCentimetreScene(fs::path(::testing::TempDir()) / ("golden_yup_" + std::to_string(::getpid()))))),
               "yup_centimetres");
}

TEST_F(GoldenTest, MustardBottleInBusBin) {
  SETTLE_REQUIRE_DATA();
  expectGolden(render(buildDrawList(test::mustardInBin(test::dataDir())), CameraView::Iso), "mustard_in_busbin");
}

// The comparison must be able to fail: the same scene missing one element, or with one moved, must differ.
class GoldenSensitivity : public GoldenTest {
 protected:
  void SetUp() override {
    if (!fs::exists(goldenPath("cube_on_plane")) || std::getenv("SETTLE_UPDATE_GOLDEN"))
      GTEST_SKIP() << "needs tests/images/cube_on_plane.png";
  }
};

TEST_F(GoldenSensitivity, MissingContactsFail) {
  DrawList list = buildDrawList(test::cubeOnPlane());
  const DrawList full = list;
  list.points.erase(list.points.begin(), list.points.begin() + 4);  // the contact spheres come first
  list.arrows.erase(list.arrows.begin(), list.arrows.begin() + 4);  // and their normals
  // keep the framing of the full scene so that only the contacts change
  const Image image = renderer_->render(list, frameCamera(full.bounds(), CameraView::Fit, double(kWidth) / kHeight),
                                        {kWidth, kHeight, 4});
  EXPECT_GT(compareWithGolden(image, "cube_on_plane").differing, 2 * kMaxDiffering);
}

TEST_F(GoldenSensitivity, MissingSupportPolygonFails) {
  DrawList list = buildDrawList(test::cubeOnPlane());
  list.polygons.clear();
  EXPECT_GT(compareWithGolden(render(list), "cube_on_plane").differing, 2 * kMaxDiffering);
}

TEST_F(GoldenSensitivity, MovedObjectFails) {
  render::SceneContent content = test::cubeOnPlane();
  content.object->pose.translation() = Vec3(0.01, 0, 0);  // 1 cm
  DrawList list = buildDrawList(content);
  const Image image = renderer_->render(
      list, frameCamera(buildDrawList(test::cubeOnPlane()).bounds(), CameraView::Fit, double(kWidth) / kHeight),
      {kWidth, kHeight, 4});
  EXPECT_GT(compareWithGolden(image, "cube_on_plane").differing, 2 * kMaxDiffering);
}

TEST_F(GoldenSensitivity, SameSceneRenderedTwiceIsIdentical) {
  const DrawList list = buildDrawList(test::cubeOnPlane());
  const ImageDiff diff = compareImages(render(list), render(list), 0);
  EXPECT_EQ(diff.differing, 0u);
}

}  // namespace
}  // namespace settle::render

namespace settle::render {
namespace {

// The same GL code through a window: run under `xvfb-run -a ctest -L render` to cover it headless.
TEST(GlfwContext, RendersLikeOsmesa) {
  if (!std::getenv("DISPLAY")) GTEST_SKIP() << "no DISPLAY (run under xvfb-run)";
  const DrawList list = buildDrawList(test::cubeOnPlane());
  const Camera camera = frameCamera(list.bounds(), CameraView::Fit, double(kWidth) / kHeight);
  auto glfw = createContext("glfw", {kWidth, kHeight, false, "test"});
  Image through_glfw;
  {
    Renderer renderer(*glfw);
    through_glfw = renderer.render(list, camera, {kWidth, kHeight, 4});
  }
  auto osmesa = createContext("osmesa");
  Renderer renderer(*osmesa);
  EXPECT_LE(compareImages(through_glfw, renderer.render(list, camera, {kWidth, kHeight, 4}), kChannelThreshold).differing,
            kMaxDiffering);
}

TEST(Contexts, UnknownNameIsAnError) { EXPECT_THROW(createContext("vulkan"), Error); }

}  // namespace
}  // namespace settle::render
