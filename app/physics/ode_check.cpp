#include "physics/ode_check.h"

#include <ode/ode.h>

#include <cmath>
#include <cstdarg>
#include <vector>

#include "settle/error.h"
#include "settle/simplify.h"

namespace settle::physics {
namespace {

// A trimesh's arrays: ODE keeps pointers to them, so they live as long as the geom.
struct TriangleData {
  std::vector<float> vertices;
  std::vector<dTriIndex> indices;
  dTriMeshDataID data = nullptr;

  TriangleData(const Mesh& mesh, const Vec3& shift) {
    for (const Vec3& v : mesh.vertices)
      for (int k = 0; k < 3; ++k) vertices.push_back(float(v[k] - shift[k]));
    for (const auto& t : mesh.triangles)
      for (uint32_t i : t) indices.push_back(dTriIndex(i));
    data = dGeomTriMeshDataCreate();
    dGeomTriMeshDataBuildSingle(data, vertices.data(), 3 * sizeof(float), int(mesh.vertices.size()), indices.data(),
                                int(indices.size()), 3 * sizeof(dTriIndex));
  }
  ~TriangleData() { dGeomTriMeshDataDestroy(data); }
  TriangleData(const TriangleData&) = delete;
  TriangleData& operator=(const TriangleData&) = delete;
};

}  // namespace

struct OdeScene::Impl {
  OdeParams params;
  dWorldID world = nullptr;
  dSpaceID space = nullptr;
  dJointGroupID contacts = nullptr;
  std::unique_ptr<TriangleData> area_data, object_data;
  dGeomID area_geom = nullptr, object_geom = nullptr;
  dBodyID body = nullptr;
  Vec3 centre = Vec3::Zero();  // the object's centre of mass in its mesh frame: the body's origin

  Impl(const Mesh& object, const Mesh& area, const OdeParams& p) : params(p) {
    if (object.triangles.empty()) throw Error(object.name + ": the object has no triangles");
    if (area.triangles.empty()) throw Error(area.name + ": the area has no triangles");
    if (!(p.hz >= 60) || !(p.friction >= 0) || !(p.gravity > 0) || !(p.lift >= 0))
      throw Error("ode: hz must be at least 60, friction and lift not negative, gravity positive");
    dInitODE2(0);
    // ODE's messages are notes (its trimesh collider's contact cache overflowing on dense meshes), not errors
    dSetMessageHandler([](int, const char*, va_list) {});
    world = dWorldCreate();
    space = dHashSpaceCreate(nullptr);
    contacts = dJointGroupCreate(0);
    area_data = std::make_unique<TriangleData>(area, Vec3::Zero());
    area_geom = dCreateTriMesh(space, area_data->data, nullptr, nullptr, nullptr);

    const Mesh collision = p.triangles > 0 && object.triangles.size() > p.triangles ? simplifyMesh(object, p.triangles)
                                                                                      : object;
    // mass properties from the closed mesh, about its centre of mass (ODE wants the body's origin there)
    TriangleData probe(collision, Vec3::Zero());
    dGeomID probe_geom = dCreateTriMesh(nullptr, probe.data, nullptr, nullptr, nullptr);
    dMass mass;
    dMassSetTrimeshTotal(&mass, 1.0, probe_geom);
    dGeomDestroy(probe_geom);
    if (!std::isfinite(mass.c[0]) || !(mass.I[0] > 0))
      throw Error(object.name + ": ode: no mass properties (is the mesh closed?)");
    centre = Vec3(mass.c[0], mass.c[1], mass.c[2]);
    dMassTranslate(&mass, -mass.c[0], -mass.c[1], -mass.c[2]);
    object_data = std::make_unique<TriangleData>(collision, centre);
    body = dBodyCreate(world);
    dBodySetMass(body, &mass);
    object_geom = dCreateTriMesh(space, object_data->data, nullptr, nullptr, nullptr);
    dGeomSetBody(object_geom, body);
  }

  ~Impl() {
    dGeomDestroy(object_geom);
    dGeomDestroy(area_geom);
    dBodyDestroy(body);
    dJointGroupDestroy(contacts);
    dSpaceDestroy(space);
    dWorldDestroy(world);
  }

  static void nearCallback(void* self, dGeomID a, dGeomID b) {
    Impl& s = *static_cast<Impl*>(self);
    constexpr int kMax = 64;
    dContact c[kMax];
    const int n = dCollide(a, b, kMax, &c[0].geom, sizeof(dContact));
    for (int k = 0; k < n; ++k) {
      c[k].surface.mode = dContactApprox1;
      c[k].surface.mu = s.params.friction;
      dJointAttach(dJointCreateContact(s.world, s.contacts, &c[k]), dGeomGetBody(a), dGeomGetBody(b));
    }
  }
};

OdeScene::OdeScene(const Mesh& object, const Mesh& area, const OdeParams& params)
    : impl_(std::make_unique<Impl>(object, area, params)) {}
OdeScene::~OdeScene() = default;

HoldResult OdeScene::hold(const Pose& pose, const Vec3& gravity, double seconds) {
  if (!(seconds > 0) || !(seconds < 1e4)) throw Error("ode: seconds must be positive");
  if (!(gravity.norm() > 0) || !gravity.allFinite()) throw Error("ode: gravity must be a non-zero vector");
  Impl& s = *impl_;
  const Vec3 down = gravity.normalized();
  const Vec3 g = down * s.params.gravity;
  dWorldSetGravity(s.world, g.x(), g.y(), g.z());
  const Vec3 start = pose * s.centre - s.params.lift * down;
  const Eigen::Quaterniond q0(pose.linear());
  dBodySetPosition(s.body, start.x(), start.y(), start.z());
  const dQuaternion q = {q0.w(), q0.x(), q0.y(), q0.z()};
  dBodySetQuaternion(s.body, q);
  dBodySetLinearVel(s.body, 0, 0, 0);
  dBodySetAngularVel(s.body, 0, 0, 0);
  const int steps = int(std::ceil(seconds * s.params.hz));
  for (int i = 0; i < steps; ++i) {
    dSpaceCollide(s.space, &s, &Impl::nearCallback);
    dWorldStep(s.world, 1.0 / s.params.hz);
    dJointGroupEmpty(s.contacts);
  }
  const dReal* p = dBodyGetPosition(s.body);
  const dReal* r = dBodyGetQuaternion(s.body);
  const Vec3 end(p[0], p[1], p[2]);
  const Eigen::Quaterniond q1(r[0], r[1], r[2], r[3]);
  HoldResult h;
  h.final_pose = Eigen::Translation3d(end) * q1.normalized() * Eigen::Translation3d(-s.centre);
  const Vec3 planned = pose * s.centre;
  h.moved = end.allFinite() ? (end - planned).norm() : INFINITY;
  h.turned = q1.coeffs().allFinite() ? q1.normalized().angularDistance(q0) : INFINITY;
  h.held = h.moved < kHoldDistance && h.turned < kHoldAngle;
  return h;
}

}  // namespace settle::physics
