#pragma once
// Lesson 6: shadows. From a lit point, a "feeler" -- a shadow ray -- goes towards each light,
// in a frame whose +Z points at the light (SPEC 5). Every triangle it crosses before the light
// is a blocker: an opaque one stops the light; a transparent one lets through its
// transmission. What arrives is the product over the blockers (the original's Per2).
//
// Feelers do not bend: light seen through glass is not focused (no caustics), only dimmed.
#include <vector>

#include "accel/accelerator.hpp"
#include "optics/transparency.hpp"
#include "scene/scene.hpp"
#include "shadows/crossings.hpp"

namespace raystep {

// surface_transmission of shadows/crossings.hpp for one triangle of the scene; `face`, when
// given, is its scene.face_normal(triangle), already computed by the caller.
double surface_transmission(const Scene& scene, TransparencyModel model, uint32_t triangle,
                            const Vec3& direction);
double surface_transmission(const Scene& scene, TransparencyModel model, uint32_t triangle,
                            const Vec3& face, const Vec3& direction);

// query: the feeler, from the lifted surface point to the light (t_max = the light's distance).
// Each hit the accelerator reports is confirmed with the stage's own triangle test, so every
// accelerator finds the same blockers, and they are multiplied in order along the ray, so the
// result is the same to the last bit. list_blockers = false: a feeler stopped by an opaque
// blocker returns transmittance 0 with empty blockers and absorption (a render without a ray
// tree reads neither); the transmittance is the same either way.
FeelerResult cast_feeler(const Scene& scene, const Accelerator& accel, TransparencyModel model,
                         TriangleTest test, const RayQuery& query, TraversalCounts& counts,
                         TraversalObserver* observer, bool list_blockers = true);

}  // namespace raystep
