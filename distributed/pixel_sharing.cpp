#include "pixel_sharing.hpp"

#include <map>

#include "ray_tree_message.hpp"
#include "trace/pixel_trace.hpp"

namespace raystep::distributed {

void trace_shared(const World& world, const Tracer& tracer,
                  const std::vector<std::pair<int, int>>& pixels, bool antialias,
                  const cli::WritePixel& write, const SharingOptions& sharing) {
  RayTreeRecorder recorder;
  const DoUnit trace = [&](int index, const std::function<void()>&) {
    RayCounts counts;
    const auto [x, y] = pixels[index];
    TracedPixel p = trace_pixel(tracer, x, y, antialias, recorder, counts);
    return pack_pixel_trees({x, y, p.value, std::move(p.samples)});
  };
  // Pixels that came before their turn, by index; written as soon as the ones before them are.
  std::map<int, PixelTrees> early;
  int next_to_write = 0;
  const TakeResult take = [&](int index, const std::vector<unsigned char>& bytes) {
    early.emplace(index, unpack_pixel_trees(bytes));
    while (!early.empty() && early.begin()->first == next_to_write) {
      const PixelTrees& p = early.begin()->second;
      write(p.x, p.y, p.value, p.samples);
      early.erase(early.begin());
      ++next_to_write;
    }
  };
  share_work(world, static_cast<int>(pixels.size()), trace, take, sharing);
}

}  // namespace raystep::distributed
