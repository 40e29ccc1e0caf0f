// raystep-pov-export SCENE.json OUT.pov: writes a raystep scene as POV-Ray 3.7 source, for the
// render benchmark (bench/README.md, "render"). The scene is built as raystep builds it, so
// POV-Ray gets the very triangles raystep traces:
//   - the camera as explicit location/direction/right/up vectors (the same ray per pixel);
//   - omni lights as light_source, spots as spotlight (hard: radius = falloff = the cone;
//     with falloff: radius 0, falloff = the cone, POV-Ray's own curve in between);
//   - each object as one mesh2 with its vertices, per-vertex normals (smooth materials) and
//     uv coordinates (textured ones), and a texture_list when its triangles use several
//     materials;
//   - materials as finishes: ambient Ka (times global ambient_light = Ia), diffuse Kd,
//     phong Ks with phong_size p (the same cos^p of the angle between the mirror direction
//     and the light), reflection, and for transparent objects a transmitting pigment with an
//     interior of the object's index and its exp(-delta d) attenuation (fade_power 1001);
//   - a texture as an image_map in uv_mapping, copied beside the .pov (POV-Ray's default file
//     security reads only the current folder).
// The transparency model is raystep's default, "refraction": Part = 1 - Kd - Ks - Ka goes to
// reflection (a metal: index above 10000) or is split by Fresnel between reflection and
// transmission (POV-Ray: reflection { 0, Part fresnel on } and transmit Part).
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <string>

#include "object_vertices.hpp"
#include "scene/build.hpp"
#include "scene/scene.hpp"
#include "scene/scene_json.hpp"

namespace fs = std::filesystem;
using namespace raystep;

namespace {

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.9g", v);
  return b;
}
std::string vec(const Vec3& v) { return "<" + num(v.x) + ", " + num(v.y) + ", " + num(v.z) + ">"; }
std::string rgb(const Color& c) { return "rgb " + vec(c); }

constexpr double kMetal = 10000.0;

std::string texture_of(const Scene& scene, const Material& m, const Object& object,
                       const std::map<int, std::string>& images) {
  std::string t = "texture { ";
  const double part = m.part();
  const bool metal = object.refraction_index > kMetal;
  const bool transparent = part > 0.0 && !metal;
  if (m.texture >= 0) {
    t += "uv_mapping pigment { image_map { png \"" + images.at(m.texture) + "\" interpolate 2 } } ";
  } else if (transparent) {
    t += "pigment { rgbt <" + num(m.color.r) + ", " + num(m.color.g) + ", " + num(m.color.b) +
         ", " + num(part) + "> } ";
  } else {
    t += "pigment { " + rgb(m.color) + " } ";
  }
  t += "finish { ambient " + num(m.ka) + " diffuse " + num(m.kd);
  if (m.ks > 0) t += " phong " + num(m.ks) + " phong_size " + num(m.phong);
  if (part > 0.0) {
    if (metal)
      t += " reflection { " + num(part) + " }";
    else
      t += " reflection { 0, " + num(part) + " fresnel on }";
  }
  t += " } }";
  (void)scene;
  return t;
}

void write_object(std::ostream& out, const Scene& scene, const Object& object,
                  const std::map<int, std::string>& images) {
  if (object.triangle_count == 0) return;
  // The object's vertices, renumbered from 0.
  auto [order, local, materials] = bench::object_vertices(scene, object);
  std::map<uint32_t, uint32_t> material_slot;
  for (uint32_t m : materials) material_slot.emplace(m, uint32_t(material_slot.size()));
  const Material& first = scene.materials[*materials.begin()];
  const bool smooth = first.smooth;
  bool textured = false;
  for (uint32_t m : materials) textured |= scene.materials[m].texture >= 0;

  out << "// " << object.name << ": " << object.triangle_count << " triangles\n";
  out << "mesh2 {\n  vertex_vectors { " << order.size();
  for (uint32_t v : order) out << ",\n    " << vec(scene.vertices[v].position);
  out << "\n  }\n";
  if (smooth) {
    out << "  normal_vectors { " << order.size();
    for (uint32_t v : order) out << ",\n    " << vec(scene.vertices[v].normal);
    out << "\n  }\n";
  }
  if (textured) {
    out << "  uv_vectors { " << order.size();
    for (uint32_t v : order)
      out << ",\n    <" << num(scene.vertices[v].uv.x) << ", " << num(scene.vertices[v].uv.y)
          << ">";
    out << "\n  }\n";
  }
  const bool list = materials.size() > 1;
  if (list) {
    out << "  texture_list { " << materials.size();
    for (uint32_t m : materials)
      out << ",\n    " << texture_of(scene, scene.materials[m], object, images);
    out << "\n  }\n";
  }
  out << "  face_indices { " << object.triangle_count;
  for (uint32_t t = object.first_triangle; t < object.first_triangle + object.triangle_count; ++t) {
    const auto& tri = scene.triangles[t];
    out << ",\n    <" << local[tri.v[0]] << ", " << local[tri.v[1]] << ", " << local[tri.v[2]]
        << ">";
    if (list) out << ", " << material_slot[tri.material];
  }
  out << "\n  }\n";
  if (!list) out << "  " << texture_of(scene, first, object, images) << "\n";
  const double part = first.part();
  if (part > 0.0 && object.refraction_index <= kMetal) {
    out << "  interior { ior " << num(object.refraction_index);
    if (object.attenuation > 0)
      out << " fade_distance " << num(1.0 / object.attenuation) << " fade_power 1001";
    out << " }\n";
  }
  out << "}\n\n";
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: raystep-pov-export SCENE.json OUT.pov\n";
    return 2;
  }
  try {
    const SceneDescription d = load_scene_description(argv[1]);
    const Scene scene = build_scene(d);
    const fs::path out_path = fs::absolute(argv[2]);
    fs::create_directories(out_path.parent_path());
    // Textures beside the .pov file, named by their file name.
    std::map<int, std::string> images;
    for (size_t i = 0; i < scene.textures.size(); ++i) {
      const fs::path src = scene.textures[i].path;
      const std::string name = "texture" + std::to_string(i) + "-" + src.filename().string();
      fs::copy_file(src, out_path.parent_path() / name, fs::copy_options::overwrite_existing);
      images[int(i)] = name;
    }
    std::ofstream out(out_path);
    const Camera& c = scene.camera;
    const double screen_height = c.screen_width * c.height / c.width;
    out << "// Exported from " << argv[1] << " by raystep-pov-export: " << scene.triangles.size()
        << " triangles. Render with: povray -D +Q8 -A +WT1 +W" << c.width << " +H" << c.height
        << "\n";
    out << "#version 3.7;\n";
    out << "global_settings { assumed_gamma 1.0 max_trace_level 5 ambient_light "
        << rgb(scene.ambient) << " }\n";
    out << "background { " << rgb(scene.background) << " }\n";
    out << "camera {\n  perspective\n  location " << vec(c.position) << "\n  direction "
        << vec(c.forward * c.screen_distance) << "\n  right " << vec(c.right() * c.screen_width)
        << "\n  up " << vec(c.up * screen_height) << "\n}\n";
    for (const Light& l : scene.lights) {
      out << "light_source { " << vec(l.position) << " color " << rgb(l.intensity);
      if (l.type != LightType::omni) {
        const double deg = l.cone * 180.0 / 3.14159265358979323846;
        out << " spotlight point_at " << vec(l.position + l.direction);
        if (l.type == LightType::spot)
          out << " radius " << num(deg) << " falloff " << num(deg) << " tightness 0";
        else
          out << " radius 0 falloff " << num(deg) << " tightness 0";
      }
      out << " }\n";
    }
    out << "\n";
    for (const Object& o : scene.objects) write_object(out, scene, o, images);
    std::cout << out_path.string() << "\n";
  } catch (const std::exception& e) {
    std::cerr << "raystep-pov-export: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
