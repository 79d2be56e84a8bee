#pragma once
// Draws a DrawList with OpenGL 3.3 core. Knows nothing about planners or scenes: only the draw list and a camera.
#include <memory>
#include <string>

#include "settle/render/camera.h"
#include "settle/render/draw_list.h"
#include "settle/render/gl/context.h"
#include "settle/render/image.h"

namespace settle::render {

struct RenderOptions {
  int width = 1280, height = 720;
  int samples = 4;  // multisampling; 0 or 1 for none
};

class Renderer {
 public:
  /// Makes `context` current, loads the GL functions and compiles the embedded shaders. Throws settle::Error when the
  /// context lacks OpenGL 3.3 or a shader fails to build. The context must outlive the renderer.
  explicit Renderer(GlContext& context);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// Renders offscreen into a framebuffer object and reads it back (row 0 at the top).
  Image render(const DrawList& list, const Camera& camera, const RenderOptions& options);
  /// Renders into the framebuffer bound now (the window's, for the viewer), of the given size in pixels.
  void draw(const DrawList& list, const Camera& camera, int width, int height);
  /// Reads the window's back buffer (what draw and anything drawn after it made, before the buffers swap), of the
  /// given size in pixels, row 0 at the top: the viewer's screenshots.
  Image readWindow(int width, int height);
  /// GL_RENDERER and GL_VERSION, e.g. "llvmpipe (LLVM 15.0.6, 256 bits); 4.5 (Core Profile) Mesa 22.3.6".
  std::string description() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace settle::render
