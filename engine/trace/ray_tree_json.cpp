#include "trace/ray_tree_json.hpp"

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "accel/sphere_tree.hpp"
#include "core/error.hpp"
#include "core/temp_file.hpp"

namespace raystep {

using json = nlohmann::ordered_json;

namespace {

json vec(const Vec3& v) { return json::array({v.x, v.y, v.z}); }
json vec(const Vec2& v) { return json::array({v.x, v.y}); }
json number_or_null(double x) { return std::isfinite(x) ? json(x) : json(nullptr); }

json frame_rows(const Frame& f) {
  json rows = json::array();
  for (int r = 0; r < 3; ++r) rows.push_back({f.at(r, 0), f.at(r, 1), f.at(r, 2), f.at(r, 3)});
  return rows;
}

json surface_json(const Scene& scene, const SurfaceRecord& s) {
  json j;
  j["t"] = s.t;
  j["point"] = vec(s.point);
  j["triangle"] = s.triangle;
  j["object"] = s.object;
  j["material"] = s.material;
  j["barycentric"] = {s.u, s.v};
  j["vertices"] = {vec(scene.vertex(s.triangle, 0)), vec(scene.vertex(s.triangle, 1)),
                   vec(scene.vertex(s.triangle, 2))};
  j["geometric_normal"] = vec(s.geometric_normal);
  j["shading_normal"] = vec(s.shading_normal);
  j["front_face"] = s.front_face;
  j["uv"] = vec(s.uv);
  if (s.texel) j["texel"] = {s.texel->first, s.texel->second};
  j["color"] = vec(s.color);
  j["media"] = {{"incident", s.index_incident}, {"beyond", s.index_beyond}};
  json crossed = json::array();
  for (const CrossedFace& f : s.crossed)
    crossed.push_back(
        {{"triangle", f.triangle}, {"object", f.object}, {"front_face", f.front_face}});
  j["crossed"] = crossed;
  return j;
}

json light_json(const LightRecord& l) {
  json j;
  j["light"] = l.light;
  j["feeler"] = l.feeler >= 0 ? json(l.feeler) : json(nullptr);
  j["direction"] = vec(l.direction);
  j["distance"] = l.distance;
  j["spot"] = l.spot;
  j["transmittance"] = vec(l.transmittance);
  j["blockers"] = l.blockers;
  j["absorption"] = l.absorption;
  j["arriving"] = vec(l.arriving);
  j["n_dot_l"] = l.n_dot_l;
  j["cos_alpha"] = l.cos_alpha;
  j["diffuse"] = vec(l.diffuse);
  j["specular"] = vec(l.specular);
  return j;
}

json node_json(const Scene& scene, const RayNode& n) {
  json j;
  j["id"] = n.id;
  j["parent"] = n.start.parent;
  j["kind"] = ray_kind_name(n.start.kind);
  j["generation"] = n.start.generation;
  j["origin"] = vec(n.start.ray.origin);
  j["direction"] = vec(n.start.ray.direction);
  j["frame"] = frame_rows(n.start.frame);
  j["t_max"] = number_or_null(n.start.t_max);
  j["hit"] = n.result.hit;
  j["depth_limit"] = n.result.depth_limit;
  j["weight"] = n.start.weight;
  j["weight_cut"] = n.result.weight_cut;
  // null for white light; after a dispersive refraction, the ray's wavelength in nm and its
  // share of each channel (the parent's transmitted term is Kt times the sum of these shares
  // times the children's colours).
  j["wavelength"] = n.start.wavelength > 0.0 ? json(n.start.wavelength) : json(nullptr);
  if (n.start.wavelength > 0.0) j["spectral_weight"] = vec(n.start.spectral_weight);
  if (n.surface) j["surface"] = surface_json(scene, *n.surface);
  if (n.secondary) {
    const auto& s = *n.secondary;
    j["secondary"] = {{"part", s.part},
                      {"kr", s.kr},
                      {"kt", s.kt},
                      {"fresnel", s.fresnel ? json(*s.fresnel) : json(nullptr)},
                      {"total_internal_reflection", s.total_internal_reflection},
                      {"metal", s.metal}};
  }
  json lights = json::array();
  for (const auto& l : n.lights) lights.push_back(light_json(l));
  j["lights"] = lights;
  json spheres = json::array();
  for (const auto& [id, hit] : n.spheres_tested) spheres.push_back({id, hit});
  j["traversal"] = {{"spheres_tested", spheres}, {"triangles_tested", n.triangles_tested}};
  j["color"] = vec(n.result.color);
  j["terms"] = {{"local", vec(n.result.local)},
                {"ambient", vec(n.result.ambient)},
                {"reflected", vec(n.result.reflected)},
                {"transmitted", vec(n.result.transmitted)},
                {"attenuation", n.result.attenuation}};
  j["children"] = n.children;
  return j;
}

json options_json(const TraceHeader& h) {
  const RenderOptions& o = h.options;
  return {{"stage", std::string(stage_name(o.stage))},
          {"depth", o.depth},
          {"min_weight", o.min_weight},
          {"transparency", transparency_name(o.transparency)},
          {"shadows", o.shadows},
          {"antialias", o.antialias},
          {"accel", h.accel_name},
          {"texture_filter", texture_filter_name(o.texture_filter)},
          {"sphere_order", sphere_order_name(o.sphere_tree_nearest_first)}};
}

// The header: everything the inspector needs besides the rays, written once.
json header_json(const Scene& scene, const Accelerator& accel, const TraceHeader& h) {
  json j;
  j["format"] = "raystep-ray-tree";
  j["version"] = kRayTreeFormatVersion;
  j["scene"] = h.scene_file;
  j["command"] = h.command;
  j["options"] = options_json(h);
  j["image"] = {{"width", scene.camera.width}, {"height", scene.camera.height}};
  const Camera& c = scene.camera;
  j["camera"] = {{"position", vec(c.position)},
                 {"forward", vec(c.forward)},
                 {"up", vec(c.up)},
                 {"right", vec(c.right())},
                 {"screen_distance", c.screen_distance},
                 {"screen_width", c.screen_width}};
  j["background"] = vec(scene.background);
  j["ambient"] = vec(scene.ambient);
  json lights = json::array();
  for (size_t i = 0; i < scene.lights.size(); ++i) {
    const Light& l = scene.lights[i];
    lights.push_back({{"index", i},
                      {"type", light_type_name(l.type)},
                      {"position", vec(l.position)},
                      {"direction", vec(l.direction)},
                      {"cone", l.cone},
                      {"intensity", vec(l.intensity)}});
  }
  j["lights"] = lights;
  json objects = json::array();
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    const Object& o = scene.objects[i];
    objects.push_back({{"index", i},
                       {"name", o.name},
                       {"refraction_index", o.refraction_index},
                       {"attenuation", o.attenuation},
                       {"first_triangle", o.first_triangle},
                       {"triangle_count", o.triangle_count}});
    // Cauchy's law n = a + b / lambda^2 (lambda in um), for an object that disperses.
    if (o.dispersion.dispersive())
      objects.back()["dispersion"] = {{"a", o.dispersion.a}, {"b", o.dispersion.b}};
  }
  j["objects"] = objects;
  json materials = json::array();
  for (size_t i = 0; i < scene.materials.size(); ++i) {
    const Material& m = scene.materials[i];
    materials.push_back(
        {{"index", i},
         {"name", m.name},
         {"color", vec(m.color)},
         {"ka", m.ka},
         {"kd", m.kd},
         {"ks", m.ks},
         {"kr", m.kr},
         {"kt", m.kt},
         {"phong", m.phong},
         {"smooth", m.smooth},
         {"texture", m.texture >= 0 ? json(scene.textures[m.texture].path) : json(nullptr)}});
  }
  j["materials"] = materials;
  j["triangle_count"] = scene.triangles.size();
  json spheres = json::array();
  if (const auto* tree = dynamic_cast<const SphereTree*>(&accel)) {
    const auto& nodes = tree->nodes();
    for (size_t i = 0; i < nodes.size(); ++i) {
      const auto& n = nodes[i];
      json own = json::array();
      for (uint32_t k = n.first; k < n.first + n.count; ++k)
        own.push_back(tree->triangle_order()[k]);
      spheres.push_back({{"id", i},
                         {"center", vec(n.center)},
                         {"radius", n.radius},
                         {"level", n.level},
                         {"first_child", n.first_child},
                         {"child_count", n.child_count},
                         {"triangles", own}});
    }
  }
  j["spheres"] = spheres;
  return j;
}

}  // namespace

RayTreeWriter::RayTreeWriter(const std::string& path, const Scene& scene, const Accelerator& accel,
                             const TraceHeader& header)
    : path_(path), temp_(std::make_unique<TempFile>(path)), scene_(scene) {
  out_.open(temp_->path(), std::ios::binary);
  if (!out_) throw InputError(path, "", "a file that can be written", "cannot create it");
  // The header is dumped whole, without its closing brace, and the pixels follow one by one.
  // A path may hold bytes that are not UTF-8, which JSON cannot; they become U+FFFD (the
  // header only records the paths; the inspector takes --scene when it cannot find the scene).
  std::string head =
      header_json(scene, accel, header).dump(1, ' ', false, json::error_handler_t::replace);
  head.pop_back();  // "}"
  while (!head.empty() && (head.back() == '\n' || head.back() == ' ')) head.pop_back();
  out_ << head << ",\n \"pixels\": [";
}

RayTreeWriter::~RayTreeWriter() = default;

// Streamed ray by ray, never as one json value for the whole pixel: a deep tree of glass and
// mirrors has millions of rays, and nlohmann's destructor allocates (it flattens nested values
// onto a heap stack), so destroying one huge value after running out of memory threw from a
// noexcept destructor, which is std::terminate. Small values also keep the memory down.
void RayTreeWriter::write_pixel(int x, int y, const Color& value,
                                const std::vector<RayTree>& samples) {
  auto text = [](const json& j) { return j.dump(-1, ' ', false, json::error_handler_t::replace); };
  // The value exactly as the image stores it (float), so it can be compared bit for bit.
  const json stored = {static_cast<float>(value.r), static_cast<float>(value.g),
                       static_cast<float>(value.b)};
  out_ << (first_pixel_ ? "\n  " : ",\n  ") << "{\"pixel\":" << text(json::array({x, y}))
       << ",\"value\":" << text(stored) << ",\"samples\":[";
  for (size_t i = 0; i < samples.size(); ++i) {
    const RayTree& tree = samples[i];
    out_ << (i ? "," : "") << "{\"point\":" << text(vec(tree.point))
         << ",\"color\":" << text(vec(tree.root().result.color)) << ",\"rays\":[";
    for (size_t k = 0; k < tree.rays.size(); ++k)
      out_ << (k ? "," : "") << text(node_json(scene_, tree.rays[k]));
    out_ << "]}";
    rays_ += tree.rays.size();
  }
  out_ << "]}";
  first_pixel_ = false;
}

uint64_t RayTreeWriter::finish() {
  out_ << "\n ]\n}\n";
  out_.flush();
  if (!out_) throw InputError(path_, "", "a file that can be written", "an error while writing");
  out_.close();
  const auto size = std::filesystem::file_size(temp_->path());
  temp_->commit();
  return size;
}

}  // namespace raystep
