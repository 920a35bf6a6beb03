#include "render/png_writer.hpp"

#include <png.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <system_error>

#include "render/render_error.hpp"

namespace armbench::render {

void write_png(const Image& image, const std::filesystem::path& path, bool fast) {
  if (image.width <= 0 || image.height <= 0) throw RenderError("write_png: empty image for " + path.string());
  png_image desc;
  std::memset(&desc, 0, sizeof desc);
  desc.version = PNG_IMAGE_VERSION;
  desc.width = static_cast<png_uint_32>(image.width);
  desc.height = static_cast<png_uint_32>(image.height);
  desc.format = PNG_FORMAT_RGB;
  desc.flags = fast ? PNG_IMAGE_FLAG_FAST : 0;
  const png_int_32 stride = image.width * 3;

  png_alloc_size_t size = 0;
  if (!png_image_write_get_memory_size(desc, size, 0, image.rgb.data(), stride, nullptr))
    throw RenderError("write_png: libpng could not encode " + path.string() + ": " + desc.message);
  std::vector<unsigned char> buffer(size);
  if (!png_image_write_to_memory(&desc, buffer.data(), &size, 0, image.rgb.data(), stride, nullptr))
    throw RenderError("write_png: libpng could not encode " + path.string() + ": " + desc.message);

  std::filesystem::path tmp = path;
  tmp += ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw RenderError("cannot write PNG " + path.string() + ": " + std::strerror(errno));
    out.write(reinterpret_cast<const char*>(buffer.data()), static_cast<std::streamsize>(size));
    out.close();
    if (!out) {
      std::error_code ignored;
      std::filesystem::remove(tmp, ignored);
      throw RenderError("cannot write PNG " + path.string() + ": write failed");
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    throw RenderError("cannot write PNG " + path.string() + ": " + ec.message());
  }
}

Image read_png(const std::filesystem::path& path) {
  png_image desc;
  std::memset(&desc, 0, sizeof desc);
  desc.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&desc, path.string().c_str()))
    throw RenderError("cannot read PNG " + path.string() + ": " + desc.message);
  desc.format = PNG_FORMAT_RGB;
  Image image(static_cast<int>(desc.width), static_cast<int>(desc.height));
  if (!png_image_finish_read(&desc, nullptr, image.rgb.data(), image.width * 3, nullptr)) {
    png_image_free(&desc);
    throw RenderError("cannot read PNG " + path.string() + ": " + desc.message);
  }
  return image;
}

}  // namespace armbench::render
