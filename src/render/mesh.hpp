#pragma once
// Triangle meshes of the URDF visual primitives, with per-vertex normals, in the primitive's
// own frame (URDF conventions: box centred, cylinder centred with its axis along z, sphere
// centred).
//
// Inputs : primitive dimensions in m.
// Outputs: non-indexed triangle lists (3 floats per vertex position and normal), drawn with
//          glDrawArrays(GL_TRIANGLES).
#include <vector>

namespace armbench::render {

struct Mesh {
  std::vector<float> positions;  ///< x y z per vertex, 3 vertices per triangle
  std::vector<float> normals;    ///< unit, per vertex
  std::size_t vertex_count() const { return positions.size() / 3; }
};

Mesh make_box(double sx, double sy, double sz);
Mesh make_cylinder(double radius, double length, int segments = 32);
Mesh make_sphere(double radius, int stacks = 16, int slices = 24);

}  // namespace armbench::render
