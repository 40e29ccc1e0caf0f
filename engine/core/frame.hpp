#pragma once
// Lesson 2: the local ray frame (SPEC section 3).
//
// A Frame is the 3x4 affine matrix that takes world coordinates to the coordinates of a ray's
// own system: origin at the ray's start, +Z along the ray. The fourth row of every such matrix
// is (0 0 0 1), so, like the original's `array[1..12] of real`, only three rows are stored.
//
//        | r00 r01 r02 t0 |           x' = r00 x + r01 y + r02 z + t0
//   M =  | r10 r11 r12 t1 |   p' = M p:  y' = ...
//        | r20 r21 r22 t2 |           z' = ...
//
// The recursion of the Ray procedure only ever multiplies frames, M(i+1) = L(i+1) M(i); it never
// inverts one. Because the 3x3 part is a rotation, the world direction of the ray is simply the
// third row (r20 r21 r22): the vector that the matrix sends to +Z.
#include <array>

#include "core/vec.hpp"

namespace raystep {

class Frame {
 public:
  // The identity: the frame is the world itself.
  Frame();

  // A frame from its twelve numbers, three rows of four, row by row (as elements() returns
  // them): how a student's from_direction and compose of lesson 2 build the frames they return.
  static Frame from_rows(const std::array<double, 12>& rows);

  // The frame at `origin` whose +Z points along `direction` (need not be unit, must not be 0):
  // translate by -origin, rotate about OZ by alpha, then about OX by beta (SPEC 3).
  static Frame from_ray(const Vec3& origin, const Vec3& direction);
  // The same rotation with no translation (the original's "frame from a direction").
  static Frame from_direction(const Vec3& direction);
  // The same rotation, with the frame's origin moved to `origin` (world): the translation
  // column becomes -R origin. from_ray(o, d) is from_direction(d).placed_at(o).
  Frame placed_at(const Vec3& origin) const;
  // Translation by -offset along the current frame's Z: the frame moved forward by z.
  static Frame shift_z(double z);

  // Composition: (a * b) applies b first, then a. M(i+1) = L(i+1) * M(i).
  friend Frame operator*(const Frame& a, const Frame& b);

  // Frame's own Z shift, applied to this frame: equal to shift_z(z) * (*this).
  Frame shifted_z(double z) const;

  Vec3 apply_point(const Vec3& p) const;   // rotation and translation
  Vec3 apply_vector(const Vec3& v) const;  // rotation only (directions, normals)

  // Where this frame sits in the world, read off the matrix without inverting it:
  // the ray's direction is the third row; its origin is -R^T t (R orthonormal).
  Vec3 world_direction() const;
  Vec3 world_origin() const;

  double at(int row, int col) const { return m_[row * 4 + col]; }
  const std::array<double, 12>& elements() const { return m_; }

 private:
  std::array<double, 12> m_;  // three rows of four, row-major, as in the original
};

}  // namespace raystep
