#include "scene/mesh.hpp"

#include <cmath>
#include <cstring>

namespace raystep {

void compute_area_weighted_normals(Mesh& mesh) {
  for (auto& v : mesh.vertices) v.normal = Vec3(0.0);
  for (const auto& t : mesh.triangles) {
    const Vec3& a = mesh.vertices[t[0]].position;
    const Vec3& b = mesh.vertices[t[1]].position;
    const Vec3& c = mesh.vertices[t[2]].position;
    const Vec3 n = glm::cross(b - a, c - a);  // |n| = 2 * area
    for (uint32_t i : t) mesh.vertices[i].normal += n;
  }
  for (auto& v : mesh.vertices) {
    const double len = glm::length(v.normal);
    v.normal = len > 0.0 ? v.normal / len : Vec3(0.0, 0.0, 1.0);
  }
  mesh.has_normals = true;
}

}  // namespace raystep

namespace raystep {

namespace {

uint64_t mix(uint64_t h, const void* data, size_t bytes) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (size_t i = 0; i + 8 <= bytes; i += 8) {
    uint64_t word = 0;
    std::memcpy(&word, p + i, 8);
    h = (h ^ word) * 0x100000001b3ull;  // FNV-1a, eight bytes at a time
    h ^= h >> 32;
  }
  return h;
}

}  // namespace

void join_identical_vertices(Mesh& mesh) {
  const size_t n = mesh.vertices.size();
  const bool colors = !mesh.vertex_colors.empty();
  auto same = [&](size_t a, size_t b) {
    return std::memcmp(&mesh.vertices[a], &mesh.vertices[b], sizeof(Vertex)) == 0 &&
           (!colors ||
            std::memcmp(&mesh.vertex_colors[a], &mesh.vertex_colors[b], sizeof(VertexColor)) == 0);
  };
  auto hash = [&](size_t v) {
    // The position alone tells most vertices apart; same() compares the rest.
    uint64_t h = mix(0xcbf29ce484222325ull, &mesh.vertices[v].position, sizeof(Vec3));
    if (colors) {
      float c[4] = {mesh.vertex_colors[v].r, mesh.vertex_colors[v].g, mesh.vertex_colors[v].b, 0.f};
      h = mix(h, c, sizeof c);
    }
    return h;
  };
  size_t slots = 16;
  while (slots < 2 * n) slots *= 2;
  constexpr uint32_t kEmpty = UINT32_MAX;
  std::vector<uint32_t> table(slots, kEmpty);  // the kept vertex numbers, by hash
  std::vector<uint32_t> joined(n);             // old number -> new number
  uint32_t kept = 0;
  for (size_t v = 0; v < n; ++v) {
    for (size_t slot = hash(v) & (slots - 1);; slot = (slot + 1) & (slots - 1)) {
      if (table[slot] == kEmpty) {
        // Kept vertices move down, never up: the one at `kept` has been read already.
        mesh.vertices[kept] = mesh.vertices[v];
        if (colors) mesh.vertex_colors[kept] = mesh.vertex_colors[v];
        table[slot] = kept;
        joined[v] = kept++;
        break;
      }
      if (same(table[slot], v)) {
        joined[v] = table[slot];
        break;
      }
    }
  }
  if (kept == n) return;
  mesh.vertices.resize(kept);
  mesh.vertices.shrink_to_fit();
  if (colors) {
    mesh.vertex_colors.resize(kept);
    mesh.vertex_colors.shrink_to_fit();
  }
  for (auto& t : mesh.triangles) {
    for (uint32_t& i : t) i = joined[i];
  }
}

void normalise_file_normals(Mesh& mesh) {
  if (!mesh.has_normals) return;
  bool usable = true;
  for (auto& v : mesh.vertices) {
    const double len = glm::length(v.normal);
    if (!(len > 0.0) || !std::isfinite(len))
      usable = false;
    else
      v.normal /= len;
  }
  mesh.has_normals = usable;
}

}  // namespace raystep
