#pragma once
// An image rendered by every rank of an MPI job (docs/distributed.md). Rank 0 hands out tiles
// one at a time, as each rank asks for its next one, and renders tiles itself between
// requests; the ranks send back each tile's floats; rank 0 puts them in place. Each pixel
// depends on nothing but the scene, so the image is the one `raystep render` makes, bit for bit,
// whatever the number of ranks and whichever rank did which tile.
#include <optional>

#include "core/image.hpp"
#include "mpi_world.hpp"
#include "render/renderer.hpp"

namespace raystep::distributed {

struct SharingOptions {
  int tile_side = 16;
  // For the test of a dying rank: this rank aborts after rendering its first tile, before
  // sending it (or on its "no more work" if it got none). -1: none. From the environment
  // variable RAYSTEP_MPI_TEST_ABORT_RANK.
  int abort_rank = -1;
};

// Called on every rank once the scene is built. Rank 0 returns the image and fills `stats`
// (rays of all ranks; its own time); the other ranks return none. Every rank returns only
// after all have finished, so that a rank that died makes the run fail before anything is
// written.
std::optional<Image> render_shared(const World& world, const Scene& scene, const Accelerator& accel,
                                   const RenderOptions& options, const TextureSampler& textures,
                                   RenderStats& stats, const RenderControl& control,
                                   const SharingOptions& sharing);

}  // namespace raystep::distributed
