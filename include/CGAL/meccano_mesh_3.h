// Copyright (c) 2026 The Meccano_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The meccano method: an adaptive tetrahedral mesh of a genus-zero solid and its volume
// parameterization onto a cube, from the solid's surface triangulation and a tolerance.

#ifndef CGAL_MECCANO_MESH_3_H
#define CGAL_MECCANO_MESH_3_H

#include <CGAL/license/Meccano_3.h>

#include <CGAL/Meccano_3/Meccano_mesh_3.h>
#include <CGAL/Meccano_3/Meccano_result.h>
#include <CGAL/Meccano_3/parameters.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Named_function_parameters.h>

namespace CGAL {

/*!
\ingroup PkgMeccano3Ref

meshes the solid bounded by `surface` with the meccano method and fills `c3t3` with the mesh; the
vertices' points on the cube [0,1]^3 (the volume parameterization) go to the named parameter
`parameterization_map`. The method works in seven steps:
1. place a cube (the meccano) inside the solid, with the solid's principal axes; an elongated solid
   gets a box instead, a block of cubes in the proportions of its extents along those axes (when a
   later stage fails on one meccano, or gives a poor minimum quality, other boxes are tried);
2. split the surface into six patches with the cube's face structure (conformalized mean curvature
   flow to a sphere, central projection onto the cube, repairs and straightened borders), and map each
   patch one-to-one onto its face with Floater's mean value parameterization: this is the bijection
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
   (keeping the mesh nested) and optimized again; when the minimum quality stays low, the worst
   tetrahedra are bisected and optimized around in the same way while it rises.

Every cell of the result is in subdomain 1 and every boundary facet carries the id of its cube face as
surface patch index (1 = +X, 2 = -X, 3 = +Y, 4 = -Y, 5 = +Z, 6 = -Z). The triangulation is valid but not
Delaunay: do not give it to Mesh_3's optimizers (`CGAL::tetrahedral_isotropic_remeshing()` accepts it).

The input is checked first (closed, manifold, one component, genus zero, no degenerate face, no
self-intersection); an inward orientation is fixed. Bad input, or a stage that fails, gives a status
other than `Meccano_3::Error_code::SUCCESS` with a message and leaves `c3t3` empty: the function
never aborts, and never returns a mesh with an inverted tetrahedron as a success.

\tparam TriangleMesh a model of `FaceListGraph`
\tparam C3T3 a `Mesh_complex_3_in_triangulation_3` of `Exact_predicates_inexact_constructions_kernel`'s
        points, its surface patch index made from `int`: `Meccano_3::Default_mesh_complex_3<Epick>::type`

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
  \cgalParamNBegin{cell_size}
    \cgalParamDescription{the largest edge length in the solid: a tetrahedron whose longest edge is longer than
      the size at its centroid is bisected (after the tolerance is met, with a local optimization around
      the new vertices) until none is left; both bounds then hold}
    \cgalParamType{a `double`, or a callable `double(const Point_3&)` of the point in the solid (in the
      surface's units, positive everywhere)}
    \cgalParamDefault{none: the sizes are those the tolerance needs}
  \cgalParamNEnd
  \cgalParamNBegin{meccano_center}
    \cgalParamDescription{the centre of the cube, which must be inside the solid}
    \cgalParamType{`std::array<double,3>`}
    \cgalParamDefault{the sampled inside point farthest from the surface}
  \cgalParamNEnd
  \cgalParamNBegin{meccano_size}
    \cgalParamDescription{the edge length of the cube, or of each cube of a box meccano (recorded with the parameterization)}
    \cgalParamType{`double`}
    \cgalParamDefault{the largest cube at the centre inside the sphere free of the surface}
  \cgalParamNEnd
  \cgalParamNBegin{meccano_axes}
    \cgalParamDescription{the cube's axes: three orthonormal, right-handed vectors (to 1e-9;
      `Meccano_3::Error_code::INVALID_PARAMETER` otherwise); they orient the partition (the first rotation tried)}
    \cgalParamType{`std::array<std::array<double,3>,3>`}
    \cgalParamDefault{the principal axes, or the coordinate axes when `principal_axes` is false}
  \cgalParamNEnd
  \cgalParamNBegin{meccano_cubes}
    \cgalParamDescription{the meccano as a block of n0 x n1 x n2 unit cubes along its three axes (a box
      meccano); {1, 1, 1} is the cube. The patches of the surface are balanced by the box's face areas.
      The parameterization is still given in [0,1]^3: the box scaled by 1/n_i along axis i. When given, it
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
    \cgalParamType{`int`, at least 0}
    \cgalParamDefault{3}
  \cgalParamNEnd
  \cgalParamNBegin{tolerance_retries}
    \cgalParamDescription{when no meccano gives a valid mesh, those that left tetrahedra inverted are tried
      again with the tolerance times `retry_tolerance_factor`, up to this many times: where the tangles
      form depends on how the refinement falls on the surface's sharpest features (the root of a thin
      ear), and a finer mesh falls differently; the result's `tolerance` is the one met}
    \cgalParamType{`int`, from 0 to 10}
    \cgalParamDefault{2}
  \cgalParamNEnd
  \cgalParamNBegin{retry_tolerance_factor}
    \cgalParamDescription{the factor each of the `tolerance_retries` applies to the tolerance: a smaller
      one changes the refinement more at each retry and makes more tetrahedra}
    \cgalParamType{`double`, in (0, 1)}
    \cgalParamDefault{`Meccano_3::defaults::retry_tolerance_factor` (0.8)}
  \cgalParamNEnd
  \cgalParamNBegin{quality_refinement_rounds}
    \cgalParamDescription{when the valid mesh kept has a minimum mean ratio below `retry_quality`, its worst
      tetrahedra are bisected, with those conformity needs, and the vertices around the new ones optimized,
      in rounds while the minimum rises, up to this many: where a thin part or a bend is crossed by too few
      tetrahedra the optimizer can only flatten them, and the bisection adds vertices there (new boundary
      vertices on the surface through phi). A round is kept when it raises the minimum and lowers the mean
      quality by 0.005 at most; otherwise it is undone and the next choice is tried (the tetrahedra below the
      lower of `retry_quality` and 1.5 times the minimum, then 1.2 times it, then all those at their
      vertices). The result's `quality_refinement` has its figures}
    \cgalParamType{`int`, at least 0}
    \cgalParamDefault{8}
  \cgalParamNEnd
  \cgalParamNBegin{max_work}
    \cgalParamDescription{a bound on the optimizer's work, repairs included: its vertex visits, per vertex of
      the first mesh optimized (each meccano tried after the first may take `Meccano_3::defaults::retry_work`
      times the first one's visits); the optimization stops within one sweep of it, and tetrahedra it
      leaves inverted make the status `INVERTED_TETRAHEDRA`}
    \cgalParamType{`double`, at least 0}
    \cgalParamDefault{100 (the armadillo takes 8, CGAL's `part` 35)}
  \cgalParamNEnd
  \cgalParamNBegin{parameterization_map}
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
  \cgalParamNBegin{input_diagnosis}
    \cgalParamDescription{the accepted diagnosis of `surface` by `Meccano_3::diagnose_surface_file()` or
      `Meccano_3::diagnose_surface()`, `surface` being the mesh it wrote: the input is then not checked again,
      only copied (a surface whose counts, triangles, closedness or Euler characteristic do not match the
      diagnosis gives `INVALID_PARAMETER`; a refused diagnosis gives its own status)}
    \cgalParamType{`Meccano_3::Surface_diagnosis`}
    \cgalParamDefault{none: the input is checked}
    \cgalParamExtra{\pre `surface` is the output of this diagnosis, unchanged}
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
  Meccano_3::Meccano_mesh_3<CGAL::Exact_predicates_inexact_constructions_kernel> mesh; // the package computes in doubles
  return mesh.build_into(surface, c3t3, np);
}

} // namespace CGAL

#endif // CGAL_MECCANO_MESH_3_H
