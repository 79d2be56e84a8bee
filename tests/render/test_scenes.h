#pragma once
// The fixed scenes of the render tests: built by hand so that every marker's place is known.
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include "settle/io/mesh_io.h"
#include "settle/render/scene_builder.h"
#include "settle/shapes.h"

namespace settle::test {

/// A 10 cm cube standing on a 30 cm plane at z = 0: its 4 bottom corners touch the plane (vertex_face, normal +z),
/// the support polygon is its bottom square, the centre of mass is its centre, projected to (0, 0, 0).
inline render::SceneContent cubeOnPlane() {
  render::SceneContent c;
  c.title = "cube on a plane";
  c.object = render::PlacedMesh{std::make_shared<const Mesh>(makeBox({-0.05, -0.05, 0}, {0.05, 0.05, 0.1})),
                                Pose::Identity()};
  c.area = render::PlacedMesh{std::make_shared<const Mesh>(makePlane(0.15)), Pose::Identity()};
  for (const Vec3& p : {Vec3(-0.05, -0.05, 0), Vec3(0.05, -0.05, 0), Vec3(0.05, 0.05, 0), Vec3(-0.05, 0.05, 0)}) {
    c.contacts.push_back({p, Vec3::UnitZ(), ContactKind::VertexFace});
    c.support_polygon.push_back(p);
  }
  c.com = Vec3(0, 0, 0.05);
  c.com_projection = Vec3(0, 0, 0);
  return c;
}

/// An object in centimetres with Y up, as an OBJ: a 10 x 10 cm base 4 cm tall and a 4 x 4 cm tower on it, 12 cm in
/// all. Loaded with scale 0.01 and up y it must stand 0.12 m tall along world Z.
inline std::string writeYupCentimetreObj(const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "tower_yup_cm.obj").string();
  std::ofstream out(path);
  auto box = [&](double x0, double y0, double z0, double x1, double y1, double z1, int base) {
    for (int i = 0; i < 8; ++i)
      out << "v " << (i & 1 ? x1 : x0) << ' ' << (i & 2 ? y1 : y0) << ' ' << (i & 4 ? z1 : z0) << '\n';
    // faces counter-clockwise seen from outside (vertex i: bit 0 x, bit 1 y, bit 2 z)
    const int f[12][3] = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                          {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
    for (const auto& t : f) out << "f " << base + t[0] << ' ' << base + t[1] << ' ' << base + t[2] << '\n';
  };
  box(-5, 0, -5, 5, 4, 5, 1);
  box(-2, 4, -2, 2, 12, 2, 9);
  return path;
}

inline render::SceneContent yupCentimetreScene(const std::filesystem::path& dir) {
  render::SceneContent c;
  c.title = "Y-up centimetres";
  const Mesh mesh = loadMesh(writeYupCentimetreObj(dir), {0.01, 'y'});
  c.object = render::PlacedMesh{std::make_shared<const Mesh>(mesh), Pose::Identity()};
  return c;
}

/// MustardBottle standing on the floor of the bus bin (floor top at z = 0.0011; the bottle's lowest point at
/// z = -0.0840 in its file), turned 30 degrees about Z.
inline render::SceneContent mustardInBin(const std::filesystem::path& data) {
  render::SceneContent c;
  c.title = "MustardBottle in busbin";
  Pose pose = Pose::Identity();
  pose.linear() = Eigen::AngleAxisd(M_PI / 6, Vec3::UnitZ()).toRotationMatrix();
  pose.translation() = Vec3(0.05, 0.08, 0.0851);
  c.object = render::PlacedMesh{
      std::make_shared<const Mesh>(loadMesh((data / "objects/ycb/MustardBottle.obj").string())), pose};
  c.area = render::PlacedMesh{std::make_shared<const Mesh>(loadMesh((data / "areas/busbin.stl").string())),
                              Pose::Identity()};
  return c;
}

}  // namespace settle::test
