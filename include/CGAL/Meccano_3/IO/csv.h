// Copyright (c) 2026 The Meccano_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// CSV files of the boundary correspondence (`boundary_locations()`).

#ifndef CGAL_MECCANO_3_IO_CSV_H
#define CGAL_MECCANO_3_IO_CSV_H

#include <CGAL/license/Meccano_3.h>

#include <CGAL/Meccano_3/internal/Text_writer.h>
#include <CGAL/Meccano_3/surface_locations.h>

#include <ostream>
#include <vector>

namespace CGAL {
namespace Meccano_3 {
namespace IO {

/// \ingroup PkgMeccano3IO
/// Writes one line per located vertex, `vertex,triangle,v0,v1,v2,b0,b1,b2` under that header: the
/// mesh vertex (from 0, in the order of the mesh files: vertex i + 1 of Medit, node i + 1 of Gmsh),
/// the surface's triangle (from 0, its face index) and its three vertices (from 0), and the
/// barycentric coordinates with respect to them, each with the shortest text that reads back as the
/// same double. The vertices not located (inner ones) are left out.
inline bool write_surface_locations_csv(std::ostream& os, const std::vector<Surface_location>& locations)
{
  return internal::write_text(os, [&](internal::Text_writer& out) {
    out << "vertex,triangle,v0,v1,v2,b0,b1,b2\n";
    for(std::size_t i = 0; i < locations.size(); ++i) {
      const Surface_location& l = locations[i];
      if(l.triangle == Surface_location::none) continue;
      out << i << "," << l.triangle << "," << l.vertices[0] << "," << l.vertices[1] << "," << l.vertices[2] << ","
          << l.barycentric[0] << "," << l.barycentric[1] << "," << l.barycentric[2] << "\n";
    }
  });
}

} // namespace IO
} // namespace Meccano_3
} // namespace CGAL

#endif // CGAL_MECCANO_3_IO_CSV_H
