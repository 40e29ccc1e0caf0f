#pragma once
// Lesson 6: what a shadow feeler lets through, from the surfaces it crosses (SPEC 5, the
// original's Per2). Two rules, one function each:
//
//   surface_transmission  the share ONE crossing lets through: Kt in the simple model;
//                         Part (1 - F) in the refraction model, F the Fresnel reflectance at
//                         the feeler's angle, taken as from outside (index 1) into the object
//                         since the feeler does not bend; 0 for an opaque surface or a metal.
//   combine_crossings     the product over the crossings, nearest first. A feeler through an
//                         edge (or vertex) shared by triangles of one surface hits all of them
//                         -- the tie rule's price for having no cracks (lesson 2) -- but crosses
//                         the surface once: hits of the same object at the same distance (to a
//                         relative 1e-9) count as one crossing, the first of them.
#include <cstdint>
#include <vector>

#include "core/vec.hpp"
#include "scene/material.hpp"

namespace raystep {

enum class TransparencyModel;

struct FeelerCrossing {
  double t = 0.0;             // distance along the feeler
  uint32_t triangle = 0;
  uint32_t object = 0;        // the object the triangle belongs to
  double transmission = 1.0;  // what this crossing alone lets through (surface_transmission)
};

struct FeelerResult {
  double transmittance = 1.0;      // 1: the light arrives whole; 0: shadowed
  std::vector<uint32_t> blockers;  // one triangle per surface crossed, nearest first
};

// face_normal: the triangle's unit face normal (either orientation); direction: the feeler's
// unit direction; index: the refraction index of the triangle's object.
double surface_transmission(TransparencyModel model, const Material& m, double index, const Vec3& face_normal,
                            const Vec3& direction);

// along_the_feeler: every crossing, sorted by distance (ties by triangle index).
FeelerResult combine_crossings(const std::vector<FeelerCrossing>& along_the_feeler);

}  // namespace raystep
