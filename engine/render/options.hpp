#pragma once
// Everything a render can be asked to do besides the scene (the original's options, SPEC 8).
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "accel/accel_kind.hpp"
#include "core/named_values.hpp"
#include "optics/transparency.hpp"
#include "render/stage.hpp"
#include "shading/texture.hpp"

namespace raystep {

struct RenderOptions {
  Stage stage = Stage::shadows;
  int depth = 5;  // recursion depth: a ray of generation `depth` returns Ia (SPEC 2)
  // Adaptive depth control (Hall and Greenberg 1983; POV-Ray's adc_bailout): a ray whose
  // weight -- the product of the Kr, Kt and attenuations on its way from the eye -- is below
  // this is not traced either, and returns Ia as at the depth limit. 0 turns it off.
  double min_weight = 1.0 / 255.0;
  TransparencyModel transparency = TransparencyModel::refraction;
  bool shadows = true;     // shadow feelers (from stage shadows on)
  bool antialias = false;  // four rays per pixel at (i +- 0.25, j +- 0.25)
  TextureFilter texture_filter = TextureFilter::mipmap;
  AccelKind accel = AccelKind::automatic;
  bool sphere_tree_nearest_first = true;  // lesson 7: visit children nearest first (improvement)
  int threads = 0;                        // 0: all cores
};

// The names --sphere-order and the ray tree give sphere_tree_nearest_first: "original" visits
// a node's children as stored, "nearest-first" nearest first.
inline constexpr NameTable<bool, 2> kSphereOrderNames = {{
    {false, "original"},
    {true, "nearest-first"},
}};
constexpr const char* sphere_order_name(bool nearest_first) {
  return name_in(kSphereOrderNames, nearest_first);
}
// The value of sphere_tree_nearest_first the name means.
inline std::optional<bool> parse_sphere_order(std::string_view name) {
  return value_in(kSphereOrderNames, name);
}
inline std::vector<std::string> sphere_order_names() { return names_in(kSphereOrderNames); }

}  // namespace raystep
