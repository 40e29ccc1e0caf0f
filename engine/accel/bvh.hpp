#pragma once
// A bounding volume hierarchy of axis-aligned boxes, built with the surface area heuristic
// (SAH) over binned centroids: the engine's default for final renders (lesson 7, "what a SAH
// BVH does differently"). Where the sphere tree cuts space into fixed octants around a centre,
// the BVH cuts the triangle list where the expected cost of a ray is least:
//     cost(split) = C_node + (A_left / A) N_left C_tri + (A_right / A) N_right C_tri,
// A the surface areas of the boxes (the chance that a ray through the parent box also passes
// through a child's), N the triangle counts; a node becomes a leaf when no split is cheaper
// than testing its triangles.
//
// The binary tree is then collapsed into an 8-wide one: a node keeps replacing its widest
// interior child by that child's two children until it has eight, so a ray visits about a
// third as many nodes, and each visit tests eight boxes at once: with AVX2 instructions when
// the processor has them, chosen at run time (accel/bvh_boxes.hpp; the build uses no -march;
// the whole traversal is compiled twice, for AVX2 and for baseline x86-64), or with a loop
// the compiler turns into SSE.
//
// Layout, for speed with one ray at a time:
//   - 256-byte nodes, 64-byte aligned: the eight children's boxes in float (rounded outwards),
//     as six arrays of eight, then the eight child references (a node, or a leaf's run of
//     triangles packed with its count);
//   - the triangles' corners copied in leaf order, in double, by coordinate (Tri), so a leaf
//     is one contiguous run, no index is followed until a hit is found, and the first steps
//     of the triangle test transform a triangle's three corners in one AVX2 instruction per
//     term (accel/bvh_leaves.hpp).
// Traversal: one ray, a stack; the near and far slab planes of each axis are chosen once per
// ray from the signs of its direction (the traversal is compiled once per octant); the
// children a ray meets are entered nearest first, the others pushed with their entry
// distances, and popped entries that begin beyond the nearest hit so far are skipped. Shadow
// feelers (all_hits) need every hit, not the nearest: they take the children in any order and
// never shrink the segment.
// Build: SAH with 32 bins on large nodes, 16 below 4,096 triangles, an exact sweep below 16;
// leaves of up to 4 triangles (16 when they cannot be split). The top of the tree is split in
// parallel TBB tasks and the subtrees built in parallel; the tree is the same for any number
// of threads.
//
// Exactness: the boxes only decide which triangles are tested, and they are conservative
// (rounded outwards, and widened per ray by a bound on the float error). Each triangle is
// tested with the engine's own double-precision test in the ray's frame, its first three
// steps in AVX2 on the same double arithmetic, the same bits (SPEC 3,
// geometry/triangle_frame.hpp), on the same corners in the same order as brute force, so the
// BVH returns exactly what brute force returns (same triangle, same distance bits, the lower
// index of two at equal distance) and inherits the test's tie rule: no cracks at shared edges.
// The frame test is brute force's at stage frames and later (at stage primary brute force
// uses the world-space test instead, and answers may differ at edges).
// Range: the boxes are floats, so this holds while every coordinate, of the triangles and of
// the ray's origin, is within kExactRange (far beyond the scene loader's +-1e9). Past the
// float range a box reaches to infinity and a ray's float origin is infinite: the BVH still
// builds and answers without fault for any finite numbers, but it may miss a hit there.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <new>
#include <utility>
#include <vector>

#include "accel/accelerator.hpp"
#include "core/large_arrays.hpp"

namespace raystep {

// Gives the node array 64-byte alignment, so that a node starts on a cache line.
template <class T, size_t kAlign>
struct AlignedAllocator {
  using value_type = T;
  template <class U>
  struct rebind {
    using other = AlignedAllocator<U, kAlign>;
  };
  AlignedAllocator() = default;
  template <class U>
  AlignedAllocator(const AlignedAllocator<U, kAlign>&) {}
  T* allocate(size_t n) {
    return static_cast<T*>(::operator new(n * sizeof(T), std::align_val_t(kAlign)));
  }
  void deallocate(T* p, size_t) { ::operator delete(p, std::align_val_t(kAlign)); }
  friend bool operator==(const AlignedAllocator&, const AlignedAllocator&) { return true; }
};

// Leaves the elements of a vector uninitialised on resize (the build writes every one, and on
// a large scene zeroing them first costs as much as writing them), and puts a large vector in
// huge pages (core/large_arrays.hpp: fewer page faults while the build first writes it).
template <class T>
struct UninitialisedAllocator : std::allocator<T> {
  template <class U>
  struct rebind {
    using other = UninitialisedAllocator<U>;
  };
  UninitialisedAllocator() = default;
  template <class U>
  UninitialisedAllocator(const UninitialisedAllocator<U>&) {}
  T* allocate(size_t n) {
    static_assert(alignof(T) <= __STDCPP_DEFAULT_NEW_ALIGNMENT__, "the heap's alignment must do");
    if (n > size_t(-1) / sizeof(T)) throw std::bad_array_new_length();
    return static_cast<T*>(allocate_large_array(n * sizeof(T)));
  }
  void deallocate(T* p, size_t n) noexcept { free_large_array(p, n * sizeof(T)); }
  template <class U>
  void construct(U* p) noexcept {
    ::new (static_cast<void*>(p)) U;
  }
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
};

struct BvhStats {
  size_t nodes = 0, leaves = 0;  // 8-wide nodes; leaves (runs of triangles)
  int depth = 0;                 // levels of 8-wide nodes below the root
  double build_seconds = 0.0;
  size_t bytes = 0;         // nodes + triangle copies + index
  size_t largest_leaf = 0;  // triangles in the fullest leaf
  double sah_cost = 0.0;  // the binary tree's SAH cost, in triangle tests per ray through the root
  int build_threads = 1;  // threads the build used
  int refits = 0;         // refit() calls since the build
};

// The instructions a BVH tests its boxes with (accel/bvh_boxes.hpp). Both give the same
// answers and visit the same nodes; only the speed differs.
enum class BvhIsa : uint8_t {
  sse,   // the fallback, on every x86-64 (and the plain loop on any other processor)
  avx2,  // eight boxes per instruction
};
const char* bvh_isa_name(BvhIsa isa);
// The fastest this processor runs, unless the environment variable RAYSTEP_ISA says "sse"
// (to test or measure the fallback on a machine that has AVX2).
BvhIsa pick_bvh_isa();

struct BoxRay;  // the ray as the boxes see it (accel/bvh_boxes.hpp)

// Marks a function compiled for AVX2 alone, whatever the build's flags (run only when
// cpu_has_avx2() says so).
#if defined(__x86_64__) || defined(__i386__)
#define RAYSTEP_TARGET_AVX2 __attribute__((target("avx2")))
#else
#define RAYSTEP_TARGET_AVX2
#endif

class Bvh final : public Accelerator {
 public:
  // Coordinates up to this size give exactly brute force's answers (see "Range" above).
  static constexpr double kExactRange = 1e30;

  static constexpr int kWidth = 8;  // children per node
  // Eight children per node, their boxes side by side (structure of arrays), so one visit
  // tests eight boxes in one instruction. A child is an interior node (count 0: child is its
  // index in nodes()) or a leaf (child is its first triangle in leaf order, count how many);
  // an unused slot has an empty box (lo = +inf, hi = -inf) that no ray meets.
  struct alignas(64) Node {
    float lo_x[kWidth], hi_x[kWidth], lo_y[kWidth], hi_y[kWidth], lo_z[kWidth], hi_z[kWidth];
    uint32_t child[kWidth];  // a node's index, or a leaf: 1 << 31 | first << 4 | (count - 1)
    uint8_t used;            // slots in use, 1 to kWidth
  };
  // A triangle's corners (the scene's, in the scene's order) by coordinate: x holds the x of
  // corners a, b, c, so that three lanes of an AVX2 register hold one coordinate of the three
  // corners (accel/bvh_leaves.hpp). 72 bytes, as three corners are.
  struct Tri {
    double x[3], y[3], z[3];
  };

  // threads: 0 = as many as TBB gives (the build's top levels split in parallel), 1 = serial.
  // The tree is the same whatever the number of threads. isa: the box test's instructions
  // (AVX2 asked for on a processor without it gives the fallback).
  explicit Bvh(const Scene& scene, int threads = 0, BvhIsa isa = pick_bvh_isa());

  std::string name() const override { return accel_name(AccelKind::bvh); }
  std::optional<TriangleTest> triangle_test() const override { return TriangleTest::frame; }
  std::optional<Hit> nearest(const RayQuery& query, TraversalCounts& counts,
                             TraversalObserver* observer) const override;
  void all_hits(const RayQuery& query, const std::function<bool(const Hit&)>& visit,
                TraversalCounts& counts, TraversalObserver* observer) const override;

  // The same tree over `scene` after its triangles moved: the scene must hold the triangles
  // the tree was built on, in the same order, each perhaps somewhere else (the live mode's
  // object moves, docs/live.md). The corners are read again and every box is recomputed from
  // the leaves up, in a few milliseconds where a build takes a hundred; the answers stay
  // exact (the boxes bound the triangles), only the tree may fit the new places worse than a
  // new build would. False, changing nothing, when the scene has another number of triangles.
  bool refit(const Scene& scene, int threads = 0);

  const BvhStats& stats() const { return stats_; }
  BvhIsa isa() const { return isa_; }
  using NodeArray = std::vector<Node, AlignedAllocator<Node, 64>>;
  // nodes()[0] is the root.
  const NodeArray& nodes() const { return nodes_; }
  // Leaf order -> scene triangle.
  const std::vector<uint32_t, UninitialisedAllocator<uint32_t>>& triangle_order() const {
    return index_;
  }

 private:
  void build(const Scene& scene, int threads);
  template <bool kOrdered, class OnHit>
  void traverse(const RayQuery& query, double t_max, TraversalCounts& counts, OnHit&& on_hit) const;
  template <bool kAvx2, bool kOrdered, class OnHit>
  void traverse_isa(const RayQuery& query, const BoxRay& ray, double t_max, TraversalCounts& counts,
                    OnHit& on_hit) const;
  template <int kOctant, bool kOrdered, bool kAvx2, class OnHit>
  void traverse_octant(const RayQuery& query, const BoxRay& ray, double t_max,
                       TraversalCounts& counts, OnHit& on_hit) const;
  // traverse_octant compiled for AVX2 (the box tests inlined into it).
  template <int kOctant, bool kOrdered, class OnHit>
  RAYSTEP_TARGET_AVX2 void traverse_octant_avx2(const RayQuery& query, const BoxRay& ray,
                                                double t_max, TraversalCounts& counts,
                                                OnHit& on_hit) const;

  NodeArray nodes_;
  std::vector<Tri, UninitialisedAllocator<Tri>> tris_;
  std::vector<uint32_t, UninitialisedAllocator<uint32_t>> index_;  // leaf order -> scene triangle
  float scene_scale_ = 0.0f;  // the largest |coordinate| of the scene (for the error bound)
  BvhIsa isa_ = BvhIsa::sse;
  BvhStats stats_;
};

}  // namespace raystep
