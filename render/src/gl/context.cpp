#include "settle/error.h"
#include "settle/render/gl/context.h"

namespace settle::render {

std::vector<std::string> contextNames() { return {"osmesa", "glfw"}; }

std::unique_ptr<GlContext> createContext(std::string_view name, const ContextOptions& options) {
  if (name == "osmesa") return createOsmesaContext(options);
  if (name == "glfw") return createGlfwContext(options);
  throw Error("unknown OpenGL context '" + std::string(name) + "' (expected osmesa or glfw)");
}

}  // namespace settle::render
