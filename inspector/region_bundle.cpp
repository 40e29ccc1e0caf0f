#include "region_bundle.hpp"

#include <algorithm>
#include <limits>

namespace raystep::inspect {

namespace {

const RayNode& node_of(const TreeFile& tree, int pixel, const NodeRef& r) {
  return tree.pixels[pixel].samples[r.sample].rays[r.id];
}

}  // namespace

RegionBundle draw_region(const TreeFile& tree, const Scene& scene, int count) {
  RegionBundle b;
  b.pixel_count = count;
  for (int p = 0; p < count; ++p) {
    b.segment_start.push_back(static_cast<uint32_t>(b.all.segments.size()));
    b.hit_start.push_back(static_cast<uint32_t>(b.all.hits.size()));
    b.blocker_start.push_back(static_cast<uint32_t>(b.all.blockers.size()));
    // Each pixel as it is drawn alone, so that choosing it shows the same lines, thicker.
    const PixelTree& pixel = tree.pixels[p];
    const Lengths lengths = lengths_for(pixel, scene);
    b.longest_miss = p == 0 ? lengths.miss : std::max(b.longest_miss, lengths.miss);
    Drawing d = draw_pixel(pixel, scene, Filter{}, lengths);
    for (const Segment& s : d.segments) b.has_style[static_cast<int>(s.style)] = true;
    b.all.segments.insert(b.all.segments.end(), d.segments.begin(), d.segments.end());
    b.all.hits.insert(b.all.hits.end(), d.hits.begin(), d.hits.end());
    b.all.blockers.insert(b.all.blockers.end(), d.blockers.begin(), d.blockers.end());
    b.segment_pixel.resize(b.all.segments.size(), p);
    b.hit_pixel.resize(b.all.hits.size(), p);
    b.blocker_pixel.resize(b.all.blockers.size(), p);
  }
  b.segment_start.push_back(static_cast<uint32_t>(b.all.segments.size()));
  b.hit_start.push_back(static_cast<uint32_t>(b.all.hits.size()));
  b.blocker_start.push_back(static_cast<uint32_t>(b.all.blockers.size()));
  return b;
}

RegionBundle::Shown RegionBundle::shown(const TreeFile& tree, const Filter& filter) const {
  Shown s;
  const auto passes = [&](int pixel, const NodeRef& r) {
    return filter.passes(r.sample, node_of(tree, pixel, r));
  };
  for (uint32_t i = 0; i < all.segments.size(); ++i) {
    if (passes(segment_pixel[i], all.segments[i].node)) s.segments.push_back(i);
  }
  for (uint32_t i = 0; i < all.hits.size(); ++i) {
    if (passes(hit_pixel[i], all.hits[i].node)) s.hits.push_back(i);
  }
  for (uint32_t i = 0; i < all.blockers.size(); ++i) {
    if (passes(blocker_pixel[i], all.blockers[i].node)) s.blockers.push_back(i);
  }
  return s;
}

RegionExtent region_extent(const TreeFile& tree, int count) {
  RegionExtent e;
  if (count <= 0) return e;
  e.x0 = e.x1 = tree.pixels[0].x;
  e.y0 = e.y1 = tree.pixels[0].y;
  for (int p = 1; p < count; ++p) {
    e.x0 = std::min(e.x0, tree.pixels[p].x);
    e.x1 = std::max(e.x1, tree.pixels[p].x);
    e.y0 = std::min(e.y0, tree.pixels[p].y);
    e.y1 = std::max(e.y1, tree.pixels[p].y);
  }
  // A --region lists each pixel of its rectangle once.
  e.filled = static_cast<long>(e.x1 - e.x0 + 1) * (e.y1 - e.y0 + 1) == count;
  return e;
}

std::string describe_region(const TreeFile& tree, const RegionBundle& bundle,
                            const Filter& filter) {
  const RegionExtent e = region_extent(tree, bundle.pixel_count);
  const auto xy = [](int x, int y) { return std::to_string(x) + "," + std::to_string(y); };
  std::string out =
      std::to_string(bundle.pixel_count) + " pixels of " + tree.scene + ", shown whole\n";
  out += e.filled
             ? "the region " + xy(e.x0, e.y0) + " to " + xy(e.x1, e.y1) + " (" +
                   std::to_string(e.x1 - e.x0 + 1) + "x" + std::to_string(e.y1 - e.y0 + 1) + ")\n"
             : "within " + xy(e.x0, e.y0) + " to " + xy(e.x1, e.y1) + "\n";
  out += "stage " + std::string(stage_name(tree.options.stage)) + ", depth " +
         std::to_string(tree.options.depth) + ", accel " + tree.accel +
         (tree.options.antialias ? ", --aa" : "") + "\n";
  // The rays by kind, and how many of them the filter shows.
  std::array<size_t, 4> by_kind{}, shown_by_kind{};
  size_t rays = 0, shown = 0;
  int deepest = 0;
  for (int p = 0; p < bundle.pixel_count; ++p) {
    const PixelTree& pixel = tree.pixels[p];
    for (int si = 0; si < static_cast<int>(pixel.samples.size()); ++si) {
      for (const RayNode& n : pixel.samples[si].rays) {
        const int k = static_cast<int>(n.start.kind);
        ++by_kind[k];
        ++rays;
        deepest = std::max(deepest, n.start.generation);
        if (filter.passes(si, n)) {
          ++shown_by_kind[k];
          ++shown;
        }
      }
    }
  }
  out += std::to_string(rays) + " rays, generations 0 to " + std::to_string(deepest) + ":";
  for (int k = 0; k < 4; ++k) {
    out += (k ? ", " : " ") + std::to_string(by_kind[k]) + " " +
           ray_kind_name(static_cast<RayKind>(k));
  }
  out += "\n";
  if (shown != rays) {
    out += "shown (" +
           std::string(filter.generation < 0 ? "all generations"
                                             : "generation " + std::to_string(filter.generation)) +
           ", " +
           (filter.kind < 0 ? std::string("all kinds")
                            : std::string(ray_kind_name(static_cast<RayKind>(filter.kind)))) +
           "): " + std::to_string(shown) + " rays\n";
  }
  out +=
      "click a ray to choose its pixel; . and , (Page Down, Page Up) step through the pixels in\n"
      "the file's order, w shows the chosen pixel alone, Esc goes back to the whole\n";
  return out;
}

std::optional<BundleRef> pick_in_bundle(const std::vector<BundleOnScreen>& items, double x,
                                        double y, double tolerance, std::optional<int> prefer) {
  std::vector<OnScreen> plain;
  std::vector<int> pixel_of;
  const auto pick_among = [&](bool only_preferred) -> std::optional<BundleRef> {
    plain.clear();
    pixel_of.clear();
    for (const BundleOnScreen& b : items) {
      if (only_preferred && b.pixel != *prefer) continue;
      plain.push_back(b.item);
      pixel_of.push_back(b.pixel);
    }
    const auto at = pick_index_on_screen(plain, x, y, tolerance);
    if (!at) return std::nullopt;
    return BundleRef{pixel_of[*at], plain[*at].node};
  };
  if (prefer) {
    if (auto r = pick_among(true)) return r;
  }
  return pick_among(false);
}

}  // namespace raystep::inspect
