#include "bench_common.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>
#include <numbers>
#include <random>
#include <set>

#include "accel/factory.hpp"
#include "core/frame.hpp"
#include "scene/build.hpp"
#include "scene/description.hpp"

namespace raystep::bench {

size_t peak_rss_bytes() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<size_t>(u.ru_maxrss) * 1024;  // Linux reports kilobytes
}

size_t current_rss_bytes() {
  std::FILE* f = std::fopen("/proc/self/statm", "r");
  if (!f) return 0;
  long pages = 0, resident = 0;
  if (std::fscanf(f, "%ld %ld", &pages, &resident) != 2) resident = 0;
  std::fclose(f);
  return static_cast<size_t>(resident) * static_cast<size_t>(sysconf(_SC_PAGESIZE));
}

double load_average() {
  std::FILE* f = std::fopen("/proc/loadavg", "r");
  if (!f) return -1.0;
  double load = -1.0;
  if (std::fscanf(f, "%lf", &load) != 1) load = -1.0;
  std::fclose(f);
  return load;
}

size_t scene_bytes(const Scene& s) {
  size_t b = s.vertices.capacity() * sizeof(Vertex) + s.triangles.capacity() * sizeof(Triangle) +
             s.materials.capacity() * sizeof(Material) + s.objects.capacity() * sizeof(Object) +
             s.lights.capacity() * sizeof(Light);
  return b;
}

std::string source_dir() {
#ifdef RAYSTEP_SOURCE_DIR
  return RAYSTEP_SOURCE_DIR;
#else
  return ".";
#endif
}

namespace {

Material diffuse_material() {
  Material m;
  m.name = "diffuse";
  m.color = Color(0.8, 0.75, 0.7);
  m.ka = 0.2;
  m.kd = 0.7;
  m.ks = 0.1;
  m.phong = 20;
  return m;
}

void add_default_light(Scene& s) {
  Light l;
  l.type = LightType::omni;
  l.intensity = Color(0.9);
  s.lights.push_back(l);
}

}  // namespace

void frame_scene(Scene& scene, double fill) {
  Vec3 lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
  for (const auto& v : scene.vertices) {
    lo = glm::min(lo, v.position);
    hi = glm::max(hi, v.position);
  }
  const Vec3 center = (lo + hi) * 0.5;
  const Vec3 half = (hi - lo) * 0.5;
  Camera& c = scene.camera;
  const double aspect = double(c.width) / c.height;
  // The screen's half height and half width, at distance h, are w / (2 aspect) and w / 2.
  const double tan_v = c.screen_width / aspect / 2 / c.screen_distance;
  const double tan_h = c.screen_width / 2 / c.screen_distance;
  const double dist = std::max(half.y / (tan_v * fill), half.x / (tan_h * fill)) + half.z;
  c.position = center + Vec3(0, 0, dist);
  c.forward = Vec3(0, 0, -1);
  c.up = Vec3(0, 1, 0);
  if (!scene.lights.empty()) scene.lights[0].position = center + Vec3(dist * 0.6, dist * 0.8, dist);
}

namespace {
// One diffuse object under one light, the camera framing it: the benchmarks' standard scene.
Scene one_object_scene(const std::string& name, std::variant<MeshFile, Shape, InlineMesh> geometry,
                       int width, int height) {
  SceneDescription d;
  d.camera.width = width;
  d.camera.height = height;
  MaterialDescription m;
  m.material = diffuse_material();
  d.materials.push_back(m);
  ObjectDescription o;
  o.name = name;
  o.geometry = std::move(geometry);
  o.material = m.material.name;
  d.objects.push_back(o);
  LightDescription l;
  l.light.intensity = Color(0.9);
  d.lights.push_back(l);
  Scene s = build_scene(d);
  frame_scene(s, 0.9);
  return s;
}
}  // namespace

Scene bunny_scene(int width, int height) {
  return one_object_scene("bunny", MeshFile{kBunnyPath}, width, height);
}

Scene small_bunny_scene(int width, int height, size_t target) {
  const Scene full = bunny_scene(width, height);
  Vec3 lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
  for (const auto& v : full.vertices) {
    lo = glm::min(lo, v.position);
    hi = glm::max(hi, v.position);
  }
  auto simplify = [&](int cells) {
    const Vec3 size = (hi - lo) / double(cells) * 1.0000001;
    std::map<std::array<int, 3>, std::pair<Vec3, int>> cell;
    auto key = [&](const Vec3& p) {
      const Vec3 c = (p - lo) / size;
      return std::array<int, 3>{int(c.x), int(c.y), int(c.z)};
    };
    for (const auto& v : full.vertices) {
      auto& e = cell[key(v.position)];
      e.first += v.position;
      ++e.second;
    }
    std::set<std::array<std::array<int, 3>, 3>> seen;
    std::vector<std::array<Vec3, 3>> tris;
    for (uint32_t t = 0; t < full.triangles.size(); ++t) {
      std::array<std::array<int, 3>, 3> k{key(full.vertex(t, 0)), key(full.vertex(t, 1)),
                                          key(full.vertex(t, 2))};
      if (k[0] == k[1] || k[1] == k[2] || k[0] == k[2]) continue;
      auto sorted = k;
      std::sort(sorted.begin(), sorted.end());
      if (!seen.insert(sorted).second) continue;
      std::array<Vec3, 3> tri;
      for (int i = 0; i < 3; ++i) tri[i] = cell[k[i]].first / double(cell[k[i]].second);
      if (glm::length(glm::cross(tri[1] - tri[0], tri[2] - tri[0])) > 0) tris.push_back(tri);
    }
    return tris;
  };
  int a = 4, b = 400;  // cells along each axis
  while (b - a > 1) {
    const int m = (a + b) / 2;
    (simplify(m).size() < target ? a : b) = m;
  }
  Scene s = triangle_soup_scene(simplify(b), full.camera.position,
                                full.camera.position + full.camera.forward, width, height);
  s.camera = full.camera;
  s.lights = full.lights;
  return s;
}

Scene sphere_scene(int levels, int width, int height) {
  SphereShape shape;
  shape.subdivisions = levels;
  return one_object_scene("ball", Shape{shape}, width, height);
}

Scene triangle_soup_scene(const std::vector<std::array<Vec3, 3>>& tris, const Vec3& eye,
                          const Vec3& target, int width, int height) {
  Scene s;
  s.camera.width = width;
  s.camera.height = height;
  s.camera.position = eye;
  s.camera.forward = target - eye;
  s.camera.up = Vec3(0, 1, 0);
  s.camera.orthonormalise();
  s.background = Color(0.1, 0.1, 0.15);
  s.ambient = Color(0.2);
  s.materials.push_back(diffuse_material());
  s.materials.back().smooth = false;
  add_default_light(s);
  s.lights[0].position = eye + Vec3(3, 5, 0);
  Object obj;
  obj.name = "soup";
  obj.triangle_count = static_cast<uint32_t>(tris.size());
  s.objects.push_back(obj);
  s.vertices.reserve(tris.size() * 3);
  s.triangles.reserve(tris.size());
  for (const auto& t : tris) {
    const Vec3 n = glm::normalize(glm::cross(t[1] - t[0], t[2] - t[0]));
    const auto base = static_cast<uint32_t>(s.vertices.size());
    for (int k = 0; k < 3; ++k) s.vertices.push_back({t[k], n, Vec2(0.0)});
    Triangle tri;
    tri.v = {base, base + 1, base + 2};
    s.triangles.push_back(tri);
  }
  return s;
}

RayQuery make_query(const Vec3& origin, const Vec3& direction, double t_max) {
  RayQuery q;
  q.frame = Frame::from_ray(origin, direction);
  // As the tracer does: the world ray is read off the frame.
  q.ray = Ray{q.frame.world_origin(), glm::normalize(q.frame.world_direction())};
  q.t_max = t_max;
  return q;
}

std::vector<RayQuery> primary_queries(const Camera& camera) {
  std::vector<RayQuery> out;
  out.reserve(size_t(camera.width) * camera.height);
  for (int y = 0; y < camera.height; ++y) {
    for (int x = 0; x < camera.width; ++x) {
      const Ray r = camera.ray_through(x + 0.5, y + 0.5);
      out.push_back(make_query(r.origin, r.direction, std::numeric_limits<double>::infinity()));
    }
  }
  return out;
}

std::vector<RayQuery> incoherent_queries(const Scene& scene, const Accelerator& accel,
                                         const std::vector<RayQuery>& primary, size_t count,
                                         unsigned seed) {
  struct Surface {
    Vec3 point, facing;
  };
  std::vector<Surface> points;
  TraversalCounts counts;
  for (const auto& q : primary) {
    if (auto h = accel.nearest(q, counts, nullptr)) {
      const Vec3 n = glm::normalize(scene.face_normal(h->triangle));
      const Vec3 facing = glm::dot(n, q.ray.direction) < 0 ? n : -n;
      points.push_back({q.ray.at(h->t), facing});
    }
  }
  std::vector<RayQuery> out;
  if (points.empty()) return out;
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g;
  out.reserve(count);
  for (size_t i = 0; i < count; ++i) {
    const Surface& s = points[i % points.size()];
    Vec3 d;
    do {
      d = Vec3(g(rng), g(rng), g(rng));
    } while (glm::length(d) < 1e-9);
    d = glm::normalize(d);
    if (glm::dot(d, s.facing) < 0) d = -d;
    const double size = std::max({std::abs(s.point.x), std::abs(s.point.y), std::abs(s.point.z)});
    const Vec3 origin = s.point + 1e-6 * (1.0 + size) * s.facing;
    out.push_back(make_query(origin, d, std::numeric_limits<double>::infinity()));
  }
  return out;
}

BatchResult run_nearest(const Accelerator& accel, const std::vector<RayQuery>& queries,
                        size_t stride) {
  BatchResult r;
  const double start = now();
  for (size_t i = 0; i < queries.size(); i += stride) {
    if (accel.nearest(queries[i], r.counts, nullptr)) ++r.hits;
  }
  r.seconds = now() - start;
  return r;
}

Csv::Csv(const std::string& path, const std::vector<std::string>& header)
    : path_(path), out_(path) {
  row(header);
}

void Csv::row(const std::vector<std::string>& values) {
  for (size_t i = 0; i < values.size(); ++i) out_ << (i ? "," : "") << values[i];
  out_ << "\n";
  out_.flush();
}

std::string fmt(double v, int digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*g", digits, v);
  return buffer;
}

void update_summary(const std::string& dir, const std::string& key, const Json& value) {
  namespace fs = std::filesystem;
  fs::create_directories(dir);
  const std::string path = dir + "/summary.json";
  Json all = Json::object();
  if (std::ifstream in(path); in) {
    try {
      in >> all;
    } catch (...) {
      all = Json::object();
    }
    if (!all.is_object()) all = Json::object();
  }
  all[key] = value;
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp);
    out << all.dump(2) << "\n";
  }
  fs::rename(tmp, path);
}

double best_of(int repeats, const std::function<void()>& fn) {
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < repeats; ++i) {
    const double start = now();
    fn();
    best = std::min(best, now() - start);
  }
  return best;
}

std::unique_ptr<Accelerator> build_timed(AccelKind kind, const Scene& scene, bool nearest_first,
                                         double* seconds) {
  const double start = now();
  auto a = build_accelerator(kind, scene, TriangleTest::frame, nearest_first);
  if (seconds) *seconds = now() - start;
  return a;
}

}  // namespace raystep::bench
