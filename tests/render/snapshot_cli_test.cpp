// `settle snapshot` end to end: a picture from a scene and from the quick look, and bad input that fails with a
// one-line message naming the file or option, a non-zero exit and no PNG.
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "render/snapshot_cli_support.h"
#include "settle/io/results_io.h"
#include "settle/render/image.h"

namespace settle {
namespace {

namespace fs = std::filesystem;
using test::CliRun;
using test::settle;
using test::SnapshotCli;

TEST_F(SnapshotCli, SceneWritesScenePng) {
  const std::string s = scene(R"({"schema": "settle.scene/1", "object": {"mesh": "cube.obj", "scale": 0.1}})");
  const fs::path out = dir_ / "out";
  const CliRun r = settle("snapshot --scene " + s + " --out " + out.string() + " --width 200 --height 150 --camera top");
  ASSERT_EQ(r.code, 0) << r.output;
  const render::Image image = render::readPng((out / "scene.png").string());
  EXPECT_EQ(image.width, 200);
  EXPECT_EQ(image.height, 150);
  // the green object is in the picture
  size_t green = 0;
  for (size_t i = 0; i < image.rgba.size(); i += 4)
    green += image.rgba[i + 1] > image.rgba[i] + 40 && image.rgba[i + 1] > image.rgba[i + 2] + 40;
  EXPECT_GT(green, 500u);
}

TEST_F(SnapshotCli, QuickLookWritesThePng) {
  const fs::path out = dir_ / "look.png";
  const CliRun r = settle("snapshot --object " + cube_ + " --area " + cube_ + " --scale 0.01 --up y --pose " +
                       "1,0,0,0.02,0,1,0,0,0,0,1,0.01,0,0,0,1 --out " + out.string() + " --width 160 --height 120");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(render::readPng(out.string()).width, 160);
}

// A placement of a result drawn in its scene: the picture and its close-up, the object green in both and larger in the
// close-up; a rank the file lacks is an error naming the file, with no PNG.
TEST_F(SnapshotCli, PlacementOfAResult) {
  const std::string s = scene(R"({"schema": "settle.scene/1", "object": {"mesh": "cube.obj", "scale": 0.1},
    "area": {"mesh": "cube.obj", "pose": [[1, 0, 0, -0.5], [0, 1, 0, -0.5], [0, 0, 1, -1], [0, 0, 0, 1]]},
    "gravity": [0, 0, -1]})");
  PlacementResult result;
  Placement p;
  p.stable = true;
  p.quality = 0.5;
  p.pose.translation() = Vec3(-0.05, -0.05, 0);  // the world: the block's top is z = 0 there
  p.contacts = {{Vec3(0, 0, 0), Vec3(0, 0, 1), ContactKind::VertexFace}};
  p.support_hull = {Vec3(0, 0, 0), Vec3(0.01, 0, 0), Vec3(0.01, 0.01, 0)};
  p.com = Vec3(0.005, 0.005, 0.005);
  result.placements = {p};
  const std::string file = (dir_ / "result.json").string();
  writePlacements(result, file);
  const fs::path out = dir_ / "out";
  const CliRun r = settle("snapshot --scene " + s + " --placements " + file + " --placement 0 --out " + out.string() +
                          " --width 200 --height 150");
  ASSERT_EQ(r.code, 0) << r.output;
  auto green = [](const render::Image& image) {
    size_t n = 0;
    for (size_t i = 0; i < image.rgba.size(); i += 4)
      n += image.rgba[i + 1] > image.rgba[i] + 40 && image.rgba[i + 1] > image.rgba[i + 2] + 40;
    return n;
  };
  const size_t wide = green(render::readPng((out / "placement_0.png").string()));
  const size_t close = green(render::readPng((out / "placement_0_close.png").string()));
  EXPECT_GT(wide, 0u);
  EXPECT_GT(close, 4 * wide);
  EXPECT_FALSE(fs::exists(out / "scene.png"));

  // --friction-cones draws the contact's cone in its slate blue, absent without
  auto slate = [](const render::Image& image) {
    size_t n = 0;
    for (size_t i = 0; i < image.rgba.size(); i += 4)
      n += std::abs(image.rgba[i] - 77) < 30 && std::abs(image.rgba[i + 1] - 77) < 30 && image.rgba[i + 2] > 150;
    return n;
  };
  EXPECT_EQ(slate(render::readPng((out / "placement_0_close.png").string())), 0u);
  const fs::path coned = dir_ / "coned";
  ASSERT_EQ(settle("snapshot --scene " + s + " --placements " + file + " --placement 0 --out " + coned.string() +
                   " --width 200 --height 150 --friction-cones 0.5")
                .code,
            0);
  EXPECT_GT(slate(render::readPng((coned / "placement_0_close.png").string())), 20u);

  const fs::path out2 = dir_ / "out2";
  expectFailure(settle("snapshot --scene " + s + " --placements " + file + " --placement 1 --out " + out2.string()),
                "result.json: --placement 1: the file has 1 placements", out2);
  expectFailure(settle("snapshot --scene " + s + " --placements " + file + " --out " + out2.string()),
                "--placements and --placement go together", out2);
}

// What settle place --scene writes lies in the scene's world, the area at its scene pose: settle validate holds it
// there, and settle snapshot draws it where a scene with the object at that pose draws it.
TEST_F(SnapshotCli, PlacementsLieInTheScenesWorld) {
  const std::string s = scene(R"({"schema": "settle.scene/1", "object": {"mesh": "cube.obj", "scale": 0.1},
    "area": {"mesh": "cube.obj", "pose": [[1, 0, 0, -0.3], [0, 1, 0, 0.2], [0, 0, 1, -1], [0, 0, 0, 1]]},
    "gravity": [0, 0, -1]})");
  const std::string result = (dir_ / "result.json").string();
  const CliRun placed = settle("place --scene " + s + " --triangles 0 --spacing 0.3 --top 1 --out " + result);
  ASSERT_EQ(placed.code, 0) << placed.output;
  const Pose pose = readPlacements(result).placements.at(0).pose;
  EXPECT_NEAR(pose.translation().z(), 0.0, 0.06) << "the block's top is at z = 0 in the world";
  const CliRun held = settle("validate --scene " + s + " --result " + result + " --top 1");
  EXPECT_NE(held.output.find("held: 1 of 1"), std::string::npos) << held.output;

  const fs::path out = dir_ / "out";
  ASSERT_EQ(settle("snapshot --scene " + s + " --placements " + result + " --placement 0 --camera front --out " +
                   out.string() + " --width 320 --height 240")
                .code,
            0);
  std::string rows;
  for (int r = 0; r < 4; ++r) {
    rows += r ? ", [" : "[";
    for (int c = 0; c < 4; ++c) rows += (c ? ", " : "") + std::to_string(pose.matrix()(r, c));
    rows += "]";
  }
  const std::string at = (dir_ / "at.json").string();
  std::ofstream(at) << R"({"schema": "settle.scene/1", "object": {"mesh": "cube.obj", "scale": 0.1, "pose": [)" +
                           rows + R"(]}, "area": {"mesh": "cube.obj", "pose": [[1, 0, 0, -0.3], [0, 1, 0, 0.2],
                           [0, 0, 1, -1], [0, 0, 0, 1]]}, "gravity": [0, 0, -1]})";
  const fs::path there = dir_ / "there";
  ASSERT_EQ(settle("snapshot --scene " + at + " --camera front --out " + there.string() + " --width 320 --height 240")
                .code,
            0);
  const test::ColourBlob drawn = test::greenBlob(render::readPng((out / "placement_0.png").string()));
  const test::ColourBlob scene_drawn = test::greenBlob(render::readPng((there / "scene.png").string()));
  ASSERT_GT(scene_drawn.count, 30u);
  // a few pixels for the contacts and support polygon drawn over the object; the area's pose applied twice would
  // put it a metre lower, off the block
  EXPECT_NEAR(drawn.x, scene_drawn.x, 8.0);
  EXPECT_NEAR(drawn.y, scene_drawn.y, 8.0);
}

TEST_F(SnapshotCli, MissingMesh) {
  const std::string s = scene(R"({"schema": "settle.scene/1", "object": {"mesh": "nothere.obj"}})");
  expectFailure(settle("snapshot --scene " + s + " --out " + (dir_ / "out").string()), "object.mesh", dir_ / "out");
}

TEST_F(SnapshotCli, UnreadableMesh) {
  std::ofstream(dir_ / "junk.obj") << "not a mesh at all\n";
  const std::string s = scene(R"({"schema": "settle.scene/1", "object": {"mesh": "junk.obj"}})");
  expectFailure(settle("snapshot --scene " + s + " --out " + (dir_ / "out").string()), "junk.obj", dir_ / "out");
}

TEST_F(SnapshotCli, MalformedJson) {
  const std::string s = scene(R"({"schema": "settle.scene/1", "object": )");
  expectFailure(settle("snapshot --scene " + s + " --out " + (dir_ / "out").string()), "scene.json: malformed JSON",
                dir_ / "out");
}

TEST_F(SnapshotCli, UnknownCamera) {
  const std::string s = scene(R"({"schema": "settle.scene/1", "object": {"mesh": "cube.obj"}})");
  expectFailure(settle("snapshot --scene " + s + " --out " + (dir_ / "out").string() + " --camera fisheye"),
                "--camera", dir_ / "out");
}

TEST_F(SnapshotCli, UnwritableOutput) {
  const fs::path out = dir_ / "no" / "such" / "folder" / "look.png";
  expectFailure(settle("snapshot --object " + cube_ + " --out " + out.string()), "does not exist", dir_ / "no");
}

TEST_F(SnapshotCli, OutputFolderIsAFile) {
  const std::string s = scene(R"({"schema": "settle.scene/1", "object": {"mesh": "cube.obj"}})");
  std::ofstream(dir_ / "file") << "x";
  const CliRun r = settle("snapshot --scene " + s + " --out " + (dir_ / "file").string());
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.output.find("file"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir_ / "file" / "scene.png"));
}

TEST_F(SnapshotCli, SceneAndObjectTogether) {
  const std::string s = scene(R"({"schema": "settle.scene/1", "object": {"mesh": "cube.obj"}})");
  expectFailure(settle("snapshot --scene " + s + " --object " + cube_ + " --out " + (dir_ / "out").string()),
                "either --scene or --object", dir_ / "out");
}

TEST_F(SnapshotCli, BadPoseAndUp) {
  expectFailure(settle("snapshot --object " + cube_ + " --pose 1,2,3 --out " + (dir_ / "a.png").string()), "--pose",
                dir_ / "a.png");
  expectFailure(settle("snapshot --object " + cube_ + " --up w --out " + (dir_ / "a.png").string()), "--up",
                dir_ / "a.png");
}

TEST_F(SnapshotCli, ErrorsAreOneLine) {
  const std::string s = scene(R"({"schema": "settle.scene/1", "object": {"mesh": "nothere.obj"}})");
  const CliRun r = settle("snapshot --scene " + s + " --out " + (dir_ / "out").string());
  EXPECT_EQ(r.output.find('\n'), r.output.size() - 1) << r.output;
}

}  // namespace
}  // namespace settle
