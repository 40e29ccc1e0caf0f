#include "tree_compare.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <vector>

#include "core/error.hpp"
#include "optics/transparency.hpp"
#include "render/stage.hpp"
#include "shading/texture.hpp"

namespace raystep::inspect {

namespace {

// Values agree when they agree to about the 7th significant digit: the messages print 6, and a
// student's correct formula may round differently in the last bits.
bool near(double a, double b) {
  if (a == b) return true;
  if (!std::isfinite(a) || !std::isfinite(b)) return false;
  return std::abs(a - b) <= 1e-7 * (1.0 + std::max(std::abs(a), std::abs(b)));
}
bool near(const Vec3& a, const Vec3& b) {
  return near(a.x, b.x) && near(a.y, b.y) && near(a.z, b.z);
}
bool near(const Vec2& a, const Vec2& b) { return near(a.x, b.x) && near(a.y, b.y); }

std::string show(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", x);
  return b;
}
std::string show(const Vec3& v) {
  return "(" + show(v.x) + ", " + show(v.y) + ", " + show(v.z) + ")";
}
std::string show(const Vec2& v) { return "(" + show(v.x) + ", " + show(v.y) + ")"; }
std::string show(bool b) { return b ? "true" : "false"; }
std::string show(int i) { return std::to_string(i); }
std::string show(uint32_t i) { return std::to_string(i); }
std::string show(uint64_t i) { return std::to_string(i); }
std::string show(RayKind k) { return ray_kind_name(k); }
std::string show(const std::optional<double>& x) { return x ? show(*x) : "none"; }

template <class T>
bool same(const T& a, const T& b) {
  return a == b;
}
bool same(double a, double b) { return near(a, b); }
bool same(const Vec3& a, const Vec3& b) { return near(a, b); }
bool same(const Vec2& a, const Vec2& b) { return near(a, b); }
bool same(const std::optional<double>& a, const std::optional<double>& b) {
  return a.has_value() == b.has_value() && (!a || near(*a, *b));
}

// Walks two rays' fields in order and keeps the first that differs.
class FieldWalk {
 public:
  template <class T>
  FieldWalk& field(const std::string& name, const T& a, const T& b) {
    if (!found_ && !same(a, b)) found_ = RayDifference{{}, name, show(a), show(b)};
    return *this;
  }
  bool found() const { return found_.has_value(); }
  std::optional<RayDifference> take() { return std::move(found_); }

 private:
  std::optional<RayDifference> found_;
};

void compare_surface(FieldWalk& w, const SurfaceRecord& a, const SurfaceRecord& b) {
  w.field("surface triangle", a.triangle, b.triangle)
      .field("surface t", a.t, b.t)
      .field("surface point", a.point, b.point)
      .field("surface barycentric", Vec2(a.u, a.v), Vec2(b.u, b.v))
      .field("surface front face", a.front_face, b.front_face)
      .field("surface geometric normal", a.geometric_normal, b.geometric_normal)
      .field("surface shading normal", a.shading_normal, b.shading_normal)
      .field("surface uv", a.uv, b.uv)
      .field("surface colour", a.color, b.color)
      .field("surface media incident", a.index_incident, b.index_incident)
      .field("surface media beyond", a.index_beyond, b.index_beyond);
}

void compare_secondary(FieldWalk& w, const SecondaryRecord& a, const SecondaryRecord& b) {
  w.field("secondary part", a.part, b.part)
      .field("secondary total internal reflection", a.total_internal_reflection,
             b.total_internal_reflection)
      .field("secondary metal", a.metal, b.metal)
      .field("secondary fresnel", a.fresnel, b.fresnel)
      .field("secondary kr", a.kr, b.kr)
      .field("secondary kt", a.kt, b.kt);
}

void compare_light(FieldWalk& w, size_t i, const LightRecord& a, const LightRecord& b) {
  const std::string l = "light " + std::to_string(i) + " ";
  w.field(l + "light", a.light, b.light)
      .field(l + "direction", a.direction, b.direction)
      .field(l + "distance", a.distance, b.distance)
      .field(l + "spot", a.spot, b.spot)
      .field(l + "blockers", static_cast<uint64_t>(a.blockers.size()),
             static_cast<uint64_t>(b.blockers.size()))
      .field(l + "transmittance", a.transmittance, b.transmittance)
      .field(l + "arriving", a.arriving, b.arriving)
      .field(l + "N.L", a.n_dot_l, b.n_dot_l)
      .field(l + "cos alpha", a.cos_alpha, b.cos_alpha)
      .field(l + "diffuse", a.diffuse, b.diffuse)
      .field(l + "specular", a.specular, b.specular);
}

// The fields in the order the tracer fills them in: where the ray starts, what it hits, how it
// splits, the light at the hit, and what it returns; the traversal's counts last.
std::optional<RayDifference> compare_rays(const RayNode& a, const RayNode& b) {
  FieldWalk w;
  w.field("kind", a.start.kind, b.start.kind)
      .field("parent", a.start.parent, b.start.parent)
      .field("generation", a.start.generation, b.start.generation)
      .field("origin", a.start.ray.origin, b.start.ray.origin)
      .field("direction", a.start.ray.direction, b.start.ray.direction)
      .field("t_max", a.start.t_max, b.start.t_max)
      .field("depth limit", a.result.depth_limit, b.result.depth_limit)
      .field("weight cut", a.result.weight_cut, b.result.weight_cut)
      .field("hit", a.result.hit, b.result.hit)
      .field("surface", a.surface.has_value(), b.surface.has_value());
  if (a.surface && b.surface) compare_surface(w, *a.surface, *b.surface);
  w.field("secondary", a.secondary.has_value(), b.secondary.has_value());
  if (a.secondary && b.secondary) compare_secondary(w, *a.secondary, *b.secondary);
  w.field("lights", static_cast<uint64_t>(a.lights.size()), static_cast<uint64_t>(b.lights.size()));
  for (size_t i = 0; i < std::min(a.lights.size(), b.lights.size()); ++i)
    compare_light(w, i, a.lights[i], b.lights[i]);
  w.field("local", a.result.local, b.result.local)
      .field("reflected Kr*Ir", a.result.reflected, b.result.reflected)
      .field("transmitted Kt*It", a.result.transmitted, b.result.transmitted)
      .field("attenuation", a.result.attenuation, b.result.attenuation)
      .field("colour", a.result.color, b.result.color)
      .field("children", static_cast<uint64_t>(a.children.size()),
             static_cast<uint64_t>(b.children.size()));
  return w.take();
}

// How the accelerator found the hit, not what was hit: two accelerators (or sphere orders) give
// the same rays by different amounts of work, so these are compared apart from the physics.
std::optional<RayDifference> compare_traversal(const RayNode& a, const RayNode& b) {
  FieldWalk w;
  w.field("spheres tested", static_cast<uint64_t>(a.spheres_tested.size()),
          static_cast<uint64_t>(b.spheres_tested.size()))
      .field("triangles tested", a.triangles_tested, b.triangles_tested);
  return w.take();
}

// The first ray (sample by sample, id by id) where `compare` finds a difference.
template <class Compare>
std::optional<RayDifference> first_difference(const PixelTree& first, const PixelTree& second,
                                              Compare compare) {
  const size_t samples = std::min(first.samples.size(), second.samples.size());
  for (size_t s = 0; s < samples; ++s) {
    const auto& a = first.samples[s].rays;
    const auto& b = second.samples[s].rays;
    for (size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
      if (auto r = compare(a[i], b[i])) {
        r->ray = NodeRef{static_cast<int>(s), static_cast<int>(i)};
        return r;
      }
    }
  }
  return std::nullopt;
}

// "  LABEL   VALUE" lines for the two trees, the labels padded to one width.
std::string two_values(const std::string& second_label, const std::string& second,
                       const std::string& first_label, const std::string& first) {
  const size_t width = std::max(second_label.size(), first_label.size()) + 1;
  return "\n    " + second_label + std::string(width - second_label.size(), ' ') + second +
         "\n    " + first_label + std::string(width - first_label.size(), ' ') + first;
}

}  // namespace

TreeDifference compare_pixels(const PixelTree& first, const PixelTree& second) {
  TreeDifference d;
  const size_t samples = std::min(first.samples.size(), second.samples.size());
  if (first.samples.size() != second.samples.size()) {
    d.note = "samples: " + std::to_string(second.samples.size()) + " against " +
             std::to_string(first.samples.size());
  }
  for (size_t s = 0; s < samples && d.note.empty(); ++s) {
    const size_t a = first.samples[s].rays.size(), b = second.samples[s].rays.size();
    if (a != b) {
      d.note = "rays" + std::string(samples > 1 ? " of sample " + std::to_string(s) : "") + ": " +
               std::to_string(b) + " against " + std::to_string(a);
    }
  }
  d.first = first_difference(first, second, compare_rays);
  if (!d.first) d.traversal = first_difference(first, second, compare_traversal);
  return d;
}

std::string describe_difference(const TreeDifference& d, const std::string& label,
                                const std::string& first_label) {
  std::string out;
  if (d.first) {
    const RayDifference& r = *d.first;
    out = "  first differing ray " + std::to_string(r.ray.id) + " (sample " +
          std::to_string(r.ray.sample) + "): " + r.field +
          two_values(label, r.second, first_label, r.first);
  } else if (d.note.empty()) {
    out = "  the trees agree, ray by ray";
  } else {
    out = "  no ray present in both differs";
  }
  if (!d.note.empty()) out += "\n  " + d.note + " (" + label + " against " + first_label + ")";
  if (d.traversal) {
    const RayDifference& r = *d.traversal;
    out += "\n  the same rays found by other work: ray " + std::to_string(r.ray.id) + " (sample " +
           std::to_string(r.ray.sample) + "), " + r.field +
           two_values(label, r.second, first_label, r.first);
  }
  return out;
}

std::vector<std::string> option_differences(const TreeFile& first, const TreeFile& second) {
  std::vector<std::string> out;
  const auto differ = [&](const std::string& name, const std::string& a, const std::string& b) {
    if (a != b) out.push_back(name + ": " + b + " against " + a);
  };
  const RenderOptions& a = first.options;
  const RenderOptions& b = second.options;
  differ("stage", stage_name(a.stage), stage_name(b.stage));
  differ("depth", std::to_string(a.depth), std::to_string(b.depth));
  differ("min weight", show(a.min_weight), show(b.min_weight));
  differ("transparency", name_in(kTransparencyNames, a.transparency),
         name_in(kTransparencyNames, b.transparency));
  differ("shadows", show(a.shadows), show(b.shadows));
  differ("anti-aliasing", show(a.antialias), show(b.antialias));
  differ("texture filter", name_in(kTextureFilterNames, a.texture_filter),
         name_in(kTextureFilterNames, b.texture_filter));
  differ("accelerator", first.accel, second.accel);
  differ("sphere order", sphere_order_name(a.sphere_tree_nearest_first),
         sphere_order_name(b.sphere_tree_nearest_first));
  return out;
}

Comparison match_comparison(const TreeFile& first, const PixelTree& shown, TreeFile second,
                            const std::string& label) {
  if (second.camera.width != first.camera.width || second.camera.height != first.camera.height) {
    throw InputError(
        second.path, "/image",
        "the image size of " + first.path + " (" + std::to_string(first.camera.width) + "x" +
            std::to_string(first.camera.height) + "), to compare one pixel",
        std::to_string(second.camera.width) + "x" + std::to_string(second.camera.height));
  }
  Comparison c;
  c.label = label;
  c.x = shown.x;
  c.y = shown.y;
  c.pixel_index = -1;
  for (size_t i = 0; i < second.pixels.size() && c.pixel_index < 0; ++i) {
    if (second.pixels[i].x == shown.x && second.pixels[i].y == shown.y)
      c.pixel_index = static_cast<int>(i);
  }
  if (c.pixel_index < 0) {
    throw InputError(second.path, "/pixels",
                     "pixel " + std::to_string(shown.x) + "," + std::to_string(shown.y) +
                         " (the pixel shown from " + first.path + ")",
                     "no such pixel (the first is " + std::to_string(second.pixels.front().x) +
                         "," + std::to_string(second.pixels.front().y) + ")");
  }
  c.options = option_differences(first, second);
  c.tree = std::move(second);
  c.difference = compare_pixels(shown, c.pixel());
  return c;
}

}  // namespace raystep::inspect
