#pragma once
// What each key of the viewer does, said once: the window runs an action when its key is pressed, the help window
// lists the actions and offers each as a button, and scripted runs (--keys) press them by name.
#include <string>
#include <string_view>
#include <vector>

#include "viewer/viewer_state.h"

namespace settle::viewer {

struct ViewerAction {
  const char* key;     // as a person reads it: "Right", "Page Down"
  const char* script;  // its name in --keys ("right"); nullptr where a script cannot use it (a timed or a planner's)
  int glfw_key;        // GLFW_KEY_...
  bool repeats;        // held down, it runs again and again (a move), else once a press (a switch)
  const char* does;    // what it does, for the help
  void (*run)(ViewerState&);
};

/// Every action, in the order the help lists them.
const std::vector<ViewerAction>& viewerActions();
/// The action --keys names `name`, or nullptr.
const ViewerAction* scriptedAction(std::string_view name);
/// The names --keys takes, "right, left, ..." (for messages).
std::string scriptedNames();

}  // namespace settle::viewer
