// raystep-tachyon-export SCENE.json OUT.dat: writes a raystep scene as a Tachyon scene file (the
// .dat format of Tachyon 0.99, Debian package `tachyon`), for the side-by-side benchmark
// (bench/README.md, "compare"). The scene is built as raystep builds it, so Tachyon gets the
// very triangles raystep traces, the same camera and the same lights:
//   - Tachyon is left-handed: looking along +z with +y up, +x is on the right, where raystep
//     (right-handed) has -x. Every x (vertices, normals, camera, lights) is negated, which
//     mirrors the scene and the camera together and so gives the same picture. A mirror
//     turns every triangle's winding round, and Tachyon lights a face on the side its winding
//     says is the front: each triangle is written with its last two corners swapped;
//   - the camera: CENTER, VIEWDIR, UPDIR and a FRUSTUM of the screen's half-width and
//     half-height over its distance (Tachyon's image plane lies at distance 1 at ZOOM 1);
//   - omni lights as LIGHT with RAD 0 (a point); spots as SPOTLIGHT, whose FALLOFF_START and
//     FALLOFF_END are half-angles in degrees (hard: both the cone; with falloff: 0 to the cone);
//   - smooth objects as a VERTEXARRAY (coordinates, vertex normals, one TRIMESH per material);
//     flat ones as TRI (Tachyon's flat triangle) with a TEXDEF per material.
// What Tachyon cannot say, and how it is approximated (the benchmark compares speed, and the
// pictures only to show the scenes are the same):
//   - its ambient term is AMBIENT x the surface colour, with no colour of ambient light: the
//     export uses Ka times the mean of raystep's Ia;
//   - Phong highlights: PHONG PLASTIC Ks PHONG_SIZE p, rendered with -shade_phong (the same
//     cos^p of the angle between the mirror direction and the light);
//   - mirrors: SPECULAR (Tachyon's word for mirror reflection) = Part = 1 - Kd - Ks - Ka;
//   - no refraction: a transparent object lets light through unbent (OPACITY 1 - Part), with
//     SPECULAR the Fresnel reflectance at normal incidence times Part, and no attenuation;
//   - no uv textures: a textured material gets the mean colour of its texture.
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

#include "object_vertices.hpp"
#include "scene/build.hpp"
#include "scene/scene.hpp"
#include "scene/scene_json.hpp"

namespace fs = std::filesystem;
using namespace raystep;

namespace {

constexpr double kMetal = 10000.0;  // raystep's convention: an index above this is a mirror

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.9g", v);
  return b;
}
// A point or direction, mirrored into Tachyon's left-handed space.
std::string mirrored(const Vec3& v) { return num(-v.x) + " " + num(v.y) + " " + num(v.z); }
std::string rgb(const Color& c) { return num(c.r) + " " + num(c.g) + " " + num(c.b); }

Color mean_colour(const Image& image) {
  Color sum(0.0);
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) sum += image.at(x, y);
  return sum / double(std::max(1, image.width() * image.height()));
}

// The body of a Tachyon texture (what follows TEXDEF name, or TEXTURE in a vertex array).
std::string texture_body(const Scene& scene, const Material& m, const Object& object) {
  const double part = m.part();
  const bool metal = object.refraction_index > kMetal;
  const double ia = (scene.ambient.r + scene.ambient.g + scene.ambient.b) / 3.0;
  double specular = 0.0, opacity = 1.0;
  if (part > 0.0 && metal) {
    specular = part;
  } else if (part > 0.0) {
    const double n = object.refraction_index;
    const double r0 = ((n - 1.0) / (n + 1.0)) * ((n - 1.0) / (n + 1.0));
    specular = r0 * part;
    opacity = 1.0 - part;
  }
  Color colour = m.color;
  if (m.texture >= 0) colour = colour * mean_colour(scene.textures[m.texture].image);
  std::string t = "AMBIENT " + num(m.ka * ia) + " DIFFUSE " + num(m.kd) + " SPECULAR " +
                  num(specular) + " OPACITY " + num(opacity);
  if (m.ks > 0.0) t += " PHONG PLASTIC " + num(m.ks) + " PHONG_SIZE " + num(m.phong);
  t += " COLOR " + rgb(colour) + " TEXFUNC 0";
  return t;
}

void write_smooth_object(std::ostream& out, const Scene& scene, const Object& object) {
  const auto [order, local, materials] = bench::object_vertices(scene, object);
  out << "VERTEXARRAY NUMVERTS " << order.size() << "\nCOORDS\n";
  for (uint32_t v : order) out << mirrored(scene.vertices[v].position) << "\n";
  out << "NORMALS\n";
  for (uint32_t v : order) out << mirrored(scene.vertices[v].normal) << "\n";
  for (uint32_t m : materials) {
    size_t count = 0;
    for (uint32_t t = object.first_triangle; t < object.first_triangle + object.triangle_count; ++t)
      count += scene.triangles[t].material == m;
    out << "TEXTURE " << texture_body(scene, scene.materials[m], object) << "\nTRIMESH " << count
        << "\n";
    for (uint32_t t = object.first_triangle; t < object.first_triangle + object.triangle_count;
         ++t) {
      const auto& tri = scene.triangles[t];
      if (tri.material != m) continue;
      out << local.at(tri.v[0]) << " " << local.at(tri.v[2]) << " " << local.at(tri.v[1]) << "\n";
    }
  }
  out << "END_VERTEXARRAY\n\n";
}

void write_flat_object(std::ostream& out, const Scene& scene, const Object& object, int index) {
  const auto materials = bench::object_vertices(scene, object).materials;
  for (uint32_t m : materials) {
    out << "TEXDEF o" << index << "m" << m << " " << texture_body(scene, scene.materials[m], object)
        << "\n";
  }
  for (uint32_t t = object.first_triangle; t < object.first_triangle + object.triangle_count; ++t) {
    const auto& tri = scene.triangles[t];
    out << "TRI V0 " << mirrored(scene.vertices[tri.v[0]].position) << " V1 "
        << mirrored(scene.vertices[tri.v[2]].position) << " V2 "
        << mirrored(scene.vertices[tri.v[1]].position) << " o" << index << "m" << tri.material
        << "\n";
  }
  out << "\n";
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: raystep-tachyon-export SCENE.json OUT.dat\n";
    return 2;
  }
  try {
    const Scene scene = build_scene(load_scene_description(argv[1]));
    const fs::path out_path = fs::absolute(argv[2]);
    fs::create_directories(out_path.parent_path());
    std::ofstream out(out_path);
    const Camera& c = scene.camera;
    const double half_width = 0.5 * c.screen_width / c.screen_distance;
    const double half_height = half_width * c.height / c.width;
    out << "# Exported from " << argv[1] << " by raystep-tachyon-export: " << scene.triangles.size()
        << " triangles. Render with:\n# tachyon " << out_path.filename()
        << " -numthreads 1 -aasamples 0 -shade_phong -format PNG -o OUT.png\n";
    out << "BEGIN_SCENE\nRESOLUTION " << c.width << " " << c.height << "\n";
    out << "CAMERA\n  ZOOM 1.0\n  ASPECTRATIO 1.0\n  ANTIALIASING 0\n  RAYDEPTH 5\n";
    out << "  CENTER " << mirrored(c.position) << "\n  VIEWDIR " << mirrored(c.forward)
        << "\n  UPDIR " << mirrored(c.up) << "\n  FRUSTUM " << num(-half_width) << " "
        << num(half_width) << " " << num(-half_height) << " " << num(half_height)
        << "\nEND_CAMERA\n";
    out << "BACKGROUND " << rgb(scene.background) << "\n";
    for (const Light& l : scene.lights) {
      if (l.type == LightType::omni) {
        out << "LIGHT CENTER " << mirrored(l.position) << " RAD 0 COLOR " << rgb(l.intensity)
            << "\n";
        continue;
      }
      const double deg = l.cone * 180.0 / 3.14159265358979323846;
      const double start = l.type == LightType::spot ? deg : 0.0;
      out << "SPOTLIGHT CENTER " << mirrored(l.position) << " RAD 0 DIRECTION "
          << mirrored(l.direction) << " FALLOFF_START " << num(start) << " FALLOFF_END " << num(deg)
          << " COLOR " << rgb(l.intensity) << "\n";
    }
    out << "\n";
    for (size_t i = 0; i < scene.objects.size(); ++i) {
      const Object& o = scene.objects[i];
      if (o.triangle_count == 0) continue;
      const bool smooth = scene.materials[scene.triangles[o.first_triangle].material].smooth;
      out << "# " << o.name << ": " << o.triangle_count << " triangles\n";
      if (smooth)
        write_smooth_object(out, scene, o);
      else
        write_flat_object(out, scene, o, int(i));
    }
    out << "END_SCENE\n";
    out.close();
    if (!out) throw std::runtime_error("could not write " + out_path.string());
    std::cout << out_path.string() << "\n";
  } catch (const std::exception& e) {
    std::cerr << "raystep-tachyon-export: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
