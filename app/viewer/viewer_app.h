#pragma once
// settle view's window: GLFW, the renderer drawing the selected node, the panel over it, the mouse and the keys.
// Scripted runs (--screenshot) press their keys one a frame, wait for a background run to finish, and write the
// window to a PNG: what a test, or a pipeline without a person, sees.
#include <string>
#include <vector>

#include "viewer/viewer_document.h"

namespace settle::viewer {

struct ViewerOptions {
  int width = 1600, height = 900;
  int node = -1;                   // the node shown first (default: the trace's first root)
  int contact = -1;                // with node: its contact marked in the picture
  int result = -1;                 // the result of the result file shown first (default: 0 when one is given)
  std::string plan;                // "placements" or "grasps": start planning at once
  std::string save_trace;          // with plan: write the planned trace here when it is done
  std::string save_results;        // with plan: write its results here (settle.placements/1 or settle.grasps/1)
  int at_placement = -1;           // with plan grasps: the object where this placement of the result file puts it
  int steps = 0;                   // with plan: hold the run after this many of its steps (0: run to its end)
  std::string screenshot;          // write the window here and quit, after the keys (and the planning)
  std::vector<std::string> keys;   // with screenshot: keys pressed one a frame (right, left, up, down, ...)
  std::vector<std::string> mouse;  // with screenshot, after the keys: drag, pan, wheel, click, type
  double timeout = 600;            // with screenshot: most seconds to wait for the planning
};

/// Throws settle::Error when there is no display to open a window on (DISPLAY and WAYLAND_DISPLAY unset).
void requireDisplay();

/// Opens the window and runs until it is closed (or, with a screenshot, until it is written). Throws settle::Error
/// when no window can be made (no display) or the screenshot cannot be written.
void runViewer(ViewerDocument& doc, const ViewerOptions& options);

}  // namespace settle::viewer
