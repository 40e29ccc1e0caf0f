#pragma once
// What the inspector draws for a pixel, as plain geometry (no VTK): each ray as a segment in
// its kind's colour, hit points with their shading normals, the points where a shadow feeler
// met a blocker; and the screen-space picking that maps a click back to a ray. The VTK layers
// (layers.hpp) and the .vtp export are made from this, so both show the same thing.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "core/named_values.hpp"
#include "scene/scene.hpp"
#include "trace/tree_file.hpp"

namespace raystep::inspect {

// How a segment is drawn. A feeler that a blocker stopped is drawn up to the blocker as
// `blocked`; past a transparent blocker the light that got through continues as `shadow`.
enum class Style { primary, reflected, refracted, shadow, blocked };
constexpr int kStyleCount = 5;
// A style is named as its kind of ray; `blocked` is the inspector's own.
inline constexpr NameTable<Style, kStyleCount> kStyleNames = {{
    {Style::primary, ray_kind_name(RayKind::primary)},
    {Style::reflected, ray_kind_name(RayKind::reflected)},
    {Style::refracted, ray_kind_name(RayKind::refracted)},
    {Style::shadow, ray_kind_name(RayKind::shadow)},
    {Style::blocked, "blocked"},
}};
constexpr const char* style_name(Style s) { return name_in(kStyleNames, s); }
Style style_of(RayKind k);

// The colours (linear RGB in [0,1]); rays are drawn unlit, so a screenshot shows them exactly.
namespace palette {
Color style(Style s);
inline const Color kHit{1.0, 1.0, 1.0};
inline const Color kNormal{1.0, 0.45, 0.75};
inline const Color kSphereHit{0.35, 0.95, 0.75};
inline const Color kSphereMiss{0.62, 0.62, 0.70};
inline const Color kSphereUntested{0.38, 0.40, 0.48};
inline const Color kSelection{1.0, 1.0, 1.0};
inline const Color kCamera{0.85, 0.85, 0.90};
inline const Color kLight{1.0, 0.95, 0.55};
inline const Color kBackgroundTop{0.16, 0.18, 0.23};
inline const Color kBackgroundBottom{0.06, 0.06, 0.08};
}  // namespace palette

// Which rays are shown: -1 means all.
struct Filter {
  int generation = -1;
  int kind = -1;  // a RayKind
  int sample = -1;
  bool passes(int sample_index, const RayNode& n) const {
    return (generation < 0 || n.start.generation == generation) &&
           (kind < 0 || static_cast<int>(n.start.kind) == kind) &&
           (sample < 0 || sample_index == sample);
  }
};

struct Segment {
  NodeRef node;
  Style style = Style::primary;
  Vec3 a{0.0}, b{0.0};
  bool open = false;  // a ray that hit nothing: it goes on past b
  bool stub = false;  // a ray not traced (its generation reached --depth): drawn short
};
struct HitPoint {
  NodeRef node;
  Vec3 point{0.0};
  Vec3 normal{0.0};  // the shading normal, unit
};
struct BlockerPoint {
  NodeRef node;  // the feeler
  Vec3 point{0.0};
  uint32_t triangle = 0;
};

struct Drawing {
  std::vector<Segment> segments;
  std::vector<HitPoint> hits;
  std::vector<BlockerPoint> blockers;
  bool empty() const { return segments.empty() && hits.empty(); }
};

struct Lengths {
  double miss = 1.0;  // how far a ray that hit nothing is drawn
  double stub = 0.1;  // how far a ray cut by the depth limit is drawn
};

// Lengths that suit the pixel: a ray that misses goes about as far as the longest ray that hit.
Lengths lengths_for(const PixelTree& pixel, const Scene& scene);

Drawing draw_pixel(const PixelTree& pixel, const Scene& scene, const Filter& filter,
                   const Lengths& lengths);

// The distances along a feeler to the blockers its parent recorded for it, nearest first.
std::vector<double> blocker_distances(const Ray& feeler, const std::vector<uint32_t>& blockers,
                                      const Scene& scene);

// A drawn item seen on the screen, in window pixels (x right, y down, origin top-left).
struct OnScreen {
  NodeRef node;
  bool point = false;  // a hit point (preferred when a click is near both)
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  double depth = 0;  // normalised device depth at the nearest end (smaller is nearer)
};

// The item nearest the click within `tolerance` pixels; hit points win ties within a few pixels.
std::optional<NodeRef> pick_on_screen(const std::vector<OnScreen>& items, double x, double y,
                                      double tolerance);
// The same, as the index of the item in `items` (for a caller that keeps more about each item).
std::optional<size_t> pick_index_on_screen(const std::vector<OnScreen>& items, double x, double y,
                                           double tolerance);

// Distance from (x, y) to the segment (x0, y0)-(x1, y1).
double distance_to_segment(double x, double y, double x0, double y0, double x1, double y1);

// The node's recorded fields, as the panel shows them.
std::string describe_node(const TreeFile& tree, const PixelTree& pixel, const NodeRef& ref);
// The pixel: its value, the options, and the tree of rays as an indented list.
std::string describe_pixel(const TreeFile& tree, const PixelTree& pixel, const Filter& filter);

}  // namespace raystep::inspect
