#pragma once
// What the tracer tells an observer while it follows one pixel's rays: the hook the ray-tree
// recorder (trace/) attaches to. The tracer knows nothing of JSON; it fills these plain
// records and calls the observer only when one is attached, so a render without an observer
// pays one null-pointer test per event.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "accel/accelerator.hpp"
#include "core/color.hpp"
#include "core/frame.hpp"
#include "core/named_values.hpp"

namespace raystep {

enum class RayKind { primary, reflected, refracted, shadow };

// The names the ray tree and the inspector's --kind give the kinds of ray.
inline constexpr NameTable<RayKind, 4> kRayKindNames = {{
    {RayKind::primary, "primary"},
    {RayKind::reflected, "reflected"},
    {RayKind::refracted, "refracted"},
    {RayKind::shadow, "shadow"},
}};
constexpr const char* ray_kind_name(RayKind k) { return name_in(kRayKindNames, k); }
inline std::optional<RayKind> parse_ray_kind(std::string_view name) {
  return value_in(kRayKindNames, name);
}
inline std::vector<std::string> ray_kind_names() { return names_in(kRayKindNames); }

struct RayStart {
  RayKind kind = RayKind::primary;
  int parent = -1;  // id of the ray that spawned it; -1 for a primary ray
  int generation = 0;
  Ray ray;           // world space
  Frame frame;       // the world-to-ray-frame matrix actually used
  double t_max = 0;  // infinity, or the distance to the light for a shadow feeler
  Vec2 pixel{0.0};   // the image point (sub-pixel with --aa) a primary ray goes through
  // What its colour counts for in the pixel: the product of the Kr or Kt and the attenuations
  // on its way from the eye (1 for a primary ray; a feeler has its surface ray's).
  double weight = 1.0;
  // After a dispersive refraction (optics/dispersion.hpp): the wavelength the ray carries, in
  // nm, and its share of each colour channel; 0 and (1, 1, 1) for white light.
  double wavelength = 0.0;
  Color spectral_weight{1.0};
};

// One face a ray crossed at a hit (render/interface.hpp): touching objects give several.
struct CrossedFace {
  uint32_t triangle = 0, object = 0;
  bool front_face = true;  // entered the object (else left it)
};

struct SurfaceRecord {
  double t = 0;
  Vec3 point{0.0};
  uint32_t triangle = 0, object = 0, material = 0;
  double u = 0, v = 0;         // barycentric
  Vec3 geometric_normal{0.0};  // unit, outward (from the winding)
  Vec3 shading_normal{0.0};    // unit, turned towards the incoming ray
  bool front_face = true;      // the ray came from the outward side
  Vec2 uv{0.0};
  std::optional<std::pair<int, int>> texel;         // nearest texel, when textured
  Color color{0.0};                                 // C: the material colour or the texel
  double index_incident = 1.0, index_beyond = 1.0;  // media on either side
  // Every face crossed at this point, nearest first: the one above, and the faces of objects
  // that touch it there, which make one interface with it.
  std::vector<CrossedFace> crossed;
};

struct SecondaryRecord {
  double part = 0, kr = 0, kt = 0;
  std::optional<double> fresnel;
  bool total_internal_reflection = false;
  bool metal = false;
};

struct LightRecord {
  int light = 0;
  int feeler = -1;      // ray id of the shadow feeler, -1 when shadows are off
  Vec3 direction{0.0};  // unit, world, towards the light
  double distance = 0;
  double spot = 1;                 // the cone factor
  Color transmittance{1.0};        // what the feeler let through (1: unshadowed)
  std::vector<uint32_t> blockers;  // triangles that the feeler crossed, nearest first
  std::vector<double> absorption;  // per blocker: exp(-delta d) of the path inside ending there
  Color arriving{0.0};             // Ij: intensity x spot x transmittance
  double n_dot_l = 0, cos_alpha = 0;
  Color diffuse{0.0}, specular{0.0};
};

// How a ray's colour was made: colour = attenuation x (local + reflected + transmitted), where
// local is the unlit colour before stage shading, and ambient + sum of the lights after it.
struct RayResult {
  Color color{0.0};
  Color local{0.0};
  Color ambient{0.0};
  Color reflected{0.0};    // Kr x Ir
  Color transmitted{0.0};  // Kt x It
  double attenuation = 1;  // exp(-delta d) of the medium this ray crossed
  bool hit = false;
  bool depth_limit = false;  // the ray was not traced: its generation reached --depth
  bool weight_cut = false;   // the ray was not traced: its weight was below --min-weight
};

class RayObserver : public TraversalObserver {
 public:
  // Returns the id the observer gives the ray; later calls name it.
  virtual int begin_ray(const RayStart& start) = 0;
  virtual void surface(int ray, const SurfaceRecord& s) = 0;
  virtual void secondary(int ray, const SecondaryRecord& s) = 0;
  virtual void light(int ray, const LightRecord& l) = 0;
  virtual void end_ray(int ray, const RayResult& r) = 0;
  // Sphere tests and triangle counts (TraversalObserver) belong to the ray begun last and
  // not yet ended.
};

}  // namespace raystep
