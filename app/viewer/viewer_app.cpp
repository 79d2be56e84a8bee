#include "viewer/viewer_app.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <thread>

#include "settle/error.h"
#include "settle/render/gl/context.h"
#include "settle/render/gl/renderer.h"
#include "settle/render/image.h"
#include "viewer/orbit_camera.h"
#include "viewer/picture_pick.h"
#include "viewer/planning_jobs.h"
#include "viewer/script_player.h"
#include "viewer/viewer_actions.h"
#include "viewer/viewer_help.h"
#include "viewer/viewer_panel.h"
#include "viewer/viewer_state.h"
#include "viewer/widget_map.h"

namespace settle::viewer {
namespace {

// Dear ImGui over the window, for as long as the window lives.
class ImGuiLayer {
 public:
  explicit ImGuiLayer(GLFWwindow* window) {
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini left in the working folder
    ImGui::StyleColorsLight();
    ImGui_ImplGlfw_InitForOpenGL(window, true);
    ImGui_ImplOpenGL3_Init("#version 330 core");
  }
  ~ImGuiLayer() {
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
  }
  ImGuiLayer(const ImGuiLayer&) = delete;
  ImGuiLayer& operator=(const ImGuiLayer&) = delete;
};

constexpr double kPlayStep = 0.6;  // seconds a node of a played path is shown

// The next node of a played path, when it is due.
void stepPlay(ViewerState& s) {
  if (s.playing.empty() || s.now < s.next_step) return;
  s.browser.select(s.playing.front());
  s.playing.erase(s.playing.begin());
  s.next_step += kPlayStep;
  s.reveal_selected = true;
}

// The keys (each runs its action) and the mouse over the picture (the panel takes what is over it).
void handleInput(ViewerState& s, OrbitCamera& camera, int height) {
  const ImGuiIO& io = ImGui::GetIO();
  if (!io.WantCaptureKeyboard)
    for (const ViewerAction& a : viewerActions())
      if (ImGui::IsKeyPressed(a.glfw_key, a.repeats)) a.run(s);
  if (io.WantCaptureMouse) return;
  const bool pan = io.MouseDown[1] || (io.MouseDown[0] && io.KeyShift);
  if (pan)
    camera.pan(io.MouseDelta.x, io.MouseDelta.y, height);
  else if (io.MouseDown[0])
    camera.orbit(io.MouseDelta.x, io.MouseDelta.y);
  if (io.MouseWheel != 0) camera.zoom(io.MouseWheel);
}

constexpr double kPickRadius = 12;  // window pixels around a contact's centre that a click picks it within

// A click on the picture (pressed and released without a drag) on a contact point of the node shown marks it, as a
// click on its row does (on the marked one, unmarks it); elsewhere it says what it landed on: the object, the area or
// a gripper link, and where. `shown` is what the picture shows, as its Show boxes leave it (of node `node`, -1 for a
// result), `scale` the framebuffer's pixels per window pixel.
void pickInPicture(ViewerState& s, const render::Camera& camera, const render::SceneContent& shown, int node,
                   int view_width, int height, float scale) {
  const ImGuiIO& io = ImGui::GetIO();
  if (io.WantCaptureMouse || !ImGui::IsMouseReleased(0) || io.MouseDragMaxDistanceSqr[0] > 9) return;
  const double x = io.MousePos.x * scale, y = io.MousePos.y * scale;
  if (x >= view_width) return;
  char text[200];
  std::vector<Vec3> at;
  if (node >= 0)
    for (const Contact& c : shown.contacts) at.push_back(c.point);
  if (const int k = pickPoint(at, camera, view_width, height, x, y, kPickRadius * scale); k >= 0) {
    if (s.contact_node == node && s.contact == k) {
      s.contact = -1;
      s.message = "contact " + std::to_string(k) + " unmarked";
      return;
    }
    s.contact = k, s.contact_node = node;
    const Contact& c = shown.contacts[size_t(k)];
    std::snprintf(text, sizeof text, "contact %d of node %d: %s at %.4f %.4f %.4f, normal %.2f %.2f %.2f", k, node,
                  std::string(contactKindName(c.kind)).c_str(), c.point.x(), c.point.y(), c.point.z(), c.normal.x(),
                  c.normal.y(), c.normal.z());
    s.message = text;
    return;
  }
  if (const std::optional<MeshHit> hit = pickMesh(shown, rayThrough(camera, view_width, height, x, y))) {
    std::snprintf(text, sizeof text, "%s at %.4f %.4f %.4f", hit->what.c_str(), hit->point.x(), hit->point.y(),
                  hit->point.z());
    s.message = text;
  }
}

// The trace of the run going on, as far as it got: shown as it grows, the node selected in it kept.
void takePartial(ViewerState& s) {
  std::optional<Trace> t = s.planner.partial();
  if (!t) return;
  const std::string name = s.planner.status().what + " (planning)";
  const int keep = s.doc.hasTrace() && s.doc.traceName() == name ? s.browser.selected() : -1;
  try {
    s.doc.setTrace(std::move(*t), name, true);
  } catch (const std::exception& e) {
    s.message = e.what();
    return;
  }
  s.browser.reset(&s.doc.trace());
  s.browser.select(keep);
}

// A finished background run: its trace shown from its best node (and written to `save`, when named), or why there is
// none.
void takeFinished(ViewerState& s, const ViewerOptions& o) {
  takePartial(s);
  std::optional<PlannerSession::Finished> f = s.planner.sync();
  if (!f) return;
  char took[32];
  std::snprintf(took, sizeof took, "%.1f s", f->seconds);
  if (!f->planned) {
    s.message = f->what + ": " + f->error;
    return;
  }
  PlannerSession::Planned& planned = *f->planned;
  const size_t nodes = planned.trace.nodes.size();
  const std::string name = f->what + " planned here";
  try {
    s.doc.setTrace(std::move(planned.trace), name, true);
    s.doc.setResults(std::move(planned.placements), std::move(planned.grasps), name, true);
  } catch (const std::exception& e) {
    s.message = e.what();
    return;
  }
  s.browser.reset(&s.doc.trace());
  s.playing.clear();
  s.result = -1, s.last_result = 0;
  const std::string file = f->what + ".json";  // Save's suggestion: as settle demo names them
  file.copy(s.results_path.data(), s.results_path.size() - 1);
  s.results_path[std::min(file.size(), s.results_path.size() - 1)] = '\0';
  // both checked before the planning began
  if (!o.save_trace.empty()) s.doc.saveTrace(o.save_trace);
  const bool save_results = !o.save_results.empty() && s.doc.resultCount() > 0;
  if (save_results) s.doc.saveResults(o.save_results);
  const int best = s.browser.bestNode();
  if (best >= 0) s.browser.select(best);
  s.reveal_selected = true;
  s.message = "planned " + f->what + " in " + took + ": " + std::to_string(nodes) + " nodes, " +
              std::to_string(s.doc.resultCount()) + " " + f->what + ", " +
              (best >= 0 ? "best node " + std::to_string(best) : std::string("none succeeded")) +
              (!o.save_results.empty() && !save_results ? "; no results to write to " + o.save_results : "");
}

// Checks the options against what the document holds and sets where the window starts (the node, the result, the
// contact, the object's placement): each error here comes before any window. Returns the run --plan asks for.
PlannerSession::Job startAt(ViewerState& s, const ViewerOptions& o) {
  ViewerDocument& doc = s.doc;
  if (o.node >= 0) {
    if (!doc.hasTrace()) throw Error("--node: give --trace too");
    if (o.node >= int(doc.trace().nodes.size()))
      throw Error(doc.traceName() + ": --node " + std::to_string(o.node) + ": the trace has " +
                  std::to_string(doc.trace().nodes.size()) + " nodes");
    s.browser.select(o.node);
  }
  if (o.contact >= 0) {
    if (o.node < 0) throw Error("--contact: give --node too (whose contact to mark)");
    const size_t count = doc.trace().nodes[size_t(o.node)].contacts.size();
    if (size_t(o.contact) >= count)
      throw Error(doc.traceName() + ": --contact " + std::to_string(o.contact) + ": node " + std::to_string(o.node) +
                  " has " + std::to_string(count) + " contacts");
    s.contact = o.contact, s.contact_node = o.node;
  }
  if (o.result >= 0) {
    if (doc.resultsFile().empty()) throw Error("--result: give --placements or --grasps too (whose result)");
    if (o.node >= 0) throw Error("--result and --node: show one of them first");
    if (o.result >= doc.resultCount())
      throw Error(doc.resultsFile() + ": --result " + std::to_string(o.result) + ": the file has " +
                  std::to_string(doc.resultCount()) + " results");
  }
  // a result file named is what the person came to see, unless --node says otherwise
  if (o.result >= 0 || (o.node < 0 && doc.resultCount() > 0)) s.result = s.last_result = std::max(o.result, 0);
  if (!o.save_trace.empty() && o.plan.empty()) throw Error("--save-trace: only with --plan (what it plans)");
  if (o.at_placement >= 0) {
    if (o.plan != "grasps" || !doc.placements())
      throw Error("--at-placement: with --plan grasps and --placements (whose placement to grasp the object at)");
    if (o.at_placement >= doc.resultCount())
      throw Error(doc.resultsFile() + ": --at-placement " + std::to_string(o.at_placement) + ": the file has " +
                  std::to_string(doc.resultCount()) + " placements");
    doc.placeObject(doc.placements()->placements[size_t(o.at_placement)].pose, doc.resultsFile());
  }
  if (!o.save_results.empty() && o.plan.empty()) throw Error("--save-results: only with --plan (what it plans)");
  if (o.steps > 0 && o.plan.empty()) throw Error("--steps: only with --plan (whose steps)");
  if (!o.plan.empty() && o.plan != "placements" && o.plan != "grasps")
    throw Error("--plan: expected placements or grasps, got '" + o.plan + "'");
  if (o.plan.empty()) return {};
  return o.plan == "grasps" ? graspJob(doc, s.grasp, s.triangles) : placementJob(doc, s.placement, s.triangles);
}

}  // namespace

void requireDisplay() {
  if (!std::getenv("DISPLAY") && !std::getenv("WAYLAND_DISPLAY"))
    throw Error(
        "view: no display to open a window on (DISPLAY is not set); settle snapshot draws the same "
        "pictures headless, and xvfb-run gives the viewer a display of its own");
}

void runViewer(ViewerDocument& doc, const ViewerOptions& o) {
  ScriptPlayer script(o.keys, o.mouse);
  if (!o.keys.empty() && o.screenshot.empty()) throw Error("--keys: only with --screenshot (a scripted run)");
  if (!o.mouse.empty() && o.screenshot.empty()) throw Error("--mouse: only with --screenshot (a scripted run)");
  ViewerState s(doc);
  const PlannerSession::Job job = startAt(s, o);
  requireDisplay();
  if (job) {
    s.planner.start(o.plan, job, o.steps > 0);
    s.message = "planning " + o.plan + (o.steps > 0 ? ", " + std::to_string(o.steps) + " steps..." : "...");
  }
  int stepped_at = 0;  // --steps: the report the run was last let on from

  const bool scripted = !o.screenshot.empty();
  const auto context = render::createContext("glfw", {o.width, o.height, !scripted, "settle view: " + doc.title()});
  GLFWwindow* window = static_cast<GLFWwindow*>(context->window());
  render::Renderer renderer(*context);
  ImGuiLayer imgui(window);
  OrbitCamera camera;
  render::DrawList list;
  int shown = -2;  // the node the draw list is of (-1: the scene alone)
  int shown_result = -1;
  int settled = 0;  // scripted: frames since the script and the planning ended
  DisplayOptions shown_with;
  int shown_contact = -1;
  render::SceneContent shown_content;  // what the picture shows: what a click on it picks from
  bool framed = false;
  const auto started = std::chrono::steady_clock::now();
  WidgetMap widgets;  // where the panel drew what, for the script's clicks on widgets by name
  setWidgetMap(&widgets);
  struct Unset {
    ~Unset() { setWidgetMap(nullptr); }
  } unset;

  while (!glfwWindowShouldClose(window)) {
    // --steps N: the run, started paused, is let on one report at a time until it holds at the N-th
    const PlannerSession::Status st = s.planner.status();
    if (st.held && st.reports < o.steps && st.reports != stepped_at) s.planner.step(), stepped_at = st.reports;
    // a run held for the person (paused, or at its --steps) waits for the script: the script goes on
    const bool planning = st.running && !(st.held && st.reports >= o.steps);
    if (scripted) {
      glfwPollEvents();
      if (planning) std::this_thread::sleep_for(std::chrono::milliseconds(100));  // the cores are the planner's
    } else {
      glfwWaitEventsTimeout(!s.playing.empty() ? 0.05 : planning ? 0.1 : 0.5);
    }
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGuiIO& io = ImGui::GetIO();
    widgets.nextFrame();
    if (scripted && !planning) script.play(io, (io.DisplaySize.x - kPanelWidth) / 2, io.DisplaySize.y / 2, widgets);
    ImGui::NewFrame();
    int fb_width = 0, fb_height = 0;
    glfwGetFramebufferSize(window, &fb_width, &fb_height);
    const float scale = io.DisplaySize.x > 0 ? float(fb_width) / io.DisplaySize.x : 1.0f;
    const int view_width = std::max(1, fb_width - int(kPanelWidth * scale));
    takeFinished(s, o);  // before the keys, so that a scripted key finds the run's trace
    s.now = glfwGetTime();
    handleInput(s, camera, fb_height);
    pickInPicture(s, camera.camera(), shown_content, s.result < 0 ? shown : -1, view_width, fb_height, scale);
    if (s.quit) glfwSetWindowShouldClose(window, GLFW_TRUE);
    stepPlay(s);
    drawPanel(s, io.DisplaySize.x, io.DisplaySize.y);
    if (s.help) drawHelp(s, io.DisplaySize.x - kPanelWidth, io.DisplaySize.y);
    ImGui::Render();

    const int node = s.browser.empty() ? -1 : s.browser.selected();
    const int contact = s.contact_node == node && s.result < 0 ? s.contact : -1;
    if (node != shown || s.result != shown_result || s.show != shown_with || contact != shown_contact) {
      try {
        const render::SceneContent content =
            s.result >= 0 ? doc.resultContent(s.result, s.show) : doc.content(node, s.show);
        list = render::buildDrawList(content);
        shown_content = content;
        if (contact >= 0 && contact < int(content.contacts.size()))
          render::addHighlight(list, content.contacts[size_t(contact)].point, "contact " + std::to_string(contact),
                               render::markerSize(content));
      } catch (const std::exception& e) {  // a node that cannot be drawn: say so, keep the last picture
        s.message = e.what();
      }
      shown = node, shown_result = s.result, shown_with = s.show, shown_contact = contact;
    }
    if (!framed || s.reframe) camera.frame(list.bounds(), double(view_width) / std::max(fb_height, 1));
    framed = true, s.reframe = false;
    if (fb_width > 0 && fb_height > 0) renderer.draw(list, camera.camera(), view_width, fb_height);
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());

    if (scripted) {
      const double waited = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
      if (planning && waited > o.timeout)
        throw Error("view: the planning took longer than --timeout " + std::to_string(int(o.timeout)) + " s");
      // written after the last key and a finished run (its end and its result are handed over under one lock, so a
      // run not running at the frame's start was taken in by this frame) or one held at its --steps (its report is
      // handed over before it holds), the picture being of the node selected; and two frames later, for a window
      // the last event opened measures its contents in its first frame and lays them out in the next
      settled = !planning && script.done() && shown == node && shown_result == s.result ? settled + 1 : 0;
      if (settled > 2) {
        render::writePng(renderer.readWindow(fb_width, fb_height), o.screenshot);
        if (s.result >= 0)
          std::printf("  wrote %s (result %d)\n", o.screenshot.c_str(), s.result);
        else
          std::printf("  wrote %s (node %d)\n", o.screenshot.c_str(), node);
        if (st.running)
          std::printf("  the planner held after step %d (%s %d of %d); %zu nodes so far\n", st.reports,
                      st.what == "grasps" ? "phase" : "trees finished", st.done, st.all,
                      s.doc.hasTrace() ? s.doc.trace().nodes.size() : size_t(0));
        else if (!s.message.empty())
          std::printf("  %s\n", s.message.c_str());
        return;
      }
    }
    context->swapBuffers();
  }
}

}  // namespace settle::viewer
