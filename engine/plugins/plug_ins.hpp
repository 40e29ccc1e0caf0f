#pragma once
// The plug-in points: the functions a student writes, lesson by lesson, to build the ray tracer
// (lessons/README.md). Each slot below is one idea of the coursework, with the signature of the
// engine's own function for it. The engine never calls those ideas directly: it calls the
// dispatchers in namespace `plugged`, which run the student's function where one is plugged in
// and the engine's own otherwise.
//
// `raystep` plugs nothing in: every slot is empty and each dispatcher, inline, is one test of a
// null pointer before the engine's code. `raystep-student` loads the student's compiled lessons and
// fills the slots they wrote (student/plug_in_loader.hpp). With the engine's own functions in
// every slot the student build gives the same images and ray trees, bit for bit (a test).
#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include "accel/sphere_tree_rules.hpp"
#include "core/color.hpp"
#include "core/frame.hpp"
#include "core/ray.hpp"
#include "geometry/triangle_hit.hpp"
#include "optics/refract.hpp"
#include "optics/transparency.hpp"
#include "render/sample_points.hpp"
#include "shading/whitted.hpp"
#include "shadows/crossings.hpp"
// The engine's own functions, which the dispatchers call when a slot is empty.
#include "geometry/triangle_frame.hpp"
#include "optics/attenuation.hpp"
#include "optics/fresnel.hpp"
#include "optics/reflect.hpp"
#include "render/recursion.hpp"
#include "scene/camera.hpp"
#include "shading/lights.hpp"
#include "shading/surface_normal.hpp"
#include "shading/texture.hpp"

namespace raystep {

struct Camera;
struct Light;

struct PlugIns {
  // Lesson 1: primary rays.
  SamplePoints (*image_points)(int x, int y, bool antialias) = nullptr;
  Ray (*primary_ray)(const Camera& camera, double px, double py) = nullptr;
  // Lesson 2: local ray frames and the triangle test in the frame.
  Frame (*from_direction)(const Vec3& direction) = nullptr;
  Frame (*compose)(const Frame& later, const Frame& first) = nullptr;
  std::optional<TriangleHit> (*triangle_in_frame)(const Vec3& a, const Vec3& b,
                                                  const Vec3& c) = nullptr;
  // Lesson 3: reflection.
  Vec3 (*reflected_in_frame)(const Vec3& normal_in_frame) = nullptr;
  Frame (*child_frame)(const Frame& parent, const Vec3& origin_in_frame,
                       const Vec3& direction_in_frame) = nullptr;
  bool (*beyond_depth_limit)(int generation, int depth) = nullptr;
  // Lesson 4: refraction.
  std::optional<Refraction> (*refract)(const Vec3& incident, const Vec3& normal, double n1,
                                       double n2) = nullptr;
  double (*fresnel)(double n1, double n2, double cos1, double cos2) = nullptr;
  PartSplit (*split_part)(TransparencyModel model, const Material& m, double n2,
                          bool total_internal_reflection, double fresnel) = nullptr;
  double (*attenuation)(double delta, double distance) = nullptr;
  // Lesson 5: shading.
  LightTerms (*light_terms)(const Material& m, const Color& c, const Vec3& n, const Vec3& mirror,
                            const Vec3& to_light, const Color& arriving) = nullptr;
  double (*light_factor)(const Light& light, const Vec3& point) = nullptr;
  Vec3 (*interpolate_normal)(const Vec3& na, const Vec3& nb, const Vec3& nc, double u,
                             double v) = nullptr;
  Vec2 (*interpolate_uv)(const Vec2& ta, const Vec2& tb, const Vec2& tc, double u,
                         double v) = nullptr;
  std::pair<int, int> (*nearest_texel)(int width, int height, const Vec2& uv) = nullptr;
  // Lesson 6: shadows.
  double (*surface_transmission)(TransparencyModel model, const Material& m, double index,
                                 const Vec3& face_normal, const Vec3& direction) = nullptr;
  FeelerResult (*combine_crossings)(const std::vector<FeelerCrossing>& along_the_feeler,
                                    double light_distance) = nullptr;
  // Lesson 7: the hierarchy of bounding spheres.
  BoundingSphere (*triangle_sphere)(const Vec3& a, const Vec3& b, const Vec3& c) = nullptr;
  BoundingSphere (*node_sphere)(const std::vector<BoundingSphere>& triangle_spheres) = nullptr;
  int (*octant)(const Vec3& triangle_center, const Vec3& node_center) = nullptr;
  bool (*is_big)(double triangle_radius, double node_radius) = nullptr;
  bool (*stays_leaf)(size_t triangles, size_t to_split, size_t fullest_octant) = nullptr;
  bool (*sphere_hit)(const Vec3& center_in_frame, double radius, double t_max) = nullptr;
};

// Every slot filled with the engine's own function: the reference a student's code is checked
// against, and what `raystep-student --plug-in engine` runs.
PlugIns engine_plug_ins();

// The slots in force: nullptr in `raystep`. Installed once, before any rendering starts.
const PlugIns* installed_plug_ins();
void install_plug_ins(const PlugIns* plug_ins);

namespace detail {
extern const PlugIns* g_plug_ins;  // what install_plug_ins set; read by the dispatchers below
}  // namespace detail

// The dispatchers: the student's function where plugged in, else the engine's. The engine calls
// only these for the ideas above, and so can a student's later lesson (lesson 6 calls the
// refract() of lesson 4, whoever wrote it). Inline, so that raystep pays a load and a test.
namespace plugged {

inline SamplePoints image_points(int x, int y, bool antialias) {
  if (detail::g_plug_ins && detail::g_plug_ins->image_points)
    return detail::g_plug_ins->image_points(x, y, antialias);
  return pixel_sample_points(x, y, antialias);
}
inline Ray primary_ray(const Camera& camera, double px, double py) {
  if (detail::g_plug_ins && detail::g_plug_ins->primary_ray)
    return detail::g_plug_ins->primary_ray(camera, px, py);
  return camera.ray_through(px, py);
}
inline Frame from_direction(const Vec3& direction) {
  if (detail::g_plug_ins && detail::g_plug_ins->from_direction)
    return detail::g_plug_ins->from_direction(direction);
  return Frame::from_direction(direction);
}
// from_direction, placed at origin: a ray's frame.
inline Frame from_ray(const Vec3& origin, const Vec3& direction) {
  return from_direction(direction).placed_at(origin);
}
inline Frame compose(const Frame& later, const Frame& first) {
  if (detail::g_plug_ins && detail::g_plug_ins->compose)
    return detail::g_plug_ins->compose(later, first);
  return later * first;
}
inline std::optional<TriangleHit> triangle_in_frame(const Vec3& a, const Vec3& b, const Vec3& c) {
  if (detail::g_plug_ins && detail::g_plug_ins->triangle_in_frame)
    return detail::g_plug_ins->triangle_in_frame(a, b, c);
  return intersect_triangle_in_frame(a, b, c);
}
// Whether a student's triangle test is plugged in: the tracer then picks TriangleTest::student.
inline bool triangle_in_frame_plugged() {
  return detail::g_plug_ins && detail::g_plug_ins->triangle_in_frame;
}
inline Vec3 reflected_in_frame(const Vec3& n) {
  if (detail::g_plug_ins && detail::g_plug_ins->reflected_in_frame)
    return detail::g_plug_ins->reflected_in_frame(n);
  return reflect_in_frame(n);
}
inline Frame child_frame(const Frame& parent, const Vec3& origin, const Vec3& direction) {
  if (detail::g_plug_ins && detail::g_plug_ins->child_frame)
    return detail::g_plug_ins->child_frame(parent, origin, direction);
  return raystep::child_frame(parent, origin, direction);
}
inline bool beyond_depth_limit(int generation, int depth) {
  if (detail::g_plug_ins && detail::g_plug_ins->beyond_depth_limit)
    return detail::g_plug_ins->beyond_depth_limit(generation, depth);
  return raystep::beyond_depth_limit(generation, depth);
}
inline std::optional<Refraction> refract(const Vec3& incident, const Vec3& normal, double n1,
                                         double n2) {
  if (detail::g_plug_ins && detail::g_plug_ins->refract)
    return detail::g_plug_ins->refract(incident, normal, n1, n2);
  return raystep::refract(incident, normal, n1, n2);
}
inline double fresnel(double n1, double n2, double cos1, double cos2) {
  if (detail::g_plug_ins && detail::g_plug_ins->fresnel)
    return detail::g_plug_ins->fresnel(n1, n2, cos1, cos2);
  return fresnel_unpolarised(n1, n2, cos1, cos2);
}
inline PartSplit split_part(TransparencyModel model, const Material& m, double n2, bool tir,
                            double f) {
  if (detail::g_plug_ins && detail::g_plug_ins->split_part)
    return detail::g_plug_ins->split_part(model, m, n2, tir, f);
  return raystep::split_part(model, m, n2, tir, f);
}
inline double attenuation(double delta, double distance) {
  if (detail::g_plug_ins && detail::g_plug_ins->attenuation)
    return detail::g_plug_ins->attenuation(delta, distance);
  return medium_attenuation(delta, distance);
}
inline LightTerms light_terms(const Material& m, const Color& c, const Vec3& n, const Vec3& mirror,
                              const Vec3& to_light, const Color& arriving) {
  if (detail::g_plug_ins && detail::g_plug_ins->light_terms)
    return detail::g_plug_ins->light_terms(m, c, n, mirror, to_light, arriving);
  return raystep::light_terms(m, c, n, mirror, to_light, arriving);
}
inline double light_factor(const Light& light, const Vec3& point) {
  if (detail::g_plug_ins && detail::g_plug_ins->light_factor)
    return detail::g_plug_ins->light_factor(light, point);
  return spot_factor(light, point);
}
inline Vec3 interpolate_normal(const Vec3& na, const Vec3& nb, const Vec3& nc, double u, double v) {
  if (detail::g_plug_ins && detail::g_plug_ins->interpolate_normal)
    return detail::g_plug_ins->interpolate_normal(na, nb, nc, u, v);
  return raystep::interpolate_normal(na, nb, nc, u, v);
}
inline Vec2 interpolate_uv(const Vec2& ta, const Vec2& tb, const Vec2& tc, double u, double v) {
  if (detail::g_plug_ins && detail::g_plug_ins->interpolate_uv)
    return detail::g_plug_ins->interpolate_uv(ta, tb, tc, u, v);
  return raystep::interpolate_uv(ta, tb, tc, u, v);
}
inline std::pair<int, int> nearest_texel(int width, int height, const Vec2& uv) {
  if (detail::g_plug_ins && detail::g_plug_ins->nearest_texel)
    return detail::g_plug_ins->nearest_texel(width, height, uv);
  return nearest_texel_of(width, height, uv);
}
inline double surface_transmission(TransparencyModel model, const Material& m, double index,
                                   const Vec3& face_normal, const Vec3& direction) {
  if (detail::g_plug_ins && detail::g_plug_ins->surface_transmission)
    return detail::g_plug_ins->surface_transmission(model, m, index, face_normal, direction);
  return raystep::surface_transmission(model, m, index, face_normal, direction);
}
inline FeelerResult combine_crossings(const std::vector<FeelerCrossing>& along_the_feeler,
                                      double light_distance) {
  if (detail::g_plug_ins && detail::g_plug_ins->combine_crossings)
    return detail::g_plug_ins->combine_crossings(along_the_feeler, light_distance);
  return raystep::combine_crossings(along_the_feeler, light_distance);
}
inline BoundingSphere triangle_sphere(const Vec3& a, const Vec3& b, const Vec3& c) {
  if (detail::g_plug_ins && detail::g_plug_ins->triangle_sphere)
    return detail::g_plug_ins->triangle_sphere(a, b, c);
  return triangle_bounding_sphere(a, b, c);
}
inline BoundingSphere node_sphere(const std::vector<BoundingSphere>& triangle_spheres) {
  if (detail::g_plug_ins && detail::g_plug_ins->node_sphere)
    return detail::g_plug_ins->node_sphere(triangle_spheres);
  return enclosing_sphere(triangle_spheres);
}
inline int octant(const Vec3& triangle_center, const Vec3& node_center) {
  if (detail::g_plug_ins && detail::g_plug_ins->octant)
    return detail::g_plug_ins->octant(triangle_center, node_center);
  return octant_of(triangle_center, node_center);
}
inline bool is_big(double triangle_radius, double node_radius) {
  if (detail::g_plug_ins && detail::g_plug_ins->is_big)
    return detail::g_plug_ins->is_big(triangle_radius, node_radius);
  return is_big_for_node(triangle_radius, node_radius);
}
inline bool stays_leaf(size_t triangles, size_t to_split, size_t fullest_octant) {
  if (detail::g_plug_ins && detail::g_plug_ins->stays_leaf)
    return detail::g_plug_ins->stays_leaf(triangles, to_split, fullest_octant);
  return raystep::stays_leaf(triangles, to_split, fullest_octant);
}
inline bool sphere_hit(const Vec3& center_in_frame, double radius, double t_max) {
  if (detail::g_plug_ins && detail::g_plug_ins->sphere_hit)
    return detail::g_plug_ins->sphere_hit(center_in_frame, radius, t_max);
  return sphere_hit_in_frame(center_in_frame, radius, t_max);
}

}  // namespace plugged

}  // namespace raystep
