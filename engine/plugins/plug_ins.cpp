#include "plugins/plug_ins.hpp"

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

namespace detail {
const PlugIns* g_plug_ins = nullptr;
}  // namespace detail

const PlugIns* installed_plug_ins() { return detail::g_plug_ins; }
void install_plug_ins(const PlugIns* plug_ins) { detail::g_plug_ins = plug_ins; }

PlugIns engine_plug_ins() {
  PlugIns p;
  p.image_points = pixel_sample_points;
  p.primary_ray = [](const Camera& camera, double px, double py) {
    return camera.ray_through(px, py);
  };
  p.from_direction = Frame::from_direction;
  p.compose = [](const Frame& later, const Frame& first) { return later * first; };
  p.triangle_in_frame = intersect_triangle_in_frame;
  p.reflected_in_frame = reflect_in_frame;
  p.child_frame = raystep::child_frame;
  p.beyond_depth_limit = raystep::beyond_depth_limit;
  p.refract = raystep::refract;
  p.fresnel = fresnel_unpolarised;
  p.split_part = raystep::split_part;
  p.attenuation = medium_attenuation;
  p.light_terms = raystep::light_terms;
  p.light_factor = spot_factor;
  p.interpolate_normal = raystep::interpolate_normal;
  p.interpolate_uv = raystep::interpolate_uv;
  p.nearest_texel = nearest_texel_of;
  p.surface_transmission = raystep::surface_transmission;
  p.combine_crossings = raystep::combine_crossings;
  p.triangle_sphere = triangle_bounding_sphere;
  p.node_sphere = enclosing_sphere;
  p.octant = octant_of;
  p.is_big = is_big_for_node;
  p.stays_leaf = raystep::stays_leaf;
  p.sphere_hit = sphere_hit_in_frame;
  return p;
}

}  // namespace raystep
