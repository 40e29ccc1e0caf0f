// Lesson 6 exercise: how much of a light a shadow feeler lets through (the original's Per2).
//
// A feeler went from a surface point towards a light along `direction` (unit, world) and
// crossed the triangles listed in `blockers` (each once, in increasing index). Return the
// share of the light that arrives: the PRODUCT of what each crossing lets through. 1 means
// unshadowed, 0 fully shadowed; an opaque blocker makes the product 0.
//
// What one crossing of triangle b lets through is
//     surface_transmission(scene, model, b, direction)        (engine/shadows/feeler.hpp)
// -- Kt in the simple model, Part (1 - F) in the refraction model, 0 for an opaque surface or
// a metal. Use it; or, for extra credit, compute it yourself from the triangle's material
// (scene.materials[scene.triangles[b].material]) and its object's refraction index.
//
// Then run:   ctest --test-dir build -R lesson_06
// Until you do, the check is skipped.
#include "lessons/exercises.hpp"
#include "shadows/feeler.hpp"

namespace raystep::lessons {

std::optional<double> feeler_transmittance(const Scene& scene, TransparencyModel model,
                                           const std::vector<uint32_t>& blockers,
                                           const Vec3& direction) {
  (void)scene;
  (void)model;
  (void)blockers;
  (void)direction;
  // Your code here.
  return std::nullopt;  // delete this line when your code returns the transmittance
}

}  // namespace raystep::lessons
