// A GLFW window with a 3.3 core context, for the viewer (and headless-ish under Xvfb in tests).
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <string>

#include "settle/error.h"
#include "settle/render/gl/context.h"

namespace settle::render {
namespace {

int g_windows = 0;  // glfwInit/glfwTerminate follow the number of live windows
std::string g_last_error;

void onGlfwError(int, const char* description) { g_last_error = description ? description : "unknown error"; }
GlProc glfwProc(const char* name) { return reinterpret_cast<GlProc>(glfwGetProcAddress(name)); }

class GlfwContext final : public GlContext {
 public:
  explicit GlfwContext(const ContextOptions& options) {
    glfwSetErrorCallback(&onGlfwError);
    if (g_windows == 0 && !glfwInit()) throw Error("glfw: cannot initialise (no display?): " + g_last_error);
    ++g_windows;
    glfwDefaultWindowHints();
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_SAMPLES, 4);
    glfwWindowHint(GLFW_VISIBLE, options.visible ? GLFW_TRUE : GLFW_FALSE);
    window_ = glfwCreateWindow(options.width, options.height, options.title.c_str(), nullptr, nullptr);
    if (!window_) {
      release();
      throw Error("glfw: cannot create a window with an OpenGL 3.3 core context: " + g_last_error);
    }
    makeCurrent();
    glfwSwapInterval(1);
  }
  ~GlfwContext() override {
    glfwDestroyWindow(window_);
    release();
  }

  std::string name() const override { return "glfw"; }
  void makeCurrent() override { glfwMakeContextCurrent(window_); }
  GlProcLoader procLoader() const override { return &glfwProc; }
  void* window() const override { return window_; }
  void swapBuffers() override { glfwSwapBuffers(window_); }

 private:
  static void release() {
    if (--g_windows == 0) glfwTerminate();
  }
  GLFWwindow* window_ = nullptr;
};

}  // namespace

std::unique_ptr<GlContext> createGlfwContext(const ContextOptions& options) {
  return std::make_unique<GlfwContext>(options);
}

}  // namespace settle::render
