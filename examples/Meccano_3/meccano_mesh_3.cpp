// Copyright (c) 2026 The Meccano_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// meccano_mesh_3: the command-line front end of the package.
//   meccano_mesh_3 INPUT [-o OUT.mesh] [--vtu OUT.vtu] [--parametrization OUT_CUBE.mesh]
//                  [--tolerance ABS | --relative-tolerance REL] [--stats OUT.json]
//                  [--threads N] [--quiet] [--check]
// Exit status: 0 success, 2 usage error, 3 unreadable input, 4 input refused, 5 meshing failed.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Meccano_3/surface_diagnosis.h>
#include <CGAL/Surface_mesh.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/global_control.h>
#endif

#include <cstdlib>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Surface = CGAL::Surface_mesh<K::Point_3>;
namespace M3 = CGAL::Meccano_3;

struct Options
{
  std::string input, mesh_file, vtu_file, parametrization_file, stats_file;
  std::optional<double> tolerance, relative_tolerance;
  int threads = 0;
  bool quiet = false, check = false;
};

const char* usage =
  "usage: meccano_mesh_3 INPUT [-o OUT.mesh] [--vtu OUT.vtu] [--parametrization OUT_CUBE.mesh]\n"
  "                      [--tolerance ABS | --relative-tolerance REL] [--stats OUT.json]\n"
  "                      [--threads N] [--quiet] [--check]\n"
  "  INPUT                  closed genus-zero surface (OFF, OBJ, STL, PLY, ...)\n"
  "  -o OUT.mesh            the tetrahedral mesh (Medit), boundary triangles referenced by cube face id\n"
  "  --vtu OUT.vtu          the mesh for ParaView, with per-cell quality and per-vertex cube point\n"
  "  --parametrization F    the same tetrahedra with every vertex at its point of the unit cube\n"
  "  --tolerance ABS        surface approximation tolerance, in the input's units\n"
  "  --relative-tolerance R tolerance as a fraction of the bounding-box diagonal\n"
  "  --stats OUT.json       figures of every stage\n"
  "  --threads N            number of threads (default: all cores)\n"
  "  --quiet                no progress lines\n"
  "  --check                only check the input and print the report\n";

// Returns the parsed options, or an error message for a usage error.
std::optional<Options> parse(int argc, char** argv, std::string& error)
{
  Options o;
  auto value = [&](int& i) -> const char* {
    if(i + 1 >= argc) {
      error = std::string(argv[i]) + " needs a value";
      return nullptr;
    }
    return argv[++i];
  };
  auto positive = [&](const char* text, const char* name) -> std::optional<double> {
    char* end = nullptr;
    const double x = std::strtod(text, &end);
    if(end == text || *end != '\0' || !(x > 0) || !std::isfinite(x)) {
      error = std::string(name) + " must be a positive number, not '" + text + "'";
      return std::nullopt;
    }
    return x;
  };
  for(int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const char* v = nullptr;
    if(a == "-h" || a == "--help") {
      error.clear();
      return std::nullopt;
    } else if(a == "--check") o.check = true;
    else if(a == "--quiet") o.quiet = true;
    else if(a == "-o" || a == "--vtu" || a == "--parametrization" || a == "--stats") {
      if(!(v = value(i))) return std::nullopt;
      (a == "-o" ? o.mesh_file : a == "--vtu" ? o.vtu_file : a == "--stats" ? o.stats_file
                                                                             : o.parametrization_file) = v;
    } else if(a == "--tolerance" || a == "--relative-tolerance") {
      if(!(v = value(i))) return std::nullopt;
      auto x = positive(v, a.c_str());
      if(!x) return std::nullopt;
      (a == "--tolerance" ? o.tolerance : o.relative_tolerance) = *x;
    } else if(a == "--threads") {
      if(!(v = value(i))) return std::nullopt;
      auto x = positive(v, "--threads");
      if(!x || *x != std::floor(*x)) {
        error = "--threads must be a positive whole number";
        return std::nullopt;
      }
      o.threads = static_cast<int>(*x);
    } else if(!a.empty() && a[0] == '-') {
      error = "unknown option " + a;
      return std::nullopt;
    } else if(o.input.empty()) o.input = a;
    else {
      error = "more than one input: '" + o.input + "' and '" + a + "'";
      return std::nullopt;
    }
  }
  if(o.input.empty()) error = "no input file";
  else if(o.tolerance && o.relative_tolerance) error = "--tolerance and --relative-tolerance exclude each other";
  if(!error.empty()) return std::nullopt;
  return o;
}

void print_diagnosis(std::ostream& out, const std::string& input, const M3::Surface_diagnosis& d)
{
  out << "input: " << input << "\n";
  if(d.status != M3::Error_code::UNREADABLE_INPUT) {
    out << "  read: " << d.input_points << " points, " << d.input_polygons << " polygons\n"
        << "  surface: " << d.vertices << " vertices, " << d.edges << " edges, " << d.faces << " triangles\n"
        << "  border edges: " << d.border_edges << ", non-manifold edges: " << d.non_manifold_edges
        << ", non-manifold vertices: " << d.non_manifold_vertices << "\n"
        << "  components: " << d.components << ", genus: "
        << (d.genus >= 0 ? std::to_string(d.genus) : std::string("not computed")) << "\n"
        << "  degenerate faces: " << d.degenerate_faces << ", self-intersecting pairs: "
        << (d.self_intersections_checked ? std::to_string(d.self_intersecting_pairs) : std::string("not checked"))
        << "\n";
  }
  for(const std::string& n : d.notes) out << "  note: " << n << "\n";
  out << d.message << "\n";
}

} // namespace

int main(int argc, char** argv)
{
  std::string error;
  const std::optional<Options> options = parse(argc, argv, error);
  if(!options) {
    if(error.empty()) {
      std::cout << usage;
      return 0;
    }
    std::cerr << "meccano_mesh_3: " << error << "\n" << usage;
    return 2;
  }
  const Options& o = *options;
#ifdef CGAL_LINKED_WITH_TBB
  std::unique_ptr<tbb::global_control> threads;
  if(o.threads > 0)
    threads = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, o.threads);
#endif

  Surface surface;
  const M3::Surface_diagnosis diagnosis = M3::diagnose_surface_file(o.input, surface);
  if(!diagnosis.accepted()) {
    print_diagnosis(std::cerr, o.input, diagnosis);
    return M3::exit_status(diagnosis.status);
  }
  if(o.check) {
    print_diagnosis(std::cout, o.input, diagnosis);
    return 0;
  }
  std::cerr << "meccano_mesh_3: meshing is not available in this build yet; use --check\n";
  return M3::exit_status(M3::Error_code::OUTPUT_FAILED);
}
