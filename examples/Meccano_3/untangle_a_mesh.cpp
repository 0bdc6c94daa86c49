// Copyright (c) 2026 The Meccano_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// untangle_and_smooth() on its own: a Kuhn-subdivided grid of the unit cube whose inner vertices are
// thrown about at random, so that many tetrahedra are inverted, is untangled and smoothed with its
// boundary vertices fixed.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Meccano_3/mesh_quality.h>
#include <CGAL/Meccano_3/untangle_and_smooth.h>

#include <array>
#include <cstdint>
#include <iostream>
#include <random>
#include <vector>

namespace M3 = CGAL::Meccano_3;
using Point = CGAL::Exact_predicates_inexact_constructions_kernel::Point_3;

int main()
{
  const int n = 8; // cells per side
  std::vector<std::array<double, 3>> points;
  std::vector<M3::Vertex_freedom> freedom;
  auto id = [&](int i, int j, int k) { return std::uint32_t((i * (n + 1) + j) * (n + 1) + k); };
  for(int i = 0; i <= n; ++i)
    for(int j = 0; j <= n; ++j)
      for(int k = 0; k <= n; ++k) {
        points.push_back({double(i) / n, double(j) / n, double(k) / n});
        const bool boundary = i == 0 || j == 0 || k == 0 || i == n || j == n || k == n;
        freedom.push_back(boundary ? M3::Vertex_freedom::FIXED : M3::Vertex_freedom::FREE);
      }
  // Six tetrahedra per cell around the cell's main diagonal (the Kuhn subdivision).
  std::vector<std::array<std::uint32_t, 4>> tetrahedra;
  const int paths[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for(int i = 0; i < n; ++i)
    for(int j = 0; j < n; ++j)
      for(int k = 0; k < n; ++k)
        for(const auto& path : paths) {
          int c[3] = {i, j, k};
          std::array<std::uint32_t, 4> t;
          t[0] = id(c[0], c[1], c[2]);
          for(int s = 0; s < 3; ++s) {
            ++c[path[s]];
            t[s + 1] = id(c[0], c[1], c[2]);
          }
          // Orient positively (odd permutations of the axes give negative volumes).
          if(path[0] == 1 && path[1] == 0 || path[0] == 0 && path[1] == 2 || path[0] == 2 && path[1] == 1)
            std::swap(t[2], t[3]);
          tetrahedra.push_back(t);
        }
  // Tangle: every inner vertex moves by up to a cell size (a fixed seed: the same run every time).
  std::mt19937 random(7);
  std::uniform_real_distribution<double> shift(-1. / n, 1. / n);
  for(std::size_t v = 0; v < points.size(); ++v)
    if(freedom[v] == M3::Vertex_freedom::FREE)
      for(double& x : points[v]) x += shift(random);

  // The quality toolkit decides inverted tetrahedra with exact predicates on CGAL points.
  auto quality = [&] {
    std::vector<Point> p;
    for(const auto& x : points) p.emplace_back(x[0], x[1], x[2]);
    return M3::measure_mesh_quality(p, tetrahedra);
  };
  const M3::Mesh_quality before = quality();
  M3::Untangling_options options;
  options.max_sweeps = 100;
  const M3::Untangling_report report = M3::untangle_and_smooth(points, tetrahedra, freedom, options);
  const M3::Mesh_quality after = quality();
  std::cout << tetrahedra.size() << " tetrahedra: " << before.inverted << " inverted before, " << after.inverted
            << " after " << report.sweeps << " sweeps; min mean ratio " << after.min_mean_ratio << ", mean "
            << after.mean_mean_ratio << "\n";
  return after.valid() ? 0 : 1;
}
