// Copyright (c) 2026 The Meccano_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A meccano mesh that keeps what the method built (the nested mesh with its refinement tree, the
// bijection phi between the cube's boundary and the surface, the positions in the solid and on the
// cube), so that it can be refined and coarsened after meshing: new boundary vertices land on the
// solid's surface through phi, and the volume parameterization is kept.

#ifndef CGAL_MECCANO_3_MECCANO_MESH_3_H
#define CGAL_MECCANO_3_MECCANO_MESH_3_H

#include <CGAL/license/Meccano_3.h>

#include <CGAL/Meccano_3/Cube_surface_sliding.h>
#include <CGAL/Meccano_3/Meccano_result.h>
#include <CGAL/Meccano_3/Tetrahedron_soup.h>
#include <CGAL/Meccano_3/internal/Meccano_mesher.h>
#include <CGAL/Meccano_3/internal/tetrahedron.h>
#include <CGAL/Meccano_3/internal/Unit_box.h>
#include <CGAL/Meccano_3/parameters.h>
#include <CGAL/Meccano_3/surface_diagnosis.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/property_map.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <new>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Meccano_3 {

/// \ingroup PkgMeccano3Reports
/// Figures of one `Meccano_mesh_3::refine()` or `Meccano_mesh_3::coarsen()`.
struct Adaptation_report
{
  Error_code status = Error_code::SUCCESS;
  std::string message;
  std::size_t tetrahedra_before = 0, tetrahedra_after = 0;
  std::size_t vertices_before = 0, vertices_after = 0;
  std::size_t optimized_vertices = 0; ///< the inner vertices the local optimization could move
  double min_quality_after = 0;       ///< of the tetrahedra the change touched (1 when it touched none)
  double seconds = 0;

  bool success() const { return status == Error_code::SUCCESS; }
};

namespace internal {

// A sizing field: an absolute size everywhere, or a function of the point in the solid.
template <class Point_3>
struct Cell_size
{
  std::function<double(const Point_3&)> at;
  explicit operator bool() const { return bool(at); }
};

template <class Point_3, class V>
Cell_size<Point_3> cell_size_of(const V& v)
{
  Cell_size<Point_3> size;
  if constexpr(std::is_arithmetic_v<V>) {
    const double h = double(v);
    size.at = [h](const Point_3&) { return h; };
  } else {
    size.at = [v](const Point_3& p) { return double(v(p)); };
  }
  return size;
}

// The options of `meccano_mesh_3()` and `Meccano_mesh_3::build()` from the named parameters; the
// options out of range named (empty when none is).
template <class NamedParameters>
std::string read_settings(const NamedParameters& np, Meccano_settings& settings)
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  using CGAL::parameters::is_default_parameter;
  namespace mnp = Meccano_3::internal_np;
  settings.tolerance = choose_parameter(get_parameter(np, mnp::tolerance), 0.);
  settings.relative_tolerance = choose_parameter(get_parameter(np, mnp::relative_tolerance), defaults::relative_tolerance);
  settings.surface_error = choose_parameter(get_parameter(np, mnp::surface_error), Surface_error::PARAMETRIC);
  if(!is_default_parameter<NamedParameters, mnp::meccano_center_t>::value)
    settings.center = std::array<double, 3>(choose_parameter(get_parameter(np, mnp::meccano_center), std::array<double, 3>{}));
  if(!is_default_parameter<NamedParameters, mnp::meccano_size_t>::value)
    settings.size = double(choose_parameter(get_parameter(np, mnp::meccano_size), 0.));
  if(!is_default_parameter<NamedParameters, mnp::meccano_axes_t>::value)
    settings.axes = std::array<std::array<double, 3>, 3>(
      choose_parameter(get_parameter(np, mnp::meccano_axes), std::array<std::array<double, 3>, 3>{}));
  bool cubes_in_range = true;
  if constexpr(!is_default_parameter<NamedParameters, mnp::meccano_cubes_t>::value) {
    const auto cubes = get_parameter(np, mnp::meccano_cubes);
    std::array<unsigned, 3> n{};
    for(int i = 0; i < 3; ++i) {
      cubes_in_range = cubes_in_range && cubes[i] >= 1 && cubes[i] <= 64;
      n[i] = cubes_in_range ? static_cast<unsigned>(cubes[i]) : 1u;
    }
    cubes_in_range = cubes_in_range && n[0] * n[1] * n[2] <= 4096;
    settings.cubes = n;
  }
  settings.box_elongation = choose_parameter(get_parameter(np, mnp::box_elongation), defaults::box_elongation);
  settings.meccano_attempts = choose_parameter(get_parameter(np, mnp::meccano_attempts), defaults::meccano_attempts);
  settings.retry_quality = choose_parameter(get_parameter(np, mnp::retry_quality), defaults::retry_quality);
  settings.principal_axes = choose_parameter(get_parameter(np, mnp::principal_axes), true);
  settings.max_level = choose_parameter(get_parameter(np, mnp::max_level), defaults::max_level);
  settings.max_tetrahedra = choose_parameter(get_parameter(np, mnp::max_tetrahedra), defaults::max_tetrahedra);
  settings.max_memory = choose_parameter(get_parameter(np, mnp::max_memory), defaults::memory_fraction * usable_memory());
  if constexpr(!is_default_parameter<NamedParameters, mnp::stop_requested_t>::value)
    settings.stop_requested = get_parameter(np, mnp::stop_requested);
  settings.max_sweeps = choose_parameter(get_parameter(np, mnp::max_sweeps), defaults::max_sweeps);
  settings.boundary_sliding = choose_parameter(get_parameter(np, mnp::boundary_sliding), true);
  settings.sliding_sweeps = choose_parameter(get_parameter(np, mnp::sliding_sweeps), defaults::sliding_sweeps);
  settings.repair_rounds = choose_parameter(get_parameter(np, mnp::repair_rounds), defaults::repair_rounds);
  settings.tolerance_retries = choose_parameter(get_parameter(np, mnp::tolerance_retries), defaults::tolerance_retries);
  settings.retry_tolerance_factor =
    choose_parameter(get_parameter(np, mnp::retry_tolerance_factor), defaults::retry_tolerance_factor);
  settings.quality_refinement_rounds =
    choose_parameter(get_parameter(np, mnp::quality_refinement_rounds), defaults::quality_refinement_rounds);
  settings.max_work = choose_parameter(get_parameter(np, mnp::max_work), defaults::max_work);
  const auto& c = settings.center;
  const std::pair<bool, const char*> checks[] = {
    {settings.tolerance >= 0 && settings.tolerance < HUGE_VAL, "tolerance"},
    {settings.relative_tolerance > 0 && settings.relative_tolerance < HUGE_VAL, "relative_tolerance"},
    {!c || (std::isfinite((*c)[0]) && std::isfinite((*c)[1]) && std::isfinite((*c)[2])), "meccano_center"},
    {!settings.size || (*settings.size > 0 && *settings.size < HUGE_VAL), "meccano_size"},
    {!settings.axes || is_orthonormal_right_handed(*settings.axes), "meccano_axes (not orthonormal and right-handed)"},
    {cubes_in_range, "meccano_cubes"},
    {settings.box_elongation >= 1, "box_elongation"},
    {settings.meccano_attempts >= 1, "meccano_attempts"},
    {settings.retry_quality <= 1, "retry_quality"},
    {settings.max_level >= 0, "max_level"},
    {settings.max_memory >= 0, "max_memory"},
    {settings.max_sweeps >= 0, "max_sweeps"},
    {settings.sliding_sweeps >= 0, "sliding_sweeps"},
    {settings.repair_rounds >= 0, "repair_rounds"},
    {settings.tolerance_retries >= 0 && settings.tolerance_retries <= 10, "tolerance_retries"},
    {settings.retry_tolerance_factor > 0 && settings.retry_tolerance_factor < 1, "retry_tolerance_factor"},
    {settings.quality_refinement_rounds >= 0, "quality_refinement_rounds"},
    {settings.max_work >= 0, "max_work"}};
  std::string out_of_range;
  for(const auto& [in_range, name] : checks)
    if(!in_range) out_of_range += (out_of_range.empty() ? "" : ", ") + std::string(name);
  return out_of_range;
}

} // namespace internal

/*!
\ingroup PkgMeccano3Ref

A meccano mesh of a solid that keeps what the method built, so that it can be refined and coarsened
after meshing, as a finite element code adapts its mesh:
- `build()` runs the stages of `CGAL::meccano_mesh_3()` (which is a call of it) and keeps the nested
  mesh with its refinement tree, the bijection phi between the cube's boundary and the surface, and
  every vertex's position in the solid and point on the cube;
- `refine()` bisects tetrahedra (Kossaczky's conforming bisection of the nested mesh, with the
  tetrahedra conformity needs): a new vertex inside the solid is put at the midpoint of its edge, a
  new boundary vertex on the surface through phi (never on the old boundary's flat faces); the inner
  vertices around the new ones are then untangled and smoothed, the rest of the mesh untouched, so
  that the cost follows the change;
- `coarsen()` undoes bisections made by `refine()` (never those of `build()`, which the tolerance
  needs), restoring the vertices the local optimization had moved: refining and then coarsening the
  new tetrahedra gives the same mesh back, bit for bit.

After every successful call the mesh is valid (no inverted tetrahedron, checked) and conforming, its
boundary within the tolerance of the surface. The vertices and tetrahedra are numbered 0..n-1 anew
after each call (in the order of the nested mesh); `element()` gives each tetrahedron's element in
the nested mesh, whose indices, parents and levels stay (for transferring a finite element solution).

Positions are given in the surface's units, cube points in [0,1]^3 (a box meccano of n0 x n1 x n2
cubes scaled by 1/n_i along axis i).

\tparam K the kernel of the points given back; the method computes in doubles.
*/
template <class K = CGAL::Exact_predicates_inexact_constructions_kernel>
class Meccano_mesh_3
{
  using Vec3 = internal::Vec3;
  using Nested_index = Nested_tetrahedral_mesh::Index;
  using Map = Cube_surface_map<CGAL::Exact_predicates_inexact_constructions_kernel>;

public:
  using Point_3 = typename K::Point_3;
  using Index = std::uint32_t;

  /// \name Construction
  /// @{

  /// Meshes the solid bounded by `surface` with the named parameters of `CGAL::meccano_mesh_3()`, and
  /// besides them `cell_size`: a tetrahedron whose longest edge is longer than the size at its
  /// centroid (an absolute length, or a callable `double(const Point_3&)` of the point in the solid) is
  /// bisected, after the tolerance is met, until none is left (every edge of the result then meets the
  /// size, and the tolerance still holds). On failure the mesh is empty.
  template <class TriangleMesh, class NamedParameters = Named_parameters<bool, CGAL::internal_np::all_default_t>>
  Meccano_result build(const TriangleMesh& surface, const NamedParameters& np = parameters::default_values())
  {
    clear();
    try {
      return build_stages(surface, np);
    } catch(const std::bad_alloc&) {
      clear();
      result_ = Meccano_result();
      return out_of_memory(result_);
    } catch(const std::length_error& e) {
      // The nested mesh's limits (2^32 elements, level 255) or the cell size's bisections.
      clear();
      result_.status = Error_code::REFINEMENT_LIMIT_REACHED;
      result_.message = e.what();
      return result_;
    }
  }

  /// Meshes the solid as `build()` does, then moves the mesh into `c3t3` as `CGAL::meccano_mesh_3()`
  /// does, with its named parameters `parameterization_map` and `surface_map_output` (the output
  /// stage, timed and seen by the visitor). This object is left empty: the C3T3 takes its memory. On
  /// failure `c3t3` is empty.
  template <class TriangleMesh, class C3T3, class NamedParameters = Named_parameters<bool, CGAL::internal_np::all_default_t>>
  Meccano_result build_into(const TriangleMesh& surface, C3T3& c3t3, const NamedParameters& np = parameters::default_values())
  {
    c3t3.clear();
    if(!build(surface, np).success()) return result_;
    try {
      move_into(c3t3, np);
    } catch(const std::bad_alloc&) {
      clear();
      c3t3.clear();
      out_of_memory(result_);
    }
    return result_;
  }

  void clear()
  {
    volume_ = internal::Meccano_volume();
    map_.clear();
    generation_.clear();
    birth_.clear();
    history_.clear();
    generations_ = 0;
  }
  /// @}

  /// \name Access
  /// @{
  bool empty() const { return volume_.leaves.tetrahedra.empty(); }
  /// The figures of the last `build()`.
  const Meccano_result& result() const { return result_; }
  std::size_t number_of_tetrahedra() const { return volume_.leaves.tetrahedra.size(); }
  std::size_t number_of_vertices() const { return volume_.positions.size(); }
  /// Positively oriented quadruples of vertex indices.
  const std::vector<std::array<Index, 4>>& tetrahedra() const { return volume_.leaves.tetrahedra; }
  Point_3 point(Index v) const
  {
    const Vec3 p = unit_.from_unit(volume_.positions[v]);
    return Point_3(p[0], p[1], p[2]);
  }
  Point_3 cube_point(Index v) const
  {
    const Vec3& c = volume_.cube_points[v];
    return Point_3(c[0], c[1], c[2]);
  }
  /// The cube face id (1 = +X, 2 = -X, 3 = +Y, 4 = -Y, 5 = +Z, 6 = -Z) of a face the vertex lies on, 0 inside.
  int boundary_face(Index v) const { return volume_.leaves.vertex_face[v]; }
  /// The tetrahedron's element in `nested_mesh()`: its index stays while it is a leaf.
  Nested_index element(Index t) const { return volume_.leaves.elements[t]; }
  /// The tetrahedron's bisection level (three levels halve its edges in the cube).
  int level(Index t) const { return volume_.nested.element(element(t)).level; }
  /// Which `refine()` made the tetrahedron: 1 for the first call, 0 for the mesh of `build()`.
  std::uint32_t generation(Index t) const { return generation_[element(t)]; }
  /// The nested mesh of the meccano, with its refinement tree (parents and children of every element).
  const Nested_tetrahedral_mesh& nested_mesh() const { return volume_.nested; }
  /// The bijection phi between the cube's boundary and the surface, in the surface's units scaled
  /// into the box in which the method computes (`Cube_surface_map::transform_surface()` takes it back).
  const Map& surface_map() const { return map_; }
  /// Moves phi out, in the surface's units, and clears the mesh.
  Map take_surface_map()
  {
    Map map = std::move(map_);
    map.transform_surface([&](const Vec3& u) { return unit_.from_unit(u); });
    clear();
    return map;
  }

  /// The mesh as flat arrays (boundary triangles by cube face), points in the surface's units.
  Tetrahedron_soup<Point_3> tetrahedron_soup() const
  {
    Tetrahedron_soup<Point_3> soup;
    soup.points.reserve(number_of_vertices());
    for(Index v = 0; v < number_of_vertices(); ++v) soup.points.push_back(point(v));
    soup.tetrahedra = volume_.leaves.tetrahedra;
    soup.boundary_triangles = volume_.leaves.boundary_triangles;
    soup.boundary_patches.assign(volume_.leaves.boundary_patches.begin(), volume_.leaves.boundary_patches.end());
    return soup;
  }
  std::vector<Point_3> cube_points() const
  {
    std::vector<Point_3> points;
    points.reserve(number_of_vertices());
    for(Index v = 0; v < number_of_vertices(); ++v) points.push_back(cube_point(v));
    return points;
  }

  /// Fills `c3t3` with the mesh (cells in subdomain 1, boundary facets with their cube face id as
  /// surface patch index); `handles`, if given, receives the C3T3 vertex of every vertex. False, with
  /// `c3t3` empty, if it could not be stored.
  template <class C3T3>
  bool to_c3t3(C3T3& c3t3, std::vector<typename C3T3::Vertex_handle>* handles = nullptr) const
  {
    c3t3.clear();
    const Tetrahedron_soup<Point_3> soup = tetrahedron_soup();
    return internal::tetrahedron_soup_to_c3t3(soup, internal::sorted_face_uses(soup.tetrahedra), c3t3, handles);
  }
  /// @}

  /// \name Adaptation
  /// @{

  /// Bisects the tetrahedra `cells` (indices into `tetrahedra()`) once each, with those conformity
  /// needs, then untangles and smooths the inner vertices around the new ones. Cells at the maximum
  /// level are left as they are. If a tetrahedron is left inverted the call is undone and the status is
  /// `INVERTED_TETRAHEDRA`: the mesh is the one before.
  Adaptation_report refine(const std::vector<Index>& cells) { return guarded([&](Adaptation_report& r) { refine_cells(cells, r); }); }
  /// Refines the tetrahedra `t` for which `marker(t)` is true.
  template <class Marker, class = std::enable_if_t<std::is_invocable_r_v<bool, Marker, Index>>>
  Adaptation_report refine(const Marker& marker)
  {
    return refine(marked(marker));
  }

  /// Undoes, for each of the tetrahedra `cells` made by `refine()`, the bisections of the call that made
  /// it, where every tetrahedron around the bisected edge is coarsened too (as Kossaczky's coarsening
  /// asks); the tetrahedra of `build()` stay. The vertices that call's optimization moved go back
  /// where they were once every later call is undone too; any tetrahedron left inverted otherwise is
  /// untangled around.
  Adaptation_report coarsen(const std::vector<Index>& cells) { return guarded([&](Adaptation_report& r) { coarsen_cells(cells, r); }); }
  /// Coarsens the tetrahedra `t` for which `marker(t)` is true.
  template <class Marker, class = std::enable_if_t<std::is_invocable_r_v<bool, Marker, Index>>>
  Adaptation_report coarsen(const Marker& marker)
  {
    return coarsen(marked(marker));
  }
  /// @}

private:
  // What a `refine()` changed, to undo it exactly: the vertices it made, and where the ones it moved were.
  struct Refinement_record
  {
    std::uint32_t generation = 0;
    std::vector<Nested_index> created;
    struct Moved
    {
      Nested_index vertex;
      Vec3 position, cube_point;
    };
    std::vector<Moved> moved;
  };

  template <class Marker>
  std::vector<Index> marked(const Marker& marker) const
  {
    std::vector<Index> cells;
    for(Index t = 0; t < number_of_tetrahedra(); ++t)
      if(marker(t)) cells.push_back(t);
    return cells;
  }

  template <class Change>
  Adaptation_report guarded(Change change)
  {
    const auto start = std::chrono::steady_clock::now();
    Adaptation_report r;
    r.tetrahedra_before = number_of_tetrahedra();
    r.vertices_before = number_of_vertices();
    try {
      if(empty()) {
        r.status = Error_code::INVALID_PARAMETER;
        r.message = "the mesh is empty: build it first";
      } else {
        change(r);
      }
    } catch(const std::exception& e) {
      // The arrays may be half changed: the mesh is dropped rather than left broken.
      clear();
      r.status = dynamic_cast<const std::bad_alloc*>(&e) ? Error_code::OUT_OF_MEMORY : Error_code::REFINEMENT_LIMIT_REACHED;
      r.message = std::string("the mesh was dropped: ") + e.what();
    }
    r.tetrahedra_after = number_of_tetrahedra();
    r.vertices_after = number_of_vertices();
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return r;
  }

  // The method computes in a unit box, where no finite input overflows and its units change nothing
  // but rounding; points and lengths go back to the input's units at the end.
  using Checked_surface = CGAL::Surface_mesh<CGAL::Exact_predicates_inexact_constructions_kernel::Point_3>;
  void to_unit_box(Checked_surface& checked, internal::Meccano_settings& settings)
  {
    using Point = Checked_surface::Point;
    unit_ = internal::Unit_box::of(CGAL::Polygon_mesh_processing::bbox(checked));
    for(auto v : vertices(checked)) {
      const Vec3 u = unit_.to_unit(internal::to_vec(checked.point(v)));
      checked.point(v) = Point(u[0], u[1], u[2]);
    }
    settings.tolerance = unit_.to_unit(settings.tolerance);
    if(settings.center) settings.center = unit_.to_unit(*settings.center);
    if(settings.size) settings.size = unit_.to_unit(*settings.size);
    settings.unit_box = unit_;
  }
  void to_input_units(Meccano_result& result) const
  {
    result.tolerance = unit_.from_unit(result.tolerance);
    result.bounding_box_diagonal = unit_.from_unit(result.bounding_box_diagonal);
    result.refinement.max_error = unit_.from_unit(result.refinement.max_error);
    Meccano_placement& placement = result.placement;
    placement.center = unit_.from_unit(placement.center);
    placement.size = unit_.from_unit(placement.size);
    placement.clearance = unit_.from_unit(placement.clearance);
    for(double& e : placement.extents) e = unit_.from_unit(e);
  }

  static Meccano_result& out_of_memory(Meccano_result& result)
  {
    result.status = Error_code::OUT_OF_MEMORY;
    result.message = "the memory ran out (an allocation failed): raise the tolerance, or lower max_memory so that "
                     "the refinement stops before";
    return result;
  }

  // The output stage of `build_into()`: the mesh as arrays, then this object (with the refinement
  // tree) freed before the C3T3 is made, which reuses its memory.
  template <class C3T3, class NamedParameters>
  void move_into(C3T3& c3t3, const NamedParameters& np)
  {
    using CGAL::parameters::choose_parameter;
    using CGAL::parameters::get_parameter;
    namespace mnp = Meccano_3::internal_np;
    const auto output_start = std::chrono::steady_clock::now();
    const Tetrahedron_soup<Point_3> soup = tetrahedron_soup();
    const std::vector<Point_3> points_on_cube = cube_points();
    Map* map_output = choose_parameter(get_parameter(np, mnp::surface_map_output), static_cast<Map*>(nullptr));
    if(map_output) *map_output = take_surface_map();
    clear();
    std::vector<typename C3T3::Vertex_handle> handles;
    if(!tetrahedron_soup_to_c3t3(soup, c3t3, &handles)) {
      result_.status = Error_code::OUTPUT_FAILED;
      result_.message = "the mesh could not be stored in the C3T3";
      return;
    }
    if constexpr(!CGAL::parameters::is_default_parameter<NamedParameters, mnp::parameterization_map_t>::value) {
      auto parameterization = get_parameter(np, mnp::parameterization_map);
      using Value = typename boost::property_traits<decltype(parameterization)>::value_type;
      for(std::size_t v = 0; v < handles.size(); ++v)
        put(parameterization, handles[v], Value(points_on_cube[v].x(), points_on_cube[v].y(), points_on_cube[v].z()));
    }
    const double output_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - output_start).count();
    result_.seconds_of(Meccano_stage::OUTPUT) = output_seconds;
    result_.total_seconds += output_seconds;
    auto visitor = choose_parameter(get_parameter(np, mnp::visitor), Default_meccano_visitor());
    visitor(Meccano_stage::OUTPUT, result_);
  }

  template <class TriangleMesh, class NamedParameters>
  Meccano_result build_stages(const TriangleMesh& surface, const NamedParameters& np)
  {
    using CGAL::parameters::choose_parameter;
    using CGAL::parameters::get_parameter;
    using CGAL::parameters::is_default_parameter;
    namespace mnp = Meccano_3::internal_np;
    using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
    const auto start = std::chrono::steady_clock::now();
    result_ = Meccano_result();
    Meccano_result& result = result_;
    auto finish = [&](Error_code code, const std::string& message) {
      result.status = code;
      if(!message.empty()) result.message = message;
      if(code != Error_code::SUCCESS) clear();
      result.total_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      return result;
    };
    internal::Meccano_settings settings;
    if(const std::string out_of_range = internal::read_settings(np, settings); !out_of_range.empty())
      return finish(Error_code::INVALID_PARAMETER, "out of range: " + out_of_range);
    internal::Cell_size<Point_3> cell_size;
    if constexpr(!is_default_parameter<NamedParameters, mnp::cell_size_t>::value)
      cell_size = internal::cell_size_of<Point_3>(get_parameter(np, mnp::cell_size));
    auto visitor = choose_parameter(get_parameter(np, mnp::visitor), Default_meccano_visitor());
    auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point), get_const_property_map(vertex_point, surface));

    // 1. The input check, on a copy that the method owns (triangulated, outward); a surface that the
    // caller has checked already is only copied.
    Checked_surface checked;
    const auto check_start = std::chrono::steady_clock::now();
    if constexpr(!is_default_parameter<NamedParameters, mnp::input_diagnosis_t>::value)
      result.input = internal::copy_diagnosed_surface(surface, get_parameter(np, mnp::input_diagnosis), checked, vpm);
    else
      result.input = diagnose_surface(surface, checked, vpm);
    result.seconds_of(Meccano_stage::INPUT_CHECK) =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - check_start).count();
    visitor(Meccano_stage::INPUT_CHECK, result);
    if(!result.input.accepted()) return finish(result.input.status, result.input.message);

    to_unit_box(checked, settings);
    // 2.-7. The stages.
    {
      internal::Meccano_mesher<Epick, decltype(visitor)> mesher(settings, visitor);
      mesher.run(checked, result, map_, volume_);
    }
    max_level_ = settings.max_level;
    boundary_sliding_ = settings.boundary_sliding;
    sliding_tolerance_ = settings.internal_tolerance(result.tolerance);
    surface_error_ = settings.surface_error;
    // 8. The refinements of the optimized mesh: to the cell size, then where its quality is poorest.
    if(result.status == Error_code::SUCCESS && cell_size) refine_to_size(cell_size, settings, result);
    if(result.status == Error_code::SUCCESS && settings.quality_refinement_rounds > 0) refine_worst(settings, result);
    if(result.status == Error_code::SUCCESS)
      for(Nested_index e : volume_.leaves.elements) result.levels = std::max(result.levels, int(volume_.nested.element(e).level));
    to_input_units(result);
    if(result.status != Error_code::SUCCESS) return finish(result.status, "");

    // The result, checked with exact predicates.
    const Tetrahedron_soup<Point_3> soup = tetrahedron_soup();
    result.quality = measure_mesh_quality(soup.points, soup.tetrahedra);
    result.boundary = check_boundary(soup.points.size(), soup.tetrahedra);
    result.inverted_after_optimization = result.quality.inverted + result.quality.degenerate;
    if(!result.quality.valid())
      return finish(Error_code::INVERTED_TETRAHEDRA,
                    std::to_string(result.quality.inverted) + " inverted and " + std::to_string(result.quality.degenerate) +
                      " flat tetrahedra are left after the optimization (" + std::to_string(result.inverted_after_mapping) +
                      " after mapping the boundary, " + std::to_string(result.inverted_after_relocation) +
                      " after relocating the inner vertices); " +
                      internal::where_inverted(soup.points, soup.tetrahedra, volume_.leaves.vertex_face));
    restart_history();
    result.message = "meshed: " + std::to_string(result.quality.tetrahedra) + " tetrahedra, " + std::to_string(result.quality.vertices) + " vertices";
    return finish(Error_code::SUCCESS, "");
  }

  // The mesh of `build()`: no tetrahedron made by a `refine()` yet.
  void restart_history()
  {
    generation_.assign(volume_.nested.element_index_end(), 0);
    birth_.assign(volume_.nested.vertex_index_end(), 0);
    history_.clear();
    generations_ = 0;
  }

  // A valid mesh whose minimum quality is below `settings.retry_quality`: its worst tetrahedra are
  // bisected and optimized around as `refine()` does, in rounds while the minimum rises. Where a thin
  // part is crossed by too few tetrahedra the optimizer can only flatten them; a bisection adds
  // vertices there (on the surface through phi at the boundary). A round is kept when it raises the
  // minimum and lowers the mean by `quality_refinement_mean_loss` at most; otherwise it is undone and
  // the next choice of tetrahedra is tried (`worst_tetrahedra()`), until none is kept.
  void refine_worst(const internal::Meccano_settings& settings, Meccano_result& result)
  {
    const auto start = std::chrono::steady_clock::now();
    Quality_refinement_report& report = result.quality_refinement;
    restart_history();
    Quality_figures now = quality_figures();
    report.min_quality_before = report.min_quality_after = now.minimum;
    for(int choice = 0; choice < worst_choices && report.rounds < settings.quality_refinement_rounds &&
                        now.minimum < settings.retry_quality && !(settings.stop_requested && settings.stop_requested());) {
      const std::vector<Index> worst = worst_tetrahedra(choice, settings.retry_quality, now.minimum);
      if(double(number_of_tetrahedra() + 2 * worst.size()) > tetrahedra_limit(settings)) break;
      const std::size_t before = number_of_tetrahedra();
      Adaptation_report round;
      refine_cells(worst, round);
      if(!round.success() || number_of_tetrahedra() == before) { // undone, or each one at max_level
        ++choice;
        continue;
      }
      const Quality_figures after = quality_figures();
      if(!(after.minimum > now.minimum) || after.mean < now.mean - quality_refinement_mean_loss) {
        undo_last_refinement();
        ++choice;
        continue;
      }
      ++report.rounds;
      report.refined_tetrahedra += worst.size();
      report.min_quality_after = after.minimum;
      now = after;
      choice = 0;
    }
    restart_history();
    report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    result.seconds_of(Meccano_stage::OPTIMIZATION) += report.seconds;
  }

  struct Quality_figures
  {
    double minimum = 1, mean = 1;
  };
  Quality_figures quality_figures() const
  {
    Quality_figures f;
    double sum = 0;
    for(const auto& q : volume_.leaves.tetrahedra) {
      const double m = quality_of(q);
      f.minimum = std::min(f.minimum, m);
      sum += m;
    }
    if(!volume_.leaves.tetrahedra.empty()) f.mean = sum / double(volume_.leaves.tetrahedra.size());
    return f;
  }
  double quality_of(const std::array<Index, 4>& q) const
  {
    const auto& p = volume_.positions;
    return internal::signed_mean_ratio(p[q[0]], p[q[1]], p[q[2]], p[q[3]]);
  }

  // The tetrahedra a round of `refine_worst()` bisects, by `choice`: those below the lower of `target`
  // and 1.5 times the `minimum`, or 1.2 times it, or the tetrahedra at the vertices of the latter.
  std::vector<Index> worst_tetrahedra(int choice, double target, double minimum) const
  {
    const double bound = std::min(target, (choice == 0 ? 1.5 : 1.2) * minimum);
    const auto& tets = volume_.leaves.tetrahedra;
    std::vector<Index> worst;
    std::vector<char> at_worst(number_of_vertices(), 0);
    for(Index t = 0; t < tets.size(); ++t)
      if(quality_of(tets[t]) < bound) {
        worst.push_back(t);
        for(Index v : tets[t]) at_worst[v] = 1;
      }
    return choice == 2 ? tetrahedra_at(at_worst) : worst;
  }

  // The most tetrahedra a refinement after the optimization may make (the memory limit as a number of
  // tetrahedra, see `bytes_per_tetrahedron`).
  static double tetrahedra_limit(const internal::Meccano_settings& settings)
  {
    double limit = double(settings.max_tetrahedra);
    if(settings.max_memory > 0) limit = std::min(limit, settings.max_memory / internal::bytes_per_tetrahedron);
    return limit;
  }

  // The bisections that `cell_size` asks for, after the optimization: each tetrahedron whose longest
  // edge is L > h at its centroid is marked for floor(3 log2(L / h)) bisections (at least one; three
  // halve the edges), and the marks are taken until none is left.
  void refine_to_size(const internal::Cell_size<Point_3>& cell_size, const internal::Meccano_settings& settings,
                      Meccano_result& result)
  {
    using namespace internal;
    for(;;) {
      if(settings.stop_requested && settings.stop_requested()) {
        result.status = Error_code::INTERRUPTED;
        result.message = "stopped at the caller's request";
        return;
      }
      std::vector<std::pair<Nested_index, int>> marks;
      double growth = 0;
      for(Index t = 0; t < number_of_tetrahedra(); ++t) {
        const auto& q = volume_.leaves.tetrahedra[t];
        double longest = 0;
        Vec3 centroid{0., 0., 0.};
        for(int i = 0; i < 4; ++i) {
          centroid = centroid + 0.25 * volume_.positions[q[i]];
          for(int j = i + 1; j < 4; ++j) longest = std::max(longest, internal::norm(volume_.positions[q[i]] - volume_.positions[q[j]]));
        }
        const Vec3 c = unit_.from_unit(centroid);
        const double h = unit_.to_unit(cell_size.at(Point_3(c[0], c[1], c[2])));
        if(!(h > 0)) {
          result.status = Error_code::INVALID_PARAMETER;
          result.message = "the cell size is not positive at a point of the solid";
          return;
        }
        if(!(longest > h)) continue;
        if(level(t) >= settings.max_level) {
          result.status = Error_code::REFINEMENT_LIMIT_REACHED;
          result.message = "the cell size needs bisections beyond level " + std::to_string(settings.max_level) +
                           " (max_level): raise the cell size or max_level";
          return;
        }
        // (bounded before the conversion: a size near the smallest double makes the ratio infinite)
        const double wanted = std::min(3. * std::log2(longest / h), double(settings.max_level));
        const int m = std::min(settings.max_level - level(t), std::max(1, int(std::floor(wanted))));
        marks.emplace_back(element(t), m);
        // Each bisection doubles the tetrahedron at least (more with those conformity needs).
        growth += std::ldexp(1., std::min(m, 60));
      }
      if(marks.empty()) return;
      // The limits, checked before the mesh grows.
      const double limit = tetrahedra_limit(settings);
      if(double(number_of_tetrahedra()) - double(marks.size()) + growth > limit) {
        result.status = Error_code::REFINEMENT_LIMIT_REACHED;
        result.message = "the cell size needs more than " + std::to_string(std::size_t(limit)) +
                         " tetrahedra (max_tetrahedra, or max_memory at about " +
                         std::to_string(int(bytes_per_tetrahedron)) + " bytes each): raise the cell size or the limit";
        return;
      }
      const std::vector<std::uint32_t> fresh = bisect([&](Nested_tetrahedral_mesh& nested) {
        for(const auto& [e, m] : marks) nested.set_mark(e, m);
        nested.refine_marked();
      });
      if(optimize_around(fresh, nullptr) > 0) {
        result.status = Error_code::INVERTED_TETRAHEDRA;
        result.message = "a bisection for the cell size left tetrahedra inverted";
        return;
      }
    }
  }

  template <class F>
  std::vector<std::uint32_t> change(F f)
  {
    return internal::change_volume(volume_, map_, f);
  }

  // Bisects with `f`, as `change()` does, then the tetrahedra at a new boundary vertex whose boundary
  // triangles leave the surface by more than the tolerance (a bisection's new triangles can, by up to
  // twice the error of the old one), until none does. Returns the new vertices.
  template <class F>
  std::vector<std::uint32_t> bisect(F f)
  {
    const Nested_tetrahedral_mesh& nested = volume_.nested;
    std::vector<Nested_index> made, round;
    for(std::uint32_t v : change(f)) round.push_back(volume_.leaves.nested_vertex[v]);
    made.insert(made.end(), round.begin(), round.end());
    for(int k = 0; !round.empty(); ++k) {
      // The vertices found off the surface are measured again with the new ones: an edge of theirs
      // that is not the refinement edge of the tetrahedra bisected stays as it was.
      std::vector<Nested_index> far_vertices;
      const std::vector<Nested_index> far = off_surface(round, far_vertices);
      if(far.empty()) break;
      if(k == max_tolerance_rounds)
        throw std::length_error("the new boundary triangles are still off the surface after " +
                                std::to_string(max_tolerance_rounds) + " bisections");
      round = far_vertices;
      for(std::uint32_t v : change([&](Nested_tetrahedral_mesh& n) { n.refine(far); })) {
        round.push_back(volume_.leaves.nested_vertex[v]);
        made.push_back(round.back());
      }
    }
    std::vector<Index> leaf(nested.vertex_index_end(), Index(-1));
    for(Index v = 0; v < volume_.leaves.nested_vertex.size(); ++v) leaf[volume_.leaves.nested_vertex[v]] = v;
    std::vector<std::uint32_t> fresh;
    for(Nested_index x : made)
      if(leaf[x] != Index(-1)) fresh.push_back(leaf[x]);
    std::sort(fresh.begin(), fresh.end());
    return fresh;
  }

  // The leaves with a boundary face at one of the `vertices` (of the nested mesh) whose boundary
  // triangles are farther from the surface than the tolerance; those vertices go to `far_vertices`.
  std::vector<Nested_index> off_surface(const std::vector<Nested_index>& vertices, std::vector<Nested_index>& far_vertices) const
  {
    using Sliding = Cube_surface_sliding<CGAL::Exact_predicates_inexact_constructions_kernel>;
    const auto& leaves = volume_.leaves;
    const std::size_t n = leaves.points.size();
    std::vector<Index> leaf(volume_.nested.vertex_index_end(), Index(-1));
    for(Index v = 0; v < n; ++v) leaf[leaves.nested_vertex[v]] = v;
    std::vector<char> measured(n, 0);
    bool any = false;
    for(Nested_index x : vertices)
      if(leaf[x] != Index(-1) && leaves.vertex_face[leaf[x]] != 0) any = measured[leaf[x]] = 1;
    if(!any) return {};
    // The boundary triangles around them, as a mesh of their own.
    Sub_mesh sub = sub_mesh(measured, false);
    const Sliding sliding(map_, sub.cube, sub.face, sub.tetrahedra, sub.points, sub.triangles, sub.patches,
                          sliding_tolerance_, surface_error_);
    std::vector<char> far(n, 0);
    any = false;
    for(std::size_t i = 0; i < sub.global.size(); ++i)
      if(measured[sub.global[i]] && !sliding.within_tolerance(Index(i))) {
        any = far[sub.global[i]] = 1;
        far_vertices.push_back(leaves.nested_vertex[sub.global[i]]);
      }
    if(!any) return {};
    std::vector<Nested_index> elements;
    for(std::size_t t = 0; t < leaves.tetrahedra.size(); ++t) {
      const auto& q = leaves.tetrahedra[t];
      int on_boundary = 0;
      bool at_far = false;
      for(Index v : q) {
        on_boundary += leaves.vertex_face[v] != 0;
        at_far = at_far || far[v];
      }
      if(at_far && on_boundary >= 3) elements.push_back(leaves.elements[t]);
    }
    return elements;
  }

  void refine_cells(const std::vector<Index>& cells, Adaptation_report& report)
  {
    std::vector<Nested_index> elements;
    for(Index t : cells)
      if(t < number_of_tetrahedra() && level(t) < max_level_) elements.push_back(element(t));
    if(elements.empty()) return;
    const std::uint32_t g = ++generations_;
    // The elements this call makes: past the end, or in slots a coarsening freed.
    const Nested_tetrahedral_mesh& nested = volume_.nested;
    const Nested_index end = Nested_index(nested.element_index_end());
    std::vector<char> was_free(end, 0);
    for(Nested_index e = 0; e < end; ++e) was_free[e] = nested.is_free(e);
    const std::vector<std::uint32_t> fresh = bisect([&](Nested_tetrahedral_mesh& n) { n.refine(elements); });
    generation_.resize(nested.element_index_end(), 0);
    for(Nested_index e = 0; e < nested.element_index_end(); ++e)
      if(e >= end || (was_free[e] && !nested.is_free(e))) generation_[e] = g;
    birth_.resize(volume_.nested.vertex_index_end(), 0);
    Refinement_record record;
    record.generation = g;
    for(std::uint32_t v : fresh) {
      const Nested_index n = volume_.leaves.nested_vertex[v];
      birth_[n] = g;
      record.created.push_back(n);
    }
    history_.push_back(std::move(record));
    const std::size_t inverted = optimize_around(fresh, &history_.back(), &report);
    if(inverted > 0) {
      undo_last_refinement();
      report.status = Error_code::INVERTED_TETRAHEDRA;
      report.message = std::to_string(inverted) + " tetrahedra were left inverted around the new vertices: the refinement is undone";
    }
  }

  void coarsen_cells(const std::vector<Index>& cells, Adaptation_report& report)
  {
    std::vector<Nested_index> elements;
    for(Index t : cells)
      if(t < number_of_tetrahedra() && generation(t) > 0) elements.push_back(element(t));
    coarsen_elements(elements);
    restore_undone_records();
    // Vertices moved by a call that is not undone yet may leave a restored tetrahedron inverted.
    std::vector<std::uint32_t> seeds;
    for(const auto& q : volume_.leaves.tetrahedra)
      if(!positive(q))
        for(Index v : q) seeds.push_back(v);
    std::sort(seeds.begin(), seeds.end());
    seeds.erase(std::unique(seeds.begin(), seeds.end()), seeds.end());
    const std::size_t inverted = seeds.empty() ? 0 : optimize_around(seeds, nullptr, &report);
    if(inverted > 0) {
      report.status = Error_code::INVERTED_TETRAHEDRA;
      report.message = std::to_string(inverted) + " tetrahedra are left inverted by the coarsening";
    }
    if(seeds.empty()) report.min_quality_after = 1.;
  }

  // Coarsens the leaves `elements`, then their parents made by the same refine() as they were, and so
  // on: the bisections of that call, where Kossaczky's coarsening allows.
  void coarsen_elements(const std::vector<Nested_index>& elements)
  {
    change([&](Nested_tetrahedral_mesh& nested) {
      std::vector<Nested_index> marked = elements;
      for(Nested_index e : elements) nested.set_mark(e, -1);
      // A parent made by the same call as its children gets the mark -1 (theirs plus one), so that it
      // is coarsened in turn.
      nested.coarsen(elements, [&](Nested_index parent, Nested_index child) {
        if(generation_[parent] != generation_[child] || generation_[parent] == 0) return;
        nested.set_mark(child, -2);
        nested.set_mark(child + 1, -2);
        marked.push_back(parent);
      });
      for(Nested_index e : marked)
        if(nested.is_leaf(e)) nested.set_mark(e, 0);
    });
  }

  // The records whose vertices are all gone, from the last one: their moved vertices go back.
  void restore_undone_records()
  {
    const Nested_tetrahedral_mesh& nested = volume_.nested;
    std::vector<Index> leaf_vertex;
    while(!history_.empty()) {
      const Refinement_record& r = history_.back();
      const bool undone = std::all_of(r.created.begin(), r.created.end(), [&](Nested_index n) {
        return !nested.is_vertex(n) || birth_[n] != r.generation;
      });
      if(!undone) break;
      if(leaf_vertex.empty()) {
        leaf_vertex.assign(nested.vertex_index_end(), Index(-1));
        for(Index v = 0; v < volume_.leaves.nested_vertex.size(); ++v) leaf_vertex[volume_.leaves.nested_vertex[v]] = v;
      }
      for(auto it = r.moved.rbegin(); it != r.moved.rend(); ++it)
        if(nested.is_vertex(it->vertex) && leaf_vertex[it->vertex] != Index(-1)) {
          volume_.positions[leaf_vertex[it->vertex]] = it->position;
          volume_.cube_points[leaf_vertex[it->vertex]] = it->cube_point;
        }
      history_.pop_back();
    }
  }

  void undo_last_refinement()
  {
    const std::uint32_t g = history_.back().generation;
    std::vector<Nested_index> elements;
    for(Index t = 0; t < number_of_tetrahedra(); ++t)
      if(generation(t) == g) elements.push_back(element(t));
    coarsen_elements(elements);
    restore_undone_records();
  }

  bool positive(const std::array<Index, 4>& q) const
  {
    const auto& p = volume_.positions;
    return internal::orientation_determinant(p[q[0]], p[q[1]], p[q[2]], p[q[3]]) > 0;
  }

  // The tetrahedra with a vertex among `marked`, in increasing order (one pass over the mesh costs
  // less than its vertex stars would).
  std::vector<Index> tetrahedra_at(const std::vector<char>& marked) const
  {
    std::vector<Index> at;
    const auto& tets = volume_.leaves.tetrahedra;
    for(Index t = 0; t < tets.size(); ++t) {
      const auto& q = tets[t];
      if(marked[q[0]] | marked[q[1]] | marked[q[2]] | marked[q[3]]) at.push_back(t);
    }
    return at;
  }

  // The vertices of the tetrahedra at the `marked` vertices.
  std::vector<char> grown(const std::vector<char>& marked) const
  {
    std::vector<char> around = marked;
    for(Index t : tetrahedra_at(marked))
      for(Index w : volume_.leaves.tetrahedra[t]) around[w] = 1;
    return around;
  }

  // A piece of the mesh in indices of its own (`global` gives the mesh's): the tetrahedra at the
  // `marked` vertices when `with_tetrahedra`, and the boundary triangles at them, with their vertices'
  // positions, cube points and cube faces.
  struct Sub_mesh
  {
    std::vector<Index> global;
    std::vector<std::array<Index, 4>> tetrahedra;
    std::vector<std::array<Index, 3>> triangles;
    std::vector<std::uint8_t> patches, face;
    std::vector<Vec3> points, cube;
  };
  Sub_mesh sub_mesh(const std::vector<char>& marked, bool with_tetrahedra) const
  {
    const auto& leaves = volume_.leaves;
    const std::size_t n = leaves.points.size();
    Sub_mesh sub;
    std::vector<Index> local(n, Index(-1));
    auto local_index = [&](Index w) {
      if(local[w] == Index(-1)) {
        local[w] = Index(sub.global.size());
        sub.global.push_back(w);
      }
      return local[w];
    };
    if(with_tetrahedra)
      for(Index t : tetrahedra_at(marked)) {
        std::array<Index, 4> q;
        for(int i = 0; i < 4; ++i) q[i] = local_index(leaves.tetrahedra[t][i]);
        sub.tetrahedra.push_back(q);
      }
    for(std::size_t b = 0; b < leaves.boundary_triangles.size(); ++b) {
      const auto& tri = leaves.boundary_triangles[b];
      if(!marked[tri[0]] && !marked[tri[1]] && !marked[tri[2]]) continue;
      sub.triangles.push_back({local_index(tri[0]), local_index(tri[1]), local_index(tri[2])});
      sub.patches.push_back(leaves.boundary_patches[b]);
    }
    for(Index w : sub.global) {
      sub.points.push_back(volume_.positions[w]);
      sub.cube.push_back(volume_.cube_points[w]);
      sub.face.push_back(leaves.vertex_face[w]);
    }
    return sub;
  }

  // Untangles and smooths the vertices `seeds`, inner ones free and boundary ones sliding on the
  // surface, the rest of the mesh fixed, on the sub-mesh of their stars; the vertices around them may
  // move too, a ring more each time, while tetrahedra stay inverted. `record` receives where
  // every vertex that moves was. Returns the number of tetrahedra left inverted.
  std::size_t optimize_around(const std::vector<std::uint32_t>& seeds, Refinement_record* record,
                              Adaptation_report* report = nullptr)
  {
    using Sliding = Cube_surface_sliding<CGAL::Exact_predicates_inexact_constructions_kernel>;
    const auto& leaves = volume_.leaves;
    const std::size_t n = volume_.positions.size();
    if(report) report->min_quality_after = 1.;
    if(seeds.empty()) return 0;
    std::vector<char> movable(n, 0), recorded(n, 0);
    for(std::uint32_t v : seeds) movable[v] = 1;
    movable = grown(movable);
    std::size_t inverted = 0;
    const internal::Meccano_settings as_meshed; // the mesher's powers of the last runs
    for(int ring = 0; ring <= region_rings; ++ring) {
      // The sub-mesh: the stars of the movable vertices, and the boundary triangles around them.
      Sub_mesh sub = sub_mesh(movable, true);
      const std::vector<Index>& global = sub.global;
      std::vector<Vec3>& points = sub.points;
      std::vector<Vec3>& cube = sub.cube;
      Sliding sliding(map_, cube, sub.face, sub.tetrahedra, points, sub.triangles, sub.patches, sliding_tolerance_,
                      surface_error_);
      std::vector<Vertex_freedom> freedom = sliding.freedom();
      std::size_t moving = 0;
      for(std::size_t i = 0; i < global.size(); ++i) {
        if(!movable[global[i]] || (!boundary_sliding_ && sub.face[i] != 0)) freedom[i] = Vertex_freedom::FIXED;
        moving += freedom[i] != Vertex_freedom::FIXED;
      }
      // One sweep over every movable inner vertex (a Newton step each), then over the vertices of the
      // worst tetrahedra, the boundary ones included; last, sweeps with a high power p raise the
      // minimum quality, and on a valid region the mesher's max-min runs raise it further.
      Untangling_options options;
      options.max_sweeps = local_sweeps;
      options.full_sweeps = 1;
      options.full_sweeps_slide = false;
      options.newton_steps = 1;
      Untangler<Sliding> untangler(points, sub.tetrahedra, freedom, &sliding);
      Untangling_report u = untangler.run(options);
      options.full_sweeps = 0;
      options.power = as_meshed.quality_power;
      u = untangler.run(options);
      for(double p : as_meshed.max_min_powers)
        if(u.inverted_after == 0) u = untangler.run(as_meshed.max_min_options(options, p, u.min_quality_after));
      if(report) {
        report->optimized_vertices = moving;
        report->min_quality_after = u.min_quality_after;
      }
      for(std::size_t i = 0; i < global.size(); ++i) {
        const Index w = global[i];
        if(points[i] == volume_.positions[w] && cube[i] == volume_.cube_points[w]) continue;
        const Nested_index nw = leaves.nested_vertex[w];
        if(record && !recorded[w] && birth_[nw] != record->generation) {
          recorded[w] = 1;
          record->moved.push_back({nw, volume_.positions[w], volume_.cube_points[w]});
        }
        volume_.positions[w] = points[i];
        volume_.cube_points[w] = cube[i];
      }
      inverted = u.inverted_after;
      if(inverted == 0) return 0;
      movable = grown(movable); // one more ring of vertices may move
    }
    return inverted;
  }

  // How far the local optimization's region may grow around the new vertices, and its sweeps.
  static constexpr int region_rings = 3;
  static constexpr int local_sweeps = 30;
  // Rounds of bisecting new boundary triangles still off the surface (each halves them every three).
  static constexpr int max_tolerance_rounds = 60;
  // `refine_worst()`: its choices of tetrahedra, and the mean quality a round may lose.
  static constexpr int worst_choices = 3;
  static constexpr double quality_refinement_mean_loss = 0.005;

  Meccano_result result_;
  internal::Unit_box unit_;
  Map map_;
  internal::Meccano_volume volume_;
  std::vector<std::uint32_t> generation_; // per element of the nested mesh: the refine() that made it
  std::vector<std::uint32_t> birth_;      // per vertex of the nested mesh: the refine() that made it
  std::vector<Refinement_record> history_;
  std::uint32_t generations_ = 0;
  int max_level_ = defaults::max_level;
  bool boundary_sliding_ = true;
  double sliding_tolerance_ = 0;
  Surface_error surface_error_ = Surface_error::PARAMETRIC;
};

} // namespace Meccano_3
} // namespace CGAL

#endif // CGAL_MECCANO_3_MECCANO_MESH_3_H
