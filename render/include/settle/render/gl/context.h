#pragma once
// OpenGL contexts chosen by name: "osmesa" (headless, Mesa's llvmpipe, no display or GPU) and "glfw" (a window).
// Both give a 3.3 core context; the renderer loads its functions through procAddress(), so the GL code is the same.
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace settle::render {

using GlProc = void (*)();
using GlProcLoader = GlProc (*)(const char* name);

class GlContext {
 public:
  virtual ~GlContext() = default;
  virtual std::string name() const = 0;
  virtual void makeCurrent() = 0;
  virtual GlProcLoader procLoader() const = 0;
  /// The window for "glfw" (a GLFWwindow*); nullptr for headless contexts.
  virtual void* window() const { return nullptr; }
  /// Presents the back buffer (glfw); nothing for headless contexts.
  virtual void swapBuffers() {}
};

struct ContextOptions {
  int width = 1280, height = 720;  // the window's size (glfw); headless contexts render to framebuffer objects
  bool visible = false;            // glfw: show the window
  std::string title = "settle";
};

/// "osmesa" or "glfw". Throws settle::Error naming the context when it is unknown or cannot be created
/// (e.g. glfw without a display).
std::unique_ptr<GlContext> createContext(std::string_view name, const ContextOptions& options = {});
/// The names createContext accepts.
std::vector<std::string> contextNames();

std::unique_ptr<GlContext> createOsmesaContext(const ContextOptions& options);
std::unique_ptr<GlContext> createGlfwContext(const ContextOptions& options);

}  // namespace settle::render
