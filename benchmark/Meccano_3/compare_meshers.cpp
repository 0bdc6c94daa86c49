// Copyright (c) 2026 The Meccano_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// compare_meshers [--runs N] [--relative-tolerance R] [--csv OUT.csv] INPUT...
// Meshes every input with Meccano_3, TetGen (libtet) and CGAL Mesh_3 at a matched size and prints a
// Markdown table (and a CSV): size, median wall time, peak memory, mean ratio and dihedral angles,
// two-sided Hausdorff distance to the input relative to its bounding-box diagonal. Every mesh is
// measured by the same quality toolkit. The sizes are matched to Meccano_3's mesh: TetGen's volume
// bound is its mean tetrahedron volume, Mesh_3's facet and cell sizes its mean edge length and
// Mesh_3's facet distance the tolerance. Each run is a child process, so that its peak memory is its own.
// Every system runs on one thread (TetGen and this Mesh_3 are sequential): TBB is held to one thread
// before anything uses it, which also keeps it from having worker threads that a fork would lose.

#include "other_meshers.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Meccano_3/Tetrahedron_soup.h>
#include <CGAL/Meccano_3/mesh_quality.h>
#include <CGAL/Meccano_3/surface_diagnosis.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/meccano_mesh_3.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/global_control.h>
#endif

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <string>
#include <tuple>
#include <vector>

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using Surface = CGAL::Surface_mesh<Point>;
using Soup = CGAL::Meccano_3::Tetrahedron_soup<Point>;
namespace M3 = CGAL::Meccano_3;

namespace {

// What a child process sends back about one run.
struct Run
{
  bool ok = false;
  double seconds = 0;
  std::size_t tetrahedra = 0, vertices = 0, boundary_triangles = 0;
  double min_q = 0, mean_q = 0, min_dihedral = 0, max_dihedral = 0, hausdorff = 0;
  std::size_t below[3] = {0, 0, 0};
  double mean_volume = 0, mean_edge = 0;
  double peak_mib = 0; // filled by the parent
};

void measure(const Soup& soup, const Surface& surface, double diagonal, Run& run)
{
  const M3::Mesh_quality q = M3::measure_mesh_quality(soup.points, soup.tetrahedra);
  run.ok = q.valid();
  if(!run.ok) std::fprintf(stderr, "invalid mesh: %zu tetrahedra, %zu inverted, %zu flat\n", q.tetrahedra, q.inverted, q.degenerate);
  run.tetrahedra = q.tetrahedra;
  run.vertices = soup.points.size();
  run.boundary_triangles = soup.boundary_triangles.size();
  run.min_q = q.min_mean_ratio;
  run.mean_q = q.mean_mean_ratio;
  run.below[0] = q.below_0_1;
  run.below[1] = q.below_0_2;
  run.below[2] = q.below_0_3;
  run.min_dihedral = q.min_dihedral_angle;
  run.max_dihedral = q.max_dihedral_angle;
  run.hausdorff = M3::two_sided_Hausdorff_distance(soup.points, soup.boundary_triangles, surface, 100000) / diagonal;
  std::tie(run.mean_volume, run.mean_edge) = meccano_benchmark::mean_volume_and_edge(soup);
}

// Runs `mesher` (which fills a soup) in a child process; returns its figures and peak memory.
Run in_child(const std::function<bool(Soup&)>& mesher, const Surface& surface, double diagonal)
{
  int fd[2];
  if(pipe(fd) != 0) return Run();
  const pid_t pid = fork();
  if(pid == 0) {
    close(fd[0]);
    Run run;
    Soup soup;
    const auto start = std::chrono::steady_clock::now();
    const bool meshed = mesher(soup);
    run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if(meshed) measure(soup, surface, diagonal, run);
    const ssize_t written = write(fd[1], &run, sizeof run);
    _exit(written == ssize_t(sizeof run) ? 0 : 1);
  }
  close(fd[1]);
  Run run;
  const bool got = read(fd[0], &run, sizeof run) == ssize_t(sizeof run);
  close(fd[0]);
  int status = 0;
  struct rusage usage;
  wait4(pid, &status, 0, &usage);
  if(!got) run = Run();
  run.peak_mib = usage.ru_maxrss / 1024.;
  return run;
}

Run median_of(int runs, const std::function<bool(Soup&)>& mesher, const Surface& surface, double diagonal)
{
  std::vector<Run> all;
  for(int i = 0; i < runs; ++i) all.push_back(in_child(mesher, surface, diagonal));
  std::vector<double> seconds, peaks;
  for(const Run& r : all) seconds.push_back(r.seconds), peaks.push_back(r.peak_mib);
  std::sort(seconds.begin(), seconds.end());
  std::sort(peaks.begin(), peaks.end());
  Run r = all.front(); // deterministic meshers: every run gives the same mesh
  r.seconds = seconds[seconds.size() / 2];
  r.peak_mib = peaks[peaks.size() / 2];
  return r;
}

bool meccano(const Surface& surface, double relative_tolerance, Soup& soup)
{
  M3::Default_mesh_complex_3<K>::type c3t3;
  if(!CGAL::meccano_mesh_3(surface, c3t3, M3::parameters::relative_tolerance(relative_tolerance)).success()) return false;
  M3::c3t3_to_tetrahedron_soup(c3t3, soup);
  return true;
}


} // namespace

int main(int argc, char** argv)
{
#ifdef CGAL_LINKED_WITH_TBB
  const tbb::global_control one_thread(tbb::global_control::max_allowed_parallelism, 1);
#endif
  int runs = 3;
  double relative_tolerance = M3::defaults::relative_tolerance;
  std::string csv_file;
  std::vector<std::string> inputs;
  for(int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if(a == "--runs" && i + 1 < argc) runs = std::max(1, std::atoi(argv[++i]));
    else if(a == "--relative-tolerance" && i + 1 < argc) relative_tolerance = std::atof(argv[++i]);
    else if(a == "--csv" && i + 1 < argc) csv_file = argv[++i];
    else if(!a.empty() && a[0] != '-') inputs.push_back(a);
    else {
      std::cerr << "usage: compare_meshers [--runs N] [--relative-tolerance R] [--csv OUT.csv] INPUT...\n";
      return 2;
    }
  }
  if(!(relative_tolerance > 0)) {
    std::cerr << "--relative-tolerance must be positive\n";
    return 2;
  }
  std::ofstream csv;
  if(!csv_file.empty()) {
    csv.open(csv_file);
    csv << "input,system,options,valid,tetrahedra,vertices,boundary_triangles,seconds,peak_mib,min_q,mean_q,"
           "below_0.1,below_0.2,below_0.3,min_dihedral,max_dihedral,hausdorff_relative\n";
  }
  std::printf("Median wall time of %d runs on one thread; peak resident memory of the run's process; mean ratio q; "
              "Hausdorff distance relative to the bounding-box diagonal. Meccano_3 relative tolerance %g.\n\n",
              runs, relative_tolerance);
  std::printf("| input | system | options | tetrahedra | vertices | boundary triangles | time s | peak MiB |"
              " min q | mean q | q<0.1 | q<0.2 | q<0.3 | min dihedral | max dihedral | Hausdorff |\n");
  std::printf("|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  for(const std::string& input : inputs) {
    Surface surface;
    if(!M3::diagnose_surface_file(input, surface).accepted()) {
      std::fprintf(stderr, "%s: refused by the input check\n", input.c_str());
      continue;
    }
    const CGAL::Bbox_3 box = CGAL::Polygon_mesh_processing::bbox(surface);
    const double diagonal = M3::internal::box_diagonal(box);
    auto row = [&](const char* system, const std::string& options, const Run& r) {
      const std::string name = std::filesystem::path(input).filename().string();
      if(!r.ok) std::printf("| %s | %s | `%s` | failed | | | | | | | | | | | | |\n", name.c_str(), system, options.c_str());
      else
        std::printf("| %s | %s | `%s` | %zu | %zu | %zu | %.2f | %.0f | %.3f | %.3f | %zu | %zu | %zu | %.1f | %.1f | %.5f |\n",
                    name.c_str(), system, options.c_str(), r.tetrahedra, r.vertices, r.boundary_triangles, r.seconds,
                    r.peak_mib, r.min_q, r.mean_q, r.below[0], r.below[1], r.below[2], r.min_dihedral, r.max_dihedral,
                    r.hausdorff);
      std::fflush(stdout);
      if(csv)
        // The options hold commas: quoted (they hold no quote).
        csv << name << ',' << system << ",\"" << options << "\"," << r.ok << ',' << r.tetrahedra << ',' << r.vertices << ','
            << r.boundary_triangles << ',' << r.seconds << ',' << r.peak_mib << ',' << r.min_q << ',' << r.mean_q << ','
            << r.below[0] << ',' << r.below[1] << ',' << r.below[2] << ',' << r.min_dihedral << ',' << r.max_dihedral
            << ',' << r.hausdorff << '\n';
    };
    const Run m = median_of(runs, [&](Soup& s) { return meccano(surface, relative_tolerance, s); }, surface, diagonal);
    char options[128];
    std::snprintf(options, sizeof options, "relative_tolerance(%g)", relative_tolerance);
    row("Meccano_3", options, m);
    if(!m.ok) continue; // nothing to match the others to
    std::snprintf(options, sizeof options, "pq1.414a%.3gQ", m.mean_volume);
    const std::string quality_switches = options;
    row("TetGen", quality_switches, median_of(runs, [&](Soup& s) { return meccano_benchmark::tetgen_mesh(surface, quality_switches, s); }, surface, diagonal));
    std::snprintf(options, sizeof options, "pYq1.414a%.3gQ", m.mean_volume);
    const std::string surface_switches = options;
    row("TetGen", surface_switches, median_of(runs, [&](Soup& s) { return meccano_benchmark::tetgen_mesh(surface, surface_switches, s); }, surface, diagonal));
    const double distance = relative_tolerance * diagonal;
    for(bool optimize : {false, true}) {
      std::snprintf(options, sizeof options, "size %.3g, distance %.3g%s", m.mean_edge, distance,
                    optimize ? ", odt+perturb+exude" : "");
      row("Mesh_3", options,
          median_of(runs, [&](Soup& s) { return meccano_benchmark::mesh_3_mesh<K>(surface, m.mean_edge, distance, optimize, s); }, surface, diagonal));
    }
  }
  return 0;
}
