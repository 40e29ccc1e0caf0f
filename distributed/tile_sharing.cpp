#include "tile_sharing.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "tiles.hpp"

namespace raystep::distributed {

namespace {

bool bad_value(const Color& c) {
  return !std::isfinite(c.r) || !std::isfinite(c.g) || !std::isfinite(c.b) || c.r < 0 || c.g < 0 ||
         c.b < 0;
}

// One tile, pixel by pixel as render_image does it: Tracer::pixel, kept as the image's float.
TileResult render_tile(const Tracer& tracer, const Tile& tile, int index,
                       const std::function<void()>& after_each_row) {
  TileResult r;
  r.tile = index;
  r.rgb.reserve(size_t(tile.width()) * tile.height() * 3);
  for (int y = tile.y0; y < tile.y1; ++y) {
    for (int x = tile.x0; x < tile.x1; ++x) {
      const Color c = tracer.pixel(x, y, r.counts);
      if (bad_value(c)) r.bad_pixels.push_back({x, y});
      r.rgb.push_back(static_cast<float>(c.r));
      r.rgb.push_back(static_cast<float>(c.g));
      r.rgb.push_back(static_cast<float>(c.b));
    }
    after_each_row();
  }
  return r;
}

}  // namespace

std::optional<Image> render_shared(const World& world, const Scene& scene, const Accelerator& accel,
                                   const RenderOptions& options, const TextureSampler& textures,
                                   RenderStats& stats, const RenderControl& control,
                                   const SharingOptions& sharing, int tile_side) {
  const auto start = std::chrono::steady_clock::now();
  const Tracer tracer(scene, accel, options, textures);
  const std::vector<Tile> tiles = image_tiles(scene.camera.width, scene.camera.height, tile_side);
  std::optional<Image> image;
  if (world.is_root()) image.emplace(scene.camera.width, scene.camera.height);
  int64_t pixels_done = 0;

  const DoUnit render = [&](int index, const std::function<void()>& answer_others) {
    return pack_tile_result(render_tile(tracer, tiles[index], index, answer_others));
  };
  const TakeResult place = [&](int index, const std::vector<unsigned char>& bytes) {
    const TileResult r = unpack_tile_result(bytes);
    const Tile& t = tiles[index];
    if (r.tile != index || r.rgb.size() != size_t(t.width()) * t.height() * 3)
      throw std::runtime_error("a rank sent a tile of the wrong size");
    auto source = r.rgb.begin();
    for (int y = t.y0; y < t.y1; ++y, source += t.width() * 3)
      std::copy(source, source + t.width() * 3,
                image->data().begin() + (size_t(y) * image->width() + t.x0) * 3);
    stats.counts += r.counts;
    for (const auto& p : r.bad_pixels) stats.bad_pixels.emplace_back(p.x, p.y);
    pixels_done += int64_t(t.width()) * t.height();
    if (control.progress)
      control.progress(static_cast<int>(pixels_done / image->width()), image->height(),
                       stats.counts.total());
  };
  share_work(world, static_cast<int>(tiles.size()), render, place, sharing);

  stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::sort(stats.bad_pixels.begin(), stats.bad_pixels.end());
  return image;
}

}  // namespace raystep::distributed
