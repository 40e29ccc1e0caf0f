#pragma once
// What a scene or a command line may ask for (docs/scene-format.md, "Limits"). They are
// checked before anything is allocated, so a typo such as a width of 1e9 is an error message,
// not an exhausted machine.
#include <cstdint>

namespace raystep::limits {

constexpr int kMaxImageSide = 16384;                   // pixels, width or height
constexpr int64_t kMaxImagePixels = int64_t{1} << 26;  // 67 million pixels
constexpr int kMaxDepth = 64;                          // recursion depth of the Ray procedure
constexpr int64_t kMaxTriangles = 20'000'000;          // in one scene, after import
constexpr int kMaxTextureSide = 16384;                 // texels, width or height
constexpr int kMaxSphereSubdivisions = 8;              // 20 * 4^8 = 1.3 million triangles
constexpr int kMaxPlaneDivisions = 2000;
constexpr int kMaxCylinderSegments = 100000;
constexpr double kMaxCoordinate = 1e9;         // any position or size, in world units
constexpr double kMaxRefractionIndex = 1e6;    // above 10000 means "metal" (SPEC 4)
constexpr double kMaxTextureCoordinate = 1e6;  // u and v, inline or in a mesh file
constexpr int kMaxPathBytes = 4096;  // a file name in a scene: PATH_MAX, all the system opens

// Input files (core/input_file.hpp): only regular files, and at most this large, so that a
// 2 GB sparse file is refused by its size before a byte of it is read.
//   scene: an inline mesh at the triangle limit, written one triangle per line, is about
//          0.9 GB (20 M "[i, j, k]," of ~27 bytes and 10 M vertices of ~35 bytes).
//   mesh:  a 20 M-triangle OBJ whose corners all have their own v/vt/vn is about 4 GB.
constexpr int64_t kMaxSceneFileBytes = int64_t{1} << 30;  // 1 GiB
constexpr int64_t kMaxMeshFileBytes = int64_t{4} << 30;   // 4 GiB
// A texture's pixels as the file stores them: width x height x channels x bytes per channel,
// checked from the header before they are read (core/image.hpp, read_image). 1 GiB holds
// 16384 x 16384 RGBA at 8 bits; the file itself may be that plus 64 MiB of headers.
constexpr int64_t kMaxTextureBytes = int64_t{1} << 30;  // 1 GiB

}  // namespace raystep::limits
