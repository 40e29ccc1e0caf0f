// Lesson 3's checks: reflected_in_frame (the mirror direction in the incident ray's frame),
// child_frame (M(i+1) = L(i+1) M(i)) and beyond_depth_limit (where the recursion stops).
#include <cmath>
#include <random>

#include "optics/reflect.hpp"
#include "render/recursion.hpp"
#include "scene/scene.hpp"
#include "student/check.hpp"

namespace raystep::student {

namespace {

// ---------------------------------------------------------------------------------------------
// reflected_in_frame

std::string reflection_hint(const Vec3& mine, const Vec3& n) {
  const Vec3 r = reflect_in_frame(n);
  const auto is = [&](const Vec3& v) { return close(mine, v, 1e-7); };
  if (!std::isfinite(mine.x + mine.y + mine.z))
    return "NaN or infinity: the mirror direction needs no division";
  if (is({2 * n.x * n.z, 2 * n.y * n.z, 1 + 2 * n.z * n.z}))
    return "the wrong sign of reflection: R = I - 2 (N.I) N reverses the part of I along the "
           "normal; with "
           "+ it is doubled instead (head on, N = (0, 0, -1), that gives (0, 0, 3): not even of "
           "unit length)";
  if (is(-r))
    return "the reflected direction reversed: R = I - 2 (N.I) N with the incident I = (0, 0, 1) "
           "pointing "
           "along the ray, away from the eye, not back towards it";
  if (is({-n.x * n.z, -n.y * n.z, 1 - n.z * n.z}))
    return "the factor 2 is missing: I - (N.I) N is only the part of I along the surface; "
           "reflection "
           "subtracts the normal part twice, once to remove it and once to reverse it";
  if (is(n.z > 0 ? r : Vec3{2 * n.x * n.z, 2 * n.y * n.z, 1 + 2 * n.z * n.z}) ||
      is(n.z < 0 ? r : Vec3{2 * n.x * n.z, 2 * n.y * n.z, 1 + 2 * n.z * n.z}))
    return "right for one orientation of the normal only: R = I - 2 (N.I) N is the same for N and "
           "-N, so "
           "no test of which way N points is needed";
  if (std::abs(glm::length(mine) - 1.0) > 1e-7)
    return "not of unit length (|R| = " + show(glm::length(mine)) +
           "): for unit I and N, I - 2 (N.I) N is unit, so the formula went wrong somewhere";
  return "";
}

std::vector<Vec3> normals_to_try() {
  // A plain normal first (facing the ray, every component non-zero), then head on, grazing and
  // 45 degrees in both orientations, then random unit normals.
  const double h = std::sqrt(0.5);
  std::vector<Vec3> out = {{0.36, -0.48, -0.8}, {0, 0, -1}, {0, 0, 1},
                           {1, 0, 0},           {0, -1, 0}, {h, 0, -h},
                           {0, h, -h},          {-h, 0, h}, {-0.36, 0.48, 0.8}};
  std::mt19937 rng(30);
  std::normal_distribution<double> g(0.0, 1.0);
  while (out.size() < 10000) {
    const Vec3 v{g(rng), g(rng), g(rng)};
    if (glm::length(v) > 1e-3) out.push_back(glm::normalize(v));
  }
  return out;
}

SlotVerdict check_reflected_in_frame(const PlugIns& yours) {
  const char* slot = "reflected_in_frame";
  if (!yours.reflected_in_frame) return not_written(slot);
  const std::vector<Vec3> normals = normals_to_try();
  for (const Vec3& n : normals) {
    const Vec3 mine = yours.reflected_in_frame(n);
    const Vec3 engine = reflect_in_frame(n);
    if (close(mine, engine)) continue;
    return failed(slot, "normal " + show(n) + " in the incident ray's frame", show(mine),
                  show(engine), difference(mine, engine), reflection_hint(mine, n));
  }
  return passed(slot, int(normals.size()));
}

// ---------------------------------------------------------------------------------------------
// child_frame

std::string child_frame_hint(const Frame& mine, const Frame& parent, const Vec3& o, const Vec3& d) {
  const Frame l = Frame::from_ray(o, d);
  const auto is = [&](const Frame& f) { return close(mine, f, 1e-7); };
  if (is(parent * l))
    return "composed in the wrong order: M(i+1) = L(i+1) M(i): a world point goes through the "
           "parent's frame "
           "M(i) first, then through L(i+1), which was built in the parent's frame; compose(L, "
           "parent), not "
           "compose(parent, L)";
  if (is(l))
    return "L(i+1) alone: it takes the parent's frame to the new one; composed with the parent's "
           "M(i) it "
           "takes the world to the new frame, which is what a ray's frame is";
  if (is(Frame::from_direction(d) * parent))
    return "the new frame has no origin: build L(i+1) at origin_in_frame (plugged::from_ray), not "
           "with the "
           "rotation alone, or the child ray starts at the parent's origin";
  if (is(Frame::from_ray(parent.apply_point(o), parent.apply_vector(d)) * parent))
    return "origin and direction are already in the parent's frame: build L(i+1) from them as they "
           "are, "
           "without transforming them again";
  if (close(mine.world_direction(), parent.world_direction(), 1e-7))
    return "the child ray runs along its parent: L(i+1) must turn +Z to direction_in_frame";
  return "";
}

struct ChildInput {
  Frame parent;
  Vec3 origin, direction;
  std::string where;
};

std::vector<ChildInput> children_to_try() {
  const Frame tilted = Frame::from_ray({0.5, 1.0, 3.0}, {-0.2, -0.1, -1.0});
  std::vector<ChildInput> out = {
      {tilted,
       {0, 0, 2.5},
       glm::normalize(Vec3{0.4, -0.3, -0.8}),
       "a tilted parent, hit at t = 2.5"},
      {Frame(), {0, 0, 1}, {0, 0, -1}, "the world as parent, straight back"},
      {Frame(), {0.1, -0.2, 3}, {1, 0, 0}, "the world as parent, along +X"},
      {tilted, {0, 0, 4}, {0, 0, 1}, "straight on"},
      {tilted, {0, 0, 4}, {0, 1, 0}, "along the parent's +Y"},
  };
  std::mt19937 rng(31);
  std::normal_distribution<double> g(0.0, 1.0);
  std::uniform_real_distribution<double> t(0.1, 10.0);
  while (out.size() < 3000) {
    const Vec3 po{g(rng), g(rng), g(rng)}, pd{g(rng), g(rng), g(rng)}, d{g(rng), g(rng), g(rng)};
    if (glm::length(pd) < 1e-3 || glm::length(d) < 1e-3) continue;
    const Vec3 lift = 1e-4 * Vec3{g(rng), g(rng), g(rng)};
    out.push_back(
        {Frame::from_ray(3.0 * po, pd), Vec3{0, 0, t(rng)} + lift, glm::normalize(d), "random"});
  }
  return out;
}

SlotVerdict check_child_frame(const PlugIns& yours) {
  const char* slot = "child_frame";
  if (!yours.child_frame) return not_written(slot);
  const std::vector<ChildInput> inputs = children_to_try();
  for (const ChildInput& in : inputs) {
    const Frame mine = yours.child_frame(in.parent, in.origin, in.direction);
    const Frame engine = child_frame(in.parent, in.origin, in.direction);
    if (close(mine, engine)) continue;
    const std::string input = "parent " + show(in.parent) + ", origin " + show(in.origin) +
                              ", direction " + show(in.direction) + " (" + in.where + ")";
    const std::string diff =
        "world direction " + difference(mine.world_direction(), engine.world_direction()) +
        ", world origin " + difference(mine.world_origin(), engine.world_origin());
    return failed(slot, input, show(mine), show(engine), diff,
                  child_frame_hint(mine, in.parent, in.origin, in.direction));
  }
  return passed(slot, int(inputs.size()));
}

// ---------------------------------------------------------------------------------------------
// beyond_depth_limit

SlotVerdict check_beyond_depth_limit(const PlugIns& yours) {
  const char* slot = "beyond_depth_limit";
  if (!yours.beyond_depth_limit) return not_written(slot);
  int inputs = 0;
  for (int depth = 1; depth <= 12; ++depth) {
    for (int generation = 0; generation <= depth + 2; ++generation, ++inputs) {
      const bool mine = yours.beyond_depth_limit(generation, depth);
      const bool engine = beyond_depth_limit(generation, depth);
      if (mine == engine) continue;
      std::string hint;
      if (mine == (generation > depth))
        hint =
            "the depth limit off by one, one generation too many: primary rays are generation 0 "
            "and "
            "--depth 1 traces primary rays only, so a ray of generation >= depth is not traced";
      else if (mine == (generation >= depth - 1) || mine == (generation + 1 >= depth))
        hint =
            "the depth limit off by one, one generation too few: primary rays are generation 0, so "
            "--depth N traces generations 0 to N - 1 and stops a ray of generation >= depth";
      return failed(slot,
                    "generation " + std::to_string(generation) + ", depth " + std::to_string(depth),
                    show(mine), show(engine), "", hint);
    }
  }
  return passed(slot, inputs);
}

}  // namespace

std::vector<SlotVerdict> check_lesson_03(const PlugIns& yours) {
  return {check_reflected_in_frame(yours), check_child_frame(yours),
          check_beyond_depth_limit(yours)};
}

}  // namespace raystep::student
