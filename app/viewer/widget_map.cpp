#include "viewer/widget_map.h"

#include <imgui.h>

#include <algorithm>

namespace settle::viewer {
namespace {

WidgetMap* noted = nullptr;

std::string nameOf(const char* label, const char* name) {
  if (name) return name;
  const std::string l = label;
  const size_t hashes = l.find("##");
  if (hashes == std::string::npos) return l;
  return hashes == 0 ? l.substr(2) : l.substr(0, hashes);
}

// Notes ImGui's last item (the widget just drawn, whose answer `drawn` is) and passes the answer on.
bool noting(bool drawn, const char* label, const char* name = nullptr) {
  if (noted) noted->noteLastItem(nameOf(label, name));
  return drawn;
}

}  // namespace

void WidgetMap::nextFrame() {
  drawn_ = std::move(drawing_);
  drawing_.clear();
  ++frames_;
}

void WidgetMap::noteLastItem(std::string name) {
  if (!ImGui::IsItemVisible()) {
    if (!wanted_.empty() && name.rfind(wanted_, 0) == 0) ImGui::SetScrollHereY(0.5f);
    return;
  }
  const ImVec2 lo = ImGui::GetItemRectMin(), hi = ImGui::GetItemRectMax();
  note(std::move(name), lo.x, lo.y, hi.x, hi.y);
}

void WidgetMap::note(std::string name, float x0, float y0, float x1, float y1) {
  // the part of the item inside its window: a row half scrolled away is clicked where it shows
  const ImVec2 w0 = ImGui::GetWindowPos(), size = ImGui::GetWindowSize();
  Spot s{std::move(name), std::max(x0, w0.x), std::max(y0, w0.y), std::min(x1, w0.x + size.x),
         std::min(y1, w0.y + size.y)};
  if (s.x0 < s.x1 && s.y0 < s.y1) drawing_.push_back(std::move(s));
}

std::optional<WidgetMap::Spot> WidgetMap::find(const std::string& name) const {
  for (const Spot& s : drawn_)
    if (s.name == name) return s;
  std::optional<Spot> only;
  for (const Spot& s : drawn_)
    if (s.name.rfind(name, 0) == 0) {
      if (only) return std::nullopt;  // several begin with it: which one is not for the script to guess
      only = s;
    }
  return only;
}

std::string WidgetMap::names(const std::string& prefix, size_t most) const {
  std::string out;
  size_t listed = 0;
  for (const Spot& s : drawn_)
    if (s.name.rfind(prefix, 0) == 0 && listed++ < most) out += (out.empty() ? "" : ", ") + s.name;
  if (listed > most) out += " and " + std::to_string(listed - most) + " more";
  return out.empty() ? "none" : out;
}

size_t WidgetMap::count(const std::string& prefix) const {
  return size_t(
      std::count_if(drawn_.begin(), drawn_.end(), [&](const Spot& s) { return s.name.rfind(prefix, 0) == 0; }));
}

void setWidgetMap(WidgetMap* map) { noted = map; }

void noteWidget(const char* name) {
  if (noted) noted->noteLastItem(name);
}

void noteNumberField(const char* name, float item_width) {
  if (!noted) return;
  const ImGuiStyle& style = ImGui::GetStyle();
  const float buttons = 2 * (ImGui::GetFrameHeight() + style.ItemInnerSpacing.x);  // as ImGui's InputScalar lays out
  const ImVec2 at = ImGui::GetCursorScreenPos();
  noted->note(name, at.x, at.y, at.x + std::max(1.0f, item_width - buttons), at.y + ImGui::GetFrameHeight());
}

bool notedButton(const char* label, const char* name) { return noting(ImGui::Button(label), label, name); }
bool notedSmallButton(const char* label, const char* name) { return noting(ImGui::SmallButton(label), label, name); }
bool notedCheckbox(const char* label, bool* value, const char* name) {
  return noting(ImGui::Checkbox(label, value), label, name);
}
bool notedSelectable(const char* label, bool selected) { return noting(ImGui::Selectable(label, selected), label); }
bool notedHeader(const char* label, int flags) { return noting(ImGui::CollapsingHeader(label, flags), label); }
bool notedTreeNode(const char* label, int flags) { return noting(ImGui::TreeNodeEx(label, flags), label); }

bool notedCombo(const char* label, const char* preview) {
  const bool open = ImGui::BeginCombo(label, preview);
  if (!open && noted) noted->noteLastItem(nameOf(label, nullptr));
  return open;
}

}  // namespace settle::viewer
