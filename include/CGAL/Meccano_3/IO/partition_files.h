// Copyright (c) 2026 The Meccano_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Inspection files of the surface half of the meccano: the partitioned surface coloured by patch, and
// the same triangulation flattened onto the boundary of the unit cube.

#ifndef CGAL_MECCANO_3_IO_PARTITION_FILES_H
#define CGAL_MECCANO_3_IO_PARTITION_FILES_H

#include <CGAL/license/Meccano_3.h>

#include <array>
#include <cstdint>
#include <iomanip>
#include <ostream>
#include <vector>

namespace CGAL {
namespace Meccano_3 {
namespace IO {

/// \ingroup PkgMeccano3IO
/// The colour of the patch of each cube face id (1..6), as in the manual's figures.
inline std::array<int, 3> patch_colour(int face)
{
  static const int colours[7][3] = {{128, 128, 128}, {228, 26, 28}, {55, 126, 184}, {77, 175, 74},
                                    {152, 78, 163},  {255, 127, 0}, {230, 200, 40}};
  return {colours[face][0], colours[face][1], colours[face][2]};
}

/// \ingroup PkgMeccano3IO
/// ASCII PLY of the triangles with a colour and an integer face property `patch` (cube face id 1..6).
/// With the surface points it shows the partition; with the cube points, the flattened surface.
inline bool write_patches_ply(std::ostream& os, const std::vector<std::array<double, 3>>& points,
                              const std::vector<std::array<std::uint32_t, 3>>& triangles,
                              const std::vector<std::uint8_t>& patch)
{
  os << "ply\nformat ascii 1.0\ncomment Meccano_3 surface partition: patch = cube face id "
        "(1 +X, 2 -X, 3 +Y, 4 -Y, 5 +Z, 6 -Z)\n"
     << "element vertex " << points.size() << "\nproperty double x\nproperty double y\nproperty double z\n"
     << "element face " << triangles.size() << "\nproperty list uchar int vertex_indices\n"
     << "property uchar red\nproperty uchar green\nproperty uchar blue\nproperty int patch\nend_header\n";
  os << std::setprecision(17);
  for(const auto& p : points) os << p[0] << " " << p[1] << " " << p[2] << "\n";
  for(std::size_t t = 0; t < triangles.size(); ++t) {
    const auto c = patch_colour(patch[t]);
    os << "3 " << triangles[t][0] << " " << triangles[t][1] << " " << triangles[t][2] << " " << c[0] << " "
       << c[1] << " " << c[2] << " " << int(patch[t]) << "\n";
  }
  return bool(os);
}

/// \ingroup PkgMeccano3IO
/// OFF of the triangles with each vertex at `points` (the flattened surface when these are the
/// vertices' points on the boundary of [0,1]^3), the triangles keeping their orientation.
inline bool write_off(std::ostream& os, const std::vector<std::array<double, 3>>& points,
                      const std::vector<std::array<std::uint32_t, 3>>& triangles)
{
  os << "OFF\n" << points.size() << " " << triangles.size() << " 0\n" << std::setprecision(17);
  for(const auto& p : points) os << p[0] << " " << p[1] << " " << p[2] << "\n";
  for(const auto& t : triangles) os << "3 " << t[0] << " " << t[1] << " " << t[2] << "\n";
  return bool(os);
}

} // namespace IO
} // namespace Meccano_3
} // namespace CGAL

#endif // CGAL_MECCANO_3_IO_PARTITION_FILES_H
