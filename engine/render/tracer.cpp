#include "render/tracer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "accel/triangle_tester.hpp"
#include "optics/dispersion.hpp"
#include "plugins/plug_ins.hpp"
#include "render/interface.hpp"
#include "shading/lights.hpp"
#include "shading/surface_normal.hpp"
#include "shading/vertex_color.hpp"
#include "shading/whitted.hpp"
#include "shadows/feeler.hpp"

namespace raystep {

namespace {
constexpr double kInfinity = std::numeric_limits<double>::infinity();

// Lesson 3, the offset rule: a new ray starts a little off the surface, on the side it leaves
// into, instead of skipping "near" hits (which would also skip real hits in thin gaps). The
// distance grows with the coordinates, because the rounding error of a hit point does.
double offset_distance(const Vec3& p) {
  const double size = std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)});
  return Tracer::kOffsetScale * (1.0 + size);
}

// How many texture-coordinate units one world unit spans on this triangle (for footprints).
// Whether a surface passes light on in this transparency model (lesson 4): only then can a
// ray cross it into another medium.
bool transmits(TransparencyModel model, const Material& m) {
  return model == TransparencyModel::simple ? m.kt > 0.0 : m.part() > 0.0;
}

// An object's index for a ray of one wavelength (0: white light, the index at 587.56 nm);
// the surrounding space (no object) is 1 at every wavelength.
double index_of(const Object* o, double wavelength_nm) {
  if (!o) return 1.0;
  return wavelength_nm > 0.0 ? o->index_at(wavelength_nm) : o->refraction_index;
}

bool dispersive(const Object* o) { return o && o->dispersion.dispersive(); }

// face: the triangle's scene.face_normal, which the caller has at hand.
double uv_per_length(const Scene& scene, uint32_t tri, const Vec3& face) {
  const auto& t = scene.triangles[tri];
  const Vec2 a = scene.vertices[t.v[0]].uv, b = scene.vertices[t.v[1]].uv,
             c = scene.vertices[t.v[2]].uv;
  const double uv_area = std::abs((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x));
  const double area = glm::length(face);
  return area > 0.0 ? std::sqrt(uv_area / area) : 0.0;
}
}  // namespace

RayCounts& RayCounts::operator+=(const RayCounts& o) {
  for (size_t i = 0; i < by_kind.size(); ++i) by_kind[i] += o.by_kind[i];
  traversal.nodes += o.traversal.nodes;
  traversal.triangles += o.traversal.triangles;
  return *this;
}

Tracer::Tracer(const Scene& scene, const Accelerator& accel, const RenderOptions& options,
               const TextureSampler& textures)
    : scene_(scene),
      accel_(accel),
      options_(options),
      textures_(textures),
      test_(triangle_test_for(options.stage)),
      pixel_angle_(scene.camera.screen_width / scene.camera.width / scene.camera.screen_distance),
      object_volumes_(object_volumes(scene)) {}

TriangleTest Tracer::triangle_test_for(Stage stage) {
  if (stage == Stage::primary) return TriangleTest::world;
  return plugged::triangle_in_frame_plugged() ? TriangleTest::student : TriangleTest::frame;
}

SamplePoints Tracer::sample_points(int x, int y, bool antialias) {
  SamplePoints s = plugged::image_points(x, y, antialias);
  s.count = std::clamp(s.count, 1, 4);  // a student's function may return any count
  return s;
}

Color Tracer::combine(const Color* colors, int count) {
  if (count == 1) return colors[0];
  Color sum(0.0);
  for (int i = 0; i < count; ++i) sum += colors[i];
  return sum / double(count);
}

Color Tracer::pixel(int x, int y, RayCounts& counts, RayObserver* observer) const {
  const SamplePoints s = sample_points(x, y, options_.antialias);
  std::array<Color, 4> colors;
  for (int i = 0; i < s.count; ++i)
    colors[i] = sample(s.points[i].x, s.points[i].y, counts, observer);
  return combine(colors.data(), s.count);
}

Color Tracer::sample(double px, double py, RayCounts& counts, RayObserver* observer) const {
  const Ray r = plugged::primary_ray(scene_.camera, px, py);
  RayState s;
  s.frame = plugged::from_ray(r.origin, r.direction);  // M(0): world -> the primary ray's frame
  s.pixel = {px, py};
  Context ctx{counts, observer};
  return trace(s, ctx);
}

Tracer::RayState Tracer::child(const RayState& parent, RayKind kind, const Vec3& origin_in_frame,
                               const Vec3& direction_in_frame, const MediumStack& media, double t,
                               double weight) const {
  RayState c;
  c.kind = kind;
  c.generation = parent.generation + 1;
  // Lesson 2: L(i+1) is built in the current frame; M(i+1) = L(i+1) M(i). No inversion.
  c.frame = plugged::child_frame(parent.frame, origin_in_frame, direction_in_frame);
  c.media = media;
  c.distance = parent.distance + t;
  c.weight = weight;
  c.wavelength = parent.wavelength;  // a wavelength, once split off, stays with its rays
  c.spectral_weight = parent.spectral_weight;
  c.pixel = parent.pixel;
  return c;
}

Color Tracer::trace(const RayState& ray, Context& ctx) const {
  // The world ray is read off the frame: its origin and its third row (lesson 2).
  const Ray world{ray.frame.world_origin(), glm::normalize(ray.frame.world_direction())};
  int id = -1;
  if (ctx.observer) {
    id = ctx.observer->begin_ray({ray.kind, ray.parent, ray.generation, world, ray.frame, kInfinity,
                                  ray.pixel, ray.weight, ray.wavelength, ray.spectral_weight});
  }
  RayResult result;
  auto finish = [&](const Color& c) {
    result.color = c;
    if (ctx.observer) ctx.observer->end_ray(id, result);
    return c;
  };

  // Step 1: at the depth limit, the "average brightness": the ambient light Ia.
  if (plugged::beyond_depth_limit(ray.generation, options_.depth)) {
    result.depth_limit = true;
    return finish(scene_.ambient);
  }
  // Adaptive depth control: a ray that can add less than min_weight to its pixel stops here
  // too, with the same answer as the depth limit (Hall and Greenberg; lesson 3).
  if (ray.weight < options_.min_weight) {
    result.weight_cut = true;
    return finish(scene_.ambient);
  }
  ++ctx.counts.by_kind[static_cast<size_t>(ray.kind)];

  // Step 2: the nearest hit.
  const RayQuery query{world, ray.frame, kInfinity};
  std::optional<Hit> hit = accel_.nearest(query, ctx.counts.traversal, ctx.observer);
  if (!hit) {
    // A ray that leaves through an open mesh travels forever through its medium.
    const bool absorbing = !ray.media.empty() && scene_.objects[ray.media.top()].attenuation > 0.0;
    result.attenuation = absorbing ? 0.0 : 1.0;
    return finish(scene_.background * result.attenuation);
  }
  // Every accelerator finds the triangle; the stage's own test gives the distance and the
  // barycentric coordinates, so the image does not depend on which accelerator searched
  // (a search that already used the stage's test, like brute force, needs no second one).
  if (accel_.triangle_test() != test_) {
    const TriangleTester test(query, test_);
    if (auto h = test(scene_.vertex(hit->triangle, 0), scene_.vertex(hit->triangle, 1),
                      scene_.vertex(hit->triangle, 2))) {
      hit->t = h->t;
      hit->u = h->u;
      hit->v = h->v;
    }
  }
  result.hit = true;

  // The face normal (not normalised) is computed once per hit: it reads the three corners,
  // often not in the cache, and the front test, the outward normal and the texture footprint
  // all need it.
  const Vec3 nearest_face = scene_.face_normal(hit->triangle);
  // Lesson 4, objects that touch: the faces of other objects on this same surface are crossed
  // with it, as one interface (render/interface.hpp). Only where the stack can change: a surface
  // that passes light on, or one the ray leaves; an opaque front face just reflects.
  const FaceCrossing nearest{hit->triangle,
                             scene_.triangles[hit->triangle].object,
                             glm::dot(world.direction, nearest_face) < 0.0,
                             hit->t,
                             hit->u,
                             hit->v};
  InterfaceFaces faces;
  faces.faces[0] = nearest;
  faces.count = 1;
  const Material& nearest_material = scene_.materials[scene_.triangles[nearest.triangle].material];
  if (at_least(options_.stage, Stage::refraction) &&
      (!nearest.front || transmits(options_.transparency, nearest_material))) {
    faces = faces_at_interface(scene_, accel_, test_, query, nearest,
                               offset_distance(world.at(hit->t)), ctx.counts.traversal);
  }
  const FaceCrossing& shown = shown_face(faces);
  const Triangle& tri = scene_.triangles[shown.triangle];
  const Material& m = scene_.materials[tri.material];
  const double t = shown.t;
  const Vec3 point = world.at(t);
  const Vec3 shown_face_normal =
      shown.triangle == hit->triangle ? nearest_face : scene_.face_normal(shown.triangle);
  const Vec3 outward = glm::normalize(shown_face_normal);
  const bool front = shown.front;
  const Vec3 facing = front ? outward : -outward;  // geometric normal on the incident side
  const bool smooth = at_least(options_.stage, Stage::shading) && m.smooth;
  Vec3 normal = smooth ? interpolated_normal(scene_, shown.triangle, shown.u, shown.v) : outward;
  if (!front) normal = -normal;

  // The surface colour C: the material's, or its texture's from stage shading on.
  Color c = m.color;
  SurfaceRecord surface;
  if (at_least(options_.stage, Stage::shading) && m.texture >= 0) {
    surface.uv = interpolated_uv(scene_, shown.triangle, shown.u, shown.v);
    const double cos_view = std::max(0.05, std::abs(glm::dot(world.direction, outward)));
    const double footprint = pixel_angle_ * (ray.distance + t) / cos_view *
                             uv_per_length(scene_, shown.triangle, shown_face_normal);
    c = textures_.sample(m.texture, surface.uv, footprint);
    if (textures_.filter() == TextureFilter::nearest)
      surface.texel = textures_.nearest_texel(m.texture, surface.uv);
  }
  // A mesh file's colours per vertex multiply C, at every stage (shading/vertex_color.hpp).
  if (!scene_.vertex_colors.empty())
    c *= interpolated_vertex_color(scene_, shown.triangle, shown.u, shown.v);

  // The media on either side (lesson 4): the ray travelled in the innermost of `before`, and
  // goes on in the innermost of `beyond`.
  const MediumStack before = media_before(ray.media, faces);
  const MediumStack beyond = media_beyond(before, faces, object_volumes_);
  const Object* medium = before.empty() ? nullptr : &scene_.objects[before.top()];
  const double delta = medium ? medium->attenuation : 0.0;
  const Object* entered = beyond.empty() ? nullptr : &scene_.objects[beyond.top()];
  const double n1 = index_of(medium, ray.wavelength);
  const double n2 = index_of(entered, ray.wavelength);

  if (ctx.observer) {
    surface.t = t;
    surface.point = point;
    surface.triangle = shown.triangle;
    surface.object = tri.object;
    surface.material = tri.material;
    surface.u = shown.u;
    surface.v = shown.v;
    surface.geometric_normal = outward;
    surface.shading_normal = normal;
    surface.front_face = front;
    surface.color = c;
    surface.index_incident = n1;
    surface.index_beyond = n2;
    for (const FaceCrossing& f : faces) surface.crossed.push_back({f.triangle, f.object, f.front});
    ctx.observer->surface(id, surface);
  }

  // Lessons 1 and 2: the unlit colour of the surface.
  if (!at_least(options_.stage, Stage::reflection)) {
    result.local = c;
    return finish(c);
  }

  // From here on everything is computed in this ray's frame: the hit is at (0, 0, t) and the
  // incident direction is +Z.
  result.attenuation = plugged::attenuation(delta, t);
  const Vec3 hit_in_frame{0.0, 0.0, t};
  const Vec3 n_frame = ray.frame.apply_vector(normal);
  const Vec3 facing_frame = ray.frame.apply_vector(facing);
  const double lift = offset_distance(point);

  // Steps 3 and 4: which secondary rays, with which weights.
  SecondaryRays sec;
  if (options_.stage == Stage::reflection) {
    sec.kr = m.kr;  // lesson 3 knows only mirrors: the triangle's own Kr
    sec.reflected = plugged::reflected_in_frame(n_frame);
  } else {
    sec = secondary_rays_in_frame(options_.transparency, m, n_frame, n1, n2);
  }
  if (ctx.observer) {
    ctx.observer->secondary(
        id, {sec.part, sec.kr, sec.kt, sec.fresnel, sec.total_internal_reflection, sec.metal});
  }
  if (sec.kr > 0.0) {
    RayState r = child(ray, RayKind::reflected, hit_in_frame + lift * facing_frame, sec.reflected,
                       before, t, ray.weight * result.attenuation * sec.kr);
    r.parent = id;
    result.reflected = sec.kr * trace(r, ctx);
  }
  const bool disperses = options_.transparency == TransparencyModel::refraction &&
                         ray.wavelength == 0.0 && (dispersive(medium) || dispersive(entered));
  if (sec.kt > 0.0 && sec.transmitted && !disperses) {
    RayState r = child(ray, RayKind::refracted, hit_in_frame - lift * facing_frame,
                       *sec.transmitted, beyond, t, ray.weight * result.attenuation * sec.kt);
    r.parent = id;
    result.transmitted = sec.kt * trace(r, ctx);
  } else if (sec.kt > 0.0 && sec.transmitted) {
    // Dispersion (optics/dispersion.hpp; lesson 4, going further): white light entering or
    // leaving a dispersive medium splits into wavelengths, each bent by its own n1 and n2 and
    // weighted by its share of each channel. Kt stays the split of the white ray (the index
    // at 587.56 nm): only the directions depend on the wavelength here; each wavelength's own
    // Fresnel splits come at the surfaces after this one.
    Color sum(0.0);
    for (const WavelengthSample& w : wavelength_samples()) {
      const auto bent = plugged::refract(Vec3(0.0, 0.0, 1.0), n_frame, index_of(medium, w.nm),
                                         index_of(entered, w.nm));
      if (!bent) continue;  // reflected whole at this wavelength: nothing of it passes here
      const double share = std::max({w.weight.r, w.weight.g, w.weight.b});
      RayState r = child(ray, RayKind::refracted, hit_in_frame - lift * facing_frame,
                         glm::normalize(bent->direction), beyond, t,
                         ray.weight * result.attenuation * sec.kt * share);
      r.parent = id;
      r.wavelength = w.nm;
      r.spectral_weight = w.weight;
      sum += w.weight * trace(r, ctx);
    }
    result.transmitted = sec.kt * sum;
  }

  // Step 5: the local terms.
  if (!at_least(options_.stage, Stage::shading)) {
    // Before lesson 5 there are no lights: the surface shows its own colour, in the share
    // that the secondary rays leave to it.
    result.local = c * std::max(0.0, 1.0 - sec.kr - sec.kt);
  } else {
    result.local = local_lighting(ray, hit_in_frame, hit_in_frame + lift * facing_frame, n_frame,
                                  facing_frame, point, m, c, id, ctx);
    result.ambient = ambient_term(m, c, scene_.ambient);
  }
  return finish(result.attenuation * (result.local + result.reflected + result.transmitted));
}

Color Tracer::local_lighting(const RayState& ray, const Vec3& hit, const Vec3& lifted,
                             const Vec3& n, const Vec3& facing, const Vec3& world_point,
                             const Material& m, const Color& c, int id, Context& ctx) const {
  Color sum = ambient_term(m, c, scene_.ambient);
  // The mirror direction of the view ray (Phong).
  const Vec3 mirror = plugged::reflected_in_frame(n);
  const bool feelers = at_least(options_.stage, Stage::shadows) && options_.shadows;
  for (size_t j = 0; j < scene_.lights.size(); ++j) {
    const Light& light = scene_.lights[j];
    // The light is seen from the surface point itself; only the feeler starts from the point
    // lifted off the surface, so the offset never changes a lit value.
    const Vec3 light_in_frame = ray.frame.apply_point(light.position);
    const Vec3 to = light_in_frame - hit;
    const double distance = glm::length(to);
    if (distance == 0.0) continue;
    const Vec3 l = to / distance;
    const Vec3 feeler = light_in_frame - lifted;
    LightRecord rec;
    rec.light = static_cast<int>(j);
    rec.distance = distance;
    // A light behind the geometric surface (or outside its cone) cannot reach the point: no
    // feeler. One that is behind the interpolated shading normal only does arrive; it is the
    // Lambert term's clamp, N.L <= 0 gives nothing (light_terms, lesson 5), that leaves it out.
    // The cone factor (an atan2) is asked for only when the light is in front, or when a ray
    // tree records it: behind the surface it changes nothing.
    const bool in_front = glm::dot(facing, l) > 0.0;
    if (in_front || ctx.observer) rec.spot = plugged::light_factor(light, world_point);
    const bool lit = in_front && rec.spot > 0.0;
    if (lit && feelers) {
      rec.transmittance = shadow_transmittance(plugged::child_frame(ray.frame, lifted, feeler),
                                               glm::length(feeler), ray, id, rec, ctx);
    }
    rec.arriving = lit ? light.intensity * rec.spot * rec.transmittance : Color(0.0);
    const LightTerms terms = plugged::light_terms(m, c, n, mirror, l, rec.arriving);
    sum += terms.diffuse + terms.specular;
    if (ctx.observer) {
      rec.direction = glm::normalize(light.position - world_point);
      rec.n_dot_l = terms.n_dot_l;
      rec.cos_alpha = terms.cos_alpha;
      rec.diffuse = terms.diffuse;
      rec.specular = terms.specular;
      ctx.observer->light(id, rec);
    }
  }
  return sum;
}

Color Tracer::shadow_transmittance(const Frame& feeler, double distance, const RayState& from,
                                   int parent, LightRecord& rec, Context& ctx) const {
  const Ray world{feeler.world_origin(), glm::normalize(feeler.world_direction())};
  ++ctx.counts.by_kind[static_cast<size_t>(RayKind::shadow)];
  int id = -1;
  if (ctx.observer) {
    id = ctx.observer->begin_ray(
        {RayKind::shadow, parent, from.generation + 1, world, feeler, distance, {}, from.weight});
  }
  rec.feeler = id;
  const RayQuery query{world, feeler, distance};
  // Without an observer nobody reads the blockers of a shadowed feeler: they are not listed.
  FeelerResult f = cast_feeler(scene_, accel_, options_.transparency, test_, query,
                               ctx.counts.traversal, ctx.observer, ctx.observer != nullptr);
  const double through = f.transmittance;
  rec.blockers = std::move(f.blockers);
  rec.absorption = std::move(f.absorption);
  if (ctx.observer) {
    RayResult r;
    r.color = Color(through);
    r.hit = !rec.blockers.empty();
    ctx.observer->end_ray(id, r);
  }
  return Color(through);
}

}  // namespace raystep
