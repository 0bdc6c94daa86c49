// Copyright (c) 2026 The Meccano_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// measure_mesh MESH [--surface SURFACE]
// Prints, as JSON, the quality toolkit's figures of a tetrahedral mesh read from a Medit .mesh file or
// from TetGen's .node/.ele pair (give the .ele), and with --surface the two-sided Hausdorff distance of
// its boundary to that surface. The same measures serve every mesher we compare.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Meccano_3/IO/medit.h>
#include <CGAL/Meccano_3/IO/tetgen.h>
#include <CGAL/Meccano_3/mesh_quality.h>
#include <CGAL/Meccano_3/surface_diagnosis.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Surface_mesh.h>

#include "report.h"

#include <fstream>
#include <iostream>
#include <string>

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
namespace M3 = CGAL::Meccano_3;

int main(int argc, char** argv)
{
  if(argc != 2 && !(argc == 4 && std::string(argv[2]) == "--surface")) {
    std::cerr << "usage: measure_mesh MESH.mesh|MESH.ele [--surface SURFACE]\n";
    return 2;
  }
  const std::string file = argv[1];
  M3::Tetrahedron_soup<K::Point_3> soup;
  bool read = false;
  if(file.size() > 4 && file.substr(file.size() - 4) == ".ele") {
    read = CGAL::Meccano_3::IO::read_tetgen(file.substr(0, file.size() - 4), soup);
  } else {
    std::ifstream in(file);
    read = in && M3::IO::read_medit(in, soup);
  }
  if(!read) {
    std::cerr << "measure_mesh: cannot read " << file << "\n";
    return 3;
  }
  M3::IO::Json_writer json(std::cout);
  json.begin_object().value("file", file);
  M3::IO::write_json(json, "quality", M3::measure_mesh_quality(soup.points, soup.tetrahedra));
  M3::IO::write_json(json, "boundary", M3::check_boundary(soup.points.size(), soup.tetrahedra));
  if(argc == 4) {
    CGAL::Surface_mesh<K::Point_3> surface;
    const M3::Surface_diagnosis d = M3::diagnose_surface_file(argv[3], surface);
    if(!d.accepted()) {
      std::cerr << "measure_mesh: " << d.message << "\n";
      return M3::exit_status(d.status);
    }
    const auto boundary = M3::boundary_faces(soup.tetrahedra);
    const double distance = M3::two_sided_Hausdorff_distance(soup.points, boundary, surface);
    const CGAL::Bbox_3 box = CGAL::Polygon_mesh_processing::bbox(surface);
    const double diagonal = M3::internal::box_diagonal(box);
    json.value("hausdorff_distance", distance).value("hausdorff_relative", distance / diagonal);
  }
  json.end_object();
  return 0;
}
