#pragma once
// Parsing and printing shared by the commands.
#include <CLI/CLI.hpp>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "settle/contact.h"
#include "settle/grasp.h"
#include "settle/gripper.h"
#include "settle/io/scene.h"
#include "settle/placement.h"
#include "settle/types.h"

namespace settle::app {

/// "x,y,z" -> vector; throws settle::Error naming the option.
Vec3 parseVec3(const std::string& text, const std::string& option);
/// 16 comma-separated numbers, row-major -> rigid pose; throws for a non-rigid or malformed matrix.
Pose parsePose(const std::string& text, const std::string& option);

/// Throws settle::Error for an output path that cannot be written (an empty one is not asked for): the result and
/// trace files, and the snapshot folder to be created; and for a result or trace file that is one of the run's
/// inputs. Called before planning, so a typo fails at once.
void requireOutputs(const std::string& out, const std::string& trace, const std::string& snapshot_dir,
                    const std::vector<std::string>& inputs);
/// Throws settle::Error when `output` is one of `inputs` (the same file by any path: a result written over the
/// object's mesh would lose it). Empty paths and inputs that do not exist are passed over.
void requireNotInput(const std::string& output, const std::vector<std::string>& inputs);

/// The options given on `command`'s command line, named as a scene's "planner" object names them ("--tipping-angle"
/// as tipping_angle): what a scene's values must not replace.
std::set<std::string> givenOptions(const CLI::App& command);

/// --com: vertex, surface or volume; throws settle::Error otherwise.
CentreOfMass parseCentreOfMass(const std::string& text);
/// A progress bar on standard error (only where it is a terminal): "  LABEL [####....] done/all UNIT".
void progressBar(const char* label, const char* unit, int done, int all);

/// The scene's "gripper": {"urdf": PATH, "hand": PATH}, paths relative to the scene file; fills urdf and hand
/// where they are still empty (options given on the command line win).
void gripperFromScene(const Scene& scene, std::string& urdf, std::string& hand);

/// The bundled gripper's URDF (settle_hand): what grasp plans with when no gripper is named.
std::string defaultGripper();

/// loadGripper(urdf, hand), and where no hand file is given or lies beside the URDF, the bundled one written for its
/// robot (assets/grippers/hands/), said in one line on stderr: the real SDH and Robotiq models need no --hand.
Gripper openGripper(const std::string& urdf, const std::string& hand);

/// The gripper grasps (and grasp traces) are drawn and planned with: `urdf` and `hand` as given on the command line,
/// else the URDF `file_gripper` names (a grasp trace's or result's; may be empty) with its `file_hand` (where that
/// file is still there), else the scene's (when given), else the bundled hand; hand files otherwise as openGripper()
/// finds them. `chosen` (when given) receives the URDF's path. Throws settle::Error when it does not load.
Gripper chooseGripper(std::string urdf, std::string hand, const std::string& file_gripper, const std::string& file_hand,
                      const Scene* scene, std::string* chosen = nullptr);

/// Throws settle::Error "KEY: NAME is not a joint of GRIPPER_NAME ..." for a joint `gripper` lacks, saying which
/// gripper the file was `planned` with (its URDF; empty when the file names none) and to give it with --gripper.
void requireJoints(const std::string& key, const std::map<std::string, double>& joints, const Gripper& gripper,
                   const std::string& gripper_name, const std::string& planned);

/// The joint values of grasp `index` of `result` (read from `file`) for `gripper`, named `gripper_name` in messages:
/// a joint the gripper lacks, or a base pose not finite, is one error naming the grasp, the gripper it was planned
/// with and --gripper.
JointValues graspJointValues(const std::string& file, const GraspResult& result, size_t index, const Gripper& gripper,
                             const std::string& gripper_name);

nlohmann::json toJson(const Vec3& v);
nlohmann::json toJson(const Contact& c);
nlohmann::json toJson(const Contacts& contacts);

}  // namespace settle::app
