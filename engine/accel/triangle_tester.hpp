#pragma once
// Runs the chosen ray-triangle test for one ray against many triangles, doing each test's
// per-ray set-up once (the shear of the watertight test, for example).
#include "accel/accelerator.hpp"
#include "geometry/triangle_frame.hpp"
#include "geometry/triangle_watertight.hpp"
#include "geometry/triangle_world.hpp"
#include "plugins/plug_ins.hpp"

namespace raystep {

class TriangleTester {
 public:
  TriangleTester(const RayQuery& query, TriangleTest test) : query_(query), test_(test) {
    if (test == TriangleTest::watertight) sheared_.emplace(query.ray);  // set up once per ray
  }

  std::optional<TriangleHit> operator()(const Vec3& a, const Vec3& b, const Vec3& c) const {
    switch (test_) {
      case TriangleTest::world:
        return intersect_triangle_world(query_.ray, a, b, c);
      case TriangleTest::frame:
        return intersect_triangle_frame(query_.frame, a, b, c);
      case TriangleTest::watertight:
        return intersect_triangle_watertight(*sheared_, a, b, c);
      case TriangleTest::student:
        return student_test(a, b, c);
    }
    return std::nullopt;
  }

 private:
  // A student's test (lesson 2), on the corners moved into the ray frame. Kept out of line so
  // that the engine's own tests, run once per triangle, stay as small as they were.
  [[gnu::noinline]] std::optional<TriangleHit> student_test(const Vec3& a, const Vec3& b,
                                                            const Vec3& c) const {
    const Frame& f = query_.frame;
    return plugged::triangle_in_frame(f.apply_point(a), f.apply_point(b), f.apply_point(c));
  }

  const RayQuery& query_;
  TriangleTest test_;
  std::optional<ShearedRay> sheared_;
};

}  // namespace raystep
