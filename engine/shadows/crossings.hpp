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
//                         relative 1e-9) count as one crossing, the first of them. Between
//                         entering an object of attenuation delta and leaving it the light also
//                         loses exp(-delta d), d the distance between the two crossings (the
//                         Beer-Lambert law of lesson 4); a feeler that leaves an object it never
//                         entered started inside it (d from 0), and one that enters an object
//                         it does not leave before the light ends inside it (d to the light).
#include <cstdint>
#include <vector>

#include "core/vec.hpp"
#include "scene/material.hpp"

namespace raystep {

enum class TransparencyModel;

struct FeelerCrossing {
  double t = 0.0;  // distance along the feeler
  uint32_t triangle = 0;
  uint32_t object = 0;        // the object the triangle belongs to
  double transmission = 1.0;  // what this crossing alone lets through (surface_transmission)
  bool entering = true;       // the feeler meets the face against its outward normal
  double attenuation = 0.0;   // delta of the object's interior, per unit of length
};

struct FeelerResult {
  double transmittance = 1.0;      // 1: the light arrives whole; 0: shadowed
  std::vector<uint32_t> blockers;  // one triangle per surface crossed, nearest first
  // One per blocker: the exp(-delta d) of the path inside its object that ends at it (at the
  // crossing that leaves the object; at the entry when the light is inside); 1 elsewhere.
  std::vector<double> absorption;
};

// face_normal: the triangle's unit face normal (either orientation); direction: the feeler's
// unit direction; index: the refraction index of the triangle's object.
double surface_transmission(TransparencyModel model, const Material& m, double index,
                            const Vec3& face_normal, const Vec3& direction);

// along_the_feeler: every crossing, sorted by distance (ties by triangle index);
// light_distance: where the feeler ends, at the light.
FeelerResult combine_crossings(const std::vector<FeelerCrossing>& along_the_feeler,
                               double light_distance);

}  // namespace raystep
