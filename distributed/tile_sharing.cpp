#include "tile_sharing.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include "tiles.hpp"

namespace raystep::distributed {

namespace {

bool bad_value(const Color& c) {
  return !std::isfinite(c.r) || !std::isfinite(c.g) || !std::isfinite(c.b) || c.r < 0 || c.g < 0 ||
         c.b < 0;
}

// One tile, pixel by pixel as render_image does it (Tracer::pixel, stored as the image's
// float). `between_rows` runs after each row: rank 0 answers the other ranks there.
template <class BetweenRows>
TileResult render_tile(const Tracer& tracer, const Tile& tile, int index,
                       BetweenRows&& between_rows) {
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
    between_rows();
  }
  return r;
}

// Rank 0's side: the image, the tiles still to hand out, and the ranks still asking.
class Gatherer {
 public:
  Gatherer(const World& world, const Scene& scene, const RenderControl& control,
           const SharingOptions& sharing)
      : world_(world),
        control_(control),
        tiles_(image_tiles(scene.camera.width, scene.camera.height, sharing.tile_side)),
        image_(scene.camera.width, scene.camera.height),
        helpers_asking_(world.size - 1) {}

  bool tiles_left() const { return next_ < tiles_.size(); }
  int take_tile() { return static_cast<int>(next_++); }
  const Tile& tile(int index) const { return tiles_[index]; }
  bool helpers_asking() const { return helpers_asking_ > 0; }

  // Answers every request waiting now: puts its result in place, sends the next tile or "no
  // more work". Returns whether there was any.
  bool answer_waiting() {
    bool any = false;
    MPI_Status status;
    while (message_waiting(MPI_ANY_SOURCE, kTagRequest, status)) {
      any = true;
      const std::vector<unsigned char> bytes =
          receive_bytes(status.MPI_SOURCE, kTagRequest, status);
      if (!bytes.empty()) place(unpack_tile_result(bytes));
      const int next = tiles_left() ? take_tile() : -1;
      if (next < 0) --helpers_asking_;
      send_int(next, status.MPI_SOURCE, kTagWork);
    }
    return any;
  }

  void place(const TileResult& r) {
    const Tile& t = tiles_.at(r.tile);
    if (r.rgb.size() != size_t(t.width()) * t.height() * 3)
      throw std::runtime_error("a rank sent a tile of the wrong size");
    size_t i = 0;
    for (int y = t.y0; y < t.y1; ++y)
      for (int x = t.x0; x < t.x1; ++x, i += 3)
        for (int k = 0; k < 3; ++k)
          image_.data()[(size_t(y) * image_.width() + x) * 3 + k] = r.rgb[i + k];
    counts_ += r.counts;
    for (const auto& p : r.bad_pixels) bad_.emplace_back(p.x, p.y);
    pixels_done_ += int64_t(t.width()) * t.height();
    if (control_.progress)
      control_.progress(static_cast<int>(pixels_done_ / image_.width()), image_.height(),
                        counts_.total());
  }

  Image take_image() { return std::move(image_); }
  const RayCounts& counts() const { return counts_; }
  std::vector<std::pair<int, int>> bad_pixels() const { return bad_; }

 private:
  const World& world_;
  const RenderControl& control_;
  std::vector<Tile> tiles_;
  size_t next_ = 0;
  Image image_;
  int helpers_asking_;
  RayCounts counts_;
  std::vector<std::pair<int, int>> bad_;
  int64_t pixels_done_ = 0;
};

std::optional<Image> gather(const World& world, const Tracer& tracer, const Scene& scene,
                            RenderStats& stats, const RenderControl& control,
                            const SharingOptions& sharing) {
  const auto start = std::chrono::steady_clock::now();
  Gatherer g(world, scene, control, sharing);
  // Rank 0 works too, answering the others after each row of its own tile.
  while (g.tiles_left() || g.helpers_asking()) {
    const bool answered = g.answer_waiting();
    if (g.tiles_left()) {
      const int index = g.take_tile();
      g.place(render_tile(tracer, g.tile(index), index, [&] { g.answer_waiting(); }));
    } else if (!answered) {
      wait_for_message(MPI_ANY_SOURCE, kTagRequest);  // nothing to render: the last results
    }
  }
  barrier();
  stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  stats.counts = g.counts();
  stats.bad_pixels = g.bad_pixels();
  std::sort(stats.bad_pixels.begin(), stats.bad_pixels.end());
  return g.take_image();
}

void help(const World& world, const Tracer& tracer, const Scene& scene,
          const SharingOptions& sharing) {
  const std::vector<Tile> tiles =
      image_tiles(scene.camera.width, scene.camera.height, sharing.tile_side);
  const bool dies = world.rank == sharing.abort_rank;
  std::vector<unsigned char> result;  // empty: the first request
  for (;;) {
    send_bytes(result, 0, kTagRequest);
    const int index = receive_int(0, kTagWork);
    if (index < 0) break;
    const TileResult r = render_tile(tracer, tiles.at(index), index, [] {});
    if (dies) std::abort();
    result = pack_tile_result(r);
  }
  if (dies) std::abort();
  barrier();
}

}  // namespace

std::optional<Image> render_shared(const World& world, const Scene& scene, const Accelerator& accel,
                                   const RenderOptions& options, const TextureSampler& textures,
                                   RenderStats& stats, const RenderControl& control,
                                   const SharingOptions& sharing) {
  const Tracer tracer(scene, accel, options, textures);
  if (world.is_root()) return gather(world, tracer, scene, stats, control, sharing);
  help(world, tracer, scene, sharing);
  return std::nullopt;
}

}  // namespace raystep::distributed
