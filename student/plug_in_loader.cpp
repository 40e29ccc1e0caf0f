#include "student/plug_in_loader.hpp"

#include <dlfcn.h>

#include <exception>
#include <functional>
#include <map>

#include "core/error.hpp"
#include "optics/transparency.hpp"
#include "scene/camera.hpp"
#include "scene/light.hpp"
#include "scene/material.hpp"
#include "student/lesson_api.hpp"

namespace raystep::student {

namespace {

// Every slot: its lesson, its name, and one call with ordinary arguments. The call is how a stub
// is recognised before anything is rendered: it throws NotWrittenYet.
struct SlotAccess {
  SlotInfo info;
  std::function<bool(const PlugIns&)> filled;
  std::function<void(PlugIns&)> clear;
  std::function<void(const PlugIns&, PlugIns&)> copy;
  std::function<void(const PlugIns&)> probe;
};

const std::vector<SlotAccess>& slots() {
  static const Camera camera;
  static const Material material;
  static const Light light;
  static const Vec3 a{-1, -1, 2}, b{1, -1, 2}, c{0, 1, 2}, n{0, 0, -1}, i{0, 0, 1};
#define RAYSTEP_SLOT(lesson, name, ...)                                          \
  SlotAccess {                                                                   \
    SlotInfo{#name, lesson}, [](const PlugIns& p) { return p.name != nullptr; }, \
        [](PlugIns& p) { p.name = nullptr; },                                    \
        [](const PlugIns& from, PlugIns& to) { to.name = from.name; },           \
        [](const PlugIns& p) { (void)p.name(__VA_ARGS__); }                      \
  }
  static const std::vector<SlotAccess> all = {
      RAYSTEP_SLOT(1, image_points, 0, 0, false),
      RAYSTEP_SLOT(1, primary_ray, camera, 0.5, 0.5),
      RAYSTEP_SLOT(2, from_direction, Vec3(1, 2, 3)),
      RAYSTEP_SLOT(2, compose, Frame(), Frame()),
      RAYSTEP_SLOT(2, triangle_in_frame, a, b, c),
      RAYSTEP_SLOT(3, reflected_in_frame, Vec3(0.6, 0, -0.8)),
      RAYSTEP_SLOT(3, child_frame, Frame(), Vec3(0, 0, 1), Vec3(0, 1, 0)),
      RAYSTEP_SLOT(3, beyond_depth_limit, 1, 5),
      RAYSTEP_SLOT(4, refract, i, n, 1.0, 1.5),
      RAYSTEP_SLOT(4, fresnel, 1.0, 1.5, 1.0, 1.0),
      RAYSTEP_SLOT(4, split_part, TransparencyModel::refraction, material, 1.5, false, 0.04),
      RAYSTEP_SLOT(4, attenuation, 0.5, 2.0),
      RAYSTEP_SLOT(5, light_terms, material, Color(0.5), n, Vec3(0, 0, -1), Vec3(0, 0, -1),
                   Color(1.0)),
      RAYSTEP_SLOT(5, light_factor, light, Vec3(0, -1, 0)),
      RAYSTEP_SLOT(5, interpolate_normal, n, n, n, 0.25, 0.25),
      RAYSTEP_SLOT(5, interpolate_uv, Vec2(0), Vec2(1, 0), Vec2(0, 1), 0.25, 0.25),
      RAYSTEP_SLOT(5, nearest_texel, 8, 8, Vec2(0.3, 0.6)),
      RAYSTEP_SLOT(6, surface_transmission, TransparencyModel::refraction, material, 1.5, n, i),
      RAYSTEP_SLOT(6, combine_crossings, std::vector<FeelerCrossing>{}, 1.0),
      RAYSTEP_SLOT(7, triangle_sphere, a, b, c),
      RAYSTEP_SLOT(7, node_sphere, std::vector<BoundingSphere>{BoundingSphere{}}),
      RAYSTEP_SLOT(7, octant, a, b),
      RAYSTEP_SLOT(7, is_big, 1.0, 2.0),
      RAYSTEP_SLOT(7, stays_leaf, 4, 4, 2),
      RAYSTEP_SLOT(7, sphere_hit, Vec3(0, 0, 5), 1.0, 10.0),
  };
#undef RAYSTEP_SLOT
  return all;
}

const SlotAccess* find_slot(const std::string& name) {
  for (const auto& s : slots())
    if (name == s.info.name) return &s;
  return nullptr;
}

using EntryPoint = void (*)(PlugIns&, const char*);

}  // namespace

const std::vector<SlotInfo>& slot_infos() {
  static const std::vector<SlotInfo> infos = [] {
    std::vector<SlotInfo> v;
    for (const auto& s : slots()) v.push_back(s.info);
    return v;
  }();
  return infos;
}

bool slot_filled(const PlugIns& p, const std::string& name) {
  const SlotAccess* s = find_slot(name);
  return s && s->filled(p);
}

void clear_slot(PlugIns& p, const std::string& name) {
  if (const SlotAccess* s = find_slot(name)) s->clear(p);
}

LoadReport load_plug_ins(const std::vector<std::string>& specs, PlugIns& into) {
  LoadReport report;
  std::map<std::string, bool> yours, stubs;
  for (const std::string& spec : specs) {
    // FILE:VARIANT; a ':' inside a directory name is not a variant, so only the last one after
    // the last '/' counts.
    std::string file = spec, variant;
    const size_t slash = spec.rfind('/');
    const size_t colon = spec.rfind(':');
    if (colon != std::string::npos && (slash == std::string::npos || colon > slash)) {
      file = spec.substr(0, colon);
      variant = spec.substr(colon + 1);
    }
    void* handle = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
      const char* why = dlerror();
      throw InputError("command line", "--plug-in " + spec,
                       "a plug-in built from a lesson's student.cpp",
                       why ? why : "a file dlopen cannot load");
    }
    auto entry = reinterpret_cast<EntryPoint>(dlsym(handle, "raystep_plug_in"));
    if (!entry) {
      throw InputError(file, "raystep_plug_in",
                       "a plug-in with a RAYSTEP_PLUG_IN block (student/lesson_api.hpp)",
                       "no such entry point");
    }
    PlugIns loaded;
    entry(loaded, variant.c_str());
    // The plug-in stays loaded for the life of the process: its functions are now in the table.
    for (const auto& s : slots()) {
      if (!s.filled(loaded)) continue;
      try {
        s.probe(loaded);
      } catch (const NotWrittenYet&) {
        s.clear(loaded);
        stubs[s.info.name] = true;
        continue;
      } catch (const std::exception& e) {
        report.failed_to_probe.push_back(std::string(s.info.name) + ": " + e.what());
        s.clear(loaded);
        continue;
      }
      yours[s.info.name] = true;
      stubs.erase(s.info.name);
    }
    // Fill what this plug-in wrote over what earlier ones did.
    for (const auto& s : slots())
      if (s.filled(loaded)) s.copy(loaded, into);
  }
  for (const auto& s : slots()) {
    if (yours.count(s.info.name))
      report.yours.push_back(s.info.name);
    else if (stubs.count(s.info.name))
      report.not_written.push_back(s.info.name);
  }
  return report;
}

}  // namespace raystep::student
