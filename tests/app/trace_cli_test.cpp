// `settle trace info`: a trace read as text, on a small trace written here: the counts of the summary, the path to a
// node root first, one tree's nodes, and bad requests as one-line errors.
#include <cctype>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cli_support.h"
#include "settle/io/results_io.h"
#include "test_support.h"

namespace settle::test {
namespace {

namespace fs = std::filesystem;

// Two trees: initial position 0 (a drop, a turn that ran to its limit, a turn to a stable pose) and 1 (a drop that
// was rejected).
Trace smallTrace() {
  Trace t;
  t.planner = "placement";
  auto node = [&](int parent, int root, TraceStep step, TraceOutcome outcome, std::string note) {
    TraceNode n;
    n.id = static_cast<int>(t.nodes.size());
    n.parent = parent;
    n.root = root;
    n.depth = parent < 0 ? 0 : t.nodes[parent].depth + 1;
    n.step = step;
    n.outcome = outcome;
    n.note = std::move(note);
    const bool hit = outcome == TraceOutcome::Stable;
    n.motion = step == TraceStep::Drop ? TraceMotion::translation(Vec3(0, 0, -1), 0.0425, true)
                                       : TraceMotion::turn(Vec3::Zero(), Vec3::UnitX(), 0.5, hit);
    t.nodes.push_back(n);
  };
  node(-1, 0, TraceStep::Drop, TraceOutcome::Expanded, "the support contacts span no area");
  node(0, 0, TraceStep::RotateCw, TraceOutcome::MaxDepth, "the support contacts span no area");
  node(0, 0, TraceStep::RotateCcw, TraceOutcome::Stable, "");
  t.nodes[2].quality = 0.75;
  node(-1, 1, TraceStep::Drop, TraceOutcome::Rejected, "dropped through a hole");
  return t;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

std::vector<std::string> words(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream in(line);
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

class TraceCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = freshTempDir("settle_trace_cli");
    file_ = (dir_ / "t.json").string();
    writeTrace(smallTrace(), file_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
  std::string file_;
};

TEST_F(TraceCli, SummaryCountsTreesStepsOutcomesAndNotes) {
  const CliOutcome r = runSettle("trace info " + file_);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("nodes     4 in 2 trees from 2 initial positions, deepest 1"), std::string::npos) << r.out;
  // the table: a row per step present, columns stable expanded max_depth no_contact rejected
  bool drop = false, cw = false;
  for (const std::string& line : lines(r.out)) {
    const std::vector<std::string> w = words(line);
    if (!w.empty() && w[0] == "drop") {
      drop = true;
      EXPECT_EQ(w, (std::vector<std::string>{"drop", "2", "0", "1", "0", "0", "1"}));
    }
    if (!w.empty() && w[0] == "rotate_cw") {
      cw = true;
      EXPECT_EQ(w, (std::vector<std::string>{"rotate_cw", "1", "0", "0", "1", "0", "0"}));
    }
    EXPECT_TRUE(w.empty() || w[0] != "finger_close") << line;  // steps the trace lacks are left out
  }
  EXPECT_TRUE(drop && cw) << r.out;
  // notes, the most common first
  const size_t twice = r.out.find("2  the support contacts span no area");
  const size_t once = r.out.find("1  dropped through a hole");
  EXPECT_NE(twice, std::string::npos) << r.out;
  EXPECT_NE(once, std::string::npos) << r.out;
  EXPECT_LT(twice, once);
}

TEST_F(TraceCli, NodeShowsItsPathRootFirstAndRootShowsItsTree) {
  const CliOutcome path = runSettle("trace info " + file_ + " --node 2");
  ASSERT_EQ(path.code, 0) << path.err;
  std::vector<std::string> ids;
  for (const std::string& line : lines(path.out)) {
    const std::vector<std::string> w = words(line);
    if (w.size() > 4 && std::isdigit(static_cast<unsigned char>(w[0][0]))) ids.push_back(w[0]);
  }
  EXPECT_EQ(ids, (std::vector<std::string>{"0", "2"})) << path.out;
  EXPECT_NE(path.out.find("moved 4.25 cm"), std::string::npos) << path.out;
  EXPECT_NE(path.out.find("turned 28.6 deg"), std::string::npos) << path.out;
  EXPECT_NE(path.out.find("quality 0.750"), std::string::npos) << path.out;

  const CliOutcome tree = runSettle("trace info " + file_ + " --root 0");
  ASSERT_EQ(tree.code, 0) << tree.err;
  EXPECT_NE(tree.out.find("turned 28.6 deg (limit)"), std::string::npos) << tree.out;  // node 1 ran to its limit
  EXPECT_EQ(tree.out.find("dropped through a hole"), std::string::npos) << tree.out;   // tree 1's node is not shown
}

TEST_F(TraceCli, BadRequestsAreOneLineErrors) {
  auto expectError = [](const CliOutcome& r, const std::string& needle) {
    EXPECT_NE(r.code, 0);
    EXPECT_NE(r.err.find(needle), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
  };
  expectError(runSettle("trace info " + file_ + " --node 4"), "t.json: --node 4: the trace has 4 nodes");
  expectError(runSettle("trace info " + file_ + " --root 7"), "t.json: --root 7: no tree has that root");
  expectError(runSettle("trace info " + file_ + " --node 1 --root 0"), "give --node or --root, not both");
  expectError(runSettle("trace info " + (dir_ / "none.json").string()), "none.json");
  expectError(runSettle("trace info " + file_ + " --node -1"), "--node");
  expectError(runSettle("trace"), "A subcommand is required");
}

}  // namespace
}  // namespace settle::test
