#pragma once
// A tree of several pixels (`raystep trace --region`, or --pixel repeated) is a bundle of rays:
// the inspector shows it whole, every pixel's rays at once, and each ray keeps its pixel so that
// a click can say which pixel it belongs to. This is the bundle as plain geometry (no VTK): the
// drawing of every pixel made once, in the file's order, and the picking of a drawn item. The
// VTK data is made from it in region_layers.hpp, the window's part in view_region.cpp.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "drawing.hpp"

namespace raystep::inspect {

// A ray of the bundle: its pixel (an index into TreeFile::pixels) and the ray in that pixel.
struct BundleRef {
  int pixel = 0;
  NodeRef node;
  friend bool operator==(const BundleRef&, const BundleRef&) = default;
};

struct RegionBundle {
  int pixel_count = 0;  // the pixels [0, pixel_count) of the tree
  // Every pixel drawn as draw_pixel draws one (each with its own lengths), unfiltered, one
  // after the other: pixel p's segments are segments[segment_start[p] .. segment_start[p + 1]),
  // its hits and blockers likewise.
  Drawing all;
  std::vector<uint32_t> segment_start, hit_start, blocker_start;
  // Each segment's pixel, so that a segment found by its index names its pixel at once.
  std::vector<int32_t> segment_pixel, hit_pixel, blocker_pixel;
  std::array<bool, kStyleCount> has_style{};  // for the legend: the styles drawn at all
  double longest_miss = 1.0;                  // the longest miss drawn, to size the arrowheads

  // What a filter lets through, as indices into all.segments / all.hits / all.blockers.
  struct Shown {
    std::vector<uint32_t> segments, hits, blockers;
  };
  Shown shown(const TreeFile& tree, const Filter& filter) const;
};

// Draws the pixels [0, count) of the tree, in one pass.
RegionBundle draw_region(const TreeFile& tree, const Scene& scene, int count);

// The pixels' bounding rectangle "X0,Y0 to X1,Y1", and whether the pixels fill it (a --region).
struct RegionExtent {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool filled = false;
};
RegionExtent region_extent(const TreeFile& tree, int count);

// The panel with no pixel chosen: the region, its rays by kind, and how to choose a pixel.
std::string describe_region(const TreeFile& tree, const RegionBundle& bundle, const Filter& filter);

// A drawn item of the bundle on the screen, and the pixel it belongs to.
struct BundleOnScreen {
  OnScreen item;
  int pixel = 0;
};
// The item nearest (x, y) within `tolerance` pixels, as pick_on_screen picks; the items of
// `prefer` (the chosen pixel) first, since a region's neighbouring rays lie almost on each other.
std::optional<BundleRef> pick_in_bundle(const std::vector<BundleOnScreen>& items, double x,
                                        double y, double tolerance, std::optional<int> prefer);

}  // namespace raystep::inspect
