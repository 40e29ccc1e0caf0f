#include "scene/mesh_values.hpp"

#include "core/error.hpp"

namespace raystep {

namespace {
std::string words(std::initializer_list<double> xs) {
  std::string s = "[";
  for (const double x : xs) s += (s.size() > 1 ? ", " : "") + std::to_string(x);
  return s + "]";
}
}  // namespace

void throw_vertex_values(const std::string& path, const std::string& place, const Vertex& v,
                         bool normals, bool uvs) {
  if (!within(v.position, limits::kMaxCoordinate)) {
    throw InputError(path, place, "a position that is finite and within +-1e+09",
                     words({v.position.x, v.position.y, v.position.z}));
  }
  if (normals && !within(v.normal, limits::kMaxCoordinate)) {
    throw InputError(path, place, "a normal that is finite and within +-1e+09",
                     words({v.normal.x, v.normal.y, v.normal.z}));
  }
  (void)uvs;
  throw InputError(path, place, "a texture coordinate that is finite and within +-1e+06",
                   words({v.uv.x, v.uv.y}));
}

void throw_color(const std::string& path, const std::string& place, const VertexColor& c) {
  throw InputError(path, place, "a colour of three numbers in [0, 1]", words({c.r, c.g, c.b}));
}

}  // namespace raystep
