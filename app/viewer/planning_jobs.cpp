#include "viewer/planning_jobs.h"

#include "commands/backend_choice.h"
#include "settle/backend.h"
#include "settle/error.h"
#include "settle/grasp.h"
#include "settle/placement.h"
#include "settle/simplify.h"

namespace settle::viewer {
namespace {

Mesh simplified(const Mesh& mesh, int triangles) {
  return triangles > 0 && mesh.triangles.size() > size_t(triangles) ? simplifyMesh(mesh, triangles) : mesh;
}

}  // namespace

PlacementParams defaultPlacementParams(const ViewerDocument& doc) {
  PlacementParams p;
  p.gravity = doc.base().gravity;
  if (doc.scene()) p = doc.scene()->placement.over(p);  // what the scene's "planner" object sets
  return p;
}

PlannerSession::Job placementJob(const ViewerDocument& doc, const PlacementParams& p, int triangles) {
  const render::SceneContent& base = doc.base();
  if (!base.area) throw Error("view: placements need an area to lie on");
  return [object = base.object->mesh, object_pose = base.object->pose, area = base.area->mesh,
          area_pose = base.area->pose, p, triangles](const PlannerSession::Progress& progress) {
    const Mesh o = simplified(*object, triangles), a = transformed(*area, area_pose);
    BackendOptions options;
    options.tolerance = defaultTolerance(o, a);
    auto backend = app::makeBackend("auto", options);
    PlannerSession::Planned planned;
    Trace& trace = planned.trace;
    planned.placements =
        planPlacements(o, a, p, *backend, &trace, object_pose, [&](int done, int all) { progress(done, all, trace); });
    planned.placements->object = object->name;
    planned.placements->area = area->name;
    planned.placements->device = app::backendDevice(*backend);
    return planned;
  };
}

PlannerSession::Job graspJob(ViewerDocument& doc, const GraspParams& params, int triangles) {
  const render::SceneContent& base = doc.base();
  const Gripper* gripper = &doc.gripper();
  std::shared_ptr<const Mesh> area = base.area ? base.area->mesh : nullptr;
  const Pose to_object = base.object->pose.inverse() * (base.area ? base.area->pose : Pose::Identity());
  return [object = base.object->mesh, area, to_object, gripper, file = doc.gripperFile(), params,
          triangles](const PlannerSession::Progress& progress) {
    const Mesh o = simplified(*object, triangles);
    std::optional<Mesh> obstacle;
    if (area) obstacle = transformed(*area, to_object);
    BackendOptions options;
    options.tolerance = defaultTolerance(o, o);
    auto backend = app::makeBackend("auto", options);
    PlannerSession::Planned planned;
    Trace& trace = planned.trace;
    trace.gripper = file;
    trace.hand = gripper->hand.source;
    planned.grasps = planGrasps(o, *gripper, params, *backend, &trace, {obstacle ? &*obstacle : nullptr},
                                [&](int done, int all) { progress(done, all, trace); });
    planned.grasps->object = object->name;
    planned.grasps->gripper = file;
    planned.grasps->hand = gripper->hand.source;
    planned.grasps->device = app::backendDevice(*backend);
    return planned;
  };
}

}  // namespace settle::viewer
