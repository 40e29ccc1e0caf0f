#pragma once
// Memory for the engine's largest arrays (the BVH's build records, its triangle copies and
// index), in transparent huge pages where the system offers them.
//
// Why: a fresh array is mapped page by page as it is first written, one fault per 4 KiB page,
// and on a virtual machine each fault is dear. Building the BVH of a million triangles
// spent about a tenth of its time in those faults. Asked for huge pages (madvise), Linux maps
// the same memory in 2 MiB pieces: 512 times fewer faults. Arrays under 16 MiB (a BVH of
// under some 200,000 triangles) keep the ordinary heap: there the faults cost little, and the
// last 2 MiB piece, wholly resident once touched, would add up to 2 MiB to a small scene's
// peak memory (docs/experiments.md, section 4).
#include <cstddef>

namespace raystep {

// `bytes` of uninitialised memory, 2 MiB-aligned when bytes >= 16 MiB (then advised
// into huge pages); throws std::bad_alloc when there is none. Free it with
// free_large_array(p, bytes), with the same `bytes`.
void* allocate_large_array(size_t bytes);
void free_large_array(void* p, size_t bytes) noexcept;

}  // namespace raystep
