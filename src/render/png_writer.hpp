#pragma once
// Writes an Image as an 8-bit RGB PNG (libpng's simplified API).
//
// Inputs : image, output path, fast (lower compression, for frame sequences).
// Outputs: the file, written to "<path>.tmp" and renamed, so a failure leaves nothing half-written.
// Errors : RenderError naming the path and the system / libpng reason.
#include <filesystem>

#include "render/image.hpp"

namespace armbench::render {

void write_png(const Image& image, const std::filesystem::path& path, bool fast = false);

/// Reads an 8-bit RGB(A) PNG back (tests and tools); alpha is dropped.
Image read_png(const std::filesystem::path& path);

}  // namespace armbench::render
