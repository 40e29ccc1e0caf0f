// Lesson 1 exercise: build the primary ray through the centre of pixel (i, j).
//
// Complete the function below, then run:   ctest --test-dir build -R lesson_01
// Until you do, the check is skipped. Read engine/scene/camera.hpp for the camera's fields:
// position, forward, up, right(), screen_distance h, screen_width w, width and height.
// Remember: the centre of pixel (i, j) is at (i + 0.5, j + 0.5), row 0 is the TOP of the
// image, and the screen's height is w * height / width.
#include "lessons/exercises.hpp"

namespace raystep::lessons {

std::optional<Vec3> primary_ray_direction(const Camera& camera, int i, int j) {
  (void)camera;
  (void)i;
  (void)j;
  // Your code here: find the point on the screen, subtract the eye, normalise.
  return std::nullopt;  // delete this line when your code returns the direction
}

}  // namespace raystep::lessons
