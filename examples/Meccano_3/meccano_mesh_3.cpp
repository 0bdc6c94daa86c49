// Copyright (c) 2026 The Meccano_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// meccano_mesh_3: the command-line front end of the package (its options: `usage` below).
// Exit status: 0 success, 2 usage error, 3 unreadable input, 4 input refused, 5 meshing failed (or an
// output could not be written), 128 + the signal when SIGINT, SIGTERM or SIGHUP stopped it.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Meccano_3/IO/Output_files.h>
#include <CGAL/Meccano_3/IO/csv.h>
#include <CGAL/Meccano_3/IO/gmsh.h>
#include <CGAL/Meccano_3/IO/medit.h>
#include <CGAL/Meccano_3/IO/partition_files.h>
#include <CGAL/Meccano_3/IO/tetgen.h>
#include <CGAL/Meccano_3/IO/vtu.h>
#include <CGAL/Meccano_3/surface_diagnosis.h>
#include <CGAL/Meccano_3/surface_locations.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/meccano_mesh_3.h>

#include "report.h"

#include <boost/unordered_map.hpp>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/global_control.h>
#endif
#if defined(__linux__) && defined(__GLIBC__)
#include <unistd.h>
#endif

#include <algorithm>
#include <array>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <signal.h>

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Surface = CGAL::Surface_mesh<K::Point_3>;
namespace M3 = CGAL::Meccano_3;

struct Options
{
  std::string input, mesh_file, vtu_file, msh_file, tetgen_prefix, parameterization_file, correspondence_file,
    stats_file, patches_file, flattened_file;
  std::optional<double> tolerance, relative_tolerance, size, max_memory_gib, max_work, retry_tolerance_factor;
  std::optional<int> max_level, max_sweeps, sliding_sweeps, repair_rounds, tolerance_retries, quality_rounds;
  std::optional<std::array<int, 3>> cubes;
  int threads = 0;
  bool quiet = false, check = false, no_sliding = false, hausdorff = false;
};

// A default as the library's constant reads (0.001, not 0.001000).
std::string number_text(double x)
{
  std::ostringstream text;
  text << x;
  return text.str();
}

// The options' defaults are the library's.
const std::string usage = std::string() +
  "usage: meccano_mesh_3 INPUT [-o OUT.mesh] [--vtu OUT.vtu] [--msh OUT.msh] [--tetgen PREFIX]\n"
  "                      [--parameterization OUT_CUBE.mesh] [--correspondence OUT.csv]\n"
  "                      [--tolerance ABS | --relative-tolerance REL] [--size H] [--stats OUT.json]\n"
  "                      [--patches OUT.ply] [--flattened OUT.off] [--max-level L] [--max-sweeps S]\n"
  "                      [--repair-rounds R] [--tolerance-retries T] [--retry-tolerance-factor F]\n"
  "                      [--quality-rounds Q] [--max-work W] [--no-sliding] [--cubes N0,N1,N2]\n"
  "                      [--max-memory GIB] [--threads N] [--hausdorff] [--quiet] [--check]\n"
  "  INPUT                  closed genus-zero surface (OFF, OBJ, STL, PLY, ...)\n"
  "  -o OUT.mesh            the tetrahedral mesh (Medit), boundary triangles referenced by cube face id\n"
  "  --vtu OUT.vtu          the mesh for ParaView, with per-cell quality and per-vertex cube point\n"
  "  --msh OUT.msh          the mesh for Gmsh and finite element codes (MSH 4.1): physical volume 1\n"
  "                         \"solid\", physical surfaces 1 to 6 the cube faces\n"
  "  --tetgen PREFIX        the mesh as TetGen's PREFIX.node, PREFIX.ele and PREFIX.face (face marker =\n"
  "                         cube face id)\n"
  "  --parameterization F   the same tetrahedra with every vertex at its point of the unit cube\n"
  "  --correspondence F     for each boundary vertex, the input triangle it lies on and its barycentric\n"
  "                         coordinates there (CSV: vertex,triangle,v0,v1,v2,b0,b1,b2, all from 0)\n"
  "  --tolerance ABS        surface approximation tolerance, in the input's units\n"
  "  --relative-tolerance R tolerance as a fraction of the bounding-box diagonal (default " +
  number_text(M3::defaults::relative_tolerance) + ")\n"
  "  --size H               no edge longer than H in the solid, in the input's units (besides the tolerance)\n"
  "  --stats OUT.json       figures of every stage\n"
  "  --patches OUT.ply      the surface partitioned into six patches (face property patch = cube face id)\n"
  "  --flattened OUT.off    the partitioned surface with every vertex at its point on the unit cube\n"
  "  --max-level L          deepest bisection level of the cube mesh (default " + std::to_string(M3::defaults::max_level) + ")\n"
  "  --max-sweeps S         sweeps of each untangling and smoothing run (default " + std::to_string(M3::defaults::max_sweeps) + ")\n"
  "  --sliding-sweeps S     sweeps over every vertex with the boundary sliding (default " + std::to_string(M3::defaults::sliding_sweeps) + ")\n"
  "  --repair-rounds R      rounds of bisecting the tetrahedra left inverted (default " + std::to_string(M3::defaults::repair_rounds) + ")\n"
  "  --tolerance-retries T  when every meccano leaves tetrahedra inverted, tries those again with the\n"
  "                         tolerance times F, up to T times (0 to 10, default " + std::to_string(M3::defaults::tolerance_retries) + ")\n"
  "  --retry-tolerance-factor F\n"
  "                         F above: between 0 and 1 (default " + number_text(M3::defaults::retry_tolerance_factor) + ")\n"
  "  --quality-rounds Q     rounds of bisecting the worst tetrahedra of a valid mesh whose minimum mean\n"
  "                         ratio is below " + number_text(M3::defaults::retry_quality) + ", while it rises (default " +
    std::to_string(M3::defaults::quality_refinement_rounds) + ")\n"
  "  --max-work W           the optimizer's vertex visits, repairs included, at most W per vertex of the\n"
  "                         first mesh optimized (default " + number_text(M3::defaults::max_work) + ")\n"
  "  --no-sliding           keep the boundary vertices where the face maps put them\n"
  "  --cubes N0,N1,N2       the meccano as a box of N0 x N1 x N2 cubes along the solid's axes, each in [1, 64],\n"
  "                         4096 cubes at most\n"
  "                         (default: the cube, or a box for a solid at least " + number_text(M3::defaults::box_elongation) + " times longer than thick)\n"
  "  --max-memory GIB       stop before the mesh would need more memory than this many GiB (default: three\n"
  "                         quarters of the machine's memory)\n"
  "  --threads N            number of threads (default: all cores)\n"
  "  --hausdorff            measure the two-sided Hausdorff distance between the mesh boundary and the\n"
  "                         input (the tolerance holds by construction: the distance is below it)\n"
  "  --quiet                no progress lines\n"
  "  --check                only check the input and print the report\n";

// Returns the parsed options, or an error message for a usage error.
std::optional<Options> parse(int argc, char** argv, std::string& error)
{
  Options o;
  // The next argument, unless it is missing, empty or an option (`-o --quiet` names no file).
  auto value = [&](int& i) -> const char* {
    const char* next = i + 1 < argc ? argv[i + 1] : nullptr;
    if(!next || next[0] == '\0' || (next[0] == '-' && next[1] == '-')) {
      error = std::string(argv[i]) + " needs a value" + (next ? std::string(", not '") + next + "'" : std::string());
      return nullptr;
    }
    return argv[++i];
  };
  auto number = [&](const char* text, const std::string& name, bool zero_allowed) -> std::optional<double> {
    char* end = nullptr;
    const double x = std::strtod(text, &end);
    if(end == text || *end != '\0' || !(zero_allowed ? x >= 0 : x > 0) || !std::isfinite(x)) {
      error = name + " must be a " + (zero_allowed ? "non-negative" : "positive") + " number, not '" + text + "'";
      return std::nullopt;
    }
    return x;
  };
  for(int i = 1; i < argc; ++i) {
    // --parametrization: the option's former spelling.
    const std::string a = std::string(argv[i]) == "--parametrization" ? "--parameterization" : argv[i];
    const char* v = nullptr;
    if(a == "-h" || a == "--help") {
      error.clear();
      return std::nullopt;
    } else if(a == "--check") o.check = true;
    else if(a == "--hausdorff") o.hausdorff = true;
    else if(a == "--quiet") o.quiet = true;
    else if(a == "--no-sliding") o.no_sliding = true;
    else if(a == "-o" || a == "--vtu" || a == "--msh" || a == "--tetgen" || a == "--parameterization" ||
            a == "--correspondence" || a == "--stats" || a == "--patches" || a == "--flattened") {
      if(!(v = value(i))) return std::nullopt;
      (a == "-o"                ? o.mesh_file
       : a == "--vtu"           ? o.vtu_file
       : a == "--msh"           ? o.msh_file
       : a == "--tetgen"        ? o.tetgen_prefix
       : a == "--correspondence" ? o.correspondence_file
       : a == "--stats"         ? o.stats_file
       : a == "--patches"       ? o.patches_file
       : a == "--flattened"     ? o.flattened_file
                                : o.parameterization_file) = v;
    } else if(a == "--tolerance" || a == "--relative-tolerance" || a == "--size" || a == "--max-memory" ||
               a == "--max-work" || a == "--retry-tolerance-factor") {
      if(!(v = value(i))) return std::nullopt;
      auto x = number(v, a, a == "--max-work");
      if(!x) return std::nullopt;
      if(a == "--retry-tolerance-factor" && *x >= 1) {
        error = a + " must be below 1, not '" + v + "'";
        return std::nullopt;
      }
      (a == "--tolerance"    ? o.tolerance
       : a == "--max-memory" ? o.max_memory_gib
       : a == "--max-work"   ? o.max_work
       : a == "--size"       ? o.size
       : a == "--retry-tolerance-factor" ? o.retry_tolerance_factor
                             : o.relative_tolerance) = *x;
    } else if(a == "--threads" || a == "--max-level" || a == "--max-sweeps" || a == "--sliding-sweeps" ||
              a == "--repair-rounds" || a == "--tolerance-retries" || a == "--quality-rounds") {
      if(!(v = value(i))) return std::nullopt;
      char* end = nullptr;
      const long x = std::strtol(v, &end, 10);
      const bool zero_allowed =
        a == "--repair-rounds" || a == "--sliding-sweeps" || a == "--tolerance-retries" || a == "--quality-rounds";
      const long highest = a == "--tolerance-retries" ? 10 : 100000;
      if(end == v || *end != '\0' || x < (zero_allowed ? 0 : 1) || x > highest) {
        error = a + " must be a whole number from " + (zero_allowed ? "0" : "1") + " to " + std::to_string(highest) +
                ", not '" + v + "'";
        return std::nullopt;
      }
      (a == "--threads"      ? o.threads
       : a == "--max-level"  ? o.max_level.emplace()
       : a == "--max-sweeps" ? o.max_sweeps.emplace()
       : a == "--sliding-sweeps" ? o.sliding_sweeps.emplace()
       : a == "--tolerance-retries" ? o.tolerance_retries.emplace()
       : a == "--quality-rounds" ? o.quality_rounds.emplace()
                             : o.repair_rounds.emplace()) = static_cast<int>(x);
    } else if(a == "--cubes") {
      if(!(v = value(i))) return std::nullopt;
      std::array<int, 3> n{};
      int used = 0;
      if(std::sscanf(v, "%d,%d,%d%n", &n[0], &n[1], &n[2], &used) != 3 || v[used] != '\0' ||
         std::min({n[0], n[1], n[2]}) < 1 || std::max({n[0], n[1], n[2]}) > 64 || n[0] * n[1] * n[2] > 4096) {
        error = std::string("--cubes must be three whole numbers from 1 to 64 separated by commas, 4096 cubes at most, "
                            "not '") + v + "'";
        return std::nullopt;
      }
      o.cubes = n;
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

// Refuses outputs that name the input or one another (the same file by device and inode when it
// exists, else the same path): one would overwrite the other. Devices such as /dev/null may repeat.
bool distinct_paths(const Options& o, std::string& error)
{
  namespace fs = std::filesystem;
  std::vector<std::pair<std::string, std::string>> outputs = {
    {"-o", o.mesh_file},           {"--vtu", o.vtu_file},         {"--msh", o.msh_file},
    {"--parameterization", o.parameterization_file},                {"--correspondence", o.correspondence_file},
    {"--stats", o.stats_file},
    {"--patches", o.patches_file}, {"--flattened", o.flattened_file}};
  if(!o.tetgen_prefix.empty())
    for(const char* extension : {".node", ".ele", ".face"}) outputs.emplace_back("--tetgen", o.tetgen_prefix + extension);
  auto same = [](const std::string& a, const std::string& b) {
    std::error_code ec;
    if(fs::exists(a, ec) && fs::exists(b, ec)) return fs::equivalent(a, b, ec);
    return fs::weakly_canonical(a, ec) == fs::weakly_canonical(b, ec);
  };
  auto device = [](const std::string& a) {
    std::error_code ec;
    return fs::exists(a, ec) && !fs::is_regular_file(a, ec);
  };
  for(std::size_t k = 0; k < outputs.size(); ++k) {
    const auto& [name, path] = outputs[k];
    if(path.empty()) continue;
    if(same(path, o.input)) {
      error = name + " '" + path + "' is the input file: it would be overwritten";
      return false;
    }
    for(std::size_t j = 0; j < k; ++j)
      if(!outputs[j].second.empty() && !device(path) && same(path, outputs[j].second)) {
        error = outputs[j].first + " and " + name + " name the same file '" + path + "'";
        return false;
      }
  }
  return true;
}

// SIGINT, SIGTERM and SIGHUP stop the run at the next safe point: the library asks whether to stop,
// the program removes its temporary files and leaves every existing file as it was.
volatile std::sig_atomic_t stop_signal = 0;
extern "C" void on_stop_signal(int s) { stop_signal = s; }
// Where the run is, for the line that says where it stopped.
std::string run_phase = "while reading the input";

void catch_stop_signals()
{
  struct sigaction action{};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  for(int s : {SIGINT, SIGTERM, SIGHUP}) sigaction(s, &action, nullptr);
}

int stopped_by_signal()
{
  const int s = stop_signal;
  std::fprintf(stderr, "meccano_mesh_3: stopped by %s %s; no file written\n",
               s == SIGINT ? "SIGINT" : s == SIGTERM ? "SIGTERM" : "SIGHUP", run_phase.c_str());
  return 128 + s;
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

// The first touch of new memory is a large share of a run on virtual machines (a third of the
// armadillo's refinement and output here). glibc is told, by tunables it reads at start-up, to ask
// for transparent huge pages (512 times fewer faults where the kernel gives them only on request),
// and to keep the memory freed by one stage for the next ones instead of giving it back to the
// kernel (large blocks from the heap, never trimmed). The program starts itself again with them,
// unless the caller has set tunables of their own. The mesh is the same bit for bit.
void restart_with_malloc_tunables(char** argv)
{
#if defined(__linux__) && defined(__GLIBC__)
  if(std::getenv("GLIBC_TUNABLES")) return;
  if(setenv("GLIBC_TUNABLES", "glibc.malloc.hugetlb=1:glibc.malloc.mmap_max=0:glibc.malloc.trim_threshold=68719476736", 1) != 0)
    return;
  execv("/proc/self/exe", argv);
  unsetenv("GLIBC_TUNABLES"); // execv failed: go on as started
#else
  (void)argv;
#endif
}

// "the cube" or "a box of 5 x 1 x 1 cubes", and which of the meccanos tried it was.
std::string meccano_name(const M3::Meccano_result& r)
{
  const auto& n = r.placement.cubes;
  std::string name = n[0] == 1 && n[1] == 1 && n[2] == 1
                       ? "the cube"
                       : "a box of " + std::to_string(n[0]) + " x " + std::to_string(n[1]) + " x " + std::to_string(n[2]) + " cubes";
  if(r.partition.by_normals) name += ", its patches the solid's faces";
  if(r.attempts.size() > 1) {
    const double scale = r.attempts[r.kept_attempt].tolerance_scale;
    name += " (number " + std::to_string(r.kept_attempt + 1) + " of the " + std::to_string(r.attempts.size()) +
            " meccanos tried" + (scale < 1 ? ", at " + number_text(scale) + " of the tolerance asked for" : "") + ")";
  }
  return name;
}

// The program, without the restart and the last resort of main().
int run(int argc, char** argv)
{
  catch_stop_signals();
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
  if(!distinct_paths(o, error)) {
    std::cerr << "meccano_mesh_3: " << error << "\n";
    return 2;
  }
#ifdef CGAL_LINKED_WITH_TBB
  std::unique_ptr<tbb::global_control> threads;
  if(o.threads > 0)
    threads = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, o.threads);
#endif

  const auto start = std::chrono::steady_clock::now();
  auto seconds_since = [](std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
  };
  Surface surface;
  const M3::Surface_diagnosis diagnosis = M3::diagnose_surface_file(o.input, surface);
  const double check_seconds = seconds_since(start);
  if(stop_signal) return stopped_by_signal();
  if(!diagnosis.accepted()) {
    print_diagnosis(std::cerr, o.input, diagnosis);
    return M3::exit_status(diagnosis.status);
  }
  if(o.check) {
    print_diagnosis(std::cout, o.input, diagnosis);
    return 0;
  }

  // Meshing, with a progress line per stage.
  using C3T3 = M3::Default_mesh_complex_3<K>::type;
  C3T3 c3t3;
  boost::unordered_map<C3T3::Vertex_handle, K::Point_3> cube_of;
  M3::Cube_surface_map<K> map;
  run_phase = "while meshing";
  auto progress = [&](M3::Meccano_stage stage, const M3::Meccano_result& r) {
    run_phase = std::string("while meshing (after the ") + M3::stage_name(stage) + ")";
    if(!o.quiet) std::fprintf(stderr, "  %-17s %7.3f s\n", M3::stage_name(stage), r.seconds_of(stage));
  };
  auto np = M3::parameters::parameterization_map(boost::make_assoc_property_map(cube_of))
              .surface_map_output(&map)
              .visitor(progress)
              .relative_tolerance(o.relative_tolerance.value_or(M3::defaults::relative_tolerance))
              .tolerance(o.tolerance ? *o.tolerance : 0.)
              .max_level(o.max_level.value_or(M3::defaults::max_level))
              .max_sweeps(o.max_sweeps.value_or(M3::defaults::max_sweeps))
              .sliding_sweeps(o.sliding_sweeps.value_or(M3::defaults::sliding_sweeps))
              .repair_rounds(o.repair_rounds.value_or(M3::defaults::repair_rounds))
              .tolerance_retries(o.tolerance_retries.value_or(M3::defaults::tolerance_retries))
              .retry_tolerance_factor(o.retry_tolerance_factor.value_or(M3::defaults::retry_tolerance_factor))
              .quality_refinement_rounds(o.quality_rounds.value_or(M3::defaults::quality_refinement_rounds))
              .max_work(o.max_work.value_or(M3::defaults::max_work))
              .cell_size(o.size.value_or(std::numeric_limits<double>::infinity()))
              .boundary_sliding(!o.no_sliding)
              .stop_requested([] { return stop_signal != 0; })
              .input_diagnosis(diagnosis) // checked above: not again
              .max_memory(o.max_memory_gib ? *o.max_memory_gib * double(1u << 30)
                                           : M3::defaults::memory_fraction * M3::internal::usable_memory());
  if(!o.quiet) std::fprintf(stderr, "meccano_mesh_3 %s\n  %-17s %7.3f s\n", o.input.c_str(), "read and check", check_seconds);
  const M3::Meccano_result result =
    o.cubes ? CGAL::meccano_mesh_3(surface, c3t3, np.meccano_cubes(*o.cubes)) : CGAL::meccano_mesh_3(surface, c3t3, np);
  if(stop_signal) return stopped_by_signal();
  M3::IO::Output_files files;
  auto write_stats = [&](std::ostream& out, const double* hausdorff) {
    M3::IO::Json_writer json(out);
    json.begin_object().value("input", o.input).value("read_and_check_seconds", check_seconds);
    M3::IO::write_json(json, "result", result);
    if(hausdorff)
      json.value("hausdorff_distance", *hausdorff).value("hausdorff_relative", *hausdorff / result.bounding_box_diagonal);
    json.end_object();
    return bool(out);
  };
  if(!result.success()) {
    std::cerr << "meccano_mesh_3: " << error_name(result.status) << ": " << result.message << "\n";
    // The report of a failed run, with every figure reached, so that it can be looked at; the
    // mesh files are not written.
    if(!o.stats_file.empty() &&
       !(files.write(o.stats_file, [&](std::ostream& out) { return write_stats(out, nullptr); }) && files.commit()))
      std::cerr << "meccano_mesh_3: output_failed: " << files.error() << "\n";
    return M3::exit_status(result.status);
  }

  // The mesh as a soup (the C3T3's order), its parameterization, and the distance to the input if asked.
  const auto write_start = std::chrono::steady_clock::now();
  M3::Tetrahedron_soup<K::Point_3> soup, cube;
  boost::unordered_map<C3T3::Vertex_handle, std::uint32_t> index;
  M3::c3t3_to_tetrahedron_soup(c3t3, soup, &index);
  cube = soup;
  for(const auto& [v, i] : index) cube.points[i] = cube_of.at(v);
  std::optional<double> hausdorff;
  double measure_seconds = 0;
  if(o.hausdorff) {
    run_phase = "while measuring the distance to the input";
    const auto measure_start = std::chrono::steady_clock::now();
    hausdorff = M3::two_sided_Hausdorff_distance(soup.points, soup.boundary_triangles, surface, 20000);
    measure_seconds = seconds_since(measure_start);
  }
  std::vector<M3::Surface_location> locations;
  if(!o.vtu_file.empty() || !o.correspondence_file.empty()) locations = M3::boundary_locations(soup, surface);

  // Every file is written to a temporary first; the targets are replaced together, or none is.
  run_phase = "while writing the files";
  bool written = true;
  auto write = [&](const std::string& file, auto&& writer) {
    if(!file.empty() && written && !stop_signal) written = files.write(file, writer);
  };
  write(o.mesh_file, [&](std::ostream& out) { return M3::IO::write_medit(out, soup); });
  write(o.msh_file, [&](std::ostream& out) { return M3::IO::write_gmsh(out, soup); });
  if(!o.tetgen_prefix.empty()) {
    write(o.tetgen_prefix + ".node", [&](std::ostream& out) { return M3::IO::write_tetgen_node(out, soup); });
    write(o.tetgen_prefix + ".ele", [&](std::ostream& out) { return M3::IO::write_tetgen_ele(out, soup); });
    write(o.tetgen_prefix + ".face", [&](std::ostream& out) { return M3::IO::write_tetgen_face(out, soup); });
  }
  write(o.parameterization_file, [&](std::ostream& out) { return M3::IO::write_medit(out, cube); });
  write(o.correspondence_file, [&](std::ostream& out) { return M3::IO::write_surface_locations_csv(out, locations); });
  write(o.vtu_file, [&](std::ostream& out) {
    M3::IO::Vtu_data quality{"mean_ratio", 1, {}}, cube_point{"cube_point", 3, {}}, dihedral{"min_dihedral_angle", 1, {}};
    for(const auto& t : soup.tetrahedra) {
      const auto &a = soup.points[t[0]], &b = soup.points[t[1]], &c = soup.points[t[2]], &d = soup.points[t[3]];
      quality.values.push_back(M3::mean_ratio(a, b, c, d));
      const auto angles = M3::dihedral_angles(a, b, c, d);
      dihedral.values.push_back(*std::min_element(angles.begin(), angles.end()));
    }
    for(const auto& p : cube.points) cube_point.values.insert(cube_point.values.end(), {p.x(), p.y(), p.z()});
    // The boundary correspondence: -1 and zeros for the inner vertices.
    M3::IO::Vtu_data triangle{"input_triangle", 1, {}}, barycentric{"barycentric", 3, {}};
    for(const M3::Surface_location& l : locations) {
      const bool located = l.triangle != M3::Surface_location::none;
      triangle.values.push_back(located ? double(l.triangle) : -1.);
      barycentric.values.insert(barycentric.values.end(), l.barycentric.begin(), l.barycentric.end());
    }
    return M3::IO::write_vtu(out, soup, {quality, dihedral}, {cube_point, triangle, barycentric});
  });
  write(o.patches_file, [&](std::ostream& out) {
    return M3::IO::write_patches_ply(out, map.surface_points(), map.triangles(), map.patches());
  });
  write(o.flattened_file, [&](std::ostream& out) { return M3::IO::write_off(out, map.cube_points(), map.triangles()); });
  write(o.stats_file, [&](std::ostream& out) { return write_stats(out, hausdorff ? &*hausdorff : nullptr); });
  if(stop_signal) return stopped_by_signal();
  if(!(written && files.commit())) {
    std::cerr << "meccano_mesh_3: output_failed: " << files.error() << "; no file written\n";
    return M3::exit_status(M3::Error_code::OUTPUT_FAILED);
  }

  const double write_seconds = seconds_since(write_start) - measure_seconds;
  if(!o.quiet) {
    const M3::Mesh_quality& q = result.quality;
    char distance[200], distance_seconds[64] = "";
    if(hausdorff) {
      std::snprintf(distance, sizeof distance, "two-sided Hausdorff distance to the input %.4g (%.3g)", *hausdorff,
                    *hausdorff / result.bounding_box_diagonal);
      std::snprintf(distance_seconds, sizeof distance_seconds, "distance to the input %.2f, ", measure_seconds);
    }
    else
      std::snprintf(distance, sizeof distance,
                    "met by construction (parametric measure %.4g after the refinement, kept within the "
                    "tolerance by the sliding; it bounds the two-sided Hausdorff distance, which --hausdorff measures)",
                    result.refinement.max_error);
    std::printf(
      "%s: %zu tetrahedra, %zu vertices; %zu boundary triangles and %zu boundary vertices; %d bisection levels; "
      "meccano %s.\n"
      "Inverted tetrahedra: %zu after mapping the boundary, %zu after relocating the inner vertices, %zu after "
      "optimization (%d sweeps with the boundary fixed, %d sliding, %d repair rounds, %d quality rounds).\n"
      "Mean ratio: min %.3f, mean %.3f; %zu below 0.1, %zu below 0.2, %zu below 0.3. Dihedral angles %.1f to %.1f degrees.\n"
      "Tolerance %.4g (%.4g of the bounding-box diagonal); %s.\n"
      "Seconds: read and check %.2f; placement %.2f, partition %.2f, face maps %.2f, refinement %.2f, mapping %.2f, "
      "relocation %.2f, optimization %.2f, output %.2f (meshing %.2f); %sfiles %.2f; total %.2f.\n",
      o.input.c_str(), result.quality.tetrahedra, result.quality.vertices, result.boundary.boundary_triangles,
      result.boundary.boundary_vertices,
      result.levels, meccano_name(result).c_str(), result.inverted_after_mapping, result.inverted_after_relocation, result.inverted_after_optimization,
      result.untangling.sweeps, result.sliding.sweeps, result.repair_rounds,
      result.quality_refinement.rounds, q.min_mean_ratio, q.mean_mean_ratio,
      q.below_0_1, q.below_0_2, q.below_0_3, q.min_dihedral_angle, q.max_dihedral_angle, result.tolerance,
      result.tolerance / result.bounding_box_diagonal, distance,
      check_seconds, result.seconds_of(M3::Meccano_stage::PLACEMENT),
      result.seconds_of(M3::Meccano_stage::PARTITION), result.seconds_of(M3::Meccano_stage::FACE_MAPS),
      result.seconds_of(M3::Meccano_stage::REFINEMENT), result.seconds_of(M3::Meccano_stage::BOUNDARY_MAPPING),
      result.seconds_of(M3::Meccano_stage::RELOCATION), result.seconds_of(M3::Meccano_stage::OPTIMIZATION),
      result.seconds_of(M3::Meccano_stage::OUTPUT), result.total_seconds, distance_seconds, write_seconds,
      seconds_since(start));
  }
  return 0;
}

} // namespace

int main(int argc, char** argv)
{
  restart_with_malloc_tunables(argv);
  try {
    return run(argc, argv);
  } catch(const std::bad_alloc&) { // the library reports its own; this is the program's output stage
    std::cerr << "meccano_mesh_3: out_of_memory: an allocation failed; no file written\n";
  } catch(const std::exception& e) {
    std::cerr << "meccano_mesh_3: " << e.what() << "; no file written\n";
  }
  return M3::exit_status(M3::Error_code::OUT_OF_MEMORY);
}
