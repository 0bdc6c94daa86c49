// Copyright (c) 2026 The Meccano_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// benchmark_uniform_bisection [LEVELS=21]
// Uniform Kossaczky bisection of the Kuhn cube, level after level, on one core: tetrahedra created per
// second, and memory per leaf tetrahedron (the arrays' capacity, and the process's peak resident set
// over its size before the mesh existed).

#include <CGAL/Meccano_3/Nested_tetrahedral_mesh.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

namespace {

// Peak resident set size of this process in bytes (VmHWM).
std::size_t peak_resident_bytes()
{
  std::ifstream status("/proc/self/status");
  std::string line;
  while(std::getline(status, line))
    if(line.rfind("VmHWM:", 0) == 0) return std::strtoull(line.c_str() + 6, nullptr, 10) * 1024;
  return 0;
}

} // namespace

int main(int argc, char** argv)
{
  using Mesh = CGAL::Meccano_3::Nested_tetrahedral_mesh;
  const int levels = argc > 1 ? std::atoi(argv[1]) : 21;
  const std::size_t baseline = peak_resident_bytes();
  Mesh mesh;
  // The final sizes are known: 6 * 2^levels leaves, twice as many elements, a sixth as many vertices.
  const std::size_t leaves = std::size_t(6) << levels;
  mesh.reserve(2 * leaves, leaves / 6 + leaves / 32 + 64);
  std::printf("| level | leaves | vertices | created | seconds | created per second |\n");
  std::printf("|---|---|---|---|---|---|\n");
  double total_seconds = 0;
  std::size_t total_created = 0;
  for(int level = 1; level <= levels; ++level) {
    const std::size_t before = mesh.number_of_elements();
    const auto start = std::chrono::steady_clock::now();
    mesh.refine_uniformly(1);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const std::size_t created = mesh.number_of_elements() - before;
    total_seconds += seconds;
    total_created += created;
    std::printf("| %d | %zu | %zu | %zu | %.4f | %.3g |\n", level, mesh.number_of_leaves(), mesh.number_of_vertices(),
                created, seconds, created / seconds);
  }
  const std::size_t peak = peak_resident_bytes() - baseline;
  std::printf("\nlevels %d: %zu leaf tetrahedra, %zu elements in the tree, %zu vertices\n", levels,
              mesh.number_of_leaves(), mesh.number_of_elements(), mesh.number_of_vertices());
  std::printf("throughput: %zu tetrahedra created in %.3f s = %.3g per second (one core)\n", total_created,
              total_seconds, total_created / total_seconds);
  std::printf("memory: arrays %.1f bytes per leaf; peak resident set %.1f bytes per leaf (%.1f MiB)\n",
              double(mesh.memory_bytes()) / double(mesh.number_of_leaves()),
              double(peak) / double(mesh.number_of_leaves()), double(peak) / (1024. * 1024.));
  return 0;
}
