#include "live/live_steps.hpp"

#include <algorithm>
#include <cmath>

namespace raystep {

namespace {

// The steps stay within these, so that no number of presses of the finer or coarser key makes
// a step that moves nothing or one that jumps far past any scene. Each bound is a power of two
// times the default, so halving and doubling keep the steps exact.
constexpr double kFinestDegrees = kStepDegrees / 64, kCoarsestDegrees = kStepDegrees * 16;
constexpr double kFinestScale = 1.001, kCoarsestScale = 4.0;
const double kFinestDistance = std::exp2(-20), kCoarsestDistance = std::exp2(20);

}  // namespace

double distance_step_for(const Scene& scene) {
  if (scene.vertices.empty()) return kStepDistanceFallback;
  Vec3 lo(scene.vertices[0].position), hi(lo);
  for (const auto& v : scene.vertices) {
    lo = glm::min(lo, v.position);
    hi = glm::max(hi, v.position);
  }
  const double size = glm::length(hi - lo) * kStepSceneFraction;
  if (!std::isfinite(size) || size <= 0) return kStepDistanceFallback;
  // A power of two: sums of steps are exact.
  return std::clamp(std::exp2(std::floor(std::log2(size))), kFinestDistance, kCoarsestDistance);
}

LiveSteps LiveSteps::for_scene(const Scene& scene) {
  LiveSteps s;
  s.distance = distance_step_for(scene);
  return s;
}

void LiveSteps::finer() {
  degrees = std::max(kFinestDegrees, degrees / 2);
  scale = std::max(kFinestScale, std::sqrt(scale));
  distance = std::max(kFinestDistance, distance / 2);
}

void LiveSteps::coarser() {
  degrees = std::min(kCoarsestDegrees, degrees * 2);
  scale = std::min(kCoarsestScale, scale * scale);
  distance = std::min(kCoarsestDistance, distance * 2);
}

SceneMoves step_moves(LiveMove move, int direction, const LiveSteps& steps) {
  const double sign = direction < 0 ? -1.0 : 1.0;
  const double angle = sign * steps.degrees, distance = sign * steps.distance;
  SceneMoves m;
  switch (move) {
    case LiveMove::turn_right:
      m.turn_right = angle;
      break;
    case LiveMove::turn_up:
      m.turn_up = angle;
      break;
    case LiveMove::roll:
      m.roll = angle;
      break;
    case LiveMove::move_right:
      m.move_right = distance;
      break;
    case LiveMove::move_up:
      m.move_up = distance;
      break;
    case LiveMove::move_forward:
      m.move_forward = distance;
      break;
    case LiveMove::rotate_x:
      m.rotate_x = angle;
      break;
    case LiveMove::rotate_y:
      m.rotate_y = angle;
      break;
    case LiveMove::rotate_z:
      m.rotate_z = angle;
      break;
    case LiveMove::translate_x:
      m.translate = {distance, 0, 0};
      break;
    case LiveMove::translate_y:
      m.translate = {0, distance, 0};
      break;
    case LiveMove::translate_z:
      m.translate = {0, 0, distance};
      break;
    case LiveMove::scale:
      m.scale = direction < 0 ? 1.0 / steps.scale : steps.scale;
      break;
  }
  return m;
}

}  // namespace raystep
