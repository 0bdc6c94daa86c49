// Copyright (c) 2026 The Meccano_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// voxel_polycubes [--max-resolution N] [--principal-axes] [--partition] FILE...
// The polycube that voxel_polycube() finds for each closed surface (on a grid along the coordinate
// axes, or along the surface's principal axes): the surface's genus, the
// resolution reached, the cells (inside, cut off, added), the polycube's genus, its boundary
// rectangles and the seconds, as a Markdown table. With --partition, the surface is then cut into
// the charts of that polycube (partition_surface_onto_polycube()), or of the polycubes on the grid
// moved by three fixed fractions of a cell, then at twice the resolution, and so on up to N, until
// it is: the resolution, the shift (0 to 3), charts, triangles and seconds of the first success, or
// the reason of the last failure; and then the charts mapped onto their squares (Cube_surface_map):
// the smallest parameter triangle's area (a square's is 1) and the seconds, or why not.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Meccano_3/Cube_surface_map.h>
#include <CGAL/Meccano_3/Meccano_placement.h>
#include <CGAL/Meccano_3/Polycube_surface_partition.h>
#include <CGAL/Meccano_3/Surface_partition.h>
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
  bool principal = false, partition = false;
  for(; first < argc && argv[first][0] == '-'; ++first) {
    if(std::strcmp(argv[first], "--max-resolution") == 0 && first + 1 < argc) {
      max_resolution = std::atoi(argv[++first]);
    } else if(std::strcmp(argv[first], "--principal-axes") == 0) {
      principal = true;
    } else if(std::strcmp(argv[first], "--partition") == 0) {
      partition = true;
    } else {
      std::fprintf(stderr, "usage: voxel_polycubes [--max-resolution N] [--principal-axes] [--partition] FILE...\n");
      return 2;
    }
  }
  std::printf("| model | genus | status | resolution | cells (inside, cut off, added) | polycube genus | rectangles | seconds |%s\n",
              partition ? " partition | face maps |" : "");
  std::printf("|---|---|---|---|---|---|---|---|%s\n", partition ? "---|---|" : "");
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
    std::printf("| %s | %d | %s | %d | %zu (%zu, %zu, %zu) | %d | %zu | %.3f |", name.c_str(), r.surface_genus,
                M3::error_name(r.status), r.resolution, polycube.cells().size(), r.inside_cells, r.removed_cells,
                r.added_cells, r.check.genus, polycube.rectangles().size(), r.seconds);
    if(partition && r.status == M3::Error_code::SUCCESS) {
      std::vector<M3::internal::Vec3> points;
      std::vector<std::array<std::uint32_t, 3>> triangles;
      M3::internal::triangle_soup(surface, points, triangles);
      // Grids moved by fractions of a cell (fixed, spread) for surfaces that meet the first one too
      // nearly at places.
      const std::array<std::array<double, 3>, 4> shifts{{{0, 0, 0}, {0.31, 0.17, 0.43}, {-0.23, 0.37, -0.11}, {0.41, -0.29, 0.19}}};
      M3::Polycube_partition_report p;
      p.status = M3::Error_code::PARTITION_FAILED;
      p.message = "no polycube of its genus on these grids";
      for(int n = r.resolution; n <= max_resolution && p.status != M3::Error_code::SUCCESS; n *= 2)
        for(std::size_t k = 0; k < shifts.size() && p.status != M3::Error_code::SUCCESS; ++k) {
          M3::Voxel_polycube_report at;
          const M3::Polycube finer = M3::voxel_polycube(surface, at, n, n, axes, shifts[k]);
          if(at.status != M3::Error_code::SUCCESS) continue;
          M3::Polycube_partition charts;
          p = M3::partition_surface_onto_polycube(points, triangles, finer, {at.axes, at.origin, at.cell_size}, charts);
          if(p.status != M3::Error_code::SUCCESS) continue;
          std::printf(" %d, shift %zu: %zu charts, %zu triangles, %.2f s |", n, k, p.charts, p.triangles, p.seconds);
          M3::Cube_surface_map<CGAL::Epick> map;
          const M3::Face_map_report m = map.build(finer, charts);
          if(m.status == M3::Error_code::SUCCESS)
            std::printf(" mapped, min area %.2g, %.2f s |", m.min_parameter_area, m.seconds);
          else
            std::printf(" %s: %s |", M3::error_name(m.status), m.message.c_str());
          failures += m.status != M3::Error_code::SUCCESS;
        }
      if(p.status != M3::Error_code::SUCCESS) std::printf(" %s: %s |", M3::error_name(p.status), p.message.c_str());
      failures += p.status != M3::Error_code::SUCCESS;
    }
    std::printf("\n");
  }
  return failures == 0 ? 0 : 1;
}
