#include "geometry/triangle_frame.hpp"

namespace raystep {

namespace {
bool all_one_side(double p, double q, double r) {
  return (p > 0.0 && q > 0.0 && r > 0.0) || (p < 0.0 && q < 0.0 && r < 0.0);
}
}  // namespace

std::optional<TriangleHit> intersect_triangle_in_frame(const Vec3& a, const Vec3& b,
                                                       const Vec3& c) {
  // Steps 1 and 2: if the triangle lies wholly on one side of the plane x = 0 (or y = 0), the
  // Z axis cannot meet it.
  if (all_one_side(a.x, b.x, c.x)) return std::nullopt;
  if (all_one_side(a.y, b.y, c.y)) return std::nullopt;
  // Step 3: the origin must be on one side of all three edges (zero counts for both sides).
  const double e_ab = a.x * b.y - a.y * b.x;
  const double e_bc = b.x * c.y - b.y * c.x;
  const double e_ca = c.x * a.y - c.y * a.x;
  const bool inside =
      (e_ab >= 0.0 && e_bc >= 0.0 && e_ca >= 0.0) || (e_ab <= 0.0 && e_bc <= 0.0 && e_ca <= 0.0);
  if (!inside) return std::nullopt;
  // Step 4: N'z = 0 means the ray runs in the triangle's plane: no single hit point.
  const double nz = e_ab + e_bc + e_ca;
  if (nz == 0.0) return std::nullopt;
  // Step 5: the hit distance from the plane N'.(P - A') = 0, and the point's barycentric
  // coordinates: each is the area of the sub-triangle opposite its vertex over the whole.
  const Vec3 n = glm::cross(b - a, c - a);
  if (n.z == 0.0) return std::nullopt;
  const double z = glm::dot(n, a) / n.z;
  if (!(z > 0.0)) return std::nullopt;  // behind the origin (or at it)
  return TriangleHit{z, e_ca / nz, e_ab / nz};
}

std::optional<TriangleHit> intersect_triangle_frame(const Frame& f, const Vec3& a, const Vec3& b,
                                                    const Vec3& c) {
  // As the original does it: transform only the x coordinates first (one row of the matrix),
  // and most triangles are already rejected; then y; z only for the few that remain.
  auto row = [&f](int r, const Vec3& p) {
    return f.at(r, 0) * p.x + f.at(r, 1) * p.y + f.at(r, 2) * p.z + f.at(r, 3);
  };
  const double ax = row(0, a), bx = row(0, b), cx = row(0, c);
  if (all_one_side(ax, bx, cx)) return std::nullopt;
  const double ay = row(1, a), by = row(1, b), cy = row(1, c);
  if (all_one_side(ay, by, cy)) return std::nullopt;
  return intersect_triangle_in_frame({ax, ay, row(2, a)}, {bx, by, row(2, b)}, {cx, cy, row(2, c)});
}

}  // namespace raystep
