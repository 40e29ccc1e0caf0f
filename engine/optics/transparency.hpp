#pragma once
// Lesson 4: the two transparency models of the original (SPEC 4), chosen by
// --transparency simple|refraction. Both decide which secondary rays a surface sends and with
// what weights Kr (reflected) and Kt (transmitted).
//
//  simple:      Kr, Kt are the triangle's own coefficients; the transmitted ray keeps the
//               incident direction (no bending).
//  refraction:  the quality model. Part = 1 - Kd - Ks - Ka is what the local terms leave;
//               - entered medium's index above 10000 (a metal): reflection only, Kr = Part;
//               - total internal reflection: reflection only, Kr = Part;
//               - otherwise Kr = Part F and Kt = Part (1 - F), F the Fresnel reflectance,
//                 and the transmitted ray bends by Snell's law.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/named_values.hpp"
#include "core/vec.hpp"
#include "scene/material.hpp"

namespace raystep {

enum class TransparencyModel { simple, refraction };

// The names --transparency and the ray tree use.
inline constexpr NameTable<TransparencyModel, 2> kTransparencyNames = {{
    {TransparencyModel::simple, "simple"},
    {TransparencyModel::refraction, "refraction"},
}};
constexpr const char* transparency_name(TransparencyModel m) {
  return name_in(kTransparencyNames, m);
}
inline std::optional<TransparencyModel> parse_transparency(std::string_view name) {
  return value_in(kTransparencyNames, name);
}
inline std::vector<std::string> transparency_names() { return names_in(kTransparencyNames); }

constexpr double kMetalIndex = 10000.0;  // SPEC 4: "index above 10000": reflection only

struct SecondaryRays {
  double kr = 0.0, kt = 0.0;
  Vec3 reflected{0.0};              // valid when kr > 0
  std::optional<Vec3> transmitted;  // set when kt > 0
  // What decided it, for the ray tree: the Fresnel reflectance (when computed), total
  // internal reflection, the share Part, and the metal rule.
  std::optional<double> fresnel;
  bool total_internal_reflection = false;
  bool metal = false;
  double part = 0.0;
};

// How a surface's share Part is split (the decision alone, for one surface):
struct PartSplit {
  double part = 0.0;  // Part = max(0, 1 - Kd - Ks - Ka); 0 in the simple model
  double kr = 0.0, kt = 0.0;
  bool metal = false;  // the metal rule decided it: reflection only
};
// model simple: Kr and Kt are the material's own. Model refraction: nothing when Part is 0;
// reflection only (Kr = Part) for a metal (n2 above kMetalIndex) or on total internal
// reflection; else Kr = Part F and Kt = Part (1 - F). `fresnel` is F, meaningful only when the
// model is refraction, Part > 0, the surface is no metal and there is no total reflection.
PartSplit split_part(TransparencyModel model, const Material& m, double n2,
                     bool total_internal_reflection, double fresnel);

// Works in the incident ray's own frame, as the original does: the incident direction is
// I = (0, 0, 1), so the reflected ray is reflect_in_frame(n) and the directions returned are
// in that frame too. n: unit shading normal in the frame, facing the incident side (n.z < 0);
// n1: index on the incident side; n2: index beyond the surface.
SecondaryRays secondary_rays_in_frame(TransparencyModel model, const Material& m, const Vec3& n,
                                      double n1, double n2);

}  // namespace raystep
