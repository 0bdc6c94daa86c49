// Copyright (c) 2026 The Meccano_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// rounding_spread [--relative-tolerance R] [--copies N] [--step S] [--scales F,F,...] [--offset D] INPUT...
// How much a mesh depends on the rounding of its input: meshes every input (a surface file, or
// stress:NAME for a shape of the tests' stress family) scaled by 1 + k S for k = 0..N (by default N = 5,
// S = 1e-12: copies that differ by the rounding of their coordinates and a little more), or by the
// factors F given, each then moved by D along every axis, and prints per copy the status, the number
// of tetrahedra and the minimum and mean quality (and those of each meccano tried), then the spread
// of the minimum quality.

#include "stress_shapes.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Meccano_3/surface_diagnosis.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/meccano_mesh_3.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;
namespace M3 = CGAL::Meccano_3;

namespace {

bool read_input(const std::string& name, Mesh& surface)
{
  if(name.rfind("stress:", 0) == 0) {
    for(const auto& shape : meccano_test::stress_shapes())
      if(shape.name == name.substr(7)) surface = meccano_test::surface_of(shape.soup);
    return !surface.is_empty();
  }
  return M3::diagnose_surface_file(name, surface).accepted();
}

} // namespace

int main(int argc, char** argv)
{
  double relative_tolerance = M3::defaults::relative_tolerance, step = 1e-12, offset = 0;
  int copies = 5;
  std::vector<double> scales;
  std::vector<std::string> inputs;
  for(int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool valued = a == "--relative-tolerance" || a == "--copies" || a == "--step" || a == "--scales" || a == "--offset";
    if(valued && i + 1 < argc) {
      const std::string value = argv[++i];
      if(a == "--relative-tolerance") relative_tolerance = std::atof(value.c_str());
      else if(a == "--copies") copies = std::atoi(value.c_str());
      else if(a == "--step") step = std::atof(value.c_str());
      else if(a == "--offset") offset = std::atof(value.c_str());
      else {
        std::istringstream list(value);
        for(std::string f; std::getline(list, f, ',');) scales.push_back(std::atof(f.c_str()));
      }
    } else if(!a.empty() && a[0] != '-') {
      inputs.push_back(a);
    } else {
      std::cerr << "usage: rounding_spread [--relative-tolerance R] [--copies N] [--step S] [--scales F,F,...] "
                   "[--offset D] INPUT...\n";
      return 2;
    }
  }
  if(scales.empty())
    for(int k = 0; k <= copies; ++k) scales.push_back(1 + k * step);
  for(const std::string& input : inputs) {
    Mesh surface;
    if(!read_input(input, surface)) {
      std::cerr << input << ": not a surface the method accepts\n";
      continue;
    }
    std::printf("%s\n", input.c_str());
    double low = 1, high = -1;
    for(double scale : scales) {
      Mesh copy = surface;
      for(auto v : vertices(copy)) {
        const K::Point_3& p = copy.point(v);
        copy.point(v) = K::Point_3(scale * p.x() + offset, scale * p.y() + offset, scale * p.z() + offset);
      }
      M3::Meccano_mesh_3<K> mesh;
      const M3::Meccano_result r = mesh.build(copy, M3::parameters::relative_tolerance(relative_tolerance));
      const double q = r.success() ? r.quality.min_mean_ratio : 0.;
      low = std::min(low, q);
      high = std::max(high, q);
      std::printf("  x %.17g: %s, %zu tetrahedra, min %.12f, mean %.12f\n", scale, M3::error_name(r.status),
                  r.quality.tetrahedra, q, r.success() ? r.quality.mean_mean_ratio : 0.);
      for(const M3::Meccano_attempt& a : r.attempts)
        std::printf("    %u x %u x %u%s at %g of the tolerance: %s, min %.4f\n", a.cubes[0], a.cubes[1], a.cubes[2],
                    a.by_normals ? " by the normals" : "", a.tolerance_scale, M3::error_name(a.status), a.min_quality);
      std::fflush(stdout);
    }
    std::printf("  min quality from %.4f to %.4f\n", low, high);
  }
  return 0;
}
