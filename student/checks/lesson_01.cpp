// Lesson 1's checks: image_points (the pixel centre and the four anti-aliasing points) and
// primary_ray (the ray from the eye through an image point).
#include <cmath>

#include "scene/scene.hpp"
#include "student/check.hpp"

namespace raystep::student {

namespace {

// The image points of pixel (x, y), yours against the engine's, with and without AA.
SlotVerdict check_image_points(const PlugIns& yours) {
  const char* slot = "image_points";
  if (!yours.image_points) return not_written(slot);
  int inputs = 0;
  for (bool aa : {false, true}) {
    for (int y = 0; y < 7; ++y) {
      for (int x = 0; x < 9; ++x, ++inputs) {
        const SamplePoints mine = yours.image_points(x, y, aa);
        const SamplePoints engine = pixel_sample_points(x, y, aa);
        const std::string input = "pixel (" + std::to_string(x) + ", " + std::to_string(y) + ")" +
                                  (aa ? " with anti-aliasing" : " without anti-aliasing");
        if (mine.count != engine.count) {
          return failed(slot, input, std::to_string(mine.count) + " points",
                        std::to_string(engine.count) + " points", "",
                        aa ? "anti-aliasing sends four rays, one per quarter of the pixel"
                           : "without anti-aliasing a pixel is one ray, through its centre");
        }
        for (int k = 0; k < engine.count; ++k) {
          const Vec2 p = mine.points[k], e = engine.points[k];
          if (close(p, e)) continue;
          const Vec2 corner{x, y};
          std::string hint;
          if (close(p + Vec2(0.5), e)) {
            hint =
                "the half-pixel offset: pixel (i, j) covers [i, i + 1) x [j, j + 1), so its centre "
                "is "
                "(i + 0.5, j + 0.5); (i, j) is its top-left corner";
          } else if (aa && close(corner + Vec2(0.5) + 2.0 * (e - corner - Vec2(0.5)), p)) {
            hint =
                "the anti-aliasing points sit a quarter pixel from the centre (+-0.25), in the "
                "middle of "
                "each quarter of the pixel, not +-0.5 (on its corners)";
          } else if (aa) {
            for (int j = 0; j < engine.count; ++j)
              if (close(p, engine.points[j]))
                hint =
                    "the right points in another order: the engine traces the top row first, left "
                    "to right, "
                    "and the sum of four colours depends on its order in the last bit";
          }
          return failed(slot, input + ", point " + std::to_string(k), show(p), show(e), show(p - e),
                        hint);
        }
      }
    }
  }
  return passed(slot, inputs);
}

// The primary ray through image points of the lesson's camera, and of a camera whose image is
// not square (so the aspect ratio shows).
SlotVerdict check_primary_ray(const PlugIns& yours) {
  const char* slot = "primary_ray";
  if (!yours.primary_ray) return not_written(slot);
  Camera wide = lesson_scene(1).camera;
  Camera tall = wide;
  tall.width = 60;
  tall.height = 100;
  int inputs = 0;
  for (const Camera* camera : {&wide, &tall}) {
    const Camera& c = *camera;
    const std::string which =
        camera == &wide ? "lesson 1's camera" : "lesson 1's camera at 60x100 pixels";
    for (int j = 0; j < c.height; j += 3) {
      for (int i = 0; i < c.width; i += 3) {
        for (const Vec2 d : {Vec2(0.5), Vec2(0.25, 0.75)}) {
          ++inputs;
          const double px = i + d.x, py = j + d.y;
          const Ray mine = yours.primary_ray(c, px, py);
          const Ray engine = c.ray_through(px, py);
          if (close(mine.origin, engine.origin) && close(mine.direction, engine.direction))
            continue;
          const std::string input = "image point (" + show(px) + ", " + show(py) + ") of " + which;
          if (!close(mine.origin, engine.origin)) {
            return failed(slot, input, "origin " + show(mine.origin),
                          "origin " + show(engine.origin), show(mine.origin - engine.origin),
                          "a primary ray starts at the eye, camera.position");
          }
          std::string hint;
          const double len = glm::length(mine.direction);
          const auto same_as = [&](const Ray& r) {
            return close(glm::normalize(mine.direction), r.direction, 1e-7);
          };
          if (!std::isfinite(len) || len == 0.0) {
            hint =
                "the direction has no length (or is NaN): P - eye with P on the screen is never 0";
          } else if (same_as(engine) && std::abs(len - 1.0) > 1e-9) {
            hint =
                "an unnormalised direction: divide P - eye by its length, so that t is a distance";
          } else if (same_as(c.ray_through(px, c.height - py))) {
            hint =
                "y not flipped: image rows grow downwards but `up` points up, so a larger py must "
                "move the "
                "screen point down, not up (your image is upside down)";
          } else if (same_as(c.ray_through(c.width - px, py))) {
            hint =
                "x mirrored: right = forward x up, and a larger px must move the screen point to "
                "the right";
          } else {
            Camera square = c;
            square.height = square.width;  // the screen's height taken as w
            const double py_square = py * square.height / c.height;
            if (same_as(square.ray_through(px, py_square))) {
              hint = "the aspect ratio: the screen is w wide and w * H / W tall, not w tall";
            }
          }
          return failed(slot, input, "direction " + show(mine.direction),
                        "direction " + show(engine.direction),
                        difference(mine.direction, engine.direction), hint);
        }
      }
    }
  }
  return passed(slot, inputs);
}

}  // namespace

std::vector<SlotVerdict> check_lesson_01(const PlugIns& yours) {
  return {check_image_points(yours), check_primary_ray(yours)};
}

}  // namespace raystep::student
