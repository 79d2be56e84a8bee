#include "viewer/viewer_actions.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <algorithm>
#include <functional>

namespace settle::viewer {
namespace {

// A move in the trace; one that leaves the results shows the trace again first (where it stood).
void moveInTrace(ViewerState& s, const std::function<void(TraceBrowser&)>& move) {
  if (s.result >= 0) {
    if (!s.doc.hasTrace()) return;
    s.result = -1;
    s.reveal_selected = true;
  }
  const int before = s.browser.selected();
  move(s.browser);
  if (s.browser.selected() != before) s.reveal_selected = true, s.playing.clear();
}

// Right and Left step through the results while they are shown, else through the tree.
void next(ViewerState& s) {
  if (s.result >= 0)
    s.result = s.last_result = std::min(s.result + 1, s.doc.resultCount() - 1);
  else
    moveInTrace(s, [](TraceBrowser& b) { b.next(); });
}

void previous(ViewerState& s) {
  if (s.result >= 0)
    s.result = s.last_result = std::max(s.result - 1, 0);
  else
    moveInTrace(s, [](TraceBrowser& b) { b.previous(); });
}

void first(ViewerState& s) {
  if (s.result >= 0) {
    s.result = s.last_result = 0;
    return;
  }
  moveInTrace(s, [](TraceBrowser& b) {
    if (b.selected() >= 0) b.select(b.roots()[size_t(b.treeOf(b.selected()))]);
  });
}

void best(ViewerState& s) {
  if (s.result >= 0) {
    s.result = s.last_result = 0;
    return;
  }
  moveInTrace(s, [](TraceBrowser& b) {
    if (b.bestNode() >= 0) b.select(b.bestNode());
  });
}

void toggleResults(ViewerState& s) {
  if (s.result >= 0) {
    if (s.doc.hasTrace()) s.result = -1, s.reveal_selected = true;
  } else if (s.doc.resultCount() > 0) {
    s.result = std::min(s.last_result, s.doc.resultCount() - 1);
    s.playing.clear();
  }
}

// Space: starts playing the path down to the selected node from its root, or stops a path playing.
void togglePlay(ViewerState& s) {
  if (!s.playing.empty() || s.browser.selected() < 0 || s.result >= 0) {
    s.playing.clear();
    return;
  }
  s.playing = tracePath(s.doc.trace(), s.browser.selected());
  s.next_step = s.now;
}

void togglePause(ViewerState& s) {
  const PlannerSession::Status st = s.planner.status();
  if (st.running) st.pausing ? s.planner.resume() : s.planner.pause();
}

const std::vector<ViewerAction> kActions{
    {"Right", "right", GLFW_KEY_RIGHT, true, "the next node of the tree, depth first (or the next result)", next},
    {"Left", "left", GLFW_KEY_LEFT, true, "the previous node of the tree (or the previous result)", previous},
    {"Up", "up", GLFW_KEY_UP, true, "the node's parent",
     [](ViewerState& s) { moveInTrace(s, [](TraceBrowser& b) { b.parent(); }); }},
    {"Down", "down", GLFW_KEY_DOWN, true, "the node's first child",
     [](ViewerState& s) { moveInTrace(s, [](TraceBrowser& b) { b.firstChild(); }); }},
    {"Page Down", "pagedown", GLFW_KEY_PAGE_DOWN, true, "the next tree's root",
     [](ViewerState& s) { moveInTrace(s, [](TraceBrowser& b) { b.nextTree(); }); }},
    {"Page Up", "pageup", GLFW_KEY_PAGE_UP, true, "the previous tree's root",
     [](ViewerState& s) { moveInTrace(s, [](TraceBrowser& b) { b.previousTree(); }); }},
    {"Home", "home", GLFW_KEY_HOME, false, "the tree's root (or the first result)", first},
    {"B", "b", GLFW_KEY_B, false, "the best node: the stable one of highest quality (or the first result)", best},
    {"R", "r", GLFW_KEY_R, false, "the result file's results, or back to the trace", toggleResults},
    {"Space", nullptr, GLFW_KEY_SPACE, false, "play the path from the tree's root down to the node (again: stop)",
     togglePlay},
    {"P", nullptr, GLFW_KEY_P, false, "pause the planner running, or let it go on", togglePause},
    {"S", nullptr, GLFW_KEY_S, false, "the planner's next step (pauses it after that step)",
     [](ViewerState& s) { s.planner.step(); }},
    {"F", "f", GLFW_KEY_F, false, "frame the picture again", [](ViewerState& s) { s.reframe = true; }},
    {"H", "h", GLFW_KEY_H, false, "this help", [](ViewerState& s) { s.help = !s.help; }},
    {"Esc", nullptr, GLFW_KEY_ESCAPE, false, "quit", [](ViewerState& s) { s.quit = true; }},
};

}  // namespace

const std::vector<ViewerAction>& viewerActions() { return kActions; }

const ViewerAction* scriptedAction(std::string_view name) {
  for (const ViewerAction& a : kActions)
    if (a.script && name == a.script) return &a;
  return nullptr;
}

std::string scriptedNames() {
  std::string names;
  for (const ViewerAction& a : kActions)
    if (a.script) names += (names.empty() ? "" : ", ") + std::string(a.script);
  return names;
}

}  // namespace settle::viewer
