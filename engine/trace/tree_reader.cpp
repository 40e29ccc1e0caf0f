#include "trace/tree_reader.hpp"

#include <cmath>
#include <fstream>
#include <functional>
#include <iterator>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>

#include "core/error.hpp"
#include "core/input_file.hpp"
#include "core/json_text_check.hpp"
#include "core/text_position.hpp"
#include "scene/json_reader.hpp"  // describe_json, json_pointer_token: the engine's wording
#include "scene/limits.hpp"
#include "trace/tree_pixel_filler.hpp"

namespace raystep {

namespace {

// One pixel's values at a time, as the parser builds them: objects kept as a vector of members
// (ordered_json) rather than a tree of nodes, so a CBOR map of known length takes one
// allocation instead of one a member, and a ray's twenty-odd members are found as fast by a scan.
using json = nlohmann::ordered_json;

// The JSON pointer of `target` inside `node` (appended to `out`), found by walking the value:
// done only for an error message, so that reading a value need not carry its path.
bool find_pointer(const json& node, const json* target, std::string& out) {
  if (&node == target) return true;
  const size_t mark = out.size();
  if (node.is_array()) {
    for (size_t i = 0; i < node.size(); ++i) {
      out += "/" + std::to_string(i);
      if (find_pointer(node[i], target, out)) return true;
      out.resize(mark);
    }
  } else if (node.is_object()) {
    for (const auto& [key, value] : node.items()) {
      out += "/" + json_pointer_token(key);
      if (find_pointer(value, target, out)) return true;
      out.resize(mark);
    }
  }
  return false;
}

// Where the values being read are: the parsed value they belong to (the header, or one pixel),
// that value's pointer in the file, and the file.
struct Where {
  const json& root;
  const std::string& base;
  const std::string& file;
};

// A value of the document that can say where it is; every wrong value becomes an InputError.
class Value {
 public:
  Value(const json& j, const Where& where) : j_(&j), where_(&where) {}

  const json& raw() const { return *j_; }
  std::string pointer() const {
    std::string p = where_->base;
    find_pointer(where_->root, j_, p);
    return p;
  }

  [[noreturn]] void fail(const std::string& expected) const {
    fail(expected, describe_json(nlohmann::json(*j_)));
  }
  [[noreturn]] void fail(const std::string& expected, const std::string& found) const {
    const std::string p = pointer();
    throw InputError(where_->file, p.empty() ? "/" : p, expected, found);
  }

  bool has(const char* key) const { return j_->is_object() && j_->contains(key); }

  Value at(const char* key) const {
    if (!j_->is_object()) fail("an object");
    auto it = j_->find(key);
    if (it == j_->end()) fail(std::string("a member \"") + key + "\"", "none");
    return Value(*it, *where_);
  }
  std::optional<Value> get(const char* key) const {
    if (!has(key)) return std::nullopt;
    return at(key);
  }

  std::vector<Value> items() const {
    if (!j_->is_array()) fail("an array");
    std::vector<Value> out;
    out.reserve(j_->size());
    for (const json& e : *j_) out.emplace_back(e, *where_);
    return out;
  }
  std::vector<Value> items(size_t count, const std::string& what) const {
    if (!j_->is_array() || j_->size() != count) fail(what);
    return items();
  }
  // Element i of an array already known to have it (no list made: vectors are read by the
  // hundred thousand).
  Value item(size_t i) const { return Value((*j_)[i], *where_); }
  size_t size() const { return j_->size(); }

  double number() const {
    if (!j_->is_number()) fail("a number");
    const double x = j_->get<double>();
    if (!std::isfinite(x)) fail("a finite number");
    return x;
  }
  // The writer stores non-finite numbers as null (JSON has no infinity).
  double number_or_null(double if_null) const {
    if (j_->is_null()) return if_null;
    return number();
  }
  int64_t integer(int64_t lo, int64_t hi) const {
    if (!j_->is_number_integer()) fail("a whole number");
    const int64_t x = j_->is_number_unsigned() && j_->get<uint64_t>() > uint64_t(INT64_MAX)
                          ? INT64_MAX
                          : j_->get<int64_t>();
    if (x < lo || x > hi) {
      fail("a whole number in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    }
    return x;
  }
  bool boolean() const {
    if (!j_->is_boolean()) fail("true or false");
    return j_->get<bool>();
  }
  std::string string() const {
    if (!j_->is_string()) fail("a string");
    return j_->get<std::string>();
  }
  // A path the reader opens and names in its messages: as a scene file's names are bounded
  // (JsonReader::file_name), at most PATH_MAX bytes and without a NUL.
  std::string file_name() const {
    const std::string s = string();
    if (s.size() > static_cast<size_t>(limits::kMaxPathBytes)) {
      fail("a file name of at most " + std::to_string(limits::kMaxPathBytes) + " bytes",
           "a string of " + std::to_string(s.size()) + " bytes");
    }
    if (s.find('\0') != std::string::npos) fail("a file name without a NUL byte (\\u0000)");
    return s;
  }
  std::string one_of(const std::vector<std::string>& names) const {
    if (j_->is_string()) {
      const std::string& s = j_->get_ref<const std::string&>();
      for (const auto& n : names) {
        if (s == n) return s;
      }
    }
    std::string list;
    for (const auto& n : names) list += (list.empty() ? "" : ", ") + std::string("\"") + n + "\"";
    fail("one of " + list);
  }
  // The value one of the table's names means (a stage, a kind of ray, ...).
  template <class T, size_t N>
  T named(const NameTable<T, N>& table) const {
    if (j_->is_string()) {
      if (auto v = value_in(table, j_->get_ref<const std::string&>())) return *v;
    }
    return *value_in(table, one_of(names_in(table)));
  }
  Vec3 vec3() const {
    if (!j_->is_array() || j_->size() != 3) fail("an array of 3 numbers [x, y, z]");
    const double nan = std::numeric_limits<double>::quiet_NaN();
    return {item(0).number_or_null(nan), item(1).number_or_null(nan), item(2).number_or_null(nan)};
  }
  Vec2 vec2() const {
    if (!j_->is_array() || j_->size() != 2) fail("an array of 2 numbers");
    const double nan = std::numeric_limits<double>::quiet_NaN();
    return {item(0).number_or_null(nan), item(1).number_or_null(nan)};
  }

 private:
  const json* j_;
  const Where* where_;
};

constexpr int64_t kMaxIndex = std::numeric_limits<int32_t>::max();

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
  const Value corners = s.at("vertices");
  if (!corners.raw().is_array() || corners.size() != 3) corners.fail("an array of 3 vertices");
  for (int i = 0; i < 3; ++i) (*vertices)[i] = corners.item(i).vec3();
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
  n.start.kind = v.at("kind").named(kRayKindNames);
  n.start.generation = static_cast<int>(v.at("generation").integer(0, 1000000));
  n.start.ray.origin = v.at("origin").vec3();
  n.start.ray.direction = v.at("direction").vec3();
  const Value rows = v.at("frame");
  if (!rows.raw().is_array() || rows.size() != 3) rows.fail("3 rows of 4 numbers");
  for (int r = 0; r < 3; ++r) {
    const Value row = rows.item(r);
    if (!row.raw().is_array() || row.size() != 4) row.fail("a row of 4 numbers");
    for (int c = 0; c < 4; ++c) (*frame)[r * 4 + c] = row.item(c).number();
  }
  n.start.frame = Frame::from_rows(*frame);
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
  const Value tested = traversal.at("spheres_tested");
  if (tested.raw().is_binary()) {  // packed by the parser (PixelByPixel::PackedPairs)
    const auto& bytes = tested.raw().get_binary();
    n.spheres_tested.reserve(bytes.size() / 5);
    for (size_t i = 0; i + 5 <= bytes.size(); i += 5) {
      uint32_t id = 0;
      for (int k = 0; k < 4; ++k) id |= uint32_t(bytes[i + k]) << (8 * k);
      n.spheres_tested.push_back({id, bytes[i + 4] != 0});
    }
  }
  if (!tested.raw().is_array() && !tested.raw().is_binary()) tested.fail("an array");
  if (tested.raw().is_array()) n.spheres_tested.reserve(tested.size());
  for (size_t k = 0; tested.raw().is_array() && k < tested.size(); ++k) {
    const Value t = tested.item(k);
    if (!t.raw().is_array() || t.size() != 2) t.fail("a pair [sphere id, hit]");
    n.spheres_tested.push_back(
        {static_cast<uint32_t>(t.item(0).integer(0, kMaxIndex)), t.item(1).boolean()});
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

// What is wrong in a sample's references, found on the model: the ray, the member of it (and
// the element and member inside that) at fault, and what was expected there.
struct SampleProblem {
  int ray = 0;
  const char* member = "";
  int item = -1;                 // an element of that member, or -1
  const char* inside = nullptr;  // a member of that element, or none
  std::string expected;
};

// The references inside one sample: ids, parents, children, feelers, lights, objects. The
// spheres are checked once the whole file is read (check_spheres): version 2 lists them last.
// Finds the first problem, so that the fast reader (which only asks whether there is one) and
// the careful one (which tells it) agree.
std::optional<SampleProblem> first_problem(const Sample& s, const TreeFile& t) {
  const int n = static_cast<int>(s.rays.size());
  for (int i = 0; i < n; ++i) {
    const RayNode& r = s.rays[i];
    auto at = [&](const char* member, std::string expected, int item = -1,
                  const char* inside = nullptr) {
      return SampleProblem{i, member, item, inside, std::move(expected)};
    };
    if (r.id != i) return at("id", "id " + std::to_string(i) + " (a ray's id is its index)");
    if (i == 0 && (r.start.parent != -1 || r.start.kind != RayKind::primary)) {
      return at("parent", "-1 (the first ray of a sample is its primary ray)");
    }
    if (i > 0 && (r.start.parent < 0 || r.start.parent >= n)) {
      return at("parent", "the id of a ray of this sample (0 to " + std::to_string(n - 1) + ")");
    }
    if (i > 0 && r.start.kind == RayKind::primary)
      return at("kind", "a secondary kind (only ray 0 is primary)");
    for (size_t c = 0; c < r.children.size(); ++c) {
      const int child = r.children[c];
      if (child >= n || s.rays[child].start.parent != i) {
        return at("children", "the id of a ray whose parent is " + std::to_string(i),
                  static_cast<int>(c));
      }
    }
    for (size_t l = 0; l < r.lights.size(); ++l) {
      const LightRecord& term = r.lights[l];
      if (term.light >= static_cast<int>(t.lights.size())) {
        return at("lights",
                  "a light of the header (0 to " + std::to_string(int(t.lights.size()) - 1) + ")",
                  static_cast<int>(l), "light");
      }
      if (term.feeler >= n ||
          (term.feeler >= 0 && s.rays[term.feeler].start.kind != RayKind::shadow)) {
        return at("lights", "the id of a shadow ray of this sample, or null", static_cast<int>(l),
                  "feeler");
      }
    }
    if (r.surface) {
      if (r.surface->object >= t.objects.size()) {
        return at(
            "surface",
            "an object of the header (0 to " + std::to_string(int(t.objects.size()) - 1) + ")", -1,
            "object");
      }
      if (r.surface->material >= t.materials.size()) {
        return at(
            "surface",
            "a material of the header (0 to " + std::to_string(int(t.materials.size()) - 1) + ")",
            -1, "material");
      }
      if (r.surface->triangle >= t.triangle_count) {
        return at(
            "surface",
            "a triangle below the header's triangle_count " + std::to_string(t.triangle_count), -1,
            "triangle");
      }
    }
  }
  return std::nullopt;
}

// The same, told as an InputError at the value at fault (`rays` is the sample's "rays").
void check_sample(const Value& rays, const Sample& s, const TreeFile& t) {
  const auto problem = first_problem(s, t);
  if (!problem) return;
  Value at = rays.item(static_cast<size_t>(problem->ray)).at(problem->member);
  if (problem->item >= 0) at = at.item(static_cast<size_t>(problem->item));
  if (problem->inside != nullptr) at = at.at(problem->inside);
  at.fail(problem->expected);
}

// The header: everything but the pixels and the spheres (options, camera, lights, objects,
// materials, what the sphere tree holds). `root` holds at least those members.
TreeFile read_header(const Value& root, const std::string& file, TreeEncoding encoding) {
  const char* what = encoding == TreeEncoding::cbor ? "a CBOR map" : "a JSON object";
  if (!root.raw().is_object())
    root.fail(std::string(what) + " (a ray tree written by `raystep trace`)");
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
  const bool known = version.raw().is_number_integer() &&
                     version.raw().get<int64_t>() >= kOldestRayTreeFormatVersion &&
                     version.raw().get<int64_t>() <= kRayTreeFormatVersion;
  if (!known) {
    version.fail("version " + std::to_string(kOldestRayTreeFormatVersion) + " or " +
                 std::to_string(kRayTreeFormatVersion) +
                 " (the versions this raystep-inspect reads)");
  }

  TreeFile t;
  t.path = file;
  t.encoding = encoding;
  t.version = static_cast<int>(version.raw().get<int64_t>());
  t.scene = root.at("scene").file_name();  // bounded: it goes into messages, and is opened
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
  if (t.version >= 2) {
    const Value tree = root.at("sphere_tree");
    t.sphere_content = tree.at("spheres").named(kSphereTreeContentNames);
    t.sphere_count = static_cast<uint32_t>(tree.at("count").integer(0, kMaxIndex));
  }
  return t;
}

// The sphere tree's nodes the file lists: in version 1 all of them, before the pixels, each id
// its index; in version 2 those "sphere_tree" says, after the pixels, ids rising.
void read_spheres(const Value& root, TreeFile* t) {
  const Value list = root.at("spheres");
  const auto spheres = list.items();
  if (t->version < 2) {
    t->sphere_content = SphereTreeContent::all;
    t->sphere_count = static_cast<uint32_t>(std::min<size_t>(spheres.size(), kMaxIndex));
  }
  if (t->sphere_content == SphereTreeContent::none && !spheres.empty())
    list.fail("no spheres (the header's sphere_tree says \"none\")");
  if (t->sphere_content == SphereTreeContent::all && spheres.size() != t->sphere_count)
    list.fail("the " + std::to_string(t->sphere_count) +
              " spheres of the tree (the header's sphere_tree says \"all\")");
  int64_t previous = -1;
  for (size_t i = 0; i < spheres.size(); ++i) {
    const Value& s = spheres[i];
    const Value id_value = s.at("id");
    int64_t id = 0;
    if (t->sphere_content == SphereTreeContent::all) {
      if (id_value.integer(0, kMaxIndex) != static_cast<int64_t>(i))
        id_value.fail("id " + std::to_string(i));
      id = static_cast<int64_t>(i);
    } else {
      id = id_value.integer(previous + 1, int64_t(t->sphere_count) - 1);
    }
    previous = id;
    TreeSphere sp;
    sp.center = s.at("center").vec3();
    sp.radius = s.at("radius").number();
    sp.level = static_cast<int>(s.at("level").integer(0, 1000000));
    sp.first_child = static_cast<uint32_t>(s.at("first_child").integer(0, kMaxIndex));
    sp.child_count = static_cast<uint32_t>(s.at("child_count").integer(0, 8));
    const Value own = s.at("triangles");
    if (!own.raw().is_array()) own.fail("an array of triangle ids");
    sp.triangle_count = own.raw().size();
    // Ids rise and each is listed, so the vector grows no larger than the file.
    t->spheres.resize(static_cast<size_t>(id) + 1);
    t->spheres[static_cast<size_t>(id)] = sp;
  }
}

// Every sphere a ray tested is one of the tree, and one the file lists unless it lists none.
void check_spheres(const TreeFile& t) {
  for (const PixelTree& p : t.pixels) {
    for (size_t s = 0; s < p.samples.size(); ++s) {
      const auto& rays = p.samples[s].rays;
      for (size_t r = 0; r < rays.size(); ++r) {
        const auto& tested = rays[r].spheres_tested;
        for (size_t k = 0; k < tested.size(); ++k) {
          const uint32_t id = tested[k].first;
          std::string expected;
          if (t.version < 2 && id >= t.spheres.size()) {
            expected = t.spheres.empty() ? std::string("no sphere (the header lists none)")
                                         : "a sphere of the header (0 to " +
                                               std::to_string(t.spheres.size() - 1) + ")";
          } else if (id >= t.sphere_count) {
            expected = t.sphere_count == 0 ? std::string("no sphere (no sphere tree was used)")
                                           : "a sphere of the tree (0 to " +
                                                 std::to_string(t.sphere_count - 1) + ")";
          } else if (t.sphere_content != SphereTreeContent::none &&
                     (id >= t.spheres.size() || !t.spheres[id].recorded())) {
            expected = "a sphere that \"spheres\" lists (every sphere a ray tested is listed)";
          }
          if (!expected.empty()) {
            throw InputError(t.path,
                             p.where + "/samples/" + std::to_string(s) + "/rays/" +
                                 std::to_string(r) + "/traversal/spheres_tested/" +
                                 std::to_string(k) + "/0",
                             expected, "number " + std::to_string(id));
          }
        }
      }
    }
  }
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
    if (!rays.raw().is_array()) rays.fail("an array");
    if (rays.size() == 0) rays.fail("at least one ray (the primary ray)", "an empty array");
    s.rays.reserve(rays.size());
    s.frames.resize(rays.size());
    s.vertices.resize(rays.size());
    for (size_t i = 0; i < rays.size(); ++i)
      s.rays.push_back(read_ray(rays.item(i), &s.frames[i], &s.vertices[i]));
    s.rays.front().start.pixel = s.point;
    check_sample(rays, s, t);
    pt.samples.push_back(std::move(s));
  }
  return pt;
}

// The members a header must have before the pixels can be read one by one (the writer puts
// them all before "pixels"; version 2 puts the spheres after them).
bool has_header(const json& root) {
  if (!root.is_object()) return false;
  for (const char* key :
       {"format", "version", "scene", "command", "options", "camera", "image", "background",
        "ambient", "lights", "objects", "materials", "triangle_count"}) {
    if (!root.contains(key)) return false;
  }
  return root.contains("spheres") || root.contains("sphere_tree");
}

// Builds the document from the parser's events (nlohmann's SAX interface, the same for JSON
// and CBOR), except that each element of the root's "pixels" is handed to `on_pixel` as soon as
// it is complete and then dropped. So memory holds the header and one pixel's values, never
// the whole document's (about ten times the file). A file whose pixels come before its header
// (not as the writer puts them) keeps them and is read whole at the end.
//
// Reading fast, a pixel's events go instead to a PixelFiller (tree_pixel_filler.hpp) that
// `begin_direct` gives, which fills the model with no values in between.
class PixelByPixel {
 public:
  using OnPixel = std::function<bool(json& pixel, size_t index)>;  // false: keep it
  // The filler for the pixel about to start, or null to build its values.
  using BeginDirect = std::function<PixelFiller*()>;
  using OnDirectPixel = std::function<void(PixelTree&& pixel, size_t index)>;
  PixelByPixel(const std::string& file, const std::string& bytes, TreeEncoding encoding,
               OnPixel on_pixel, BeginDirect begin_direct = {}, OnDirectPixel on_direct = {})
      : file_(file),
        bytes_(bytes),
        encoding_(encoding),
        on_pixel_(std::move(on_pixel)),
        begin_direct_(std::move(begin_direct)),
        on_direct_(std::move(on_direct)) {}

  json& document() { return root_; }

  // The parser's events. Inside a ray's "spheres_tested", pairs [id, hit] are packed as they
  // come (see PackedPairs); anything else there unpacks them and is built as usual.
  bool null() {
    if (direct_) return forward([&] { direct_->null(); });
    if (pairs_.active) pairs_.unpack(*this);
    return add(nullptr);
  }
  bool boolean(bool b) {
    if (direct_) return forward([&] { direct_->boolean(b); });
    if (pairs_.active && pairs_.boolean(b)) return true;
    if (pairs_.active) pairs_.unpack(*this);
    return add(b);
  }
  bool number_integer(json::number_integer_t x) {
    if (direct_) return forward([&] { direct_->integer(x); });
    if (pairs_.active) pairs_.unpack(*this);
    return add(x);
  }
  bool number_unsigned(json::number_unsigned_t x) {
    if (direct_) return forward([&] { direct_->unsigned_integer(x); });
    if (pairs_.active && pairs_.id(x)) return true;
    if (pairs_.active) pairs_.unpack(*this);
    return add(x);
  }
  bool number_float(json::number_float_t x, const std::string&) {
    if (direct_) return forward([&] { direct_->floating(x); });
    if (pairs_.active) pairs_.unpack(*this);
    return add(x);
  }
  bool string(std::string& s) {
    if (direct_) return forward([&] { direct_->string(s); });
    if (pairs_.active) pairs_.unpack(*this);
    return add(std::move(s));
  }
  bool binary(json::binary_t&) {
    if (direct_) throw NotSure{};
    fail_here("a value of the ray-tree schema (numbers, strings, arrays, maps)",
              "a CBOR byte string");
  }
  bool start_object(std::size_t length) {
    if (direct_) return forward([&] { direct_->start_object(); });
    if (pixels_ && stack_.back() == pixels_ && begin_direct_ && (direct_ = begin_direct_())) {
      direct_->start_object();
      return true;
    }
    if (pairs_.active) pairs_.unpack(*this);
    return open(json::object(), length);
  }
  bool start_array(std::size_t length) {
    if (direct_) return forward([&] { direct_->start_array(); });
    if (pairs_.active && pairs_.start()) return true;
    if (pairs_.active) pairs_.unpack(*this);
    if (pixels_ && stack_.size() > 2 && key_ == "spheres_tested" && stack_.back()->is_object()) {
      pairs_.begin();
      return true;
    }
    const bool pixels = stack_.size() == 1 && key_ == "pixels";
    open(json::array(), length);
    if (pixels) pixels_ = stack_.back();
    return true;
  }
  bool key(std::string& k) {
    if (direct_) return forward([&] { direct_->key(k); });
    key_ = std::move(k);
    return true;
  }
  bool end_object() {
    if (direct_) return forward([&] { direct_->end_object(); });
    if (pairs_.active) pairs_.unpack(*this);
    return close();
  }
  bool end_array() {
    if (direct_) return forward([&] { direct_->end_array(); });
    if (pairs_.active) {
      if (pairs_.end()) return true;
      if (!pairs_.open) {  // the end of "spheres_tested": all of it was pairs
        add(json::binary(std::move(pairs_.packed)));
        pairs_ = PackedPairs{};
        return true;
      }
      pairs_.unpack(*this);
    }
    return close();
  }
  bool parse_error(std::size_t position, const std::string&, const nlohmann::detail::exception& e) {
    const std::string what = e.what();
    const auto at = what.find("syntax error");
    const std::string found = at == std::string::npos ? what : what.substr(at);
    if (encoding_ == TreeEncoding::cbor) {
      throw InputError(file_, "byte " + std::to_string(position), "valid CBOR (a ray tree)", found);
    }
    throw InputError(file_, line_and_column(bytes_, position == 0 ? 0 : position - 1),
                     "valid JSON (a ray tree)", found);
  }

 private:
  // Hands an event to the filler; once its pixel's object has closed, the pixel is done.
  template <class Event>
  bool forward(Event&& event) {
    event();
    if (direct_->finished()) {
      on_direct_(direct_->take(), next_pixel_++);
      direct_ = nullptr;
    }
    return true;
  }

  // Places a new value where the parser is: the root, the next element of the open array, or
  // the open object's member just named.
  json* place(json&& v) {
    if (stack_.empty()) {
      root_ = std::move(v);
      return &root_;
    }
    json& top = *stack_.back();
    if (top.is_array()) {
      top.push_back(std::move(v));
      return &top.back();
    }
    auto [it, added] = top.emplace(std::move(key_), std::move(v));
    // JSON text was checked for this before parsing (check_json_text); CBOR is checked here.
    if (!added) {
      fail_here("each member name once in an object", "\"" + it.key() + "\" again",
                "/" + json_pointer_token(it.key()));
    }
    return &it.value();
  }
  bool add(json&& v) {
    place(std::move(v));
    if (!stack_.empty() && stack_.back() == pixels_) pixel_done();
    return true;
  }
  // `length` is the array's length when the encoding gives it (CBOR), else unknown (huge):
  // a short array gets its room at once, a long one grows as it is filled.
  bool open(json&& container, std::size_t length) {
    if (static_cast<int>(stack_.size()) >= kMaxTreeJsonDepth) {
      fail_here("values nested at most " + std::to_string(kMaxTreeJsonDepth) + " deep",
                "deeper nesting");
    }
    json* c = place(std::move(container));
    if (c->is_array()) c->get_ref<json::array_t&>().reserve(length <= 64 ? length : 4);
    if (c->is_object() && length <= 64) c->get_ref<json::object_t&>().reserve(length);
    stack_.push_back(c);
    return true;
  }
  bool close() {
    if (stack_.back() == pixels_) pixels_ = nullptr;
    stack_.pop_back();
    if (!stack_.empty() && stack_.back() == pixels_) pixel_done();
    return true;
  }
  void pixel_done() {
    if (on_pixel_(pixels_->back(), next_pixel_++)) pixels_->erase(pixels_->size() - 1);
  }
  [[noreturn]] void fail_here(const std::string& expected, const std::string& found,
                              const std::string& member = "") {
    std::string pointer;
    if (!stack_.empty()) find_pointer(root_, stack_.back(), pointer);
    pointer += member;
    if (pointer.empty()) pointer = "/";
    throw InputError(file_, pointer, expected, found);
  }

  // A ray tested hundreds of spheres, each a pair [id, hit]: as JSON values they would be most
  // of the document (three allocations a pair). So while they come as expected they are packed
  // into bytes, 4 for the id and 1 for hit, and "spheres_tested" becomes one binary value (which
  // neither JSON nor, here, CBOR can hold otherwise); read_ray unpacks it. At anything else
  // they are turned back into arrays, and the usual checks report it.
  struct PackedPairs {
    bool active = false;  // inside a "spheres_tested" of a pixel
    bool open = false;    // inside one pair
    int seen = 0;         // values of the open pair: 0, 1 (the id) or 2 (and hit)
    uint32_t id_value = 0;
    bool hit_value = false;
    std::vector<uint8_t> packed;

    void begin() { *this = PackedPairs{}, active = true; }
    bool start() {
      if (open) return false;
      open = true;
      seen = 0;
      return true;
    }
    bool id(uint64_t x) {
      if (!open || seen != 0 || x > uint64_t(std::numeric_limits<int32_t>::max())) return false;
      id_value = static_cast<uint32_t>(x);
      seen = 1;
      return true;
    }
    bool boolean(bool b) {
      if (!open || seen != 1) return false;
      hit_value = b;
      seen = 2;
      return true;
    }
    bool end() {
      if (!open || seen != 2) return false;
      for (int k = 0; k < 4; ++k) packed.push_back(static_cast<uint8_t>(id_value >> (8 * k)));
      packed.push_back(hit_value ? 1 : 0);
      open = false;
      return true;
    }
    // Builds what was packed as ordinary values, and the open pair so far; packing stops.
    bool unpack(PixelByPixel& b) {
      PackedPairs me = std::move(*this);
      *this = PackedPairs{};
      b.open(json::array(), me.packed.size() / 5);
      for (size_t i = 0; i + 5 <= me.packed.size(); i += 5) {
        uint32_t v = 0;
        for (int k = 0; k < 4; ++k) v |= uint32_t(me.packed[i + k]) << (8 * k);
        b.add(json::array({v, me.packed[i + 4] != 0}));
      }
      if (me.open) {
        b.open(json::array(), 2);
        if (me.seen >= 1) b.add(me.id_value);
        if (me.seen >= 2) b.add(me.hit_value);
      }
      return true;
    }
  };

  const std::string& file_;
  const std::string& bytes_;
  TreeEncoding encoding_;
  PackedPairs pairs_;
  OnPixel on_pixel_;
  BeginDirect begin_direct_;
  OnDirectPixel on_direct_;
  PixelFiller* direct_ = nullptr;  // the filler of the pixel being parsed, when reading fast
  json root_;
  std::vector<json*> stack_;  // the arrays and objects being filled, outermost first
  std::string key_;           // the member of the innermost object being parsed
  json* pixels_ = nullptr;    // the root's "pixels" while it is being parsed
  size_t next_pixel_ = 0;
};

// Fast: each pixel filled straight from the parser's events, and NotSure at anything
// doubtful. Careful: each pixel's values built, then read, and every mistake told.
enum class Reading { fast, careful };

// Reads the document that `run_parser(sax)` parses into a TreeFile, pixel by pixel. `text` is
// the JSON text (for the line and column of a syntax error), or empty for CBOR.
template <class RunParser>
TreeFile read_document_once(const std::string& file, TreeEncoding encoding, const std::string& text,
                            RunParser&& run_parser, Reading reading) {
  TreeFile t;
  bool streaming = false, buffered = false;
  const std::string empty_base;
  json* document = nullptr;
  auto on_pixel = [&](json& pixel, size_t index) {
    if (buffered) return false;
    if (!streaming) {
      if (!has_header(*document)) {
        buffered = true;  // pixels first: keep them all, read at the end
        return false;
      }
      const Where header{*document, empty_base, file};
      t = read_header(Value(*document, header), file, encoding);
      streaming = true;
    }
    const std::string base = "/pixels/" + std::to_string(index);
    const Where where{pixel, base, file};
    t.pixels.push_back(read_pixel(Value(pixel, where), t));
    return true;  // drop it from the document
  };
  std::optional<PixelFiller> filler;
  auto begin_direct = [&]() -> PixelFiller* {
    if (reading == Reading::careful || buffered) return nullptr;
    if (!streaming) {
      if (!has_header(*document)) return nullptr;  // the careful way keeps the pixels
      const Where header{*document, empty_base, file};
      t = read_header(Value(*document, header), file, encoding);
      streaming = true;
    }
    filler.emplace(t.camera.width, t.camera.height);
    return &*filler;
  };
  auto on_direct = [&](PixelTree&& pixel, size_t index) {
    for (const Sample& s : pixel.samples) {
      if (first_problem(s, t)) throw NotSure{};
    }
    pixel.where = "/pixels/" + std::to_string(index);
    t.pixels.push_back(std::move(pixel));
  };
  PixelByPixel sax(file, text, encoding, on_pixel, begin_direct, on_direct);
  document = &sax.document();
  try {
    run_parser(sax);
  } catch (const json::exception& e) {
    // Anything else the parser can throw (a number out of range) is still an input error.
    throw InputError(
        file, "",
        encoding == TreeEncoding::cbor ? "valid CBOR (a ray tree)" : "valid JSON (a ray tree)",
        e.what());
  }
  const json& doc = *document;
  const Where whole{doc, empty_base, file};
  const Value root(doc, whole);
  if (!streaming) {
    // No pixel read yet: an empty or missing "pixels", a file that is not a tree, or pixels
    // before the header. The whole document is there to be read in the usual order.
    t = read_header(root, file, encoding);
    const Value pixels = root.at("pixels");
    const auto pixel_values = pixels.items();
    for (size_t i = 0; i < pixel_values.size(); ++i) {
      const std::string base = "/pixels/" + std::to_string(i);
      const Where where{pixel_values[i].raw(), base, file};
      t.pixels.push_back(read_pixel(Value(pixel_values[i].raw(), where), t));
    }
  }
  read_spheres(root, &t);
  if (t.pixels.empty()) root.at("pixels").fail("at least one pixel", "an empty array");
  check_spheres(t);
  return t;
}

// A good file is read once, fast. Any other is read again, carefully, so that what is wrong
// in it is told by one reader only, in the same words whichever path found it first.
template <class RunParser>
TreeFile read_document(const std::string& file, TreeEncoding encoding, const std::string& text,
                       RunParser&& run_parser) {
  try {
    return read_document_once(file, encoding, text, run_parser, Reading::fast);
  } catch (const NotSure&) {
  } catch (const InputError&) {
  }
  return read_document_once(file, encoding, text, run_parser, Reading::careful);
}

}  // namespace

TreeFile parse_tree(const std::string& bytes, const std::string& file) {
  const TreeEncoding encoding = bytes.empty()
                                    ? TreeEncoding::json
                                    : encoding_of_content(static_cast<unsigned char>(bytes[0]));
  // JSON text gets the same checks as scenes: nesting, NUL bytes, encoding, duplicate names and
  // numbers beyond a double, each at its line and column. CBOR has none of these pitfalls but
  // nesting and duplicates, which the parsing checks.
  if (encoding == TreeEncoding::json) check_json_text(bytes, file, kMaxTreeJsonDepth);
  // The text the messages quote, by reference: `json ? bytes : std::string()` made a copy of
  // the whole file (117 MB more at the peak of reading the showcase's 64x64 region).
  static const std::string no_text;
  const std::string& text = encoding == TreeEncoding::json ? bytes : no_text;
  return read_document(file, encoding, text, [&](PixelByPixel& sax) {
    json::sax_parse(
        bytes, &sax,
        encoding == TreeEncoding::cbor ? json::input_format_t::cbor : json::input_format_t::json);
  });
}

TreeFile read_tree_file(const std::string& path) {
  // A regular file of bounded size: a FIFO or /dev/zero named as a tree is refused at once.
  const InputFile file(path, "a ray-tree file (from `raystep trace`)", kMaxTreeFileBytes);
  const std::string first = file.head(1);
  if (first.empty() ||
      encoding_of_content(static_cast<unsigned char>(first[0])) == TreeEncoding::json)
    return parse_tree(file.read_all(), path);
  // CBOR is parsed straight from the file, never held whole in memory (opened afresh for
  // each reading).
  return read_document(path, TreeEncoding::cbor, std::string(), [&](PixelByPixel& sax) {
    std::ifstream in(file.fd_path(), std::ios::binary);
    if (!in) throw InputError(path, "", "a ray-tree file that can be read", "cannot open it");
    json::sax_parse(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>(), &sax,
                    json::input_format_t::cbor);
  });
}

}  // namespace raystep
