#include "viewer/planning_jobs.h"

#include "commands/backend_choice.h"
#include "settle/backend.h"
#include "settle/error.h"
#include "settle/grasp.h"
#include "settle/placement.h"
#include "settle/simplify.h"

namespace settle::viewer {
namespace {

constexpr int kTriangles = 1000;  // the paper's, and settle place's and settle grasp's default

Mesh simplified(const Mesh& mesh) {
  return mesh.triangles.size() > size_t(kTriangles) ? simplifyMesh(mesh, kTriangles) : mesh;
}

}  // namespace

PlannerSession::Job placementJob(const ViewerDocument& doc) {
  const render::SceneContent& base = doc.base();
  if (!base.area) throw Error("view: placements need an area to lie on");
  PlacementParams p;
  p.gravity = base.gravity;
  if (doc.scene()) p = doc.scene()->placement.over(p);  // what the scene's "planner" object sets
  return [object = base.object->mesh, object_pose = base.object->pose, area = base.area->mesh,
          area_pose = base.area->pose, p](const PlannerSession::Progress& progress) {
    const Mesh o = simplified(*object), a = transformed(*area, area_pose);
    BackendOptions options;
    options.tolerance = defaultTolerance(o, a);
    auto backend = app::makeBackend("auto", options);
    Trace trace;
    planPlacements(o, a, p, *backend, &trace, object_pose, [&](int done, int all) { progress(done, all, trace); });
    return trace;
  };
}

PlannerSession::Job graspJob(ViewerDocument& doc) {
  const render::SceneContent& base = doc.base();
  const Gripper* gripper = &doc.gripper();
  std::shared_ptr<const Mesh> area = base.area ? base.area->mesh : nullptr;
  const Pose to_object = base.object->pose.inverse() * (base.area ? base.area->pose : Pose::Identity());
  return [object = base.object->mesh, area, to_object, gripper,
          file = doc.gripperFile()](const PlannerSession::Progress& progress) {
    const Mesh o = simplified(*object);
    std::optional<Mesh> obstacle;
    if (area) obstacle = transformed(*area, to_object);
    BackendOptions options;
    options.tolerance = defaultTolerance(o, o);
    auto backend = app::makeBackend("auto", options);
    Trace trace;
    trace.gripper = file;
    planGrasps(o, *gripper, GraspParams{}, *backend, &trace, {obstacle ? &*obstacle : nullptr},
               [&](int done, int all) { progress(done, all, trace); });
    return trace;
  };
}

}  // namespace settle::viewer
