// Copyright (c) 2026 The Meccano_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Meshes a closed genus-zero surface with the defaults and writes the mesh as Medit and VTU files.
// usage: mesh_a_file [INPUT.off] [OUT_BASENAME]

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Meccano_3/IO/medit.h>
#include <CGAL/Meccano_3/IO/vtu.h>
#include <CGAL/Meccano_3/Tetrahedron_soup.h>
#include <CGAL/Meccano_3/surface_diagnosis.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/meccano_mesh_3.h>

#include <fstream>
#include <iostream>

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
namespace M3 = CGAL::Meccano_3;

int main(int argc, char** argv)
{
  const std::string input = argc > 1 ? argv[1] : CGAL::data_file_path("meshes/bunny00.off");
  const std::string output = argc > 2 ? argv[2] : "mesh_a_file";

  // The input check reads the file and says why a surface cannot be meshed.
  CGAL::Surface_mesh<K::Point_3> surface;
  const M3::Surface_diagnosis diagnosis = M3::diagnose_surface_file(input, surface);
  if(!diagnosis.accepted()) {
    std::cerr << input << ": " << diagnosis.message << "\n";
    return 1;
  }

  // One call: the tolerance defaults to 0.001 of the bounding-box diagonal; the surface, checked
  // above, is not checked again.
  M3::Default_mesh_complex_3<K>::type c3t3;
  const M3::Meccano_result result =
    CGAL::meccano_mesh_3(surface, c3t3, M3::parameters::input_diagnosis(diagnosis));
  if(!result.success()) {
    std::cerr << input << ": " << result.message << "\n";
    return 1;
  }
  std::cout << result.quality.tetrahedra << " tetrahedra, min mean ratio " << result.quality.min_mean_ratio << ", "
            << result.total_seconds << " s\n";

  // The C3T3 as a tetrahedron soup: the Medit file references boundary triangles by cube face id.
  M3::Tetrahedron_soup<K::Point_3> soup;
  M3::c3t3_to_tetrahedron_soup(c3t3, soup);
  std::ofstream medit(output + ".mesh"), vtu(output + ".vtu", std::ios::binary);
  if(!M3::IO::write_medit(medit, soup) || !M3::IO::write_vtu(vtu, soup)) {
    std::cerr << "cannot write " << output << ".mesh/.vtu\n";
    return 1;
  }
  return 0;
}
