// tracks / oscillates / unstable (see classification.hpp).
#include "sweep/classification.hpp"

#include <algorithm>
#include <cmath>

namespace armbench::sweep {
namespace {

// Crossings of x through the band [-h, h] (a Schmitt trigger: -h -> +h or +h -> -h counts once).
int band_crossings(std::span<const double> r, std::span<const double> y, double h) {
  int side = 0, count = 0;  // -1 below -h, +1 above +h, 0 not yet outside
  for (std::size_t k = 0; k < r.size(); ++k) {
    const double e = r[k] - y[k];
    const int now = e > h ? 1 : (e < -h ? -1 : side);
    if (side != 0 && now != side) ++count;
    side = now;
  }
  return count;
}

// Reversals of u: the direction changes after a move of more than h back from the last extreme.
int reversals(std::span<const double> u, double h) {
  if (u.empty()) return 0;
  int direction = 0, count = 0;  // 0 until u first moved by more than h
  double hi = u[0], lo = u[0], extreme = u[0];
  for (double x : u) {
    if (direction == 0) {
      hi = std::max(hi, x);
      lo = std::min(lo, x);
      if (x < hi - h || x > lo + h) {
        direction = x < hi - h ? -1 : 1;
        extreme = x;
      }
    } else if (direction * (x - extreme) > 0.0) {
      extreme = x;  // further in the same direction
    } else if (std::abs(x - extreme) > h) {
      ++count;
      direction = -direction;
      extreme = x;
    }
  }
  return count;
}

bool all_finite(std::span<const double> x) {
  return std::all_of(x.begin(), x.end(), [](double v) { return std::isfinite(v); });
}

}  // namespace

std::string_view behaviour_name(Behaviour b) {
  switch (b) {
    case Behaviour::Tracks:
      return "tracks";
    case Behaviour::Oscillates:
      return "oscillates";
    case Behaviour::Unstable:
      return "unstable";
  }
  return "unknown";
}

Classification classify_channel(std::span<const double> reference, std::span<const double> measured,
                                std::span<const double> command, double duration_s, double unit_floor) {
  Classification c;
  if (!all_finite(reference) || !all_finite(measured) || !all_finite(command)) {
    c.behaviour = Behaviour::Unstable;
    return c;
  }
  const auto [rmin, rmax] = std::minmax_element(reference.begin(), reference.end());
  const double scale = std::max(reference.empty() ? 0.0 : *rmax - *rmin, unit_floor);
  double max_error = 0.0;
  for (std::size_t k = 0; k < reference.size(); ++k)
    max_error = std::max(max_error, std::abs(reference[k] - measured[k]));
  c.error_to_scale = max_error / scale;
  const double t = std::max(duration_s, 1e-9);
  c.error_swing_hz = band_crossings(reference, measured, std::max(0.02 * scale, 0.01)) / (2.0 * t);
  if (!command.empty()) {
    const auto [umin, umax] = std::minmax_element(command.begin(), command.end());
    c.command_swing_hz = reversals(command, std::max(0.1 * (*umax - *umin), 0.1)) / (2.0 * t);
  }
  if (c.error_to_scale > 1.0)
    c.behaviour = Behaviour::Unstable;
  else if (c.error_swing_hz > kOscillationHz || c.command_swing_hz > kOscillationHz)
    c.behaviour = Behaviour::Oscillates;
  return c;
}

std::vector<Classification> classify_cycle(const experiment::CycleRecord& rec) {
  std::vector<Classification> out;
  const std::size_t n = rec.size();
  const double duration = n > 1 ? rec.t.back() - rec.t.front() : 0.0;
  std::vector<double> r(n), y(n), u(n);
  for (std::size_t j = 0; j < kNumJoints; ++j) {
    for (std::size_t k = 0; k < n; ++k) {
      r[k] = rec.reference[k][j];
      y[k] = rec.measured[k][j];
      u[k] = rec.command[k][j];
    }
    out.push_back(classify_channel(r, y, u, duration));
  }
  if (!rec.cartesian) return out;
  for (std::size_t a = 0; a < 3; ++a) {
    for (std::size_t k = 0; k < n; ++k) {
      r[k] = rec.tool_reference[k][a];
      y[k] = rec.tool_measured[k][a];
    }
    out.push_back(classify_channel(r, y, {}, duration));
  }
  return out;
}

}  // namespace armbench::sweep
