// settle.placements/1 and settle.trace/1: round trips compare equal field by field; bad files name the file and key;
// failed writes leave nothing behind.

#include "settle/io/results_io.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>

#include "settle/error.h"
#include "settle/io/atomic_write.h"
#include "test_support.h"

namespace settle {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

Pose somePose(double angle, const Vec3& t) {
  Pose p = Pose::Identity();
  p.linear() = Eigen::AngleAxisd(angle, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  p.translation() = t;
  return p;
}

Contacts someContacts() {
  return {{Vec3(0.1, 0.2, 0.3), Vec3(0, 0, 1), ContactKind::VertexFace, 4, 7},
          {Vec3(-0.1, 1.0 / 3.0, 0), Vec3(0, 1, 0), ContactKind::EdgeEdge, -1, -1},
          {Vec3(1e-9, 0, 2), Vec3(1, 0, 0), ContactKind::FaceVertex, 2, 3}};
}

PlacementResult someResult() {
  PlacementResult r;
  r.backend = "cpu";
  r.device = "2 cores";
  r.object = "objects/mug.obj";
  r.area = "areas/bin.obj";
  r.gravity = Vec3(0, -1, 0);
  r.initial_positions = 1218;
  r.stable_count = 57;
  r.timing = {123.25, 4.5, 60.125, 30.0625, 20.03125, 100, 200, 300, 4000};
  for (int i = 0; i < 3; ++i) {
    Placement p;
    p.rank = i;
    p.quality = 0.9 - 0.1 * i;
    p.stable = i != 2;
    p.initial_position = 17 + i;
    p.orientation = i;
    p.trace_node = 123 * i;
    p.pose = somePose(0.3 * i + 0.1, Vec3(0.1 * i, -0.2, 0.7));
    p.contacts = someContacts();
    p.com = Vec3(0.01, 0.02, 0.03 * i);
    p.support_hull = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1.0 / 7.0, 0)};
    p.margin = 0.3 - 0.1 * i;  // radians; the last one's is negative (no area under the hull)
    p.level_margin = 0.2 / (i + 3);
    p.leaning = i == 1;
    r.placements.push_back(p);
  }
  return r;
}

Trace someTrace() {
  Trace t;
  t.planner = "placement";
  TraceNode root;
  root.id = 0;
  root.parent = -1;
  root.root = 3;
  root.depth = 0;
  root.step = TraceStep::Drop;
  root.pose = somePose(0.2, Vec3(0, 0, 1));
  TraceMotion drop;
  drop.direction = Vec3(0, 0, -1);
  drop.distance = 0.4321;
  drop.hit = true;
  root.motion = drop;
  root.contacts = someContacts();
  Stability s;
  s.stable = false;
  s.com = Vec3(0.1, 0.2, 0.3);
  s.com_projection = Vec3(0.1, 0.2, 0);
  s.plane_point = Vec3(0, 0, 0);
  s.plane_normal = Vec3(0, 0, 1);
  s.hull = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0)};
  s.failure_direction = Vec3(0.6, 0.8, 0);
  s.gravity = Vec3(0, 0, -1);
  s.leaning = true;
  s.sliding = true;
  s.cradled = true;
  s.reason = "centre of mass outside the hull";
  root.stability = s;
  root.quality = 0.25;
  root.outcome = TraceOutcome::Expanded;
  t.nodes.push_back(root);

  TraceNode child;
  child.id = 1;
  child.parent = 0;
  child.root = 3;
  child.depth = 1;
  child.step = TraceStep::RotateCcw;
  child.pose = somePose(-1.2, Vec3(0.5, 0, 0));
  child.joints = {{"finger_1", 0.5}, {"finger_2", -0.25}};
  TraceMotion turn;
  turn.rotation = true;
  turn.axis_point = Vec3(1, 0, 0);
  turn.axis = Vec3(0, 1, 0);
  turn.angle = 0.7;
  turn.hit = false;
  child.motion = turn;
  child.quality = 0;
  child.outcome = TraceOutcome::MaxDepth;
  child.note = "ran to its limit";
  t.nodes.push_back(child);

  TraceNode bare;  // no motion, no stability, no joints
  bare.id = 2;
  bare.parent = 0;
  bare.root = 3;
  bare.depth = 1;
  bare.step = TraceStep::FingerClose;
  bare.outcome = TraceOutcome::Rejected;
  t.nodes.push_back(bare);
  return t;
}

void expectSameContacts(const Contacts& a, const Contacts& b) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].point, b[i].point);
    EXPECT_EQ(a[i].normal, b[i].normal);
    EXPECT_EQ(a[i].kind, b[i].kind);
    EXPECT_EQ(a[i].moving_feature, b[i].moving_feature);
    EXPECT_EQ(a[i].fixed_feature, b[i].fixed_feature);
  }
}

class ResultsIoTest : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = test::freshTempDir("results_io_test"); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(dir_ / name) << text;
    return path(name);
  }
  fs::path dir_;
};

TEST_F(ResultsIoTest, PlacementsRoundTrip) {
  const PlacementResult a = someResult();
  writePlacements(a, path("r.json"));
  EXPECT_FALSE(fs::exists(path("r.json.tmp")));
  const PlacementResult b = readPlacements(path("r.json"));
  EXPECT_EQ(a.backend, b.backend);
  EXPECT_EQ(a.device, b.device);
  EXPECT_EQ(a.object, b.object);
  EXPECT_EQ(a.area, b.area);
  EXPECT_EQ(a.gravity, b.gravity);
  EXPECT_EQ(a.initial_positions, b.initial_positions);
  EXPECT_EQ(a.stable_count, b.stable_count);
  EXPECT_EQ(a.timing.total_ms, b.timing.total_ms);
  EXPECT_EQ(a.timing.first_stable_ms, b.timing.first_stable_ms);
  EXPECT_EQ(a.timing.translations_ms, b.timing.translations_ms);
  EXPECT_EQ(a.timing.rotations_ms, b.timing.rotations_ms);
  EXPECT_EQ(a.timing.contacts_ms, b.timing.contacts_ms);
  EXPECT_EQ(a.timing.translations, b.timing.translations);
  EXPECT_EQ(a.timing.rotations, b.timing.rotations);
  EXPECT_EQ(a.timing.contact_queries, b.timing.contact_queries);
  EXPECT_EQ(a.timing.nodes, b.timing.nodes);
  ASSERT_EQ(a.placements.size(), b.placements.size());
  for (size_t i = 0; i < a.placements.size(); ++i) {
    const Placement& p = a.placements[i];
    const Placement& q = b.placements[i];
    EXPECT_EQ(p.rank, q.rank);
    EXPECT_EQ(p.quality, q.quality);
    EXPECT_EQ(p.stable, q.stable);
    EXPECT_EQ(p.initial_position, q.initial_position);
    EXPECT_EQ(p.orientation, q.orientation);
    EXPECT_EQ(p.trace_node, q.trace_node);
    EXPECT_EQ(p.pose.matrix(), q.pose.matrix());  // exact: numbers are written with round-trip precision
    expectSameContacts(p.contacts, q.contacts);
    EXPECT_EQ(p.com, q.com);
    EXPECT_EQ(p.support_hull, q.support_hull);
    EXPECT_EQ(p.margin, q.margin);
    EXPECT_EQ(p.level_margin, q.level_margin);
    EXPECT_EQ(p.leaning, q.leaning);
  }
}

TEST_F(ResultsIoTest, PlacementsCarryTheirMargins) {
  const json j = toJson(someResult());
  const json& p = j["placements"][1];
  EXPECT_EQ(p["tipping_margin"].get<double>(), 0.3 - 0.1);
  EXPECT_EQ(p["level_margin"].get<double>(), 0.2 / 4);
  EXPECT_EQ(p["leaning"], true);
  EXPECT_EQ(j["placements"][0]["leaning"], false);
}

TEST_F(ResultsIoTest, PlacementsWithoutMarginsReadWithDefaults) {
  // a file from before the margins were written
  json j = toJson(someResult());
  for (json& p : j["placements"]) p.erase("tipping_margin"), p.erase("level_margin"), p.erase("leaning");
  const PlacementResult r = placementsFromJson(j, "old.json");
  ASSERT_EQ(r.placements.size(), 3u);
  for (const Placement& p : r.placements) {
    EXPECT_EQ(p.margin, 0);
    EXPECT_EQ(p.level_margin, 0);
    EXPECT_FALSE(p.leaning);
  }
  EXPECT_EQ(r.placements[2].quality, someResult().placements[2].quality);
}

TEST_F(ResultsIoTest, PlacementsFollowTheContract) {
  PlacementResult a = someResult();
  a.timing.first_stable_ms = -1;  // none found
  const json j = toJson(a);
  EXPECT_EQ(j["schema"], "settle.placements/1");
  EXPECT_TRUE(j["timing_ms"]["first_stable"].is_null());
  EXPECT_EQ(j["counts"]["nodes"], 4000);
  const json& pose = j["placements"][1]["pose"];  // 4x4 row-major nested
  ASSERT_EQ(pose.size(), 4u);
  EXPECT_EQ(pose[0][3].get<double>(), 0.1);
  EXPECT_EQ(pose[2][3].get<double>(), 0.7);
  EXPECT_EQ(pose[3], json::array({0, 0, 0, 1}));
  EXPECT_EQ(pose[0][1].get<double>(), a.placements[1].pose.matrix()(0, 1));
  EXPECT_EQ(j["placements"][0]["contacts"][1]["kind"], "edge_edge");
  writePlacements(a, path("r.json"));
  EXPECT_EQ(readPlacements(path("r.json")).timing.first_stable_ms, -1);
}

TEST_F(ResultsIoTest, TraceRoundTrip) {
  Trace a = someTrace();
  a.gripper = "grippers/sdh.urdf";
  a.hand = "hands/schunk_sdh.hand.json";
  writeTrace(a, path("t.json"));
  const Trace b = readTrace(path("t.json"));
  EXPECT_EQ(a.planner, b.planner);
  EXPECT_EQ(a.gripper, b.gripper);
  EXPECT_EQ(a.hand, b.hand);
  EXPECT_FALSE(toJson(someTrace()).contains("hand"));
  EXPECT_FALSE(toJson(someTrace()).contains("gripper"));  // a placement trace names none
  ASSERT_EQ(a.nodes.size(), b.nodes.size());
  for (size_t i = 0; i < a.nodes.size(); ++i) {
    const TraceNode& n = a.nodes[i];
    const TraceNode& m = b.nodes[i];
    EXPECT_EQ(n.id, m.id);
    EXPECT_EQ(n.parent, m.parent);
    EXPECT_EQ(n.root, m.root);
    EXPECT_EQ(n.depth, m.depth);
    EXPECT_EQ(n.step, m.step);
    EXPECT_EQ(n.pose.matrix(), m.pose.matrix());
    EXPECT_EQ(n.joints, m.joints);
    ASSERT_EQ(n.motion.has_value(), m.motion.has_value());
    if (n.motion) {
      EXPECT_EQ(n.motion->rotation, m.motion->rotation);
      EXPECT_EQ(n.motion->direction, m.motion->direction);
      EXPECT_EQ(n.motion->distance, m.motion->distance);
      EXPECT_EQ(n.motion->axis_point, m.motion->axis_point);
      EXPECT_EQ(n.motion->axis, m.motion->axis);
      EXPECT_EQ(n.motion->angle, m.motion->angle);
      EXPECT_EQ(n.motion->hit, m.motion->hit);
    }
    expectSameContacts(n.contacts, m.contacts);
    ASSERT_EQ(n.stability.has_value(), m.stability.has_value());
    if (n.stability) {
      const Stability& s = *n.stability;
      const Stability& t = *m.stability;
      EXPECT_EQ(s.stable, t.stable);
      EXPECT_EQ(s.com, t.com);
      EXPECT_EQ(s.com_projection, t.com_projection);
      EXPECT_EQ(s.plane_point, t.plane_point);
      EXPECT_EQ(s.plane_normal, t.plane_normal);
      EXPECT_EQ(s.hull, t.hull);
      EXPECT_EQ(s.failure_direction, t.failure_direction);
      EXPECT_EQ(s.gravity, t.gravity);
      EXPECT_EQ(s.leaning, t.leaning);
      EXPECT_EQ(s.sliding, t.sliding);
      EXPECT_EQ(s.cradled, t.cradled);
      EXPECT_EQ(s.reason, t.reason);
    }
    EXPECT_EQ(n.quality, m.quality);
    EXPECT_EQ(n.outcome, m.outcome);
    EXPECT_EQ(n.note, m.note);
  }
}

TEST_F(ResultsIoTest, TraceFollowsTheContract) {
  const json j = toJson(someTrace());
  EXPECT_EQ(j["schema"], "settle.trace/1");
  EXPECT_EQ(j["planner"], "placement");
  const json& n = j["nodes"];
  EXPECT_EQ(n[0]["step"], "drop");
  EXPECT_EQ(n[1]["step"], "rotate_ccw");
  EXPECT_EQ(n[2]["step"], "finger_close");
  EXPECT_EQ(n[1]["outcome"], "max_depth");
  EXPECT_EQ(n[0]["motion"]["type"], "translate");
  EXPECT_EQ(n[0]["motion"]["distance"], 0.4321);
  EXPECT_EQ(n[1]["motion"]["type"], "rotate");
  EXPECT_EQ(n[1]["motion"]["axis"], json::array({0.0, 1.0, 0.0}));
  EXPECT_TRUE(n[2]["motion"].is_null());
  EXPECT_TRUE(n[2]["stability"].is_null());
  EXPECT_FALSE(n[0].contains("joints"));  // only when non-empty
  EXPECT_EQ(n[1]["joints"]["finger_2"], -0.25);
  EXPECT_EQ(n[0]["stability"]["plane"]["normal"], json::array({0.0, 0.0, 1.0}));
  EXPECT_EQ(n[0]["stability"]["failure_direction"][1], 0.8);
  EXPECT_EQ(n[0]["parent"], -1);
  // what a file holds parses with a plain JSON reader too
  writeTrace(someTrace(), path("t.json"));
  std::ifstream in(path("t.json"));
  EXPECT_EQ(json::parse(in), j);
}

TEST(TraceNames, EveryNameRoundTrips) {
  for (TraceStep s : {TraceStep::Drop, TraceStep::Translate, TraceStep::RotateCw, TraceStep::RotateCcw,
                      TraceStep::BaseTranslate, TraceStep::BaseRotate, TraceStep::FingerClose})
    EXPECT_EQ(parseTraceStep(traceStepName(s)), s);
  for (TraceOutcome o : {TraceOutcome::Stable, TraceOutcome::Expanded, TraceOutcome::MaxDepth, TraceOutcome::NoContact,
                         TraceOutcome::Rejected})
    EXPECT_EQ(parseTraceOutcome(traceOutcomeName(o)), o);
  EXPECT_EQ(traceStepName(TraceStep::BaseTranslate), "base_translate");
  EXPECT_EQ(traceOutcomeName(TraceOutcome::NoContact), "no_contact");
  EXPECT_THROW(parseTraceStep("fly"), Error);
  EXPECT_THROW(parseTraceOutcome("Stable"), Error);
}

/// The message reading a placements document edited by `edit` throws.
std::string placementsError(const fs::path& dir, const std::function<void(json&)>& edit) {
  json j = toJson(someResult());
  edit(j);
  const std::string p = (dir / "bad.json").string();
  std::ofstream(p) << j.dump();
  try {
    readPlacements(p);
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

std::string traceError(const fs::path& dir, const std::function<void(json&)>& edit) {
  json j = toJson(someTrace());
  edit(j);
  const std::string p = (dir / "bad.json").string();
  std::ofstream(p) << j.dump();
  try {
    readTrace(p);
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

TEST_F(ResultsIoTest, BadPlacementsNameFileAndKey) {
  const std::string file = path("bad.json");
  auto expectError = [&](const std::function<void(json&)>& edit, const std::string& key) {
    const std::string m = placementsError(dir_, edit);
    EXPECT_EQ(m.rfind(file + ": " + key + ": ", 0), 0u) << m;
  };
  expectError([](json& j) { j["schema"] = "settle.trace/1"; }, "schema");
  expectError([](json& j) { j.erase("schema"); }, "schema");
  expectError([](json& j) { j.erase("stable_count"); }, "stable_count");
  expectError([](json& j) { j["timing_ms"].erase("total"); }, "timing_ms.total");
  expectError([](json& j) { j["counts"]["nodes"] = -3; }, "counts.nodes");
  expectError([](json& j) { j["placements"][1].erase("pose"); }, "placements[1].pose");
  expectError([](json& j) { j["placements"][1]["quality"] = "high"; }, "placements[1].quality");
  expectError([](json& j) { j["placements"][0]["pose"][2][1] = true; }, "placements[0].pose[2][1]");
  expectError([](json& j) { j["placements"][0]["pose"][0][0] = 2.0; }, "placements[0].pose");
  expectError([](json& j) { j["placements"][2]["contacts"][1]["kind"] = "corner"; }, "placements[2].contacts[1].kind");
  expectError(
      [](json& j) {
        j["placements"][2]["support_hull"][0] = json::array({1, 2});
      },
      "placements[2].support_hull[0]");
  expectError([](json& j) { j["placements"][0]["stable"] = 1; }, "placements[0].stable");
  expectError([](json& j) { j["placements"][1]["tipping_margin"] = "steep"; }, "placements[1].tipping_margin");
  expectError([](json& j) { j["placements"][2]["level_margin"] = nullptr; }, "placements[2].level_margin");
  expectError([](json& j) { j["placements"][0]["leaning"] = 0; }, "placements[0].leaning");
  expectError([](json& j) { j["placements"] = json::object(); }, "placements");
  expectError([](json& j) { j = json::array(); }, "(top level)");
  EXPECT_EQ(placementsError(dir_, [](json&) {}), "(no error)");
}

TEST_F(ResultsIoTest, BadTracesNameFileAndKey) {
  const std::string file = path("bad.json");
  auto expectError = [&](const std::function<void(json&)>& edit, const std::string& key) {
    const std::string m = traceError(dir_, edit);
    EXPECT_EQ(m.rfind(file + ": " + key + ": ", 0), 0u) << m;
  };
  expectError([](json& j) { j["schema"] = "settle.placements/1"; }, "schema");
  expectError([](json& j) { j.erase("planner"); }, "planner");
  expectError([](json& j) { j["nodes"][1].erase("depth"); }, "nodes[1].depth");
  expectError([](json& j) { j["nodes"][1]["depth"] = 1.5; }, "nodes[1].depth");
  expectError([](json& j) { j["nodes"][0]["step"] = "jump"; }, "nodes[0].step");
  expectError([](json& j) { j["nodes"][0]["outcome"] = 3; }, "nodes[0].outcome");
  expectError([](json& j) { j["nodes"][0]["motion"]["type"] = "slide"; }, "nodes[0].motion.type");
  expectError([](json& j) { j["nodes"][1]["motion"].erase("axis"); }, "nodes[1].motion.axis");
  expectError([](json& j) { j["nodes"][0]["stability"]["plane"].erase("normal"); }, "nodes[0].stability.plane.normal");
  expectError([](json& j) { j["nodes"][0]["stability"]["leaning"] = "yes"; }, "nodes[0].stability.leaning");
  expectError([](json& j) { j["nodes"][0].erase("stability"); }, "nodes[0].stability");
  expectError([](json& j) { j["nodes"][1]["joints"]["finger_1"] = "open"; }, "nodes[1].joints.finger_1");
  expectError([](json& j) { j["nodes"][2]["pose"] = json::array({1, 2, 3}); }, "nodes[2].pose");
  expectError([](json& j) { j["gripper"] = 7; }, "gripper");
  // readers walk from a node to its root: ids out of order, or a parent not before its child (a loop), are errors
  expectError([](json& j) { j["nodes"][1]["id"] = 5; }, "nodes[1].id");
  expectError([](json& j) { j["nodes"][1]["parent"] = 1; }, "nodes[1].parent");
  expectError([](json& j) { j["nodes"][0]["parent"] = 2; }, "nodes[0].parent");
  expectError([](json& j) { j["nodes"][2]["parent"] = -2; }, "nodes[2].parent");
  EXPECT_EQ(traceError(dir_, [](json&) {}), "(no error)");
}

TEST_F(ResultsIoTest, UnreadableFilesNameTheFile) {
  const std::string missing = path("missing.json");
  try {
    readPlacements(missing);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).rfind(missing + ": ", 0), 0u) << e.what();
  }
  const std::string broken = write("broken.json", "{\"schema\": ");
  try {
    readTrace(broken);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(broken + ": malformed JSON"), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
  }
}

TEST_F(ResultsIoTest, FailedWriteLeavesNoFile) {
  // a value JSON cannot hold: nothing is written, and an earlier file stays as it was
  PlacementResult bad = someResult();
  bad.placements[1].quality = std::numeric_limits<double>::quiet_NaN();
  try {
    writePlacements(bad, path("r.json"));
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), path("r.json") + ": placements[1].quality: not a finite number");
  }
  EXPECT_FALSE(fs::exists(path("r.json")));
  EXPECT_FALSE(fs::exists(path("r.json.tmp")));

  writePlacements(someResult(), path("r.json"));
  const auto before = fs::file_size(path("r.json"));
  EXPECT_THROW(writePlacements(bad, path("r.json")), Error);
  EXPECT_EQ(fs::file_size(path("r.json")), before);
  EXPECT_EQ(readPlacements(path("r.json")).placements.size(), 3u);

  // a folder that does not exist
  EXPECT_THROW(writeTrace(someTrace(), path("no/such/dir/t.json")), Error);
  EXPECT_FALSE(fs::exists(path("no")));

  // the rename fails (the target is a folder): the temporary file is removed
  fs::create_directories(dir_ / "taken");
  EXPECT_THROW(writeTrace(someTrace(), path("taken")), Error);
  EXPECT_TRUE(fs::is_directory(dir_ / "taken"));
  EXPECT_FALSE(fs::exists(path("taken.tmp")));

  // a read-only file (test data, a result kept for reference) is not replaced, though its folder is writable and
  // the tests may run as root, whom permissions do not stop
  const std::string kept = write("kept.obj", "v 0 0 0\n");
  fs::permissions(kept, fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read);
  try {
    writePlacements(someResult(), kept);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), kept + ": cannot write: the file is read-only; not replaced");
  }
  EXPECT_THROW(requireWritable(kept), Error);
  EXPECT_FALSE(fs::exists(kept + ".tmp"));
  std::ifstream in(kept);
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), "v 0 0 0\n");
  fs::permissions(kept, fs::perms::owner_write, fs::perm_options::add);
  EXPECT_NO_THROW(requireWritable(kept));
}

}  // namespace
}  // namespace settle
