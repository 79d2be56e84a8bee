#include "viewer/viewer_help.h"

#include <imgui.h>

#include <string>

#include "viewer/viewer_actions.h"
#include "viewer/widget_map.h"

namespace settle::viewer {
namespace {

struct Term {
  const char* word;
  const char* means;
};

// The trace's words, as settle.trace/1 writes them and the panel shows them.
const Term kSteps[] = {
    {"drop", "the object falls along gravity until it first touches the area (placements)"},
    {"translate", "it slides along the support plane, downhill, until something stops it"},
    {"rotate_cw / rotate_ccw",
     "it tips about an edge of its support hull, in one sense or the other, until it "
     "touches again: the two children of an unstable node"},
    {"base_translate", "the open hand moves along its approach until it first touches the object (grasps)"},
    {"base_rotate", "the hand turns about its contacts until the base rests on three or more of them"},
    {"finger_close", "one closing joint turns until its link touches (the finger's further joints go on)"},
};
const Term kOutcomes[] = {
    {"stable",
     "the centre of mass lies over the support hull (placements), or the grasp holds the object in "
     "force closure (grasps): a leaf the planner ranks"},
    {"expanded", "not stable yet: the planner went on from here, its children are the next steps"},
    {"max_depth", "the tree reached its depth (--depth) before the object came to rest"},
    {"no_contact", "the motion met nothing: the object fell without touching the area, or turned its whole range"},
    {"rejected",
     "given up, the note says why: a turn blocked at once (it would drive the object into the area), "
     "an object stuck; for grasps a base not reached, a link in the object or the area, no force "
     "closure"},
};
const Term kContacts[] = {
    {"vertex_face", "a vertex of the moving mesh on a face of the fixed one"},
    {"face_vertex", "a vertex of the fixed mesh on a face of the moving one"},
    {"edge_edge", "an edge of each, crossing"},
};

void terms(const char* id, const Term* begin, const Term* end) {
  if (!ImGui::BeginTable(id, 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV)) return;
  ImGui::TableSetupColumn("word", ImGuiTableColumnFlags_WidthFixed);
  ImGui::TableSetupColumn("means", ImGuiTableColumnFlags_WidthStretch);
  for (const Term* t = begin; t != end; ++t) {
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(t->word);
    ImGui::TableNextColumn();
    ImGui::TextWrapped("%s", t->means);
  }
  ImGui::EndTable();
}

// Every key, what it does, and a button that does it.
void keysTable(ViewerState& s) {
  if (!ImGui::BeginTable("keys", 3, ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV)) return;
  ImGui::TableSetupColumn("key", ImGuiTableColumnFlags_WidthFixed);
  ImGui::TableSetupColumn("does", ImGuiTableColumnFlags_WidthStretch);
  ImGui::TableSetupColumn("try", ImGuiTableColumnFlags_WidthFixed);
  for (const ViewerAction& a : viewerActions()) {
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(a.key);
    ImGui::TableNextColumn();
    ImGui::TextWrapped("%s", a.does);
    ImGui::TableNextColumn();
    ImGui::PushID(a.key);
    if (notedSmallButton("do it", (std::string("do it ") + a.key).c_str())) a.run(s);
    ImGui::PopID();
  }
  ImGui::EndTable();
}

}  // namespace

void drawHelp(ViewerState& s, float width, float height) {
  ImGui::SetNextWindowPos(ImVec2(width * 0.5f, height * 0.5f), ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowSize(ImVec2(std::min(width - 40, 640.0f), height * 0.8f), ImGuiCond_Appearing);
  if (!ImGui::Begin("settle view: help", &s.help)) {
    ImGui::End();
    return;
  }
  ImGui::TextWrapped(
      "The picture shows one node of a planner's trace (or one result of a result file); the panel on the right "
      "holds everything else. Every planner step is a node: the trees grow from an initial position (placements) or "
      "an approach (grasps), each node one motion computed exactly, to first contact.");
  if (ImGui::CollapsingHeader("Keys (each button does what its key does)", ImGuiTreeNodeFlags_DefaultOpen))
    keysTable(s);
  if (ImGui::CollapsingHeader("Mouse", ImGuiTreeNodeFlags_DefaultOpen))
    ImGui::TextWrapped(
        "Over the picture: left drag turns the view about what it frames, right drag (or Shift and left drag) pans, "
        "the wheel zooms, a click on a contact point marks it and says where it is and what kind (again: unmarks it); "
        "a click elsewhere says what it landed on (the object, the area, which link of the gripper) and where. "
        "In the panel: click a tree, a node, a best node, a result or a contact to show it; Find "
        "nodes lists the nodes of an outcome, a step or with words in their note (\"stuck\", a joint's name).");
  if (ImGui::CollapsingHeader("Planning here, a step at a time"))
    ImGui::TextWrapped(
        "Plan placements and Plan grasps run the planner on a thread of its own, with the defaults of settle place "
        "--scene and settle grasp --scene (and the scene's \"planner\" object); the trees grow in the panel while it "
        "runs. Pause (P) holds it at its next step, Step (S) lets it make one more, Resume runs it to its end. A step "
        "is one wave: every tree one level deeper (placements), or one phase of every approach (grasps: approach, "
        "base, then each closing joint). \"a step at a time\" starts a run paused; --steps N starts it held after "
        "step N. Save writes the trace planned here.");
  if (ImGui::CollapsingHeader("Result files"))
    ImGui::TextWrapped(
        "--placements R.json or --grasps R.json (or the file after the scene, or typed into Open) lists a planner's "
        "results, best first; R switches the picture between "
        "them and the trace, and Show its trace node opens the node a result came from. A run planned here gives "
        "both, as settle place and settle grasp do: its trace and its ranked results, each with a Save button "
        "(--save-trace and --save-results in scripted runs). Grasp it where it lies, on a placement (a result or a "
        "stable node), plans grasps of the object standing there, the area an obstacle, as settle plan does.");
  if (ImGui::CollapsingHeader("Steps of the trace")) terms("steps", std::begin(kSteps), std::end(kSteps));
  if (ImGui::CollapsingHeader("Outcomes of a node")) terms("outcomes", std::begin(kOutcomes), std::end(kOutcomes));
  if (ImGui::CollapsingHeader("Contacts")) {
    terms("contacts", std::begin(kContacts), std::end(kContacts));
    ImGui::TextWrapped(
        "Each contact has its point and the normal of the face (or of the two edges), pointing from the fixed mesh "
        "to the moving one. The support hull is the convex hull of the contacts that hold the object up; the object "
        "rests when its centre of mass lies over it.");
  }
  if (ImGui::CollapsingHeader("Scripted runs"))
    ImGui::TextWrapped(
        "--screenshot F.png writes the window and quits, after --keys (pressed one a frame: %s), the --mouse "
        "gestures (drag:DX:DY, pan:DX:DY, wheel:N, click:X:Y, click:@LABEL, type:TEXT) and a --plan run that ends or "
        "holds at its "
        "--steps. It prints the node or result shown.",
        scriptedNames().c_str());
  ImGui::End();
}

}  // namespace settle::viewer
