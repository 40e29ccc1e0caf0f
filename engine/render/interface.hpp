#pragma once
// Lesson 4, objects that touch. A glass block resting on a water block, a liquid filling a
// glass, a bubble against its container's wall: each pair is modelled with two coincident
// faces, one per object. Physically they are ONE interface, between the medium on one side and
// the medium on the other; the ray must cross both faces at once.
//
// It cannot cross them one after the other: the refracted ray starts an offset past the first
// face (lesson 3's offset rule), which puts it behind the second, so the second face would
// never be hit and the medium stack would never hear of it. So the tracer gathers the faces at
// the point it hits:
//
//   faces_at_interface  the nearest face and every face of another object that the ray meets
//                       within the offset distance of it, measured across the surface (the
//                       faces the offset would jump), one per object, nearest first;
//   shown_face          which of them the ray sees: the face of an object it enters (the
//                       nearest such), else the nearest face; its material and normal shade
//                       the point;
//   media_before        the media on the incident side. A back face means the ray was inside
//                       that object: if the stack does not know it (an open sheet seen from
//                       behind, a camera inside water), it is added, innermost;
//   media_beyond        the media after every crossing: leaving removes, entering pushes. A
//                       ray that enters two objects at once (through a bubble that touches
//                       its glass's wall) enters the larger first, so that the smaller, the
//                       one inside the other, is the innermost; size is the volume of the
//                       object's bounding box (object_volumes).
//
// The indices are then n1 = the innermost of media_before, n2 = the innermost of media_beyond
// (1 for neither), one Fresnel split and one refracted ray for the whole interface.
#include <array>
#include <cstdint>
#include <vector>

#include "accel/accelerator.hpp"
#include "render/medium_stack.hpp"
#include "scene/scene.hpp"

namespace raystep {

struct FaceCrossing {
  uint32_t triangle = 0;
  uint32_t object = 0;
  bool front = true;           // the ray meets it against its outward normal: it enters the object
  double t = 0, u = 0, v = 0;  // distance along the ray, barycentric coordinates
};

struct InterfaceFaces {
  std::array<FaceCrossing, MediumStack::kCapacity> faces{};  // nearest first
  int count = 0;
  const FaceCrossing* begin() const { return faces.data(); }
  const FaceCrossing* end() const { return faces.data() + count; }
};

// query: the ray that found `nearest` (its frame and direction); across: the offset distance at
// the hit (Tracer's offset_distance). Faces are confirmed with the stage's triangle test.
InterfaceFaces faces_at_interface(const Scene& scene, const Accelerator& accel, TriangleTest test,
                                  const RayQuery& query, const FaceCrossing& nearest, double across,
                                  TraversalCounts& counts);

const FaceCrossing& shown_face(const InterfaceFaces& faces);
MediumStack media_before(const MediumStack& media, const InterfaceFaces& faces);
MediumStack media_beyond(const MediumStack& before, const InterfaceFaces& faces,
                         const std::vector<double>& object_volumes);

// The volume of each object's axis-aligned bounding box, indexed like scene.objects.
std::vector<double> object_volumes(const Scene& scene);

}  // namespace raystep
