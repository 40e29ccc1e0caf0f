#include "ray_tree_message.hpp"

#include <stdexcept>

#include "byte_message.hpp"

namespace raystep::distributed {

namespace {

// The records with vectors or optional pairs inside are sent field by field; the others
// (RayStart, SecondaryRecord, RayResult, CrossedFace) are plain values and go whole.
struct Texel {
  int32_t u = 0, v = 0;
};
struct SphereTest {
  uint32_t node = 0;
  uint8_t hit = 0;
};

void put_surface(ByteWriter& w, const SurfaceRecord& s) {
  w.put(s.t);
  w.put(s.point);
  w.put(s.triangle);
  w.put(s.object);
  w.put(s.material);
  w.put(s.u);
  w.put(s.v);
  w.put(s.geometric_normal);
  w.put(s.shading_normal);
  w.put(s.front_face);
  w.put(s.uv);
  w.put_optional(s.texel ? std::optional<Texel>(Texel{s.texel->first, s.texel->second})
                         : std::nullopt);
  w.put(s.color);
  w.put(s.index_incident);
  w.put(s.index_beyond);
  w.put_all(s.crossed);
}

SurfaceRecord get_surface(ByteReader& in) {
  SurfaceRecord s;
  s.t = in.get<double>();
  s.point = in.get<Vec3>();
  s.triangle = in.get<uint32_t>();
  s.object = in.get<uint32_t>();
  s.material = in.get<uint32_t>();
  s.u = in.get<double>();
  s.v = in.get<double>();
  s.geometric_normal = in.get<Vec3>();
  s.shading_normal = in.get<Vec3>();
  s.front_face = in.get<bool>();
  s.uv = in.get<Vec2>();
  if (const auto texel = in.get_optional<Texel>()) s.texel = std::make_pair(texel->u, texel->v);
  s.color = in.get<Color>();
  s.index_incident = in.get<double>();
  s.index_beyond = in.get<double>();
  s.crossed = in.get_all<CrossedFace>();
  return s;
}

void put_light(ByteWriter& w, const LightRecord& l) {
  w.put(l.light);
  w.put(l.feeler);
  w.put(l.direction);
  w.put(l.distance);
  w.put(l.spot);
  w.put(l.transmittance);
  w.put_all(l.blockers);
  w.put_all(l.absorption);
  w.put(l.arriving);
  w.put(l.n_dot_l);
  w.put(l.cos_alpha);
  w.put(l.diffuse);
  w.put(l.specular);
}

LightRecord get_light(ByteReader& in) {
  LightRecord l;
  l.light = in.get<int>();
  l.feeler = in.get<int>();
  l.direction = in.get<Vec3>();
  l.distance = in.get<double>();
  l.spot = in.get<double>();
  l.transmittance = in.get<Color>();
  l.blockers = in.get_all<uint32_t>();
  l.absorption = in.get_all<double>();
  l.arriving = in.get<Color>();
  l.n_dot_l = in.get<double>();
  l.cos_alpha = in.get<double>();
  l.diffuse = in.get<Color>();
  l.specular = in.get<Color>();
  return l;
}

void put_node(ByteWriter& w, const RayNode& n) {
  w.put(n.id);
  w.put(n.start);
  w.put(static_cast<uint8_t>(n.surface.has_value()));
  if (n.surface) put_surface(w, *n.surface);
  w.put_optional(n.secondary);
  w.put(static_cast<uint64_t>(n.lights.size()));
  for (const auto& l : n.lights) put_light(w, l);
  std::vector<SphereTest> spheres;
  for (const auto& [node, hit] : n.spheres_tested) spheres.push_back({node, uint8_t(hit)});
  w.put_all(spheres);
  w.put(n.triangles_tested);
  w.put(n.result);
  w.put_all(n.children);
}

RayNode get_node(ByteReader& in) {
  RayNode n;
  n.id = in.get<int>();
  n.start = in.get<RayStart>();
  if (in.get<uint8_t>() != 0) n.surface = get_surface(in);
  n.secondary = in.get_optional<SecondaryRecord>();
  const auto lights = in.get<uint64_t>();
  for (uint64_t i = 0; i < lights; ++i) n.lights.push_back(get_light(in));
  for (const auto& s : in.get_all<SphereTest>()) n.spheres_tested.emplace_back(s.node, s.hit != 0);
  n.triangles_tested = in.get<uint64_t>();
  n.result = in.get<RayResult>();
  n.children = in.get_all<int>();
  return n;
}

}  // namespace

std::vector<unsigned char> pack_pixel_trees(const PixelTrees& p) {
  ByteWriter w;
  w.put(int32_t{p.x});
  w.put(int32_t{p.y});
  w.put(p.value);
  w.put(static_cast<uint64_t>(p.samples.size()));
  for (const auto& tree : p.samples) {
    w.put(tree.point);
    w.put(static_cast<uint64_t>(tree.rays.size()));
    for (const auto& n : tree.rays) put_node(w, n);
  }
  return w.bytes();
}

PixelTrees unpack_pixel_trees(const std::vector<unsigned char>& bytes) {
  ByteReader in(bytes);
  PixelTrees p;
  p.x = in.get<int32_t>();
  p.y = in.get<int32_t>();
  p.value = in.get<Color>();
  const auto samples = in.get<uint64_t>();
  for (uint64_t s = 0; s < samples; ++s) {
    RayTree tree;
    tree.point = in.get<Vec2>();
    const auto rays = in.get<uint64_t>();
    for (uint64_t i = 0; i < rays; ++i) tree.rays.push_back(get_node(in));
    p.samples.push_back(std::move(tree));
  }
  if (!in.at_end()) throw std::runtime_error("a traced pixel from a rank has bytes left over");
  return p;
}

}  // namespace raystep::distributed
