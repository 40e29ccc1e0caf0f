#include "trace/tree_pixel_filler.hpp"

#include <cmath>
#include <limits>

namespace raystep {

// The member names each object of a pixel may have, required ones first: a name's index is
// its bit in Open::seen, so a missing or repeated member is one test.
struct FillerMembers {
  std::vector<std::string> names;
  size_t required;  // the first `required` names must all be there
  int index(const std::string& key) const {
    for (size_t i = 0; i < names.size(); ++i) {
      if (names[i] == key) return static_cast<int>(i);
    }
    return -1;
  }
  uint32_t required_bits() const { return (uint32_t(1) << required) - 1; }
};

namespace {

constexpr int64_t kMaxIndex = std::numeric_limits<int32_t>::max();

// Indices into the lists below, spelled as the names are.
enum PixelKey { kPixelXY, kValue, kSamples };
enum SampleKey { kPoint, kSampleColor, kRays };
enum RayKey {
  kId,
  kParent,
  kKind,
  kGeneration,
  kOrigin,
  kDirection,
  kFrame,
  kTMax,
  kHit,
  kDepthLimit,
  kRayColor,
  kLights,
  kTraversal,
  kTerms,
  kChildren,
  kWeight,
  kWeightCut,
  kWavelength,
  kSpectralWeight,
  kSurface,
  kSecondary
};
enum SurfaceKey {
  kT,
  kSurfacePoint,
  kTriangle,
  kObject,
  kMaterial,
  kBarycentric,
  kVertices,
  kGeometricNormal,
  kShadingNormal,
  kFrontFace,
  kUv,
  kSurfaceColor,
  kMedia,
  kTexel,
  kCrossed
};
enum MediaKey { kIncident, kBeyond };
enum SecondaryKey { kPart, kKr, kKt, kFresnel, kTir, kMetal };
enum LightKey {
  kLight,
  kFeeler,
  kLightDirection,
  kDistance,
  kSpot,
  kTransmittance,
  kBlockers,
  kArriving,
  kNDotL,
  kCosAlpha,
  kDiffuse,
  kSpecular,
  kAbsorption
};
enum TraversalKey { kSpheresTested, kTrianglesTested };
enum TermsKey { kLocal, kAmbient, kReflected, kTransmitted, kAttenuation };
enum CrossedKey { kFaceTriangle, kFaceObject, kFaceFront };

const FillerMembers kPixelMembers{{"pixel", "value", "samples"}, 3};
const FillerMembers kSampleMembers{{"point", "color", "rays"}, 3};
const FillerMembers kRayMembers{{"id",
                                 "parent",
                                 "kind",
                                 "generation",
                                 "origin",
                                 "direction",
                                 "frame",
                                 "t_max",
                                 "hit",
                                 "depth_limit",
                                 "color",
                                 "lights",
                                 "traversal",
                                 "terms",
                                 "children",
                                 "weight",
                                 "weight_cut",
                                 "wavelength",
                                 "spectral_weight",
                                 "surface",
                                 "secondary"},
                                15};
const FillerMembers kSurfaceMembers{
    {"t", "point", "triangle", "object", "material", "barycentric", "vertices", "geometric_normal",
     "shading_normal", "front_face", "uv", "color", "media", "texel", "crossed"},
    13};
const FillerMembers kMediaMembers{{"incident", "beyond"}, 2};
const FillerMembers kSecondaryMembers{
    {"part", "kr", "kt", "fresnel", "total_internal_reflection", "metal"}, 6};
const FillerMembers kLightMembers{
    {"light", "feeler", "direction", "distance", "spot", "transmittance", "blockers", "arriving",
     "n_dot_l", "cos_alpha", "diffuse", "specular", "absorption"},
    12};
const FillerMembers kTraversalMembers{{"spheres_tested", "triangles_tested"}, 2};
const FillerMembers kTermsMembers{{"local", "ambient", "reflected", "transmitted", "attenuation"},
                                  5};
const FillerMembers kCrossedMembers{{"triangle", "object", "front_face"}, 3};

}  // namespace

// ---- scalars, checked as the careful reader checks them (Value::number, ::integer, ...) ----

namespace {

[[noreturn]] void not_sure() { throw NotSure{}; }

// A finite number (Value::number).
template <class Scalar>
double number(const Scalar& v) {
  double x = 0;
  if (v.type == Scalar::integer)
    x = static_cast<double>(v.i);
  else if (v.type == Scalar::unsigned_integer)
    x = static_cast<double>(v.u);
  else if (v.type == Scalar::floating)
    x = v.d;
  else
    not_sure();
  if (!std::isfinite(x)) not_sure();
  return x;
}
// The writer stores non-finite numbers as null (Value::number_or_null).
template <class Scalar>
double number_or_null(const Scalar& v, double if_null) {
  return v.type == Scalar::null ? if_null : number(v);
}
// A whole number in [lo, hi] (Value::integer).
template <class Scalar>
int64_t whole(const Scalar& v, int64_t lo, int64_t hi) {
  int64_t x = 0;
  if (v.type == Scalar::integer)
    x = v.i;
  else if (v.type == Scalar::unsigned_integer)
    x = v.u > uint64_t(INT64_MAX) ? INT64_MAX : static_cast<int64_t>(v.u);
  else
    not_sure();
  if (x < lo || x > hi) not_sure();
  return x;
}
template <class Scalar>
bool flag(const Scalar& v) {
  if (v.type != Scalar::boolean) not_sure();
  return v.b;
}
template <class T, size_t N, class Scalar>
T named(const NameTable<T, N>& table, const Scalar& v) {
  if (v.type != Scalar::string) not_sure();
  const auto value = value_in(table, *v.s);
  if (!value) not_sure();
  return *value;
}

}  // namespace

// ---- the events ----

void PixelFiller::null() { scalar({Scalar::null}); }
void PixelFiller::boolean(bool b) {
  Scalar v{Scalar::boolean};
  v.b = b;
  scalar(v);
}
void PixelFiller::integer(int64_t x) {
  Scalar v{Scalar::integer};
  v.i = x;
  scalar(v);
}
void PixelFiller::unsigned_integer(uint64_t x) {
  Scalar v{Scalar::unsigned_integer};
  v.u = x;
  scalar(v);
}
void PixelFiller::floating(double x) {
  Scalar v{Scalar::floating};
  v.d = x;
  scalar(v);
}
void PixelFiller::string(const std::string& s) {
  Scalar v{Scalar::string};
  v.s = &s;
  scalar(v);
}

void PixelFiller::key(const std::string& k) {
  if (stack_.empty()) not_sure();
  Open& o = stack_.back();
  const FillerMembers* m = members_of(o.ctx);
  if (m == nullptr) not_sure();
  member_ = m->index(k);
  // An unknown member (which the careful reader would ignore) or one given twice.
  if (member_ < 0 || (o.seen >> member_) & 1) not_sure();
  o.seen |= uint32_t(1) << member_;
}

void PixelFiller::scalar(const Scalar& v) {
  if (stack_.empty() || done_) not_sure();  // a pixel is an object
  Open& o = stack_.back();
  if (members_of(o.ctx) != nullptr) {
    member_scalar(o, v);
  } else {
    element_scalar(o, v);
    ++o.count;
  }
}

void PixelFiller::start_object() { start(false); }
void PixelFiller::start_array() { start(true); }

void PixelFiller::start(bool array) {
  if (done_) not_sure();
  if (stack_.empty()) {  // the pixel itself
    if (array) not_sure();
    push(Ctx::pixel);
    return;
  }
  Open& o = stack_.back();
  if (members_of(o.ctx) != nullptr) {
    member_container(o, array);
  } else {
    const Ctx parent = o.ctx;
    ++o.count;
    element_container(parent, o.count - 1, array);
  }
}

void PixelFiller::end_object() { end(false); }
void PixelFiller::end_array() { end(true); }

void PixelFiller::end(bool array) {
  if (stack_.empty()) not_sure();
  Open o = stack_.back();
  if ((members_of(o.ctx) == nullptr) != array) not_sure();
  stack_.pop_back();
  close(o);
  if (stack_.empty()) done_ = true;
}

// ---- what each object's members are ----

const FillerMembers* PixelFiller::members_of(Ctx ctx) {
  switch (ctx) {
    case Ctx::pixel:
      return &kPixelMembers;
    case Ctx::sample:
      return &kSampleMembers;
    case Ctx::ray:
      return &kRayMembers;
    case Ctx::surface:
      return &kSurfaceMembers;
    case Ctx::media:
      return &kMediaMembers;
    case Ctx::secondary:
      return &kSecondaryMembers;
    case Ctx::light:
      return &kLightMembers;
    case Ctx::traversal:
      return &kTraversalMembers;
    case Ctx::terms:
      return &kTermsMembers;
    case Ctx::crossed_face:
      return &kCrossedMembers;
    default:
      return nullptr;  // an array
  }
}

Sample& PixelFiller::sample() { return pixel_.samples.back(); }
RayNode& PixelFiller::ray() { return sample().rays.back(); }
SurfaceRecord& PixelFiller::surface() { return *ray().surface; }
LightRecord& PixelFiller::light_term() { return ray().lights.back(); }

void PixelFiller::push_numbers(double* where, size_t length, bool nulls) {
  Open o{Ctx::numbers};
  o.numbers = where;
  o.length = length;
  o.nulls = nulls;
  stack_.push_back(o);
}
void PixelFiller::push_vec3(Vec3& v) { push_numbers(&v.x, 3, true); }

// A member that is a number, a name, true or false, or null.
void PixelFiller::member_scalar(Open& o, const Scalar& v) {
  const double inf = std::numeric_limits<double>::infinity();
  switch (o.ctx) {
    case Ctx::ray: {
      RayNode& r = ray();
      switch (member_) {
        case kId:
          r.id = static_cast<int>(whole(v, 0, kMaxIndex));
          return;
        case kParent:
          r.start.parent = static_cast<int>(whole(v, -1, kMaxIndex));
          return;
        case kKind:
          r.start.kind = named(kRayKindNames, v);
          return;
        case kGeneration:
          r.start.generation = static_cast<int>(whole(v, 0, 1000000));
          return;
        case kTMax:
          r.start.t_max = number_or_null(v, inf);
          return;
        case kHit:
          r.result.hit = flag(v);
          return;
        case kDepthLimit:
          r.result.depth_limit = flag(v);
          return;
        case kWeight:
          r.start.weight = number(v);
          return;
        case kWeightCut:
          r.result.weight_cut = flag(v);
          return;
        case kWavelength:
          if (v.type != Scalar::null) r.start.wavelength = number(v);
          return;
      }
      break;
    }
    case Ctx::surface: {
      SurfaceRecord& s = surface();
      switch (member_) {
        case kT:
          s.t = number(v);
          return;
        case kTriangle:
          s.triangle = static_cast<uint32_t>(whole(v, 0, kMaxIndex));
          return;
        case kObject:
          s.object = static_cast<uint32_t>(whole(v, 0, kMaxIndex));
          return;
        case kMaterial:
          s.material = static_cast<uint32_t>(whole(v, 0, kMaxIndex));
          return;
        case kFrontFace:
          s.front_face = flag(v);
          return;
      }
      break;
    }
    case Ctx::media:
      (member_ == kIncident ? surface().index_incident : surface().index_beyond) = number(v);
      return;
    case Ctx::secondary: {
      SecondaryRecord& s = *ray().secondary;
      switch (member_) {
        case kPart:
          s.part = number(v);
          return;
        case kKr:
          s.kr = number(v);
          return;
        case kKt:
          s.kt = number(v);
          return;
        case kFresnel:
          if (v.type != Scalar::null) s.fresnel = number(v);
          return;
        case kTir:
          s.total_internal_reflection = flag(v);
          return;
        case kMetal:
          s.metal = flag(v);
          return;
      }
      break;
    }
    case Ctx::light: {
      LightRecord& l = light_term();
      switch (member_) {
        case kLight:
          l.light = static_cast<int>(whole(v, 0, kMaxIndex));
          return;
        case kFeeler:
          l.feeler = v.type == Scalar::null ? -1 : static_cast<int>(whole(v, 0, kMaxIndex));
          return;
        case kDistance:
          l.distance = number(v);
          return;
        case kSpot:
          l.spot = number(v);
          return;
        case kNDotL:
          l.n_dot_l = number(v);
          return;
        case kCosAlpha:
          l.cos_alpha = number(v);
          return;
      }
      break;
    }
    case Ctx::traversal:
      if (member_ == kTrianglesTested) {
        ray().triangles_tested = static_cast<uint64_t>(whole(v, 0, INT64_MAX));
        return;
      }
      break;
    case Ctx::terms:
      if (member_ == kAttenuation) {
        ray().result.attenuation = number(v);
        return;
      }
      break;
    case Ctx::crossed_face: {
      CrossedFace& f = surface().crossed.back();
      switch (member_) {
        case kFaceTriangle:
          f.triangle = static_cast<uint32_t>(whole(v, 0, kMaxIndex));
          return;
        case kFaceObject:
          f.object = static_cast<uint32_t>(whole(v, 0, kMaxIndex));
          return;
        case kFaceFront:
          f.front_face = flag(v);
          return;
      }
      break;
    }
    default:
      break;
  }
  not_sure();  // a scalar where an array or an object belongs
}

// A member that is an array or an object: opens what reads it.
void PixelFiller::member_container(Open& o, bool array) {
  Ctx next = Ctx::pixel;  // none yet
  bool next_array = true;
  switch (o.ctx) {
    case Ctx::pixel:
      if (member_ == kPixelXY) next = Ctx::pixel_xy;
      if (member_ == kValue && array) return push_vec3(pixel_.value);
      if (member_ == kSamples) next = Ctx::samples;
      break;
    case Ctx::sample:
      if (member_ == kPoint && array) return push_numbers(&sample().point.x, 2, true);
      if (member_ == kSampleColor && array) return push_vec3(sample().color);
      if (member_ == kRays) next = Ctx::rays;
      break;
    case Ctx::ray: {
      RayNode& r = ray();
      if (!array) {
        next_array = false;
        if (member_ == kTraversal) next = Ctx::traversal;
        if (member_ == kTerms) next = Ctx::terms;
        if (member_ == kSurface) r.surface.emplace(), next = Ctx::surface;
        if (member_ == kSecondary) r.secondary.emplace(), next = Ctx::secondary;
        break;
      }
      if (member_ == kOrigin) return push_vec3(r.start.ray.origin);
      if (member_ == kDirection) return push_vec3(r.start.ray.direction);
      if (member_ == kRayColor) return push_vec3(r.result.color);
      if (member_ == kSpectralWeight) return push_vec3(r.start.spectral_weight);
      if (member_ == kFrame) next = Ctx::frame;
      if (member_ == kLights) next = Ctx::lights;
      if (member_ == kChildren) next = Ctx::children;
      break;
    }
    case Ctx::surface: {
      SurfaceRecord& s = surface();
      if (!array) {
        next_array = false;
        if (member_ == kMedia) next = Ctx::media;
        break;
      }
      if (member_ == kSurfacePoint) return push_vec3(s.point);
      if (member_ == kBarycentric) return push_numbers(&barycentric_.x, 2, true);
      if (member_ == kGeometricNormal) return push_vec3(s.geometric_normal);
      if (member_ == kShadingNormal) return push_vec3(s.shading_normal);
      if (member_ == kUv) return push_numbers(&s.uv.x, 2, true);
      if (member_ == kSurfaceColor) return push_vec3(s.color);
      if (member_ == kVertices) next = Ctx::vertices;
      if (member_ == kTexel) next = Ctx::texel;
      if (member_ == kCrossed) next = Ctx::crossed;
      break;
    }
    case Ctx::light: {
      LightRecord& l = light_term();
      if (!array) break;
      if (member_ == kLightDirection) return push_vec3(l.direction);
      if (member_ == kTransmittance) return push_vec3(l.transmittance);
      if (member_ == kArriving) return push_vec3(l.arriving);
      if (member_ == kDiffuse) return push_vec3(l.diffuse);
      if (member_ == kSpecular) return push_vec3(l.specular);
      if (member_ == kBlockers) next = Ctx::blockers;
      if (member_ == kAbsorption) next = Ctx::absorption;
      break;
    }
    case Ctx::traversal:
      if (member_ == kSpheresTested && array) next = Ctx::tested;
      break;
    case Ctx::terms: {
      RayResult& r = ray().result;
      if (!array) break;
      if (member_ == kLocal) return push_vec3(r.local);
      if (member_ == kAmbient) return push_vec3(r.ambient);
      if (member_ == kReflected) return push_vec3(r.reflected);
      if (member_ == kTransmitted) return push_vec3(r.transmitted);
      break;
    }
    default:
      break;
  }
  if (next == Ctx::pixel || next_array != array) not_sure();
  push(next);
}

// An element of an array that is a number, true or false, or null.
void PixelFiller::element_scalar(Open& o, const Scalar& v) {
  switch (o.ctx) {
    case Ctx::numbers:
      if (o.count >= o.length) not_sure();
      o.numbers[o.count] =
          o.nulls ? number_or_null(v, std::numeric_limits<double>::quiet_NaN()) : number(v);
      return;
    case Ctx::pixel_xy:
      if (o.count == 0)
        pixel_.x = static_cast<int>(whole(v, 0, width_ - 1));
      else if (o.count == 1)
        pixel_.y = static_cast<int>(whole(v, 0, height_ - 1));
      else
        not_sure();
      return;
    case Ctx::texel:
      if (o.count >= 2) not_sure();
      texel_[o.count] = static_cast<int>(whole(v, -kMaxIndex, kMaxIndex));
      return;
    case Ctx::blockers:
      light_term().blockers.push_back(static_cast<uint32_t>(whole(v, 0, kMaxIndex)));
      return;
    case Ctx::absorption:
      light_term().absorption.push_back(number(v));
      return;
    case Ctx::children:
      ray().children.push_back(static_cast<int>(whole(v, 1, kMaxIndex)));
      return;
    case Ctx::tested_pair:
      if (o.count == 0) {
        pair_id_ = static_cast<uint32_t>(whole(v, 0, kMaxIndex));
      } else if (o.count == 1) {
        ray().spheres_tested.push_back({pair_id_, flag(v)});
      } else {
        not_sure();
      }
      return;
    default:
      not_sure();  // a scalar where an array or an object belongs
  }
}

// The `index`-th element of an array of `parent`, that is an array or an object.
void PixelFiller::element_container(Ctx parent, size_t index, bool array) {
  switch (parent) {
    case Ctx::samples:
      if (array) break;
      pixel_.samples.emplace_back();
      return push(Ctx::sample);
    case Ctx::rays:
      if (array) break;
      sample().rays.emplace_back();
      sample().frames.emplace_back();
      sample().vertices.emplace_back();
      return push(Ctx::ray);
    case Ctx::frame:
      if (!array || index >= 3) break;
      return push_numbers(sample().frames.back().data() + 4 * index, 4, false);
    case Ctx::vertices:
      if (!array || index >= 3) break;
      return push_vec3(sample().vertices.back()[index]);
    case Ctx::crossed:
      if (array) break;
      surface().crossed.emplace_back();
      return push(Ctx::crossed_face);
    case Ctx::lights:
      if (array) break;
      ray().lights.emplace_back();
      return push(Ctx::light);
    case Ctx::tested:
      if (!array) break;
      return push(Ctx::tested_pair);
    default:
      break;
  }
  not_sure();
}

// What an array or object must hold once it is closed, and what is made of it then.
void PixelFiller::close(const Open& o) {
  if (const FillerMembers* m = members_of(o.ctx)) {
    if ((o.seen & m->required_bits()) != m->required_bits()) not_sure();  // a member missing
  }
  switch (o.ctx) {
    case Ctx::numbers:
      if (o.count != o.length) not_sure();
      return;
    case Ctx::pixel_xy:
    case Ctx::texel:
    case Ctx::tested_pair:
      if (o.count != 2) not_sure();
      if (o.ctx == Ctx::texel) surface().texel = std::make_pair(texel_[0], texel_[1]);
      return;
    case Ctx::frame:
    case Ctx::vertices:
      if (o.count != 3) not_sure();
      if (o.ctx == Ctx::frame) ray().start.frame = Frame::from_rows(sample().frames.back());
      return;
    case Ctx::samples:
      if (o.count < 1 || o.count > 4) not_sure();
      return;
    case Ctx::rays:
      if (o.count < 1) not_sure();
      // The lists grew by doubling as they were filled; a tree keeps them for the whole
      // session, so they are cut to their size (the careful reader knew it beforehand).
      sample().rays.shrink_to_fit();
      sample().frames.shrink_to_fit();
      sample().vertices.shrink_to_fit();
      return;
    case Ctx::tested:
      ray().spheres_tested.shrink_to_fit();
      return;
    case Ctx::children:
      ray().children.shrink_to_fit();
      return;
    case Ctx::lights:
      ray().lights.shrink_to_fit();
      return;
    case Ctx::sample:  // its point may come after its rays
      sample().rays.front().start.pixel = sample().point;
      return;
    case Ctx::surface:
      surface().u = barycentric_.x;
      surface().v = barycentric_.y;
      return;
    case Ctx::light:
      // One absorption factor per blocker, when the file has them (Value::fail otherwise).
      if (((o.seen >> kAbsorption) & 1) &&
          light_term().absorption.size() != light_term().blockers.size())
        not_sure();
      return;
    default:
      return;
  }
}

}  // namespace raystep
