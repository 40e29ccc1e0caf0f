#pragma once
// The checks every mesh reader makes of the values it reads, as strictly as a scene file's
// (docs/scene-format.md, "Limits"): positions and normals finite and within +-1e9
// (limits::kMaxCoordinate), texture coordinates within +-1e6, vertex colours in [0, 1].
// The test is inline and cheap, for every vertex; the message is built only when it fails.
#include <cmath>
#include <string>

#include "scene/limits.hpp"
#include "scene/mesh.hpp"

namespace raystep {

inline bool within(const Vec3& v, double limit) {
  // Written so that NaN fails too.
  return std::abs(v.x) <= limit && std::abs(v.y) <= limit && std::abs(v.z) <= limit;
}

inline bool vertex_values_ok(const Vertex& v, bool normals, bool uvs) {
  return within(v.position, limits::kMaxCoordinate) &&
         (!normals || within(v.normal, limits::kMaxCoordinate)) &&
         (!uvs || (std::abs(v.uv.x) <= limits::kMaxTextureCoordinate &&
                   std::abs(v.uv.y) <= limits::kMaxTextureCoordinate));
}

inline bool color_ok(const VertexColor& c) {
  return c.r >= 0.0f && c.r <= 1.0f && c.g >= 0.0f && c.g <= 1.0f && c.b >= 0.0f && c.b <= 1.0f;
}

// The InputError at `place` for the first value of `v` that vertex_values_ok refused.
[[noreturn]] void throw_vertex_values(const std::string& path, const std::string& place,
                                      const Vertex& v, bool normals, bool uvs);
[[noreturn]] void throw_color(const std::string& path, const std::string& place,
                              const VertexColor& c);

}  // namespace raystep
