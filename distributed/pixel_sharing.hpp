#pragma once
// A trace (`raystep-mpi trace`) shared by the ranks of an MPI job: each pixel is a unit of
// work_sharing, sent back as its ray trees (ray_tree_message); rank 0 writes the pixels in the
// order asked, holding back any that arrive before their turn. The tree is the one `raystep
// trace` writes: the same pixels, traced by the same function (trace_pixel), in the same order.
#include <utility>
#include <vector>

#include "commands.hpp"
#include "render/tracer.hpp"
#include "work_sharing.hpp"

namespace raystep::distributed {

// Every rank calls it; `write` is used on rank 0 only.
void trace_shared(const World& world, const Tracer& tracer,
                  const std::vector<std::pair<int, int>>& pixels, bool antialias,
                  const cli::WritePixel& write, const SharingOptions& sharing);

}  // namespace raystep::distributed
