// Headless OpenGL through Mesa's OSMesa (llvmpipe): a 3.3+ core context with no display and no GPU.
#include <GL/osmesa.h>

#include <array>

#include "settle/error.h"
#include "settle/render/gl/context.h"

namespace settle::render {
namespace {

GlProc osmesaProc(const char* name) { return reinterpret_cast<GlProc>(OSMesaGetProcAddress(name)); }

class OsmesaContext final : public GlContext {
 public:
  OsmesaContext() {
    const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_STENCIL_BITS, 0,
                           OSMESA_PROFILE, OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 3,
                           OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
    context_ = OSMesaCreateContextAttribs(attribs, nullptr);
    if (!context_) throw Error("osmesa: cannot create an OpenGL 3.3 core context (is libosmesa6 installed?)");
    makeCurrent();
  }
  ~OsmesaContext() override { OSMesaDestroyContext(context_); }

  std::string name() const override { return "osmesa"; }
  // the default framebuffer is a token 4x4 buffer: the renderer draws into framebuffer objects of any size
  void makeCurrent() override {
    if (!OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, kSide, kSide))
      throw Error("osmesa: cannot make the context current");
  }
  GlProcLoader procLoader() const override { return &osmesaProc; }

 private:
  static constexpr int kSide = 4;
  OSMesaContext context_ = nullptr;
  std::array<unsigned char, kSide * kSide * 4> buffer_{};
};

}  // namespace

std::unique_ptr<GlContext> createOsmesaContext(const ContextOptions&) { return std::make_unique<OsmesaContext>(); }

}  // namespace settle::render
