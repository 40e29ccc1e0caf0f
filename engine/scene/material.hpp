#pragma once
// The optical description of a triangle (SPEC section 1). The original stored these per
// triangle; scene files name materials once and triangles refer to them by index.
#include <string>

#include "core/color.hpp"

namespace raystep {

struct Material {
  std::string name;
  Color color{0.8};     // C, the surface colour in [0,1] per channel (the original: bytes)
  double ka = 0.1;      // KRas: ambient
  double kd = 0.7;      // KDif: diffuse (Lambert)
  double ks = 0.2;      // KBlik: specular (Phong)
  double kr = 0.0;      // KOt: reflection (simple transparency model)
  double kt = 0.0;      // KPr: transmission (simple transparency model)
  double phong = 20.0;  // p, the Phong exponent (the original: 1..200)
  int texture = -1;     // index into Scene::textures; -1 = none
  bool smooth = true;   // PaintType: Phong normal interpolation (true) or the face normal

  // The quality model's share for reflection + transmission, Part = 1 - Kd - Ks - Ka (SPEC 4).
  // Rounded to 0 below 1e-9: 1 - 0.7 - 0.2 - 0.1 is not exactly 0 in floating point, and an
  // opaque material must not send secondary rays of weight 1e-17.
  double part() const {
    const double p = 1.0 - kd - ks - ka;
    return p < 1e-9 ? 0.0 : p;
  }
};

}  // namespace raystep
