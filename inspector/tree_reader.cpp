#include "tree_reader.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "core/error.hpp"
#include "core/input_file.hpp"
#include "core/json_text_check.hpp"
#include "core/text_position.hpp"
#include "scene/json_reader.hpp"  // describe_json, json_pointer_token: the engine's wording

namespace raystep::inspect {

namespace {

using json = nlohmann::json;

// A value of the document that knows where it is; every wrong value becomes an InputError.
class Value {
 public:
  Value(const json& j, std::string pointer, const std::string& file)
      : j_(j), pointer_(std::move(pointer)), file_(file) {}

  const json& raw() const { return j_; }
  const std::string& pointer() const { return pointer_; }

  [[noreturn]] void fail(const std::string& expected) const { fail(expected, describe_json(j_)); }
  [[noreturn]] void fail(const std::string& expected, const std::string& found) const {
    throw InputError(file_, pointer_.empty() ? "/" : pointer_, expected, found);
  }

  bool has(const char* key) const { return j_.is_object() && j_.contains(key); }

  Value at(const char* key) const {
    if (!j_.is_object()) fail("an object");
    auto it = j_.find(key);
    if (it == j_.end()) fail(std::string("a member \"") + key + "\"", "none");
    return Value(*it, pointer_ + "/" + json_pointer_token(key), file_);
  }
  std::optional<Value> get(const char* key) const {
    if (!has(key)) return std::nullopt;
    return at(key);
  }

  std::vector<Value> items() const {
    if (!j_.is_array()) fail("an array");
    std::vector<Value> out;
    out.reserve(j_.size());
    for (size_t i = 0; i < j_.size(); ++i)
      out.emplace_back(j_[i], pointer_ + "/" + std::to_string(i), file_);
    return out;
  }
  std::vector<Value> items(size_t count, const std::string& what) const {
    if (!j_.is_array() || j_.size() != count) fail(what);
    return items();
  }

  double number() const {
    if (!j_.is_number()) fail("a number");
    const double x = j_.get<double>();
    if (!std::isfinite(x)) fail("a finite number");
    return x;
  }
  // The writer stores non-finite numbers as null (JSON has no infinity).
  double number_or_null(double if_null) const {
    if (j_.is_null()) return if_null;
    return number();
  }
  int64_t integer(int64_t lo, int64_t hi) const {
    if (!j_.is_number_integer()) fail("a whole number");
    const int64_t x = j_.is_number_unsigned() && j_.get<uint64_t>() > uint64_t(INT64_MAX)
                          ? INT64_MAX
                          : j_.get<int64_t>();
    if (x < lo || x > hi) {
      fail("a whole number in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    }
    return x;
  }
  bool boolean() const {
    if (!j_.is_boolean()) fail("true or false");
    return j_.get<bool>();
  }
  std::string string() const {
    if (!j_.is_string()) fail("a string");
    return j_.get<std::string>();
  }
  std::string one_of(const std::vector<std::string>& names) const {
    std::string list;
    for (const auto& n : names) list += (list.empty() ? "" : ", ") + std::string("\"") + n + "\"";
    if (!j_.is_string()) fail("one of " + list);
    const std::string s = j_.get<std::string>();
    for (const auto& n : names) {
      if (s == n) return s;
    }
    fail("one of " + list);
  }
  // The value one of the table's names means (a stage, a kind of ray, ...).
  template <class T, size_t N>
  T named(const NameTable<T, N>& table) const {
    return *value_in(table, one_of(names_in(table)));
  }
  Vec3 vec3() const {
    auto e = items(3, "an array of 3 numbers [x, y, z]");
    const double nan = std::numeric_limits<double>::quiet_NaN();
    return {e[0].number_or_null(nan), e[1].number_or_null(nan), e[2].number_or_null(nan)};
  }
  Vec2 vec2() const {
    auto e = items(2, "an array of 2 numbers");
    const double nan = std::numeric_limits<double>::quiet_NaN();
    return {e[0].number_or_null(nan), e[1].number_or_null(nan)};
  }

 private:
  const json& j_;
  std::string pointer_;
  const std::string& file_;
};

constexpr int64_t kMaxIndex = std::numeric_limits<int32_t>::max();

RayKind read_kind(const Value& v) { return v.named(kRayKindNames); }

RenderOptions read_options(const Value& o, std::string* accel) {
  RenderOptions r;
  r.stage = o.at("stage").named(kStageNames);
  r.depth = static_cast<int>(o.at("depth").integer(1, 1000));
  // Absent in trees written before adaptive depth control, which traced every ray.
  r.min_weight = 0.0;
  if (auto w = o.get("min_weight")) r.min_weight = w->number();
  r.transparency = o.at("transparency").named(kTransparencyNames);
  r.shadows = o.at("shadows").boolean();
  r.antialias = o.at("antialias").boolean();
  // The accelerator that ran, never "auto".
  std::vector<std::string> ran = accel_names();
  std::erase(ran, accel_name(AccelKind::automatic));
  *accel = o.at("accel").one_of(ran);
  r.accel = *parse_accel(*accel);
  r.texture_filter = o.at("texture_filter").named(kTextureFilterNames);
  r.sphere_tree_nearest_first = o.at("sphere_order").named(kSphereOrderNames);
  return r;
}

Camera read_camera(const Value& c, const Value& image) {
  Camera cam;
  cam.position = c.at("position").vec3();
  cam.forward = c.at("forward").vec3();
  cam.up = c.at("up").vec3();
  cam.screen_distance = c.at("screen_distance").number();
  if (!(cam.screen_distance > 0)) c.at("screen_distance").fail("a number > 0");
  cam.screen_width = c.at("screen_width").number();
  if (!(cam.screen_width > 0)) c.at("screen_width").fail("a number > 0");
  for (const char* key : {"position", "forward", "up"}) {
    const Vec3 v = c.at(key).vec3();
    if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z))
      c.at(key).fail("three finite numbers");
  }
  if (glm::length(cam.forward) < 1e-12) c.at("forward").fail("a non-zero vector");
  if (glm::length(cam.up) < 1e-12) c.at("up").fail("a non-zero vector");
  cam.width = static_cast<int>(image.at("width").integer(1, 1 << 20));
  cam.height = static_cast<int>(image.at("height").integer(1, 1 << 20));
  return cam;
}

Light read_light(const Value& l, size_t index) {
  if (l.at("index").integer(0, kMaxIndex) != static_cast<int64_t>(index)) {
    l.at("index").fail("index " + std::to_string(index) + " (lights are listed in order)");
  }
  Light light;
  light.type = l.at("type").named(kLightTypeNames);
  light.position = l.at("position").vec3();
  light.direction = l.at("direction").vec3();
  light.cone = l.at("cone").number();
  light.intensity = l.at("intensity").vec3();
  return light;
}

SurfaceRecord read_surface(const Value& s, std::array<Vec3, 3>* vertices) {
  SurfaceRecord r;
  r.t = s.at("t").number();
  r.point = s.at("point").vec3();
  r.triangle = static_cast<uint32_t>(s.at("triangle").integer(0, kMaxIndex));
  r.object = static_cast<uint32_t>(s.at("object").integer(0, kMaxIndex));
  r.material = static_cast<uint32_t>(s.at("material").integer(0, kMaxIndex));
  const Vec2 uv = s.at("barycentric").vec2();
  r.u = uv.x;
  r.v = uv.y;
  auto corners = s.at("vertices").items(3, "an array of 3 vertices");
  for (int i = 0; i < 3; ++i) (*vertices)[i] = corners[i].vec3();
  r.geometric_normal = s.at("geometric_normal").vec3();
  r.shading_normal = s.at("shading_normal").vec3();
  r.front_face = s.at("front_face").boolean();
  r.uv = s.at("uv").vec2();
  if (auto t = s.get("texel")) {
    auto e = t->items(2, "an array of 2 whole numbers");
    r.texel = std::make_pair(static_cast<int>(e[0].integer(-kMaxIndex, kMaxIndex)),
                             static_cast<int>(e[1].integer(-kMaxIndex, kMaxIndex)));
  }
  r.color = s.at("color").vec3();
  const Value media = s.at("media");
  r.index_incident = media.at("incident").number();
  r.index_beyond = media.at("beyond").number();
  if (auto crossed = s.get("crossed")) {  // absent in trees written before touching objects
    for (const auto& f : crossed->items()) {
      r.crossed.push_back({static_cast<uint32_t>(f.at("triangle").integer(0, kMaxIndex)),
                           static_cast<uint32_t>(f.at("object").integer(0, kMaxIndex)),
                           f.at("front_face").boolean()});
    }
  }
  return r;
}

LightRecord read_light_term(const Value& l) {
  LightRecord r;
  r.light = static_cast<int>(l.at("light").integer(0, kMaxIndex));
  const Value feeler = l.at("feeler");
  r.feeler = feeler.raw().is_null() ? -1 : static_cast<int>(feeler.integer(0, kMaxIndex));
  r.direction = l.at("direction").vec3();
  r.distance = l.at("distance").number();
  r.spot = l.at("spot").number();
  r.transmittance = l.at("transmittance").vec3();
  for (const auto& b : l.at("blockers").items())
    r.blockers.push_back(static_cast<uint32_t>(b.integer(0, kMaxIndex)));
  if (auto a = l.get("absorption")) {  // absent in trees written before absorbing feelers
    for (const auto& x : a->items()) r.absorption.push_back(x.number());
    if (r.absorption.size() != r.blockers.size())
      a->fail("one absorption factor per blocker (" + std::to_string(r.blockers.size()) + ")",
              std::to_string(r.absorption.size()) + " factors");
  }
  r.arriving = l.at("arriving").vec3();
  r.n_dot_l = l.at("n_dot_l").number();
  r.cos_alpha = l.at("cos_alpha").number();
  r.diffuse = l.at("diffuse").vec3();
  r.specular = l.at("specular").vec3();
  return r;
}

RayNode read_ray(const Value& v, std::array<double, 12>* frame, std::array<Vec3, 3>* vertices) {
  RayNode n;
  n.id = static_cast<int>(v.at("id").integer(0, kMaxIndex));
  n.start.parent = static_cast<int>(v.at("parent").integer(-1, kMaxIndex));
  n.start.kind = read_kind(v.at("kind"));
  n.start.generation = static_cast<int>(v.at("generation").integer(0, 1000000));
  n.start.ray.origin = v.at("origin").vec3();
  n.start.ray.direction = v.at("direction").vec3();
  auto rows = v.at("frame").items(3, "3 rows of 4 numbers");
  for (int r = 0; r < 3; ++r) {
    auto cols = rows[r].items(4, "a row of 4 numbers");
    for (int c = 0; c < 4; ++c) (*frame)[r * 4 + c] = cols[c].number();
  }
  n.start.t_max = v.at("t_max").number_or_null(std::numeric_limits<double>::infinity());
  n.result.hit = v.at("hit").boolean();
  n.result.depth_limit = v.at("depth_limit").boolean();
  // Trees written before adaptive depth control have neither: every ray was traced.
  if (auto w = v.get("weight")) n.start.weight = w->number();
  if (auto cut = v.get("weight_cut")) n.result.weight_cut = cut->boolean();
  // Trees written before dispersion, or of white light: no wavelength.
  if (auto w = v.get("wavelength"); w && !w->raw().is_null()) n.start.wavelength = w->number();
  if (auto w = v.get("spectral_weight")) n.start.spectral_weight = w->vec3();
  if (auto s = v.get("surface")) n.surface = read_surface(*s, vertices);
  if (auto s = v.get("secondary")) {
    SecondaryRecord r;
    r.part = s->at("part").number();
    r.kr = s->at("kr").number();
    r.kt = s->at("kt").number();
    const Value f = s->at("fresnel");
    if (!f.raw().is_null()) r.fresnel = f.number();
    r.total_internal_reflection = s->at("total_internal_reflection").boolean();
    r.metal = s->at("metal").boolean();
    n.secondary = r;
  }
  for (const auto& l : v.at("lights").items()) n.lights.push_back(read_light_term(l));
  const Value traversal = v.at("traversal");
  for (const auto& t : traversal.at("spheres_tested").items()) {
    auto e = t.items(2, "a pair [sphere id, hit]");
    n.spheres_tested.emplace_back(static_cast<uint32_t>(e[0].integer(0, kMaxIndex)),
                                  e[1].boolean());
  }
  n.triangles_tested =
      static_cast<uint64_t>(traversal.at("triangles_tested").integer(0, INT64_MAX));
  n.result.color = v.at("color").vec3();
  const Value terms = v.at("terms");
  n.result.local = terms.at("local").vec3();
  n.result.ambient = terms.at("ambient").vec3();
  n.result.reflected = terms.at("reflected").vec3();
  n.result.transmitted = terms.at("transmitted").vec3();
  n.result.attenuation = terms.at("attenuation").number();
  for (const auto& c : v.at("children").items())
    n.children.push_back(static_cast<int>(c.integer(1, kMaxIndex)));
  return n;
}

// The references inside one sample: ids, parents, children, feelers, lights, objects, spheres.
void check_sample(const Value& rays_value, const Sample& s, const TreeFile& t) {
  const auto rays = rays_value.items();
  const int n = static_cast<int>(s.rays.size());
  for (int i = 0; i < n; ++i) {
    const RayNode& r = s.rays[i];
    const Value& v = rays[i];
    if (r.id != i) v.at("id").fail("id " + std::to_string(i) + " (a ray's id is its index)");
    if (i == 0 && (r.start.parent != -1 || r.start.kind != RayKind::primary)) {
      v.at("parent").fail("-1 (the first ray of a sample is its primary ray)");
    }
    if (i > 0 && (r.start.parent < 0 || r.start.parent >= n)) {
      v.at("parent").fail("the id of a ray of this sample (0 to " + std::to_string(n - 1) + ")");
    }
    if (i > 0 && r.start.kind == RayKind::primary)
      v.at("kind").fail("a secondary kind (only ray 0 is primary)");
    const auto children = v.at("children").items();
    for (size_t c = 0; c < r.children.size(); ++c) {
      const int child = r.children[c];
      if (child >= n || s.rays[child].start.parent != i) {
        children[c].fail("the id of a ray whose parent is " + std::to_string(i));
      }
    }
    const auto lights = v.at("lights").items();
    for (size_t l = 0; l < r.lights.size(); ++l) {
      const LightRecord& term = r.lights[l];
      if (term.light >= static_cast<int>(t.lights.size())) {
        lights[l].at("light").fail("a light of the header (0 to " +
                                   std::to_string(int(t.lights.size()) - 1) + ")");
      }
      if (term.feeler >= n ||
          (term.feeler >= 0 && s.rays[term.feeler].start.kind != RayKind::shadow)) {
        lights[l].at("feeler").fail("the id of a shadow ray of this sample, or null");
      }
    }
    if (r.surface) {
      const Value surface = v.at("surface");
      if (r.surface->object >= t.objects.size()) {
        surface.at("object").fail("an object of the header (0 to " +
                                  std::to_string(int(t.objects.size()) - 1) + ")");
      }
      if (r.surface->material >= t.materials.size()) {
        surface.at("material")
            .fail("a material of the header (0 to " + std::to_string(int(t.materials.size()) - 1) +
                  ")");
      }
      if (r.surface->triangle >= t.triangle_count) {
        surface.at("triangle")
            .fail("a triangle below the header's triangle_count " +
                  std::to_string(t.triangle_count));
      }
    }
    const auto spheres = v.at("traversal").at("spheres_tested").items();
    for (size_t k = 0; k < r.spheres_tested.size(); ++k) {
      if (r.spheres_tested[k].first >= t.spheres.size()) {
        spheres[k].items()[0].fail(t.spheres.empty()
                                       ? std::string("no sphere (the header lists none)")
                                       : "a sphere of the header (0 to " +
                                             std::to_string(t.spheres.size() - 1) + ")");
      }
    }
  }
}

// The header: everything but the pixels (options, camera, lights, objects, materials, the
// sphere tree). `root` holds at least those members.
TreeFile read_header(const Value& root, const std::string& file) {
  if (!root.raw().is_object()) root.fail("a JSON object (a ray tree written by `raystep trace`)");
  if (!root.has("format")) {
    root.fail("a ray tree written by `raystep trace` (a member \"format\": \"raystep-ray-tree\")",
              root.has("objects") && root.has("camera") ? "no \"format\" (a scene file?)"
                                                        : "no \"format\"");
  }
  const Value format = root.at("format");
  if (!format.raw().is_string() || format.raw().get<std::string>() != "raystep-ray-tree") {
    format.fail("\"raystep-ray-tree\" (a ray tree written by `raystep trace`)");
  }
  const Value version = root.at("version");
  if (!version.raw().is_number_integer() || version.raw().get<int64_t>() != kTreeFormatVersion) {
    version.fail("version " + std::to_string(kTreeFormatVersion) +
                 " (the version this raystep-inspect reads)");
  }

  TreeFile t;
  t.path = file;
  t.scene = root.at("scene").string();
  t.command = root.at("command").string();
  t.options = read_options(root.at("options"), &t.accel);
  t.camera = read_camera(root.at("camera"), root.at("image"));
  t.background = root.at("background").vec3();
  t.ambient = root.at("ambient").vec3();
  const auto lights = root.at("lights").items();
  for (size_t i = 0; i < lights.size(); ++i) t.lights.push_back(read_light(lights[i], i));
  const auto objects = root.at("objects").items();
  for (size_t i = 0; i < objects.size(); ++i) {
    const Value& o = objects[i];
    if (o.at("index").integer(0, kMaxIndex) != static_cast<int64_t>(i))
      o.at("index").fail("index " + std::to_string(i));
    TreeObject obj;
    obj.name = o.at("name").string();
    obj.refraction_index = o.at("refraction_index").number();
    obj.attenuation = o.at("attenuation").number();
    obj.first_triangle = static_cast<uint32_t>(o.at("first_triangle").integer(0, kMaxIndex));
    obj.triangle_count = static_cast<uint32_t>(o.at("triangle_count").integer(0, kMaxIndex));
    t.objects.push_back(obj);
  }
  const auto materials = root.at("materials").items();
  for (size_t i = 0; i < materials.size(); ++i) {
    const Value& m = materials[i];
    if (m.at("index").integer(0, kMaxIndex) != static_cast<int64_t>(i))
      m.at("index").fail("index " + std::to_string(i));
    TreeMaterial mat;
    mat.name = m.at("name").string();
    mat.color = m.at("color").vec3();
    mat.ka = m.at("ka").number();
    mat.kd = m.at("kd").number();
    mat.ks = m.at("ks").number();
    mat.kr = m.at("kr").number();
    mat.kt = m.at("kt").number();
    mat.phong = m.at("phong").number();
    mat.smooth = m.at("smooth").boolean();
    const Value tex = m.at("texture");
    if (!tex.raw().is_null()) mat.texture = tex.string();
    t.materials.push_back(mat);
  }
  t.triangle_count = static_cast<uint64_t>(root.at("triangle_count").integer(0, kMaxIndex));
  const auto spheres = root.at("spheres").items();
  t.spheres.reserve(spheres.size());
  for (size_t i = 0; i < spheres.size(); ++i) {
    const Value& s = spheres[i];
    if (s.at("id").integer(0, kMaxIndex) != static_cast<int64_t>(i))
      s.at("id").fail("id " + std::to_string(i));
    TreeSphere sp;
    sp.center = s.at("center").vec3();
    sp.radius = s.at("radius").number();
    sp.level = static_cast<int>(s.at("level").integer(0, 1000000));
    sp.first_child = static_cast<uint32_t>(s.at("first_child").integer(0, kMaxIndex));
    sp.child_count = static_cast<uint32_t>(s.at("child_count").integer(0, 8));
    const Value own = s.at("triangles");
    if (!own.raw().is_array()) own.fail("an array of triangle ids");
    sp.triangle_count = own.raw().size();
    t.spheres.push_back(sp);
  }

  return t;
}

// One element of "pixels", checked against the header already read.
PixelTree read_pixel(const Value& p, const TreeFile& t) {
  PixelTree pt;
  pt.where = p.pointer();
  auto xy = p.at("pixel").items(2, "[x, y]");
  pt.x = static_cast<int>(xy[0].integer(0, t.camera.width - 1));
  pt.y = static_cast<int>(xy[1].integer(0, t.camera.height - 1));
  pt.value = p.at("value").vec3();
  const Value samples = p.at("samples");
  const auto sample_values = samples.items();
  if (sample_values.empty() || sample_values.size() > 4) samples.fail("1 to 4 samples");
  for (const auto& sv : sample_values) {
    Sample s;
    s.point = sv.at("point").vec2();
    s.color = sv.at("color").vec3();
    const Value rays = sv.at("rays");
    const auto ray_values = rays.items();
    if (ray_values.empty()) rays.fail("at least one ray (the primary ray)", "an empty array");
    s.rays.reserve(ray_values.size());
    s.frames.resize(ray_values.size());
    s.vertices.resize(ray_values.size());
    for (size_t i = 0; i < ray_values.size(); ++i)
      s.rays.push_back(read_ray(ray_values[i], &s.frames[i], &s.vertices[i]));
    check_sample(rays, s, t);
    pt.samples.push_back(std::move(s));
  }
  return pt;
}

// The members a header must have before the pixels can be read one by one (the writer puts
// them all before "pixels").
bool has_header(const json& members) {
  for (const char* key :
       {"format", "version", "scene", "command", "options", "camera", "image", "background",
        "ambient", "lights", "objects", "materials", "triangle_count", "spheres"}) {
    if (!members.contains(key)) return false;
  }
  return true;
}

}  // namespace

TreeFile parse_tree(const std::string& text, const std::string& file) {
  // The same text checks as for scenes: nesting, NUL bytes, encoding, duplicate names and
  // numbers beyond a double, each at its line and column.
  check_json_text(text, file, kMaxTreeJsonDepth);
  // The document is read as it is parsed: the header's members are collected, and each pixel
  // is turned into the model as soon as its object closes and then dropped from the parsed
  // document. So memory holds the model and one pixel's JSON, not the whole document's (about
  // ten times the file). A file whose pixels come before its header (not as the writer puts
  // them) is read whole instead.
  TreeFile t;
  json header = json::object();
  std::string member;  // the root's member being parsed
  bool streaming = false, buffered = false;
  size_t next_pixel = 0;
  auto on_event = [&](int depth, json::parse_event_t event, json& parsed) {
    if (depth == 1 && event == json::parse_event_t::key) {
      member = parsed.get<std::string>();
      return true;
    }
    if (member == "pixels" && depth == 2 && event == json::parse_event_t::object_end && !buffered) {
      if (!streaming) {
        if (!has_header(header)) {
          buffered = true;  // pixels first: keep them all, read at the end
          return true;
        }
        t = read_header(Value(header, "", file), file);
        streaming = true;
      }
      t.pixels.push_back(
          read_pixel(Value(parsed, "/pixels/" + std::to_string(next_pixel++), file), t));
      return false;  // drop it from the document
    }
    const bool member_done = depth == 1 && (event == json::parse_event_t::value ||
                                            event == json::parse_event_t::object_end ||
                                            event == json::parse_event_t::array_end);
    if (member_done && member != "pixels") header[member] = parsed;
    return true;
  };
  json doc;
  try {
    doc = json::parse(text, on_event);
  } catch (const json::parse_error& e) {
    std::string what = e.what();
    const auto at = what.find("syntax error");
    throw InputError(file, line_and_column(text, e.byte == 0 ? 0 : e.byte - 1),
                     "valid JSON (a ray tree)", at == std::string::npos ? what : what.substr(at));
  } catch (const json::exception& e) {
    // Anything else the parser can throw (a number out of range) is still an input error.
    throw InputError(file, "", "valid JSON (a ray tree)", e.what());
  }
  if (!streaming) {
    // No pixel read yet: an empty or missing "pixels", a file that is not a tree, or pixels
    // before the header. The whole document is there to be read in the usual order.
    const Value root(doc, "", file);
    t = read_header(root, file);
    const Value pixels = root.at("pixels");
    const auto pixel_values = pixels.items();
    for (const auto& p : pixel_values) t.pixels.push_back(read_pixel(p, t));
  }
  if (t.pixels.empty())
    Value(doc, "", file).at("pixels").fail("at least one pixel", "an empty array");
  return t;
}

TreeFile read_tree_file(const std::string& path) {
  // A regular file of bounded size: a FIFO or /dev/zero named as a tree is refused at once.
  const InputFile file(path, "a ray-tree file (from `raystep trace`)", kMaxTreeFileBytes);
  return parse_tree(file.read_all(), path);
}

}  // namespace raystep::inspect
