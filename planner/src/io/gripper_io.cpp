// Grippers from URDF (urdfdom) and back to URDF.
#include "settle/io/gripper_io.h"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>

#include "settle/error.h"
#include "settle/io/atomic_write.h"
#include "settle/io/hand_io.h"
#include "settle/io/mesh_io.h"
#include "settle/shapes.h"

namespace settle {
namespace fs = std::filesystem;
namespace {

constexpr int kCylinderSides = 24, kSphereRings = 8, kSphereSides = 16;

std::string quoted(const std::string& s) { return "'" + s + "'"; }

/// urdfdom reports through console_bridge; catch what it says so the error is ours, on one line.
class Capture : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) errors.push_back(text);
  }
  std::vector<std::string> errors;
};

std::string oneLine(std::string text) {
  for (char& c : text)
    if (c == '\n' || c == '\r' || c == '\t') c = ' ';
  while (!text.empty() && text.back() == ' ') text.pop_back();
  if (text.size() > 300) text = text.substr(0, 297) + "...";
  return text;
}

urdf::ModelInterfaceSharedPtr parse(const fs::path& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw Error(path.string() + ": no such file");
  if (fs::is_directory(path, ec)) throw Error(path.string() + ": is a directory, not a URDF file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path.string() + ": cannot open the file");
  std::stringstream text;
  text << in.rdbuf();
  if (text.str().empty()) throw Error(path.string() + ": empty file");
  static std::mutex mutex;  // console_bridge's handler is global
  const std::lock_guard lock(mutex);
  Capture capture;
  console_bridge::useOutputHandler(&capture);
  urdf::ModelInterfaceSharedPtr model;
  std::string thrown;
  try {
    model = urdf::parseURDF(text.str());
  } catch (const std::exception& e) {
    thrown = e.what();
  }
  console_bridge::restorePreviousOutputHandler();
  if (model) return model;
  // urdfdom reports from the most specific reason outwards ("does not specify limits", then "joint xml is not
  // initialized correctly"): keep them all, in that order
  std::string why = thrown;
  for (const std::string& e : capture.errors) why += (why.empty() ? "" : "; ") + e;
  if (why.empty()) why = "unknown error";
  if (why.find("No root link found") != std::string::npos)
    throw Error(path.string() + ": not a tree: every link has a parent joint, so the joints form a loop");
  throw Error(path.string() + ": not a valid URDF: " + oneLine(why));
}

Pose toPose(const urdf::Pose& p) {
  Pose pose = Pose::Identity();
  double x, y, z, w;
  p.rotation.getQuaternion(x, y, z, w);
  pose.linear() = Eigen::Quaterniond(w, x, y, z).normalized().toRotationMatrix();
  pose.translation() = Vec3(p.position.x, p.position.y, p.position.z);
  return pose;
}

void append(Mesh& into, const Mesh& part, const Pose& pose, const Vec3& scale = Vec3::Ones()) {
  const auto base = static_cast<uint32_t>(into.vertices.size());
  for (const Vec3& v : part.vertices) into.vertices.push_back(pose * v.cwiseProduct(scale));
  const bool mirrored = scale.prod() < 0;  // keeps outside outside
  for (auto t : part.triangles) {
    if (mirrored) std::swap(t[1], t[2]);
    into.triangles.push_back({base + t[0], base + t[1], base + t[2]});
  }
}

struct Lookup {
  fs::path found;
  std::string looked;  // where it looked, for the message
};

Lookup lookUp(const std::string& uri, const fs::path& urdf) {
  const fs::path folder = fs::absolute(urdf).lexically_normal().parent_path();
  std::vector<fs::path> candidates;
  const std::string package = "package://", file = "file://";
  Lookup out;
  if (uri.rfind(package, 0) == 0) {
    const std::string rest = uri.substr(package.size());
    const size_t slash = rest.find('/');
    const std::string name = rest.substr(0, slash);
    const std::string sub = slash == std::string::npos ? std::string() : rest.substr(slash + 1);
    if (name.empty() || sub.empty()) throw Error(urdf.string() + ": " + uri + ": expected package://NAME/PATH");
    std::vector<fs::path> roots;
    std::error_code ec;
    auto consider = [&](const fs::path& dir) {
      if (fs::is_directory(dir, ec) && std::find(roots.begin(), roots.end(), dir) == roots.end()) roots.push_back(dir);
    };
    if (const char* env = std::getenv("ROS_PACKAGE_PATH")) {
      std::stringstream list(env);
      for (std::string dir; std::getline(list, dir, ':');) {
        if (dir.empty()) continue;
        const fs::path d = fs::absolute(dir).lexically_normal();
        if (d.filename() == name) consider(d);
        consider(d / name);
      }
    }
    for (fs::path a = folder;; a = a.parent_path()) {
      if (a.filename() == name) consider(a);
      consider(a / name);
      if (a == a.parent_path()) break;
    }
    if (roots.empty()) {
      out.looked = "no folder named " + quoted(name) + " in ROS_PACKAGE_PATH or above the URDF";
      return out;
    }
    for (const fs::path& r : roots) candidates.push_back((r / sub).lexically_normal());
  } else if (uri.rfind(file, 0) == 0) {
    candidates.push_back(fs::path(uri.substr(file.size())).lexically_normal());
  } else {
    const fs::path p(uri);
    candidates.push_back((p.is_absolute() ? p : folder / p).lexically_normal());
  }
  std::error_code ec;
  for (const fs::path& c : candidates)
    if (fs::is_regular_file(c, ec)) {
      out.found = c;
      return out;
    }
  for (size_t i = 0; i < candidates.size(); ++i) out.looked += (i ? ", " : "") + candidates[i].string();
  return out;
}

/// A link's elements (collision or visual) as one mesh in the link frame.
template <class Element>
Mesh linkMesh(const fs::path& urdf, const std::string& link, const std::vector<std::shared_ptr<Element>>& elements,
              const char* kind) {
  Mesh mesh;
  for (const auto& e : elements) {
    if (!e || !e->geometry) continue;
    const Pose origin = toPose(e->origin);
    const std::string who = urdf.string() + ": link " + quoted(link) + ": " + kind;
    switch (e->geometry->type) {
      case urdf::Geometry::MESH: {
        const auto& g = static_cast<const urdf::Mesh&>(*e->geometry);
        const Lookup at = lookUp(g.filename, urdf);
        if (at.found.empty()) throw Error(who + " mesh " + g.filename + " not found (" + at.looked + ")");
        const Vec3 scale(g.scale.x, g.scale.y, g.scale.z);
        if (!scale.allFinite() || (scale.array() == 0.0).any())
          throw Error(who + " mesh " + g.filename + ": scale must be finite and non-zero");
        Mesh part;
        try {
          part = loadMesh(at.found.string());
        } catch (const Error& err) {
          throw Error(who + " mesh " + g.filename + ": " + err.what());
        }
        append(mesh, part, origin, scale);
        break;
      }
      case urdf::Geometry::BOX: {
        const auto& g = static_cast<const urdf::Box&>(*e->geometry);
        const Vec3 half = 0.5 * Vec3(g.dim.x, g.dim.y, g.dim.z);
        if (!((half.array() > 0.0).all() && half.allFinite())) throw Error(who + " box: sizes must be positive");
        append(mesh, makeBox(-half, half), origin);
        break;
      }
      case urdf::Geometry::CYLINDER: {
        const auto& g = static_cast<const urdf::Cylinder&>(*e->geometry);
        if (!(g.radius > 0.0 && g.length > 0.0 && std::isfinite(g.radius) && std::isfinite(g.length)))
          throw Error(who + " cylinder: radius and length must be positive");
        // URDF cylinders are centred on the origin; makeCylinder stands on z = 0
        append(mesh, makeCylinder(g.radius, g.length, kCylinderSides),
               origin * Eigen::Translation3d(0, 0, -0.5 * g.length));
        break;
      }
      case urdf::Geometry::SPHERE: {
        const auto& g = static_cast<const urdf::Sphere&>(*e->geometry);
        if (!(g.radius > 0.0 && std::isfinite(g.radius))) throw Error(who + " sphere: radius must be positive");
        append(mesh, makeSphere(g.radius, kSphereRings, kSphereSides), origin);
        break;
      }
    }
  }
  mesh.name = link;
  if (!mesh.triangles.empty()) finalizeMesh(mesh);
  return mesh;
}

JointType jointType(const fs::path& urdf, const urdf::Joint& j) {
  switch (j.type) {
    case urdf::Joint::REVOLUTE:
      return JointType::Revolute;
    case urdf::Joint::CONTINUOUS:
      return JointType::Continuous;
    case urdf::Joint::PRISMATIC:
      return JointType::Prismatic;
    case urdf::Joint::FIXED:
      return JointType::Fixed;
    case urdf::Joint::FLOATING:
    case urdf::Joint::PLANAR:
    case urdf::Joint::UNKNOWN:
      break;
  }
  const char* name = j.type == urdf::Joint::FLOATING ? "floating"
                     : j.type == urdf::Joint::PLANAR ? "planar"
                                                     : "unknown";
  throw Error(urdf.string() + ": joint " + quoted(j.name) + ": type " + name +
              " is not supported (fixed, revolute, continuous, prismatic)");
}

/// Links and joints in tree order (depth first from the root), so listings read from the palm outwards, finger by
/// finger.
void sortByTree(Gripper& g) {
  std::vector<GripperLink> links{g.links[static_cast<size_t>(g.root)]};
  std::vector<GripperJoint> joints;
  for (int j : g.joint_order) {
    joints.push_back(g.joints[static_cast<size_t>(j)]);
    links.push_back(g.links[static_cast<size_t>(g.joints[static_cast<size_t>(j)].child_link)]);
  }
  g.links = std::move(links);
  g.joints = std::move(joints);
  finalizeGripper(g);
}

// URDF text out

std::string number(double x) {
  if (std::abs(x) < 1e-15) x = 0.0;  // sin(pi) and friends
  char text[32];
  const auto end = std::to_chars(text, text + sizeof text, x).ptr;
  return std::string(text, end);
}

std::string triple(const Vec3& v) { return number(v.x()) + " " + number(v.y()) + " " + number(v.z()); }

std::string escaped(const std::string& s) {
  std::string out;
  for (char c : s) switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  return out;
}

/// URDF's rpy: R = Rz(yaw) Ry(pitch) Rx(roll).
Vec3 rollPitchYaw(const Mat3& r) {
  const double pitch = std::asin(std::clamp(-r(2, 0), -1.0, 1.0));
  if (std::abs(r(2, 0)) < 1.0 - 1e-12) return {std::atan2(r(2, 1), r(2, 2)), pitch, std::atan2(r(1, 0), r(0, 0))};
  return {0.0, pitch, std::atan2(-r(0, 1), r(1, 1))};  // gimbal lock: put it all in yaw
}

bool sameMesh(const Mesh& a, const Mesh& b) { return a.vertices == b.vertices && a.triangles == b.triangles; }

std::string fileStem(std::string name) {
  for (char& c : name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-')) c = '_';
  return name.empty() ? "mesh" : name;
}


}  // namespace

void warnOnStderr(const std::string& text) { std::fprintf(stderr, "settle: warning: %s\n", text.c_str()); }

fs::path defaultHandPath(const fs::path& urdf) {
  fs::path p = urdf;
  return p.replace_extension(".hand.json");
}

fs::path resolveMeshUri(const std::string& uri, const fs::path& urdf) {
  const Lookup at = lookUp(uri, urdf);
  if (at.found.empty()) throw Error(urdf.string() + ": mesh " + uri + " not found (" + at.looked + ")");
  return at.found;
}

Gripper loadGripper(const fs::path& urdf, const fs::path& hand, const WarningHandler& warn) {
  const urdf::ModelInterfaceSharedPtr model = parse(urdf);
  Gripper g;
  g.name = model->getName();
  g.source = urdf.string();
  std::vector<std::string> missing_visuals;
  std::string first_missing;
  for (const auto& [name, link] : model->links_) {
    GripperLink out;
    out.name = name;
    if (!link->collision_array.empty()) {
      out.mesh = linkMesh(urdf, name, link->collision_array, "collision");
      for (const auto& v : link->visual_array)
        if (v && v->geometry && v->geometry->type == urdf::Geometry::MESH) {
          const auto& m = static_cast<const urdf::Mesh&>(*v->geometry);
          const Lookup at = lookUp(m.filename, urdf);
          if (!at.found.empty()) continue;
          if (missing_visuals.empty()) first_missing = m.filename + " (" + at.looked + ")";
          missing_visuals.push_back(name);
          break;
        }
    } else {
      out.mesh = linkMesh(urdf, name, link->visual_array, "visual");  // the only geometry: an error if missing
    }
    g.links.push_back(std::move(out));
  }
  for (const auto& [name, joint] : model->joints_) {
    GripperJoint out;
    out.name = name;
    out.type = jointType(urdf, *joint);
    out.parent = joint->parent_link_name;
    out.child = joint->child_link_name;
    out.origin = toPose(joint->parent_to_joint_origin_transform);
    out.axis = Vec3(joint->axis.x, joint->axis.y, joint->axis.z);
    if (joint->limits) {
      out.lower = joint->limits->lower;
      out.upper = joint->limits->upper;
    }
    if (joint->mimic) out.mimic = Mimic{joint->mimic->joint_name, joint->mimic->multiplier, joint->mimic->offset};
    g.joints.push_back(std::move(out));
  }
  finalizeGripper(g);
  sortByTree(g);
  if (!missing_visuals.empty() && warn) {
    std::string links;
    for (size_t i = 0; i < missing_visuals.size() && i < 4; ++i) links += (i ? ", " : "") + missing_visuals[i];
    if (missing_visuals.size() > 4) links += " and " + std::to_string(missing_visuals.size() - 4) + " more";
    warn(urdf.string() + ": " + std::to_string(missing_visuals.size()) + " link" +
         (missing_visuals.size() > 1 ? "s have" : " has") + " a missing visual mesh (" + links +
         "; first: " + first_missing + "); using their collision meshes");
  }
  std::error_code ec;
  if (!hand.empty())
    loadHand(g, hand, warn);
  else if (fs::exists(defaultHandPath(urdf), ec))
    loadHand(g, defaultHandPath(urdf), warn);
  return g;
}

void saveGripper(const Gripper& g, const fs::path& urdf) {
  const fs::path folder = urdf.parent_path().empty() ? fs::path(".") : urdf.parent_path();
  std::error_code ec;
  fs::create_directories(folder / "meshes", ec);
  if (!fs::is_directory(folder / "meshes", ec))
    throw Error((folder / "meshes").string() + ": cannot create the folder");
  // one file per distinct mesh, named after the mesh
  std::vector<std::string> files(g.links.size());
  std::map<std::string, int> taken;  // file stem -> link that owns it
  for (size_t i = 0; i < g.links.size(); ++i) {
    const Mesh& m = g.links[i].mesh;
    if (m.triangles.empty()) continue;
    for (size_t k = 0; k < i && files[i].empty(); ++k)
      if (!files[k].empty() && sameMesh(g.links[k].mesh, m)) files[i] = files[k];
    if (!files[i].empty()) continue;
    std::string stem = fileStem(m.name.empty() ? g.links[i].name : m.name);
    if (taken.count(stem)) stem = fileStem(g.links[i].name);
    for (int n = 2; taken.count(stem); ++n) stem = fileStem(g.links[i].name) + "_" + std::to_string(n);
    taken[stem] = static_cast<int>(i);
    files[i] = "meshes/" + stem + ".obj";
    saveMesh(m, (folder / files[i]).string());
  }
  std::string x = "<?xml version=\"1.0\"?>\n<!-- written by settle -->\n<robot name=\"" + escaped(g.name) + "\">\n";
  for (size_t i = 0; i < g.links.size(); ++i) {
    const std::string& name = g.links[i].name;
    if (files[i].empty()) {
      x += "  <link name=\"" + escaped(name) + "\"/>\n";
      continue;
    }
    const std::string geometry = "<geometry><mesh filename=\"" + escaped(files[i]) + "\"/></geometry>";
    x += "  <link name=\"" + escaped(name) + "\">\n    <visual>" + geometry + "</visual>\n    <collision>" + geometry +
         "</collision>\n  </link>\n";
  }
  for (const GripperJoint& j : g.joints) {
    x += "  <joint name=\"" + escaped(j.name) + "\" type=\"" + jointTypeName(j.type) + "\">\n";
    x += "    <origin xyz=\"" + triple(j.origin.translation()) + "\" rpy=\"" + triple(rollPitchYaw(j.origin.linear())) +
         "\"/>\n";
    x += "    <parent link=\"" + escaped(j.parent) + "\"/>\n    <child link=\"" + escaped(j.child) + "\"/>\n";
    if (j.moves()) x += "    <axis xyz=\"" + triple(j.axis) + "\"/>\n";
    if (j.type == JointType::Revolute || j.type == JointType::Prismatic)
      x += "    <limit lower=\"" + number(j.lower) + "\" upper=\"" + number(j.upper) +
           "\" effort=\"10\" velocity=\"1\"/>\n";
    if (j.moves() && j.mimic)
      x += "    <mimic joint=\"" + escaped(j.mimic->joint) + "\" multiplier=\"" + number(j.mimic->multiplier) +
           "\" offset=\"" + number(j.mimic->offset) + "\"/>\n";
    x += "  </joint>\n";
  }
  x += "</robot>\n";
  writeFileAtomically(x, urdf.string());
  if (!g.hand.empty()) saveHand(g, defaultHandPath(urdf));
}

}  // namespace settle
