#include "core/large_arrays.hpp"

#include <sys/mman.h>

#include <cstdlib>
#include <new>

namespace raystep {

namespace {
constexpr size_t kHugePage = size_t{2} << 20;
// Arrays of at least this many bytes are placed in huge pages (core/large_arrays.hpp).
constexpr size_t kLargeArrayBytes = size_t{16} << 20;
}  // namespace

void* allocate_large_array(size_t bytes) {
  if (bytes < kLargeArrayBytes) return ::operator new(bytes);
  // aligned_alloc wants a size that is a multiple of the alignment.
  const size_t rounded = (bytes + kHugePage - 1) / kHugePage * kHugePage;
  void* p = std::aligned_alloc(kHugePage, rounded);
  if (!p) throw std::bad_alloc();
  // Advice only: where huge pages are off (or "never"), the memory is ordinary pages.
  madvise(p, rounded, MADV_HUGEPAGE);
  return p;
}

void free_large_array(void* p, size_t bytes) noexcept {
  if (bytes < kLargeArrayBytes)
    ::operator delete(p);
  else
    std::free(p);
}

}  // namespace raystep
