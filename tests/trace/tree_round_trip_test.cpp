// Write -> read: pixels of the showcase traced through the engine's recorder (trace_pixel, the
// function `raystep trace` and the inspector's click call), written by RayTreeWriter as JSON and
// as CBOR, and read back by read_tree_file, equal the recorded rays field by field, exactly:
// the writer prints every double so that it reads back to the same bits.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>

#include "accel/sphere_tree.hpp"
#include "render/renderer.hpp"
#include "scene/build.hpp"
#include "scene/scene_json.hpp"
#include "support/paths.hpp"
#include "support/small_showcase.hpp"
#include "trace/pixel_trace.hpp"
#include "trace/ray_tree_json.hpp"
#include "trace/tree_reader.hpp"

namespace raystep {
namespace {

const Scene& showcase() { return test::small_showcase(); }

// Equal to the bit, or both NaN (the writer stores a NaN as null, read back as NaN).
bool same(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }
bool same(const Vec3& a, const Vec3& b) {
  return same(a.x, b.x) && same(a.y, b.y) && same(a.z, b.z);
}
bool same(const Vec2& a, const Vec2& b) { return same(a.x, b.x) && same(a.y, b.y); }

#define EXPECT_SAME(a, b, what) EXPECT_TRUE(same(a, b)) << where << ": " << what

void expect_same_ray(const RayNode& w, const RayNode& r, const std::string& where) {
  EXPECT_EQ(w.id, r.id) << where;
  EXPECT_EQ(w.start.kind, r.start.kind) << where;
  EXPECT_EQ(w.start.parent, r.start.parent) << where;
  EXPECT_EQ(w.start.generation, r.start.generation) << where;
  EXPECT_SAME(w.start.ray.origin, r.start.ray.origin, "origin");
  EXPECT_SAME(w.start.ray.direction, r.start.ray.direction, "direction");
  EXPECT_EQ(w.start.frame.elements(), r.start.frame.elements()) << where << ": frame";
  EXPECT_SAME(w.start.t_max, r.start.t_max, "t_max");
  EXPECT_SAME(w.start.weight, r.start.weight, "weight");
  EXPECT_SAME(w.start.wavelength, r.start.wavelength, "wavelength");
  if (w.start.wavelength > 0) EXPECT_SAME(w.start.spectral_weight, r.start.spectral_weight, "");
  ASSERT_EQ(w.surface.has_value(), r.surface.has_value()) << where;
  if (w.surface) {
    const SurfaceRecord &a = *w.surface, &b = *r.surface;
    EXPECT_SAME(a.t, b.t, "t");
    EXPECT_SAME(a.point, b.point, "point");
    EXPECT_EQ(a.triangle, b.triangle) << where;
    EXPECT_EQ(a.object, b.object) << where;
    EXPECT_EQ(a.material, b.material) << where;
    EXPECT_SAME(a.u, b.u, "u");
    EXPECT_SAME(a.v, b.v, "v");
    EXPECT_SAME(a.geometric_normal, b.geometric_normal, "geometric_normal");
    EXPECT_SAME(a.shading_normal, b.shading_normal, "shading_normal");
    EXPECT_EQ(a.front_face, b.front_face) << where;
    EXPECT_SAME(a.uv, b.uv, "uv");
    EXPECT_EQ(a.texel, b.texel) << where;
    EXPECT_SAME(a.color, b.color, "surface color");
    EXPECT_SAME(a.index_incident, b.index_incident, "n1");
    EXPECT_SAME(a.index_beyond, b.index_beyond, "n2");
    ASSERT_EQ(a.crossed.size(), b.crossed.size()) << where;
    for (size_t i = 0; i < a.crossed.size(); ++i) {
      EXPECT_EQ(a.crossed[i].triangle, b.crossed[i].triangle) << where;
      EXPECT_EQ(a.crossed[i].object, b.crossed[i].object) << where;
      EXPECT_EQ(a.crossed[i].front_face, b.crossed[i].front_face) << where;
    }
  }
  ASSERT_EQ(w.secondary.has_value(), r.secondary.has_value()) << where;
  if (w.secondary) {
    EXPECT_SAME(w.secondary->part, r.secondary->part, "part");
    EXPECT_SAME(w.secondary->kr, r.secondary->kr, "kr");
    EXPECT_SAME(w.secondary->kt, r.secondary->kt, "kt");
    EXPECT_EQ(w.secondary->fresnel, r.secondary->fresnel) << where;
    EXPECT_EQ(w.secondary->total_internal_reflection, r.secondary->total_internal_reflection);
    EXPECT_EQ(w.secondary->metal, r.secondary->metal) << where;
  }
  ASSERT_EQ(w.lights.size(), r.lights.size()) << where;
  for (size_t i = 0; i < w.lights.size(); ++i) {
    const LightRecord &a = w.lights[i], &b = r.lights[i];
    EXPECT_EQ(a.light, b.light) << where;
    EXPECT_EQ(a.feeler, b.feeler) << where;
    EXPECT_SAME(a.direction, b.direction, "light direction");
    EXPECT_SAME(a.distance, b.distance, "distance");
    EXPECT_SAME(a.spot, b.spot, "spot");
    EXPECT_SAME(a.transmittance, b.transmittance, "transmittance");
    EXPECT_EQ(a.blockers, b.blockers) << where;
    EXPECT_EQ(a.absorption, b.absorption) << where;
    EXPECT_SAME(a.arriving, b.arriving, "arriving");
    EXPECT_SAME(a.n_dot_l, b.n_dot_l, "n_dot_l");
    EXPECT_SAME(a.cos_alpha, b.cos_alpha, "cos_alpha");
    EXPECT_SAME(a.diffuse, b.diffuse, "diffuse");
    EXPECT_SAME(a.specular, b.specular, "specular");
  }
  EXPECT_EQ(w.spheres_tested, r.spheres_tested) << where;
  EXPECT_EQ(w.triangles_tested, r.triangles_tested) << where;
  EXPECT_SAME(w.result.color, r.result.color, "color");
  EXPECT_SAME(w.result.local, r.result.local, "local");
  EXPECT_SAME(w.result.ambient, r.result.ambient, "ambient");
  EXPECT_SAME(w.result.reflected, r.result.reflected, "reflected");
  EXPECT_SAME(w.result.transmitted, r.result.transmitted, "transmitted");
  EXPECT_SAME(w.result.attenuation, r.result.attenuation, "attenuation");
  EXPECT_EQ(w.result.hit, r.result.hit) << where;
  EXPECT_EQ(w.result.depth_limit, r.result.depth_limit) << where;
  EXPECT_EQ(w.result.weight_cut, r.result.weight_cut) << where;
  EXPECT_EQ(w.children, r.children) << where;
}

struct Traced {
  std::vector<TracedPixel> pixels;
  std::string dir;
};

// The glass ball, the mirror ball, the bunny, the floor (shadowed), the sky, the crate's edge,
// with --aa at stage hierarchies (the sphere tree), written to `name` in both encodings.
Traced trace_and_write(const std::string& name, SphereTreeContent spheres) {
  RenderOptions options;
  options.stage = Stage::hierarchies;
  options.antialias = true;
  const Scene& scene = showcase();
  const auto accel = make_accelerator(scene, options);
  EXPECT_NE(dynamic_cast<const SphereTree*>(accel.get()), nullptr);
  const TextureSampler textures(scene, options.texture_filter);
  const Tracer tracer(scene, *accel, options, textures);
  Traced out;
  out.dir = test::output_dir("tree_round_trip_" + name);
  const TraceHeader header{"showcase.json", options, accel->name(), "round trip", spheres};
  RayTreeWriter json(out.dir + "/tree.json", scene, *accel, header);
  RayTreeWriter cbor(out.dir + "/tree.cbor", scene, *accel, header);
  RayTreeRecorder recorder;
  RayCounts counts;
  for (const auto& [x, y] : std::vector<std::pair<int, int>>{
           {84, 45}, {21, 35}, {50, 33}, {50, 70}, {50, 5}, {28, 40}}) {
    out.pixels.push_back(trace_pixel(tracer, x, y, options.antialias, recorder, counts));
    json.write_pixel(x, y, out.pixels.back().value, out.pixels.back().samples);
    cbor.write_pixel(x, y, out.pixels.back().value, out.pixels.back().samples);
  }
  json.finish();
  cbor.finish();
  return out;
}

void expect_same_pixels(const Traced& written, const TreeFile& read) {
  ASSERT_EQ(read.pixels.size(), written.pixels.size());
  for (size_t p = 0; p < written.pixels.size(); ++p) {
    const TracedPixel& w = written.pixels[p];
    const PixelTree& r = read.pixels[p];
    EXPECT_EQ(r.x, w.x);
    EXPECT_EQ(r.y, w.y);
    // The value as the image stores it: a float.
    for (int k = 0; k < 3; ++k) EXPECT_EQ(r.value[k], static_cast<float>(w.value[k]));
    ASSERT_EQ(r.samples.size(), w.samples.size());
    for (size_t s = 0; s < w.samples.size(); ++s) {
      EXPECT_TRUE(same(r.samples[s].point, w.samples[s].point));
      ASSERT_EQ(r.samples[s].rays.size(), w.samples[s].rays.size());
      for (size_t i = 0; i < w.samples[s].rays.size(); ++i) {
        expect_same_ray(w.samples[s].rays[i], r.samples[s].rays[i],
                        r.where + "/samples/" + std::to_string(s) + "/rays/" + std::to_string(i));
        EXPECT_EQ(r.samples[s].frames[i], w.samples[s].rays[i].start.frame.elements());
      }
    }
  }
}

TEST(tree_round_trip, every_field_of_every_ray_reads_back_exactly_from_json_and_cbor) {
  const Traced t = trace_and_write("tested", SphereTreeContent::tested);
  std::set<RayKind> kinds;
  bool tir_or_fresnel = false;
  for (const auto& p : t.pixels)
    for (const auto& s : p.samples)
      for (const auto& n : s.rays) {
        kinds.insert(n.start.kind);
        tir_or_fresnel = tir_or_fresnel || (n.secondary && n.secondary->fresnel);
      }
  EXPECT_EQ(kinds.size(), 4u) << "primary, reflected, refracted and shadow rays";
  EXPECT_TRUE(tir_or_fresnel);
  for (const char* name : {"/tree.json", "/tree.cbor"}) {
    SCOPED_TRACE(name);
    const TreeFile read = read_tree_file(t.dir + name);
    EXPECT_EQ(read.encoding,
              std::string(name).ends_with(".cbor") ? TreeEncoding::cbor : TreeEncoding::json);
    EXPECT_EQ(read.version, kRayTreeFormatVersion);
    EXPECT_EQ(read.options.stage, Stage::hierarchies);
    EXPECT_TRUE(read.options.antialias);
    expect_same_pixels(t, read);
  }
  // CBOR is the smaller of the two.
  EXPECT_LT(std::filesystem::file_size(t.dir + "/tree.cbor"),
            std::filesystem::file_size(t.dir + "/tree.json"));
}

// --sphere-tree: the tested spheres and their ancestors with their ids, all of them, or none.
TEST(tree_round_trip, the_file_keeps_the_tested_spheres_all_of_them_or_none) {
  RenderOptions options;
  options.stage = Stage::hierarchies;
  const auto accel = make_accelerator(showcase(), options);
  const auto* spheres = dynamic_cast<const SphereTree*>(accel.get());
  ASSERT_NE(spheres, nullptr);
  const size_t count = spheres->nodes().size();

  const Traced tested = trace_and_write("tested-spheres", SphereTreeContent::tested);
  const TreeFile t = read_tree_file(tested.dir + "/tree.cbor");
  EXPECT_EQ(t.sphere_content, SphereTreeContent::tested);
  EXPECT_EQ(t.sphere_count, count);
  std::set<uint32_t> used;
  for (const auto& p : t.pixels)
    for (const auto& s : p.samples)
      for (const auto& n : s.rays)
        for (const auto& [id, hit] : n.spheres_tested) used.insert(id);
  ASSERT_FALSE(used.empty());
  size_t recorded = 0;
  for (size_t id = 0; id < t.spheres.size(); ++id) {
    if (!t.spheres[id].recorded()) continue;
    ++recorded;
    // Each kept sphere is the engine's node of that id, to the bit.
    EXPECT_EQ(t.spheres[id].center, spheres->nodes()[id].center) << id;
    EXPECT_EQ(t.spheres[id].radius, spheres->nodes()[id].radius) << id;
    EXPECT_EQ(t.spheres[id].level, spheres->nodes()[id].level) << id;
  }
  for (uint32_t id : used) EXPECT_TRUE(t.spheres[id].recorded()) << id;
  EXPECT_GE(recorded, used.size());
  EXPECT_LT(recorded, count / 2) << "six pixels test a small part of the tree";

  const Traced all = trace_and_write("all-spheres", SphereTreeContent::all);
  const TreeFile a = read_tree_file(all.dir + "/tree.json");
  EXPECT_EQ(a.spheres.size(), count);
  for (const auto& s : a.spheres) EXPECT_TRUE(s.recorded());

  const Traced none = trace_and_write("no-spheres", SphereTreeContent::none);
  const TreeFile n = read_tree_file(none.dir + "/tree.json");
  EXPECT_TRUE(n.spheres.empty());
  EXPECT_EQ(n.sphere_count, count);
  expect_same_pixels(none, n);  // the rays still name the spheres they tested
}

}  // namespace
}  // namespace raystep
