// Copyright (c) 2026 The Meccano_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The meccano method: an adaptive tetrahedral mesh of a genus-zero solid and its volume
// parametrization onto a cube, from the solid's surface triangulation and a tolerance.

#ifndef CGAL_MECCANO_MESH_3_H
#define CGAL_MECCANO_MESH_3_H

#include <CGAL/Meccano_3/Meccano_result.h>
#include <CGAL/Meccano_3/Tetrahedron_soup.h>
#include <CGAL/Meccano_3/internal/Meccano_mesher.h>
#include <CGAL/Meccano_3/internal/Unit_box.h>
#include <CGAL/Meccano_3/parameters.h>
#include <CGAL/Meccano_3/surface_diagnosis.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/property_map.h>

#include <chrono>
#include <new>
#include <vector>

namespace CGAL {

namespace Meccano_3 {
namespace internal {

// The stages of `meccano_mesh_3()`, which catches what they cannot allocate.
template <class TriangleMesh, class C3T3, class NamedParameters>
Meccano_result meccano_mesh_3_stages(const TriangleMesh& surface, C3T3& c3t3, const NamedParameters& np)
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  using CGAL::parameters::is_default_parameter;
  namespace M3 = Meccano_3;
  namespace mnp = Meccano_3::internal_np;
  using K = CGAL::Exact_predicates_inexact_constructions_kernel; // the package computes in doubles
  const auto start = std::chrono::steady_clock::now();

  M3::internal::Meccano_settings settings;
  settings.tolerance = choose_parameter(get_parameter(np, mnp::tolerance), 0.);
  settings.relative_tolerance = choose_parameter(get_parameter(np, mnp::relative_tolerance), M3::defaults::relative_tolerance);
  settings.surface_error = choose_parameter(get_parameter(np, mnp::surface_error), M3::Surface_error::PARAMETRIC);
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
  settings.box_elongation = choose_parameter(get_parameter(np, mnp::box_elongation), M3::defaults::box_elongation);
  settings.meccano_attempts = choose_parameter(get_parameter(np, mnp::meccano_attempts), M3::defaults::meccano_attempts);
  settings.retry_quality = choose_parameter(get_parameter(np, mnp::retry_quality), M3::defaults::retry_quality);
  settings.principal_axes = choose_parameter(get_parameter(np, mnp::principal_axes), true);
  settings.max_level = choose_parameter(get_parameter(np, mnp::max_level), M3::defaults::max_level);
  settings.max_tetrahedra = choose_parameter(get_parameter(np, mnp::max_tetrahedra), M3::defaults::max_tetrahedra);
  settings.max_memory = choose_parameter(get_parameter(np, mnp::max_memory),
                                         M3::defaults::memory_fraction * M3::internal::usable_memory());
  if constexpr(!is_default_parameter<NamedParameters, mnp::stop_requested_t>::value)
    settings.stop_requested = get_parameter(np, mnp::stop_requested);
  settings.max_sweeps = choose_parameter(get_parameter(np, mnp::max_sweeps), M3::defaults::max_sweeps);
  settings.boundary_sliding = choose_parameter(get_parameter(np, mnp::boundary_sliding), true);
  settings.sliding_sweeps = choose_parameter(get_parameter(np, mnp::sliding_sweeps), M3::defaults::sliding_sweeps);
  settings.repair_rounds = choose_parameter(get_parameter(np, mnp::repair_rounds), M3::defaults::repair_rounds);
  settings.max_work = choose_parameter(get_parameter(np, mnp::max_work), M3::defaults::max_work);
  auto visitor = choose_parameter(get_parameter(np, mnp::visitor), M3::Default_meccano_visitor());
  M3::Cube_surface_map<K>* map_output =
    choose_parameter(get_parameter(np, mnp::surface_map_output), static_cast<M3::Cube_surface_map<K>*>(nullptr));
  auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point), get_const_property_map(vertex_point, surface));

  M3::Meccano_result result;
  c3t3.clear();
  auto finish = [&](M3::Error_code code, const std::string& message) {
    result.status = code;
    if(!message.empty()) result.message = message;
    result.total_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return result;
  };
  if(!(settings.tolerance >= 0) || !(settings.relative_tolerance > 0) || settings.max_level < 0 ||
     settings.max_sweeps < 0 || settings.sliding_sweeps < 0 || (settings.size && !(*settings.size > 0)) ||
     !cubes_in_range || !(settings.box_elongation >= 1) || settings.meccano_attempts < 1 ||
     !(settings.retry_quality <= 1) || !(settings.max_memory >= 0) || !(settings.max_work >= 0))
    return finish(M3::Error_code::INVALID_PARAMETER, "a tolerance, size, number of cubes or limit is out of range");

  // 1. The input check, on a copy that the method owns (triangulated, outward).
  CGAL::Surface_mesh<K::Point_3> checked;
  const auto check_start = std::chrono::steady_clock::now();
  result.input = M3::diagnose_surface(surface, checked, vpm);
  result.seconds_of(M3::Meccano_stage::INPUT_CHECK) =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - check_start).count();
  visitor(M3::Meccano_stage::INPUT_CHECK, result);
  if(!result.input.accepted()) return finish(result.input.status, result.input.message);

  // The method computes in a unit box, where no finite input overflows and its units change nothing
  // but rounding; points and lengths go back to the input's units at the end.
  const M3::internal::Unit_box unit = M3::internal::Unit_box::of(CGAL::Polygon_mesh_processing::bbox(checked));
  for(auto v : vertices(checked)) {
    const M3::internal::Vec3 u = unit.to_unit(M3::internal::to_vec(checked.point(v)));
    checked.point(v) = K::Point_3(u[0], u[1], u[2]);
  }
  settings.tolerance = unit.to_unit(settings.tolerance);
  if(settings.center) settings.center = unit.to_unit(*settings.center);
  if(settings.size) settings.size = unit.to_unit(*settings.size);
  settings.unit_box = unit;

  // 2.-7. The stages.
  M3::Cube_surface_map<K> local_map;
  M3::Cube_surface_map<K>& map = map_output ? *map_output : local_map;
  M3::internal::Meccano_volume volume;
  {
    // The mesher (with the refinement tree) is gone before the output: its memory is reused.
    M3::internal::Meccano_mesher<K, decltype(visitor)> mesher(settings, visitor);
    mesher.run(checked, result, map, volume);
  }
  result.tolerance = unit.from_unit(result.tolerance);
  result.bounding_box_diagonal = unit.from_unit(result.bounding_box_diagonal);
  result.refinement.max_error = unit.from_unit(result.refinement.max_error);
  M3::Meccano_placement& placement = result.placement;
  placement.center = unit.from_unit(placement.center);
  placement.size = unit.from_unit(placement.size);
  placement.clearance = unit.from_unit(placement.clearance);
  for(double& e : placement.extents) e = unit.from_unit(e);
  if(result.status != M3::Error_code::SUCCESS) return finish(result.status, "");
  for(auto& p : volume.positions) p = unit.from_unit(p);
  if(map_output) map_output->transform_surface([&](const M3::internal::Vec3& u) { return unit.from_unit(u); });

  // The result: checked with exact predicates, then stored in the C3T3.
  const auto output_start = std::chrono::steady_clock::now();
  M3::Tetrahedron_soup<K::Point_3> soup;
  for(const auto& p : volume.positions) soup.points.emplace_back(p[0], p[1], p[2]);
  soup.tetrahedra = std::move(volume.leaves.tetrahedra);
  soup.boundary_triangles = std::move(volume.leaves.boundary_triangles);
  soup.boundary_patches.assign(volume.leaves.boundary_patches.begin(), volume.leaves.boundary_patches.end());
  result.quality = M3::measure_mesh_quality(soup.points, soup.tetrahedra);
  const auto face_uses = M3::internal::sorted_face_uses(soup.tetrahedra);
  result.boundary = M3::internal::check_boundary(soup.points.size(), soup.tetrahedra, face_uses);
  result.tetrahedra = soup.tetrahedra.size();
  result.vertices = soup.points.size();
  result.boundary_triangles = soup.boundary_triangles.size();
  result.boundary_vertices = result.boundary.boundary_vertices;
  result.inverted_after_optimization = result.quality.inverted + result.quality.degenerate;
  if(!result.quality.valid())
    return finish(M3::Error_code::INVERTED_TETRAHEDRA,
                  std::to_string(result.quality.inverted) + " inverted and " + std::to_string(result.quality.degenerate) +
                    " flat tetrahedra are left after the optimization (" + std::to_string(result.inverted_after_mapping) +
                    " after mapping the boundary, " + std::to_string(result.inverted_after_relocation) +
                    " after relocating the inner vertices); " +
                    M3::internal::where_inverted(soup.points, soup.tetrahedra, volume.leaves.vertex_face));
  std::vector<typename C3T3::Vertex_handle> handles;
  if(!M3::internal::tetrahedron_soup_to_c3t3(soup, face_uses, c3t3, &handles))
    return finish(M3::Error_code::OUTPUT_FAILED, "the mesh could not be stored in the C3T3");
  if constexpr(!is_default_parameter<NamedParameters, mnp::parametrization_map_t>::value) {
    auto parametrization = get_parameter(np, mnp::parametrization_map);
    using Value = typename boost::property_traits<decltype(parametrization)>::value_type;
    for(std::size_t v = 0; v < handles.size(); ++v)
      put(parametrization, handles[v], Value(volume.cube_points[v][0], volume.cube_points[v][1], volume.cube_points[v][2]));
  }
  result.seconds_of(M3::Meccano_stage::OUTPUT) =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - output_start).count();
  result.message = "meshed: " + std::to_string(result.tetrahedra) + " tetrahedra, " +
                   std::to_string(result.vertices) + " vertices";
  visitor(M3::Meccano_stage::OUTPUT, result);
  return finish(M3::Error_code::SUCCESS, "");
}

} // namespace internal
} // namespace Meccano_3

/*!
\ingroup PkgMeccano3Ref

meshes the solid bounded by `surface` with the meccano method and fills `c3t3` with the mesh; the
vertices' points on the cube [0,1]^3 (the volume parametrization) go to the named parameter
`parametrization_map`. The method works in seven steps:
1. place a cube (the meccano) inside the solid, with the solid's principal axes; an elongated solid
   gets a box instead, a block of cubes in the proportions of its extents along those axes (when a
   later stage fails on one meccano, or gives a poor minimum quality, other boxes are tried);
2. split the surface into six patches with the cube's face structure (conformalized mean curvature
   flow to a sphere, central projection onto the cube, repairs and straightened borders), and map each
   patch one-to-one onto its face with Floater's mean value parametrization: this is the bijection
   phi between the cube's boundary and the surface. A solid whose faces mostly lie along three
   orthogonal directions (a CAD solid: half of its area within 10 degrees of them) has each meccano
   tried first along those directions with the patches labelled by its normals: they are then its
   own faces, the cube's edges its sharp edges;
3. start from the cube in six Kuhn tetrahedra (each cube of a box in six, all with the same diagonal);
4. refine it by Kossaczky's conforming bisection until phi of its boundary triangulation
   approximates the surface within the tolerance;
5. move the boundary vertices onto the surface through phi;
6. relocate the inner vertices at the discrete harmonic extension of the boundary;
7. untangle and smooth simultaneously, first with the boundary fixed, then with the boundary vertices
   sliding on the surface in their cube-face coordinates; tetrahedra still inverted are bisected
   (keeping the mesh nested) and optimized again.

Every cell of the result is in subdomain 1 and every boundary facet carries the id of its cube face as
surface patch index (1 = +X, 2 = -X, 3 = +Y, 4 = -Y, 5 = +Z, 6 = -Z). The triangulation is valid but not
Delaunay: do not give it to Mesh_3's optimizers (`CGAL::tetrahedral_isotropic_remeshing()` accepts it).

The input is checked first (closed, manifold, one component, genus zero, no degenerate face, no
self-intersection); an inward orientation is fixed. Bad input, or a stage that fails, gives a status
other than `Meccano_3::Error_code::SUCCESS` with a message and leaves `c3t3` empty: the function
never aborts, and never returns a mesh with an inverted tetrahedron as a success.

\tparam TriangleMesh a model of `FaceListGraph`
\tparam C3T3 a `Mesh_complex_3_in_triangulation_3` whose surface patch index is constructible from `int`,
        such as `Meccano_3::Default_mesh_complex_3<K>::type`

\param surface the boundary of the solid
\param c3t3 the output mesh
\param np an optional sequence of named parameters from `CGAL::Meccano_3::parameters`:

\cgalNamedParamsBegin
  \cgalParamNBegin{vertex_point_map}
    \cgalParamDescription{a property map associating points to the vertices of `surface`}
    \cgalParamDefault{`boost::get(CGAL::vertex_point, surface)`}
  \cgalParamNEnd
  \cgalParamNBegin{tolerance}
    \cgalParamDescription{how far the mesh boundary may be from the surface, in the surface's units: a
      bound of their two-sided Hausdorff distance (see `surface_error`)}
    \cgalParamType{`double`}
    \cgalParamDefault{`relative_tolerance` times the bounding-box diagonal}
  \cgalParamNEnd
  \cgalParamNBegin{relative_tolerance}
    \cgalParamDescription{the tolerance as a fraction of the bounding-box diagonal}
    \cgalParamType{`double`}
    \cgalParamDefault{0.001}
  \cgalParamNEnd
  \cgalParamNBegin{surface_error}
    \cgalParamDescription{how the distance between the mesh boundary and the surface is measured against
      the tolerance: the whole displacement of phi from its linear interpolation on each boundary face
      (`PARAMETRIC`), which bounds the two-sided Hausdorff distance, or only the surface's heights over
      the boundary triangles (`GEOMETRIC`, with a margin of 15%)}
    \cgalParamType{`Meccano_3::Surface_error`}
    \cgalParamDefault{`Meccano_3::Surface_error::PARAMETRIC`}
  \cgalParamNEnd
  \cgalParamNBegin{meccano_center}
    \cgalParamDescription{the centre of the cube, which must be inside the solid}
    \cgalParamType{`std::array<double,3>`}
    \cgalParamDefault{the sampled inside point farthest from the surface}
  \cgalParamNEnd
  \cgalParamNBegin{meccano_size}
    \cgalParamDescription{the edge length of the cube, or of each cube of a box meccano (recorded with the parametrization)}
    \cgalParamType{`double`}
    \cgalParamDefault{the largest cube at the centre inside the sphere free of the surface}
  \cgalParamNEnd
  \cgalParamNBegin{meccano_axes}
    \cgalParamDescription{the cube's axes: three orthonormal, right-handed vectors; they orient the
      partition (the first rotation tried)}
    \cgalParamType{`std::array<std::array<double,3>,3>`}
    \cgalParamDefault{the principal axes, or the coordinate axes when `principal_axes` is false}
  \cgalParamNEnd
  \cgalParamNBegin{meccano_cubes}
    \cgalParamDescription{the meccano as a block of n0 x n1 x n2 unit cubes along its three axes (a box
      meccano); {1, 1, 1} is the cube. The patches of the surface are balanced by the box's face areas.
      The parametrization is still given in [0,1]^3: the box scaled by 1/n_i along axis i. When given, it
      is the only meccano tried (with both partitions for a solid whose faces lie along three directions)}
    \cgalParamType{an array of three integers in [1, 64], such as `std::array<int,3>`, 4096 cubes at most}
    \cgalParamDefault{the meccanos of `Meccano_3::meccano_candidates()`, tried in turn}
  \cgalParamNEnd
  \cgalParamNBegin{box_elongation}
    \cgalParamDescription{the first meccano tried is a box for a solid whose longest extent along the axes is at
      least this many times the middle one, the cube otherwise (`Meccano_3::meccano_cubes_for()`)}
    \cgalParamType{`double`, at least 1}
    \cgalParamDefault{3}
  \cgalParamNEnd
  \cgalParamNBegin{meccano_attempts}
    \cgalParamDescription{how many meccanos of `Meccano_3::meccano_candidates()` may be tried: the next one is
      tried when the partition, a face map or the untangling fails, or when the mesh's minimum mean ratio
      is below `retry_quality`; the valid mesh of highest minimum quality is kept (the result's `attempts`
      lists them all). The visitor sees the stages after the placement once per meccano tried}
    \cgalParamType{`int`, at least 1}
    \cgalParamDefault{6}
  \cgalParamNEnd
  \cgalParamNBegin{retry_quality}
    \cgalParamDescription{a valid mesh whose minimum mean ratio is below this is made again on the next meccano}
    \cgalParamType{`double`}
    \cgalParamDefault{0.15}
  \cgalParamNEnd
  \cgalParamNBegin{principal_axes}
    \cgalParamDescription{whether the cube follows the solid's principal axes}
    \cgalParamType{`bool`}
    \cgalParamDefault{`true`}
  \cgalParamNEnd
  \cgalParamNBegin{max_level}
    \cgalParamDescription{no tetrahedron is bisected beyond this level (three levels halve the size);
      if the tolerance needs more, the status is `REFINEMENT_LIMIT_REACHED`}
    \cgalParamType{`int`}
    \cgalParamDefault{150 (50 halvings: the nested mesh's coordinates are exact doubles to level 156)}
  \cgalParamNEnd
  \cgalParamNBegin{max_tetrahedra}
    \cgalParamDescription{the refinement stops with `REFINEMENT_LIMIT_REACHED` beyond this many tetrahedra}
    \cgalParamType{`std::size_t`}
    \cgalParamDefault{50,000,000}
  \cgalParamNEnd
  \cgalParamNBegin{max_memory}
    \cgalParamDescription{the refinement stops with `REFINEMENT_LIMIT_REACHED` before the mesh would need more
      memory than this, in bytes (estimated per tetrahedron); 0: no limit but `max_tetrahedra`}
    \cgalParamType{`double`}
    \cgalParamDefault{three quarters of the machine's physical memory, or of a lower address-space or control-group limit}
  \cgalParamNEnd
  \cgalParamNBegin{max_sweeps}
    \cgalParamDescription{the most sweeps of the untangling and smoothing, in each of its runs (a run
      stops earlier once its sweeps stop removing inverted tetrahedra and raising the quality)}
    \cgalParamType{`int`}
    \cgalParamDefault{100}
  \cgalParamNEnd
  \cgalParamNBegin{boundary_sliding}
    \cgalParamDescription{whether boundary vertices slide on the surface during the optimization}
    \cgalParamType{`bool`}
    \cgalParamDefault{`true`}
  \cgalParamNEnd
  \cgalParamNBegin{sliding_sweeps}
    \cgalParamDescription{sweeps of the optimization over every vertex with the boundary sliding (the later
      ones visit only the vertices of the worst tetrahedra); each raises the mean quality a little, for
      0.1 to 0.3 s per 570,000 tetrahedra on two cores}
    \cgalParamType{`int`}
    \cgalParamDefault{5}
  \cgalParamNEnd
  \cgalParamNBegin{repair_rounds}
    \cgalParamDescription{how many times the tetrahedra still inverted, when the optimizer makes no more
      progress on them, are bisected and optimized again}
    \cgalParamType{`int`}
    \cgalParamDefault{3}
  \cgalParamNEnd
  \cgalParamNBegin{max_work}
    \cgalParamDescription{a bound on the optimizer's work, repairs included: its vertex visits, per vertex of
      the first mesh optimized (each meccano tried after the first may take `Meccano_3::defaults::retry_work`
      times the first one's visits); the optimization stops within one sweep of it, and tetrahedra it
      leaves inverted make the status `INVERTED_TETRAHEDRA`}
    \cgalParamType{`double`, at least 0}
    \cgalParamDefault{100 (the armadillo takes 8, CGAL's `part` 35)}
  \cgalParamNEnd
  \cgalParamNBegin{parametrization_map}
    \cgalParamDescription{receives, for every vertex of `c3t3`, its point of the unit cube [0,1]^3}
    \cgalParamType{a model of `WritablePropertyMap` with `C3T3::Vertex_handle` as key type and a point type
      constructible from three `double` as value type}
    \cgalParamDefault{none}
  \cgalParamNEnd
  \cgalParamNBegin{surface_map_output}
    \cgalParamDescription{receives the bijection phi between the cube's boundary and the surface}
    \cgalParamType{`Meccano_3::Cube_surface_map<Epick>*`}
    \cgalParamDefault{none}
  \cgalParamNEnd
  \cgalParamNBegin{stop_requested}
    \cgalParamDescription{asked between the stages and in the long ones (every refinement round, every sweep
      of the optimizer) whether the caller wants the run to stop: when it returns true, the run ends with
      `INTERRUPTED` (a signal handler can set the flag that it reads)}
    \cgalParamType{a callable `bool()`}
    \cgalParamDefault{never stop}
  \cgalParamNEnd
  \cgalParamNBegin{visitor}
    \cgalParamDescription{called after every stage with the stage and the figures so far}
    \cgalParamType{a callable `void(Meccano_3::Meccano_stage, const Meccano_3::Meccano_result&)`}
    \cgalParamDefault{`Meccano_3::Default_meccano_visitor`}
  \cgalParamNEnd
\cgalNamedParamsEnd

\returns the status and the figures of every stage (`Meccano_3::Meccano_result`)
*/
template <class TriangleMesh, class C3T3, class NamedParameters = Meccano_3::Named_parameters<bool, internal_np::all_default_t>>
Meccano_3::Meccano_result meccano_mesh_3(const TriangleMesh& surface, C3T3& c3t3,
                                         const NamedParameters& np = Meccano_3::parameters::default_values())
{
  try {
    return Meccano_3::internal::meccano_mesh_3_stages(surface, c3t3, np);
  } catch(const std::bad_alloc&) {
    c3t3.clear();
    Meccano_3::Meccano_result result;
    result.status = Meccano_3::Error_code::OUT_OF_MEMORY;
    result.message = "the memory ran out (an allocation failed): raise the tolerance, or lower max_memory so that "
                     "the refinement stops before";
    return result;
  }
}

} // namespace CGAL

#endif // CGAL_MECCANO_MESH_3_H
