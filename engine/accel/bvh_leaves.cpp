#include "accel/bvh_leaves.hpp"

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#define RAYSTEP_X86 1
#endif

namespace raystep {

namespace {

inline double row(const double* m, double x, double y, double z) {
  return m[0] * x + m[1] * y + m[2] * z + m[3];
}

inline bool all_one_side(double p, double q, double r) {
  return (p > 0.0 && q > 0.0 && r > 0.0) || (p < 0.0 && q < 0.0 && r < 0.0);
}

}  // namespace

uint32_t leaf_candidates_scalar(const FrameRows& f, const Bvh::Tri* tris, uint32_t count) {
  uint32_t live = 0;
  for (uint32_t k = 0; k < count; ++k) {
    const Bvh::Tri& t = tris[k];
    const double ax = row(f.m, t.x[0], t.y[0], t.z[0]);
    const double bx = row(f.m, t.x[1], t.y[1], t.z[1]);
    const double cx = row(f.m, t.x[2], t.y[2], t.z[2]);
    if (all_one_side(ax, bx, cx)) continue;
    const double ay = row(f.m + 4, t.x[0], t.y[0], t.z[0]);
    const double by = row(f.m + 4, t.x[1], t.y[1], t.z[1]);
    const double cy = row(f.m + 4, t.x[2], t.y[2], t.z[2]);
    if (all_one_side(ay, by, cy)) continue;
    const double e_ab = ax * by - ay * bx;
    const double e_bc = bx * cy - by * cx;
    const double e_ca = cx * ay - cy * ax;
    const bool inside =
        (e_ab >= 0.0 && e_bc >= 0.0 && e_ca >= 0.0) || (e_ab <= 0.0 && e_bc <= 0.0 && e_ca <= 0.0);
    if (!inside) continue;
    live |= 1u << k;
  }
  return live;
}

#ifdef RAYSTEP_X86

// One row of the frame on the lanes of the three corners.
RAYSTEP_TARGET_AVX2 inline __m256d row4(const __m256d* m, __m256d x, __m256d y, __m256d z) {
  return _mm256_add_pd(_mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(m[0], x), _mm256_mul_pd(m[1], y)),
                                     _mm256_mul_pd(m[2], z)),
                       m[3]);
}

// The three corners' lanes (0 to 2) of a comparison.
constexpr int kCorners = 0x7;

// All three > 0, or all three < 0: the corners all on one side (NaN on neither).
RAYSTEP_TARGET_AVX2 inline bool one_side4(__m256d v) {
  const __m256d zero = _mm256_setzero_pd();
  return (_mm256_movemask_pd(_mm256_cmp_pd(v, zero, _CMP_GT_OQ)) & kCorners) == kCorners ||
         (_mm256_movemask_pd(_mm256_cmp_pd(v, zero, _CMP_LT_OQ)) & kCorners) == kCorners;
}

// Step 3 on the three lanes: the edge functions e_ab, e_bc, e_ca of the transformed corners, each
// a.x * b.y - a.y * b.x as in the scalar test; the origin is inside when all are >= 0 or all are <=
// 0 (NaN: neither).
RAYSTEP_TARGET_AVX2 inline bool inside4(__m256d x, __m256d y) {
  // Lanes (b, c, a, -): the next corner of each lane's.
  const __m256d x_next = _mm256_permute4x64_pd(x, _MM_SHUFFLE(1, 0, 2, 1));
  const __m256d y_next = _mm256_permute4x64_pd(y, _MM_SHUFFLE(1, 0, 2, 1));
  const __m256d e = _mm256_sub_pd(_mm256_mul_pd(x, y_next), _mm256_mul_pd(y, x_next));
  const __m256d zero = _mm256_setzero_pd();
  return (_mm256_movemask_pd(_mm256_cmp_pd(e, zero, _CMP_GE_OQ)) & kCorners) == kCorners ||
         (_mm256_movemask_pd(_mm256_cmp_pd(e, zero, _CMP_LE_OQ)) & kCorners) == kCorners;
}

uint32_t leaf_candidates_avx2(const FrameRows& f, const Bvh::Tri* tris, uint32_t count) {
  __m256d mx[4], my[4];
  for (int i = 0; i < 4; ++i) {
    mx[i] = _mm256_set1_pd(f.m[i]);
    my[i] = _mm256_set1_pd(f.m[4 + i]);
  }
  // Loads three doubles: the fourth lane reads nothing (it would be past the last triangle).
  const __m256i three = _mm256_setr_epi64x(-1, -1, -1, 0);
  uint32_t live = 0;
  for (uint32_t k = 0; k < count; ++k) {
    const Bvh::Tri& t = tris[k];
    const __m256d x = _mm256_maskload_pd(t.x, three), y = _mm256_maskload_pd(t.y, three),
                  z = _mm256_maskload_pd(t.z, three);
    const __m256d fx = row4(mx, x, y, z);
    if (one_side4(fx)) continue;
    const __m256d fy = row4(my, x, y, z);
    if (one_side4(fy)) continue;
    if (!inside4(fx, fy)) continue;
    live |= 1u << k;
  }
  return live;
}

#else

uint32_t leaf_candidates_avx2(const FrameRows& f, const Bvh::Tri* tris, uint32_t count) {
  return leaf_candidates_scalar(f, tris, count);
}

#endif

}  // namespace raystep
