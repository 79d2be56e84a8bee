#pragma once
// The GL 3.3 core functions the renderer uses, as a table filled from the context's get-proc-address, so nothing
// links libGL and libOSMesa symbols at once.
#include <GL/glcorearb.h>

#include "settle/render/gl/context.h"

namespace settle::render {

#define SETTLE_GL_FUNCTIONS(X)                                          \
  X(PFNGLGETSTRINGPROC, GetString)                                      \
  X(PFNGLGETINTEGERVPROC, GetIntegerv)                                  \
  X(PFNGLGETERRORPROC, GetError)                                        \
  X(PFNGLVIEWPORTPROC, Viewport)                                        \
  X(PFNGLCLEARCOLORPROC, ClearColor)                                    \
  X(PFNGLCLEARPROC, Clear)                                              \
  X(PFNGLENABLEPROC, Enable)                                            \
  X(PFNGLDISABLEPROC, Disable)                                          \
  X(PFNGLBLENDFUNCSEPARATEPROC, BlendFuncSeparate)                      \
  X(PFNGLDEPTHFUNCPROC, DepthFunc)                                      \
  X(PFNGLDEPTHMASKPROC, DepthMask)                                      \
  X(PFNGLCULLFACEPROC, CullFace)                                        \
  X(PFNGLPOLYGONOFFSETPROC, PolygonOffset)                              \
  X(PFNGLSTENCILFUNCPROC, StencilFunc)                                  \
  X(PFNGLSTENCILOPPROC, StencilOp)                                      \
  X(PFNGLSTENCILMASKPROC, StencilMask)                                  \
  X(PFNGLCLEARSTENCILPROC, ClearStencil)                                \
  X(PFNGLREADPIXELSPROC, ReadPixels)                                    \
  X(PFNGLPIXELSTOREIPROC, PixelStorei)                                  \
  X(PFNGLFINISHPROC, Finish)                                            \
  X(PFNGLGENVERTEXARRAYSPROC, GenVertexArrays)                          \
  X(PFNGLBINDVERTEXARRAYPROC, BindVertexArray)                          \
  X(PFNGLDELETEVERTEXARRAYSPROC, DeleteVertexArrays)                    \
  X(PFNGLGENBUFFERSPROC, GenBuffers)                                    \
  X(PFNGLBINDBUFFERPROC, BindBuffer)                                    \
  X(PFNGLBUFFERDATAPROC, BufferData)                                    \
  X(PFNGLDELETEBUFFERSPROC, DeleteBuffers)                              \
  X(PFNGLENABLEVERTEXATTRIBARRAYPROC, EnableVertexAttribArray)          \
  X(PFNGLDISABLEVERTEXATTRIBARRAYPROC, DisableVertexAttribArray)        \
  X(PFNGLVERTEXATTRIBPOINTERPROC, VertexAttribPointer)                  \
  X(PFNGLVERTEXATTRIBDIVISORPROC, VertexAttribDivisor)                  \
  X(PFNGLVERTEXATTRIB4FPROC, VertexAttrib4f)                            \
  X(PFNGLVERTEXATTRIB1FPROC, VertexAttrib1f)                            \
  X(PFNGLCREATESHADERPROC, CreateShader)                                \
  X(PFNGLSHADERSOURCEPROC, ShaderSource)                                \
  X(PFNGLCOMPILESHADERPROC, CompileShader)                              \
  X(PFNGLGETSHADERIVPROC, GetShaderiv)                                  \
  X(PFNGLGETSHADERINFOLOGPROC, GetShaderInfoLog)                        \
  X(PFNGLDELETESHADERPROC, DeleteShader)                                \
  X(PFNGLCREATEPROGRAMPROC, CreateProgram)                              \
  X(PFNGLATTACHSHADERPROC, AttachShader)                                \
  X(PFNGLLINKPROGRAMPROC, LinkProgram)                                  \
  X(PFNGLGETPROGRAMIVPROC, GetProgramiv)                                \
  X(PFNGLGETPROGRAMINFOLOGPROC, GetProgramInfoLog)                      \
  X(PFNGLDELETEPROGRAMPROC, DeleteProgram)                              \
  X(PFNGLUSEPROGRAMPROC, UseProgram)                                    \
  X(PFNGLGETUNIFORMLOCATIONPROC, GetUniformLocation)                    \
  X(PFNGLUNIFORMMATRIX4FVPROC, UniformMatrix4fv)                        \
  X(PFNGLUNIFORM4FVPROC, Uniform4fv)                                    \
  X(PFNGLUNIFORM3FVPROC, Uniform3fv)                                    \
  X(PFNGLUNIFORM2FPROC, Uniform2f)                                      \
  X(PFNGLUNIFORM1FPROC, Uniform1f)                                      \
  X(PFNGLDRAWARRAYSPROC, DrawArrays)                                    \
  X(PFNGLDRAWARRAYSINSTANCEDPROC, DrawArraysInstanced)                  \
  X(PFNGLGENFRAMEBUFFERSPROC, GenFramebuffers)                          \
  X(PFNGLBINDFRAMEBUFFERPROC, BindFramebuffer)                          \
  X(PFNGLDELETEFRAMEBUFFERSPROC, DeleteFramebuffers)                    \
  X(PFNGLFRAMEBUFFERRENDERBUFFERPROC, FramebufferRenderbuffer)          \
  X(PFNGLCHECKFRAMEBUFFERSTATUSPROC, CheckFramebufferStatus)            \
  X(PFNGLGENRENDERBUFFERSPROC, GenRenderbuffers)                        \
  X(PFNGLBINDRENDERBUFFERPROC, BindRenderbuffer)                        \
  X(PFNGLDELETERENDERBUFFERSPROC, DeleteRenderbuffers)                  \
  X(PFNGLRENDERBUFFERSTORAGEPROC, RenderbufferStorage)                  \
  X(PFNGLRENDERBUFFERSTORAGEMULTISAMPLEPROC, RenderbufferStorageMultisample) \
  X(PFNGLBLITFRAMEBUFFERPROC, BlitFramebuffer)

struct GlApi {
#define SETTLE_GL_MEMBER(type, name) type name = nullptr;
  SETTLE_GL_FUNCTIONS(SETTLE_GL_MEMBER)
#undef SETTLE_GL_MEMBER

  /// Fills every entry; throws settle::Error naming the first function the context does not provide.
  void load(GlProcLoader loader);
};

}  // namespace settle::render
