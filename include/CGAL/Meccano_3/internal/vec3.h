// Copyright (c) 2026 The Meccano_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MECCANO_3_INTERNAL_VEC3_H
#define CGAL_MECCANO_3_INTERNAL_VEC3_H

#include <CGAL/number_utils.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace CGAL {
namespace Meccano_3 {
namespace internal {

// Plain double vectors for the hot loops (CGAL kernel objects at the package's boundaries).
using Vec3 = std::array<double, 3>;

inline Vec3 operator+(const Vec3& a, const Vec3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
inline Vec3 operator-(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline Vec3 operator*(double s, const Vec3& a) { return {s * a[0], s * a[1], s * a[2]}; }
inline double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline Vec3 cross(const Vec3& a, const Vec3& b)
{
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
inline double norm(const Vec3& a) { return std::sqrt(dot(a, a)); }

// Whether three vectors are an orthonormal right-handed frame, to 1e-9 in all (false on NaN).
inline bool is_orthonormal_right_handed(const std::array<Vec3, 3>& a)
{
  double off = std::abs(dot(cross(a[0], a[1]), a[2]) - 1);
  for(int i = 0; i < 3; ++i)
    for(int j = 0; j < 3; ++j) off += std::abs(dot(a[i], a[j]) - (i == j));
  return off < 1e-9;
}

// The cube root of x, to a few ulps, three times faster than std::cbrt (it dominated the optimizer):
// an exponent-thirding first guess, then two Halley steps (cubic convergence).
inline double cube_root(double x)
{
  if(!(x > 1e-300 && x < 1e300)) return std::cbrt(x);
  std::uint64_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  bits = bits / 3 + 0x2A9F7893782DA1CEull;
  double y;
  std::memcpy(&y, &bits, sizeof y);
  for(int i = 0; i < 2; ++i) {
    const double y3 = y * y * y;
    y *= (y3 + 2. * x) / (2. * y3 + x);
  }
  return y;
}

// The length of a box's diagonal (CGAL::Bbox_3 or any box with xmin() .. zmax()).
template <class Box>
double box_diagonal(const Box& b)
{
  const double x = b.xmax() - b.xmin(), y = b.ymax() - b.ymin(), z = b.zmax() - b.zmin();
  return std::sqrt(x * x + y * y + z * z);
}

template <class Point>
Vec3 to_vec(const Point& p)
{
  return {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
}

} // namespace internal
} // namespace Meccano_3
} // namespace CGAL

#endif
