// Copyright (c) 2026 The Meccano_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// benchmark_adaptivity [--runs N] [--fraction F] [--threads T] INPUT
// Meshes INPUT once (a Meccano_mesh_3), then N times: refines the fraction F of its tetrahedra nearest
// to the surface's lowest point along x (clustered, as an error indicator marks them), and coarsens the
// new tetrahedra back. Prints the median time of each, with the counts and the quality, and checks
// that the round trip gives the mesh back bit for bit.

#include "statistics.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Meccano_3/Meccano_mesh_3.h>
#include <CGAL/Meccano_3/mesh_quality.h>
#include <CGAL/Meccano_3/surface_diagnosis.h>
#include <CGAL/Surface_mesh.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/global_control.h>
#endif

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <numeric>
#include <string>
#include <vector>

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
namespace M3 = CGAL::Meccano_3;

namespace {

bool same_mesh(const M3::Tetrahedron_soup<K::Point_3>& a, const M3::Tetrahedron_soup<K::Point_3>& b)
{
  return a.points == b.points && a.tetrahedra == b.tetrahedra && a.boundary_triangles == b.boundary_triangles &&
         a.boundary_patches == b.boundary_patches;
}

} // namespace

int main(int argc, char** argv)
{
  int runs = 5, threads = 1;
  double fraction = 0.1;
  std::string input;
  for(int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if((a == "--runs" || a == "--fraction" || a == "--threads") && i + 1 < argc) {
      const double x = std::atof(argv[++i]);
      if(!(x > 0)) {
        std::cerr << a << " must be positive\n";
        return 2;
      }
      if(a == "--fraction") fraction = x;
      else (a == "--runs" ? runs : threads) = static_cast<int>(x);
    } else if(!a.empty() && a[0] != '-' && input.empty()) input = a;
    else {
      std::cerr << "usage: benchmark_adaptivity [--runs N] [--fraction F] [--threads T] INPUT\n";
      return 2;
    }
  }
  if(input.empty()) {
    std::cerr << "usage: benchmark_adaptivity [--runs N] [--fraction F] [--threads T] INPUT\n";
    return 2;
  }
#ifdef CGAL_LINKED_WITH_TBB
  std::unique_ptr<tbb::global_control> limit =
    std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, threads);
#endif
  CGAL::Surface_mesh<K::Point_3> surface;
  const M3::Surface_diagnosis diagnosis = M3::diagnose_surface_file(input, surface);
  if(!diagnosis.accepted()) {
    std::cerr << input << ": " << diagnosis.message << "\n";
    return 1;
  }
  M3::Meccano_mesh_3<K> mesh;
  const M3::Meccano_result built = mesh.build(surface);
  if(!built.success()) {
    std::cerr << input << ": " << built.message << "\n";
    return 1;
  }
  const M3::Tetrahedron_soup<K::Point_3> before = mesh.tetrahedron_soup();

  // The tetrahedra nearest to the surface's lowest point along x.
  K::Point_3 target = surface.point(*vertices(surface).begin());
  for(auto v : vertices(surface))
    if(surface.point(v).x() < target.x()) target = surface.point(v);
  std::vector<double> distance(mesh.number_of_tetrahedra());
  for(std::uint32_t t = 0; t < distance.size(); ++t) {
    const auto& q = mesh.tetrahedra()[t];
    distance[t] = CGAL::squared_distance(
      CGAL::centroid(mesh.point(q[0]), mesh.point(q[1]), mesh.point(q[2]), mesh.point(q[3])), target);
  }
  std::vector<std::uint32_t> cells(distance.size());
  std::iota(cells.begin(), cells.end(), 0u);
  const std::size_t count = std::min(cells.size(), static_cast<std::size_t>(fraction * double(cells.size())));
  std::partial_sort(cells.begin(), cells.begin() + count, cells.end(),
                    [&](std::uint32_t a, std::uint32_t b) { return distance[a] < distance[b] || (distance[a] == distance[b] && a < b); });
  cells.resize(count);
  std::sort(cells.begin(), cells.end());

  std::vector<double> refine_seconds, coarsen_seconds;
  M3::Adaptation_report refined, coarsened;
  double min_quality = 0, mean_quality = 0;
  bool round_trip = true;
  for(int r = 0; r < runs; ++r) {
    refined = mesh.refine(cells);
    if(!refined.success()) {
      std::cerr << "refine: " << refined.message << "\n";
      return 1;
    }
    refine_seconds.push_back(refined.seconds);
    const M3::Tetrahedron_soup<K::Point_3> soup = mesh.tetrahedron_soup();
    const M3::Mesh_quality q = M3::measure_mesh_quality(soup.points, soup.tetrahedra);
    min_quality = q.min_mean_ratio;
    mean_quality = q.mean_mean_ratio;
    const std::uint32_t g = static_cast<std::uint32_t>(r + 1); // refine() calls are numbered from 1
    coarsened = mesh.coarsen([&](std::uint32_t t) { return mesh.generation(t) == g; });
    if(!coarsened.success()) {
      std::cerr << "coarsen: " << coarsened.message << "\n";
      return 1;
    }
    coarsen_seconds.push_back(coarsened.seconds);
    round_trip = round_trip && same_mesh(mesh.tetrahedron_soup(), before);
  }
  std::printf("| model | tetrahedra | marked | after refine | refine s | coarsen s | min q | mean q | round trip |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|\n");
  std::printf("| %s | %zu | %zu | %zu | %.4f | %.4f | %.3f | %.3f | %s |\n", input.c_str(), before.tetrahedra.size(), count,
              refined.tetrahedra_after, median(refine_seconds), median(coarsen_seconds), min_quality, mean_quality,
              round_trip ? "same mesh" : "DIFFERENT");
  return round_trip ? 0 : 1;
}
