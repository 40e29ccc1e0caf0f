// Lesson 2's checks: from_direction (the alpha and beta rotations), compose (later * first) and
// triangle_in_frame (steps 1-5 of the 2-D test, with the tie rule).
//
// Each check tries a plain case first, so that the first mismatch shows the mistake at its
// clearest, then the special cases (directions along the axes, edges through the origin,
// back-facing triangles), then random inputs and the lesson's own scene.
#include <array>
#include <cmath>
#include <random>

#include "geometry/triangle_frame.hpp"
#include "scene/scene.hpp"
#include "student/check.hpp"

namespace raystep::student {

namespace {

// ---------------------------------------------------------------------------------------------
// from_direction

// A 3x3 rotation, row by row, to compare with a frame's left part.
using Rotation = std::array<std::array<double, 3>, 3>;

// The cosines and sines of the two rotations, as README section 2 derives them.
struct Angles {
  double ca, sa, cb, sb;
};
Angles angles_of(const Vec3& d) {
  const double r = std::hypot(d.x, d.y);
  const double len = std::hypot(r, d.z);
  Angles a{1.0, 0.0, d.z / len, r / len};
  if (r > 0.0) {
    a.ca = d.y / r;
    a.sa = d.x / r;
  }
  return a;
}

Rotation rz(double c, double s) { return {{{c, -s, 0}, {s, c, 0}, {0, 0, 1}}}; }
Rotation rx(double c, double s) { return {{{1, 0, 0}, {0, c, -s}, {0, s, c}}}; }
Rotation times(const Rotation& a, const Rotation& b) {
  Rotation p{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) p[i][j] += a[i][k] * b[k][j];
  return p;
}
Rotation transposed(const Rotation& a) {
  Rotation t{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) t[i][j] = a[j][i];
  return t;
}

// Whether the frame's rotation is `r` (to the checks' tolerance, loosely: the mistakes differ by
// whole signs and swaps, not by rounding).
bool rotation_is(const Frame& f, const Rotation& r) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (!close(f.at(i, j), r[i][j], 1e-7)) return false;
  return true;
}

// The hint for a wrong frame of direction d: which classic mistake gives exactly `mine`?
std::string from_direction_hint(const Frame& mine, const Vec3& d) {
  for (int i = 0; i < 3; ++i)
    if (!std::isfinite(mine.at(i, 0)) || !std::isfinite(mine.at(i, 1)) ||
        !std::isfinite(mine.at(i, 2)))
      return "NaN or infinity in the matrix: along the Z axis r = sqrt(dx^2 + dy^2) is 0, and "
             "alpha is "
             "then 0 (cos alpha = 1, sin alpha = 0) instead of dy / r and dx / r";
  for (int i = 0; i < 3; ++i)
    if (mine.at(i, 3) != 0.0)
      return "a translation in from_direction: it is the rotation alone (the fourth column is 0); "
             "plugged::from_ray places it at the ray's origin";
  const Angles a = angles_of(d);
  const Rotation right = times(rx(a.cb, a.sb), rz(a.ca, a.sa));
  if (rotation_is(mine, times(rz(a.ca, a.sa), rx(a.cb, a.sb))))
    return "alpha and beta swapped: the rotation about OZ comes first (it brings d into the YZ "
           "plane), "
           "then the one about OX, so M = Rx(beta) Rz(alpha) -- the first row has no z part";
  if (rotation_is(mine, times(rx(a.cb, a.sb), rz(a.ca, -a.sa))))
    return "the wrong sign of alpha: the rotation about OZ must send d to (0, r, dz), so "
           "x1 = (dy x - dx y) / r and y1 = (dx x + dy y) / r; your frame's +Z points along (-dx, "
           "dy, dz)";
  if (rotation_is(mine, times(rx(a.cb, -a.sb), rz(a.ca, a.sa))))
    return "the wrong sign of beta: the rotation about OX must send (0, r, dz) to (0, 0, |d|), so "
           "y2 = (dz y1 - r z1) / |d| and z2 = (r y1 + dz z1) / |d|";
  if (rotation_is(mine, transposed(right)))
    return "the transpose: you built the rotation from the ray's frame to the world; a Frame goes "
           "from the "
           "world to the ray's frame, so its rows (not its columns) are the new axes and its third "
           "row is "
           "d / |d|";
  if (a.sa != 0.0 && rotation_is(mine, times(rx(a.cb, a.sb), rz(a.sa, a.ca))))
    return "cos alpha and sin alpha swapped: cos alpha = dy / r, sin alpha = dx / r (alpha turns d "
           "towards +Y)";
  const Vec3 third{mine.at(2, 0), mine.at(2, 1), mine.at(2, 2)};
  if (close(glm::normalize(third), glm::normalize(d), 1e-7) &&
      !close(glm::length(third), 1.0, 1e-7))
    return "an unnormalised rotation: cos beta = dz / |d| and sin beta = r / |d|, with |d| the "
           "length of "
           "the whole direction (d need not be unit)";
  if (!close(third, glm::normalize(d), 1e-7))
    return "your matrix does not send d to +Z: its third row must be d / |d| (multiply your matrix "
           "by d "
           "and you should get (0, 0, |d|))";
  return "";
}

std::vector<Vec3> directions_to_try() {
  // A plain direction first (every component non-zero, not unit), then the axes both ways and
  // the diagonals, then random ones of random lengths.
  std::vector<Vec3> out = {{0.3, -0.5, 0.8}, {1, 0, 0},  {-1, 0, 0}, {0, 1, 0}, {0, -1, 0},
                           {0, 0, 1},        {0, 0, -1}, {0, 0, 7},  {1, 1, 1}, {-2, 3, -0.5}};
  std::mt19937 rng(20);
  std::normal_distribution<double> g(0.0, 1.0);
  std::uniform_real_distribution<double> scale(0.01, 100.0);
  while (out.size() < 2000) {
    const Vec3 v{g(rng), g(rng), g(rng)};
    if (glm::length(v) > 1e-3) out.push_back(scale(rng) * v);
  }
  // The primary rays of the lesson's camera.
  const Camera& c = lesson_scene(2).camera;
  for (int j = 0; j < c.height; j += 20)
    for (int i = 0; i < c.width; i += 20) out.push_back(c.ray_through(i + 0.5, j + 0.5).direction);
  return out;
}

SlotVerdict check_from_direction(const PlugIns& yours) {
  const char* slot = "from_direction";
  if (!yours.from_direction) return not_written(slot);
  const std::vector<Vec3> directions = directions_to_try();
  for (const Vec3& d : directions) {
    const Frame mine = yours.from_direction(d);
    const Frame engine = Frame::from_direction(d);
    if (close(mine, engine)) continue;
    std::string diff;
    for (int r = 0; r < 3; ++r) {
      const Vec3 m{mine.at(r, 0), mine.at(r, 1), mine.at(r, 2)},
          e{engine.at(r, 0), engine.at(r, 1), engine.at(r, 2)};
      diff += (r ? ", row " : "row ") + std::to_string(r) + " " + difference(m, e);
    }
    return failed(slot, "direction " + show(d), show(mine), show(engine), diff,
                  from_direction_hint(mine, d));
  }
  return passed(slot, int(directions.size()));
}

// ---------------------------------------------------------------------------------------------
// compose

// The three-by-four product, written out, for the signatures of wrong compositions.
using Matrix = std::array<std::array<double, 4>, 3>;
Matrix matrix_of(const Frame& f) {
  Matrix m{};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) m[r][c] = f.at(r, c);
  return m;
}
bool frame_is(const Frame& f, const Matrix& m) {
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c)
      if (!close(f.at(r, c), m[r][c], 1e-7)) return false;
  return true;
}
// a * b with the fourth rows taken as (0 0 0 with_translation): 1 is the right product; 0 drops
// `a`'s translation from the result.
Matrix product(const Matrix& a, const Matrix& b, double a_translation) {
  Matrix p{};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) {
      for (int k = 0; k < 3; ++k) p[r][c] += a[r][k] * b[k][c];
      if (c == 3) p[r][c] += a_translation * a[r][3];
    }
  return p;
}

std::string compose_hint(const Frame& mine, const Frame& later, const Frame& first) {
  const Matrix l = matrix_of(later), f = matrix_of(first);
  if (frame_is(mine, product(f, l, 1.0)))
    return "compose in the wrong order: compose(later, first) applies `first`, then `later`, which "
           "is the "
           "product later * first (the matrix next to the point acts first: p' = later (first p))";
  if (frame_is(mine, product(l, f, 0.0)))
    return "later's translation is missing: the fourth row of a frame is (0 0 0 1), so the "
           "product's "
           "fourth column is later's rotation times first's translation PLUS later's translation";
  Matrix added = product(l, f, 1.0);
  for (int r = 0; r < 3; ++r) added[r][3] = l[r][3] + f[r][3];
  if (frame_is(mine, added))
    return "the translations added: first's translation must be turned by later's rotation before "
           "later's "
           "translation is added (column 4 = R_later t_first + t_later)";
  return "";
}

// Frames to compose: the identity, shifts along Z, frames of random rays, and the lesson's
// primary-ray frames.
std::vector<Frame> frames_to_try() {
  std::vector<Frame> out = {Frame::from_ray({1, 2, 3}, {0.3, -0.5, 0.8}),
                            Frame::from_ray({-0.5, 0.25, 2}, {-1, 0.2, 0.1}), Frame(),
                            Frame::shift_z(2.5), Frame::from_direction({0, 0, -1})};
  std::mt19937 rng(21);
  std::normal_distribution<double> g(0.0, 1.0);
  while (out.size() < 60) {
    const Vec3 o{g(rng), g(rng), g(rng)}, d{g(rng), g(rng), g(rng)};
    if (glm::length(d) > 1e-3) out.push_back(Frame::from_ray(3.0 * o, d));
  }
  return out;
}

SlotVerdict check_compose(const PlugIns& yours) {
  const char* slot = "compose";
  if (!yours.compose) return not_written(slot);
  const std::vector<Frame> frames = frames_to_try();
  int inputs = 0;
  for (const Frame& later : frames) {
    for (const Frame& first : frames) {
      ++inputs;
      const Frame mine = yours.compose(later, first);
      const Frame engine = later * first;
      if (close(mine, engine)) continue;
      std::string diff;
      for (int r = 0; r < 3; ++r) {
        const Vec3 m{mine.at(r, 0), mine.at(r, 1), mine.at(r, 2)},
            e{engine.at(r, 0), engine.at(r, 1), engine.at(r, 2)};
        diff += (r ? ", row " : "row ") + std::to_string(r) + " " + difference(m, e) + " " +
                difference(mine.at(r, 3), engine.at(r, 3));
      }
      return failed(slot, "later " + show(later) + ", first " + show(first), show(mine),
                    show(engine), diff, compose_hint(mine, later, first));
    }
  }
  return passed(slot, inputs);
}

// ---------------------------------------------------------------------------------------------
// triangle_in_frame

// The test as written with one classic mistake each, to recognise a wrong answer by its
// signature. Each is the engine's steps with one thing changed.
struct Variant {
  bool strict_ties = false;         // e > 0 / e < 0 in step 3
  int orientation = 0;              // +1: only all e >= 0 accepted; -1: only all <= 0; 0: both
  bool inclusive_steps_12 = false;  // steps 1-2 reject when x >= 0 for all three (or <= 0)
  bool swap_uv = false;             // u = e_AB / Nz, v = e_CA / Nz
  bool accept_behind = false;       // no z > 0 test
};

std::optional<TriangleHit> variant_test(const Variant& w, const Vec3& a, const Vec3& b,
                                        const Vec3& c) {
  const auto one_side = [&](double p, double q, double r) {
    if (w.inclusive_steps_12) return (p >= 0 && q >= 0 && r >= 0) || (p <= 0 && q <= 0 && r <= 0);
    return (p > 0 && q > 0 && r > 0) || (p < 0 && q < 0 && r < 0);
  };
  if (one_side(a.x, b.x, c.x) || one_side(a.y, b.y, c.y)) return std::nullopt;
  const double e_ab = a.x * b.y - a.y * b.x;
  const double e_bc = b.x * c.y - b.y * c.x;
  const double e_ca = c.x * a.y - c.y * a.x;
  const bool ccw =
      w.strict_ties ? (e_ab > 0 && e_bc > 0 && e_ca > 0) : (e_ab >= 0 && e_bc >= 0 && e_ca >= 0);
  const bool cw =
      w.strict_ties ? (e_ab < 0 && e_bc < 0 && e_ca < 0) : (e_ab <= 0 && e_bc <= 0 && e_ca <= 0);
  const bool inside = w.orientation > 0 ? ccw : w.orientation < 0 ? cw : (ccw || cw);
  if (!inside) return std::nullopt;
  const double nz = e_ab + e_bc + e_ca;
  if (nz == 0.0) return std::nullopt;
  const Vec3 n = glm::cross(b - a, c - a);
  if (n.z == 0.0) return std::nullopt;
  const double z = glm::dot(n, a) / n.z;
  if (!w.accept_behind && !(z > 0.0)) return std::nullopt;
  if (w.swap_uv) return TriangleHit{z, e_ab / nz, e_ca / nz};
  return TriangleHit{z, e_ca / nz, e_ab / nz};
}

std::string triangle_hint(const std::optional<TriangleHit>& mine, const Vec3& a, const Vec3& b,
                          const Vec3& c) {
  const double e_ab = a.x * b.y - a.y * b.x, e_bc = b.x * c.y - b.y * c.x,
               e_ca = c.x * a.y - c.y * a.x;
  const bool tie = e_ab == 0.0 || e_bc == 0.0 || e_ca == 0.0;
  const auto gives_mine = [&](const Variant& w) {
    return close(variant_test(w, a, b, c), mine, 1e-7);
  };
  if (tie && gives_mine({.strict_ties = true}))
    return "the strict inequality of the tie rule: an edge function of exactly 0 (the ray through "
           "an edge or "
           "a vertex) counts as inside for both orientations, >= 0 and <= 0, or a ray through the "
           "edge two "
           "triangles share misses both and the background shows through the crack";
  if (gives_mine({.orientation = +1}) || gives_mine({.orientation = -1}))
    return "one orientation only: the origin is inside when all three edge functions are >= 0 "
           "(A'B'C' "
           "counter-clockwise) OR all three are <= 0 (clockwise); a triangle seen from its other "
           "side "
           "(back-facing) is clockwise in the frame, and it is hit all the same";
  if (gives_mine({.inclusive_steps_12 = true}))
    return "steps 1-2 reject too much: they reject only when all three x (or y) are STRICTLY on "
           "one side of "
           "0; a vertex or an edge with x = 0 may still touch the ray";
  if (gives_mine({.swap_uv = true}))
    return "u and v swapped: u is the weight of b, the area of the sub-triangle O C' A' opposite b "
           "(e_CA / "
           "N'z), and v the weight of c (e_AB / N'z)";
  if (gives_mine({.accept_behind = true}))
    return "a hit behind the ray: the plane meets the Z axis at z = (N'.A') / N'z, and only z > 0 "
           "is a hit";
  if (mine && !std::isfinite(mine->t + mine->u + mine->v))
    return "a hit with NaN or infinity: when N'z = 0 the ray runs in the triangle's plane (step "
           "4), and "
           "there is no hit";
  if (mine && close(TriangleHit{-mine->t, mine->u, mine->v}, variant_test({}, a, b, c), 1e-7))
    return "the sign of t: the plane N'.(P - A') = 0 at x = y = 0 gives z N'z = N'.A', so z = "
           "(N'.A') / N'z";
  return "";
}

struct TriangleInput {
  Vec3 a, b, c;
  std::string where;  // how it was made, for the message
};

std::vector<TriangleInput> triangles_to_try() {
  std::vector<TriangleInput> out = {
      // Plain cases, no ties: counter-clockwise (back-facing), clockwise (facing the ray), a
      // tilted one, a miss, one behind the ray.
      {{1, -1, 3}, {0, 1, 3}, {-1, -1, 3}, "counter-clockwise in the frame (seen from behind)"},
      {{-1, -1, 3}, {0, 1, 3}, {1, -1, 3}, "clockwise in the frame (facing the ray)"},
      {{0.8, -0.6, 2}, {0.1, 0.9, 4}, {-1.2, -0.3, 3}, "tilted, counter-clockwise"},
      {{-1.2, -0.3, 3}, {0.1, 0.9, 4}, {0.8, -0.6, 2}, "tilted, clockwise"},
      {{1, 1, 2}, {2, 1, 2}, {1, 2, 2}, "beside the ray"},
      {{1, -1, -3}, {0, 1, -3}, {-1, -1, -3}, "behind the ray's origin"},
      // Ties: an edge through the origin, both orientations and both triangles of a quad split
      // along it; a vertex on the ray; the ray in the triangle's plane.
      {{1, 0, 2}, {0, -1, 2}, {0, 1, 2}, "edge b-c through the origin"},
      {{1, 0, 2}, {0, 1, 2}, {0, -1, 2}, "edge b-c through the origin, the other orientation"},
      {{-1, 0, 2}, {0, 1, 2}, {0, -1, 2}, "the quad's other half, across the same edge"},
      {{0, 0, 2}, {1, 0, 2}, {0, 1, 2}, "vertex a on the ray"},
      {{0, 1, 2}, {0, 0, 2}, {-1, -1, 2}, "vertex b on the ray, clockwise"},
      {{-1, -1, 2}, {1, 1, 2}, {1, -1, 2}, "diagonal edge a-b through the origin"},
      {{0, -1, 1}, {0, 1, 1}, {0, 0, 3}, "the ray in the triangle's plane"},
  };
  std::mt19937 rng(22);
  std::uniform_real_distribution<double> u(-1.0, 1.0), z(-1.0, 4.0);
  for (int k = 0; k < 20000; ++k)
    out.push_back(
        {{u(rng), u(rng), z(rng)}, {u(rng), u(rng), z(rng)}, {u(rng), u(rng), z(rng)}, "random"});
  // The lesson's scene, in the frames of its primary rays down the middle column, where the
  // camera's plane x = 0 holds edges of the octahedron and of the floor: exact ties.
  const Scene& s = lesson_scene(2);
  const Camera& cam = s.camera;
  for (int j = 1; j < cam.height; j += 4) {
    for (const int i : {cam.width / 2, cam.width / 3}) {
      const Ray ray = cam.ray_through(i + 0.5, j + 0.5);
      const Frame f = Frame::from_ray(ray.origin, ray.direction);
      for (size_t t = 0; t < s.triangles.size(); ++t) {
        const auto& tri = s.triangles[t];
        out.push_back({f.apply_point(s.vertices[tri.v[0]].position),
                       f.apply_point(s.vertices[tri.v[1]].position),
                       f.apply_point(s.vertices[tri.v[2]].position),
                       "triangle " + std::to_string(t) +
                           " of lesson 2's scene in the frame of pixel (" + std::to_string(i) +
                           ", " + std::to_string(j) + ")"});
      }
    }
  }
  return out;
}

SlotVerdict check_triangle_in_frame(const PlugIns& yours) {
  const char* slot = "triangle_in_frame";
  if (!yours.triangle_in_frame) return not_written(slot);
  const std::vector<TriangleInput> triangles = triangles_to_try();
  for (const TriangleInput& in : triangles) {
    const auto mine = yours.triangle_in_frame(in.a, in.b, in.c);
    const auto engine = intersect_triangle_in_frame(in.a, in.b, in.c);
    if (close(mine, engine)) continue;
    std::string diff;
    if (mine && engine)
      diff = "t " + difference(mine->t, engine->t) + ", u " + difference(mine->u, engine->u) +
             ", v " + difference(mine->v, engine->v);
    const std::string input =
        "a " + show(in.a) + ", b " + show(in.b) + ", c " + show(in.c) + " (" + in.where + ")";
    return failed(slot, input, show(mine), show(engine), diff,
                  triangle_hint(mine, in.a, in.b, in.c));
  }
  return passed(slot, int(triangles.size()));
}

}  // namespace

std::vector<SlotVerdict> check_lesson_02(const PlugIns& yours) {
  return {check_from_direction(yours), check_compose(yours), check_triangle_in_frame(yours)};
}

}  // namespace raystep::student
