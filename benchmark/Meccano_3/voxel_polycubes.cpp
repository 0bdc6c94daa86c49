// Copyright (c) 2026 The Meccano_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// voxel_polycubes [--max-resolution N] [--principal-axes] FILE...
// The polycube that voxel_polycube() finds for each closed surface (on a grid along the coordinate
// axes, or along the surface's principal axes): the surface's genus, the
// resolution reached, the cells (inside, cut off, added), the polycube's genus, its boundary
// rectangles and the seconds, as a Markdown table.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Meccano_3/Meccano_placement.h>
#include <CGAL/Meccano_3/voxel_polycube.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Surface_mesh.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

int main(int argc, char** argv)
{
  using Mesh = CGAL::Surface_mesh<CGAL::Epick::Point_3>;
  namespace M3 = CGAL::Meccano_3;
  int max_resolution = 128, first = 1;
  bool principal = false;
  for(; first < argc && argv[first][0] == '-'; ++first) {
    if(std::strcmp(argv[first], "--max-resolution") == 0 && first + 1 < argc) {
      max_resolution = std::atoi(argv[++first]);
    } else if(std::strcmp(argv[first], "--principal-axes") == 0) {
      principal = true;
    } else {
      std::fprintf(stderr, "usage: voxel_polycubes [--max-resolution N] [--principal-axes] FILE...\n");
      return 2;
    }
  }
  std::printf("| model | genus | status | resolution | cells (inside, cut off, added) | polycube genus | rectangles | seconds |\n");
  std::printf("|---|---|---|---|---|---|---|---|\n");
  int failures = 0;
  for(int a = first; a < argc; ++a) {
    Mesh surface;
    if(!CGAL::Polygon_mesh_processing::IO::read_polygon_mesh(argv[a], surface) || !CGAL::is_closed(surface)) {
      std::printf("| %s | not a closed surface |\n", argv[a]);
      ++failures;
      continue;
    }
    if(!CGAL::is_triangle_mesh(surface)) CGAL::Polygon_mesh_processing::triangulate_faces(surface);
    M3::Voxel_polycube_report r;
    std::array<std::array<double, 3>, 3> axes = r.axes;
    if(principal) {
      const auto principal_axes = M3::internal::principal_axes(surface, get(CGAL::vertex_point, surface));
      for(int a = 0; a < 3; ++a) axes[a] = principal_axes[a];
    }
    const M3::Polycube polycube = M3::voxel_polycube(surface, r, 8, max_resolution, axes);
    failures += r.status != M3::Error_code::SUCCESS;
    const std::string name = std::strrchr(argv[a], '/') ? std::strrchr(argv[a], '/') + 1 : argv[a];
    std::printf("| %s | %d | %s | %d | %zu (%zu, %zu, %zu) | %d | %zu | %.3f |\n", name.c_str(), r.surface_genus,
                M3::error_name(r.status), r.resolution, polycube.cells().size(), r.inside_cells, r.removed_cells,
                r.added_cells, r.check.genus, polycube.rectangles().size(), r.seconds);
  }
  return failures == 0 ? 0 : 1;
}
