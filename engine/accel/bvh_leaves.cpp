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
    live |= 1u << k;
  }
  return live;
}

#ifdef RAYSTEP_X86

// One row of the frame on the four lanes (three corners and the copy of the first).
RAYSTEP_TARGET_AVX2 inline __m256d row4(const __m256d* m, __m256d x, __m256d y, __m256d z) {
  return _mm256_add_pd(_mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(m[0], x), _mm256_mul_pd(m[1], y)),
                                     _mm256_mul_pd(m[2], z)),
                       m[3]);
}

// All four lanes > 0, or all four < 0: the corners all on one side (NaN on neither).
RAYSTEP_TARGET_AVX2 inline bool one_side4(__m256d v) {
  const __m256d zero = _mm256_setzero_pd();
  return _mm256_movemask_pd(_mm256_cmp_pd(v, zero, _CMP_GT_OQ)) == 0xF ||
         _mm256_movemask_pd(_mm256_cmp_pd(v, zero, _CMP_LT_OQ)) == 0xF;
}

uint32_t leaf_candidates_avx2(const FrameRows& f, const Bvh::Tri* tris, uint32_t count) {
  __m256d mx[4], my[4];
  for (int i = 0; i < 4; ++i) {
    mx[i] = _mm256_set1_pd(f.m[i]);
    my[i] = _mm256_set1_pd(f.m[4 + i]);
  }
  uint32_t live = 0;
  for (uint32_t k = 0; k < count; ++k) {
    const Bvh::Tri& t = tris[k];
    const __m256d x = _mm256_load_pd(t.x), y = _mm256_load_pd(t.y), z = _mm256_load_pd(t.z);
    if (one_side4(row4(mx, x, y, z))) continue;
    if (one_side4(row4(my, x, y, z))) continue;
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
