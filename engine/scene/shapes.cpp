#include "scene/shapes.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>

namespace raystep {

namespace {
constexpr double kPi = std::numbers::pi;

uint32_t add_vertex(Mesh& m, const Vec3& p, const Vec3& n, const Vec2& uv) {
  m.vertices.push_back({p, n, uv});
  return static_cast<uint32_t>(m.vertices.size() - 1);
}
}  // namespace

Mesh make_sphere(const SphereShape& s) {
  // Points on the unit sphere first; scaled and moved at the end so that a shared midpoint is
  // computed once and reused by both triangles of its edge.
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Vec3> p = {{-1, t, 0},  {1, t, 0},  {-1, -t, 0}, {1, -t, 0}, {0, -1, t},  {0, 1, t},
                         {0, -1, -t}, {0, 1, -t}, {t, 0, -1},  {t, 0, 1},  {-t, 0, -1}, {-t, 0, 1}};
  for (auto& v : p) v = glm::normalize(v);
  std::vector<std::array<uint32_t, 3>> f = {
      {0, 11, 5},  {0, 5, 1},  {0, 1, 7},  {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
      {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
      {3, 8, 9},   {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  for (int level = 0; level < s.subdivisions; ++level) {
    std::map<std::pair<uint32_t, uint32_t>, uint32_t> midpoint;
    auto mid = [&](uint32_t a, uint32_t b) {
      const auto key = std::minmax(a, b);
      auto it = midpoint.find(key);
      if (it != midpoint.end()) return it->second;
      p.push_back(glm::normalize(p[a] + p[b]));
      const auto index = static_cast<uint32_t>(p.size() - 1);
      midpoint.emplace(key, index);
      return index;
    };
    std::vector<std::array<uint32_t, 3>> next;
    next.reserve(f.size() * 4);
    for (const auto& tri : f) {
      const uint32_t ab = mid(tri[0], tri[1]), bc = mid(tri[1], tri[2]), ca = mid(tri[2], tri[0]);
      next.push_back({tri[0], ab, ca});
      next.push_back({tri[1], bc, ab});
      next.push_back({tri[2], ca, bc});
      next.push_back({ab, bc, ca});
    }
    f = std::move(next);
  }
  Mesh m;
  m.vertices.reserve(p.size());
  for (const auto& n : p) {
    // v runs bottom (0) to top (1), as on every other shape and in the texture sampler.
    const Vec2 uv{0.5 + std::atan2(n.z, n.x) / (2 * kPi),
                  1.0 - std::acos(std::clamp(n.y, -1.0, 1.0)) / kPi};
    add_vertex(m, s.center + s.radius * n, n, uv);
  }
  m.triangles = std::move(f);
  m.has_normals = true;
  return m;
}

Mesh make_box(const BoxShape& b) {
  Mesh m;
  const Vec3 lo = b.min, hi = b.max;
  // Each face: its normal and its four corners counter-clockwise seen from outside.
  struct Face {
    Vec3 n;
    Vec3 c[4];
  };
  const Face faces[6] = {
      {{1, 0, 0}, {{hi.x, lo.y, hi.z}, {hi.x, lo.y, lo.z}, {hi.x, hi.y, lo.z}, {hi.x, hi.y, hi.z}}},
      {{-1, 0, 0},
       {{lo.x, lo.y, lo.z}, {lo.x, lo.y, hi.z}, {lo.x, hi.y, hi.z}, {lo.x, hi.y, lo.z}}},
      {{0, 1, 0}, {{lo.x, hi.y, hi.z}, {hi.x, hi.y, hi.z}, {hi.x, hi.y, lo.z}, {lo.x, hi.y, lo.z}}},
      {{0, -1, 0},
       {{lo.x, lo.y, lo.z}, {hi.x, lo.y, lo.z}, {hi.x, lo.y, hi.z}, {lo.x, lo.y, hi.z}}},
      {{0, 0, 1}, {{lo.x, lo.y, hi.z}, {hi.x, lo.y, hi.z}, {hi.x, hi.y, hi.z}, {lo.x, hi.y, hi.z}}},
      {{0, 0, -1},
       {{hi.x, lo.y, lo.z}, {lo.x, lo.y, lo.z}, {lo.x, hi.y, lo.z}, {hi.x, hi.y, lo.z}}},
  };
  const Vec2 uv[4] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  for (const auto& face : faces) {
    const uint32_t first = static_cast<uint32_t>(m.vertices.size());
    for (int i = 0; i < 4; ++i) add_vertex(m, face.c[i], face.n, uv[i]);
    m.triangles.push_back({first, first + 1, first + 2});
    m.triangles.push_back({first, first + 2, first + 3});
  }
  m.has_normals = true;
  return m;
}

Mesh make_plane(const PlaneShape& p) {
  Mesh m;
  const int n = p.divisions;
  const double cell = p.size / n;
  const Vec3 corner = p.center - Vec3(p.size / 2, 0.0, p.size / 2);
  for (int j = 0; j <= n; ++j) {
    for (int i = 0; i <= n; ++i) {
      add_vertex(m, corner + Vec3(i * cell, 0.0, j * cell), {0, 1, 0},
                 {double(i) / n, 1.0 - double(j) / n});
    }
  }
  const bool checker = !p.checker_material.empty();
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const uint32_t a = j * (n + 1) + i, b = a + 1, c = a + (n + 1), d = c + 1;
      // Wound so that (B - A) x (C - A) points up, +Y.
      m.triangles.push_back({a, c, b});
      m.triangles.push_back({b, c, d});
      const uint32_t material = checker ? uint32_t((i + j) % 2) : 0u;
      m.triangle_material.push_back(material);
      m.triangle_material.push_back(material);
    }
  }
  m.has_normals = true;
  return m;
}

Mesh make_cylinder(const CylinderShape& c) {
  Mesh m;
  const int n = c.segments;
  const Vec3 up{0, c.height, 0};
  auto around = [&](int i) {
    const double a = 2 * kPi * (i % n) / n;
    return Vec3(std::cos(a), 0.0, -std::sin(a));  // counter-clockwise seen from above
  };
  // The side: a ring of vertices at the bottom and the top, with radial normals.
  for (int i = 0; i < n; ++i) {
    const Vec3 r = around(i);
    add_vertex(m, c.base + c.radius * r, r, {double(i) / n, 0.0});
    add_vertex(m, c.base + c.radius * r + up, r, {double(i) / n, 1.0});
  }
  for (int i = 0; i < n; ++i) {
    const uint32_t b0 = 2 * i, t0 = b0 + 1, b1 = 2 * ((i + 1) % n), t1 = b1 + 1;
    m.triangles.push_back({b0, b1, t1});
    m.triangles.push_back({b0, t1, t0});
  }
  if (c.caps) {
    // The caps repeat the rim positions (bit for bit the same coordinates) with flat normals.
    for (int cap = 0; cap < 2; ++cap) {
      const Vec3 normal{0, cap ? 1.0 : -1.0, 0};
      const Vec3 centre = c.base + (cap ? up : Vec3(0.0));
      const uint32_t mid = add_vertex(m, centre, normal, {0.5, 0.5});
      const uint32_t first = static_cast<uint32_t>(m.vertices.size());
      for (int i = 0; i < n; ++i) {
        const Vec3 r = around(i);
        add_vertex(m, c.base + c.radius * r + (cap ? up : Vec3(0.0)), normal,
                   {0.5 + 0.5 * r.x, 0.5 - 0.5 * r.z});
      }
      for (int i = 0; i < n; ++i) {
        const uint32_t a = first + i, b = first + (i + 1) % n;
        if (cap)
          m.triangles.push_back({mid, a, b});
        else
          m.triangles.push_back({mid, b, a});
      }
    }
  }
  m.has_normals = true;
  return m;
}

Mesh make_shape_mesh(const Shape& shape) {
  return std::visit(
      [](const auto& s) -> Mesh {
        using T = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<T, SphereShape>)
          return make_sphere(s);
        else if constexpr (std::is_same_v<T, BoxShape>)
          return make_box(s);
        else if constexpr (std::is_same_v<T, PlaneShape>)
          return make_plane(s);
        else
          return make_cylinder(s);
      },
      shape);
}

}  // namespace raystep
