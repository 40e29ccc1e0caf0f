#include "drawing.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "geometry/triangle_world.hpp"

namespace raystep::inspect {

Style style_of(RayKind k) {
  switch (k) {
    case RayKind::primary:
      return Style::primary;
    case RayKind::reflected:
      return Style::reflected;
    case RayKind::refracted:
      return Style::refracted;
    case RayKind::shadow:
      return Style::shadow;
  }
  return Style::primary;
}

Color palette::style(Style s) {
  switch (s) {
    case Style::primary:
      return {1.00, 0.80, 0.10};  // gold
    case Style::reflected:
      return {0.20, 0.60, 1.00};  // sky blue
    case Style::refracted:
      return {0.15, 0.90, 0.35};  // green
    case Style::shadow:
      return {0.75, 0.45, 1.00};  // violet: a feeler that reached its light
    case Style::blocked:
      return {1.00, 0.15, 0.15};  // red: up to the blocker
  }
  return {1, 1, 1};
}

namespace {

bool finite(const Vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

Vec3 unit_or(const Vec3& v, const Vec3& fallback) {
  const double l = glm::length(v);
  return l > 0 && std::isfinite(l) ? v / l : fallback;
}

const LightRecord* light_of_feeler(const Sample& s, const RayNode& feeler) {
  if (feeler.start.parent < 0) return nullptr;
  for (const LightRecord& l : s.rays[feeler.start.parent].lights) {
    if (l.feeler == feeler.id) return &l;
  }
  return nullptr;
}

// printf writes a tiny negative number as "-0.000": the sign of a value too small to show says
// nothing, so a number that prints as zero is printed without it ("% .3f" keeps its column).
std::string f(double x, const char* format = "%.4g") {
  char b[48];
  std::snprintf(b, sizeof b, format, x);
  std::string s = b;
  if (s.size() > 1 && s[0] == '-' && s.find_first_not_of("-0.") == std::string::npos) {
    if (format[1] == ' ')
      s[0] = ' ';
    else
      s.erase(0, 1);
  }
  return s;
}
std::string f3(const Vec3& v) {
  return "(" + f(v.x, "%.3f") + ", " + f(v.y, "%.3f") + ", " + f(v.z, "%.3f") + ")";
}

std::string object_name(const TreeFile& t, uint32_t object) {
  return object < t.objects.size() ? "\"" + t.objects[object].name + "\""
                                   : "object " + std::to_string(object);
}

std::string object_of_triangle(const TreeFile& t, uint32_t triangle) {
  for (const auto& o : t.objects) {
    if (triangle >= o.first_triangle && triangle < o.first_triangle + o.triangle_count)
      return "\"" + o.name + "\"";
  }
  return "?";
}

}  // namespace

std::vector<double> blocker_distances(const Ray& feeler, const std::vector<uint32_t>& blockers,
                                      const Scene& scene) {
  std::vector<double> out;
  for (uint32_t b : blockers) {
    if (b >= scene.triangles.size()) continue;
    const Vec3 A = scene.vertex(b, 0), B = scene.vertex(b, 1), C = scene.vertex(b, 2);
    if (auto h = intersect_triangle_world(feeler, A, B, C)) {
      out.push_back(h->t);
    } else {
      // Rounding at an edge: where the ray passes nearest the triangle's centre.
      out.push_back(std::max(0.0, glm::dot((A + B + C) / 3.0 - feeler.origin, feeler.direction)));
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

Lengths lengths_for(const PixelTree& pixel, const Scene& scene) {
  double longest = 0;
  for (const Sample& s : pixel.samples) {
    for (const RayNode& n : s.rays) {
      if (n.surface && std::isfinite(n.surface->t)) longest = std::max(longest, n.surface->t);
    }
  }
  if (longest <= 0) {
    // Nothing hit: a third of the scene's size.
    Vec3 lo(std::numeric_limits<double>::max()), hi(-std::numeric_limits<double>::max());
    for (const Vertex& v : scene.vertices) {
      lo = glm::min(lo, v.position);
      hi = glm::max(hi, v.position);
    }
    longest = scene.vertices.empty() ? 1.0 : std::max(1e-3, glm::length(hi - lo) / 3.0);
  }
  Lengths l;
  l.miss = longest;
  l.stub = 0.08 * longest;
  return l;
}

Drawing draw_pixel(const PixelTree& pixel, const Scene& scene, const Filter& filter,
                   const Lengths& lengths) {
  Drawing d;
  for (int si = 0; si < static_cast<int>(pixel.samples.size()); ++si) {
    const Sample& s = pixel.samples[si];
    for (const RayNode& n : s.rays) {
      if (!filter.passes(si, n)) continue;
      const NodeRef ref{si, n.id};
      const Ray& ray = n.start.ray;
      if (!finite(ray.origin) || !finite(ray.direction)) continue;
      const Vec3 dir = unit_or(ray.direction, Vec3(0, 0, 1));
      Segment seg;
      seg.node = ref;
      seg.style = style_of(n.start.kind);
      seg.a = ray.origin;
      if (n.start.kind == RayKind::shadow) {
        const double t_max = std::isfinite(n.start.t_max) ? n.start.t_max : lengths.miss;
        const LightRecord* light = light_of_feeler(s, n);
        std::vector<double> ts;
        if (light && !light->blockers.empty())
          ts = blocker_distances(Ray{ray.origin, dir}, light->blockers, scene);
        if (n.result.hit || !ts.empty()) {
          const double first = ts.empty() ? t_max : std::min(ts.front(), t_max);
          seg.style = Style::blocked;
          seg.b = ray.origin + first * dir;
          d.segments.push_back(seg);
          for (size_t k = 0; k < ts.size(); ++k) {
            d.blockers.push_back(
                {ref, ray.origin + std::min(ts[k], t_max) * dir, light->blockers[k]});
          }
          // Light got through transparent blockers: the rest of the way to the light.
          const Color through = light ? light->transmittance : Color(0.0);
          if (std::max({through.r, through.g, through.b}) > 0 && first < t_max) {
            Segment rest = seg;
            rest.style = Style::shadow;
            rest.a = seg.b;
            rest.b = ray.origin + t_max * dir;
            d.segments.push_back(rest);
          }
        } else {
          seg.b = ray.origin + t_max * dir;
          d.segments.push_back(seg);
        }
        continue;
      }
      if (n.result.depth_limit || n.result.weight_cut) {
        seg.b = ray.origin + lengths.stub * dir;
        seg.stub = true;
      } else if (n.surface && finite(n.surface->point)) {
        seg.b = n.surface->point;
        HitPoint h;
        h.node = ref;
        h.point = n.surface->point;
        h.normal = unit_or(n.surface->shading_normal, Vec3(0, 1, 0));
        d.hits.push_back(h);
      } else {
        seg.b = ray.origin + lengths.miss * dir;
        seg.open = true;
      }
      d.segments.push_back(seg);
    }
  }
  return d;
}

double distance_to_segment(double x, double y, double x0, double y0, double x1, double y1) {
  const double dx = x1 - x0, dy = y1 - y0;
  const double len2 = dx * dx + dy * dy;
  double t = len2 > 0 ? ((x - x0) * dx + (y - y0) * dy) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  const double px = x0 + t * dx - x, py = y0 + t * dy - y;
  return std::sqrt(px * px + py * py);
}

std::optional<NodeRef> pick_on_screen(const std::vector<OnScreen>& items, double x, double y,
                                      double tolerance) {
  const auto at = pick_index_on_screen(items, x, y, tolerance);
  if (!at) return std::nullopt;
  return items[*at].node;
}

std::optional<size_t> pick_index_on_screen(const std::vector<OnScreen>& items, double x, double y,
                                           double tolerance) {
  constexpr double kPointBonus = 3.0;  // a hit point within 3 px of a segment's end wins
  std::optional<size_t> best;
  double best_score = std::numeric_limits<double>::max(), best_depth = 0;
  for (size_t i = 0; i < items.size(); ++i) {
    const OnScreen& item = items[i];
    const double dist = item.point ? std::hypot(item.x0 - x, item.y0 - y)
                                   : distance_to_segment(x, y, item.x0, item.y0, item.x1, item.y1);
    if (dist > tolerance) continue;
    const double score = item.point ? dist - kPointBonus : dist;
    if (score < best_score - 1e-9 ||
        (std::abs(score - best_score) <= 1e-9 && item.depth < best_depth)) {
      best = i;
      best_score = score;
      best_depth = item.depth;
    }
  }
  return best;
}

std::string describe_node(const TreeFile& tree, const PixelTree& pixel, const NodeRef& ref) {
  if (ref.sample < 0 || ref.sample >= static_cast<int>(pixel.samples.size())) return "";
  const Sample& s = pixel.samples[ref.sample];
  if (ref.id < 0 || ref.id >= static_cast<int>(s.rays.size())) return "";
  const RayNode& n = s.rays[ref.id];
  std::string out;
  out += "ray " + std::to_string(n.id);
  if (pixel.samples.size() > 1) out += " of sample " + std::to_string(ref.sample);
  out += ": " + std::string(ray_kind_name(n.start.kind)) + ", generation " +
         std::to_string(n.start.generation);
  if (n.start.parent >= 0) out += ", parent " + std::to_string(n.start.parent);
  if (!n.children.empty()) {
    out += ", children";
    for (int c : n.children) out += " " + std::to_string(c);
  }
  out += "\n  origin    " + f3(n.start.ray.origin) + "\n  direction " + f3(n.start.ray.direction) +
         "\n";

  if (n.start.kind == RayKind::shadow) {
    const LightRecord* l = light_of_feeler(s, n);
    out += "  shadow feeler towards light " + (l ? std::to_string(l->light) : std::string("?"));
    if (l && l->light < static_cast<int>(tree.lights.size()))
      out += std::string(" (") + light_type_name(tree.lights[l->light].type) + ")";
    out += ", distance " + f(n.start.t_max) + "\n";
    if (l) {
      if (l->blockers.empty()) {
        out += "  unblocked: the light arrives\n";
      } else {
        out += "  blocked by " + std::to_string(l->blockers.size()) + " triangle(s):";
        for (size_t k = 0; k < l->blockers.size() && k < 6; ++k) {
          out +=
              " " + std::to_string(l->blockers[k]) + " " + object_of_triangle(tree, l->blockers[k]);
        }
        if (l->blockers.size() > 6) out += " ...";
        out += "\n";
      }
      out += "  transmittance " + f3(l->transmittance) + "\n";
    }
  } else if (n.result.depth_limit) {
    out += "  not traced: generation " + std::to_string(n.start.generation) + " reached --depth " +
           std::to_string(tree.options.depth) + "; returns the ambient light Ia\n";
  } else if (n.result.weight_cut) {
    out += "  not traced: its weight " + f(n.start.weight, "%.3g") +
           " is below --min-weight; returns the ambient light Ia\n";
  } else if (!n.surface) {
    out += "  missed everything: the background colour\n";
  } else {
    const SurfaceRecord& h = *n.surface;
    out += "  hit " + object_name(tree, h.object) + ", triangle " + std::to_string(h.triangle) +
           ", material ";
    out += h.material < tree.materials.size() ? "\"" + tree.materials[h.material].name + "\""
                                              : std::to_string(h.material);
    out += ", t " + f(h.t) + "\n";
    out += "  point " + f3(h.point) + (h.front_face ? ", front face" : ", back face") + ", media " +
           f(h.index_incident, "%.3g") + " -> " + f(h.index_beyond, "%.3g") + "\n";
    out +=
        "  shading normal " + f3(h.shading_normal) + "  geometric " + f3(h.geometric_normal) + "\n";
    out += "  barycentric (" + f(h.u, "%.3f") + ", " + f(h.v, "%.3f") + ")  uv (" +
           f(h.uv.x, "%.3f") + ", " + f(h.uv.y, "%.3f") + ")";
    if (h.texel)
      out += "  texel (" + std::to_string(h.texel->first) + ", " + std::to_string(h.texel->second) +
             ")";
    out += "  surface colour " + f3(h.color) + "\n";
  }
  if (n.secondary) {
    const SecondaryRecord& r = *n.secondary;
    out += "  coefficients: part " + f(r.part, "%.3f") + "  Kr " + f(r.kr, "%.4f") + "  Kt " +
           f(r.kt, "%.4f");
    out += "  Fresnel " + (r.fresnel ? f(*r.fresnel, "%.4f") : std::string("-"));
    if (r.total_internal_reflection) out += "  total internal reflection";
    if (r.metal) out += "  metal";
    out += "\n";
  }
  for (const LightRecord& l : n.lights) {
    out += "  light " + std::to_string(l.light);
    if (l.feeler >= 0) out += " (feeler " + std::to_string(l.feeler) + ")";
    out += ": N.L " + f(l.n_dot_l, "%.3f") + "  cos a " + f(l.cos_alpha, "%.3f") + "  spot " +
           f(l.spot, "%.3f") + "  transmittance " + f(l.transmittance.r, "%.3f") + "\n";
    out += "     arriving " + f3(l.arriving) + "  diffuse " + f3(l.diffuse) + "  specular " +
           f3(l.specular) + "\n";
  }
  if (n.start.kind != RayKind::shadow) {
    const RayResult& r = n.result;
    out += "  contributions: local " + f3(r.local) + " (ambient " + f3(r.ambient) + ")\n";
    out += "     reflected Kr*Ir " + f3(r.reflected) + "  transmitted Kt*It " + f3(r.transmitted) +
           "  attenuation " + f(r.attenuation, "%.4f") + "\n";
  }
  out += "  colour " + f3(n.result.color);
  if (n.start.kind != RayKind::shadow && n.surface)
    out += " = attenuation x (local + reflected + transmitted)";
  out += "\n";
  size_t hit_spheres = 0;
  for (const auto& t : n.spheres_tested) hit_spheres += t.second ? 1 : 0;
  if (tree.spheres.empty()) {
    out += "  tested " + std::to_string(n.triangles_tested) + " triangles (accel " + tree.accel +
           ", no sphere tree)\n";
  } else {
    out += "  tested " + std::to_string(n.spheres_tested.size()) + " spheres (" +
           std::to_string(hit_spheres) + " hit), " + std::to_string(n.triangles_tested) +
           " triangles\n";
  }
  if (ref.id < static_cast<int>(s.frames.size())) {
    const auto& m = s.frames[ref.id];
    out += "  frame M: ";
    for (int r = 0; r < 3; ++r) {
      out += (r ? " | " : "");
      for (int c = 0; c < 4; ++c) out += f(m[r * 4 + c], "% .3f") + (c < 3 ? " " : "");
    }
    out += "\n";
  }
  return out;
}

std::string describe_pixel(const TreeFile& tree, const PixelTree& pixel, const Filter& filter) {
  std::string out = "pixel " + std::to_string(pixel.x) + "," + std::to_string(pixel.y) + " of " +
                    tree.scene + (pixel.traced_here ? " (traced here)" : "") + "\n";
  out += "value " + f3(pixel.value) + "   stage " + std::string(stage_name(tree.options.stage)) +
         ", depth " + std::to_string(tree.options.depth) + ", accel " + tree.accel +
         (tree.options.antialias ? ", --aa" : "") + "\n";
  constexpr int kMaxLines = 26;
  int lines = 0, hidden = 0;
  for (size_t si = 0; si < pixel.samples.size(); ++si) {
    const Sample& s = pixel.samples[si];
    if (filter.sample >= 0 && filter.sample != static_cast<int>(si)) continue;
    if (pixel.samples.size() > 1) {
      if (lines >= kMaxLines) {
        hidden += static_cast<int>(s.rays.size());
        continue;
      }
      ++lines;
      out += "sample " + std::to_string(si) + " at (" + f(s.point.x, "%.2f") + ", " +
             f(s.point.y, "%.2f") + "): " + std::to_string(s.rays.size()) + " rays\n";
    }
    // Depth-first, children in the order cast: the recursion as it ran.
    std::vector<std::pair<int, int>> stack{{0, 0}};
    while (!stack.empty()) {
      const auto [id, depth] = stack.back();
      stack.pop_back();
      const RayNode& n = s.rays[id];
      for (auto it = n.children.rbegin(); it != n.children.rend(); ++it)
        stack.emplace_back(*it, depth + 1);
      if (!filter.passes(static_cast<int>(si), n)) continue;
      if (lines >= kMaxLines) {
        ++hidden;
        continue;
      }
      ++lines;
      char head[64];
      std::snprintf(head, sizeof head, "%*s#%-3d %-9s ", 2 * depth, "", n.id,
                    ray_kind_name(n.start.kind));
      out += head;
      if (n.start.kind == RayKind::shadow) {
        out += n.result.hit ? "blocked  " : "reaches  ";
        out += "T " + f(n.result.color.r, "%.2f");
      } else if (n.result.depth_limit) {
        out += "depth limit";
      } else if (n.result.weight_cut) {
        out += "weight cut";
      } else if (n.surface) {
        out += "hit " + object_name(tree, n.surface->object);
      } else {
        out += "miss";
      }
      if (n.start.kind != RayKind::shadow) out += "  " + f3(n.result.color);
      out += "\n";
    }
  }
  if (hidden > 0) out += "... " + std::to_string(hidden) + " more rays (filter with g, k, a)\n";
  return out;
}

}  // namespace raystep::inspect
