// Copyright (c) 2026 The Meccano_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// compare_relocations [--relative-tolerance R] INPUT...
// The inner relocation of the pipeline, harmonic_relocation(), against 3D mean value coordinates
// (Ju, Schaefer, Warren 2005): every inner vertex at the mean value interpolation of the mapped
// boundary, its weights those of its cube point in the cube's boundary triangulation. Prints, as a
// Markdown table, the tetrahedra each leaves inverted and the seconds each takes (2 threads for the
// mean value coordinates, whose cost is inner vertices x boundary triangles).

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Meccano_3/Cube_surface_map.h>
#include <CGAL/Meccano_3/Meccano_placement.h>
#include <CGAL/Meccano_3/Surface_partition.h>
#include <CGAL/Meccano_3/refine_to_surface.h>
#include <CGAL/Meccano_3/surface_diagnosis.h>
#include <CGAL/Meccano_3/volume_map.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Surface_mesh.h>

#include <tbb/parallel_for.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
namespace M3 = CGAL::Meccano_3;
using M3::internal::Vec3;

namespace {

// The mean value interpolation at x of `values` given at the vertices of a closed triangulation.
Vec3 mean_value_interpolation(const Vec3& x, const std::vector<Vec3>& cage,
                              const std::vector<std::array<std::uint32_t, 3>>& triangles, const std::vector<Vec3>& values)
{
  using namespace M3::internal;
  Vec3 sum{0., 0., 0.};
  double weights = 0;
  for(const auto& t : triangles) {
    Vec3 u[3];
    double d[3], theta[3], c[3], s[3];
    for(int i = 0; i < 3; ++i) {
      d[i] = norm(cage[t[i]] - x);
      u[i] = (1. / d[i]) * (cage[t[i]] - x);
    }
    for(int i = 0; i < 3; ++i)
      theta[i] = 2. * std::asin(std::min(1., 0.5 * norm(u[(i + 1) % 3] - u[(i + 2) % 3])));
    const double h = 0.5 * (theta[0] + theta[1] + theta[2]);
    const double side = dot(u[0], cross(u[1], u[2])) < 0 ? -1. : 1.;
    bool coplanar = false;
    for(int i = 0; i < 3; ++i) {
      c[i] = 2. * std::sin(h) * std::sin(h - theta[i]) / (std::sin(theta[(i + 1) % 3]) * std::sin(theta[(i + 2) % 3])) - 1.;
      s[i] = side * std::sqrt(std::max(0., 1. - c[i] * c[i]));
      coplanar = coplanar || std::abs(s[i]) < 1e-12; // x in the triangle's plane, outside it: no weight
    }
    if(coplanar) continue;
    for(int i = 0; i < 3; ++i) {
      const int next = (i + 1) % 3, previous = (i + 2) % 3;
      const double w = (theta[i] - c[next] * theta[previous] - c[previous] * theta[next]) /
                       (d[i] * std::sin(theta[next]) * s[previous]);
      weights += w;
      sum = sum + w * values[t[i]];
    }
  }
  return (1. / weights) * sum;
}

template <class Function>
double seconds(Function f)
{
  const auto start = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

} // namespace

int main(int argc, char** argv)
{
  double relative_tolerance = 0.004;
  std::vector<std::string> inputs;
  for(int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if(a == "--relative-tolerance" && i + 1 < argc) relative_tolerance = std::atof(argv[++i]);
    else if(!a.empty() && a[0] != '-') inputs.push_back(a);
    else {
      std::fprintf(stderr, "usage: compare_relocations [--relative-tolerance R] INPUT...\n");
      return 2;
    }
  }
  std::printf("Relative tolerance %g.\n\n| input | tetrahedra | inner vertices | boundary triangles | inverted after mapping "
              "| harmonic: inverted | harmonic s | mean value: inverted | mean value s |\n|---|---:|---:|---:|---:|---:|---:|---:|---:|\n",
              relative_tolerance);
  for(const std::string& input : inputs) {
    CGAL::Surface_mesh<K::Point_3> surface;
    if(M3::diagnose_surface_file(input, surface).status != M3::Error_code::SUCCESS) {
      std::fprintf(stderr, "%s: not a valid input\n", input.c_str());
      return 1;
    }
    std::vector<Vec3> points;
    std::vector<std::array<std::uint32_t, 3>> triangles;
    M3::internal::triangle_soup(surface, points, triangles);
    M3::Partition_options partition_options;
    partition_options.axes = M3::place_meccano<K>(surface).axes;
    M3::Surface_partition partition;
    M3::Cube_surface_map<K> map;
    if(M3::partition_surface(points, triangles, partition, partition_options).status != M3::Error_code::SUCCESS ||
       map.build(partition).status != M3::Error_code::SUCCESS) {
      std::fprintf(stderr, "%s: not partitioned\n", input.c_str());
      return 1;
    }
    const CGAL::Bbox_3 box = CGAL::Polygon_mesh_processing::bbox(surface);
    M3::Surface_refinement_options refinement;
    refinement.tolerance = relative_tolerance * M3::internal::box_diagonal(box);
    M3::Nested_tetrahedral_mesh nested;
    M3::refine_to_surface(nested, map, refinement);
    const auto leaves = nested.leaf_mesh();
    std::vector<Vec3> mapped = leaves.points;
    M3::map_boundary_to_surface(map, leaves.points, leaves.boundary_triangles, leaves.boundary_patches, mapped);
    std::vector<char> fixed(mapped.size());
    std::size_t inner = 0;
    for(std::size_t v = 0; v < fixed.size(); ++v) {
      fixed[v] = leaves.vertex_face[v] != 0;
      inner += !fixed[v];
    }
    std::vector<Vec3> harmonic = mapped, mean_value = mapped;
    const double harmonic_seconds = seconds([&] { M3::harmonic_relocation(leaves.points, leaves.tetrahedra, fixed, harmonic); });
    const double mean_value_seconds = seconds([&] {
      tbb::parallel_for(std::size_t(0), mapped.size(), [&](std::size_t v) {
        if(!fixed[v]) mean_value[v] = mean_value_interpolation(leaves.points[v], leaves.points, leaves.boundary_triangles, mapped);
      });
    });
    std::printf("| %s | %zu | %zu | %zu | %zu | %zu | %.3f | %zu | %.2f |\n",
                std::filesystem::path(input).filename().string().c_str(), leaves.tetrahedra.size(), inner,
                leaves.boundary_triangles.size(), M3::internal::count_inverted(mapped, leaves.tetrahedra),
                M3::internal::count_inverted(harmonic, leaves.tetrahedra), harmonic_seconds,
                M3::internal::count_inverted(mean_value, leaves.tetrahedra), mean_value_seconds);
  }
  return 0;
}
