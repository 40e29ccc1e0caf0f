#include "scene/scene_json.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <set>
#include <sstream>

#include "core/did_you_mean.hpp"
#include "core/error.hpp"
#include "core/input_file.hpp"
#include "core/interrupt.hpp"
#include "core/json_text_check.hpp"
#include "core/temp_file.hpp"
#include "core/text_position.hpp"
#include "optics/transparency.hpp"  // kMetalIndex
#include "scene/json_reader.hpp"
#include "scene/limits.hpp"

namespace raystep {

using nlohmann::json;
using ordered = nlohmann::ordered_json;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// ---- reading -------------------------------------------------------------------------------

CameraDescription read_camera(const JsonReader& r) {
  r.warn_unknown({"position", "look_at", "direction", "up", "screen_distance", "screen_width",
                  "width", "height", "moves"});
  CameraDescription c;
  c.position = r.at("position").vec3();
  const bool has_look = r.has("look_at"), has_dir = r.has("direction");
  if (has_look == has_dir) r.fail("exactly one of \"look_at\" and \"direction\"");
  if (has_look) {
    c.look_at = r.at("look_at").vec3();
    if (*c.look_at == c.position) r.at("look_at").fail("a point other than the camera position");
  } else {
    c.direction = r.at("direction").nonzero_vec3();
  }
  if (auto up = r.get("up")) c.up = up->nonzero_vec3();
  c.screen_distance = r.has("screen_distance") ? r.at("screen_distance").positive(1e6) : 1.0;
  c.screen_width = r.has("screen_width") ? r.at("screen_width").positive(1e6) : 1.0;
  c.width = r.integer_or("width", 320, 1, limits::kMaxImageSide);
  c.height = r.integer_or("height", 240, 1, limits::kMaxImageSide);
  if (int64_t{c.width} * c.height > limits::kMaxImagePixels) {
    r.fail("at most " + std::to_string(limits::kMaxImagePixels) + " pixels",
           std::to_string(int64_t{c.width} * c.height));
  }
  if (auto moves = r.get("moves")) {
    for (const auto& m : moves->elements(1000)) {
      if (!m.json().is_object() || m.json().size() != 1) m.fail("an object with one camera move");
      const std::string key = m.json().begin().key();
      const auto kind = value_in(kCameraMoveNames, key);
      if (!kind) m.fail("one of " + quoted_list(names_in(kCameraMoveNames)), "\"" + key + "\"");
      CameraMove move;
      move.kind = *kind;
      const bool turn = move.kind == CameraMove::Kind::turn_right ||
                        move.kind == CameraMove::Kind::turn_up ||
                        move.kind == CameraMove::Kind::roll;
      move.amount =
          turn ? m.at(key.c_str()).number_in(-1e6, 1e6)
               : m.at(key.c_str()).number_in(-limits::kMaxCoordinate, limits::kMaxCoordinate);
      c.moves.push_back(move);
    }
  }
  const Vec3 forward = c.look_at ? *c.look_at - c.position : *c.direction;
  if (glm::length(glm::cross(glm::normalize(forward), glm::normalize(c.up))) < 1e-9) {
    const std::string expected = "an up vector not parallel to the viewing direction";
    if (r.has("up")) r.at("up").fail(expected);
    r.fail(expected + " (the default up is [0, 1, 0]: give \"up\")",
           "a camera looking straight up or down");
  }
  return c;
}

// The light type a name that is none most likely means: a slip of ours ("spto"), or another
// program's name ("point" is what POV-Ray, pbrt, Mitsuba and glTF call an omni light).
std::optional<std::string> meant_light_type(const std::string& written) {
  static const std::vector<std::pair<std::string, std::string>> kOtherNames = {
      {"point", "omni"},
      {"pointlight", "omni"},
      {"omnidirectional", "omni"},
      {"spotlight", "spot"}};
  std::vector<std::string> candidates = light_type_names();
  for (const auto& [other, ours] : kOtherNames) {
    if (edit_distance(written, other) == 0) return ours;
    candidates.push_back(other);
  }
  const auto nearest = did_you_mean(written, candidates);
  if (!nearest) return std::nullopt;
  for (const auto& [other, ours] : kOtherNames) {
    if (*nearest == other) return ours;
  }
  return nearest;
}

LightDescription read_light(const JsonReader& r) {
  LightDescription d;
  if (auto n = r.get("name")) d.name = n->string();
  const auto type = parse_light_type(r.at("type").string());
  if (!type) {
    const JsonReader written = r.at("type");
    const auto meant = meant_light_type(written.string());
    written.fail(
        quoted_alternatives(light_type_names()),
        describe_json(written.json()) + (meant ? "; did you mean \"" + *meant + "\"?" : ""));
  }
  Light& l = d.light;
  l.type = *type;
  // An omni light has no direction or cone: such fields would be silently dropped, so warn.
  if (l.type == LightType::omni)
    r.warn_unknown({"name", "type", "position", "intensity"});
  else
    r.warn_unknown({"name", "type", "position", "direction", "cone_degrees", "intensity"});
  l.position = r.at("position").vec3();
  l.intensity = r.has("intensity") ? r.at("intensity").color() : Color(1.0);
  if (l.type != LightType::omni) {
    l.direction = r.at("direction").nonzero_vec3();  // kept as written; normalised when built
    l.cone = r.at("cone_degrees").positive(90.0) * kDeg;
  }
  return d;
}

MaterialDescription read_material(const JsonReader& r) {
  r.warn_unknown({"name", "color", "ka", "kd", "ks", "kr", "kt", "phong", "smooth", "texture"});
  MaterialDescription d;
  Material& m = d.material;
  m.name = r.at("name").non_empty_string();
  if (auto c = r.get("color")) m.color = c->color();
  m.ka = r.number_or("ka", m.ka, 0.0, 1.0);
  m.kd = r.number_or("kd", m.kd, 0.0, 1.0);
  m.ks = r.number_or("ks", m.ks, 0.0, 1.0);
  m.kr = r.number_or("kr", m.kr, 0.0, 1.0);
  m.kt = r.number_or("kt", m.kt, 0.0, 1.0);
  m.phong = r.number_or("phong", m.phong, 0.0, 10000.0);
  m.smooth = r.boolean_or("smooth", m.smooth);
  if (auto t = r.get("texture")) d.texture = t->file_name();
  // Energy bounds (docs/scene-format.md): the local terms take at most everything, leaving
  // Part = 1 - Ka - Kd - Ks >= 0 for the quality model; Kr + Kt share at most everything.
  constexpr double slack = 1e-9;
  if (m.ka + m.kd + m.ks > 1.0 + slack) {
    r.fail("ka + kd + ks <= 1", "ka + kd + ks = " + std::to_string(m.ka + m.kd + m.ks));
  }
  if (m.kr + m.kt > 1.0 + slack) {
    r.fail("kr + kt <= 1", "kr + kt = " + std::to_string(m.kr + m.kt));
  }
  return d;
}

TransformStep read_step(const JsonReader& r) {
  const std::string steps = quoted_list(names_in(kTransformStepNames));
  if (!r.json().is_object() || r.json().size() != 1) r.fail("an object with one of " + steps);
  const std::string key = r.json().begin().key();
  const auto kind = value_in(kTransformStepNames, key);
  if (!kind) r.fail("one of " + steps, "\"" + key + "\"");
  TransformStep s;
  s.kind = *kind;
  const JsonReader v = r.at(key.c_str());
  switch (s.kind) {
    case TransformStep::Kind::scale:
      if (v.json().is_number()) {
        s.value = Vec3(v.positive(1e6));
      } else {
        s.value = v.vec3();
        for (int k = 0; k < 3; ++k) {
          if (!(s.value[k] > 0) || s.value[k] > 1e6) v.fail("three factors in (0, 1e6]");
        }
      }
      break;
    case TransformStep::Kind::rotate_x:
    case TransformStep::Kind::rotate_y:
    case TransformStep::Kind::rotate_z:
      s.degrees = v.number_in(-1e6, 1e6);
      break;
    case TransformStep::Kind::translate:
      s.value = v.vec3();
      break;
  }
  return s;
}

Shape read_shape(const JsonReader& r) {
  const std::string type = r.at("type").string();
  if (type == "sphere") {
    r.warn_unknown({"type", "center", "radius", "subdivisions"});
    SphereShape s;
    if (auto c = r.get("center")) s.center = c->vec3();
    if (auto x = r.get("radius")) s.radius = x->positive(limits::kMaxCoordinate);
    s.subdivisions = r.integer_or("subdivisions", 3, 0, limits::kMaxSphereSubdivisions);
    return s;
  }
  if (type == "box") {
    r.warn_unknown({"type", "min", "max"});
    BoxShape b;
    b.min = r.at("min").vec3();
    b.max = r.at("max").vec3();
    if (!(b.min.x < b.max.x && b.min.y < b.max.y && b.min.z < b.max.z)) {
      r.at("max").fail("a corner above \"min\" on every axis");
    }
    return b;
  }
  if (type == "plane") {
    r.warn_unknown({"type", "center", "size", "divisions", "checker_material"});
    PlaneShape p;
    if (auto c = r.get("center")) p.center = c->vec3();
    if (auto s = r.get("size")) p.size = s->positive(limits::kMaxCoordinate);
    p.divisions = r.integer_or("divisions", 1, 1, limits::kMaxPlaneDivisions);
    if (auto m = r.get("checker_material")) p.checker_material = m->non_empty_string();
    return p;
  }
  if (type == "cylinder") {
    r.warn_unknown({"type", "base", "radius", "height", "segments", "caps"});
    CylinderShape c;
    if (auto b = r.get("base")) c.base = b->vec3();
    if (auto x = r.get("radius")) c.radius = x->positive(limits::kMaxCoordinate);
    if (auto x = r.get("height")) c.height = x->positive(limits::kMaxCoordinate);
    c.segments = r.integer_or("segments", 32, 3, limits::kMaxCylinderSegments);
    c.caps = r.boolean_or("caps", true);
    return c;
  }
  r.at("type").fail("\"sphere\", \"box\", \"plane\" or \"cylinder\"");
}

InlineMesh read_inline_mesh(const JsonReader& r) {
  r.warn_unknown({"vertices", "normals", "uvs", "triangles", "materials"});
  InlineMesh m;
  const auto max = static_cast<size_t>(limits::kMaxTriangles);
  for (const auto& v : r.at("vertices").elements(max)) m.vertices.push_back(v.vec3());
  if (m.vertices.size() < 3) {
    r.at("vertices").fail("at least 3 vertices", std::to_string(m.vertices.size()));
  }
  const auto count = m.vertices.size();
  if (auto n = r.get("normals")) {
    auto e = n->elements(max);
    if (e.size() != count)
      n->fail("one normal per vertex (" + std::to_string(count) + ")", std::to_string(e.size()));
    for (const auto& v : e) m.normals.push_back(v.nonzero_vec3());  // normalised when built
  }
  if (auto u = r.get("uvs")) {
    auto e = u->elements(max);
    if (e.size() != count)
      u->fail("one uv per vertex (" + std::to_string(count) + ")", std::to_string(e.size()));
    for (const auto& v : e) {
      if (!v.json().is_array() || v.json().size() != 2) v.fail("an array of 2 numbers [u, v]");
      auto uv = v.elements(2);
      m.uvs.push_back({uv[0].number_in(-1e6, 1e6), uv[1].number_in(-1e6, 1e6)});
    }
  }
  auto tris = r.at("triangles").elements(max);
  if (tris.empty()) r.at("triangles").fail("at least one triangle", "none");
  const int last = static_cast<int>(std::min<size_t>(count, INT32_MAX) - 1);
  for (const auto& t : tris) {
    if (!t.json().is_array() || t.json().size() != 3) t.fail("an array of 3 vertex indices");
    auto e = t.elements(3);
    std::array<uint32_t, 3> tri{};
    for (int i = 0; i < 3; ++i) tri[i] = static_cast<uint32_t>(e[i].integer_in(0, last));
    m.triangles.push_back(tri);
  }
  if (auto mats = r.get("materials")) {
    auto e = mats->elements(max);
    if (e.size() != m.triangles.size()) {
      mats->fail("one material name per triangle (" + std::to_string(m.triangles.size()) + ")",
                 std::to_string(e.size()));
    }
    for (const auto& v : e) m.triangle_materials.push_back(v.non_empty_string());
  }
  return m;
}

// An object's "dispersion": exactly one of an Abbe number and Cauchy's B (um^2), anchored at the
// object's refraction_index as n_d. Refused on a metal (its index is not a glass's), and where
// the law would take the index out of (0, kMaxRefractionIndex] somewhere in 400-700 nm.
DispersionDescription read_dispersion(const JsonReader& r, const ObjectDescription& o) {
  if (!r.json().is_object()) r.fail("an object with \"abbe\" or \"cauchy_b\"");
  r.warn_unknown({"abbe", "cauchy_b"});
  if (r.has("abbe") == r.has("cauchy_b")) r.fail("exactly one of \"abbe\" and \"cauchy_b\"");
  DispersionDescription d;
  if (auto v = r.get("abbe")) {
    d.kind = DispersionDescription::Kind::abbe;
    d.value = v->positive(1e6);
  } else {
    d.kind = DispersionDescription::Kind::cauchy_b;
    d.value = r.at("cauchy_b").number_in(0.0, 1e6);
  }
  auto number = [](double x) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.6g", x);
    return std::string(buffer);
  };
  if (o.index() > kMetalIndex) {
    r.fail("no dispersion on a metal (refraction_index above 10000)",
           "refraction_index " + number(o.index()));
  }
  ObjectDescription anchored = o;
  anchored.dispersion = d;
  const Dispersion law = make_dispersion(anchored);
  for (const double nm : {kVisibleMinNm, kVisibleMaxNm}) {
    const double n = law.index_at(nm);
    if (!(n > 0.0 && n <= limits::kMaxRefractionIndex)) {
      r.fail("a dispersion that keeps the index in (0, 1e6] from 400 to 700 nm",
             "index " + number(n) + " at " + number(nm) + " nm");
    }
  }
  return d;
}

ObjectDescription read_object(const JsonReader& r, const std::set<std::string>& materials) {
  r.warn_unknown({"name", "mesh", "shape", "material", "smooth", "transform", "refraction_index",
                  "attenuation", "dispersion"});
  ObjectDescription o;
  if (auto n = r.get("name")) o.name = n->string();
  if (r.has("mesh") == r.has("shape")) r.fail("exactly one of \"mesh\" and \"shape\"");
  if (auto mesh = r.get("mesh")) {
    if (mesh->has("file")) {
      mesh->warn_unknown({"file"});
      o.geometry = MeshFile{mesh->at("file").file_name()};
    } else if (mesh->has("vertices")) {
      o.geometry = read_inline_mesh(*mesh);
    } else {
      mesh->fail("an object with \"file\", or with \"vertices\" and \"triangles\"");
    }
  } else {
    o.geometry = read_shape(r.at("shape"));
  }
  // A mesh file may go without "material": its own materials are used then (build_scene).
  if (r.has("material") || !std::holds_alternative<MeshFile>(o.geometry)) {
    const JsonReader mat = r.at("material");
    o.material = mat.non_empty_string();
    if (!materials.count(o.material)) mat.fail("the name of a material in /materials");
  }
  auto check_name = [&](const JsonReader& at, const std::string& name) {
    if (!materials.count(name))
      at.fail("the name of a material in /materials", "\"" + excerpt(name) + "\"");
  };
  if (auto* shape = std::get_if<Shape>(&o.geometry)) {
    if (auto* p = std::get_if<PlaneShape>(shape); p && !p->checker_material.empty()) {
      check_name(r.at("shape").at("checker_material"), p->checker_material);
    }
  }
  if (auto* m = std::get_if<InlineMesh>(&o.geometry); m && !m->triangle_materials.empty()) {
    const auto places = r.at("mesh").at("materials").elements(m->triangle_materials.size());
    for (size_t i = 0; i < places.size(); ++i) check_name(places[i], m->triangle_materials[i]);
  }
  if (auto s = r.get("smooth")) o.smooth = s->boolean();
  if (auto t = r.get("transform")) {
    for (const auto& step : t->elements(1000)) o.transform.push_back(read_step(step));
  }
  if (auto n = r.get("refraction_index"))
    o.refraction_index = n->positive(limits::kMaxRefractionIndex);
  o.attenuation = r.number_or("attenuation", 0.0, 0.0, 1e6);
  if (auto disp = r.get("dispersion")) o.dispersion = read_dispersion(*disp, o);
  return o;
}

// nlohmann's own document builder, with a look at the interrupt flag every 65536 values: a
// scene of hundreds of megabytes takes seconds to parse, and one Ctrl-C must stop it then, not
// when the whole file is read.
class InterruptibleDomParser {
 public:
  using Dom = nlohmann::detail::json_sax_dom_parser<json>;
  InterruptibleDomParser(json& doc, const std::string& file) : dom_(doc), file_(file) {}

  bool null() { return tick(), dom_.null(); }
  bool boolean(bool b) { return tick(), dom_.boolean(b); }
  bool number_integer(json::number_integer_t x) { return tick(), dom_.number_integer(x); }
  bool number_unsigned(json::number_unsigned_t x) { return tick(), dom_.number_unsigned(x); }
  bool number_float(json::number_float_t x, const std::string& s) {
    return tick(), dom_.number_float(x, s);
  }
  bool string(std::string& s) { return tick(), dom_.string(s); }
  bool binary(json::binary_t& b) { return dom_.binary(b); }
  bool start_object(std::size_t n) { return tick(), dom_.start_object(n); }
  bool key(std::string& k) { return dom_.key(k); }
  bool end_object() { return dom_.end_object(); }
  bool start_array(std::size_t n) { return tick(), dom_.start_array(n); }
  bool end_array() { return dom_.end_array(); }
  template <class Exception>
  bool parse_error(std::size_t position, const std::string& last, const Exception& e) {
    return dom_.parse_error(position, last, e);  // throws e, as json::parse does
  }

 private:
  void tick() {
    if ((++values_ & 0xffff) == 0 && interrupt_requested()) {
      throw InputError(file_, "", "the scene file to be read", "interrupted");
    }
  }
  Dom dom_;
  const std::string& file_;
  uint64_t values_ = 0;
};

}  // namespace

SceneDescription parse_scene_description(const std::string& text, const std::string& file,
                                         std::vector<std::string>* warnings) {
  // Depth, duplicate names, NUL bytes, encoding and huge numbers are found in the text first,
  // each at its own line and column (core/json_text_check.hpp).
  check_json_text(text, file, kMaxSceneJsonDepth);
  json doc;
  try {
    InterruptibleDomParser parser(doc, file);
    json::sax_parse(text, &parser);
  } catch (const json::out_of_range& e) {
    // A number too large for a double: check_json_text has found it already, at its place;
    // this is the fallback, should the parser ever disagree with it about a number.
    const std::string what = e.what();
    const auto q1 = what.find('\''), q2 = what.rfind('\'');
    const std::string literal =
        q1 != std::string::npos && q2 > q1 ? what.substr(q1 + 1, q2 - q1 - 1) : "";
    const size_t at = literal.empty() ? std::string::npos : text.find(literal);
    throw InputError(file, at == std::string::npos ? "a number" : line_and_column(text, at),
                     "a number that fits in a double (magnitude below 1.8e308)",
                     literal.empty() ? what : literal);
  } catch (const json::parse_error& e) {
    // e.what() reads "[json.exception.parse_error.101] parse error at line 3, column 5: ...";
    // keep the explanation after the last ": " and give the place ourselves.
    std::string what = e.what();
    const auto colon = what.find("syntax error");
    const std::string detail = colon == std::string::npos ? what : what.substr(colon);
    throw InputError(file, line_and_column(text, e.byte == 0 ? 0 : e.byte - 1), "valid JSON",
                     detail);
  }
  const JsonReader root(doc, "", file, warnings);
  if (!doc.is_object()) root.fail("a JSON object (a scene)");
  // "$schema" names the JSON Schema an editor checks the file against (docs/scene.schema.json).
  root.warn_unknown({"$schema", "format", "version", "camera", "background", "ambient", "lights",
                     "materials", "objects", "scene_move"});
  if (auto f = root.get("format"); f && f->string() != "raystep-scene") {
    f->fail("\"raystep-scene\"");
  }
  const int version = root.at("version").integer_in(0, 1000000);
  if (version != kSceneFormatVersion) {
    root.at("version").fail("version " + std::to_string(kSceneFormatVersion));
  }

  SceneDescription s;
  s.file = file;
  s.camera = read_camera(root.at("camera"));
  if (auto b = root.get("background")) s.background = b->color();
  if (auto a = root.get("ambient")) s.ambient = a->color();
  if (auto lights = root.get("lights")) {
    for (const auto& l : lights->elements(1000)) s.lights.push_back(read_light(l));
  }
  std::set<std::string> names;
  for (const auto& m : root.at("materials").elements(100000)) {
    s.materials.push_back(read_material(m));
    if (!names.insert(s.materials.back().material.name).second) {
      m.at("name").fail("a material name not used before");
    }
  }
  auto objects = root.at("objects").elements(100000);
  for (const auto& o : objects) s.objects.push_back(read_object(o, names));
  if (auto move = root.get("scene_move")) {
    move->warn_unknown({"transform", "move_lights"});
    for (const auto& step : move->at("transform").elements(1000))
      s.scene_move.transform.push_back(read_step(step));
    s.scene_move.move_lights = move->boolean_or("move_lights", false);
  }
  return s;
}

SceneDescription load_scene_description(const std::string& path,
                                        std::vector<std::string>* warnings) {
  // Only a regular file, and one of a bounded size (core/input_file.hpp). Running out of
  // memory while parsing a file within that size still ends as a message naming the file.
  const InputFile file(path, "a scene file", limits::kMaxSceneFileBytes);
  try {
    return parse_scene_description(file.read_all(), path, warnings);
  } catch (const std::bad_alloc&) {
    throw InputError(path, "",
                     "a scene that fits in memory (files up to " +
                         byte_count_words(limits::kMaxSceneFileBytes) + ")",
                     "out of memory while reading a file of " + byte_count_words(file.size()));
  }
}

// ---- writing -------------------------------------------------------------------------------

namespace {

ordered vec(const Vec3& v) { return ordered::array({v.x, v.y, v.z}); }

ordered write_shape(const Shape& shape) {
  ordered j;
  std::visit(
      [&](const auto& s) {
        using T = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<T, SphereShape>) {
          j = {{"type", "sphere"},
               {"center", vec(s.center)},
               {"radius", s.radius},
               {"subdivisions", s.subdivisions}};
        } else if constexpr (std::is_same_v<T, BoxShape>) {
          j = {{"type", "box"}, {"min", vec(s.min)}, {"max", vec(s.max)}};
        } else if constexpr (std::is_same_v<T, PlaneShape>) {
          j = {{"type", "plane"},
               {"center", vec(s.center)},
               {"size", s.size},
               {"divisions", s.divisions}};
          if (!s.checker_material.empty()) j["checker_material"] = s.checker_material;
        } else {
          j = {{"type", "cylinder"}, {"base", vec(s.base)},    {"radius", s.radius},
               {"height", s.height}, {"segments", s.segments}, {"caps", s.caps}};
        }
      },
      shape);
  return j;
}

ordered write_inline(const InlineMesh& m) {
  ordered j;
  ordered v = ordered::array();
  for (const auto& p : m.vertices) v.push_back(vec(p));
  j["vertices"] = v;
  if (!m.normals.empty()) {
    ordered n = ordered::array();
    for (const auto& p : m.normals) n.push_back(vec(p));
    j["normals"] = n;
  }
  if (!m.uvs.empty()) {
    ordered u = ordered::array();
    for (const auto& p : m.uvs) u.push_back({p.x, p.y});
    j["uvs"] = u;
  }
  ordered t = ordered::array();
  for (const auto& tri : m.triangles) t.push_back({tri[0], tri[1], tri[2]});
  j["triangles"] = t;
  if (!m.triangle_materials.empty()) j["materials"] = m.triangle_materials;
  return j;
}

ordered write_transform(const Transform& steps) {
  ordered t = ordered::array();
  for (const auto& step : steps) {
    ordered e;
    if (step.kind == TransformStep::Kind::rotate_x || step.kind == TransformStep::Kind::rotate_y ||
        step.kind == TransformStep::Kind::rotate_z) {
      e[name_in(kTransformStepNames, step.kind)] = step.degrees;
    } else {
      e[name_in(kTransformStepNames, step.kind)] = vec(step.value);
    }
    t.push_back(e);
  }
  return t;
}

}  // namespace

std::string scene_description_to_json(const SceneDescription& s) {
  ordered root;
  root["format"] = "raystep-scene";
  root["version"] = kSceneFormatVersion;

  ordered cam;
  cam["position"] = vec(s.camera.position);
  if (s.camera.look_at) cam["look_at"] = vec(*s.camera.look_at);
  if (s.camera.direction) cam["direction"] = vec(*s.camera.direction);
  cam["up"] = vec(s.camera.up);
  cam["screen_distance"] = s.camera.screen_distance;
  cam["screen_width"] = s.camera.screen_width;
  cam["width"] = s.camera.width;
  cam["height"] = s.camera.height;
  if (!s.camera.moves.empty()) {
    ordered moves = ordered::array();
    for (const auto& m : s.camera.moves) {
      moves.push_back({{name_in(kCameraMoveNames, m.kind), m.amount}});
    }
    cam["moves"] = moves;
  }
  root["camera"] = cam;
  root["background"] = vec(s.background);
  root["ambient"] = vec(s.ambient);

  ordered lights = ordered::array();
  for (const auto& d : s.lights) {
    ordered l;
    if (!d.name.empty()) l["name"] = d.name;
    l["type"] = light_type_name(d.light.type);
    l["position"] = vec(d.light.position);
    if (d.light.type != LightType::omni) {
      l["direction"] = vec(d.light.direction);
      l["cone_degrees"] = d.light.cone / kDeg;
    }
    l["intensity"] = vec(d.light.intensity);
    lights.push_back(l);
  }
  root["lights"] = lights;

  ordered materials = ordered::array();
  for (const auto& d : s.materials) {
    const Material& m = d.material;
    ordered j = {{"name", m.name},    {"color", vec(m.color)},
                 {"ka", m.ka},        {"kd", m.kd},
                 {"ks", m.ks},        {"kr", m.kr},
                 {"kt", m.kt},        {"phong", m.phong},
                 {"smooth", m.smooth}};
    if (!d.texture.empty()) j["texture"] = d.texture;
    materials.push_back(j);
  }
  root["materials"] = materials;

  ordered objects = ordered::array();
  for (const auto& o : s.objects) {
    ordered j;
    if (!o.name.empty()) j["name"] = o.name;
    if (const auto* f = std::get_if<MeshFile>(&o.geometry)) j["mesh"] = {{"file", f->path}};
    if (const auto* m = std::get_if<InlineMesh>(&o.geometry)) j["mesh"] = write_inline(*m);
    if (const auto* sh = std::get_if<Shape>(&o.geometry)) j["shape"] = write_shape(*sh);
    if (!o.material.empty()) j["material"] = o.material;
    if (o.smooth) j["smooth"] = *o.smooth;
    if (!o.transform.empty()) j["transform"] = write_transform(o.transform);
    // Unwritten only where "none" means something else than 1: the mesh file's own IOR.
    if (o.refraction_index || !o.uses_mesh_materials()) j["refraction_index"] = o.index();
    j["attenuation"] = o.attenuation;
    if (o.dispersion) {
      const bool abbe = o.dispersion->kind == DispersionDescription::Kind::abbe;
      j["dispersion"] = {{abbe ? "abbe" : "cauchy_b", o.dispersion->value}};
    }
    objects.push_back(j);
  }
  root["objects"] = objects;
  if (!s.scene_move.transform.empty() || s.scene_move.move_lights) {
    root["scene_move"] = {{"transform", write_transform(s.scene_move.transform)},
                          {"move_lights", s.scene_move.move_lights}};
  }
  // Replace, not throw: a caller that lets a path with bytes other than UTF-8 through (JSON holds
  // only UTF-8) gets U+FFFD, not a raw type_error; save_scene_description refuses them first.
  return root.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n";
}

namespace {
// A relative mesh or texture path names a file beside the scene file. Saved elsewhere, it must
// be rewritten relative to the new file's folder, or the saved scene would lose its meshes.
std::string rebase(const std::string& path, const std::string& from_file,
                   const std::string& to_file) {
  namespace fs = std::filesystem;
  if (path.empty() || fs::path(path).is_absolute() || from_file.empty()) return path;
  const fs::path from_dir = fs::absolute(fs::path(from_file)).parent_path();
  const fs::path to_dir = fs::absolute(fs::path(to_file)).parent_path();
  return (from_dir / path).lexically_normal().lexically_relative(to_dir).string();
}

// Whether `text` is well-formed UTF-8: each lead byte followed by as many continuation bytes
// (10xxxxxx) as it announces, no overlong forms, no surrogates, nothing above U+10FFFF.
bool is_valid_utf8(const std::string& text) {
  for (size_t i = 0; i < text.size();) {
    const auto byte = [&](size_t k) { return static_cast<unsigned char>(text[k]); };
    const unsigned char lead = byte(i);
    size_t length = 0;
    uint32_t code = 0;
    if (lead < 0x80)
      length = 1, code = lead;
    else if ((lead & 0xE0) == 0xC0)
      length = 2, code = lead & 0x1F;
    else if ((lead & 0xF0) == 0xE0)
      length = 3, code = lead & 0x0F;
    else if ((lead & 0xF8) == 0xF0)
      length = 4, code = lead & 0x07;
    else
      return false;
    if (i + length > text.size()) return false;
    for (size_t k = 1; k < length; ++k) {
      if ((byte(i + k) & 0xC0) != 0x80) return false;
      code = (code << 6) | (byte(i + k) & 0x3F);
    }
    const uint32_t smallest[] = {0, 0, 0x80, 0x800, 0x10000};
    if (code < smallest[length] || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF))
      return false;
    i += length;
  }
  return true;
}
}  // namespace

void save_scene_description(const std::string& path, const SceneDescription& original) {
  SceneDescription scene = original;
  for (auto& o : scene.objects) {
    if (auto* f = std::get_if<MeshFile>(&o.geometry))
      f->path = rebase(f->path, original.file, path);
  }
  for (auto& m : scene.materials) m.texture = rebase(m.texture, original.file, path);
  // Rebased, a path may pass through a folder whose name is not UTF-8 (Latin-1, say): JSON cannot
  // hold it, and a path with its bytes replaced would not find the file. Refused, before writing.
  auto check_utf8 = [&](const std::string& file_path, const std::string& place) {
    if (!is_valid_utf8(file_path)) {
      throw InputError(path, place, "a path that is valid UTF-8 (JSON holds no other)",
                       "bytes that are not UTF-8 in \"" + file_path + "\"; save beside the scene");
    }
  };
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    if (const auto* f = std::get_if<MeshFile>(&scene.objects[i].geometry)) {
      check_utf8(f->path, "/objects/" + std::to_string(i) + "/mesh/file");
    }
  }
  for (size_t i = 0; i < scene.materials.size(); ++i) {
    check_utf8(scene.materials[i].texture, "/materials/" + std::to_string(i) + "/texture");
  }
  const std::string text = scene_description_to_json(scene);
  TempFile temp(path);
  {
    std::ofstream out(temp.path(), std::ios::binary);
    out << text;
    if (!out.flush()) throw InputError(path, "", "a writable file", "an error while writing");
  }
  temp.commit();
}

}  // namespace raystep
