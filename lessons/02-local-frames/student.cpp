// Lesson 2: your local ray frames and your triangle test in the frame. Write the three functions
// below, then run, from the repository's root,
//
//     ./scripts/lesson.sh 02
//
// which builds this file, checks your functions against the engine, renders the lesson's scene
// with your code (out/lesson-02-yours.png) and, where your picture differs from the engine's,
// shows the first ray where your ray tree leaves the engine's. Until a function is written,
// raystep-student uses the engine's own and says so.
//
// A Frame (engine/core/frame.hpp) is the 3x4 matrix that takes world coordinates to the ray's own
// coordinates: three rows of four numbers, the fourth column the translation; at(row, col) reads
// one of them, and Frame::from_rows({r00, r01, r02, t0, r10, ..., t2}) builds one from its twelve
// numbers, row by row. The lesson's README, section 2, derives what to compute.
#include "student/lesson_api.hpp"

namespace raystep::student {

// The rotation that turns `direction` (not necessarily unit, never 0) into the +Z axis: first
// about OZ by alpha, then about OX by beta. No translation: the fourth column is 0.
Frame from_direction(const Vec3& direction) {
  (void)direction;
  not_written_yet();  // replace this line with your code
}

// The frame that applies `first`, then `later` (the new ray's frame from the world, when
// `first` is the world -> current frame and `later` the current -> new frame).
Frame compose(const Frame& later, const Frame& first) {
  (void)later;
  (void)first;
  not_written_yet();  // replace this line with your code
}

// The triangle a b c, already in the ray's frame (the ray is the +Z axis from the origin): the
// hit, with its distance t and barycentric coordinates u (the weight of b) and v (the weight of
// c), or std::nullopt when the ray misses it. Steps 1 to 5 of the README; the tie rule decides
// what an edge function of exactly 0 means.
std::optional<TriangleHit> triangle_in_frame(const Vec3& a, const Vec3& b, const Vec3& c) {
  (void)a;
  (void)b;
  (void)c;
  not_written_yet();  // replace this line with your code
}

}  // namespace raystep::student

RAYSTEP_PLUG_IN(p) {
  p.from_direction = raystep::student::from_direction;
  p.compose = raystep::student::compose;
  p.triangle_in_frame = raystep::student::triangle_in_frame;
}
