#include "settle/render/image.h"

#include <stb/stb_image.h>
#include <stb/stb_image_write.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <system_error>

#include <unistd.h>

#include "settle/error.h"

namespace settle::render {

void writePng(const Image& image, const std::string& path) {
  if (image.width <= 0 || image.height <= 0 || image.rgba.size() != size_t(image.width) * image.height * 4)
    throw Error(path + ": cannot write an empty or malformed image");
  namespace fs = std::filesystem;
  const fs::path target(path);
  const fs::path dir = target.parent_path().empty() ? fs::path(".") : target.parent_path();
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw Error(path + ": folder " + dir.string() + " does not exist");
  const fs::path tmp = dir / ("." + target.filename().string() + ".tmp" + std::to_string(::getpid()));
  if (!stbi_write_png(tmp.c_str(), image.width, image.height, 4, image.rgba.data(), image.width * 4)) {
    fs::remove(tmp, ec);
    throw Error(path + ": cannot write the PNG (is the folder writable?)");
  }
  fs::rename(tmp, target, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw Error(path + ": cannot move the PNG into place: " + ec.message());
  }
}

Image readPng(const std::string& path) {
  int w = 0, h = 0, channels = 0;
  unsigned char* data = stbi_load(path.c_str(), &w, &h, &channels, 4);
  if (!data) throw Error(path + ": cannot read the image (" + (stbi_failure_reason() ? stbi_failure_reason() : "?") + ")");
  Image image{w, h, std::vector<uint8_t>(data, data + size_t(w) * h * 4)};
  stbi_image_free(data);
  return image;
}

ImageDiff compareImages(const Image& a, const Image& b, int channel_threshold) {
  ImageDiff diff;
  diff.same_size = a.width == b.width && a.height == b.height && a.rgba.size() == b.rgba.size();
  if (!diff.same_size) {
    diff.differing = size_t(std::max(a.width * a.height, b.width * b.height));
    diff.max_difference = 255;
    return diff;
  }
  for (size_t i = 0; i < a.rgba.size(); i += 4) {
    int m = 0;
    for (int c = 0; c < 3; ++c) m = std::max(m, std::abs(int(a.rgba[i + c]) - int(b.rgba[i + c])));
    diff.max_difference = std::max(diff.max_difference, m);
    if (m > channel_threshold) ++diff.differing;
  }
  return diff;
}

Image diffImage(const Image& a, const Image& b) {
  Image out{a.width, a.height, std::vector<uint8_t>(a.rgba.size(), 255)};
  if (a.width != b.width || a.height != b.height) return out;
  for (size_t i = 0; i < a.rgba.size(); i += 4) {
    int m = 0;
    for (int c = 0; c < 3; ++c) m = std::max(m, std::abs(int(a.rgba[i + c]) - int(b.rgba[i + c])));
    out.rgba[i + 1] = out.rgba[i + 2] = uint8_t(255 - m);
  }
  return out;
}

}  // namespace settle::render
