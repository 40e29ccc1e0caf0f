#include "accel/bvh.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <functional>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string_view>

#include "accel/bvh_boxes.hpp"
#include "accel/bvh_leaves.hpp"
#include "core/interrupt.hpp"
#include "geometry/triangle_frame.hpp"
#include "scene/scene.hpp"

namespace raystep {

namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();
// SAH constants, in units of one triangle test.
constexpr float kNodeCost = 1.0f, kTriCost = 1.0f;
constexpr uint32_t kMaxLeaf = 4;           // a node this small becomes a leaf when SAH says so
constexpr uint32_t kHardLeaf = 16;         // ... and always when no split separates its centroids
constexpr int kMedianDepth = 96;           // from this depth on, median splits (bounds the depth)
constexpr int kStackSize = 7 * 128;        // 7 entries per level of the 8-wide tree, which is no
                                           // deeper than the binary one: kMedianDepth + log2(n)
constexpr uint32_t kParallelGrain = 4096;  // subtrees below this size are built by one task
// A child reference (Node::child): a node's index, or a leaf: kLeafBit, its first triangle
// shifted by kCountBits, and its count minus 1 (so at most 16 triangles, 2^27 in all).
constexpr uint32_t kLeafBit = 0x80000000u;
constexpr uint32_t kCountBits = 4;
constexpr uint32_t kCountMask = (1u << kCountBits) - 1;
static_assert(kHardLeaf <= (1u << kCountBits));

// A node of the binary tree the build makes first (then collapsed into 8-wide nodes).
struct BinNode {
  float lo[3];
  uint32_t first;  // interior: the left child (the right is first + 1); leaf: first triangle
  float hi[3];
  uint32_t count;  // 0: interior
};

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

// Centroids are clamped to this, so that lo + hi stays a finite float however large the
// coordinates (a box may reach to infinity: see round_down).
constexpr float kCentroidLimit = std::numeric_limits<float>::max() / 4;

// One triangle during the build: its box (rounded outwards from the double corners) and its
// scene index. The centroid is taken as lo + hi (twice the centre: only order matters).
struct Prim {
  glm::vec3 lo;
  uint32_t id;
  glm::vec3 hi;
  uint32_t pad;
  glm::vec3 c2() const {
    return glm::clamp(lo, -kCentroidLimit, kCentroidLimit) +
           glm::clamp(hi, -kCentroidLimit, kCentroidLimit);
  }
  // One coordinate of c2(), the same float: for the passes that need only the split axis.
  float c2(int k) const {
    return std::clamp(lo[k], -kCentroidLimit, kCentroidLimit) +
           std::clamp(hi[k], -kCentroidLimit, kCentroidLimit);
  }
};

// A double beyond the float range becomes the float infinity on its side, chosen here: the
// plain conversion of such a double is undefined behaviour.
float round_down(double x) {
  constexpr double kFloatMax = std::numeric_limits<float>::max();
  if (x > kFloatMax) return std::numeric_limits<float>::max();
  if (x < -kFloatMax) return -kInf;
  float f = static_cast<float>(x);
  if (static_cast<double>(f) > x) f = std::nextafter(f, -kInf);
  return f;
}
float round_up(double x) {
  constexpr double kFloatMax = std::numeric_limits<float>::max();
  if (x > kFloatMax) return kInf;
  if (x < -kFloatMax) return -std::numeric_limits<float>::max();
  float f = static_cast<float>(x);
  if (static_cast<double>(f) < x) f = std::nextafter(f, kInf);
  return f;
}

struct Task {
  uint32_t slot;  // the node this task fills
  uint32_t begin, end;
  Box box, cbox;  // bounds of the boxes and of the centroids (lo + hi)
  int depth;
};

// Splits one node's triangles, or makes it a leaf. Writes nodes[task.slot]; for a split,
// appends the pair of children to `nodes` and returns their tasks.
class Splitter {
 public:
  explicit Splitter(std::vector<Prim, UninitialisedAllocator<Prim>>& prims) : prims_(prims) {}

  template <class Nodes>
  bool split(const Task& t, Nodes& nodes, Task& left, Task& right) {
    const uint32_t count = t.end - t.begin;
    // Ctrl-C: a build of millions of triangles takes seconds, and the run must stop at once.
    // A node split is a few microseconds or more, so the flag is read often enough and costs
    // nothing measurable.
    if (interrupt_requested()) throw std::runtime_error("the BVH build was interrupted");
    auto leaf = [&] {
      set_box(nodes[t.slot], t.box);
      nodes[t.slot].first = t.begin;
      nodes[t.slot].count = count;
      return false;
    };
    if (count <= 1) return leaf();

    uint32_t mid = t.begin;
    Box lbox, rbox, lc, rc;
    if (t.depth >= kMedianDepth) {
      if (count <= kMaxLeaf) return leaf();
      median(t, mid, lbox, lc, rbox, rc);
    } else if (!sah(t, mid, lbox, lc, rbox, rc)) {
      if (mid == kLeafMarker) return leaf();
      median(t, mid, lbox, lc, rbox, rc);  // no plane separates the centroids
    }
    const auto l = static_cast<uint32_t>(nodes.size());
    nodes.emplace_back();
    nodes.emplace_back();
    set_box(nodes[t.slot], t.box);
    nodes[t.slot].first = l;
    nodes[t.slot].count = 0;
    left = {l, t.begin, mid, lbox, lc, t.depth + 1};
    right = {l + 1, mid, t.end, rbox, rc, t.depth + 1};
    return true;
  }

  static constexpr uint32_t kLeafMarker = 0xFFFFFFFFu;

 private:
  static constexpr int kBins = 32;             // bins of a large node (half as many below 4096)
  static constexpr uint32_t kSweepBelow = 16;  // nodes this small get the exact sweep

  static void set_box(BinNode& n, const Box& b) {
    for (int k = 0; k < 3; ++k) {
      n.lo[k] = b.lo[k];
      n.hi[k] = b.hi[k];
    }
  }

  // The SAH split of a node. True with a split (mid, child bounds); false with mid =
  // kLeafMarker when a leaf is cheaper, or mid = begin when no plane separates the centroids
  // (the caller then splits at the median). Small nodes are swept exactly (every split
  // between sorted centroids, on each axis); larger ones binned, on all three axes in one pass.
  bool sah(const Task& t, uint32_t& mid, Box& lbox, Box& lc, Box& rbox, Box& rc) {
    const uint32_t count = t.end - t.begin;
    if (count <= kSweepBelow) return sweep(t, mid, lbox, lc, rbox, rc);
    const int bins_n = count > 4096 ? kBins : kBins / 2;
    struct Bin {
      Box box;
      uint32_t n = 0;
    };
    Bin bins[3][kBins];
    glm::vec3 scale;
    const glm::vec3 clo = t.cbox.lo;
    for (int k = 0; k < 3; ++k) {
      const float extent = t.cbox.hi[k] - clo[k];
      scale[k] = extent > 0.0f ? bins_n * (1.0f - 1e-6f) / extent : 0.0f;
    }
    // The bin of a centroid coordinate on axis k. Clamped before the conversion to int, which
    // must never see a value out of its range.
    auto bin_of = [&](float c2, int k) {
      const float f = (c2 - clo[k]) * scale[k];
      return f > 0.0f ? static_cast<int>(std::min(f, float(bins_n - 1))) : 0;
    };
    // The binning pass is the build's hottest loop: each triangle's centroid is formed once
    // and binned on all three axes.
    for (uint32_t i = t.begin; i < t.end; ++i) {
      const Prim& p = prims_[i];
      const glm::vec3 c = p.c2();
      for (int k = 0; k < 3; ++k) {
        Bin& bin = bins[k][bin_of(c[k], k)];
        bin.box.lo = glm::min(bin.box.lo, p.lo);
        bin.box.hi = glm::max(bin.box.hi, p.hi);
        ++bin.n;
      }
    }
    float best = kInf;
    int best_axis = -1, best_plane = 0;
    for (int k = 0; k < 3; ++k) {
      if (scale[k] == 0.0f) continue;
      float right_area[kBins];
      uint32_t right_n[kBins];
      Box acc;
      uint32_t n = 0;
      for (int b = bins_n - 1; b > 0; --b) {
        acc.grow(bins[k][b].box);
        n += bins[k][b].n;
        right_area[b] = acc.area();
        right_n[b] = n;
      }
      acc = Box{};
      n = 0;
      for (int b = 0; b < bins_n - 1; ++b) {
        acc.grow(bins[k][b].box);
        n += bins[k][b].n;
        if (n == 0 || right_n[b + 1] == 0) continue;
        const float cost = acc.area() * n + right_area[b + 1] * right_n[b + 1];
        if (cost < best) {
          best = cost;
          best_axis = k;
          best_plane = b + 1;
        }
      }
    }
    if (declines_split(t, best_axis, best, mid)) return false;
    // Partition, gathering each side's bounds on the way.
    const int k = best_axis;
    Prim* l = prims_.data() + t.begin;
    Prim* r = prims_.data() + t.end;
    while (l < r) {
      if (bin_of(l->c2(k), k) < best_plane) {
        grow(lbox, lc, *l);
        ++l;
      } else {
        --r;
        std::swap(*l, *r);
        grow(rbox, rc, *r);
      }
    }
    mid = static_cast<uint32_t>(l - prims_.data());
    return true;
  }

  // Both SAH searches end the same way: no plane found (a leaf if small enough, else mid =
  // begin asks for the median split), or a leaf cheaper than the best split. True: no split.
  bool declines_split(const Task& t, int best_axis, float best, uint32_t& mid) const {
    const uint32_t count = t.end - t.begin;
    if (best_axis < 0) {
      mid = count <= kHardLeaf ? kLeafMarker : t.begin;
      return true;
    }
    if (leaf_is_cheaper(t, best)) {
      mid = kLeafMarker;
      return true;
    }
    return false;
  }

  bool leaf_is_cheaper(const Task& t, float best) const {
    const uint32_t count = t.end - t.begin;
    const float split_cost = kNodeCost + kTriCost * best / std::max(t.box.area(), 1e-30f);
    return count <= kMaxLeaf && split_cost >= kTriCost * count;
  }

  static void grow(Box& box, Box& cbox, const Prim& p) {
    box.lo = glm::min(box.lo, p.lo);
    box.hi = glm::max(box.hi, p.hi);
    cbox.grow(p.c2());
  }

  // The exact SAH of a small node: every split between its centroids sorted on each axis.
  bool sweep(const Task& t, uint32_t& mid, Box& lbox, Box& lc, Box& rbox, Box& rc) {
    const uint32_t count = t.end - t.begin;
    Prim* first = prims_.data() + t.begin;
    float best = kInf;
    int best_axis = -1;
    uint32_t best_split = 0;
    uint8_t order[kSweepBelow];
    float right_area[kSweepBelow];
    for (int k = 0; k < 3; ++k) {
      if (!(t.cbox.hi[k] > t.cbox.lo[k])) continue;
      for (uint32_t i = 0; i < count; ++i) order[i] = uint8_t(i);
      std::sort(order, order + count,
                [&](uint8_t a, uint8_t b) { return before(first[a], first[b], k); });
      Box acc;
      for (uint32_t i = count; i-- > 1;) {
        acc.lo = glm::min(acc.lo, first[order[i]].lo);
        acc.hi = glm::max(acc.hi, first[order[i]].hi);
        right_area[i] = acc.area();
      }
      acc = Box{};
      for (uint32_t i = 1; i < count; ++i) {
        acc.lo = glm::min(acc.lo, first[order[i - 1]].lo);
        acc.hi = glm::max(acc.hi, first[order[i - 1]].hi);
        // Only between different centroids: equal ones cannot be told apart by a plane.
        if (!(first[order[i - 1]].c2(k) < first[order[i]].c2(k))) continue;
        const float cost = acc.area() * i + right_area[i] * (count - i);
        if (cost < best) {
          best = cost;
          best_axis = k;
          best_split = i;
        }
      }
    }
    if (declines_split(t, best_axis, best, mid)) return false;
    const int k = best_axis;
    std::sort(first, first + count, [&](const Prim& a, const Prim& b) { return before(a, b, k); });
    mid = t.begin + best_split;
    for (uint32_t i = 0; i < count; ++i) {
      if (i < best_split)
        grow(lbox, lc, first[i]);
      else
        grow(rbox, rc, first[i]);
    }
    return true;
  }

  static bool before(const Prim& a, const Prim& b, int k) {
    const float ca = a.c2(k), cb = b.c2(k);
    return ca < cb || (ca == cb && a.id < b.id);
  }

  // Half the triangles each way along the longest centroid axis.
  void median(const Task& t, uint32_t& mid, Box& lbox, Box& lc, Box& rbox, Box& rc) {
    const glm::vec3 ext = t.cbox.hi - t.cbox.lo;
    const int k = ext.x > ext.y ? (ext.x > ext.z ? 0 : 2) : (ext.y > ext.z ? 1 : 2);
    mid = t.begin + (t.end - t.begin) / 2;
    std::nth_element(prims_.begin() + t.begin, prims_.begin() + mid, prims_.begin() + t.end,
                     [&](const Prim& a, const Prim& b) { return before(a, b, k); });
    for (uint32_t i = t.begin; i < t.end; ++i) {
      const Prim& p = prims_[i];
      Box& box = i < mid ? lbox : rbox;
      Box& cb = i < mid ? lc : rc;
      box.lo = glm::min(box.lo, p.lo);
      box.hi = glm::max(box.hi, p.hi);
      cb.grow(p.c2());
    }
  }

  std::vector<Prim, UninitialisedAllocator<Prim>>& prims_;
};

template <class Nodes>
void build_serial(Splitter& splitter, Nodes& nodes, const Task& root) {
  std::vector<Task> stack{root};
  while (!stack.empty()) {
    const Task t = stack.back();
    stack.pop_back();
    Task l, r;
    if (splitter.split(t, nodes, l, r)) {
      stack.push_back(r);
      stack.push_back(l);
    }
  }
}

template <class F>
void parallel_or_serial(int threads, size_t n, size_t grain, const F& f) {
  if (threads == 1) {
    f(size_t{0}, n);
    return;
  }
  tbb::parallel_for(tbb::blocked_range<size_t>(0, n, grain),
                    [&](const tbb::blocked_range<size_t>& r) { f(r.begin(), r.end()); });
}

}  // namespace

const char* bvh_isa_name(BvhIsa isa) { return isa == BvhIsa::avx2 ? "avx2" : "sse"; }

BvhIsa pick_bvh_isa() {
  const char* asked = std::getenv("RAYSTEP_ISA");
  if (asked && std::string_view(asked) == "sse") return BvhIsa::sse;
  return cpu_has_avx2() ? BvhIsa::avx2 : BvhIsa::sse;
}

Bvh::Bvh(const Scene& scene, int threads, BvhIsa isa)
    : isa_(isa == BvhIsa::avx2 && cpu_has_avx2() ? BvhIsa::avx2 : BvhIsa::sse) {
  const auto start = std::chrono::steady_clock::now();
  if (threads > 0) {
    tbb::task_arena arena(threads);
    arena.execute([&] { build(scene, threads); });
  } else {
    build(scene, 0);
  }
  stats_.build_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  stats_.build_threads = threads > 0 ? threads : tbb::this_task_arena::max_concurrency();
}

void Bvh::build(const Scene& scene, int threads) {
  if (scene.triangles.size() >= (size_t{1} << (31 - kCountBits))) {
    throw std::runtime_error("bvh: too many triangles for its leaf references");
  }
  const auto n = static_cast<uint32_t>(scene.triangles.size());
  if (n == 0) return;
  std::vector<Prim, UninitialisedAllocator<Prim>> prims(n);
  parallel_or_serial(threads, n, 16384, [&](size_t b, size_t e) {
    for (size_t t = b; t < e; ++t) {
      Prim& p = prims[t];
      Vec3 lo = scene.vertex(uint32_t(t), 0), hi = lo;
      for (int k = 1; k < 3; ++k) {
        lo = glm::min(lo, scene.vertex(uint32_t(t), k));
        hi = glm::max(hi, scene.vertex(uint32_t(t), k));
      }
      for (int k = 0; k < 3; ++k) {
        p.lo[k] = round_down(lo[k]);
        p.hi[k] = round_up(hi[k]);
      }
      p.id = uint32_t(t);
      p.pad = 0;
    }
  });
  Task root{0, 0, n, {}, {}, 0};
  for (const Prim& p : prims) {
    root.box.lo = glm::min(root.box.lo, p.lo);
    root.box.hi = glm::max(root.box.hi, p.hi);
    root.cbox.grow(p.c2());
  }
  scene_scale_ =
      std::max({std::abs(root.box.lo.x), std::abs(root.box.lo.y), std::abs(root.box.lo.z),
                std::abs(root.box.hi.x), std::abs(root.box.hi.y), std::abs(root.box.hi.z)});

  // 1. The binary tree. Its top: a node splits its triangles, then its two halves are split
  // at the same time (TBB tasks), down to subtrees small enough for one task each; those
  // nodes go to a small tree of their own, laid out afterwards in a fixed order. Then the
  // subtrees, in parallel, each into its own array; then the arrays appended in order. The
  // tree is the same whatever the number of threads.
  struct Top {
    Task task;
    BinNode node{};
    bool job = false, leaf = false;
    std::unique_ptr<Top> left, right;
  };
  std::function<void(Top&)> split_top = [&](Top& top) {
    if (top.task.end - top.task.begin < kParallelGrain) {
      top.job = true;
      return;
    }
    Splitter s(prims);
    std::vector<BinNode> tmp(1);
    Task t = top.task;
    t.slot = 0;
    Task l, r;
    const bool split = s.split(t, tmp, l, r);
    top.node = tmp[0];
    if (!split) {
      top.leaf = true;
      return;
    }
    top.left = std::make_unique<Top>();
    top.right = std::make_unique<Top>();
    top.left->task = l;
    top.right->task = r;
    if (threads == 1) {
      split_top(*top.left);
      split_top(*top.right);
    } else {
      tbb::parallel_invoke([&] { split_top(*top.left); }, [&] { split_top(*top.right); });
    }
  };
  Top top;
  top.task = root;
  split_top(top);
  std::vector<BinNode> bin;
  bin.reserve(2 * size_t(n));
  bin.emplace_back();
  std::vector<Task> jobs;
  std::function<void(const Top&, uint32_t)> place = [&](const Top& t, uint32_t slot) {
    if (t.job) {
      jobs.push_back(t.task);
      jobs.back().slot = slot;
      return;
    }
    bin[slot] = t.node;
    if (t.leaf) return;
    const auto l = static_cast<uint32_t>(bin.size());
    bin.emplace_back();
    bin.emplace_back();
    bin[slot].first = l;
    bin[slot].count = 0;
    place(*t.left, l);
    place(*t.right, l + 1);
  };
  place(top, 0);
  std::sort(jobs.begin(), jobs.end(),
            [](const Task& a, const Task& b) { return a.begin < b.begin; });
  std::vector<std::vector<BinNode>> local(jobs.size());
  auto build_job = [&](size_t j) {
    Splitter s(prims);
    local[j].reserve(2 * size_t(jobs[j].end - jobs[j].begin));
    local[j].emplace_back();
    Task t = jobs[j];
    t.slot = 0;
    build_serial(s, local[j], t);
  };
  if (threads == 1) {
    for (size_t j = 0; j < jobs.size(); ++j) build_job(j);
  } else {
    tbb::parallel_for(size_t{0}, jobs.size(), build_job);
  }
  for (size_t j = 0; j < jobs.size(); ++j) {
    // local[j][0] goes to the job's slot; local[j][i >= 1] to offset + i - 1.
    const auto offset = static_cast<uint32_t>(bin.size());
    auto fix = [&](BinNode nd) {
      if (nd.count == 0) nd.first = offset + nd.first - 1;
      return nd;
    };
    bin[jobs[j].slot] = fix(local[j][0]);
    for (size_t i = 1; i < local[j].size(); ++i) bin.push_back(fix(local[j][i]));
    std::vector<BinNode>().swap(local[j]);
  }

  // The binary tree's SAH cost, for the statistics.
  auto area = [](const BinNode& nd) {
    Box b;
    b.lo = glm::vec3(nd.lo[0], nd.lo[1], nd.lo[2]);
    b.hi = glm::vec3(nd.hi[0], nd.hi[1], nd.hi[2]);
    return b.area();
  };
  {
    const double root_area = std::max(area(bin[0]), 1e-30f);
    double cost = 0.0;
    for (const BinNode& nd : bin)
      cost += area(nd) / root_area * (nd.count ? kTriCost * nd.count : kNodeCost);
    stats_.sah_cost = cost;
  }

  // 2. Collapse into 8-wide nodes: a node takes its two children, then keeps replacing the
  // interior child of largest surface area by that child's two children, up to eight.
  nodes_.clear();
  nodes_.reserve(bin.size() / 2 + 1);
  struct Pending4 {
    uint32_t node4, bin;
    int depth;
  };
  std::vector<Pending4> todo{{0, 0, 0}};
  nodes_.emplace_back();
  while (!todo.empty()) {
    const Pending4 p = todo.back();
    todo.pop_back();
    stats_.depth = std::max(stats_.depth, p.depth);
    uint32_t kids[kWidth];
    int k = 0;
    if (bin[p.bin].count > 0) {
      kids[k++] = p.bin;  // a tree that is a single leaf: a root with one child
    } else {
      kids[k++] = bin[p.bin].first;
      kids[k++] = bin[p.bin].first + 1;
      while (k < kWidth) {
        int widest = -1;
        float widest_area = -1.0f;
        for (int i = 0; i < k; ++i) {
          if (bin[kids[i]].count == 0 && area(bin[kids[i]]) > widest_area) {
            widest_area = area(bin[kids[i]]);
            widest = i;
          }
        }
        if (widest < 0) break;
        const uint32_t split = kids[widest];
        kids[widest] = bin[split].first;
        kids[k++] = bin[split].first + 1;
      }
    }
    Node out;
    for (int i = 0; i < kWidth; ++i) {
      out.lo_x[i] = out.lo_y[i] = out.lo_z[i] = kInf;  // an empty slot: no ray meets it
      out.hi_x[i] = out.hi_y[i] = out.hi_z[i] = -kInf;
      out.child[i] = 0;
    }
    out.used = static_cast<uint8_t>(k);
    for (int i = 0; i < k; ++i) {
      const BinNode& c = bin[kids[i]];
      out.lo_x[i] = c.lo[0];
      out.lo_y[i] = c.lo[1];
      out.lo_z[i] = c.lo[2];
      out.hi_x[i] = c.hi[0];
      out.hi_y[i] = c.hi[1];
      out.hi_z[i] = c.hi[2];
      if (c.count > 0) {
        out.child[i] = kLeafBit | (c.first << kCountBits) | (c.count - 1);
        ++stats_.leaves;
        stats_.largest_leaf = std::max<size_t>(stats_.largest_leaf, c.count);
      } else {
        out.child[i] = static_cast<uint32_t>(nodes_.size());
        nodes_.emplace_back();
        todo.push_back({out.child[i], kids[i], p.depth + 1});
      }
    }
    nodes_[p.node4] = out;
  }
  nodes_.shrink_to_fit();
  std::vector<BinNode>().swap(bin);

  index_.resize(n);
  tris_.resize(n);
  parallel_or_serial(threads, n, 16384, [&](size_t b, size_t e) {
    for (size_t i = b; i < e; ++i) {
      const uint32_t t = prims[i].id;
      index_[i] = t;
      const Vec3 a = scene.vertex(t, 0), b = scene.vertex(t, 1), c = scene.vertex(t, 2);
      tris_[i] = {{a.x, b.x, c.x}, {a.y, b.y, c.y}, {a.z, b.z, c.z}};
    }
  });
  stats_.nodes = nodes_.size();
  stats_.bytes = nodes_.capacity() * sizeof(Node) + tris_.capacity() * sizeof(Tri) +
                 index_.capacity() * sizeof(uint32_t);
}

bool Bvh::refit(const Scene& scene, int threads) {
  const size_t n = index_.size();
  if (scene.triangles.size() != n) return false;
  if (n == 0) return true;
  // The corners, in leaf order, from where the triangles are now.
  parallel_or_serial(threads, n, 16384, [&](size_t b, size_t e) {
    for (size_t i = b; i < e; ++i) {
      const uint32_t t = index_[i];
      const Vec3 a = scene.vertex(t, 0), p = scene.vertex(t, 1), c = scene.vertex(t, 2);
      tris_[i] = {{a.x, p.x, c.x}, {a.y, p.y, c.y}, {a.z, p.z, c.z}};
    }
  });
  // The boxes, from the leaves up: the collapse appends a node's children after it, so every
  // node comes before its children and a walk from the last node back meets children first.
  // A leaf's box is the union of its triangles' boxes, each rounded outwards from the double
  // corners, as the build's records were (Prim): so the boxes bound the triangles, and the
  // answers stay exactly brute force's.
  auto slot_box = [&](uint32_t child) {
    Box box;
    if (child & kLeafBit) {
      const uint32_t first = (child & ~kLeafBit) >> kCountBits;
      const uint32_t count = (child & kCountMask) + 1;
      for (uint32_t i = first; i < first + count; ++i) {
        const Tri& t = tris_[i];
        for (int k = 0; k < 3; ++k) {  // corner k
          box.grow(glm::vec3(round_down(t.x[k]), round_down(t.y[k]), round_down(t.z[k])));
          box.grow(glm::vec3(round_up(t.x[k]), round_up(t.y[k]), round_up(t.z[k])));
        }
      }
    } else {
      const Node& c = nodes_[child];
      for (int i = 0; i < c.used; ++i) {
        box.grow(glm::vec3(c.lo_x[i], c.lo_y[i], c.lo_z[i]));
        box.grow(glm::vec3(c.hi_x[i], c.hi_y[i], c.hi_z[i]));
      }
    }
    return box;
  };
  Box root;
  for (size_t k = nodes_.size(); k-- > 0;) {
    Node& node = nodes_[k];
    for (int i = 0; i < node.used; ++i) {
      const Box b = slot_box(node.child[i]);
      node.lo_x[i] = b.lo.x;
      node.lo_y[i] = b.lo.y;
      node.lo_z[i] = b.lo.z;
      node.hi_x[i] = b.hi.x;
      node.hi_y[i] = b.hi.y;
      node.hi_z[i] = b.hi.z;
      if (k == 0) root.grow(b);
    }
  }
  scene_scale_ = std::max({std::abs(root.lo.x), std::abs(root.lo.y), std::abs(root.lo.z),
                           std::abs(root.hi.x), std::abs(root.hi.y), std::abs(root.hi.z)});
  ++stats_.refits;
  return true;
}

namespace {

// The float distance beyond which no box can hold a hit nearer than `t` (a double).
inline float box_limit(double t, float pad) {
  if (!(t < std::numeric_limits<double>::max())) return kInf;
  return static_cast<float>(t) * (1.0f + 1e-6f) + 2.0f * pad;
}

// The engine's frame test on a candidate (accel/bvh_leaves.hpp has rejected the others with
// its steps 1 to 3): intersect_triangle_in_frame on the same transformed corners
// intersect_triangle_frame would give it, so the result is bit for bit the engine's.
inline std::optional<TriangleHit> exact_test(const FrameRows& f, const Bvh::Tri& t) {
  auto corner = [&](int k) {
    Vec3 p;
    for (int r = 0; r < 3; ++r) {
      const double* m = f.m + 4 * r;
      p[r] = m[0] * t.x[k] + m[1] * t.y[k] + m[2] * t.z[k] + m[3];
    }
    return p;
  };
  return intersect_triangle_in_frame(corner(0), corner(1), corner(2));
}

}  // namespace

// Always inlined: into traverse_octant_avx2 for AVX2 (so that the box tests inline into it),
// into traverse_isa for the fallback.
template <int kOctant, bool kOrdered, bool kAvx2, class OnHit>
__attribute__((always_inline)) inline void Bvh::traverse_octant(const RayQuery& query,
                                                                const BoxRay& r, double t_max,
                                                                TraversalCounts& counts,
                                                                OnHit& on_hit) const {
  const FrameRows frame(query.frame);
  double limit_d = t_max;
  float limit = box_limit(limit_d, r.pad);
  // A stack entry: a child reference (node or leaf, see Node4::child) and the distance at
  // which the ray enters its box.
  struct Entry {
    uint32_t ref;
    float t;
  };
  Entry stack[kStackSize];
  int top = 0;
  uint64_t visited = 0, tested = 0;
  uint32_t current = 0;
  for (;;) {
    if (!(current & kLeafBit)) {
      const Node& n = nodes_[current];
      alignas(32) float t[kWidth];
      // Only the slots in use: an unused one's empty box is met by no ordinary ray, but a ray
      // whose float origin is infinite (coordinates past the float range) gives NaN there,
      // which the AVX max/min pass over; the slot's child 0 would be the root again.
      unsigned mask =
          (kAvx2 ? slab8_avx2<kOctant>(n, r, limit, t) : slab8_sse<kOctant>(n, r, limit, t)) &
          ((1u << n.used) - 1);
      visited += n.used;
      if (mask != 0) {
        // The children met, nearest first: the nearest becomes current, the others are
        // pushed farthest first. One or two children met are the common cases.
        const int i0 = __builtin_ctz(mask);
        mask &= mask - 1;
        if (mask == 0) {
          current = n.child[i0];
          continue;
        }
        if constexpr (!kOrdered) {
          // Any order will do (shadow feelers want every hit): push the rest as they come.
          current = n.child[i0];
          while (mask) {
            const int i = __builtin_ctz(mask);
            mask &= mask - 1;
            stack[top++] = {n.child[i], t[i]};
          }
          continue;
        }
        const int i1 = __builtin_ctz(mask);
        mask &= mask - 1;
        if (mask == 0) {
          const bool swap = t[i1] < t[i0];
          const int near = swap ? i1 : i0, far = swap ? i0 : i1;
          stack[top++] = {n.child[far], t[far]};
          current = n.child[near];
          continue;
        }
        Entry hit[kWidth] = {{n.child[i0], t[i0]}, {n.child[i1], t[i1]}};
        int k = 2;
        if (hit[1].t < hit[0].t) std::swap(hit[0], hit[1]);
        while (mask) {
          const int i = __builtin_ctz(mask);
          mask &= mask - 1;
          const Entry e{n.child[i], t[i]};
          int j = k++;
          for (; j > 0 && hit[j - 1].t > e.t; --j) hit[j] = hit[j - 1];
          hit[j] = e;
        }
        for (int j = k - 1; j > 0; --j) stack[top++] = hit[j];
        current = hit[0].ref;
        continue;
      }
    } else {
      const uint32_t first = (current & ~kLeafBit) >> kCountBits;
      const uint32_t count = (current & kCountMask) + 1;
      const uint32_t end = first + count;
      tested += count;
      uint32_t live = kAvx2 ? leaf_candidates_avx2(frame, &tris_[first], count)
                            : leaf_candidates_scalar(frame, &tris_[first], count);
      while (live) {
        const uint32_t i = first + __builtin_ctz(live);
        live &= live - 1;
        if (auto h = exact_test(frame, tris_[i])) {
          if (!on_hit(i, *h, limit_d)) {
            counts.nodes += visited;
            counts.triangles += tested - (end - i - 1);
            return;
          }
          limit = box_limit(limit_d, r.pad);
        }
      }
    }
    // Pop the next node or leaf that still begins before the nearest hit.
    for (;;) {
      if (top == 0) {
        counts.nodes += visited;
        counts.triangles += tested;
        return;
      }
      const Entry e = stack[--top];
      if (e.t <= limit) {
        current = e.ref;
        break;
      }
    }
  }
}

template <bool kOrdered, class OnHit>
void Bvh::traverse(const RayQuery& query, double t_max, TraversalCounts& counts,
                   OnHit&& on_hit) const {
  if (nodes_.empty()) return;
  const BoxRay r = make_box_ray(query.ray, scene_scale_);
  if (isa_ == BvhIsa::avx2) return traverse_isa<true, kOrdered>(query, r, t_max, counts, on_hit);
  return traverse_isa<false, kOrdered>(query, r, t_max, counts, on_hit);
}

template <int kOctant, bool kOrdered, class OnHit>
void Bvh::traverse_octant_avx2(const RayQuery& query, const BoxRay& r, double t_max,
                               TraversalCounts& counts, OnHit& on_hit) const {
  traverse_octant<kOctant, kOrdered, true>(query, r, t_max, counts, on_hit);
}

// One instance of the traversal per octant and per instruction set, chosen once per ray.
template <bool kAvx2, bool kOrdered, class OnHit>
void Bvh::traverse_isa(const RayQuery& query, const BoxRay& r, double t_max,
                       TraversalCounts& counts, OnHit& on_hit) const {
  if constexpr (kAvx2) {
    switch (r.octant) {
#define RAYSTEP_OCTANT(o) \
  case o:                 \
    return traverse_octant_avx2<o, kOrdered>(query, r, t_max, counts, on_hit);
      RAYSTEP_OCTANT(0)
      RAYSTEP_OCTANT(1)
      RAYSTEP_OCTANT(2)
      RAYSTEP_OCTANT(3)
      RAYSTEP_OCTANT(4)
      RAYSTEP_OCTANT(5)
      RAYSTEP_OCTANT(6)
#undef RAYSTEP_OCTANT
      default:
        return traverse_octant_avx2<7, kOrdered>(query, r, t_max, counts, on_hit);
    }
  }
  switch (r.octant) {
    case 0:
      return traverse_octant<0, kOrdered, kAvx2>(query, r, t_max, counts, on_hit);
    case 1:
      return traverse_octant<1, kOrdered, kAvx2>(query, r, t_max, counts, on_hit);
    case 2:
      return traverse_octant<2, kOrdered, kAvx2>(query, r, t_max, counts, on_hit);
    case 3:
      return traverse_octant<3, kOrdered, kAvx2>(query, r, t_max, counts, on_hit);
    case 4:
      return traverse_octant<4, kOrdered, kAvx2>(query, r, t_max, counts, on_hit);
    case 5:
      return traverse_octant<5, kOrdered, kAvx2>(query, r, t_max, counts, on_hit);
    case 6:
      return traverse_octant<6, kOrdered, kAvx2>(query, r, t_max, counts, on_hit);
    default:
      return traverse_octant<7, kOrdered, kAvx2>(query, r, t_max, counts, on_hit);
  }
}

std::optional<Hit> Bvh::nearest(const RayQuery& query, TraversalCounts& counts,
                                TraversalObserver* observer) const {
  std::optional<Hit> best;
  const uint64_t before = counts.triangles;
  traverse<true>(query, query.t_max, counts, [&](uint32_t i, const TriangleHit& h, double& limit) {
    // As brute force: strictly nearer wins; of two at the same distance, the lower scene index.
    const uint32_t tri = index_[i];
    if (h.t < limit || (best && h.t == limit && tri < best->triangle)) {
      limit = h.t;
      best = Hit{h.t, h.u, h.v, tri};
    }
    return true;
  });
  if (observer) observer->triangles_tested(static_cast<uint32_t>(counts.triangles - before));
  return best;
}

void Bvh::all_hits(const RayQuery& query, const std::function<bool(const Hit&)>& visit,
                   TraversalCounts& counts, TraversalObserver* observer) const {
  const uint64_t before = counts.triangles;
  const double t_max = query.t_max;
  traverse<false>(query, t_max, counts, [&](uint32_t i, const TriangleHit& h, double&) {
    if (!(h.t < t_max)) return true;
    return visit(Hit{h.t, h.u, h.v, index_[i]});
  });
  if (observer) observer->triangles_tested(static_cast<uint32_t>(counts.triangles - before));
}

}  // namespace raystep
