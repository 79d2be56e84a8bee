#pragma once
// Where the viewer's widgets were drawn, by name: what a scripted click:@NAME aims at, wherever the layout puts it.
// Dear ImGui keeps no list of the items it drew (its test engine's hooks are not in Debian's build), so the panel and
// the help note each widget right after drawing it, through the noted* functions below.
#include <optional>
#include <string>
#include <vector>

namespace settle::viewer {

class WidgetMap {
 public:
  struct Spot {
    std::string name;
    float x0, y0, x1, y1;  // window coordinates
  };

  /// The frame noted so far becomes the one looked up; the next starts empty. Called before each ImGui::NewFrame.
  void nextFrame();
  /// ImGui's last item, as `name`, where it is visible (not clipped, nor scrolled out of its window). The widget
  /// wanted, when it is scrolled out of its window, is scrolled into the middle of it instead.
  void noteLastItem(std::string name);
  /// A widget's place, window coordinates, where it lies inside the current window.
  void note(std::string name, float x0, float y0, float x1, float y1);
  /// The widget a click waits for: scrolled to where it is drawn out of sight (as a person would scroll to it).
  void want(std::string name) { wanted_ = std::move(name); }
  /// Where the widget named `name` was drawn in the last whole frame: that name exactly, else the one name that
  /// begins with it (a row of the trace by its first words). None when there is no such widget or several.
  std::optional<Spot> find(const std::string& name) const;
  /// Whether a whole frame has been noted (nextFrame() called after one was drawn).
  bool ready() const { return frames_ > 1; }
  /// The last whole frame's names that begin with `prefix` (all: ""), comma-separated, at most `most`: for an error
  /// that says what there is.
  std::string names(const std::string& prefix = "", size_t most = 24) const;
  /// How many of the last whole frame's names begin with `prefix`.
  size_t count(const std::string& prefix) const;

 private:
  std::vector<Spot> drawing_, drawn_;
  std::string wanted_;
  int frames_ = 0;
};

/// The map the noted* widgets note themselves in (nullptr: none; they draw as ImGui's own do).
void setWidgetMap(WidgetMap* map);

/// ImGui's widgets, noted by their label up to "##" (or, for a label that starts with "##", what follows it), or
/// by `name` where given: two "Defaults" buttons are told apart by it.
bool notedButton(const char* label, const char* name = nullptr);
bool notedSmallButton(const char* label, const char* name = nullptr);
bool notedCheckbox(const char* label, bool* value, const char* name = nullptr);
bool notedSelectable(const char* label, bool selected);
bool notedHeader(const char* label, int flags = 0);  // CollapsingHeader
bool notedTreeNode(const char* label, int flags = 0);
/// BeginCombo, noted while it is closed (open, ImGui's last item is its list's window).
bool notedCombo(const char* label, const char* preview);
/// Notes the item just drawn (an input field, say) as `name`.
void noteWidget(const char* name);
/// Notes as `name` the number field that InputInt or InputDouble is about to draw at the cursor, of the item width
/// set (SetNextItemWidth), with its - and + buttons: ImGui draws the three as one group, so the field's own place is
/// known only before.
void noteNumberField(const char* name, float item_width);

}  // namespace settle::viewer
