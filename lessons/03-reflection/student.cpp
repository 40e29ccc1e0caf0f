// Lesson 3: your reflection and your recursion. Write the three functions below, then run, from
// the repository's root,
//
//     ./scripts/lesson.sh 03
//
// which builds this file, checks your functions against the engine, renders the lesson's scene
// with your code (out/lesson-03-yours.png) and, where your picture differs from the engine's,
// shows the first ray where your ray tree leaves the engine's. Until a function is written,
// raystep-student uses the engine's own and says so.
//
// Everything here happens in the incident ray's own frame (lesson 2): the ray runs from the
// origin along +Z. To build on your lesson-2 code, call plugged::from_ray(origin, direction)
// (your from_direction, placed at `origin`) and plugged::compose(later, first). The lesson's
// README, section 2, derives what to compute.
#include "student/lesson_api.hpp"

namespace raystep::student {

// The mirror direction, in the incident ray's frame, of the ray meeting a surface whose unit
// normal, in that frame, is `normal_in_frame` (it may point towards the ray or away from it).
// The result is of unit length.
Vec3 reflected_in_frame(const Vec3& normal_in_frame) {
  (void)normal_in_frame;
  not_written_yet();  // replace this line with your code
}

// The frame of a secondary ray, from the world: `parent` is the frame of the ray that hit
// (world -> parent's frame); the new ray starts at `origin_in_frame` and runs along
// `direction_in_frame` (unit), both given in the parent's frame.
Frame child_frame(const Frame& parent, const Vec3& origin_in_frame,
                  const Vec3& direction_in_frame) {
  (void)parent;
  (void)origin_in_frame;
  (void)direction_in_frame;
  not_written_yet();  // replace this line with your code
}

// Whether a ray of `generation` (primary rays are generation 0, their reflected rays 1, ...) is
// past the recursion depth `depth` (the --depth option) and so is not traced: it returns the
// scene's ambient light instead.
bool beyond_depth_limit(int generation, int depth) {
  (void)generation;
  (void)depth;
  not_written_yet();  // replace this line with your code
}

}  // namespace raystep::student

RAYSTEP_PLUG_IN(p) {
  p.reflected_in_frame = raystep::student::reflected_in_frame;
  p.child_frame = raystep::student::child_frame;
  p.beyond_depth_limit = raystep::student::beyond_depth_limit;
}
