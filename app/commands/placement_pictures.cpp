#include "commands/placement_pictures.h"

#include <filesystem>
#include <memory>

#include "settle/error.h"
#include "settle/render/gl/renderer.h"
#include "settle/render/scene_builder.h"

namespace settle::app {
namespace {

namespace fs = std::filesystem;

render::SceneContent content(const std::shared_ptr<const Mesh>& object, const std::shared_ptr<const Mesh>& area,
                             const Vec3& gravity) {
  render::SceneContent c;
  c.object = render::PlacedMesh{object, Pose::Identity()};
  c.area = render::PlacedMesh{area, Pose::Identity()};
  c.gravity = gravity;
  return c;
}

struct Job {
  std::string file;
  render::DrawList list;
  Eigen::AlignedBox3d frame;  // what the camera frames
};

}  // namespace

render::SceneContent placementNodeContent(render::SceneContent c, const TraceNode& n) {
  c.object->pose = n.pose;
  c.contacts = n.contacts;
  if (n.stability) {
    c.support_polygon = n.stability->hull;
    c.com = n.stability->com;
    if (!n.stability->hull.empty()) c.com_projection = n.stability->com_projection;
    if (!n.stability->stable && n.stability->failure_direction.norm() > 0)
      c.failure_direction = render::DirectionMarker{n.stability->com_projection, n.stability->failure_direction};
  }
  if (n.motion) {
    if (n.motion->rotation)
      c.rotation_axis = render::DirectionMarker{n.motion->axis_point, n.motion->axis};
    else
      c.translation_direction = render::DirectionMarker{n.pose * Vec3::Zero(), n.motion->direction};
  }
  return c;
}

render::SceneContent placementResultContent(render::SceneContent c, const Placement& p) {
  c.object->pose = p.pose;
  c.contacts = p.contacts;
  c.support_polygon = p.support_hull;
  c.com = p.com;
  c.title += "  placement " + std::to_string(p.rank) + "  quality " + std::to_string(p.quality).substr(0, 5) +
             (p.stable ? "" : "  (not stable)");
  return c;
}

Eigen::AlignedBox3d closeUp(const Mesh& object, const Pose& pose) {
  Eigen::AlignedBox3d box;
  for (const Vec3& v : object.vertices) box.extend(pose * v);
  const Vec3 margin = Vec3::Constant(box.diagonal().norm() * 0.15);
  return {box.min() - margin, box.max() + margin};
}

std::vector<std::string> writePlacementPictures(const Mesh& object, const Mesh& area, const PlacementResult& result,
                                                const Trace& trace, const std::string& dir, int top, int width,
                                                int height) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (!fs::is_directory(dir, ec)) throw Error(dir + ": cannot create the snapshot folder");
  const auto obj = std::make_shared<const Mesh>(object);
  const auto ar = std::make_shared<const Mesh>(area);
  const render::SceneContent base = content(obj, ar, result.gravity);
  std::vector<Job> jobs;
  for (int k = 0; k < top && k < static_cast<int>(result.placements.size()); ++k) {
    const Placement& p = result.placements[k];
    render::SceneContent c = placementNodeContent(base, trace.nodes.at(p.trace_node));
    c.title = "placement " + std::to_string(k) + "  quality " + std::to_string(p.quality).substr(0, 5);
    const render::DrawList list = render::buildDrawList(c);
    const std::string name = "placement_" + std::to_string(k);
    jobs.push_back({(fs::path(dir) / (name + ".png")).string(), list, list.bounds()});
    jobs.push_back({(fs::path(dir) / (name + "_close.png")).string(), list, closeUp(object, p.pose)});
  }
  if (!result.placements.empty()) {
    const std::vector<int> path = tracePath(trace, result.placements[0].trace_node);
    for (size_t d = 0; d < path.size(); ++d) {
      const TraceNode& n = trace.nodes[path[d]];
      render::SceneContent c = placementNodeContent(base, n);
      c.title = "best, step " + std::to_string(d) + ": " + std::string(traceStepName(n.step)) + " -> " +
                std::string(traceOutcomeName(n.outcome));
      const render::DrawList list = render::buildDrawList(c);
      jobs.push_back({(fs::path(dir) / ("best_step_" + std::to_string(d) + ".png")).string(), list, list.bounds()});
    }
  }
  const auto context = render::createContext("osmesa", {width, height, false, "settle"});
  render::Renderer renderer(*context);
  std::vector<render::Image> images;
  for (const Job& job : jobs)
    images.push_back(renderer.render(
        job.list, render::frameCamera(job.frame, render::CameraView::Iso, double(width) / height), {width, height, 4}));
  std::vector<std::string> written;
  for (size_t i = 0; i < jobs.size(); ++i) {
    render::writePng(images[i], jobs[i].file);
    written.push_back(jobs[i].file);
  }
  return written;
}

}  // namespace settle::app
