#pragma once
// The viewer's panel (Dear ImGui), docked to the window's right edge: the scene, planning in the background, the
// trace's trees and nodes, the selected node's details, what the picture shows, and the keys.
#include "viewer/viewer_state.h"

namespace settle::viewer {

/// The panel's width in window coordinates.
constexpr float kPanelWidth = 420.0f;

/// Draws the panel for this frame (between ImGui::NewFrame and ImGui::Render) and applies what the person did in it.
void drawPanel(ViewerState& state, float window_width, float window_height);

}  // namespace settle::viewer
