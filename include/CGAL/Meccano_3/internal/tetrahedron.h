// Copyright (c) 2026 The Meccano_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The geometry of one tetrahedron that the stages share: its orientation, its outward faces and its
// mean ratio, written once so that every stage (the optimizer's active set, the repair's marks, the
// reported quality) agrees to the last bit.

#ifndef CGAL_MECCANO_3_INTERNAL_TETRAHEDRON_H
#define CGAL_MECCANO_3_INTERNAL_TETRAHEDRON_H

#include <CGAL/Meccano_3/internal/vec3.h>

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace CGAL {
namespace Meccano_3 {
namespace internal {

// Six times the signed volume of (a, b, c, d): positive when (b - a, c - a, d - a) is right-handed.
inline double orientation_determinant(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d)
{
  return dot(b - a, cross(c - a, d - a));
}

// Face i of a positively oriented (v0, v1, v2, v3) is opposite v_i, its vertices listed so that its
// normal points out of the tetrahedron.
constexpr int outward_face[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};

// Scales the edge vectors `e` by one power of two (exactly: no shape measure changes) when their
// largest coordinate is outside [2^-60, 2^60], so that products of a few of them stay finite and normal.
template <std::size_t N>
void scale_to_unit_size(Vec3 (&e)[N])
{
  double largest = 0;
  for(const Vec3& v : e)
    for(double x : v) largest = std::max(largest, std::abs(x));
  if(!(largest > 0x1p-60 && largest < 0x1p60) && largest > 0 && std::isfinite(largest)) {
    int exponent;
    std::frexp(largest, &exponent);
    for(Vec3& v : e)
      for(double& x : v) x = std::ldexp(x, -exponent);
  }
}

// The mean ratio q = 12 (3|V|)^(2/3) / (sum of the squared edge lengths), 1 for the regular
// tetrahedron, with the sign of the volume (0 for a flat one). Edges of extreme length are first
// scaled by a power of two (exactly, so q does not change) to keep the products finite.
inline double signed_mean_ratio(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d)
{
  Vec3 e[6] = {b - a, c - a, d - a, c - b, d - b, d - c};
  scale_to_unit_size(e);
  const double det = dot(e[0], cross(e[1], e[2]));
  if(det == 0) return 0.;
  const double squares =
    dot(e[0], e[0]) + dot(e[1], e[1]) + dot(e[2], e[2]) + dot(e[3], e[3]) + dot(e[4], e[4]) + dot(e[5], e[5]);
  const double q = squares > 0 ? 12. * cube_root(0.25 * det * det) / squares : 0.; // (3|V|)^(2/3) = (|det|/2)^(2/3)
  return det > 0 ? q : -q;
}

} // namespace internal
} // namespace Meccano_3
} // namespace CGAL

#endif // CGAL_MECCANO_3_INTERNAL_TETRAHEDRON_H
