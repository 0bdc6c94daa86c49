// Copyright (c) 2026 The Meccano_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Gmsh (.msh 4.1, ASCII) files of tetrahedron soups, with physical groups: the solid, and one boundary
// surface per patch (the cube faces of a meccano mesh), as finite element codes read them.

#ifndef CGAL_MECCANO_3_IO_GMSH_H
#define CGAL_MECCANO_3_IO_GMSH_H

#include <CGAL/license/Meccano_3.h>

#include <CGAL/Meccano_3/Meccano_result.h>
#include <CGAL/Meccano_3/Tetrahedron_soup.h>
#include <CGAL/Meccano_3/internal/Text_writer.h>

#include <CGAL/number_utils.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <limits>
#include <ostream>
#include <string>
#include <vector>

namespace CGAL {
namespace Meccano_3 {
namespace IO {

/// \ingroup PkgMeccano3IO
/// The name of the physical surface of cube face `id` in 1..6 ("+X" for 1, "-X", "+Y", "-Y", "+Z",
/// "-Z"), as `write_gmsh()` writes it.
inline std::string cube_face_name(int id)
{
  const Cube_face face = cube_face(id);
  return face != Cube_face::NONE ? std::string("cube face ") + face_name(face) : "patch " + std::to_string(id);
}

/// \ingroup PkgMeccano3IO
/// Writes `soup` in Gmsh's MSH 4.1 ASCII format: one volume entity, physical group 1 named "solid",
/// holding every node and tetrahedron, and one surface entity per patch id of `boundary_patches` (in
/// increasing order), each its own physical group, both tagged by the patch id (the cube face id 1..6
/// of a meccano mesh; every id shifted so that the smallest is 1 if one is below 1) and named by
/// `cube_face_name()`. Node and element tags start at 1; a node's tag is its index plus 1. Every
/// coordinate is written with the shortest text that reads back as the same double.
template <class Point>
bool write_gmsh(std::ostream& os, const Tetrahedron_soup<Point>& soup)
{
  const std::size_t triangles = soup.boundary_triangles.size(), tetrahedra = soup.tetrahedra.size();
  auto patch_of = [&](std::size_t i) { return i < soup.boundary_patches.size() ? int(soup.boundary_patches[i]) : 0; };
  std::vector<int> patches;
  for(std::size_t i = 0; i < triangles; ++i) patches.push_back(patch_of(i));
  std::sort(patches.begin(), patches.end());
  patches.erase(std::unique(patches.begin(), patches.end()), patches.end());
  const int shift = !patches.empty() && patches.front() < 1 ? 1 - patches.front() : 0;
  std::vector<std::size_t> count(patches.size(), 0); // triangles per patch
  for(std::size_t i = 0; i < triangles; ++i)
    ++count[std::size_t(std::lower_bound(patches.begin(), patches.end(), patch_of(i)) - patches.begin())];

  // Every entity's bounding box: the soup's (Gmsh reads it but does not need it tight).
  std::array<double, 3> lo{0., 0., 0.}, hi{0., 0., 0.};
  if(!soup.points.empty()) {
    lo.fill(std::numeric_limits<double>::infinity());
    hi.fill(-std::numeric_limits<double>::infinity());
  }
  for(const Point& p : soup.points) {
    const double c[3] = {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
    for(int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], c[a]);
      hi[a] = std::max(hi[a], c[a]);
    }
  }
  return internal::write_text(os, [&](internal::Text_writer& out) {
    auto box = [&] { out << lo[0] << " " << lo[1] << " " << lo[2] << " " << hi[0] << " " << hi[1] << " " << hi[2]; };
    out << "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$PhysicalNames\n" << patches.size() + 1 << "\n";
    std::vector<int> tags;
    for(int id : patches) tags.push_back(id + shift);
    for(std::size_t k = 0; k < patches.size(); ++k)
      out << "2 " << tags[k] << " \"" << cube_face_name(patches[k]).c_str() << "\"\n";
    out << "3 1 \"solid\"\n$EndPhysicalNames\n$Entities\n0 0 " << patches.size() << " 1\n";
    for(int tag : tags) {
      out << tag << " ";
      box();
      out << " 1 " << tag << " 0\n";
    }
    out << "1 ";
    box();
    out << " 1 1 " << patches.size();
    for(int tag : tags) out << " " << tag;
    out << "\n$EndEntities\n$Nodes\n1 " << soup.points.size() << " 1 " << soup.points.size() << "\n3 1 0 "
        << soup.points.size() << "\n";
    for(std::size_t i = 1; i <= soup.points.size(); ++i) out << i << "\n";
    for(const Point& p : soup.points) out.point(p) << "\n";
    out << "$EndNodes\n$Elements\n"
        << patches.size() + 1 << " " << triangles + tetrahedra << " 1 " << triangles + tetrahedra << "\n";
    std::size_t tag = 1;
    for(std::size_t k = 0; k < patches.size(); ++k) {
      out << "2 " << tags[k] << " 2 " << count[k] << "\n";
      for(std::size_t i = 0; i < triangles; ++i) {
        if(patch_of(i) != patches[k]) continue;
        const auto& t = soup.boundary_triangles[i];
        out << tag++ << " " << t[0] + 1 << " " << t[1] + 1 << " " << t[2] + 1 << "\n";
      }
    }
    out << "3 1 4 " << tetrahedra << "\n";
    for(const auto& t : soup.tetrahedra)
      out << tag++ << " " << t[0] + 1 << " " << t[1] + 1 << " " << t[2] + 1 << " " << t[3] + 1 << "\n";
    out << "$EndElements\n";
  });
}

} // namespace IO
} // namespace Meccano_3
} // namespace CGAL

#endif // CGAL_MECCANO_3_IO_GMSH_H
