#include "accel/bvh.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "scene/scene.hpp"

namespace raystep {

namespace {

constexpr int kBins = 16;
constexpr int kMaxLeaf = 4;
constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr float kNodeCost = 1.0f, kTriCost = 1.0f;
constexpr int kMedianDepth = 40;

struct Box {
  glm::vec3 lo{kInf}, hi{-kInf};
  void grow(const glm::vec3& p) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  void grow(const Box& b) {
    lo = glm::min(lo, b.lo);
    hi = glm::max(hi, b.hi);
  }
  float area() const {
    const glm::vec3 d = hi - lo;
    return d.x < 0 ? 0.0f : 2.0f * (d.x * d.y + d.y * d.z + d.z * d.x);
  }
};

struct Prim {
  Box box;
  glm::vec3 centroid;
};

}  // namespace

Bvh::Bvh(const Scene& scene) {
  const auto start = std::chrono::steady_clock::now();
  build(scene);
  stats_.build_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void Bvh::build(const Scene& scene) {
  const auto n = static_cast<uint32_t>(scene.triangles.size());
  if (n == 0) return;
  std::vector<Prim> prims(n);
  for (uint32_t t = 0; t < n; ++t) {
    Box b;
    for (int k = 0; k < 3; ++k) b.grow(glm::vec3(scene.vertex(t, k)));
    prims[t] = {b, (b.lo + b.hi) * 0.5f};
  }
  index_.resize(n);
  for (uint32_t t = 0; t < n; ++t) index_[t] = t;
  nodes_.reserve(2 * n / kMaxLeaf + 2);
  nodes_.push_back({});

  struct Task {
    uint32_t node, begin, end;
    int depth;
  };
  std::vector<Task> stack{{0, 0, n, 0}};
  while (!stack.empty()) {
    const Task task = stack.back();
    stack.pop_back();
    Box bounds, centroids;
    for (uint32_t i = task.begin; i < task.end; ++i) {
      bounds.grow(prims[index_[i]].box);
      centroids.grow(prims[index_[i]].centroid);
    }
    Node& node = nodes_[task.node];
    for (int k = 0; k < 3; ++k) {
      node.lo[k] = bounds.lo[k];
      node.hi[k] = bounds.hi[k];
    }
    stats_.depth = std::max(stats_.depth, task.depth);
    const uint32_t count = task.end - task.begin;
    auto make_leaf = [&] {
      nodes_[task.node].first = task.begin;
      nodes_[task.node].count = count;
    };
    if (count <= 1) {
      make_leaf();
      continue;
    }

    // Binned SAH: on each axis, drop the centroids into kBins bins, then sweep the bins from
    // both ends to price every one of the kBins - 1 planes between them.
    float best_cost = kInf;
    int best_axis = -1, best_plane = 0;
    for (int axis = 0; axis < 3; ++axis) {
      const float lo = centroids.lo[axis], extent = centroids.hi[axis] - lo;
      if (!(extent > 0.0f)) continue;
      const float scale = kBins / extent;
      Box bin_box[kBins];
      uint32_t bin_count[kBins] = {};
      for (uint32_t i = task.begin; i < task.end; ++i) {
        const Prim& p = prims[index_[i]];
        const int b = std::min(kBins - 1, static_cast<int>((p.centroid[axis] - lo) * scale));
        bin_box[b].grow(p.box);
        ++bin_count[b];
      }
      float right_area[kBins];
      uint32_t right_count[kBins];
      Box acc;
      uint32_t cnt = 0;
      for (int b = kBins - 1; b > 0; --b) {
        acc.grow(bin_box[b]);
        cnt += bin_count[b];
        right_area[b] = acc.area();
        right_count[b] = cnt;
      }
      acc = Box{};
      cnt = 0;
      for (int b = 0; b < kBins - 1; ++b) {
        acc.grow(bin_box[b]);
        cnt += bin_count[b];
        if (cnt == 0 || right_count[b + 1] == 0) continue;
        const float cost = acc.area() * cnt + right_area[b + 1] * right_count[b + 1];
        if (cost < best_cost) {
          best_cost = cost;
          best_axis = axis;
          best_plane = b + 1;
        }
      }
    }
    const float leaf_cost = kTriCost * count;
    const float split_cost = kNodeCost + kTriCost * best_cost / bounds.area();
    if (best_axis < 0 || (count <= kMaxLeaf && split_cost >= leaf_cost)) {
      if (best_axis < 0 && count > kMaxLeaf) {
        // All centroids coincide: split the list in half, there is nothing better.
        best_axis = 0;
      } else {
        make_leaf();
        continue;
      }
    }
    uint32_t mid;
    if (task.depth >= kMedianDepth) {
      // Deep in the tree (clustered triangles): a median split on the longest axis bounds the
      // depth of what remains by log2(count), so the traversal stack can never overflow.
      const glm::vec3 ext = centroids.hi - centroids.lo;
      const int axis = ext.x > ext.y ? (ext.x > ext.z ? 0 : 2) : (ext.y > ext.z ? 1 : 2);
      mid = task.begin + count / 2;
      std::nth_element(index_.begin() + task.begin, index_.begin() + mid, index_.begin() + task.end,
                       [&](uint32_t a, uint32_t b) { return prims[a].centroid[axis] < prims[b].centroid[axis]; });
    } else if (best_cost < kInf) {
      const float lo = centroids.lo[best_axis];
      const float scale = kBins / (centroids.hi[best_axis] - lo);
      auto* first = index_.data() + task.begin;
      auto* last = index_.data() + task.end;
      mid = task.begin + static_cast<uint32_t>(
                             std::partition(first, last, [&](uint32_t t) {
                               const int b = std::min(kBins - 1, static_cast<int>((prims[t].centroid[best_axis] - lo) * scale));
                               return b < best_plane;
                             }) - first);
    } else {
      mid = task.begin + count / 2;
    }
    const auto left = static_cast<uint32_t>(nodes_.size());
    nodes_.push_back({});
    nodes_.push_back({});
    nodes_[task.node].first = left;
    nodes_[task.node].count = 0;
    stack.push_back({left + 1, mid, task.end, task.depth + 1});
    stack.push_back({left, task.begin, mid, task.depth + 1});
  }

  tris_.resize(n);
  for (uint32_t i = 0; i < n; ++i) {
    const uint32_t t = index_[i];
    const glm::vec3 a(scene.vertex(t, 0)), b(scene.vertex(t, 1)), c(scene.vertex(t, 2));
    tris_[i] = {a, b - a, c - a};
  }
  stats_.nodes = nodes_.size();
  for (const auto& nd : nodes_) stats_.leaves += nd.count > 0;
  stats_.bytes = nodes_.size() * sizeof(Node) + tris_.size() * sizeof(Tri) + index_.size() * sizeof(uint32_t);
}

namespace {

struct FastRay {
  glm::vec3 o, d, inv;
};

// The slab test: the entry distance of the ray into the box, or infinity for a miss.
inline float slab(const Bvh::Node& n, const FastRay& r, float t_max) {
  const float tx0 = (n.lo[0] - r.o.x) * r.inv.x, tx1 = (n.hi[0] - r.o.x) * r.inv.x;
  const float ty0 = (n.lo[1] - r.o.y) * r.inv.y, ty1 = (n.hi[1] - r.o.y) * r.inv.y;
  const float tz0 = (n.lo[2] - r.o.z) * r.inv.z, tz1 = (n.hi[2] - r.o.z) * r.inv.z;
  const float t_near = std::max(std::max(std::min(tx0, tx1), std::min(ty0, ty1)), std::max(std::min(tz0, tz1), 0.0f));
  const float t_far = std::min(std::min(std::max(tx0, tx1), std::max(ty0, ty1)), std::min(std::max(tz0, tz1), t_max));
  return t_near <= t_far ? t_near : kInf;
}

// Moller-Trumbore in float, with the barycentric bounds widened by a hair: a ray through a
// shared edge then hits both triangles rather than neither, so no pixel sees through a closed
// mesh. The tracer recomputes the chosen hit exactly with the stage's own test.
inline bool hit_triangle(const Bvh::Tri& tri, const FastRay& r, float t_max, float& t, float& u, float& v) {
  constexpr float kSlack = 1e-6f;
  const glm::vec3 p = glm::cross(r.d, tri.e2);
  const float det = glm::dot(tri.e1, p);
  if (det == 0.0f) return false;
  const float inv = 1.0f / det;
  const glm::vec3 s = r.o - tri.v0;
  u = glm::dot(s, p) * inv;
  if (u < -kSlack || u > 1.0f + kSlack) return false;
  const glm::vec3 q = glm::cross(s, tri.e1);
  v = glm::dot(r.d, q) * inv;
  if (v < -kSlack || u + v > 1.0f + kSlack) return false;
  t = glm::dot(tri.e2, q) * inv;
  return t > 0.0f && t < t_max;
}

}  // namespace

template <bool kAnyOrder, class OnHit>
void Bvh::traverse(const RayQuery& query, float t_max, TraversalCounts& counts, OnHit&& on_hit) const {
  if (nodes_.empty()) return;
  FastRay r;
  r.o = glm::vec3(query.ray.origin);
  r.d = glm::vec3(query.ray.direction);
  r.inv = 1.0f / r.d;  // +-infinity for a zero component: the slab test copes
  uint32_t stack[128];  // depth <= kMedianDepth + log2(n) < 128
  int top = 0;
  uint64_t nodes = 1, tests = 0;
  if (slab(nodes_[0], r, t_max) == kInf) {
    counts.nodes += 1;
    return;
  }
  uint32_t current = 0;
  for (;;) {
    const Node& n = nodes_[current];
    if (n.count > 0) {
      for (uint32_t i = n.first; i < n.first + n.count; ++i) {
        float t, u, v;
        ++tests;
        if (hit_triangle(tris_[i], r, t_max, t, u, v)) {
          if (!on_hit(i, t, u, v, t_max)) {
            counts.nodes += nodes;
            counts.triangles += tests;
            return;
          }
        }
      }
      if (top == 0) break;
      current = stack[--top];
      continue;
    }
    const uint32_t left = n.first, right = n.first + 1;
    float dl = slab(nodes_[left], r, t_max);
    float dr = slab(nodes_[right], r, t_max);
    nodes += 2;
    if (dl == kInf && dr == kInf) {
      if (top == 0) break;
      current = stack[--top];
      continue;
    }
    uint32_t near = left, far = right;
    if (dr < dl) {
      std::swap(near, far);
      std::swap(dl, dr);
    }
    current = near;
    if (dr != kInf) stack[top++] = far;
  }
  counts.nodes += nodes;
  counts.triangles += tests;
}

std::optional<Hit> Bvh::nearest(const RayQuery& query, TraversalCounts& counts,
                                TraversalObserver* observer) const {
  std::optional<Hit> best;
  const float t_max = query.t_max == std::numeric_limits<double>::infinity() ? kInf : float(query.t_max);
  const uint64_t before = counts.triangles;
  traverse<false>(query, t_max, counts, [&](uint32_t i, float t, float u, float v, float& limit) {
    // Ties at equal distance go to the lower scene index, as in brute force.
    if (t < limit || (best && t == limit && index_[i] < best->triangle)) {
      limit = t;
      best = Hit{t, u, v, index_[i]};
    }
    return true;
  });
  if (observer) observer->triangles_tested(static_cast<uint32_t>(counts.triangles - before));
  return best;
}

void Bvh::all_hits(const RayQuery& query, const std::function<bool(const Hit&)>& visit,
                   TraversalCounts& counts, TraversalObserver* observer) const {
  const float t_max = query.t_max == std::numeric_limits<double>::infinity() ? kInf : float(query.t_max);
  const uint64_t before = counts.triangles;
  traverse<true>(query, t_max, counts, [&](uint32_t i, float t, float u, float v, float&) {
    return visit(Hit{t, u, v, index_[i]});
  });
  if (observer) observer->triangles_tested(static_cast<uint32_t>(counts.triangles - before));
}

}  // namespace raystep
