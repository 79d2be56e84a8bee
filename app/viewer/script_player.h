#pragma once
// A scripted run's input (--keys, then --mouse), played into Dear ImGui one event a frame as a person's would arrive:
// a key pressed in one frame and released in the next; a drag pressed, moved in steps and released; a wheel turn;
// a click. Written after the window backend's input of the frame and before ImGui::NewFrame, so it stands in for it.
#include <string>
#include <vector>

#include "viewer/widget_map.h"

struct ImGuiIO;

namespace settle::viewer {

class ScriptPlayer {
 public:
  /// `keys` by their --keys names; `mouse` as drag:DX:DY (left button, from the picture's centre), pan:DX:DY (right
  /// button), wheel:N (notches, + zooms in), click:X:Y (window coordinates), click:@NAME (the widget of that name,
  /// WidgetMap::find(), wherever it was drawn) and type:TEXT (typed into the field a click focused). Throws
  /// settle::Error naming the option and the entry it cannot read.
  ScriptPlayer(const std::vector<std::string>& keys, const std::vector<std::string>& mouse);

  bool empty() const { return frames_.empty(); }
  /// Whether every event has been played.
  bool done() const { return next_ >= frames_.size(); }
  /// Plays this frame's event; `cx`, `cy` is the picture's centre in window coordinates (where drags start), and
  /// `widgets` where the last frame drew its widgets. A click on a widget waits for it to be drawn, a few frames at
  /// most (a window just opened lays itself out first, a panel scrolls to it); then throws settle::Error naming it and
  /// what there is.
  void play(ImGuiIO& io, float cx, float cy, WidgetMap& widgets);

 private:
  struct Frame {
    int key = -1;
    bool key_down = false;
    bool mouse = false;       // this frame sets the mouse
    bool from_centre = true;  // x, y offsets from the picture's centre (else window coordinates)
    float x = 0, y = 0;
    int button = -1;  // held down this frame
    float wheel = 0;
    std::string text;    // typed this frame
    std::string widget;  // the mouse on this widget (x, y unused)
    std::string entry;   // the --mouse entry, for errors
  };
  std::vector<Frame> frames_;
  size_t next_ = 0;
  int waited_ = 0;  // frames the next event has waited for its widget
};

}  // namespace settle::viewer
