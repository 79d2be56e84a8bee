#pragma once
// Where the renderer draws a picture that goes to memory: a framebuffer (multisampled, with one it is resolved into)
// kept while the size stays the same, and the read back of a framebuffer into an Image.
#include "gl_api.h"
#include "settle/render/image.h"

namespace settle::render {

class OffscreenTarget {
 public:
  explicit OffscreenTarget(GlApi& gl) : gl_(gl) {}
  /// Binds a w x h target with `samples` (0: none; clamped to what GL allows) for drawing. Throws settle::Error for a
  /// size GL cannot hold or a framebuffer it cannot complete.
  void bind(int w, int h, int samples);
  /// Resolves what was drawn since bind and reads it back; binds the window's framebuffer again.
  Image read();
  /// Frees the GL objects (the renderer calls it with its context current).
  void release();

 private:
  GlApi& gl_;
  GLuint fbo_[2] = {0, 0}, rb_[4] = {0, 0, 0, 0};
  int width_ = 0, height_ = 0, samples_ = -1;
};

/// The framebuffer bound for reading, w x h, opaque, row 0 at the top.
Image readFramebuffer(GlApi& gl, int w, int h);

}  // namespace settle::render
