#pragma once
// Triangle meshes with shared vertices (SPEC section 1): a vertex is stored once and triangles
// refer to it by index, so the normal and texture coordinate at a shared corner agree.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/color.hpp"
#include "core/vec.hpp"

namespace raystep {

struct Vertex {
  Vec3 position{0.0};
  Vec3 normal{0.0};  // unit; the shading normal at this corner
  Vec2 uv{0.0};      // texture coordinates
};

struct Triangle {
  std::array<uint32_t, 3> v{};  // indices into the vertex array
  uint32_t material = 0;        // index into Scene::materials
  uint32_t object = 0;          // index into Scene::objects
};

// A colour given per vertex by a mesh file (a PLY's red/green/blue, a glTF's COLOR_0), in [0, 1].
// Floats, not Color's doubles: no file gives more precision, and a big mesh pays half as much.
// Kept beside the vertices, not in them, so that a mesh without colours pays nothing.
using VertexColor = glm::vec3;

// One object's mesh before it is placed in a scene: vertex indices are local to it, and the
// material of each triangle is an index into the list of materials the object names.
struct Mesh {
  std::vector<Vertex> vertices;
  std::vector<VertexColor> vertex_colors;  // empty, or one per vertex
  std::vector<std::array<uint32_t, 3>> triangles;
  std::vector<uint32_t> triangle_material;  // one per triangle; empty = all use material 0
  bool has_normals = false;                 // false: compute area-weighted normals
};

// Gives every vertex the area-weighted mean of the normals of the triangles around it: the sum
// of the triangles' unnormalised cross products, whose length is twice their area, normalised.
// Large triangles thus weigh more than slivers, which keeps normals stable on irregular meshes.
void compute_area_weighted_normals(Mesh& mesh);

// Joins vertices that are equal in every value (position, normal and uv to the bit, and colour
// when the mesh has colours), keeping the first of each in its place and renumbering the
// triangles: the mesh then shares the corners a file wrote more than once (an STL-like PLY,
// an OBJ that repeats its positions). In place, with a table of 12 bytes a vertex.
void join_identical_vertices(Mesh& mesh);

// A file's normals may be of any length, or zero: made unit here, and if any is zero or not
// finite, has_normals becomes false, so that the scene builder computes them all instead.
void normalise_file_normals(Mesh& mesh);

}  // namespace raystep
