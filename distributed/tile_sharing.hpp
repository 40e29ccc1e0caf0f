#pragma once
// An image rendered by every rank of an MPI job (docs/distributed.md): its tiles are the units
// of work_sharing, each sent back as its floats and put in place by rank 0. Each pixel depends
// on nothing but the scene, so the image is the one `raystep render` makes, bit for bit,
// whatever the number of ranks and whichever rank did which tile.
#include <optional>

#include "core/image.hpp"
#include "render/renderer.hpp"
#include "work_sharing.hpp"

namespace raystep::distributed {

constexpr int kTileSide = 16;  // as render_image's tiles; --tile-size

// Called on every rank once the scene is built. Rank 0 returns the image and fills `stats`
// (rays of all ranks; its own time); the other ranks return none.
std::optional<Image> render_shared(const World& world, const Scene& scene, const Accelerator& accel,
                                   const RenderOptions& options, const TextureSampler& textures,
                                   RenderStats& stats, const RenderControl& control,
                                   const SharingOptions& sharing, int tile_side = kTileSide);

}  // namespace raystep::distributed
