#include "commands/grasp_pictures.h"

#include <filesystem>
#include <memory>

#include "settle/error.h"
#include "settle/render/gl/renderer.h"
#include "settle/render/scene_builder.h"

namespace settle::app {
namespace {

namespace fs = std::filesystem;

struct Job {
  std::string file;
  render::DrawList list;
};

Contacts asContacts(const std::vector<GraspContactPoint>& points, const Pose& world) {
  Contacts out;
  for (const GraspContactPoint& p : points)
    out.push_back({world * p.point, world.linear() * p.normal, ContactKind::VertexFace});
  return out;
}

}  // namespace

GraspScene::GraspScene(render::SceneContent scene, const Gripper& gripper)
    : gripper_(gripper), scene_(std::move(scene)) {
  for (const GripperLink& l : gripper.links)
    links_.push_back(l.mesh.triangles.empty() ? nullptr : std::make_shared<const Mesh>(l.mesh));
  scene_.show_gravity = false;
}

render::SceneContent GraspScene::at(const Pose& base, const std::map<std::string, double>& joints,
                                    const Contacts& contacts, const std::optional<TraceMotion>& motion,
                                    std::string title) const {
  render::SceneContent c = scene_;
  const JointValues q = jointValues(gripper_, joints, zeroValues(gripper_));
  const std::vector<Pose> poses = linkPoses(gripper_, q, base);
  for (size_t l = 0; l < links_.size(); ++l)
    if (links_[l]) c.gripper.push_back({links_[l], poses[l], gripper_.links[l].name});
  c.contacts = contacts;
  if (motion && motion->rotation) c.rotation_axis = render::DirectionMarker{motion->axis_point, motion->axis};
  if (motion && !motion->rotation)
    c.translation_direction = render::DirectionMarker{(base * gripper_.hand.palm).translation(), motion->direction};
  c.title = std::move(title);
  return c;
}

render::SceneContent graspResultContent(const render::SceneContent& scene, const Gripper& gripper, const Grasp& grasp,
                                        int index) {
  const Pose& world = scene.object->pose;
  Contacts contacts;
  for (const GraspContactPoint& c : grasp.contacts)
    contacts.push_back({world * c.point, world.linear() * c.normal, ContactKind::VertexFace});
  const std::string title = scene.title + "  grasp " + std::to_string(index) + "  epsilon " +
                            std::to_string(grasp.quality.epsilon).substr(0, 6);
  return GraspScene(scene, gripper).at(world * grasp.base_pose, grasp.joints, contacts, {}, title);
}

std::vector<std::string> writeGraspPictures(const Mesh& object, const Mesh* obstacle, const Gripper& gripper,
                                            const GraspResult& result, const Trace* trace, const std::string& dir,
                                            int top, const Pose& world, int width, int height) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (!fs::is_directory(dir, ec)) throw Error(dir + ": cannot create the snapshot folder");
  render::SceneContent around;
  around.object = render::PlacedMesh{std::make_shared<const Mesh>(object), world};
  if (obstacle) around.area = render::PlacedMesh{std::make_shared<const Mesh>(*obstacle), world};
  const GraspScene scene(std::move(around), gripper);
  std::vector<Job> jobs;
  for (int k = 0; k < top && k < static_cast<int>(result.grasps.size()); ++k) {
    const Grasp& g = result.grasps[k];
    const std::string title = "grasp " + std::to_string(k) + "  epsilon " +
                              std::to_string(g.quality.epsilon).substr(0, 6) +
                              (g.preset.empty() ? "" : "  " + g.preset);
    const render::SceneContent c = scene.at(world * g.base_pose, g.joints, asContacts(g.contacts, world), {}, title);
    jobs.push_back({(fs::path(dir) / ("grasp_" + std::to_string(k) + ".png")).string(), render::buildDrawList(c)});
  }
  if (trace && !result.grasps.empty() && result.grasps[0].trace_node >= 0) {
    const std::vector<int> path = tracePath(*trace, result.grasps[0].trace_node);
    for (size_t d = 0; d < path.size(); ++d) {
      const TraceNode n = movedBy(world, trace->nodes[path[d]]);
      const std::string title = "best, step " + std::to_string(d) + ": " + std::string(traceStepName(n.step)) +
                                (n.note.empty() ? "" : " (" + n.note + ")");
      jobs.push_back({(fs::path(dir) / ("best_step_" + std::to_string(d) + ".png")).string(),
                      render::buildDrawList(scene.at(n.pose, n.joints, n.contacts, n.motion, title))});
    }
  }
  const auto context = render::createContext("osmesa", {width, height, false, "settle"});
  render::Renderer renderer(*context);
  std::vector<render::Image> images;
  for (const Job& job : jobs)
    images.push_back(renderer.render(
        job.list, render::frameCamera(job.list.bounds(), render::CameraView::Iso, double(width) / height),
        {width, height, 4}));
  std::vector<std::string> written;
  for (size_t i = 0; i < jobs.size(); ++i) {
    render::writePng(images[i], jobs[i].file);
    written.push_back(jobs[i].file);
  }
  return written;
}

}  // namespace settle::app
