#include "accel/sphere_tree.hpp"

#include <algorithm>
#include <array>

#include "accel/triangle_tester.hpp"
#include "plugins/plug_ins.hpp"
#include "scene/scene.hpp"

namespace raystep {

SphereTree::SphereTree(const Scene& scene, TriangleTest test, bool nearest_first)
    : scene_(scene), test_(test), nearest_first_(nearest_first) {
  build();
}

void SphereTree::build() {
  const auto n = static_cast<uint32_t>(scene_.triangles.size());
  if (n == 0) return;
  std::vector<BoundingSphere> spheres(n);
  for (uint32_t t = 0; t < n; ++t)
    spheres[t] =
        plugged::triangle_sphere(scene_.vertex(t, 0), scene_.vertex(t, 1), scene_.vertex(t, 2));

  // Work list of nodes to split, each with the triangles it was given (breadth first, so the
  // children of a node are contiguous in nodes_).
  struct Pending {
    uint32_t node;
    std::vector<uint32_t> tris;
  };
  std::vector<uint32_t> all(n);
  for (uint32_t t = 0; t < n; ++t) all[t] = t;
  nodes_.push_back({});
  std::vector<Pending> queue;
  queue.push_back({0, std::move(all)});
  constexpr int kMaxLevel = 64;

  for (size_t q = 0; q < queue.size(); ++q) {
    Pending work = std::move(queue[q]);
    Node node;
    node.level = nodes_[work.node].level;
    std::vector<BoundingSphere> own_spheres(work.tris.size());
    for (size_t i = 0; i < work.tris.size(); ++i) own_spheres[i] = spheres[work.tris[i]];
    const BoundingSphere s = plugged::node_sphere(own_spheres);
    node.center = s.center;
    node.radius = s.radius;

    // Step 2: big triangles stay here; the rest go to the octant of their sphere's centre.
    std::vector<uint32_t> own;
    std::array<std::vector<uint32_t>, 8> octant;
    const bool may_split = work.tris.size() > 1 && node.level < kMaxLevel;
    if (may_split) {
      for (uint32_t t : work.tris) {
        const auto& ts = spheres[t];
        if (plugged::is_big(ts.radius, node.radius)) {
          own.push_back(t);
          continue;
        }
        const int k = plugged::octant(ts.center, node.center);
        octant[static_cast<size_t>(k) & 7u].push_back(t);
      }
    }
    const size_t to_split = work.tris.size() - own.size();
    size_t fullest = 0;
    for (const auto& o : octant) fullest = std::max(fullest, o.size());
    if (!may_split || plugged::stays_leaf(work.tris.size(), to_split, fullest)) {
      // A leaf: all its triangles in its own list.
      own = std::move(work.tris);
      for (auto& o : octant) o.clear();
    }

    node.first = static_cast<uint32_t>(order_.size());
    node.count = static_cast<uint32_t>(own.size());
    order_.insert(order_.end(), own.begin(), own.end());
    node.first_child = static_cast<uint32_t>(nodes_.size());
    for (auto& o : octant) {
      if (o.empty()) continue;  // empty octants are dropped
      Node child;
      child.level = node.level + 1;
      nodes_.push_back(child);
      queue.push_back({static_cast<uint32_t>(nodes_.size() - 1), std::move(o)});
      ++node.child_count;
    }
    nodes_[work.node] = node;
    queue[q].tris.clear();
    queue[q].tris.shrink_to_fit();
  }

  // Statistics, for lesson 7 and the benchmark.
  stats_.nodes = nodes_.size();
  for (const auto& nd : nodes_) {
    stats_.depth = std::max(stats_.depth, nd.level);
    if (stats_.big_per_level.size() <= size_t(nd.level)) {
      stats_.big_per_level.resize(nd.level + 1);
      stats_.nodes_per_level.resize(nd.level + 1);
    }
    ++stats_.nodes_per_level[nd.level];
    if (nd.child_count == 0) {
      ++stats_.leaves;
      stats_.largest_leaf = std::max<size_t>(stats_.largest_leaf, nd.count);
    } else {
      stats_.big_per_level[nd.level] += nd.count;
    }
  }
}

namespace {
// The sphere test of step 3: the engine's, or a student's plugged in (lesson 7). The traversal
// is compiled once for each, so that the engine's loop holds no call it never makes: a test
// inside it, even one never taken, costs the sphere tree a quarter of its speed.
struct EngineSphereTest {
  bool operator()(const Vec3& c, double radius, double t_max) const {
    return sphere_hit_in_frame(c, radius, t_max);
  }
};
struct PluggedSphereTest {
  bool (*test)(const Vec3&, double, double);
  bool operator()(const Vec3& c, double radius, double t_max) const {
    return test(c, radius, t_max);
  }
};
}  // namespace

template <class OnTriangle>
void SphereTree::traverse(const RayQuery& query, TraversalCounts& counts,
                          TraversalObserver* observer, const double* best_t,
                          OnTriangle&& on_triangle) const {
  const PlugIns* plugged_in = installed_plug_ins();
  if (plugged_in && plugged_in->sphere_hit) {
    walk(query, counts, observer, best_t, PluggedSphereTest{plugged_in->sphere_hit}, on_triangle);
  } else {
    walk(query, counts, observer, best_t, EngineSphereTest{}, on_triangle);
  }
}

template <class SphereTest, class OnTriangle>
void SphereTree::walk(const RayQuery& query, TraversalCounts& counts, TraversalObserver* observer,
                      const double* best_t, const SphereTest& sphere_hit,
                      OnTriangle& on_triangle) const {
  if (nodes_.empty()) return;
  const TriangleTester test(query, test_);
  const Frame& f = query.frame;
  // A node to visit, with its centre in the ray frame when already known (nearest first
  // transforms the children's centres to sort them; the test on popping reuses them).
  struct Entry {
    uint32_t node;
    bool known;
    Vec3 center;
  };
  Entry stack[64 * 8];
  int top = 0;
  stack[top++] = {0, false, Vec3(0.0)};
  uint32_t tested = 0;
  bool stop = false;
  while (top > 0 && !stop) {
    const Entry entry = stack[--top];
    const uint32_t index = entry.node;
    const Node& node = nodes_[index];
    // Step 3: the sphere test in the ray frame.
    const Vec3 c = entry.known ? entry.center : f.apply_point(node.center);
    const bool hit = sphere_hit(c, node.radius, query.t_max);
    ++counts.nodes;
    if (observer) observer->sphere_tested(index, hit);
    if (!hit) continue;
    if (nearest_first_ && best_t && c.z - node.radius > *best_t)
      continue;  // begins beyond the best hit
    for (uint32_t i = node.first; i < node.first + node.count; ++i) {
      const uint32_t t = order_[i];
      const auto& v = scene_.triangles[t].v;
      ++tested;
      if (auto h = test(scene_.vertices[v[0]].position, scene_.vertices[v[1]].position,
                        scene_.vertices[v[2]].position)) {
        if (!on_triangle(Hit{h->t, h->u, h->v, t})) {
          stop = true;
          break;
        }
      }
    }
    if (stop || node.child_count == 0) continue;
    if (!nearest_first_) {
      // The original order: as stored. Pushed in reverse so the first child is visited first.
      for (uint32_t k = node.child_count; k-- > 0;)
        stack[top++] = {node.first_child + k, false, Vec3(0.0)};
    } else {
      // Nearest first: the child whose centre is least far along the ray is visited first.
      Entry kids[8];
      for (uint32_t k = 0; k < node.child_count; ++k) {
        const uint32_t child = node.first_child + k;
        kids[k] = {child, true, f.apply_point(nodes_[child].center)};
      }
      for (uint32_t a = 1; a < node.child_count; ++a) {  // insertion sort, farthest first
        for (uint32_t b = a; b > 0 && kids[b].center.z > kids[b - 1].center.z; --b)
          std::swap(kids[b], kids[b - 1]);
      }
      for (uint32_t k = 0; k < node.child_count; ++k) stack[top++] = kids[k];
    }
  }
  counts.triangles += tested;
  if (observer) observer->triangles_tested(tested);
}

std::optional<Hit> SphereTree::nearest(const RayQuery& query, TraversalCounts& counts,
                                       TraversalObserver* observer) const {
  std::optional<Hit> best;
  double best_t = query.t_max;
  traverse(query, counts, observer, &best_t, [&](const Hit& h) {
    // Of two hits at the same distance, the lower triangle index wins, as in brute force.
    if (h.t < best_t || (best && h.t == best_t && h.triangle < best->triangle)) {
      best_t = h.t;
      best = h;
    }
    return true;
  });
  return best;
}

void SphereTree::all_hits(const RayQuery& query, const std::function<bool(const Hit&)>& visit,
                          TraversalCounts& counts, TraversalObserver* observer) const {
  traverse(query, counts, observer, nullptr,
           [&](const Hit& h) { return h.t < query.t_max ? visit(h) : true; });
}

}  // namespace raystep
