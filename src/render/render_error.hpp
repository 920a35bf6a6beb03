#pragma once
// The one exception type of the render layer. Callers that must not lose other work when a
// picture cannot be made (armbench run / reproduce) catch exactly this type and report it.
//
// Thrown for: no off-screen GL context, an unwritable output path, a missing or malformed run
// directory / time-series CSV, a failing ffmpeg. The message names the file, field and value.
#include <stdexcept>
#include <string>

namespace armbench::render {

class RenderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace armbench::render
