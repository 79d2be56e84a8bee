// The OpenGL 3.3 core renderer: draws a DrawList, nothing else. Passes, in order:
//   1. xray meshes (the object) and markers, opaque, marking their pixels in the stencil buffer;
//   2. the other meshes (the area): opaque on unmarked pixels, see-through (kSeeThroughAlpha) on marked ones, so the
//      area turns transparent exactly where it hides the object and its markers. All surfaces are pushed back by a
//      polygon offset so that edges and polygons on them win;
//   3. lines: mesh creases, the grid, segments;
//   4. filled polygons and transparent meshes, blended, no depth writes;
//   5. the ghost pass: xray markers where something hides them (depth GREATER), blended at kGhostMarkerAlpha;
//   6. the screen-space overlay: legend, labels, title.
#include "settle/render/gl/renderer.h"

#include <algorithm>
#include <cmath>
#include <string_view>
#include <unordered_map>

#include "gl_api.h"
#include "offscreen.h"
#include "overlay.h"
#include "primitives.h"
#include "settle/error.h"
#include "settle/render/mesh_geometry.h"
#include "settle/render/scene_builder.h"

namespace settle::render {

std::string_view shaderSource(std::string_view name);  // embedded_shaders.cpp, generated

namespace {

constexpr float kSeeThroughAlpha = 0.45f;   // the area where it hides the object
constexpr float kGhostMarkerAlpha = 0.75f;  // markers: hidden contacts must still read
constexpr float kEdgeWidth = 1.3f;

struct Attribs {  // vertex attribute locations shared by the shaders
  static constexpr GLuint kPosition = 0, kNormal = 1, kModel = 2, kColor = 6;
  static constexpr GLuint kLineColor = 1, kLineWidth = 2;
};

Eigen::Matrix4f toFloat(const Eigen::Matrix4d& m) { return m.cast<float>(); }

struct Instance {
  float model[16];  // column-major
  float color[4];
};

Instance makeInstance(const Eigen::Matrix4d& m, const Color& c, float alpha = 1.0f) {
  Instance inst;
  const Eigen::Matrix4f f = toFloat(m);
  std::copy(f.data(), f.data() + 16, inst.model);
  inst.color[0] = c.r, inst.color[1] = c.g, inst.color[2] = c.b, inst.color[3] = c.a * alpha;
  return inst;
}

struct LineVertex {
  float p[3];
  float c[4];
  float width;
};

}  // namespace

struct Renderer::Impl {
  GlContext* context = nullptr;
  GlApi gl;
  GLuint mesh_program = 0, line_program = 0, overlay_program = 0;

  struct GpuMesh {
    std::weak_ptr<const Mesh> owner;
    GLuint vao = 0, buffers[2] = {0, 0};
    GLsizei count = 0;
    GLuint edge_vao = 0, edge_buffer = 0;
    GLsizei edge_count = 0;
  };
  std::unordered_map<const Mesh*, GpuMesh> meshes;

  struct GpuPrimitive {
    GLuint vao = 0, buffers[3] = {0, 0, 0};  // positions, normals, instances
    GLsizei count = 0;
  };
  GpuPrimitive sphere, cylinder, cone;
  GLuint dyn_mesh_vao = 0, dyn_mesh_buffers[2] = {0, 0};  // polygons: positions, normals
  GLuint line_vao = 0, line_buffer = 0;
  GLuint overlay_vao = 0, overlay_buffer = 0;

  // current frame
  Eigen::Matrix4f view_proj;
  Vec3 eye, key_light;
  int width = 0, height = 0;

  GLuint compile(GLenum type, const char* name) {
    const std::string_view src = shaderSource(name);
    if (src.empty()) throw Error(std::string("shader ") + name + " is not embedded");
    const GLuint s = gl.CreateShader(type);
    const GLchar* text = src.data();
    const GLint length = GLint(src.size());
    gl.ShaderSource(s, 1, &text, &length);
    gl.CompileShader(s);
    GLint ok = 0;
    gl.GetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) {
      char log[2048] = {};
      gl.GetShaderInfoLog(s, sizeof log, nullptr, log);
      std::string msg = log;
      std::replace(msg.begin(), msg.end(), '\n', ' ');
      throw Error(std::string("shader ") + name + ": " + msg);
    }
    return s;
  }

  GLuint program(std::initializer_list<std::pair<GLenum, const char*>> stages) {
    const GLuint p = gl.CreateProgram();
    std::vector<GLuint> shaders;
    for (const auto& [type, name] : stages) shaders.push_back(compile(type, name));
    for (GLuint s : shaders) gl.AttachShader(p, s);
    gl.LinkProgram(p);
    for (GLuint s : shaders) gl.DeleteShader(s);
    GLint ok = 0;
    gl.GetProgramiv(p, GL_LINK_STATUS, &ok);
    if (!ok) {
      char log[2048] = {};
      gl.GetProgramInfoLog(p, sizeof log, nullptr, log);
      throw Error(std::string("shader program ") + stages.begin()->second + ": " + log);
    }
    return p;
  }

  GLint uniform(GLuint p, const char* name) { return gl.GetUniformLocation(p, name); }

  void upload(GLuint buffer, const void* data, size_t bytes, GLenum usage = GL_STATIC_DRAW) {
    gl.BindBuffer(GL_ARRAY_BUFFER, buffer);
    gl.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(bytes), data, usage);
  }

  void floatAttrib(GLuint buffer, GLuint loc, int size, GLsizei stride = 0, size_t offset = 0) {
    gl.BindBuffer(GL_ARRAY_BUFFER, buffer);
    gl.EnableVertexAttribArray(loc);
    gl.VertexAttribPointer(loc, size, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(offset));
  }

  // Positions into buffers[0] and normals into buffers[1], bound to their attributes in the current vertex array.
  void uploadSurface(const GLuint* buffers, const std::vector<float>& positions, const std::vector<float>& normals) {
    upload(buffers[0], positions.data(), positions.size() * sizeof(float));
    floatAttrib(buffers[0], Attribs::kPosition, 3);
    upload(buffers[1], normals.data(), normals.size() * sizeof(float));
    floatAttrib(buffers[1], Attribs::kNormal, 3);
  }

  GpuPrimitive makePrimitive(const Primitive& prim) {
    GpuPrimitive g;
    gl.GenVertexArrays(1, &g.vao);
    gl.GenBuffers(3, g.buffers);
    gl.BindVertexArray(g.vao);
    uploadSurface(g.buffers, prim.positions, prim.normals);
    for (GLuint i = 0; i < 5; ++i) {  // 4 model columns, then the colour
      floatAttrib(g.buffers[2], Attribs::kModel + i, 4, sizeof(Instance), i * 4 * sizeof(float));
      gl.VertexAttribDivisor(Attribs::kModel + i, 1);
    }
    gl.BindVertexArray(0);
    g.count = GLsizei(prim.positions.size() / 3);
    return g;
  }

  void init(GlContext& ctx) {
    context = &ctx;
    ctx.makeCurrent();
    gl.load(ctx.procLoader());
    GLint major = 0, minor = 0;
    gl.GetIntegerv(GL_MAJOR_VERSION, &major);
    gl.GetIntegerv(GL_MINOR_VERSION, &minor);
    if (major * 10 + minor < 33)
      throw Error(ctx.name() + ": OpenGL " + std::to_string(major) + "." + std::to_string(minor) + ", needs 3.3 core");
    mesh_program = program({{GL_VERTEX_SHADER, "mesh.vert"}, {GL_FRAGMENT_SHADER, "mesh.frag"}});
    line_program = program({{GL_VERTEX_SHADER, "line.vert"}, {GL_GEOMETRY_SHADER, "line.geom"},
                            {GL_FRAGMENT_SHADER, "line.frag"}});
    overlay_program = program({{GL_VERTEX_SHADER, "overlay.vert"}, {GL_FRAGMENT_SHADER, "overlay.frag"}});
    sphere = makePrimitive(unitSphere());
    cylinder = makePrimitive(unitRound(false));
    cone = makePrimitive(unitRound(true));

    gl.GenVertexArrays(1, &dyn_mesh_vao);
    gl.GenBuffers(2, dyn_mesh_buffers);
    gl.BindVertexArray(dyn_mesh_vao);
    floatAttrib(dyn_mesh_buffers[0], Attribs::kPosition, 3);
    floatAttrib(dyn_mesh_buffers[1], Attribs::kNormal, 3);

    gl.GenVertexArrays(1, &line_vao);
    gl.GenBuffers(1, &line_buffer);
    gl.BindVertexArray(line_vao);
    floatAttrib(line_buffer, Attribs::kPosition, 3, sizeof(LineVertex), 0);
    floatAttrib(line_buffer, Attribs::kLineColor, 4, sizeof(LineVertex), offsetof(LineVertex, c));
    floatAttrib(line_buffer, Attribs::kLineWidth, 1, sizeof(LineVertex), offsetof(LineVertex, width));

    gl.GenVertexArrays(1, &overlay_vao);
    gl.GenBuffers(1, &overlay_buffer);
    gl.BindVertexArray(overlay_vao);
    floatAttrib(overlay_buffer, 0, 2, sizeof(OverlayVertex), 0);
    floatAttrib(overlay_buffer, 1, 4, sizeof(OverlayVertex), offsetof(OverlayVertex, r));
    gl.BindVertexArray(0);
  }

  void release() {
    offscreen.release();
    for (auto& [key, m] : meshes) freeMesh(m);
    meshes.clear();
    for (GpuPrimitive* p : {&sphere, &cylinder, &cone}) {
      gl.DeleteVertexArrays(1, &p->vao);
      gl.DeleteBuffers(3, p->buffers);
    }
    gl.DeleteVertexArrays(1, &dyn_mesh_vao);
    gl.DeleteBuffers(2, dyn_mesh_buffers);
    gl.DeleteVertexArrays(1, &line_vao);
    gl.DeleteBuffers(1, &line_buffer);
    gl.DeleteVertexArrays(1, &overlay_vao);
    gl.DeleteBuffers(1, &overlay_buffer);
    for (GLuint p : {mesh_program, line_program, overlay_program}) gl.DeleteProgram(p);
  }

  void freeMesh(GpuMesh& m) {
    gl.DeleteVertexArrays(1, &m.vao);
    gl.DeleteBuffers(2, m.buffers);
    gl.DeleteVertexArrays(1, &m.edge_vao);
    gl.DeleteBuffers(1, &m.edge_buffer);
  }

  /// Uploads a mesh once; later frames reuse it while the same Mesh object lives.
  GpuMesh& gpuMesh(const std::shared_ptr<const Mesh>& mesh) {
    auto it = meshes.find(mesh.get());
    if (it != meshes.end() && it->second.owner.lock() == mesh) return it->second;
    if (it != meshes.end()) {
      freeMesh(it->second);
      meshes.erase(it);
    }
    const MeshGeometry geo = prepareMeshGeometry(*mesh);
    GpuMesh g;
    g.owner = mesh;
    gl.GenVertexArrays(1, &g.vao);
    gl.GenBuffers(2, g.buffers);
    gl.BindVertexArray(g.vao);
    uploadSurface(g.buffers, geo.positions, geo.normals);
    g.count = GLsizei(geo.triangleCount() * 3);
    gl.GenVertexArrays(1, &g.edge_vao);
    gl.GenBuffers(1, &g.edge_buffer);
    gl.BindVertexArray(g.edge_vao);
    upload(g.edge_buffer, geo.edges.data(), geo.edges.size() * sizeof(float));
    floatAttrib(g.edge_buffer, Attribs::kPosition, 3);
    g.edge_count = GLsizei(geo.edgeCount() * 2);
    gl.BindVertexArray(0);
    return meshes.emplace(mesh.get(), g).first->second;
  }

  void purgeMeshes() {
    for (auto it = meshes.begin(); it != meshes.end();) {
      if (it->second.owner.expired()) {
        freeMesh(it->second);
        it = meshes.erase(it);
      } else {
        ++it;
      }
    }
  }

  // constant per-draw model matrix and colour through disabled attribute arrays
  void constantInstance(const Eigen::Matrix4d& model, const Color& c, float alpha) {
    const Eigen::Matrix4f m = toFloat(model);
    for (int i = 0; i < 4; ++i) gl.VertexAttrib4f(Attribs::kModel + i, m(0, i), m(1, i), m(2, i), m(3, i));
    gl.VertexAttrib4f(Attribs::kColor, c.r, c.g, c.b, c.a * alpha);
  }

  void useMeshProgram(float alpha) {
    gl.UseProgram(mesh_program);
    gl.UniformMatrix4fv(uniform(mesh_program, "u_view_proj"), 1, GL_FALSE, view_proj.data());
    const float e[3] = {float(eye.x()), float(eye.y()), float(eye.z())};
    const float k[3] = {float(key_light.x()), float(key_light.y()), float(key_light.z())};
    gl.Uniform3fv(uniform(mesh_program, "u_eye"), 1, e);
    gl.Uniform3fv(uniform(mesh_program, "u_key_light"), 1, k);
    gl.Uniform1f(uniform(mesh_program, "u_alpha"), alpha);
  }

  void useLineProgram(const Eigen::Matrix4d& model, float alpha, float depth_bias) {
    gl.UseProgram(line_program);
    const Eigen::Matrix4f mvp = view_proj * toFloat(model);
    gl.UniformMatrix4fv(uniform(line_program, "u_view_proj"), 1, GL_FALSE, mvp.data());
    gl.Uniform2f(uniform(line_program, "u_viewport"), float(width), float(height));
    gl.Uniform1f(uniform(line_program, "u_depth_bias"), depth_bias);
    gl.Uniform1f(uniform(line_program, "u_alpha"), alpha);
  }

  void drawMesh(const MeshItem& item, float alpha, bool cull_back) {
    GpuMesh& g = gpuMesh(item.mesh);
    gl.BindVertexArray(g.vao);
    constantInstance(item.transform.matrix(), item.color, alpha);
    if (cull_back) gl.Enable(GL_CULL_FACE); else gl.Disable(GL_CULL_FACE);
    gl.DrawArrays(GL_TRIANGLES, 0, g.count);
    gl.Disable(GL_CULL_FACE);
  }

  void drawEdges(const MeshItem& item, float alpha) {
    GpuMesh& g = gpuMesh(item.mesh);
    if (g.edge_count == 0) return;
    useLineProgram(item.transform.matrix(), alpha, 2e-5f);
    gl.BindVertexArray(g.edge_vao);
    const Color& c = palette::kEdge;
    gl.VertexAttrib4f(Attribs::kLineColor, c.r, c.g, c.b, c.a);
    gl.VertexAttrib1f(Attribs::kLineWidth, kEdgeWidth);
    gl.DrawArrays(GL_LINES, 0, g.edge_count);
  }

  void drawInstances(GpuPrimitive& prim, const std::vector<Instance>& instances) {
    if (instances.empty()) return;
    gl.BindVertexArray(prim.vao);
    upload(prim.buffers[2], instances.data(), instances.size() * sizeof(Instance), GL_STREAM_DRAW);
    gl.DrawArraysInstanced(GL_TRIANGLES, 0, prim.count, GLsizei(instances.size()));
  }

  /// Spheres and arrows of the list (only the xray ones when ghost), as instances.
  void drawMarkers(const DrawList& list, bool ghost, float alpha) {
    std::vector<Instance> spheres, shafts, heads;
    for (const PointItem& p : list.points) {
      if (ghost && !p.xray) continue;
      Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
      m.topLeftCorner<3, 3>() *= p.radius;
      m.topRightCorner<3, 1>() = p.position;
      spheres.push_back(makeInstance(m, p.color, alpha));
    }
    for (const ArrowItem& a : list.arrows) {
      if (ghost && !a.xray) continue;
      const double len = a.vector.norm();
      if (!(len > 0) || !(a.radius > 0)) continue;
      const Vec3 dir = a.vector / len;
      const double head = std::min(0.45 * len, 5.0 * a.radius), head_r = 2.4 * a.radius;
      const Mat3 r = frameFor(dir);
      Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
      m.topLeftCorner<3, 3>() = r * Vec3(a.radius, a.radius, len - head).asDiagonal();
      m.topRightCorner<3, 1>() = a.origin;
      shafts.push_back(makeInstance(m, a.color, alpha));
      m.topLeftCorner<3, 3>() = r * Vec3(head_r, head_r, head).asDiagonal();
      m.topRightCorner<3, 1>() = a.origin + dir * (len - head);
      heads.push_back(makeInstance(m, a.color, alpha));
    }
    gl.Enable(GL_CULL_FACE);
    drawInstances(sphere, spheres);
    drawInstances(cylinder, shafts);
    drawInstances(cone, heads);
    gl.Disable(GL_CULL_FACE);
  }

  void drawPolygons(const DrawList& list, bool ghost, float alpha) {
    std::vector<float> pos, nrm;
    std::vector<std::pair<GLint, GLsizei>> ranges;
    for (const PolygonItem& poly : list.polygons) {
      if ((ghost && !poly.xray) || poly.points.size() < 3) continue;
      Vec3 n = Vec3::Zero();  // Newell's normal
      for (size_t i = 0; i < poly.points.size(); ++i)
        n += poly.points[i].cross(poly.points[(i + 1) % poly.points.size()]);
      n = n.norm() > 0 ? Vec3(n.normalized()) : Vec3::UnitZ();
      const GLint first = GLint(pos.size() / 3);
      for (size_t i = 1; i + 1 < poly.points.size(); ++i)
        for (const Vec3& p : {poly.points[0], poly.points[i], poly.points[i + 1]}) {
          pos.insert(pos.end(), {float(p.x()), float(p.y()), float(p.z())});
          nrm.insert(nrm.end(), {float(n.x()), float(n.y()), float(n.z())});
        }
      ranges.emplace_back(first, GLsizei(pos.size() / 3 - first));
    }
    if (ranges.empty()) return;
    gl.BindVertexArray(dyn_mesh_vao);
    upload(dyn_mesh_buffers[0], pos.data(), pos.size() * sizeof(float), GL_STREAM_DRAW);
    upload(dyn_mesh_buffers[1], nrm.data(), nrm.size() * sizeof(float), GL_STREAM_DRAW);
    size_t k = 0;
    for (const PolygonItem& poly : list.polygons) {
      if ((ghost && !poly.xray) || poly.points.size() < 3) continue;
      constantInstance(Eigen::Matrix4d::Identity(), poly.color, alpha);
      gl.DrawArrays(GL_TRIANGLES, ranges[k].first, ranges[k].second);
      ++k;
    }
  }

  void drawLines(const std::vector<LineItem>& lines, bool ghost, float alpha) {
    std::vector<LineVertex> v;
    for (const LineItem& l : lines) {
      if (ghost && !l.xray) continue;
      for (const Vec3& p : {l.a, l.b})
        v.push_back({{float(p.x()), float(p.y()), float(p.z())}, {l.color.r, l.color.g, l.color.b, l.color.a}, l.width});
    }
    if (v.empty()) return;
    useLineProgram(Eigen::Matrix4d::Identity(), alpha, 1e-5f);
    gl.BindVertexArray(line_vao);
    upload(line_buffer, v.data(), v.size() * sizeof(LineVertex), GL_STREAM_DRAW);
    gl.DrawArrays(GL_LINES, 0, GLsizei(v.size()));
  }

  void drawOverlay(const DrawList& list, const Camera& camera) {
    std::vector<std::array<float, 2>> anchors;
    for (const LabelItem& l : list.labels) {
      const Eigen::Vector3d p = camera.project(l.anchor, width, height);
      anchors.push_back(p.z() > 1 ? std::array<float, 2>{-1, -1} : std::array<float, 2>{float(p.x()), float(p.y())});
    }
    const Overlay o = buildOverlay(list, anchors, width, height);
    if (o.vertices.empty()) return;
    gl.UseProgram(overlay_program);
    gl.Uniform2f(uniform(overlay_program, "u_viewport"), float(width), float(height));
    gl.BindVertexArray(overlay_vao);
    upload(overlay_buffer, o.vertices.data(), o.vertices.size() * sizeof(OverlayVertex), GL_STREAM_DRAW);
    gl.DrawArrays(GL_TRIANGLES, 0, GLsizei(o.vertices.size()));
  }

  void blend(bool on) {
    if (on) {
      gl.Enable(GL_BLEND);
      gl.BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    } else {
      gl.Disable(GL_BLEND);
    }
  }

  void drawList(const DrawList& list, const Camera& camera, int w, int h) {
    width = w, height = h;
    const double aspect = double(w) / std::max(h, 1);
    view_proj = toFloat(camera.projection(aspect) * camera.view());
    eye = camera.eye;
    // key light from the camera's upper left, a little behind it
    const Vec3 f = (camera.target - camera.eye).normalized();
    const Vec3 s = f.cross(camera.up).normalized(), u = s.cross(f);
    key_light = (-0.45 * s + 0.75 * u - 0.5 * f).normalized();
    purgeMeshes();

    gl.Viewport(0, 0, w, h);
    const Color& bg = list.background;
    gl.ClearColor(bg.r, bg.g, bg.b, 1.0f);
    gl.DepthMask(GL_TRUE);
    gl.StencilMask(0xff);
    gl.ClearStencil(0);
    gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    gl.Enable(GL_DEPTH_TEST);
    gl.DepthFunc(GL_LESS);
    gl.CullFace(GL_BACK);
    blend(false);

    // 1. the object and markers, marking the stencil
    gl.Enable(GL_POLYGON_OFFSET_FILL);
    gl.PolygonOffset(1.0f, 1.0f);
    gl.Enable(GL_STENCIL_TEST);
    gl.StencilMask(0xff);
    gl.StencilFunc(GL_ALWAYS, 1, 0xff);
    gl.StencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    useMeshProgram(1.0f);
    for (const MeshItem& m : list.meshes)
      if (m.mesh && !m.transparent && m.xray) drawMesh(m, 1.0f, false);
    drawMarkers(list, false, 1.0f);
    // 2. the area: opaque where nothing is marked, see-through (front faces only) where it hides what is
    gl.StencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    gl.StencilFunc(GL_EQUAL, 0, 0xff);
    for (const MeshItem& m : list.meshes)
      if (m.mesh && !m.transparent && !m.xray) drawMesh(m, 1.0f, false);
    gl.StencilFunc(GL_EQUAL, 1, 0xff);
    blend(true);
    useMeshProgram(kSeeThroughAlpha);
    for (const MeshItem& m : list.meshes)
      if (m.mesh && !m.transparent && !m.xray) drawMesh(m, 1.0f, true);
    blend(false);
    gl.Disable(GL_STENCIL_TEST);
    gl.Disable(GL_POLYGON_OFFSET_FILL);

    // 2. lines
    for (const MeshItem& m : list.meshes)
      if (m.mesh && m.outline && !m.transparent) drawEdges(m, 1.0f);
    std::vector<LineItem> lines = list.grid ? gridLines(*list.grid) : std::vector<LineItem>{};
    lines.insert(lines.end(), list.lines.begin(), list.lines.end());
    drawLines(lines, false, 1.0f);

    // 3. blended: polygons in front of coplanar surfaces, then transparent meshes
    blend(true);
    gl.DepthMask(GL_FALSE);
    gl.Enable(GL_POLYGON_OFFSET_FILL);
    gl.PolygonOffset(-1.0f, -1.0f);
    useMeshProgram(1.0f);
    drawPolygons(list, false, 1.0f);
    gl.PolygonOffset(1.0f, 1.0f);
    for (const MeshItem& m : list.meshes)
      if (m.mesh && m.transparent) drawMesh(m, 1.0f, false);
    for (const MeshItem& m : list.meshes)
      if (m.mesh && m.transparent && m.outline) drawEdges(m, m.color.a);
    gl.Disable(GL_POLYGON_OFFSET_FILL);

    // 4. ghosts: xray items where something is in front of them
    gl.DepthFunc(GL_GREATER);
    gl.Enable(GL_POLYGON_OFFSET_FILL);
    gl.PolygonOffset(1.0f, 1.0f);
    useMeshProgram(kGhostMarkerAlpha);
    drawMarkers(list, true, 1.0f);
    gl.PolygonOffset(-1.0f, -1.0f);
    drawPolygons(list, true, 1.0f);
    gl.Disable(GL_POLYGON_OFFSET_FILL);
    drawLines(list.lines, true, kGhostMarkerAlpha);
    gl.DepthFunc(GL_LESS);
    gl.DepthMask(GL_TRUE);

    // 5. overlay
    gl.Disable(GL_DEPTH_TEST);
    drawOverlay(list, camera);
    blend(false);
    gl.BindVertexArray(0);
  }

  Image render(const DrawList& list, const Camera& camera, const RenderOptions& options) {
    offscreen.bind(options.width, options.height, options.samples);
    drawList(list, camera, options.width, options.height);
    return offscreen.read();
  }

  OffscreenTarget offscreen{gl};  // kept while the size stays the same
};

Renderer::Renderer(GlContext& context) : impl_(std::make_unique<Impl>()) { impl_->init(context); }

Renderer::~Renderer() {
  if (impl_ && impl_->context) {
    impl_->context->makeCurrent();
    impl_->release();
  }
}

Image Renderer::render(const DrawList& list, const Camera& camera, const RenderOptions& options) {
  impl_->context->makeCurrent();
  return impl_->render(list, camera, options);
}

void Renderer::draw(const DrawList& list, const Camera& camera, int width, int height) {
  impl_->drawList(list, camera, width, height);
}

Image Renderer::readWindow(int width, int height) {
  impl_->gl.BindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  return readFramebuffer(impl_->gl, width, height);
}

std::string Renderer::description() const {
  auto str = [&](GLenum e) {
    const GLubyte* s = impl_->gl.GetString(e);
    return s ? std::string(reinterpret_cast<const char*>(s)) : std::string("?");
  };
  return str(GL_RENDERER) + "; " + str(GL_VERSION);
}

}  // namespace settle::render
