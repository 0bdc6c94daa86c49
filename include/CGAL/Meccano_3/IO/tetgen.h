// Copyright (c) 2026 The Meccano_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// TetGen's files of tetrahedron soups: .node (the points), .ele (the tetrahedra, region 1) and .face
// (the boundary triangles with their patch id as boundary marker), numbered from 1 as TetGen writes
// them; and a reader of TetGen's .node/.ele files, numbered from 0 or 1.

#ifndef CGAL_MECCANO_3_IO_TETGEN_H
#define CGAL_MECCANO_3_IO_TETGEN_H

#include <CGAL/license/Meccano_3.h>

#include <CGAL/Meccano_3/Tetrahedron_soup.h>
#include <CGAL/Meccano_3/internal/Text_writer.h>

#include <fstream>
#include <istream>
#include <ostream>
#include <sstream>
#include <string>

namespace CGAL {
namespace Meccano_3 {
namespace IO {

/// \ingroup PkgMeccano3IO
/// Writes the points of `soup` as a TetGen .node file (no attribute, no marker), numbered from 1.
template <class Point>
bool write_tetgen_node(std::ostream& os, const Tetrahedron_soup<Point>& soup)
{
  return internal::write_text(os, [&](internal::Text_writer& out) {
    out << soup.points.size() << " 3 0 0\n";
    std::size_t i = 1;
    for(const Point& p : soup.points) (out << i++ << " ").point(p) << "\n";
  });
}

/// \ingroup PkgMeccano3IO
/// Writes the tetrahedra of `soup` as a TetGen .ele file, each with region attribute 1.
template <class Point>
bool write_tetgen_ele(std::ostream& os, const Tetrahedron_soup<Point>& soup)
{
  return internal::write_text(os, [&](internal::Text_writer& out) {
    out << soup.tetrahedra.size() << " 4 1\n";
    std::size_t i = 1;
    for(const auto& t : soup.tetrahedra)
      out << i++ << " " << t[0] + 1 << " " << t[1] + 1 << " " << t[2] + 1 << " " << t[3] + 1 << " 1\n";
  });
}

/// \ingroup PkgMeccano3IO
/// Writes the boundary triangles of `soup` as a TetGen .face file, each with its patch id (the cube
/// face id 1..6 of a meccano mesh) as boundary marker.
template <class Point>
bool write_tetgen_face(std::ostream& os, const Tetrahedron_soup<Point>& soup)
{
  return internal::write_text(os, [&](internal::Text_writer& out) {
    out << soup.boundary_triangles.size() << " 1\n";
    for(std::size_t i = 0; i < soup.boundary_triangles.size(); ++i) {
      const auto& t = soup.boundary_triangles[i];
      out << i + 1 << " " << t[0] + 1 << " " << t[1] + 1 << " " << t[2] + 1 << " "
          << (i < soup.boundary_patches.size() ? soup.boundary_patches[i] : 0) << "\n";
    }
  });
}

namespace internal {

// The next line that is not empty or a comment.
inline bool tetgen_data_line(std::istream& is, std::istringstream& line)
{
  std::string s;
  while(std::getline(is, s)) {
    const auto hash = s.find('#');
    if(hash != std::string::npos) s.erase(hash);
    if(s.find_first_not_of(" \t\r") == std::string::npos) continue;
    line.clear();
    line.str(s);
    return true;
  }
  return false;
}

} // namespace internal

/// \ingroup PkgMeccano3IO
/// Reads `base`.node and `base`.ele (`base` is the path without extension: `armadillo.1` for TetGen's
/// `armadillo.1.node` and `armadillo.1.ele`) into `soup`, its boundary triangles those of the
/// tetrahedra (`boundary_faces()`, no patch). Returns false on a missing or malformed file or an index
/// out of range.
template <class Point>
bool read_tetgen(const std::string& base, Tetrahedron_soup<Point>& soup)
{
  soup = Tetrahedron_soup<Point>();
  std::ifstream node(base + ".node"), ele(base + ".ele");
  std::istringstream line;
  std::size_t n = 0, dim = 0, attributes = 0, markers = 0;
  if(!node || !internal::tetgen_data_line(node, line) || !(line >> n >> dim >> attributes >> markers) || dim != 3)
    return false;
  long long first = -1;
  for(std::size_t i = 0; i < n; ++i) {
    long long id;
    double x, y, z;
    if(!internal::tetgen_data_line(node, line) || !(line >> id >> x >> y >> z)) return false;
    if(i == 0) first = id; // TetGen numbers from 0 or from 1
    soup.points.emplace_back(x, y, z);
  }
  std::size_t t = 0, corners = 0;
  if(!ele || !internal::tetgen_data_line(ele, line) || !(line >> t >> corners) || corners < 4) return false;
  for(std::size_t i = 0; i < t; ++i) {
    long long id, v[4];
    if(!internal::tetgen_data_line(ele, line) || !(line >> id >> v[0] >> v[1] >> v[2] >> v[3])) return false;
    std::array<std::uint32_t, 4> tet;
    for(int k = 0; k < 4; ++k) {
      if(v[k] - first < 0 || static_cast<std::size_t>(v[k] - first) >= n) return false;
      tet[k] = static_cast<std::uint32_t>(v[k] - first);
    }
    soup.tetrahedra.push_back(tet);
  }
  soup.boundary_triangles = boundary_faces(soup.tetrahedra);
  return true;
}

} // namespace IO
} // namespace Meccano_3
} // namespace CGAL

#endif // CGAL_MECCANO_3_IO_TETGEN_H
