// Copyright (c) 2026 The Meccano_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// benchmark_stages [--runs N] [--relative-tolerance R] [--threads T] INPUT...
// Meshes every input N times with meccano_mesh_3() and prints, as a Markdown table, the figures of the
// mesh and the median time of every stage (placement + partition + face maps is the surface half of
// the method; refinement is refine_to_surface() alone, the surface-driven Kossaczky bisection).

#include "statistics.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Meccano_3/surface_diagnosis.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/meccano_mesh_3.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/global_control.h>
#endif

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
namespace M3 = CGAL::Meccano_3;

int main(int argc, char** argv)
{
  int runs = 3, threads = 0;
  double relative_tolerance = M3::defaults::relative_tolerance;
  std::vector<std::string> inputs;
  for(int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if((a == "--runs" || a == "--relative-tolerance" || a == "--threads") && i + 1 < argc) {
      const double x = std::atof(argv[++i]);
      if(!(x > 0)) {
        std::cerr << a << " must be positive\n";
        return 2;
      }
      if(a == "--relative-tolerance") relative_tolerance = x;
      else (a == "--runs" ? runs : threads) = static_cast<int>(x);
    } else if(!a.empty() && a[0] != '-') inputs.push_back(a);
    else {
      std::cerr << "usage: benchmark_stages [--runs N] [--relative-tolerance R] [--threads T] INPUT...\n";
      return 2;
    }
  }
#ifdef CGAL_LINKED_WITH_TBB
  std::unique_ptr<tbb::global_control> control;
  if(threads > 0) control = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, threads);
#endif
  using C3T3 = M3::Default_mesh_complex_3<K>::type;
  constexpr std::size_t stages = static_cast<std::size_t>(M3::Meccano_stage::NUMBER_OF_STAGES);
  std::printf("Relative tolerance %g, median of %d runs, %s threads.\n\n", relative_tolerance, runs,
              threads > 0 ? std::to_string(threads).c_str() : "all");
  std::printf("| input | status | tetrahedra | boundary faces | levels | inverted map/reloc/opt | min q | mean q |"
              " placement+partition+face maps s | refinement s | mapping+relocation s | optimization s | total s |\n");
  std::printf("|---|---|---:|---:|---:|---|---:|---:|---:|---:|---:|---:|---:|\n");
  for(const std::string& input : inputs) {
    CGAL::Surface_mesh<K::Point_3> surface;
    const M3::Surface_diagnosis diagnosis = M3::diagnose_surface_file(input, surface);
    if(!diagnosis.accepted()) {
      std::printf("| %s | %s | | | | | | | | | | | |\n", std::filesystem::path(input).filename().string().c_str(), M3::error_name(diagnosis.status));
      continue;
    }
    std::vector<std::vector<double>> seconds(stages);
    std::vector<double> total, bisection;
    M3::Meccano_result r;
    for(int run = 0; run < runs; ++run) {
      C3T3 c3t3;
      r = CGAL::meccano_mesh_3(surface, c3t3, M3::parameters::relative_tolerance(relative_tolerance));
      for(std::size_t s = 0; s < stages; ++s) seconds[s].push_back(r.seconds[s]);
      total.push_back(r.total_seconds);
      bisection.push_back(r.refinement.seconds);
    }
    auto t = [&](M3::Meccano_stage s) { return median(seconds[static_cast<std::size_t>(s)]); };
    std::printf("| %s | %s | %zu | %zu | %d | %zu/%zu/%zu | %.3f | %.3f | %.3f | %.3f | %.3f | %.3f | %.3f |\n",
                std::filesystem::path(input).filename().string().c_str(), M3::error_name(r.status), r.refinement.tetrahedra,
                r.refinement.boundary_faces, r.levels, r.inverted_after_mapping, r.inverted_after_relocation,
                r.inverted_after_optimization, r.quality.min_mean_ratio, r.quality.mean_mean_ratio,
                t(M3::Meccano_stage::PLACEMENT) + t(M3::Meccano_stage::PARTITION) + t(M3::Meccano_stage::FACE_MAPS),
                median(bisection), t(M3::Meccano_stage::BOUNDARY_MAPPING) + t(M3::Meccano_stage::RELOCATION),
                t(M3::Meccano_stage::OPTIMIZATION), median(total));
    std::fflush(stdout);
  }
  return 0;
}
