#pragma once
// Draws a Scene through a Camera into an off-screen surface and returns the pixels.
// Fixed-function OpenGL (compatibility profile): two directional lights plus ambient,
// per-vertex Blinn-Phong lighting from the mesh normals, depth test, optional supersampling
// (render at k times the size and box-filter down) for anti-aliased stills.
//
// Inputs : a SurfaceFactory (OSMesa by default; tests inject failing ones), output size,
//          supersampling factor; per call a Scene and a Camera.
// Outputs: an Image of the requested size. Same scene + camera => byte-identical pixels.
// Errors : RenderError when no surface can be created (thrown by the constructor).
#include <memory>

#include "render/camera.hpp"
#include "render/image.hpp"
#include "render/render_surface.hpp"
#include "render/scene.hpp"

namespace armbench::render {

class GlSceneRenderer {
 public:
  GlSceneRenderer(const SurfaceFactory& factory, int width, int height, int supersample = 1);

  Image render(const Scene& scene, const Camera& camera);

  int width() const { return width_; }
  int height() const { return height_; }
  std::string renderer_name() const { return surface_->renderer_name(); }

 private:
  int width_, height_, supersample_;
  std::unique_ptr<RenderSurface> surface_;
};

}  // namespace armbench::render
