#include "overlay.h"

#include <algorithm>
#include <array>
#include <cmath>

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#include <stb_easy_font.h>
#pragma GCC diagnostic pop

namespace settle::render {

void Overlay::rect(float x, float y, float w, float h, const Color& c) {
  const OverlayVertex v[4] = {{x, y, c.r, c.g, c.b, c.a},
                              {x + w, y, c.r, c.g, c.b, c.a},
                              {x + w, y + h, c.r, c.g, c.b, c.a},
                              {x, y + h, c.r, c.g, c.b, c.a}};
  vertices.insert(vertices.end(), {v[0], v[1], v[2], v[0], v[2], v[3]});
}

float Overlay::text(float x, float y, const std::string& s, const Color& c, float scale) {
  // stb_easy_font: 4 vertices of 16 bytes (x, y, z, rgba) per quad
  static thread_local std::vector<char> buffer;
  buffer.resize(std::max<size_t>(s.size() * 270 + 64, 4096));
  std::string copy = s;
  unsigned char rgba[4] = {255, 255, 255, 255};
  const int quads = stb_easy_font_print(0, 0, copy.data(), rgba, buffer.data(), int(buffer.size()));
  for (int q = 0; q < quads; ++q) {
    OverlayVertex v[4];
    for (int k = 0; k < 4; ++k) {
      const float* p = reinterpret_cast<const float*>(buffer.data() + (q * 4 + k) * 16);
      v[k] = {x + p[0] * scale, y + p[1] * scale, c.r, c.g, c.b, c.a};
    }
    vertices.insert(vertices.end(), {v[0], v[1], v[2], v[0], v[2], v[3]});
  }
  return textWidth(s, scale);
}

float Overlay::textWidth(const std::string& s, float scale) {
  std::string copy = s;
  return float(stb_easy_font_width(copy.data())) * scale;
}

float Overlay::textHeight(float scale) { return 7.0f * scale; }

std::vector<std::string> wrapText(const std::string& text, float width, float scale) {
  std::vector<std::string> lines;
  std::string line;
  size_t from = 0;
  while (from < text.size()) {
    size_t end = text.find(' ', from);
    if (end == std::string::npos) end = text.size();
    const std::string word = text.substr(from, end - from);
    from = end + 1;
    const std::string longer = line.empty() ? word : line + " " + word;
    if (!line.empty() && Overlay::textWidth(longer, scale) > width) {
      lines.push_back(line);
      line = word;
    } else {
      line = longer;
    }
  }
  if (!line.empty() || lines.empty()) lines.push_back(line);
  return lines;
}

Overlay buildOverlay(const DrawList& list, const std::vector<std::array<float, 2>>& anchors_px, int width, int height) {
  Overlay o;
  // text grows with the picture: 1x below 720 px tall, 2x from 720p (and the viewer's 900), 3x from 1080p
  const float s = std::max(1.0f, std::floor(height / 360.0f));
  const float pad = 4 * s, line = Overlay::textHeight(s) + 4 * s, swatch = Overlay::textHeight(s);
  if (!list.legend.empty()) {
    float w = 0;
    for (const LegendEntry& e : list.legend) w = std::max(w, Overlay::textWidth(e.text, s));
    const float box_w = pad * 3 + swatch + w, box_h = pad * 2 + line * list.legend.size() - 4 * s;
    const float x0 = 6 * s, y0 = 6 * s;
    o.rect(x0 - 1, y0 - 1, box_w + 2, box_h + 2, {0.6f, 0.6f, 0.65f, 0.9f});
    o.rect(x0, y0, box_w, box_h, {1, 1, 1, 0.88f});
    float y = y0 + pad;
    for (const LegendEntry& e : list.legend) {
      o.rect(x0 + pad, y, swatch, swatch, e.color.withAlpha(1));
      o.text(x0 + pad * 2 + swatch, y, e.text, palette::kText, s);
      y += line;
    }
  }
  for (size_t i = 0; i < list.labels.size() && i < anchors_px.size(); ++i) {
    const auto [ax, ay] = anchors_px[i];
    if (ax < 0 || ay < 0 || ax > width || ay > height) continue;
    o.text(ax + 3 * s, ay - Overlay::textHeight(s) - 2 * s, list.labels[i].text, list.labels[i].color, s);
  }
  if (!list.title.empty()) {
    const std::vector<std::string> lines = wrapText(list.title, float(width) - 12 * s, s);
    float y = height - Overlay::textHeight(s) - 6 * s;
    for (auto l = lines.rbegin(); l != lines.rend(); ++l, y -= line) o.text(6 * s, y, *l, palette::kText, s);
  }
  return o;
}

}  // namespace settle::render
