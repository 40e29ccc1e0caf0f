// Lesson 1: your primary rays. Write the two functions below, then run, from the repository's root,
//
//     ./scripts/lesson.sh 01
//
// which builds this file, checks both functions against the engine, renders the lesson's scene
// with your code (out/lesson-01-yours.png) and, where your picture differs from the engine's,
// shows the first ray where your ray tree leaves the engine's. Until a function is written,
// raystep-student uses the engine's own and says so.
//
// The camera (engine/scene/camera.hpp): position (the eye), forward and up (unit vectors),
// right() = forward x up, screen_distance h, screen_width w, and the image's width W and height H
// in pixels. The lesson's README, section 2, derives what to compute.
#include "student/lesson_api.hpp"

namespace raystep::student {

// The image points of pixel (x, y), in pixel units, in the order they are traced: without
// anti-aliasing one point (count = 1); with it, four (count = 4), the top row first, left to right.
SamplePoints image_points(int x, int y, bool antialias) {
  (void)x;
  (void)y;
  (void)antialias;
  not_written_yet();  // replace this line with your code
}

// The primary ray through the image point (px, py): it starts at the eye, and its direction is
// of unit length.
Ray primary_ray(const Camera& camera, double px, double py) {
  (void)camera;
  (void)px;
  (void)py;
  not_written_yet();  // replace this line with your code
}

}  // namespace raystep::student

RAYSTEP_PLUG_IN(p) {
  p.image_points = raystep::student::image_points;
  p.primary_ray = raystep::student::primary_ray;
}
