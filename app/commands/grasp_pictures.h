#pragma once
// Pictures of grasp results: the top grasps, and every step of the best one's tree (approach, base turns, fingers).
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "settle/grasp.h"
#include "settle/gripper.h"
#include "settle/mesh.h"
#include "settle/render/scene_builder.h"
#include "settle/trace.h"

namespace settle::app {

/// The hand drawn around an object: the gripper's link meshes shared once, posed anew for each picture.
class GraspScene {
 public:
  /// `scene` holds the object (and the obstacle, if any) where the pictures show them; base poses, contacts and
  /// motions given to `at` are in the pictures' frame.
  GraspScene(render::SceneContent scene, const Gripper& gripper);

  /// The hand at a base pose and joint values (by name), with contacts and the motion that led there.
  render::SceneContent at(const Pose& base, const std::map<std::string, double>& joints, const Contacts& contacts,
                          const std::optional<TraceMotion>& motion, std::string title) const;

 private:
  const Gripper& gripper_;
  render::SceneContent scene_;
  std::vector<std::shared_ptr<const Mesh>> links_;
};

/// Grasp `index` of a result as a picture: `gripper` at the grasp's base pose and joint angles around the object of
/// `scene`, whose pose maps the object's frame (the grasp's) into the picture's, with the grasp's contacts; titled with
/// its rank and epsilon. The grasp's joints must be the gripper's (graspJointValues checks them).
render::SceneContent graspResultContent(const render::SceneContent& scene, const Gripper& gripper, const Grasp& grasp,
                                        int index);

/// Writes DIR/grasp_K.png for the first `top` grasps and, when `trace` is given, DIR/best_step_D.png along the best
/// one's path from its root. The obstacle (if any) is given in the object's frame, and `world` maps that frame into
/// the pictures' (the object where it stands). Returns the files written. Renders everything before writing anything.
std::vector<std::string> writeGraspPictures(const Mesh& object, const Mesh* obstacle, const Gripper& gripper,
                                            const GraspResult& result, const Trace* trace, const std::string& dir,
                                            int top, const Pose& world = Pose::Identity(), int width = 1280,
                                            int height = 720);

}  // namespace settle::app
