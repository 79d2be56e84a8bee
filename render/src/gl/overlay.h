#pragma once
// Screen-space overlay geometry (legend, labels, title) as coloured 2D triangles in pixels, origin top-left.
// Text comes from stb_easy_font, scaled by an integer factor.
#include <array>
#include <string>
#include <vector>

#include "settle/render/draw_list.h"

namespace settle::render {

struct OverlayVertex {
  float x, y;
  float r, g, b, a;
};

struct Overlay {
  std::vector<OverlayVertex> vertices;  // triangles
  void rect(float x, float y, float w, float h, const Color& color);
  /// Draws text with its top-left corner at (x, y); returns its width in pixels.
  float text(float x, float y, const std::string& text, const Color& color, float scale);
  static float textWidth(const std::string& text, float scale);
  static float textHeight(float scale);
};

/// `text` in lines no wider than `width` pixels at `scale`, broken between words (a word wider than that alone on its
/// line); one line when it fits.
std::vector<std::string> wrapText(const std::string& text, float width, float scale);

/// Legend box at the top left, title at the bottom left (on as many lines as its width needs), and each label at its
/// anchor's projection. anchors_px: the labels' anchors in pixels (x, y), one per label, or negative when behind the
/// camera.
Overlay buildOverlay(const DrawList& list, const std::vector<std::array<float, 2>>& anchors_px, int width, int height);

}  // namespace settle::render
