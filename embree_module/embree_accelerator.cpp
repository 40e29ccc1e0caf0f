#include "embree_accelerator.hpp"

#include <embree3/rtcore.h>

#include <algorithm>
#include <chrono>
#include <limits>
#include <stdexcept>

#include "scene/scene.hpp"

namespace raystep {

struct EmbreeAccelerator::State {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
};

EmbreeAccelerator::EmbreeAccelerator(const Scene& scene) : state_(std::make_unique<State>()) {
  const auto start = std::chrono::steady_clock::now();
  state_->device = rtcNewDevice(nullptr);
  if (!state_->device) throw std::runtime_error("Embree: could not create a device");
  state_->scene = rtcNewScene(state_->device);
  // Shadow feelers need every hit on a segment: a context filter function collects them.
  rtcSetSceneFlags(state_->scene, RTC_SCENE_FLAG_CONTEXT_FILTER_FUNCTION);
  rtcSetSceneBuildQuality(state_->scene, RTC_BUILD_QUALITY_HIGH);
  if (!scene.triangles.empty()) {
    RTCGeometry geom = rtcNewGeometry(state_->device, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0,
                                                          RTC_FORMAT_FLOAT3, 3 * sizeof(float),
                                                          scene.vertices.size()));
    for (size_t i = 0; i < scene.vertices.size(); ++i) {
      for (int k = 0; k < 3; ++k) v[3 * i + k] = static_cast<float>(scene.vertices[i].position[k]);
    }
    auto* idx = static_cast<unsigned*>(
        rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                3 * sizeof(unsigned), scene.triangles.size()));
    for (size_t t = 0; t < scene.triangles.size(); ++t) {
      for (int k = 0; k < 3; ++k) idx[3 * t + k] = scene.triangles[t].v[k];
    }
    rtcCommitGeometry(geom);
    rtcAttachGeometry(state_->scene, geom);
    rtcReleaseGeometry(geom);
  }
  rtcCommitScene(state_->scene);
  build_seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

EmbreeAccelerator::~EmbreeAccelerator() {
  if (state_->scene) rtcReleaseScene(state_->scene);
  if (state_->device) rtcReleaseDevice(state_->device);
}

namespace {
void fill_ray(RTCRay& r, const RayQuery& q) {
  r.org_x = float(q.ray.origin.x);
  r.org_y = float(q.ray.origin.y);
  r.org_z = float(q.ray.origin.z);
  r.dir_x = float(q.ray.direction.x);
  r.dir_y = float(q.ray.direction.y);
  r.dir_z = float(q.ray.direction.z);
  r.tnear = 0.0f;
  r.tfar = q.t_max == std::numeric_limits<double>::infinity()
               ? std::numeric_limits<float>::infinity()
               : float(q.t_max);
  r.mask = 0xFFFFFFFF;
  r.flags = 0;
  r.time = 0.0f;
}

// The context the filter sees: ours, with Embree's first so the pointer can be cast back.
struct CollectContext {
  RTCIntersectContext base;
  const std::function<bool(const Hit&)>* visit;
  bool stopped;
  // A high-quality build may put one triangle in several leaves (spatial splits), and the
  // filter is called for each copy: report every triangle once.
  std::vector<uint32_t> seen;
};

void collect(const RTCFilterFunctionNArguments* args) {
  auto* ctx = reinterpret_cast<CollectContext*>(args->context);
  if (ctx->stopped) return;  // accept: the occlusion query ends
  const RTCRayN* ray = args->ray;
  const RTCHitN* hit = args->hit;
  Hit h;
  h.t = RTCRayN_tfar(const_cast<RTCRayN*>(ray), args->N, 0);
  h.u = RTCHitN_u(const_cast<RTCHitN*>(hit), args->N, 0);
  h.v = RTCHitN_v(const_cast<RTCHitN*>(hit), args->N, 0);
  h.triangle = RTCHitN_primID(const_cast<RTCHitN*>(hit), args->N, 0);
  if (std::find(ctx->seen.begin(), ctx->seen.end(), h.triangle) != ctx->seen.end()) {
    args->valid[0] = 0;  // a copy of a triangle already reported
    return;
  }
  ctx->seen.push_back(h.triangle);
  if ((*ctx->visit)(h)) {
    args->valid[0] = 0;  // reject this hit, so that Embree goes on looking for others
  } else {
    ctx->stopped = true;  // keep it: the query stops here
  }
}
}  // namespace

std::optional<Hit> EmbreeAccelerator::nearest(const RayQuery& query, TraversalCounts&,
                                              TraversalObserver*) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit rh;
  fill_ray(rh.ray, query);
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.primID = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(state_->scene, &context, &rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return std::nullopt;
  return Hit{rh.ray.tfar, rh.hit.u, rh.hit.v, rh.hit.primID};
}

void EmbreeAccelerator::all_hits(const RayQuery& query,
                                 const std::function<bool(const Hit&)>& visit, TraversalCounts&,
                                 TraversalObserver*) const {
  CollectContext ctx;
  rtcInitIntersectContext(&ctx.base);
  ctx.base.filter = collect;
  ctx.visit = &visit;
  ctx.stopped = false;
  RTCRay ray;
  fill_ray(ray, query);
  rtcOccluded1(state_->scene, &ctx.base, &ray);
}

}  // namespace raystep
