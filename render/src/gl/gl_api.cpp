#include "gl_api.h"

#include "settle/error.h"

namespace settle::render {

void GlApi::load(GlProcLoader loader) {
#define SETTLE_GL_LOAD(type, name)                                                           \
  name = reinterpret_cast<type>(loader("gl" #name));                                         \
  if (!name) throw Error("OpenGL: the context does not provide gl" #name " (needs GL 3.3 core)");
  SETTLE_GL_FUNCTIONS(SETTLE_GL_LOAD)
#undef SETTLE_GL_LOAD
}

}  // namespace settle::render
