#pragma once
// The seam between the drawing code and the off-screen GL implementation. The drawing code
// (GlSceneRenderer) only issues OpenGL 1.x/2.x compatibility-profile calls on a current
// surface; OSMesa is the one implementation today, an EGL surfaceless one can replace it
// (Mesa 25.1+ drops OSMesa) without touching anything else.
//
// Inputs : the pixel size of the colour buffer (RGBA8 + 24-bit depth).
// Outputs: a surface that is current on the calling thread after make_current(), and its
//          colour buffer read back as an Image (top row first).
// Errors : a factory that cannot create a context throws RenderError.
#include <functional>
#include <memory>
#include <string>

#include "render/image.hpp"

namespace armbench::render {

class RenderSurface {
 public:
  virtual ~RenderSurface() = default;
  virtual int width() const = 0;
  virtual int height() const = 0;
  /// Makes the GL context current on this thread with this surface as its framebuffer.
  virtual void make_current() = 0;
  /// glFinish()es and returns the colour buffer, top row first.
  virtual Image read_rgb() = 0;
  /// The GL_RENDERER string (e.g. "llvmpipe (LLVM 15.0.6, 256 bits)").
  virtual std::string renderer_name() const = 0;
};

using SurfaceFactory = std::function<std::unique_ptr<RenderSurface>(int width, int height)>;

}  // namespace armbench::render
