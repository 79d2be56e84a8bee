#include "offscreen.h"

#include <algorithm>
#include <string>
#include <vector>

#include "settle/error.h"

namespace settle::render {

void OffscreenTarget::bind(int w, int h, int samples) {
  GLint max_size = 0;
  gl_.GetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_size);
  if (w <= 0 || h <= 0 || w > max_size || h > max_size)
    throw Error("render: image size " + std::to_string(w) + "x" + std::to_string(h) + " is out of range (1.." +
                std::to_string(max_size) + ")");
  GLint max_samples = 0;
  gl_.GetIntegerv(GL_MAX_SAMPLES, &max_samples);
  samples = std::min(samples > 1 ? samples : 0, int(max_samples));
  if (w != width_ || h != height_ || samples != samples_) {
    release();
    gl_.GenFramebuffers(2, fbo_);
    gl_.GenRenderbuffers(4, rb_);
    auto attach = [&](GLuint f, GLuint color, GLuint depth, int s) {
      gl_.BindFramebuffer(GL_FRAMEBUFFER, f);
      gl_.BindRenderbuffer(GL_RENDERBUFFER, color);
      gl_.RenderbufferStorageMultisample(GL_RENDERBUFFER, s, GL_RGBA8, w, h);
      gl_.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color);
      gl_.BindRenderbuffer(GL_RENDERBUFFER, depth);
      gl_.RenderbufferStorageMultisample(GL_RENDERBUFFER, s, GL_DEPTH24_STENCIL8, w, h);
      gl_.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, depth);
      if (gl_.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
        gl_.BindFramebuffer(GL_FRAMEBUFFER, 0);
        release();
        throw Error("render: cannot create a " + std::to_string(w) + "x" + std::to_string(h) + " framebuffer");
      }
    };
    attach(fbo_[1], rb_[2], rb_[3], 0);  // resolved, read back
    if (samples > 0) attach(fbo_[0], rb_[0], rb_[1], samples);
    width_ = w, height_ = h, samples_ = samples;
  }
  gl_.BindFramebuffer(GL_FRAMEBUFFER, samples_ > 0 ? fbo_[0] : fbo_[1]);
}

Image OffscreenTarget::read() {
  if (samples_ > 0) {
    gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, fbo_[0]);
    gl_.BindFramebuffer(GL_DRAW_FRAMEBUFFER, fbo_[1]);
    gl_.BlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  }
  gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, fbo_[1]);
  Image image = readFramebuffer(gl_, width_, height_);
  gl_.BindFramebuffer(GL_FRAMEBUFFER, 0);
  return image;
}

void OffscreenTarget::release() {
  if (fbo_[0] || fbo_[1]) gl_.DeleteFramebuffers(2, fbo_);
  if (rb_[0] || rb_[2]) gl_.DeleteRenderbuffers(4, rb_);
  std::fill(std::begin(fbo_), std::end(fbo_), 0u);
  std::fill(std::begin(rb_), std::end(rb_), 0u);
  width_ = height_ = 0, samples_ = -1;
}

Image readFramebuffer(GlApi& gl, int w, int h) {
  Image image{w, h, std::vector<uint8_t>(size_t(w) * h * 4)};
  gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
  std::vector<uint8_t> rows(image.rgba.size());
  gl.ReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, rows.data());
  for (int y = 0; y < h; ++y)  // GL's row 0 is the bottom
    std::copy_n(rows.data() + size_t(h - 1 - y) * w * 4, size_t(w) * 4, image.rgba.data() + size_t(y) * w * 4);
  for (size_t i = 3; i < image.rgba.size(); i += 4) image.rgba[i] = 255;
  return image;
}

}  // namespace settle::render
