#pragma once
// What the viewer's window and panel share: the document, where the person stands in its trace, what the picture
// shows, the background planner, and the last thing to tell. Immediate mode: the panel edits this, the window draws
// from it, each frame.
#include <array>
#include <string>
#include <vector>

#include "viewer/node_filter.h"
#include "viewer/planner_session.h"
#include "viewer/planning_jobs.h"
#include "viewer/trace_browser.h"
#include "viewer/viewer_document.h"

namespace settle::viewer {

struct ViewerState {
  explicit ViewerState(ViewerDocument& d) : doc(d), placement(defaultPlacementParams(d)) {
    if (doc.hasTrace()) browser.reset(&doc.trace());
  }
  ViewerDocument& doc;
  TraceBrowser browser;
  DisplayOptions show;
  PlannerSession planner;     // declared after doc, so a run still going ends before the document does
  bool step_by_step = false;  // the next run starts paused, held at its first step
  PlacementParams placement;  // what the next run plans with, as the panel set them
  GraspParams grasp;
  int triangles = 1000;                 // the object simplified to this many first (the planners' default)
  std::string message;                  // the last run's outcome or error, one line
  int contact = -1, contact_node = -1;  // the contact singled out in the picture, and whose it is (-1: none)
  int result = -1;                      // the picture shows this result of the result file (-1: the trace's node)
  int last_result = 0;                  // the result R goes back to
  bool reveal_selected = true;          // the panel opens the tree down to the selected node (after a move by key)
  bool reframe = false;                 // the camera frames the picture again
  bool help = false;                    // the help window is open
  bool quit = false;                    // the window closes
  double now = 0;                       // the window's clock this frame, seconds
  // Space plays the path from the tree's root down to the node selected then: the nodes still to show, and when the
  // next one is due (seconds, the window's clock)
  std::vector<int> playing;
  double next_step = 0;
  NodeFilter find;  // the panel's search through the trace
  std::array<char, 256> find_note{};
  std::array<char, 1024> open_path{};                      // what Open opens
  std::array<char, 1024> save_path{"trace.json"};          // where Save writes a trace planned here
  std::array<char, 1024> results_path{"placements.json"};  // and its results
};

}  // namespace settle::viewer
