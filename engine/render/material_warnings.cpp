#include "render/material_warnings.hpp"

#include <variant>

#include "core/number_words.hpp"

namespace raystep {

namespace {

// The objects that show a material: as their own, as a plane's checker cells, or on some of
// an inline mesh's triangles. Split by the refraction model's metal rule.
struct Users {
  std::vector<std::string> metals, clear;  // names for messages
};

std::string object_name(const ObjectDescription& o, size_t index) {
  return o.name.empty() ? "object " + std::to_string(index) : "\"" + o.name + "\"";
}

bool uses(const ObjectDescription& o, const std::string& material) {
  if (o.material == material) return true;
  if (const auto* shape = std::get_if<Shape>(&o.geometry)) {
    if (const auto* plane = std::get_if<PlaneShape>(shape))
      return plane->checker_material == material;
  }
  if (const auto* mesh = std::get_if<InlineMesh>(&o.geometry)) {
    for (const auto& m : mesh->triangle_materials)
      if (m == material) return true;
  }
  return false;
}

Users users_of(const SceneDescription& scene, const std::string& material) {
  Users u;
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    const ObjectDescription& o = scene.objects[i];
    if (!uses(o, material)) continue;
    (o.index() > kMetalIndex ? u.metals : u.clear).push_back(object_name(o, i));
  }
  return u;
}

// "\"ball\"", "\"ball\" and \"lens\"", "\"a\", \"b\" and 3 more".
std::string listed(const std::vector<std::string>& names) {
  std::string out;
  const size_t shown = names.size() > 3 ? 2 : names.size();
  for (size_t i = 0; i < shown; ++i) {
    if (i > 0) out += i + 1 == shown && shown == names.size() ? " and " : ", ";
    out += names[i];
  }
  if (shown < names.size()) out += " and " + std::to_string(names.size() - shown) + " more";
  return out;
}

// "kr 0.8", "kt 0.7", "kr 0.1 and kt 0.85": what the material sets that the model ignores.
std::string set_coefficients(const Material& m) {
  if (m.kr > 0.0 && m.kt > 0.0) return "kr " + number_words(m.kr) + " and kt " + number_words(m.kt);
  return m.kr > 0.0 ? "kr " + number_words(m.kr) : "kt " + number_words(m.kt);
}

// Under --transparency refraction: what the material's kr and kt ask for, against what Part
// and its objects' refraction indices give. Empty when they agree.
std::string under_refraction(const Material& m, const Users& users) {
  if (m.kr <= 0.0 && m.kt <= 0.0) return "";
  const std::string ignored =
      set_coefficients(m) + (m.kr > 0.0 && m.kt > 0.0 ? " are" : " is") +
      " ignored by --transparency refraction (the default), which reflects and transmits "
      "Part = 1 - ka - kd - ks instead";
  const double part = m.part();
  if (part <= 0.0) {
    return ignored +
           ", here 0: it renders opaque. Write ka + kd + ks = " + number_words(1.0 - m.kr - m.kt) +
           " to leave Part = " + number_words(m.kr + m.kt) +
           (m.kt > 0.0 ? ""
                       : " and give its objects \"refraction_index\" above 10000 (a metal, "
                         "e.g. 100000) for a mirror") +
           ", or render with --transparency simple";
  }
  if (m.kt <= 0.0 && !users.clear.empty()) {
    return ignored + " (" + number_words(part) + "), split by Fresnel and mostly transmitted on " +
           listed(users.clear) +
           " (refraction_index at most 10000): it renders as clear glass, not a mirror. For a "
           "mirror give " +
           (users.clear.size() > 1 ? "them" : "it") +
           " \"refraction_index\" above 10000 (e.g. 100000), or render with --transparency "
           "simple";
  }
  if (m.kt > 0.0 && !users.metals.empty()) {
    return ignored + " (" + number_words(part) + "), all of it reflected on " +
           listed(users.metals) +
           " (refraction_index above 10000, a metal): it renders as a mirror and nothing "
           "shows through. For glass give " +
           (users.metals.size() > 1 ? "them" : "it") +
           " a refraction_index such as 1.5, or render with --transparency simple";
  }
  return "";
}

// Under --transparency simple: Part left for reflection and transmission, but no kr or kt.
std::string under_simple(const Material& m, const Users& users) {
  const double part = m.part();
  if (part <= 0.0 || m.kr > 0.0 || m.kt > 0.0) return "";
  std::string instead;
  if (users.clear.empty())
    instead = "\"kr\": " + number_words(part) + " for the mirror";
  else if (users.metals.empty())
    instead = "\"kt\": " + number_words(part) + " for glass (or \"kr\" for a mirror)";
  else
    instead = "\"kt\" for glass, \"kr\" for a mirror, together at most " + number_words(part);
  return "Part = 1 - ka - kd - ks = " + number_words(part) +
         " is ignored by --transparency simple, which reflects kr and transmits kt, both 0 "
         "here: it renders opaque. Write " +
         instead + ", or render with --transparency refraction";
}

}  // namespace

std::vector<std::string> material_warnings(const SceneDescription& scene, Stage stage,
                                           TransparencyModel model) {
  std::vector<std::string> warnings;
  if (!at_least(stage, Stage::refraction)) return warnings;
  const std::string file = scene.file.empty() ? "<input>" : scene.file;
  for (size_t i = 0; i < scene.materials.size(); ++i) {
    const Material& m = scene.materials[i].material;
    const Users users = users_of(scene, m.name);
    if (users.metals.empty() && users.clear.empty()) continue;
    const std::string what = model == TransparencyModel::refraction ? under_refraction(m, users)
                                                                    : under_simple(m, users);
    if (what.empty()) continue;
    warnings.push_back(file + ": at /materials/" + std::to_string(i) + " (\"" + m.name +
                       "\"): " + what);
  }
  return warnings;
}

}  // namespace raystep
