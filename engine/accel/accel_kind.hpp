#pragma once
// The accelerators a render can choose from (--accel).
namespace raystep {

enum class AccelKind {
  automatic,  // brute force at stages primary and frames, spheres at hierarchies, else bvh
  brute,
  spheres,
  bvh,
  embree,
};

}  // namespace raystep
