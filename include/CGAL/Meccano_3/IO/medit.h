// Copyright (c) 2026 The Meccano_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Medit (.mesh) files of tetrahedron soups: vertices, boundary triangles referenced by their patch id
// (the cube face id of a meccano mesh), tetrahedra referenced by their subdomain (1).

#ifndef CGAL_MECCANO_3_IO_MEDIT_H
#define CGAL_MECCANO_3_IO_MEDIT_H

#include <CGAL/license/Meccano_3.h>

#include <CGAL/Meccano_3/Tetrahedron_soup.h>
#include <CGAL/Meccano_3/internal/Text_writer.h>

#include <istream>
#include <limits>
#include <ostream>
#include <string>

namespace CGAL {
namespace Meccano_3 {
namespace IO {

/// \ingroup PkgMeccano3IO
/// Writes `soup` in Medit's ASCII format, every coordinate with the shortest text that reads back
/// as the same double (version 2: double-precision reals; readers such as meshio read the reals of
/// version 1 as single precision).
template <class Point>
bool write_medit(std::ostream& os, const Tetrahedron_soup<Point>& soup)
{
  return internal::write_text(os, [&](internal::Text_writer& out) {
    out << "MeshVersionFormatted 2\nDimension 3\nVertices\n" << soup.points.size() << "\n";
    for(const Point& p : soup.points) out.point(p) << " 0\n";
    out << "Triangles\n" << soup.boundary_triangles.size() << "\n";
    for(std::size_t i = 0; i < soup.boundary_triangles.size(); ++i) {
      const auto& t = soup.boundary_triangles[i];
      out << t[0] + 1 << " " << t[1] + 1 << " " << t[2] + 1 << " "
          << (i < soup.boundary_patches.size() ? soup.boundary_patches[i] : 0) << "\n";
    }
    out << "Tetrahedra\n" << soup.tetrahedra.size() << "\n";
    for(const auto& t : soup.tetrahedra) out << t[0] + 1 << " " << t[1] + 1 << " " << t[2] + 1 << " " << t[3] + 1 << " 1\n";
    out << "End\n";
  });
}

/// \ingroup PkgMeccano3IO
/// Reads the vertices, triangles and tetrahedra of a Medit ASCII file (other sections are skipped).
/// Returns false on a malformed file or an index out of range.
template <class Point>
bool read_medit(std::istream& is, Tetrahedron_soup<Point>& soup)
{
  soup = Tetrahedron_soup<Point>();
  std::string word;
  auto read_count = [&](std::size_t& n) { return bool(is >> n); };
  while(is >> word) {
    if(word == "MeshVersionFormatted" || word == "Dimension") {
      int ignored;
      if(!(is >> ignored)) return false;
    } else if(word == "Vertices") {
      std::size_t n;
      if(!read_count(n)) return false;
      soup.points.reserve(n);
      for(std::size_t i = 0; i < n; ++i) {
        double x, y, z;
        int ref;
        if(!(is >> x >> y >> z >> ref)) return false;
        soup.points.emplace_back(x, y, z);
      }
    } else if(word == "Triangles" || word == "Tetrahedra") {
      const bool tets = word == "Tetrahedra";
      std::size_t n;
      if(!read_count(n)) return false;
      for(std::size_t i = 0; i < n; ++i) {
        std::array<std::uint32_t, 4> v{};
        int ref;
        for(int k = 0; k < (tets ? 4 : 3); ++k) {
          long long id;
          if(!(is >> id) || id < 1 || static_cast<std::size_t>(id) > soup.points.size()) return false;
          v[k] = static_cast<std::uint32_t>(id - 1);
        }
        if(!(is >> ref)) return false;
        if(tets) soup.tetrahedra.push_back(v);
        else {
          soup.boundary_triangles.push_back({v[0], v[1], v[2]});
          soup.boundary_patches.push_back(ref);
        }
      }
    } else if(word == "End") {
      return true;
    } else {
      // An unknown section: a count, then that many lines.
      std::size_t n;
      if(!read_count(n)) return false;
      is.ignore(std::numeric_limits<std::streamsize>::max(), '\n');
      for(std::size_t i = 0; i < n; ++i) is.ignore(std::numeric_limits<std::streamsize>::max(), '\n');
    }
  }
  return !soup.points.empty();
}

} // namespace IO
} // namespace Meccano_3
} // namespace CGAL

#endif // CGAL_MECCANO_3_IO_MEDIT_H
