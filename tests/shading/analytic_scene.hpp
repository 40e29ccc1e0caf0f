#pragma once
// Scenes whose pixels can be computed by hand: a large flat plane at y = 0 facing +Y, a
// camera looking straight down at it, and lights placed by the test. Shared by the shading
// and shadow tests (tests/shading/*, tests/shadows/*).
//
// The camera: at (0, H, 0), looking along -Y with up = -Z, so right = forward x up = +X and
// image row 0 is at -Z. With screen_width = screen_distance = 1 the camera sees a square of
// ground H wide. Every primary ray hits the plane, and the test intersects that ray with
// y = 0 itself to know the world point each pixel shows.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "render/renderer.hpp"
#include "render/tracer.hpp"
#include "scene/build.hpp"
#include "scene/scene_json.hpp"

namespace raystep::test {

// A number written with every digit, so that the scene gets exactly the double the test uses.
inline std::string num(double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}
inline std::string vec(const Vec3& v) {
  return "[" + num(v.x) + ", " + num(v.y) + ", " + num(v.z) + "]";
}

struct PlaneMaterial {
  Color color{1.0};
  double ka = 0.0, kd = 0.8, ks = 0.0, kr = 0.0, kt = 0.0, phong = 20.0;
};

inline std::string material_json(const std::string& name, const PlaneMaterial& m,
                                 const std::string& extra = "") {
  return "{ \"name\": \"" + name + "\", \"color\": " + vec(m.color) + ", \"ka\": " + num(m.ka) +
         ", \"kd\": " + num(m.kd) + ", \"ks\": " + num(m.ks) + ", \"kr\": " + num(m.kr) +
         ", \"kt\": " + num(m.kt) + ", \"phong\": " + num(m.phong) + ", \"smooth\": false" + extra +
         " }";
}

// The JSON of the plane scene. `lights`, `extra_materials` and `extra_objects` are JSON array
// members (without the brackets), each joined with a comma when non-empty.
struct PlaneScene {
  double camera_height = 10.0;
  int width = 64, height = 48;
  Color ambient{0.0};
  Color background{0.0};
  PlaneMaterial ground;
  double plane_size = 200.0;
  std::string ground_extra;  // more members of the ground material, e.g. a texture
  std::string lights;
  std::string extra_materials;
  std::string extra_objects;

  std::string json() const {
    std::ostringstream s;
    s << "{ \"version\": 1,\n"
      << "  \"camera\": { \"position\": " << vec({0.0, camera_height, 0.0})
      << ", \"direction\": [0, -1, 0], \"up\": [0, 0, -1], \"screen_distance\": 1, "
         "\"screen_width\": 1, \"width\": "
      << width << ", \"height\": " << height << " },\n"
      << "  \"background\": " << vec(background) << ", \"ambient\": " << vec(ambient) << ",\n"
      << "  \"lights\": [ " << lights << " ],\n"
      << "  \"materials\": [ " << material_json("ground", ground, ground_extra)
      << (extra_materials.empty() ? "" : ", ") << extra_materials << " ],\n"
      << "  \"objects\": [ { \"name\": \"ground\", \"material\": \"ground\", \"shape\": { "
         "\"type\": "
         "\"plane\", \"center\": [0, 0, 0], \"size\": "
      << num(plane_size) << ", \"divisions\": 1 } }" << (extra_objects.empty() ? "" : ", ")
      << extra_objects << " ] }\n";
    return s.str();
  }
  Scene build() const { return build_scene(parse_scene_description(json(), "test.json")); }
};

inline std::string omni_json(const Vec3& position, const Color& intensity) {
  return "{ \"type\": \"omni\", \"position\": " + vec(position) +
         ", \"intensity\": " + vec(intensity) + " }";
}
inline std::string spot_json(const std::string& type, const Vec3& position, const Vec3& direction,
                             double cone_degrees, const Color& intensity) {
  return "{ \"type\": \"" + type + "\", \"position\": " + vec(position) +
         ", \"direction\": " + vec(direction) + ", \"cone_degrees\": " + num(cone_degrees) +
         ", \"intensity\": " + vec(intensity) + " }";
}
// A thin axis-aligned box (closed: a feeler crossing it meets two faces).
inline std::string box_json(const std::string& material, const Vec3& lo, const Vec3& hi,
                            double index = 1.0) {
  return "{ \"name\": \"box\", \"material\": \"" + material +
         "\", \"refraction_index\": " + num(index) +
         ", \"shape\": { \"type\": \"box\", \"min\": " + vec(lo) + ", \"max\": " + vec(hi) + " } }";
}
// One horizontal sheet at height y, a square of two triangles facing +Y (a single surface).
inline std::string sheet_json(const std::string& material, double y, double half,
                              double index = 1.0) {
  return "{ \"name\": \"sheet\", \"material\": \"" + material +
         "\", \"refraction_index\": " + num(index) + ", \"mesh\": { \"vertices\": [" +
         vec({-half, y, half}) + ", " + vec({half, y, half}) + ", " + vec({half, y, -half}) + ", " +
         vec({-half, y, -half}) + "], \"triangles\": [[0, 1, 2], [0, 2, 3]] } }";
}

inline Image render(const Scene& scene, const RenderOptions& options,
                    RenderStats* stats = nullptr) {
  const auto accel = make_accelerator(scene, options);
  const TextureSampler textures(scene, options.texture_filter);
  RenderStats local;
  Image image = render_image(scene, *accel, options, textures, stats ? stats : &local);
  EXPECT_TRUE((stats ? stats : &local)->bad_pixels.empty());
  return image;
}

// The world point pixel (x, y) shows: the primary ray through its centre meets y = 0.
inline Vec3 ground_point(const Scene& scene, int x, int y) {
  const Ray r = scene.camera.ray_through(x + 0.5, y + 0.5);
  const double t = -r.origin.y / r.direction.y;
  Vec3 p = r.origin + t * r.direction;
  p.y = 0.0;
  return p;
}

// Channel-wise comparison with a relative tolerance (the image holds floats).
inline bool near_rel(const Color& got, const Color& want, double rel, double abs_floor = 1e-9) {
  for (int k = 0; k < 3; ++k) {
    if (std::abs(got[k] - want[k]) > rel * std::abs(want[k]) + abs_floor) return false;
  }
  return true;
}

inline std::string str(const Color& c) {
  std::ostringstream s;
  s.precision(10);
  s << "(" << c.r << ", " << c.g << ", " << c.b << ")";
  return s.str();
}

// Checks every pixel against `expected(x, y, ground point)`; reports the first few misses.
template <class F>
int count_pixels_off(const Scene& scene, const Image& image, F expected, double rel = 1e-6,
                     const std::string& what = "") {
  int wrong = 0;
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) {
      const Color want = expected(x, y, ground_point(scene, x, y));
      const Color got = image.at(x, y);
      if (!near_rel(got, want, rel) && ++wrong <= 5) {
        ADD_FAILURE() << what << " pixel " << x << ", " << y << ": rendered " << str(got)
                      << ", expected " << str(want);
      }
    }
  }
  return wrong;
}

}  // namespace raystep::test
