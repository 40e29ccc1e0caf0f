#pragma once
// The Ray procedure of the original (SPEC 2), grown stage by stage:
//   1. a ray of generation `depth` returns the ambient light Ia (the original's "average
//      brightness") without being traced;
//   2. find the nearest triangle; none: the background colour;
//   3. if the surface reflects, build the reflected ray and recurse (generation + 1);
//   4. if it transmits, build the refracted ray and recurse;
//   5. combine with the lighting model.
// Every ray carries its frame M (lesson 2); a secondary ray's frame is M(i+1) = L(i+1) M(i),
// built in the current frame, where the incident ray is the +Z axis.
#include <array>
#include <cstdint>
#include <vector>

#include "accel/accelerator.hpp"
#include "render/medium_stack.hpp"
#include "render/options.hpp"
#include "render/ray_observer.hpp"
#include "render/sample_points.hpp"
#include "scene/scene.hpp"
#include "shading/texture.hpp"

namespace raystep {

struct RayCounts {
  std::array<uint64_t, 4> by_kind{};  // indexed by RayKind
  TraversalCounts traversal;
  uint64_t total() const { return by_kind[0] + by_kind[1] + by_kind[2] + by_kind[3]; }
  RayCounts& operator+=(const RayCounts& o);
};

class Tracer {
 public:
  Tracer(const Scene& scene, const Accelerator& accel, const RenderOptions& options,
         const TextureSampler& textures);

  // The triangle test of a stage: Moller-Trumbore at stage primary, the frame test after it
  // (a student's, when one is plugged in).
  static TriangleTest triangle_test_for(Stage stage);

  // The colour of pixel (x, y): one ray through its centre, or with --aa the mean of four
  // rays through (x + 0.5 +- 0.25, y + 0.5 +- 0.25).
  Color pixel(int x, int y, RayCounts& counts, RayObserver* observer = nullptr) const;

  // The image points pixel() samples, in the order it adds them, and how it combines their
  // colours: the recorder uses both, so a traced pixel equals the rendered one bit for bit.
  static SamplePoints sample_points(int x, int y, bool antialias);
  static Color combine(const Color* colors, int count);

  // One primary ray through the image point (px, py), in pixel units.
  Color sample(double px, double py, RayCounts& counts, RayObserver* observer = nullptr) const;

  // The offset that lifts a secondary ray's origin off the surface (lesson 3): along the
  // geometric normal, to the side the new ray leaves into, by this much times (1 + |P|max).
  // 1e-5 keeps the float accelerators (BVH, Embree), whose hit distances are good to about
  // 1e-7 of the coordinates, from finding the surface the ray starts on.
  static constexpr double kOffsetScale = 1e-5;

 private:
  struct RayState {
    RayKind kind = RayKind::primary;
    int parent = -1;
    int generation = 0;
    Frame frame;                 // world -> this ray's frame
    MediumStack media;           // what it travels through
    double distance = 0;         // how far its ancestors travelled (for the texture footprint)
    double weight = 1.0;         // Kr, Kt and attenuations from the eye: what its colour counts for
    double wavelength = 0.0;     // nm, after a dispersive refraction; 0: white light
    Color spectral_weight{1.0};  // that wavelength's share of each channel
    Vec2 pixel{0.0};
  };
  struct Context {
    RayCounts& counts;
    RayObserver* observer;
  };

  Color trace(const RayState& ray, Context& ctx) const;
  Color local_lighting(const RayState& ray, const Vec3& hit_in_frame, const Vec3& lifted_in_frame,
                       const Vec3& normal_in_frame, const Vec3& geometric_in_frame,
                       const Vec3& world_point, const Material& m, const Color& c, int id,
                       Context& ctx) const;
  // The feeler from a lit point of `from` to a light; fills rec's feeler, blockers, absorption.
  Color shadow_transmittance(const Frame& feeler, double distance, const RayState& from, int parent,
                             LightRecord& rec, Context& ctx) const;
  RayState child(const RayState& parent, RayKind kind, const Vec3& origin_in_frame,
                 const Vec3& direction_in_frame, const MediumStack& media, double t,
                 double weight) const;

  const Scene& scene_;
  const Accelerator& accel_;
  RenderOptions options_;
  const TextureSampler& textures_;
  TriangleTest test_;
  double pixel_angle_;  // the angle one pixel subtends at the eye, for texture footprints
  std::vector<double> object_volumes_;  // which of two objects entered at once is inside
};

}  // namespace raystep
