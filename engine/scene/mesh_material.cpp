#include "scene/mesh_material.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "core/number_words.hpp"
#include "scene/limits.hpp"

namespace raystep {

namespace {

std::string color_words(const Color& c) {
  return "[" + number_words(c.r) + ", " + number_words(c.g) + ", " + number_words(c.b) + "]";
}

bool in_range(double x, double lo, double hi) { return x >= lo && x <= hi; }  // NaN: false

// Checks the file's values as the scene reader checks a material's (docs/scene-format.md).
class Checker {
 public:
  Checker(const std::string& path, const std::string& place) : path_(path), place_(place) {}
  void color(const std::optional<Color>& c, const char* what) const {
    if (c && !(in_range(c->r, 0, 1) && in_range(c->g, 0, 1) && in_range(c->b, 0, 1)))
      throw InputError(path_, place_, std::string(what) + " of three numbers in [0, 1]",
                       color_words(*c));
  }
  void number(const std::optional<double>& x, const char* what, double lo, double hi) const {
    if (x && !in_range(*x, lo, hi)) {
      throw InputError(
          path_, place_,
          std::string(what) + " in [" + number_words(lo) + ", " + number_words(hi) + "]",
          number_words(*x));
    }
  }

 private:
  const std::string& path_;
  const std::string& place_;
};

}  // namespace

std::string file_material_place(const std::string& name, size_t index) {
  return name.empty() ? "material " + std::to_string(index) : "material '" + excerpt(name) + "'";
}

MeshMaterial map_file_material(const FileMaterial& f, bool vertex_colors, const std::string& path,
                               const std::string& place, std::vector<std::string>* notes) {
  MeshMaterial out;
  Material& m = out.material;
  m.name = f.name;
  if (!f.given) {
    // The file says nothing about its surfaces: raystep's default material, whose grey would
    // only dim the file's vertex colours, if it has any.
    if (vertex_colors) m.color = Color(1.0);
    return out;
  }
  const Checker check(path, place);
  check.color(f.diffuse, "a diffuse colour (Kd, baseColorFactor)");
  check.color(f.specular, "a specular colour (Ks)");
  check.number(f.shininess, "a shininess (Ns)", 0.0, 10000.0);
  check.number(f.opacity, "an opacity (d, 1 - Tr, the base colour's alpha)", 0.0, 1.0);
  check.number(f.transmission, "a transmission factor", 0.0, 1.0);
  if (f.ior && !std::isfinite(*f.ior))
    throw InputError(path, place, "a finite index of refraction (Ni, ior)", number_words(*f.ior));

  if (f.diffuse) m.color = *f.diffuse;
  double through = f.opacity ? 1.0 - *f.opacity : 0.0;
  if (f.transmission) through = std::max(through, *f.transmission);
  const Color specular = f.specular.value_or(Color(0.0));
  const double s = (specular.r + specular.g + specular.b) / 3.0;
  if (notes && (specular.r != specular.g || specular.g != specular.b))
    notes->push_back(
        "a coloured specular (Ks): its mean is used, the highlight has the light's colour");

  // The local terms share what the transmitted light leaves, in the proportions of the file's
  // strengths: diffuse 1 (its colour is C), specular the mean of Ks, and raystep's ambient.
  const double local = 1.0 - through;
  const double sum = kMeshAmbientWeight + 1.0 + s;
  m.ka = local * kMeshAmbientWeight / sum;
  m.kd = local * 1.0 / sum;
  m.ks = local * s / sum;
  m.kr = 0.0;
  m.kt = through;
  if (f.shininess) m.phong = *f.shininess;

  if (through > 0.0 && f.ior) {
    if (*f.ior > 0.0 && *f.ior <= limits::kMaxRefractionIndex)
      out.refraction_index = *f.ior;
    else if (notes)
      notes->push_back("an index of refraction outside (0, 1e6] (" + number_words(*f.ior) +
                       "), not used");
  }
  out.texture = f.texture;
  out.embedded_texture = f.embedded_texture;
  return out;
}

}  // namespace raystep
