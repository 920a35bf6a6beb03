#include "render/mesh.hpp"

#include <Eigen/Core>
#include <cmath>
#include <numbers>

#include "render/render_error.hpp"

namespace armbench::render {
namespace {

void push(Mesh& m, const Eigen::Vector3d& p, const Eigen::Vector3d& n) {
  for (int i = 0; i < 3; ++i) {
    m.positions.push_back(static_cast<float>(p[i]));
    m.normals.push_back(static_cast<float>(n[i]));
  }
}

void check_positive(const char* what, double v) {
  if (!(v > 0.0) || !std::isfinite(v))
    throw RenderError(std::string("mesh: ") + what + " must be positive and finite, got " + std::to_string(v));
}

}  // namespace

Mesh make_box(double sx, double sy, double sz) {
  check_positive("box size x", sx);
  check_positive("box size y", sy);
  check_positive("box size z", sz);
  Mesh m;
  const Eigen::Vector3d h(sx / 2, sy / 2, sz / 2);
  // For each axis and sign, one face of two counter-clockwise triangles seen from outside.
  for (int axis = 0; axis < 3; ++axis) {
    for (int sign : {1, -1}) {
      Eigen::Vector3d n = Eigen::Vector3d::Zero();
      n[axis] = sign;
      const int a = (axis + 1) % 3, b = (axis + 2) % 3;
      Eigen::Vector3d c[4];
      const double su[4] = {-1, 1, 1, -1}, sv[4] = {-1, -1, 1, 1};
      for (int k = 0; k < 4; ++k) {
        c[k][axis] = sign * h[axis];
        c[k][a] = su[k] * h[a];
        c[k][b] = sv[k] * h[b] * sign;  // flip the winding on the negative face
      }
      push(m, c[0], n), push(m, c[1], n), push(m, c[2], n);
      push(m, c[0], n), push(m, c[2], n), push(m, c[3], n);
    }
  }
  return m;
}

Mesh make_cylinder(double radius, double length, int segments) {
  check_positive("cylinder radius", radius);
  check_positive("cylinder length", length);
  Mesh m;
  const double h = length / 2;
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  for (int i = 0; i < segments; ++i) {
    const double a0 = 2 * std::numbers::pi * i / segments, a1 = 2 * std::numbers::pi * (i + 1) / segments;
    const Eigen::Vector3d n0(std::cos(a0), std::sin(a0), 0), n1(std::cos(a1), std::sin(a1), 0);
    const Eigen::Vector3d b0 = radius * n0 - h * up, b1 = radius * n1 - h * up;
    const Eigen::Vector3d t0 = radius * n0 + h * up, t1 = radius * n1 + h * up;
    push(m, b0, n0), push(m, b1, n1), push(m, t1, n1);  // side
    push(m, b0, n0), push(m, t1, n1), push(m, t0, n0);
    push(m, h * up, up), push(m, t0, up), push(m, t1, up);      // top cap
    push(m, -h * up, -up), push(m, b1, -up), push(m, b0, -up);  // bottom cap
  }
  return m;
}

Mesh make_sphere(double radius, int stacks, int slices) {
  check_positive("sphere radius", radius);
  Mesh m;
  auto point = [&](int i, int j) {
    const double theta = std::numbers::pi * i / stacks;  // from +z down
    const double phi = 2 * std::numbers::pi * j / slices;
    return Eigen::Vector3d(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
  };
  for (int i = 0; i < stacks; ++i) {
    for (int j = 0; j < slices; ++j) {
      const Eigen::Vector3d p00 = point(i, j), p10 = point(i + 1, j), p11 = point(i + 1, j + 1), p01 = point(i, j + 1);
      if (i != 0) push(m, radius * p00, p00), push(m, radius * p10, p10), push(m, radius * p01, p01);
      if (i != stacks - 1) push(m, radius * p01, p01), push(m, radius * p10, p10), push(m, radius * p11, p11);
    }
  }
  return m;
}

}  // namespace armbench::render
