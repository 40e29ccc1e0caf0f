#include "core/frame.hpp"

#include <cassert>
#include <cmath>

namespace raystep {

Frame::Frame() : m_{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0} {}

Frame Frame::from_rows(const std::array<double, 12>& rows) {
  Frame f;
  f.m_ = rows;
  return f;
}

namespace {
double safe_length(double a, double b) {
  const double sq = a * a + b * b;
  if (sq > 1e-300 && sq < 1e300) return std::sqrt(sq);
  return std::hypot(a, b);
}
}  // namespace

Frame Frame::from_direction(const Vec3& d) {
  // sqrt(x*x + y*y) is exact enough and fast for the directions rays have; only where the
  // squares would lose their precision or overflow (components below 1e-150 or above 1e150)
  // is the slower std::hypot needed.
  const double r = safe_length(d.x, d.y);  // length of d's shadow on the XY plane
  const double len = safe_length(r, d.z);
  assert(len > 0.0 && "a frame needs a non-zero direction");

  // Step 1, rotate about OZ by alpha so that d falls into the YZ plane (its x becomes 0):
  //   x1 = ( dy x - dx y) / r,  y1 = (dx x + dy y) / r,  z1 = z.
  // cos(alpha) = dy / r, sin(alpha) = dx / r. Along the Z axis (r = 0) alpha = 0.
  double ca = 1.0, sa = 0.0;
  if (r > 0.0) {
    ca = d.y / r;
    sa = d.x / r;
  }
  // Step 2, rotate about OX by beta so that (0, r, dz) becomes (0, 0, len):
  //   y2 = (dz y1 - r z1) / len,  z2 = (r y1 + dz z1) / len.
  const double cb = d.z / len, sb = r / len;

  // The product Rx(beta) * Rz(alpha), written out.
  Frame f;
  f.m_ = {ca,      -sa,     0.0, 0.0,  //
          cb * sa, cb * ca, -sb, 0.0,  //
          sb * sa, sb * ca, cb,  0.0};
  return f;
}

Frame Frame::from_ray(const Vec3& origin, const Vec3& direction) {
  return from_direction(direction).placed_at(origin);
}

Frame Frame::placed_at(const Vec3& origin) const {
  // M = R * T(-origin): the translation column becomes -R * origin.
  Frame f = *this;
  for (int row = 0; row < 3; ++row) {
    f.m_[row * 4 + 3] = -(f.m_[row * 4 + 0] * origin.x + f.m_[row * 4 + 1] * origin.y +
                          f.m_[row * 4 + 2] * origin.z);
  }
  return f;
}

Frame Frame::shift_z(double z) {
  Frame f;
  f.m_[11] = -z;
  return f;
}

Frame Frame::shifted_z(double z) const {
  Frame f = *this;
  f.m_[11] -= z;
  return f;
}

Frame operator*(const Frame& a, const Frame& b) {
  Frame c;
  for (int row = 0; row < 3; ++row) {
    for (int col = 0; col < 4; ++col) {
      double sum = a.m_[row * 4 + 0] * b.m_[0 * 4 + col] + a.m_[row * 4 + 1] * b.m_[1 * 4 + col] +
                   a.m_[row * 4 + 2] * b.m_[2 * 4 + col];
      if (col == 3) sum += a.m_[row * 4 + 3];  // b's implicit fourth row is (0 0 0 1)
      c.m_[row * 4 + col] = sum;
    }
  }
  return c;
}

Vec3 Frame::apply_point(const Vec3& p) const {
  return {m_[0] * p.x + m_[1] * p.y + m_[2] * p.z + m_[3],
          m_[4] * p.x + m_[5] * p.y + m_[6] * p.z + m_[7],
          m_[8] * p.x + m_[9] * p.y + m_[10] * p.z + m_[11]};
}

Vec3 Frame::apply_vector(const Vec3& v) const {
  return {m_[0] * v.x + m_[1] * v.y + m_[2] * v.z,  //
          m_[4] * v.x + m_[5] * v.y + m_[6] * v.z,  //
          m_[8] * v.x + m_[9] * v.y + m_[10] * v.z};
}

Vec3 Frame::world_direction() const { return {m_[8], m_[9], m_[10]}; }

Vec3 Frame::world_origin() const {
  const Vec3 t{m_[3], m_[7], m_[11]};
  // -R^T t: column k of R dotted with t.
  return -Vec3{m_[0] * t.x + m_[4] * t.y + m_[8] * t.z,  //
               m_[1] * t.x + m_[5] * t.y + m_[9] * t.z,  //
               m_[2] * t.x + m_[6] * t.y + m_[10] * t.z};
}

}  // namespace raystep
