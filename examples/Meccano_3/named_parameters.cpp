// Copyright (c) 2026 The Meccano_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The options of meccano_mesh_3() as named parameters, and a visitor told about every stage.
// usage: named_parameters [INPUT.off]

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Meccano_3/surface_diagnosis.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/meccano_mesh_3.h>

#include <cstdio>
#include <iostream>

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
namespace M3 = CGAL::Meccano_3;

int main(int argc, char** argv)
{
  const std::string input = argc > 1 ? argv[1] : CGAL::data_file_path("meshes/bunny00.off");
  CGAL::Surface_mesh<K::Point_3> surface;
  if(!M3::diagnose_surface_file(input, surface).accepted()) return 1;

  // Progress: the visitor sees the result filled stage by stage.
  auto visitor = [](M3::Meccano_stage stage, const M3::Meccano_result& r) {
    std::printf("%-17s %6.3f s\n", M3::stage_name(stage), r.seconds_of(stage));
  };
  M3::Default_mesh_complex_3<K>::type c3t3;
  const M3::Meccano_result result = CGAL::meccano_mesh_3(
    surface, c3t3,
    M3::parameters::relative_tolerance(0.002) // of the bounding-box diagonal
      .principal_axes(true)                   // the cube follows the solid's principal axes
      .max_level(120)                         // no bisection beyond level 120 (40 halvings)
      .max_sweeps(60)                         // of each untangling and smoothing run
      .boundary_sliding(true)                 // boundary vertices slide on the surface
      .visitor(visitor));
  std::cout << M3::error_name(result.status) << ": " << result.message << "\n";
  if(!result.success()) return 1;
  std::cout << "inverted after mapping " << result.inverted_after_mapping << ", after relocation "
            << result.inverted_after_relocation << ", after optimization " << result.inverted_after_optimization
            << "; mean ratio min " << result.quality.min_mean_ratio << " mean " << result.quality.mean_mean_ratio
            << "\n";
  return 0;
}
