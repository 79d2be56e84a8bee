#pragma once
// RGBA8 images in memory, PNG in and out (stb), and the pixel comparison the golden-image tests use.
#include <cstdint>
#include <string>
#include <vector>

namespace settle::render {

/// Row 0 is the top row; 4 bytes per pixel (RGBA).
struct Image {
  int width = 0, height = 0;
  std::vector<uint8_t> rgba;
  const uint8_t* pixel(int x, int y) const { return rgba.data() + 4 * (size_t(y) * width + x); }
};

/// Writes a PNG through a temporary file in the same folder and renames it, so a failure leaves no file behind.
/// Throws settle::Error naming the path when it cannot.
void writePng(const Image& image, const std::string& path);
/// Throws settle::Error naming the path for a missing or unreadable file.
Image readPng(const std::string& path);

struct ImageDiff {
  bool same_size = false;
  size_t differing = 0;   // pixels whose largest channel difference exceeds the threshold
  int max_difference = 0; // largest channel difference anywhere
};
/// Compares RGB (alpha ignored). Different sizes count every pixel as differing.
ImageDiff compareImages(const Image& a, const Image& b, int channel_threshold);

/// An image of the differences (white where equal, red scaled by difference), for looking at a failed test.
Image diffImage(const Image& a, const Image& b);

}  // namespace settle::render
