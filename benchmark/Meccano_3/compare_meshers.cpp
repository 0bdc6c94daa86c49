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

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Meccano_3/Tetrahedron_soup.h>
#include <CGAL/Meccano_3/mesh_quality.h>
#include <CGAL/Meccano_3/surface_diagnosis.h>
#include <CGAL/Mesh_criteria_3.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polyhedral_mesh_domain_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/make_mesh_3.h>
#include <CGAL/meccano_mesh_3.h>

#include <tetgen.h>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <iostream>
#include <string>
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
  double volume = 0, edges = 0;
  for(const auto& t : soup.tetrahedra) {
    const Point &a = soup.points[t[0]], &b = soup.points[t[1]], &c = soup.points[t[2]], &d = soup.points[t[3]];
    volume += CGAL::to_double(CGAL::volume(a, b, c, d));
    for(int i = 0; i < 4; ++i)
      for(int j = i + 1; j < 4; ++j) edges += std::sqrt(CGAL::to_double(CGAL::squared_distance(soup.points[t[i]], soup.points[t[j]])));
  }
  run.mean_volume = volume / std::max<std::size_t>(1, soup.tetrahedra.size());
  run.mean_edge = edges / std::max<std::size_t>(1, 6 * soup.tetrahedra.size());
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

bool tetgen(const Surface& surface, const std::string& switches, Soup& soup)
{
  tetgenio in, out;
  in.firstnumber = 0;
  in.numberofpoints = static_cast<int>(surface.number_of_vertices());
  in.pointlist = new REAL[3 * in.numberofpoints];
  for(auto v : vertices(surface))
    for(int k = 0; k < 3; ++k) in.pointlist[3 * std::size_t(v) + k] = surface.point(v)[k];
  in.numberoffacets = static_cast<int>(surface.number_of_faces());
  in.facetlist = new tetgenio::facet[in.numberoffacets];
  in.facetmarkerlist = nullptr;
  for(auto f : faces(surface)) {
    tetgenio::facet& facet = in.facetlist[std::size_t(f)];
    tetgenio::init(&facet);
    facet.numberofpolygons = 1;
    facet.polygonlist = new tetgenio::polygon[1];
    tetgenio::polygon& polygon = facet.polygonlist[0];
    tetgenio::init(&polygon);
    polygon.numberofvertices = 3;
    polygon.vertexlist = new int[3];
    int i = 0;
    for(auto v : vertices_around_face(halfedge(f, surface), surface)) polygon.vertexlist[i++] = int(v);
  }
  std::vector<char> s(switches.begin(), switches.end());
  s.push_back('\0');
  try {
    tetrahedralize(s.data(), &in, &out);
  } catch(...) {
    return false;
  }
  for(int i = 0; i < out.numberofpoints; ++i)
    soup.points.emplace_back(out.pointlist[3 * i], out.pointlist[3 * i + 1], out.pointlist[3 * i + 2]);
  for(int t = 0; t < out.numberoftetrahedra; ++t) {
    const int* c = out.tetrahedronlist + t * out.numberofcorners;
    soup.tetrahedra.push_back({std::uint32_t(c[0]), std::uint32_t(c[1]), std::uint32_t(c[2]), std::uint32_t(c[3])});
  }
  soup.boundary_triangles = M3::boundary_faces(soup.tetrahedra);
  return !soup.tetrahedra.empty();
}

bool mesh_3(const Surface& surface, double edge, double distance, bool optimize, Soup& soup)
{
  // Mesh_3's own domain of a polyhedral surface, with its default patch ids.
  struct Types
  {
    using Mesh_domain = CGAL::Polyhedral_mesh_domain_3<Surface, K>;
    using Triangulation = CGAL::Mesh_triangulation_3<Mesh_domain>::type;
    using type = CGAL::Mesh_complex_3_in_triangulation_3<Triangulation>;
  };
  using Criteria = CGAL::Mesh_criteria_3<Types::Triangulation>;
  Types::Mesh_domain domain(surface);
  namespace P = CGAL::parameters;
  const Criteria criteria(P::facet_angle = 25, P::facet_size = edge, P::facet_distance = distance,
                          P::cell_radius_edge_ratio = 3, P::cell_size = edge);
  const Types::type c3t3 = optimize ? CGAL::make_mesh_3<Types::type>(domain, criteria, P::odt(), P::perturb(), P::exude())
                                    : CGAL::make_mesh_3<Types::type>(domain, criteria, P::no_perturb(), P::no_exude());
  M3::c3t3_to_tetrahedron_soup(c3t3, soup);
  return !soup.tetrahedra.empty();
}

std::string base_name(const std::string& path) { return path.substr(path.find_last_of('/') + 1); }

} // namespace

int main(int argc, char** argv)
{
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
  std::printf("Median wall time of %d runs; peak resident memory of the run's process; mean ratio q; "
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
    const double diagonal = std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                                      CGAL::square(box.zmax() - box.zmin()));
    auto row = [&](const char* system, const std::string& options, const Run& r) {
      const std::string name = base_name(input);
      if(!r.ok) std::printf("| %s | %s | `%s` | failed | | | | | | | | | | | | |\n", name.c_str(), system, options.c_str());
      else
        std::printf("| %s | %s | `%s` | %zu | %zu | %zu | %.2f | %.0f | %.3f | %.3f | %zu | %zu | %zu | %.1f | %.1f | %.5f |\n",
                    name.c_str(), system, options.c_str(), r.tetrahedra, r.vertices, r.boundary_triangles, r.seconds,
                    r.peak_mib, r.min_q, r.mean_q, r.below[0], r.below[1], r.below[2], r.min_dihedral, r.max_dihedral,
                    r.hausdorff);
      std::fflush(stdout);
      if(csv)
        csv << name << ',' << system << ',' << options << ',' << r.ok << ',' << r.tetrahedra << ',' << r.vertices << ','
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
    row("TetGen", quality_switches, median_of(runs, [&](Soup& s) { return tetgen(surface, quality_switches, s); }, surface, diagonal));
    std::snprintf(options, sizeof options, "pYq1.414a%.3gQ", m.mean_volume);
    const std::string surface_switches = options;
    row("TetGen", surface_switches, median_of(runs, [&](Soup& s) { return tetgen(surface, surface_switches, s); }, surface, diagonal));
    const double distance = relative_tolerance * diagonal;
    for(bool optimize : {false, true}) {
      std::snprintf(options, sizeof options, "size %.3g, distance %.3g%s", m.mean_edge, distance,
                    optimize ? ", odt+perturb+exude" : "");
      row("Mesh_3", options,
          median_of(runs, [&](Soup& s) { return mesh_3(surface, m.mean_edge, distance, optimize, s); }, surface, diagonal));
    }
  }
  return 0;
}
