#pragma once
// The OSMesa (Mesa software, llvmpipe) implementation of RenderSurface.
//
// Inputs : width, height in pixels.
// Outputs: an RGBA8 colour buffer in host memory with a 24-bit depth buffer, GL 4.5
//          compatibility profile (docs/references.md section 5); linked with -lOSMesa only.
// Errors : RenderError when OSMesaCreateContextExt or OSMesaMakeCurrent fails.
#include "render/render_surface.hpp"

namespace armbench::render {

/// The default factory: creates OSMesa surfaces.
SurfaceFactory osmesa_surface_factory();

}  // namespace armbench::render
