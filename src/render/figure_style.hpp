#pragma once
// What the pictures of a run share: the colours of the desired and actual paths and of captions,
// the tool point's mm -> world-metre conversion, and number formatting for captions.
//
// Inputs : a tool point in mm (the X/Y/Z columns of a time series), a printf format and a value.
// Outputs: world coordinates in m; the formatted text.
#include <Eigen/Core>
#include <array>
#include <cstdio>
#include <string>

#include "common/units.hpp"
#include "render/image.hpp"

namespace armbench::render {

inline const Eigen::Vector3f kDesiredRgb{0.05f, 0.05f, 0.05f};  ///< the desired path: near black
inline const Eigen::Vector3f kActualRgb{0.95f, 0.45f, 0.0f};    ///< the actual path in the stills: orange
inline constexpr Rgb kCaptionRgb{20, 20, 20};

inline Eigen::Vector3d mm_to_world(const std::array<double, 3>& p) {
  return {units::m_from_mm(p[0]), units::m_from_mm(p[1]), units::m_from_mm(p[2])};
}

/// `v` printed with the printf format `fmt` (one double conversion), e.g. format_number("%.3f", t).
inline std::string format_number(const char* fmt, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

}  // namespace armbench::render
