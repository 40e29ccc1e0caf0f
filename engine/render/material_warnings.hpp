#pragma once
// Scenes that fail silently: the two transparency models read different numbers of a material
// (docs/scene-format.md, "The two transparency models"), so a material written for one model
// can render as something else under the other without an error. The classic case: a mirror
// written as "kr": 0.8 under the default --transparency refraction, which ignores kr and
// splits Part = 1 - ka - kd - ks by Fresnel, renders as clear glass. These warnings say so
// before the render, and what to write instead.
#include <string>
#include <vector>

#include "optics/transparency.hpp"
#include "render/stage.hpp"
#include "scene/description.hpp"

namespace raystep {

// One warning per material whose look under `model` is not what its numbers ask for, each
// naming the scene file and the material's JSON pointer ("scene.json: at /materials/2 ...").
// Only from stage refraction on, where the model decides (at stage reflection a mirror is its
// own kr); materials no object uses are not looked at.
//  - refraction: kr or kt is set, but Part is 0 (opaque), or a kr-only mirror is on an object
//    whose refraction_index is not a metal's (clear glass), or a kt material is on a metal
//    (a mirror, nothing shows through);
//  - simple: Part is left for reflection and transmission, but kr and kt are both 0 (opaque).
// Materials written for both models (Part = kr + kt, the index to match) give no warning.
std::vector<std::string> material_warnings(const SceneDescription& scene, Stage stage,
                                           TransparencyModel model);

}  // namespace raystep
