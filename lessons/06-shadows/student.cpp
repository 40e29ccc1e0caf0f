// Lesson 6: your shadow feelers. Write the two functions below, then run, from the repository's
// root,
//
//     ./scripts/lesson.sh 06
//
// which builds this file, checks both functions against the engine, renders the lesson's scene
// with your code (out/lesson-06-yours.png) and, where your picture differs from the engine's,
// shows the first ray where your ray tree leaves the engine's. Until a function is written,
// raystep-student uses the engine's own and says so.
//
// The engine casts the feeler and finds every triangle it crosses before the light; you decide
// what those crossings let through. The lesson's README, section 2, derives what to compute.
// You may build on lesson 4: plugged::refract and plugged::fresnel run your own refract and
// fresnel when you wrote them, the engine's otherwise (engine/plugins/plug_ins.hpp).
#include "student/lesson_api.hpp"

namespace raystep::student {

// What ONE crossing of a surface lets through, between 0 (it stops the light) and 1.
//   model:       the transparency model of the render (TransparencyModel::simple or ::refraction);
//   m:           the material of the triangle crossed (m.kt, m.part(), ...);
//   index:       the refraction index of the triangle's object (above kMetalIndex: a metal);
//   face_normal: the triangle's unit face normal, in either orientation (the feeler may be
//                entering the object or leaving it);
//   direction:   the feeler's unit direction, from the lit point towards the light.
double surface_transmission(TransparencyModel model, const Material& m, double index,
                            const Vec3& face_normal, const Vec3& direction) {
  (void)model;
  (void)m;
  (void)index;
  (void)face_normal;
  (void)direction;
  not_written_yet();  // replace this line with your code
}

// What the whole feeler lets through, and which surfaces it crossed.
//   along_the_feeler: every triangle the feeler hit before the light, sorted by distance t (two
//                     hits at the same t: the lower triangle index first); each with its object,
//                     its `transmission` (your surface_transmission of that crossing), whether
//                     it is `entering` its object and the object's `attenuation` delta;
//   light_distance:   where the feeler ends, at the light.
// Returns the transmittance (1: the light arrives whole; 0: shadowed), `blockers`: one
// triangle per surface crossed, nearest first, and `absorption`: one number per blocker, the
// exp(-delta d) of the path inside an object that ends at that blocker, 1 where none ends.
// (README section 2: when are two hits one crossing? Where does a path inside begin and end?)
FeelerResult combine_crossings(const std::vector<FeelerCrossing>& along_the_feeler,
                               double light_distance) {
  (void)along_the_feeler;
  (void)light_distance;
  not_written_yet();  // replace this line with your code
}

}  // namespace raystep::student

RAYSTEP_PLUG_IN(p) {
  p.surface_transmission = raystep::student::surface_transmission;
  p.combine_crossings = raystep::student::combine_crossings;
}
