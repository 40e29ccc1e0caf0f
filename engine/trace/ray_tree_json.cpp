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
  for (const SphereTest& t : n.spheres_tested)
    spheres.push_back({uint32_t(t.first), bool(t.second)});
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
  // What the file keeps of the sphere tree, and how many nodes the tree has; the spheres
  // themselves come after the pixels, once it is known which the rays tested.
  const auto* tree = dynamic_cast<const SphereTree*>(&accel);
  j["sphere_tree"] = {{"spheres", name_in(kSphereTreeContentNames, h.spheres)},
                      {"count", tree ? tree->nodes().size() : 0}};
  return j;
}

// The spheres of `tree` whose `keep` is set, ids rising.
json spheres_json(const SphereTree& tree, const std::vector<bool>& keep) {
  json spheres = json::array();
  const auto& nodes = tree.nodes();
  for (size_t i = 0; i < nodes.size(); ++i) {
    if (!keep[i]) continue;
    const auto& n = nodes[i];
    json own = json::array();
    for (uint32_t k = n.first; k < n.first + n.count; ++k) own.push_back(tree.triangle_order()[k]);
    spheres.push_back({{"id", i},
                       {"center", vec(n.center)},
                       {"radius", n.radius},
                       {"level", n.level},
                       {"first_child", n.first_child},
                       {"child_count", n.child_count},
                       {"triangles", own}});
  }
  return spheres;
}

// A tested sphere's ancestors up to the root, so that the file shows the path the traversal
// took to it.
void add_ancestors(const SphereTree& tree, std::vector<bool>& keep) {
  const auto& nodes = tree.nodes();
  std::vector<uint32_t> parent(nodes.size(), 0);
  for (size_t i = 0; i < nodes.size(); ++i) {
    for (uint32_t c = 0; c < nodes[i].child_count; ++c)
      parent[nodes[i].first_child + c] = static_cast<uint32_t>(i);
  }
  // Children come after their parents in nodes(), so one pass from the end reaches every
  // ancestor of a kept node.
  for (size_t i = nodes.size(); i-- > 1;) {
    if (keep[i]) keep[parent[i]] = true;
  }
}

// CBOR has no infinity problem, but the schema says non-finite numbers are null, as JSON text
// writes them: the same document in both encodings.
void nulls_for_non_finite(json& j) {
  if (j.is_number_float()) {
    if (!std::isfinite(j.get<double>())) j = nullptr;
  } else if (j.is_structured()) {
    for (auto& e : j) nulls_for_non_finite(e);
  }
}

// The first byte and length of a CBOR item of major type `major` (RFC 8949, 3.1): arrays (4)
// and maps (5) written piece by piece rather than as one value.
void cbor_head(std::ostream& out, uint8_t major, uint64_t n) {
  const uint8_t type = static_cast<uint8_t>(major << 5);
  auto put = [&](uint8_t b) { out.put(static_cast<char>(b)); };
  if (n < 24) {
    put(type | static_cast<uint8_t>(n));
    return;
  }
  int bytes = n <= 0xFF ? 1 : n <= 0xFFFF ? 2 : n <= 0xFFFFFFFFu ? 4 : 8;
  put(type | (bytes == 1 ? 24 : bytes == 2 ? 25 : bytes == 4 ? 26 : 27));
  for (int i = bytes - 1; i >= 0; --i) put(static_cast<uint8_t>(n >> (8 * i)));
}
constexpr uint8_t kCborArray = 4, kCborMap = 5;
constexpr char kCborIndefiniteMap = '\xBF', kCborIndefiniteArray = '\x9F', kCborBreak = '\xFF';

void write_cbor(std::ostream& out, const json& j) {
  const std::vector<uint8_t> bytes = json::to_cbor(j);
  out.write(reinterpret_cast<const char*>(bytes.data()),
            static_cast<std::streamsize>(bytes.size()));
}

}  // namespace

RayTreeWriter::RayTreeWriter(const std::string& path, const Scene& scene, const Accelerator& accel,
                             const TraceHeader& header)
    : path_(path),
      encoding_(encoding_for_path(path)),
      accel_(accel),
      sphere_content_(header.spheres),
      temp_(std::make_unique<TempFile>(path)),
      scene_(scene) {
  out_.open(temp_->path(), std::ios::binary);
  if (!out_) throw InputError(path, "", "a file that can be written", "cannot create it");
  if (const auto* tree = dynamic_cast<const SphereTree*>(&accel))
    tested_.assign(tree->nodes().size(), false);
  // A path may hold bytes that are not UTF-8, which JSON cannot; they become U+FFFD (the
  // header only records the paths; the inspector takes --scene when it cannot find the scene).
  const json head = header_json(scene, accel, header);
  if (encoding_ == TreeEncoding::cbor) {
    // A map of unknown length: the header's members, then "pixels", an array of unknown
    // length that grows pixel by pixel, then "spheres" (finish()).
    out_.put(kCborIndefiniteMap);
    for (const auto& [key, value] : head.items()) {
      write_cbor(out_, key);
      write_cbor(out_, value);
    }
    write_cbor(out_, "pixels");
    out_.put(kCborIndefiniteArray);
    return;
  }
  // The header is dumped whole, without its closing brace, and the pixels follow one by one.
  std::string text = head.dump(1, ' ', false, json::error_handler_t::replace);
  text.pop_back();  // "}"
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  out_ << text << ",\n \"pixels\": [";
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
  for (const RayTree& tree : samples) {
    for (const RayNode& n : tree.rays) {
      for (const auto& [id, hit] : n.spheres_tested) {
        if (id < tested_.size()) tested_[id] = true;
      }
    }
  }
  if (encoding_ == TreeEncoding::cbor) {
    cbor_head(out_, kCborMap, 3);
    write_cbor(out_, "pixel");
    write_cbor(out_, json::array({x, y}));
    write_cbor(out_, "value");
    write_cbor(out_, stored);
    write_cbor(out_, "samples");
    cbor_head(out_, kCborArray, samples.size());
    for (const RayTree& tree : samples) {
      cbor_head(out_, kCborMap, 3);
      write_cbor(out_, "point");
      write_cbor(out_, vec(tree.point));
      write_cbor(out_, "color");
      write_cbor(out_, vec(tree.root().result.color));
      write_cbor(out_, "rays");
      cbor_head(out_, kCborArray, tree.rays.size());
      for (const RayNode& n : tree.rays) {
        json j = node_json(scene_, n);
        nulls_for_non_finite(j);
        write_cbor(out_, j);
      }
      rays_ += tree.rays.size();
    }
    return;
  }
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

// The spheres the file keeps, after the pixels: their ids are those the rays name.
void RayTreeWriter::write_spheres() {
  json spheres = json::array();
  const auto* tree = dynamic_cast<const SphereTree*>(&accel_);
  if (tree && sphere_content_ != SphereTreeContent::none) {
    std::vector<bool> keep = tested_;
    if (sphere_content_ == SphereTreeContent::all) keep.assign(keep.size(), true);
    add_ancestors(*tree, keep);
    spheres = spheres_json(*tree, keep);
  }
  spheres_ = spheres.size();
  if (encoding_ == TreeEncoding::cbor) {
    write_cbor(out_, "spheres");
    write_cbor(out_, spheres);
    return;
  }
  out_ << ",\n \"spheres\": [";
  for (size_t i = 0; i < spheres.size(); ++i)
    out_ << (i ? ",\n  " : "\n  ")
         << spheres[i].dump(-1, ' ', false, json::error_handler_t::replace);
  out_ << (spheres.empty() ? "]" : "\n ]");
}

uint64_t RayTreeWriter::finish() {
  if (encoding_ == TreeEncoding::cbor) {
    out_.put(kCborBreak);  // the pixels
    write_spheres();
    out_.put(kCborBreak);  // the document
  } else {
    out_ << "\n ]";
    write_spheres();
    out_ << "\n}\n";
  }
  out_.flush();
  if (!out_) throw InputError(path_, "", "a file that can be written", "an error while writing");
  out_.close();
  const auto size = std::filesystem::file_size(temp_->path());
  temp_->commit();
  return size;
}

}  // namespace raystep
