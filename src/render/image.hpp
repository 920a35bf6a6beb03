#pragma once
// An 8-bit RGB raster, row 0 at the top (the PNG and screen convention).
//
// Inputs : width, height; pixels written by a render surface or the text overlay.
// Outputs: pixel access, box-filter downsampling (used for supersampled anti-aliasing).
#include <array>
#include <cstdint>
#include <vector>

namespace armbench::render {

using Rgb = std::array<std::uint8_t, 3>;

struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;  ///< width * height * 3 bytes, row-major, top row first

  Image() = default;
  Image(int w, int h, Rgb fill = {0, 0, 0});

  bool contains(int x, int y) const { return x >= 0 && y >= 0 && x < width && y < height; }
  Rgb pixel(int x, int y) const;
  void set_pixel(int x, int y, Rgb c);
  /// Fills the axis-aligned rectangle [x0, x1) x [y0, y1), clipped to the image.
  void fill_rect(int x0, int y0, int x1, int y1, Rgb c);
};

/// Averages factor x factor blocks (factor >= 1; the size must be a multiple of factor).
Image downsample(const Image& src, int factor);

}  // namespace armbench::render
