#include "viewer/script_player.h"

#include <imgui.h>

#include <cstdlib>

#include "settle/error.h"
#include "viewer/viewer_actions.h"

namespace settle::viewer {
namespace {

constexpr int kDragSteps = 8;      // a drag's moves, so that it arrives as a hand's would: in several frames
constexpr int kWidgetFrames = 10;  // frames a click waits for its widget to be drawn

std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> parts;
  size_t from = 0;
  for (size_t at; (at = text.find(':', from)) != std::string::npos; from = at + 1)
    parts.push_back(text.substr(from, at - from));
  parts.push_back(text.substr(from));
  return parts;
}

float number(const std::string& text, const std::string& entry) {
  char* end = nullptr;
  const float v = std::strtof(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(v))
    throw Error("--mouse: '" + entry + "': '" + text + "' is not a number");
  return v;
}

}  // namespace

ScriptPlayer::ScriptPlayer(const std::vector<std::string>& keys, const std::vector<std::string>& mouse) {
  // the pointer there in one frame, the button down in the next, up in the one after
  auto click = [&](Frame f) {
    frames_.push_back(f);
    f.button = 0;
    frames_.push_back(f);
    f.button = -1;
    frames_.push_back(f);
  };
  for (const std::string& k : keys) {
    const ViewerAction* a = scriptedAction(k);
    if (!a) throw Error("--keys: unknown key '" + k + "' (expected one of " + scriptedNames() + ")");
    Frame f;
    f.key = a->glfw_key;
    f.key_down = true;
    frames_.push_back(f);  // pressed in one frame
    f.key_down = false;
    frames_.push_back(f);  // released in the next
  }
  for (const std::string& m : mouse) {
    if (m.rfind("type:", 0) == 0) {
      Frame f;
      f.text = m.substr(5);
      frames_.push_back(f);
      continue;
    }
    if (m.rfind("click:@", 0) == 0 && m.size() > 7) {
      Frame f;
      f.mouse = true, f.from_centre = false, f.widget = m.substr(7), f.entry = m;
      click(f);
      continue;
    }
    const std::vector<std::string> p = split(m);
    const std::string& what = p.front();
    const size_t args = what == "wheel" ? 2 : 3;
    if ((what != "drag" && what != "pan" && what != "wheel" && what != "click") || p.size() != args)
      throw Error("--mouse: '" + m + "': expected drag:DX:DY, pan:DX:DY, wheel:N, click:X:Y, click:@NAME or type:TEXT");
    Frame f;
    f.mouse = true;
    if (what == "wheel") {
      frames_.push_back(f);  // the pointer over the picture first
      f.wheel = number(p[1], m);
      frames_.push_back(f);
      continue;
    }
    const float x = number(p[1], m), y = number(p[2], m);
    if (what == "click") {
      f.from_centre = false, f.x = x, f.y = y;
      click(f);
      continue;
    }
    frames_.push_back(f);
    f.button = what == "drag" ? 0 : 1;
    for (int i = 0; i <= kDragSteps; ++i) {
      f.x = x * float(i) / kDragSteps, f.y = y * float(i) / kDragSteps;
      frames_.push_back(f);
    }
    f.button = -1;
    frames_.push_back(f);
  }
}

void ScriptPlayer::play(ImGuiIO& io, float cx, float cy, WidgetMap& widgets) {
  if (done()) return;
  ImVec2 at;
  if (const Frame& f = frames_[next_]; !f.widget.empty()) {
    const std::optional<WidgetMap::Spot> spot = widgets.find(f.widget);
    widgets.want(spot ? "" : f.widget);
    if (!spot) {
      if (!widgets.ready() || ++waited_ < kWidgetFrames) return;
      if (widgets.count(f.widget) > 1)
        throw Error("--mouse: '" + f.entry + "': several widgets begin so (" + widgets.names(f.widget) +
                    "): say which");
      throw Error("--mouse: '" + f.entry + "': no widget '" + f.widget +
                  "' in the window (there are: " + widgets.names() + ")");
    }
    at = ImVec2((spot->x0 + spot->x1) / 2, (spot->y0 + spot->y1) / 2);
  }
  waited_ = 0;
  const Frame& f = frames_[next_++];
  if (f.key >= 0) io.KeysDown[f.key] = f.key_down;
  if (!f.text.empty()) io.AddInputCharactersUTF8(f.text.c_str());
  if (!f.mouse) return;
  if (f.widget.empty()) at = f.from_centre ? ImVec2(cx + f.x, cy + f.y) : ImVec2(f.x, f.y);
  io.MousePos = at;
  for (int b = 0; b < 3; ++b) io.MouseDown[b] = b == f.button;
  io.MouseWheel = f.wheel;
}

}  // namespace settle::viewer
