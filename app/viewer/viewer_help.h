#pragma once
// The viewer's help window (H, or the panel's Help button): every feature of the viewer in one place, each key's
// action also a button to try it, and the words of the trace (steps, outcomes, contacts) explained. Dear ImGui's own
// demo window is its model: the documentation is the program's, and cannot fall behind it.
#include "viewer/viewer_state.h"

namespace settle::viewer {

/// Draws the help window over the picture (`width` by `height`, window coordinates) while `state.help` is set; its
/// close box clears it.
void drawHelp(ViewerState& state, float width, float height);

}  // namespace settle::viewer
