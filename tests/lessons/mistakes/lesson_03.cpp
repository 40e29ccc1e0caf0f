// Lesson 3's classic mistakes.
#include "mistakes.hpp"

namespace {

using namespace raystep;

// R = I + 2 (N.I) N: the normal part doubled instead of reversed.
Vec3 plus_sign(const Vec3& n) { return {2.0 * n.x * n.z, 2.0 * n.y * n.z, 1.0 + 2.0 * n.z * n.z}; }

// > instead of >=: one generation more than --depth asks for.
bool one_generation_too_many(int generation, int depth) { return generation > depth; }

// compose(M, L) instead of compose(L, M).
Frame parent_applied_last(const Frame& parent, const Vec3& origin, const Vec3& direction) {
  return plugged::compose(parent, plugged::from_ray(origin, direction));
}

}  // namespace

RAYSTEP_MISTAKE(reflection_sign) { p.reflected_in_frame = plus_sign; }
RAYSTEP_MISTAKE(depth_limit_off_by_one) { p.beyond_depth_limit = one_generation_too_many; }
RAYSTEP_MISTAKE(child_frame_wrong_order) { p.child_frame = parent_applied_last; }
