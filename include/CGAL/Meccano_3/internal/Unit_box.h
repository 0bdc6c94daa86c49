// Copyright (c) 2026 The Meccano_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MECCANO_3_INTERNAL_UNIT_BOX_H
#define CGAL_MECCANO_3_INTERNAL_UNIT_BOX_H

#include <CGAL/Meccano_3/internal/vec3.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace CGAL {
namespace Meccano_3 {
namespace internal {

// The similarity that takes a bounding box to a half-extent in [1/4, 1/2), so that no finite input
// overflows or underflows and its units change nothing but rounding. The scale is a power of two,
// 2^-exponent: exact both ways (solids scaled by two powers of two get the same mesh, scaled), and the
// halves below keep every step finite up to the largest double. The face maps need it most: their
// systems mix rows of 1 (the border) with rows of weights in inverse lengths, whose pivoting follows
// the units. The box is moved to the origin only when it lies farther from it than 2^30 times its size
// (the translation rounds every point; there it saves their precision).
struct Unit_box
{
  Vec3 center{0., 0., 0.};
  int exponent = 0;

  template <class Box>
  static Unit_box of(const Box& box)
  {
    Unit_box u;
    const Vec3 low{box.xmin(), box.ymin(), box.zmin()}, high{box.xmax(), box.ymax(), box.zmax()};
    double half = 0, offset = 0;
    Vec3 middle;
    for(int k = 0; k < 3; ++k) {
      middle[k] = 0.5 * low[k] + 0.5 * high[k];
      half = std::max(half, 0.5 * high[k] - 0.5 * low[k]);
      offset = std::max(offset, std::abs(middle[k]));
    }
    if(offset > std::ldexp(half, 30)) u.center = middle;
    if(half > 0) {
      std::frexp(half, &u.exponent); // half = m 2^exponent, m in [1/2, 1)
      ++u.exponent;
    }
    return u;
  }

  double to_unit(double length) const { return std::ldexp(length, -exponent); }
  double from_unit(double length) const { return std::ldexp(length, exponent); }
  Vec3 to_unit(const Vec3& p) const { return {to_unit(p[0] - center[0]), to_unit(p[1] - center[1]), to_unit(p[2] - center[2])}; }
  Vec3 from_unit(const Vec3& u) const
  {
    return {from_unit(u[0]) + center[0], from_unit(u[1]) + center[1], from_unit(u[2]) + center[2]};
  }
};

} // namespace internal
} // namespace Meccano_3
} // namespace CGAL

#endif // CGAL_MECCANO_3_INTERNAL_UNIT_BOX_H
