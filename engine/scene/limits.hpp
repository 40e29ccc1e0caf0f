#pragma once
// What a scene or a command line may ask for (docs/scene-format.md, "Limits"). They are
// checked before anything is allocated, so a typo such as a width of 1e9 is an error message,
// not an exhausted machine.
#include <cstdint>

namespace raystep::limits {

constexpr int kMaxImageSide = 16384;                 // pixels, width or height
constexpr int64_t kMaxImagePixels = int64_t{1} << 26;  // 67 million pixels
constexpr int kMaxDepth = 64;                        // recursion depth of the Ray procedure
constexpr int64_t kMaxTriangles = 20'000'000;        // in one scene, after import
constexpr int kMaxTextureSide = 16384;               // texels, width or height
constexpr int kMaxSphereSubdivisions = 8;            // 20 * 4^8 = 1.3 million triangles
constexpr int kMaxPlaneDivisions = 2000;
constexpr int kMaxCylinderSegments = 100000;
constexpr double kMaxCoordinate = 1e9;               // any position or size, in world units
constexpr double kMaxRefractionIndex = 1e6;          // above 10000 means "metal" (SPEC 4)

}  // namespace raystep::limits
