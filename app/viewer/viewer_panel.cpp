#include "viewer/viewer_panel.h"

#include <imgui.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <string>

#include "commands/trace_pictures.h"
#include "viewer/planning_jobs.h"
#include "viewer/viewer_actions.h"
#include "viewer/viewer_parameters.h"
#include "viewer/widget_map.h"

namespace settle::viewer {
namespace {

constexpr size_t kRankedShown = 50;

std::string nodeLabel(const TraceNode& n) {
  return std::to_string(n.id) + "  " + std::string(traceStepName(n.step)) + " -> " +
         std::string(traceOutcomeName(n.outcome));
}

// Shows node `id` of the trace (leaving the results, where they were shown) and opens the tree down to it.
void showNode(ViewerState& s, int id) {
  s.browser.select(id);
  s.result = -1, s.reveal_selected = true;
}

std::string meshLine(const char* what, const std::optional<render::PlacedMesh>& m) {
  if (!m) return std::string(what) + ": none";
  const Mesh& mesh = *m->mesh;
  return std::string(what) + ": " + std::filesystem::path(mesh.name).filename().string() + " (" +
         std::to_string(mesh.triangles.size()) + " triangles" + (mesh.stats.watertight ? "" : ", open") + ")";
}

// A trace or a result file opened in place of the one shown.
void openFile(ViewerState& s, const std::string& path) {
  if (s.planner.status().running) {
    s.message = "view: the planner is running; open files after it ends (or Cancel it)";
    return;
  }
  try {
    const std::string kind = s.doc.open(path);
    if (kind == "trace") {
      s.browser.reset(&s.doc.trace());
      s.result = -1, s.reveal_selected = true, s.playing.clear();
    } else {
      s.result = s.last_result = s.doc.resultCount() > 0 ? 0 : -1;
    }
    s.message = "opened " + path + " (" + kind + ")";
  } catch (const std::exception& e) {
    s.message = e.what();
  }
}

void sceneSection(ViewerState& s) {
  ImGui::TextUnformatted(s.doc.title().c_str());
  ImGui::TextUnformatted(meshLine("object", s.doc.base().object).c_str());
  ImGui::TextUnformatted(meshLine("area", s.doc.base().area).c_str());
  ImGui::SetNextItemWidth(-60);
  ImGui::InputTextWithHint("##open", "a trace or result file (.json)", s.open_path.data(), s.open_path.size());
  noteWidget("open");
  ImGui::SameLine();
  if (notedButton("Open")) openFile(s, s.open_path.data());
}

bool startRun(ViewerState& s, const char* what, bool grasp) {
  try {
    s.planner.start(what, grasp ? graspJob(s.doc, s.grasp, s.triangles) : placementJob(s.doc, s.placement, s.triangles),
                    s.step_by_step);
    s.message = std::string("planning ") + what + (s.step_by_step ? ", a step at a time..." : "...");
    return true;
  } catch (const std::exception& e) {
    s.message = e.what();
    return false;
  }
}

// The object put where a placement put it, then grasped there with the area an obstacle: settle plan's two planners
// in a row, for the placement the person chose.
void graspWhereItLies(ViewerState& s, const Pose& pose, const std::string& which) {
  if (s.planner.status().running) return;
  try {
    s.doc.placeObject(pose, which);
  } catch (const std::exception& e) {
    s.message = e.what();
    return;
  }
  if (startRun(s, "grasps", true)) s.message = "planning grasps of the object where " + which + " put it...";
}

void planSection(ViewerState& s) {
  const PlannerSession::Status st = s.planner.status();
  if (st.running) {
    const float share = st.all > 0 ? float(st.done) / float(st.all) : 0.0f;
    const std::string text =
        st.what + " " + std::to_string(st.done) + "/" + std::to_string(st.all) + (st.held ? " (paused)" : "");
    ImGui::ProgressBar(share, ImVec2(-1, 0), text.c_str());
    if (notedButton(st.pausing ? "Resume" : "Pause")) st.pausing ? s.planner.resume() : s.planner.pause();
    ImGui::SameLine();
    if (notedButton("Step")) s.planner.step();
    ImGui::SameLine();
    if (notedButton("Cancel")) s.planner.cancel();
    if (st.held) ImGui::TextWrapped("Paused after step %d; the trees show what the planner had then.", st.reports);
  } else {
    ImGui::BeginDisabled(!s.doc.base().area);
    if (notedButton("Plan placements")) startRun(s, "placements", false);
    ImGui::EndDisabled();
    ImGui::SameLine();
    if (notedButton("Plan grasps")) startRun(s, "grasps", true);
    ImGui::SameLine();
    notedCheckbox("a step at a time", &s.step_by_step);
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip(
          "Hold after each step of the planner: every tree one level deeper (placements), or one phase of every\n"
          "approach (grasps: the approach, the base, then each closing joint). Step goes on, Resume runs to the end.");
    if (notedTreeNode("parameters")) {
      triangleCount(s.triangles);
      if (s.doc.base().area && notedTreeNode("placements", ImGuiTreeNodeFlags_DefaultOpen)) {
        placementParameters(s.placement, defaultPlacementParams(s.doc));
        ImGui::TreePop();
      }
      if (notedTreeNode("grasps", ImGuiTreeNodeFlags_DefaultOpen)) {
        try {
          graspParameters(s.grasp, s.doc.gripper().hand);
        } catch (const std::exception& e) {  // a gripper that does not load: planning grasps will say so too
          ImGui::TextWrapped("%s", e.what());
        }
        ImGui::TreePop();
      }
      ImGui::TreePop();
    }
  }
  if (!s.message.empty()) ImGui::TextWrapped("%s", s.message.c_str());
}

// A file name to type and a Save button that writes there with `save` (which returns what it wrote), saying so or
// why not.
template <class Save>
void saveRow(ViewerState& s, const char* id, std::array<char, 1024>& path, Save save) {
  ImGui::PushID(id);
  ImGui::SetNextItemWidth(-60);
  ImGui::InputText("##path", path.data(), path.size());
  noteWidget((std::string(id) + " file").c_str());
  ImGui::SameLine();
  if (notedButton("Save", ("Save " + std::string(id)).c_str())) {
    try {
      s.message = "wrote " + save(std::string(path.data()));
    } catch (const std::exception& e) {
      s.message = e.what();
    }
  }
  ImGui::PopID();
}

// One tree's nodes, as a tree; the path to the selected node opens when the selection moved by key or planner.
void nodeTree(ViewerState& s, int id, const std::vector<int>& path) {
  const TraceNode& n = s.browser.trace()->nodes[size_t(id)];
  const std::vector<int>& children = s.browser.children(id);
  ImGuiTreeNodeFlags flags = ImGuiTreeNodeFlags_OpenOnArrow | ImGuiTreeNodeFlags_SpanAvailWidth;
  if (children.empty()) flags |= ImGuiTreeNodeFlags_Leaf | ImGuiTreeNodeFlags_NoTreePushOnOpen;
  if (id == s.browser.selected()) flags |= ImGuiTreeNodeFlags_Selected;
  if (s.reveal_selected && std::find(path.begin(), path.end(), id) != path.end()) ImGui::SetNextItemOpen(true);
  const bool open = ImGui::TreeNodeEx(reinterpret_cast<void*>(intptr_t(id)), flags, "%s", nodeLabel(n).c_str());
  noteWidget(nodeLabel(n).c_str());
  if (ImGui::IsItemClicked() && !ImGui::IsItemToggledOpen()) s.browser.select(id), s.result = -1;  // seen already
  if (s.reveal_selected && id == s.browser.selected()) ImGui::SetScrollHereY();
  if (open && !children.empty()) {
    for (int c : children) nodeTree(s, c, path);
    ImGui::TreePop();
  }
}

void traceSection(ViewerState& s) {
  if (!s.doc.hasTrace()) {
    ImGui::TextWrapped("No trace: open one with --trace T.json, or plan above.");
    return;
  }
  const Trace& t = s.doc.trace();
  ImGui::TextWrapped("%s: %s planner, %zu nodes in %zu trees", s.doc.traceName().c_str(), t.planner.c_str(),
                     t.nodes.size(), s.browser.roots().size());
  if (s.doc.tracePlannedHere() && !s.planner.status().running) {  // in no file yet
    saveRow(s, "trace", s.save_path, [&](const std::string& path) {
      s.doc.saveTrace(path);
      return s.doc.traceName();
    });
  }
  const int selected = s.browser.selected();
  const int tree = selected >= 0 ? s.browser.treeOf(selected) : 0;
  const char* root_word = t.planner == "grasp" ? "approach" : "position";
  auto treeLabel = [&](int k) {
    const TraceNode& r = t.nodes[size_t(s.browser.roots()[size_t(k)])];
    return "tree " + std::to_string(k) + ", " + root_word + " " + std::to_string(r.root) + ": " +
           s.browser.treeSummary(k);
  };
  ImGui::SetNextItemWidth(-1);
  if (notedCombo("##tree", treeLabel(tree).c_str())) {
    ImGuiListClipper clipper;
    clipper.Begin(int(s.browser.roots().size()));
    while (clipper.Step())
      for (int k = clipper.DisplayStart; k < clipper.DisplayEnd; ++k)
        if (notedSelectable(treeLabel(k).c_str(), k == tree)) showNode(s, s.browser.roots()[size_t(k)]);
    ImGui::EndCombo();
  }
  ImGui::BeginChild("nodes", ImVec2(0, 220), true);
  if (selected >= 0) nodeTree(s, s.browser.roots()[size_t(tree)], tracePath(t, selected));
  ImGui::EndChild();
  s.reveal_selected = false;
}

// The stable nodes, best first: the placements (every tree's, before the planner drops poses alike) or grasps.
void rankedSection(ViewerState& s) {
  if (!s.doc.hasTrace()) return;
  const std::vector<int> ranked = s.browser.rankedNodes(kRankedShown);
  if (ranked.empty()) {
    ImGui::TextUnformatted("no stable node");
    return;
  }
  ImGui::BeginChild("ranked", ImVec2(0, 110), true);
  for (size_t k = 0; k < ranked.size(); ++k) {
    const TraceNode& n = s.doc.trace().nodes[size_t(ranked[k])];
    char row[96];
    std::snprintf(row, sizeof row, "%zu.  node %d  quality %.4g  tree %d", k, n.id, n.quality, s.browser.treeOf(n.id));
    if (notedSelectable(row, s.result < 0 && n.id == s.browser.selected())) showNode(s, n.id);
  }
  ImGui::EndChild();
}

// A combo of "any" and every value `names` gives; returns whether the choice changed.
template <class T>
bool anyOf(const char* label, std::optional<T>& value, const std::vector<T>& values, std::string_view (*name)(T)) {
  bool changed = false;
  ImGui::SetNextItemWidth(130);
  if (notedCombo(label, value ? std::string(name(*value)).c_str() : "any")) {
    if (notedSelectable("any", !value)) value.reset(), changed = true;
    for (T v : values)
      if (notedSelectable(std::string(name(v)).c_str(), value == v)) value = v, changed = true;
    ImGui::EndCombo();
  }
  return changed;
}

// The nodes of the trace by outcome, step and words of their note, to click.
void findSection(ViewerState& s) {
  if (!s.doc.hasTrace()) return;
  anyOf("outcome", s.find.outcome, traceOutcomes(), traceOutcomeName);
  ImGui::SameLine();
  anyOf("step", s.find.step, traceSteps(), traceStepName);
  ImGui::SetNextItemWidth(-60);
  ImGui::InputText("note", s.find_note.data(), s.find_note.size());
  noteWidget("note");
  s.find.note = s.find_note.data();
  const Trace& t = s.doc.trace();
  const std::vector<int> found = findNodes(t, s.find);
  ImGui::Text("%zu of %zu nodes", found.size(), t.nodes.size());
  ImGui::BeginChild("found", ImVec2(0, 110), true);
  ImGuiListClipper clipper;
  clipper.Begin(int(found.size()));
  while (clipper.Step())
    for (int k = clipper.DisplayStart; k < clipper.DisplayEnd; ++k) {
      const TraceNode& n = t.nodes[size_t(found[size_t(k)])];
      const std::string row = nodeLabel(n) + (n.note.empty() ? "" : ": " + n.note);
      if (notedSelectable(row.c_str(), s.result < 0 && n.id == s.browser.selected())) showNode(s, n.id);
    }
  ImGui::EndChild();
}

void nodeSection(ViewerState& s) {
  const int id = s.browser.selected();
  if (!s.doc.hasTrace() || id < 0) return;
  if (s.result >= 0) {
    ImGui::TextWrapped("The picture shows result %d: R (or a click in the trace) shows node %d.", s.result, id);
    return;
  }
  const TraceNode& n = s.doc.trace().nodes[size_t(id)];
  ImGui::Text("node %d  parent %d  depth %d", n.id, n.parent, n.depth);
  ImGui::Text("%s -> %s", std::string(traceStepName(n.step)).c_str(), std::string(traceOutcomeName(n.outcome)).c_str());
  ImGui::Text("motion: %s", app::traceMotionText(n.motion).c_str());
  ImGui::Text("contacts: %zu", n.contacts.size());
  if (s.contact_node == n.id && s.contact >= 0) ImGui::SetNextItemOpen(true, ImGuiCond_Once);
  if (!n.contacts.empty() && notedTreeNode("contact points (click one to mark it)")) {
    ImGui::BeginChild("contacts", ImVec2(0, std::min(22.0f * float(n.contacts.size()) + 8, 150.0f)), true);
    for (size_t k = 0; k < n.contacts.size(); ++k) {
      const Contact& c = n.contacts[k];
      char row[160];
      std::snprintf(row, sizeof row, "%zu  %-11s at %.4f %.4f %.4f  n %.2f %.2f %.2f", k,
                    std::string(contactKindName(c.kind)).c_str(), c.point.x(), c.point.y(), c.point.z(), c.normal.x(),
                    c.normal.y(), c.normal.z());
      const bool marked = s.contact_node == n.id && int(k) == s.contact;
      if (notedSelectable(row, marked)) s.contact = marked ? -1 : int(k), s.contact_node = n.id;
    }
    ImGui::EndChild();
    ImGui::TreePop();
  }
  if (n.quality > 0) ImGui::Text("quality: %.4g", n.quality);
  if (n.stability) {
    const Stability& st = *n.stability;
    ImGui::Text("stable: %s%s%s%s", st.stable ? "yes" : "no", st.leaning ? ", leaning" : "",
                st.sliding ? ", sliding" : "", st.cradled ? ", cradled" : "");
    if (!st.reason.empty()) ImGui::TextWrapped("why: %s", st.reason.c_str());
    ImGui::Text("support hull: %zu corners", st.hull.size());
    ImGui::Text("com %.4f %.4f %.4f", st.com.x(), st.com.y(), st.com.z());
    if (!st.stable)
      ImGui::Text("fails toward %.2f %.2f %.2f", st.failure_direction.x(), st.failure_direction.y(),
                  st.failure_direction.z());
  }
  for (const auto& [joint, angle] : n.joints)
    ImGui::Text("  %s  %.1f deg", joint.c_str(), angle * 180 / std::numbers::pi);
  if (!n.note.empty()) ImGui::TextWrapped("note: %s", n.note.c_str());
  if (s.doc.trace().planner == "placement" && n.outcome == TraceOutcome::Stable && !s.planner.status().running &&
      notedButton("Grasp it where it lies"))
    graspWhereItLies(s, n.pose, "node " + std::to_string(n.id));
}

std::string resultRow(const ViewerDocument& doc, int k) {
  char row[128];
  if (doc.placements()) {
    const Placement& p = doc.placements()->placements[size_t(k)];
    std::snprintf(row, sizeof row, "%d.  quality %.4g  tips at %.0f deg%s%s", p.rank, p.quality,
                  p.margin * 180 / std::numbers::pi, p.stable ? "" : "  not stable", p.leaning ? "  leaning" : "");
  } else {
    const Grasp& g = doc.grasps()->grasps[size_t(k)];
    std::snprintf(row, sizeof row, "%d.  epsilon %.4g  volume %.3g  approach %d", g.rank, g.quality.epsilon,
                  g.quality.volume, g.candidate);
  }
  return row;
}

void contactRows(const std::vector<std::pair<std::string, Contact>>& rows) {
  if (rows.empty() || !notedTreeNode("contact points")) return;
  for (const auto& [what, c] : rows)
    ImGui::Text("%-14s at %.4f %.4f %.4f  n %.2f %.2f %.2f", what.c_str(), c.point.x(), c.point.y(), c.point.z(),
                c.normal.x(), c.normal.y(), c.normal.z());
  ImGui::TreePop();
}

// The shown result in words, and the trace node it came from, when that trace is open.
void resultDetails(ViewerState& s, int k) {
  const ViewerDocument& doc = s.doc;
  int node = -1;
  std::vector<std::pair<std::string, Contact>> contacts;
  if (doc.placements()) {
    const Placement& p = doc.placements()->placements[size_t(k)];
    node = p.trace_node;
    const Vec3 at = p.pose.translation();
    ImGui::Text("placement %d: %s%s, quality %.4g", p.rank, p.stable ? "stable" : "not stable",
                p.leaning ? ", leaning" : "", p.quality);
    ImGui::Text("tips at %.1f deg (%.1f on the area's faces)", p.margin * 180 / std::numbers::pi,
                p.level_margin * 180 / std::numbers::pi);
    ImGui::Text("object at %.4f %.4f %.4f", at.x(), at.y(), at.z());
    ImGui::Text("com %.4f %.4f %.4f; support hull %zu corners", p.com.x(), p.com.y(), p.com.z(), p.support_hull.size());
    ImGui::Text("initial position %d, orientation %d", p.initial_position, p.orientation);
    for (const Contact& c : p.contacts) contacts.push_back({std::string(contactKindName(c.kind)), c});
  } else {
    const Grasp& g = doc.grasps()->grasps[size_t(k)];
    node = g.trace_node;
    ImGui::Text("grasp %d: epsilon %.4g, volume %.4g, score %.4g", g.rank, g.quality.epsilon, g.quality.volume,
                g.quality.score);
    ImGui::Text("approach %d (patch %d)%s%s", g.candidate, g.approach_patch, g.preset.empty() ? "" : ", preset ",
                g.preset.c_str());
    for (const auto& [joint, angle] : g.joints)
      ImGui::Text("  %s  %.1f deg", joint.c_str(), angle * 180 / std::numbers::pi);
    for (const GraspContactPoint& c : g.contacts)
      contacts.push_back({c.link, Contact{c.point, c.normal, ContactKind::VertexFace}});
  }
  ImGui::Text("contacts: %zu", contacts.size());
  contactRows(contacts);
  if (doc.hasTrace() && node >= 0 && node < int(doc.trace().nodes.size())) {
    const std::string label = "Show its trace node (" + std::to_string(node) + ")";
    if (notedButton(label.c_str())) showNode(s, node);
  }
  if (doc.placements() && !s.planner.status().running) {
    if (notedButton("Grasp it where it lies"))
      graspWhereItLies(s, doc.placements()->placements[size_t(k)].pose, "placement " + std::to_string(k));
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("Plan grasps of the object at this placement, the area an obstacle (as settle plan does)");
  }
}

void resultsSection(ViewerState& s) {
  const ViewerDocument& doc = s.doc;
  if (doc.resultsFile().empty()) {
    ImGui::TextWrapped("No result file: open one with --placements R.json or --grasps R.json.");
    return;
  }
  const int count = doc.resultCount();
  ImGui::TextWrapped("%s: %d %s", doc.resultsFile().c_str(), count, doc.placements() ? "placements" : "grasps");
  if (doc.resultsPlannedHere() && count > 0) {  // in no file yet
    saveRow(s, "results", s.results_path, [&](const std::string& path) {
      s.doc.saveResults(path);
      return s.doc.resultsFile();
    });
  }
  if (count == 0) return;
  ImGui::BeginChild("results", ImVec2(0, 110), true);
  ImGuiListClipper clipper;
  clipper.Begin(count);
  while (clipper.Step())
    for (int k = clipper.DisplayStart; k < clipper.DisplayEnd; ++k)
      if (notedSelectable(resultRow(doc, k).c_str(), k == s.result)) s.result = s.last_result = k;
  ImGui::EndChild();
  if (s.result >= 0) resultDetails(s, s.result);
}

void showSection(ViewerState& s) {
  DisplayOptions& d = s.show;
  notedCheckbox("area", &d.area);
  ImGui::SameLine();
  notedCheckbox("gripper", &d.gripper);
  ImGui::SameLine();
  notedCheckbox("contacts", &d.contacts);
  notedCheckbox("support hull", &d.support);
  ImGui::SameLine();
  notedCheckbox("centre of mass", &d.centre_of_mass);
  notedCheckbox("motion", &d.motion);
  ImGui::SameLine();
  notedCheckbox("grid", &d.grid);
  ImGui::SameLine();
  notedCheckbox("legend", &d.legend);
  notedCheckbox("before the step", &d.before);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("what the node's step moved (the object, or the links of the hand), faint, where it began");
  notedCheckbox("friction cones, mu", &d.friction_cones);
  ImGui::SameLine();
  ImGui::SetNextItemWidth(110);
  if (ImGui::InputDouble("##mu", &d.cone_mu, 0.05, 0.5, "%.2f")) d.cone_mu = std::clamp(d.cone_mu, 0.0, 5.0);
  noteWidget("mu");
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(
        "each contact's cone of forces at this friction, linearised with 8 edges as the grasp quality is");
}

void keysSection() {
  for (const ViewerAction& a : viewerActions()) ImGui::Text("%-10s %s", a.key, a.does);
  ImGui::TextWrapped(
      "Mouse: left drag turns, right drag (or Shift) pans, wheel zooms, a click on a contact marks it (elsewhere: says "
      "what is there). H: all of it, with buttons.");
}

}  // namespace

void drawPanel(ViewerState& s, float window_width, float window_height) {
  ImGui::SetNextWindowPos(ImVec2(window_width - kPanelWidth, 0));
  ImGui::SetNextWindowSize(ImVec2(kPanelWidth, window_height));
  ImGui::Begin("settle", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
  if (notedButton(s.help ? "Close the help (H)" : "Help (H)")) s.help = !s.help;
  if (notedHeader("Scene", ImGuiTreeNodeFlags_DefaultOpen)) sceneSection(s);
  if (notedHeader("Plan", ImGuiTreeNodeFlags_DefaultOpen)) planSection(s);
  if (!s.doc.resultsFile().empty() && notedHeader("Results", ImGuiTreeNodeFlags_DefaultOpen)) resultsSection(s);
  if (notedHeader("Trace", ImGuiTreeNodeFlags_DefaultOpen)) traceSection(s);
  if (notedHeader("Best stable nodes", ImGuiTreeNodeFlags_DefaultOpen)) rankedSection(s);
  if (s.doc.hasTrace() && notedHeader("Find nodes")) findSection(s);
  if (notedHeader("Node", ImGuiTreeNodeFlags_DefaultOpen)) nodeSection(s);
  if (notedHeader("Show", ImGuiTreeNodeFlags_DefaultOpen)) showSection(s);
  if (notedHeader("Keys")) keysSection();
  ImGui::End();
}

}  // namespace settle::viewer
