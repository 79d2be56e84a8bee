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
  p.pose.translation() = Vec3(0.45, 0.45, 1.0);  // area file frame: the block's top is z = 1 there
  p.contacts = {{Vec3(0.5, 0.5, 1), Vec3(0, 0, 1), ContactKind::VertexFace}};
  p.support_hull = {Vec3(0.5, 0.5, 1), Vec3(0.51, 0.5, 1), Vec3(0.51, 0.51, 1)};
  p.com = Vec3(0.505, 0.505, 1.005);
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

  const fs::path out2 = dir_ / "out2";
  expectFailure(settle("snapshot --scene " + s + " --placements " + file + " --placement 1 --out " + out2.string()),
                "result.json: --placement 1: the file has 1 placements", out2);
  expectFailure(settle("snapshot --scene " + s + " --placements " + file + " --out " + out2.string()),
                "--placements and --placement go together", out2);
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
