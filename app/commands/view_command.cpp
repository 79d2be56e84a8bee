// settle view: the interactive viewer. Opens a scene or meshes, a trace of either planner (or plans one in the
// background) and a result file of either planner, and steps through the trace's trees node by node and through the
// results one by one; --screenshot writes the window and quits.
#include <memory>
#include <string>
#include <vector>

#include "commands/cli_checks.h"
#include "commands/commands.h"
#include "commands/common.h"
#include "viewer/viewer_actions.h"
#include "viewer/viewer_app.h"
#include "viewer/viewer_document.h"

namespace settle::app {

void addViewCommand(CLI::App& root) {
  struct Options {
    viewer::ViewerInputs inputs;
    viewer::ViewerOptions view;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = root.add_subcommand(
      "view",
      "The interactive viewer: step through a trace's trees node by node and through result files, or plan in the "
      "background, paused and stepped at will");
  cmd->add_option("files", o->inputs.files, "a scene (S.json), or the object's mesh and the area it lies on")
      ->required();
  cmd->add_option("--trace", o->inputs.trace, "a trace (settle.trace/1) of either planner to step through");
  cmd->add_option("--placements", o->inputs.placements,
                  "a placement result (settle.placements/1, or settle validate --out's) to step through");
  cmd->add_option("--grasps", o->inputs.grasps, "a grasp result (settle.grasps/1) to step through");
  cmd->add_option("--result", o->view.result, "the result of --placements or --grasps shown first (rank, from 0)")
      ->check(nonNegativeNumber());
  cmd->add_option("--node", o->view.node, "the node shown first (default: the first tree's root)")
      ->check(nonNegativeNumber());
  cmd->add_option("--contact", o->view.contact, "with --node: mark this contact of the node in the picture")
      ->check(nonNegativeNumber());
  cmd->add_option("--plan", o->view.plan, "plan at once, in the background: placements or grasps");
  cmd->add_option("--at-placement", o->view.at_placement,
                  "with --plan grasps and --placements: grasp the object where this placement puts it, the area an "
                  "obstacle (as settle plan does)")
      ->check(nonNegativeNumber());
  cmd->add_option("--steps", o->view.steps,
                  "with --plan: hold the planner after this many of its steps (waves: every tree a level deeper, "
                  "or a phase of every approach); Step and Resume go on")
      ->check(positiveNumber());
  cmd->add_option("--save-trace", o->view.save_trace, "with --plan: write the planned trace here when it is done");
  cmd->add_option("--save-results", o->view.save_results,
                  "with --plan: write its results here when it is done (as settle place --out or settle grasp --out)");
  cmd->add_option("--gripper", o->inputs.gripper,
                  "the gripper URDF of grasps (default: the trace's, else the scene's, else the bundled hand)");
  cmd->add_option("--hand", o->inputs.hand,
                  "its hand file (default: NAME.hand.json beside the URDF, else the bundled one for its robot)");
  cmd->add_option("--pose", o->inputs.pose, "meshes: the object's pose, 16 numbers row-major");
  cmd->add_option("--scale", o->inputs.scale, "meshes: scale to metres (0.01 for centimetres)")
      ->check(positiveNumber());
  cmd->add_option("--up", o->inputs.up, "meshes: the up axis of the files: x, y or z");
  cmd->add_option("--width", o->view.width, "window width in pixels")->check(CLI::Range(320, 8192));
  cmd->add_option("--height", o->view.height, "window height in pixels")->check(CLI::Range(240, 8192));
  cmd->add_option("--screenshot", o->view.screenshot,
                  "write the window to this PNG and quit (after --keys, and after --plan finishes)");
  cmd->add_option("--keys", o->view.keys,
                  "with --screenshot: keys to press first, comma-separated (" + viewer::scriptedNames() + ")")
      ->delimiter(',');
  cmd->add_option("--mouse", o->view.mouse,
                  "with --screenshot, after the keys: mouse gestures, comma-separated: drag:DX:DY (turn the view), "
                  "pan:DX:DY, wheel:N (zoom), click:X:Y (window coordinates), click:@NAME (the panel's button, box or row "
                  "of that label), type:TEXT (into the field clicked)")
      ->delimiter(',');
  cmd->add_option("--timeout", o->view.timeout, "with --screenshot: most seconds to wait for --plan")
      ->check(positiveNumber());
  cmd->callback([o] {
    std::vector<std::string> inputs = o->inputs.files;
    inputs.insert(inputs.end(),
                  {o->inputs.trace, o->inputs.gripper, o->inputs.hand, o->inputs.placements, o->inputs.grasps});
    requireOutputs(o->view.screenshot, o->view.save_trace, "", inputs);
    requireOutputs(o->view.save_results, "", "", inputs);
    viewer::ViewerDocument doc(o->inputs);  // everything read and checked before a window opens
    viewer::runViewer(doc, o->view);
  });
}

}  // namespace settle::app
