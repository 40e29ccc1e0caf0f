#include "check.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <mutex>

#include "scene/build.hpp"
#include "scene/scene.hpp"
#include "scene/scene_json.hpp"

namespace raystep::student {

SlotVerdict not_written(const std::string& slot) {
  return {slot, SlotVerdict::State::not_written, 0, ""};
}

SlotVerdict passed(const std::string& slot, int inputs) {
  return {slot, SlotVerdict::State::passed, inputs, ""};
}

SlotVerdict failed(const std::string& slot, const std::string& input, const std::string& yours,
                   const std::string& engine, const std::string& diff, const std::string& hint) {
  std::string m = "input:      " + input + "\n";
  m += "yours:      " + yours + "\n";
  m += "engine's:   " + engine + "\n";
  if (!diff.empty()) m += "difference: " + diff + "\n";
  m += hint.empty() ? "hint:       no classic mistake recognised; compare your steps with the "
                      "lesson's equations\n"
                    : "hint:       " + hint + "\n";
  return {slot, SlotVerdict::State::failed, 0, m};
}

std::string show(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", x);
  return b;
}
std::string show(const Vec2& v) { return "(" + show(v.x) + ", " + show(v.y) + ")"; }
std::string show(const Vec3& v) {
  return "(" + show(v.x) + ", " + show(v.y) + ", " + show(v.z) + ")";
}
std::string show(const Frame& f) {
  std::string s = "[";
  for (int r = 0; r < 3; ++r) {
    s += r ? "; " : "";
    for (int c = 0; c < 4; ++c) s += (c ? " " : "") + show(f.at(r, c));
  }
  return s + "]";
}
std::string show(const std::optional<TriangleHit>& h) {
  if (!h) return "no hit";
  return "hit at t = " + show(h->t) + ", u = " + show(h->u) + ", v = " + show(h->v);
}
std::string show(const BoundingSphere& s) {
  return "centre " + show(s.center) + ", radius " + show(s.radius);
}
std::string show(bool b) { return b ? "true" : "false"; }

bool close(double a, double b, double tolerance) {
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
  if (a == b) return true;  // also equal infinities
  return std::abs(a - b) <= tolerance * std::max({1.0, std::abs(a), std::abs(b)});
}
bool close(const Vec2& a, const Vec2& b, double t) {
  return close(a.x, b.x, t) && close(a.y, b.y, t);
}
bool close(const Vec3& a, const Vec3& b, double t) {
  return close(a.x, b.x, t) && close(a.y, b.y, t) && close(a.z, b.z, t);
}
bool close(const Frame& a, const Frame& b, double t) {
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c)
      if (!close(a.at(r, c), b.at(r, c), t)) return false;
  return true;
}
bool close(const std::optional<TriangleHit>& a, const std::optional<TriangleHit>& b, double t) {
  if (!a || !b) return !a && !b;
  return close(a->t, b->t, t) && close(a->u, b->u, t) && close(a->v, b->v, t);
}

std::string difference(double a, double b) { return show(a - b); }
std::string difference(const Vec3& a, const Vec3& b) { return show(a - b); }

const Scene& lesson_scene(int lesson) {
  static std::mutex mutex;
  static std::map<int, std::unique_ptr<Scene>> scenes;
  static const char* folders[] = {
      "",           "01-primary-rays", "02-local-frames", "03-reflection", "04-refraction",
      "05-shading", "06-shadows",      "07-hierarchies"};
  const std::lock_guard<std::mutex> lock(mutex);
  auto& s = scenes[lesson];
  if (!s) {
    const std::string path =
        std::string(RAYSTEP_SOURCE_DIR) + "/lessons/" + folders[lesson] + "/scene.json";
    s = std::make_unique<Scene>(build_scene(load_scene_description(path)));
  }
  return *s;
}

}  // namespace raystep::student
