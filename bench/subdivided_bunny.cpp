#include "subdivided_bunny.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <unordered_map>
#include <vector>

#include "bench_common.hpp"

namespace raystep::bench {

namespace {

namespace fs = std::filesystem;

struct Mesh {
  std::vector<Vec3> positions, normals;
  std::vector<std::array<uint32_t, 3>> triangles;

  uint32_t add(const Vec3& p, const Vec3& n) {
    positions.push_back(p);
    normals.push_back(glm::normalize(n));
    return uint32_t(positions.size() - 1);
  }
};

// Every triangle into four, through the midpoints of its edges; an edge's midpoint is made
// once and shared by the two triangles beside it, so the mesh stays closed where it was.
Mesh midpoint_split(const Mesh& in) {
  Mesh out;
  out.positions = in.positions;
  out.normals = in.normals;
  std::unordered_map<uint64_t, uint32_t> midpoint;
  midpoint.reserve(in.triangles.size() * 2);
  auto mid = [&](uint32_t a, uint32_t b) {
    const uint64_t key = uint64_t(std::min(a, b)) << 32 | std::max(a, b);
    const auto [it, fresh] = midpoint.emplace(key, 0);
    if (fresh)
      it->second =
          out.add(0.5 * (in.positions[a] + in.positions[b]), in.normals[a] + in.normals[b]);
    return it->second;
  };
  out.triangles.reserve(in.triangles.size() * 4);
  for (const auto& [a, b, c] : in.triangles) {
    const uint32_t ab = mid(a, b), bc = mid(b, c), ca = mid(c, a);
    out.triangles.push_back({a, ab, ca});
    out.triangles.push_back({ab, b, bc});
    out.triangles.push_back({ca, bc, c});
    out.triangles.push_back({ab, bc, ca});
  }
  return out;
}

// Every triangle into three, about its centroid.
Mesh centroid_split(const Mesh& in) {
  Mesh out;
  out.positions = in.positions;
  out.normals = in.normals;
  out.triangles.reserve(in.triangles.size() * 3);
  for (const auto& [a, b, c] : in.triangles) {
    const uint32_t m = out.add((in.positions[a] + in.positions[b] + in.positions[c]) / 3.0,
                               in.normals[a] + in.normals[b] + in.normals[c]);
    out.triangles.push_back({a, b, m});
    out.triangles.push_back({b, c, m});
    out.triangles.push_back({c, a, m});
  }
  return out;
}

// glmark2's bunny, scaled to 1.5 units tall, standing on y = 0, centred on the y axis.
Mesh standing_bunny() {
  const Scene s = bunny_scene(800, 600);
  Vec3 lo(std::numeric_limits<double>::infinity()), hi(-lo);
  for (const auto& v : s.vertices) {
    lo = glm::min(lo, v.position);
    hi = glm::max(hi, v.position);
  }
  const double scale = 1.5 / (hi.y - lo.y);
  const Vec3 base(0.5 * (lo.x + hi.x), lo.y, 0.5 * (lo.z + hi.z));
  Mesh m;
  for (const auto& v : s.vertices) {
    m.positions.push_back((v.position - base) * scale);
    m.normals.push_back(v.normal);
  }
  for (const auto& t : s.triangles) m.triangles.push_back({t.v[0], t.v[1], t.v[2]});
  return m;
}

void write_ply(const std::string& path, const Mesh& m) {
  const std::string tmp = path + ".part";
  {
    std::ofstream out(tmp, std::ios::binary);
    out << "ply\nformat binary_little_endian 1.0\ncomment written by raystep-bench compare\n"
        << "element vertex " << m.positions.size()
        << "\nproperty float x\nproperty float y\nproperty float z\n"
        << "property float nx\nproperty float ny\nproperty float nz\n"
        << "element face " << m.triangles.size()
        << "\nproperty list uchar int vertex_indices\nend_header\n";
    std::vector<char> buf;
    buf.reserve(m.positions.size() * 24);
    auto put = [&](const void* p, size_t n) {
      buf.insert(buf.end(), static_cast<const char*>(p), static_cast<const char*>(p) + n);
    };
    for (size_t i = 0; i < m.positions.size(); ++i) {
      const float v[6] = {float(m.positions[i].x), float(m.positions[i].y), float(m.positions[i].z),
                          float(m.normals[i].x),   float(m.normals[i].y),   float(m.normals[i].z)};
      put(v, sizeof v);
    }
    for (const auto& t : m.triangles) {
      const uint8_t three = 3;
      const int32_t idx[3] = {int32_t(t[0]), int32_t(t[1]), int32_t(t[2])};
      put(&three, 1);
      put(idx, sizeof idx);
    }
    out.write(buf.data(), std::streamsize(buf.size()));
    if (!out) throw std::runtime_error("could not write " + tmp);
  }
  fs::rename(tmp, path);
}

void write_scene(const std::string& path, const std::string& ply) {
  Json j;
  j["format"] = "raystep-scene";
  j["version"] = 1;
  j["camera"] = {{"position", {0.0, 1.4, 4.6}},
                 {"look_at", {0.0, 0.65, 0.0}},
                 {"up", {0, 1, 0}},
                 {"screen_distance", 1.0},
                 {"screen_width", 1.0},
                 {"width", 800},
                 {"height", 600}};
  j["background"] = {0.62, 0.74, 0.9};
  j["ambient"] = {0.25, 0.25, 0.28};
  j["lights"] = Json::array({{{"name", "sun"},
                              {"type", "omni"},
                              {"position", {3, 6, 4}},
                              {"intensity", {0.9, 0.9, 0.85}}}});
  j["materials"] = Json::array({{{"name", "bunny"},
                                 {"color", {0.85, 0.75, 0.6}},
                                 {"ka", 0.25},
                                 {"kd", 0.6},
                                 {"ks", 0.15},
                                 {"phong", 30}},
                                {{"name", "mirror"},
                                 {"color", {0.9, 0.9, 0.95}},
                                 {"ka", 0.05},
                                 {"kd", 0.15},
                                 {"ks", 0.1},
                                 {"phong", 80},
                                 {"smooth", false}}});
  j["objects"] =
      Json::array({{{"name", "floor"},
                    {"shape", {{"type", "plane"}, {"size", 8}, {"divisions", 1}}},
                    {"material", "mirror"},
                    {"refraction_index", 100000}},
                   {{"name", "bunny"}, {"mesh", {{"file", ply}}}, {"material", "bunny"}}});
  std::ofstream(path) << j.dump(2) << "\n";
}

}  // namespace

BunnyFiles write_bunny_on_mirror(const std::string& folder, BunnyLevel level) {
  static const char* names[] = {"bunny-70k", "bunny-279k", "bunny-1.1M", "bunny-3.3M"};
  static const size_t factor[] = {1, 4, 16, 48};
  const int k = int(level);
  const size_t bunny_triangles = 69'666 * factor[k];
  BunnyFiles f;
  f.name = names[k];
  f.scene_json = fs::absolute(fs::path(folder) / (f.name + ".json")).string();
  f.triangles = bunny_triangles + 2;
  const std::string ply = fs::absolute(fs::path(folder) / (f.name + ".ply")).string();
  if (!fs::exists(ply)) {
    Mesh m = standing_bunny();
    if (m.triangles.size() != 69'666)
      throw std::runtime_error("the glmark2 bunny has " + std::to_string(m.triangles.size()) +
                               " triangles, not 69,666: another version of glmark2-data?");
    if (k >= 1) m = midpoint_split(m);
    if (k >= 2) m = midpoint_split(m);
    if (k >= 3) m = centroid_split(m);
    write_ply(ply, m);
  }
  write_scene(f.scene_json, ply);
  return f;
}

}  // namespace raystep::bench
