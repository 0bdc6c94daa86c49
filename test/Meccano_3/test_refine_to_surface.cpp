// Copyright (c) 2026 The Meccano_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Surface-driven refinement of the nested mesh: the criterion holds on every boundary face afterwards,
// the mesh stays conforming, and the limits do what they say.

#include "meccano_test_data.h"
#include "nested_mesh_checks.h"
#include "stress_shapes.h"

#include <CGAL/Meccano_3/Cube_surface_map.h>
#include <CGAL/Meccano_3/Meccano_placement.h>
#include <CGAL/Meccano_3/Surface_partition.h>
#include <CGAL/Meccano_3/internal/distance_to_triangle.h>
#include <CGAL/Meccano_3/refine_to_surface.h>
#include <CGAL/Meccano_3/voxel_polycube.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>

#include <gtest/gtest.h>

namespace {

using namespace meccano_test;
namespace M3 = CGAL::Meccano_3;
using namespace CGAL::Meccano_3::internal;

struct Mapped
{
  M3::Cube_surface_map<K> map;
  double diagonal = 0;
};

std::unique_ptr<Mapped> mapped(const Mesh& m)
{
  auto result = std::make_unique<Mapped>();
  const Arrays a = arrays_of(m);
  M3::Partition_options options;
  options.axes = M3::place_meccano<K>(m).axes;
  M3::Surface_partition partition;
  EXPECT_EQ(M3::partition_surface(a.points, a.triangles, partition, options).status, M3::Error_code::SUCCESS);
  EXPECT_EQ(result->map.build(partition).status, M3::Error_code::SUCCESS);
  const CGAL::Bbox_3 b = CGAL::Polygon_mesh_processing::bbox(m);
  result->diagonal = M3::internal::box_diagonal(b);
  return result;
}

// Checks the criterion on every boundary face of the leaves, from the map's side: each surface vertex
// is within the tolerance of (one of) the boundary faces whose cube triangle contains its cube point
// (a point on an edge of the boundary triangulation is in two), and phi at the faces' edge midpoints
// is within the tolerance of their planes.
void expect_within(const Nested_mesh& mesh, const M3::Cube_surface_map<K>& map, double tolerance, M3::Surface_error measure)
{
  std::size_t faces = 0, midpoints_beyond = 0;
  std::vector<double> best(map.surface_points().size(), INFINITY);
  mesh.for_each_leaf([&](Index e) {
    for(int j = 0; j < 4; ++j) {
      const int f = mesh.boundary_face_id(e, j);
      if(f == 0) continue;
      ++faces;
      const auto& v = mesh.element(e).vertices;
      const std::array<double, 3> c[3] = {mesh.point(v[(j + 1) % 4]), mesh.point(v[(j + 2) % 4]), mesh.point(v[(j + 3) % 4])};
      Vec3 q[3];
      for(int k = 0; k < 3; ++k) q[k] = map.to_surface(f, c[k]);
      const int a1 = face_plane_axis(f, 0), a2 = face_plane_axis(f, 1);
      auto orient = [&](const Vec3& p, const Vec3& r, const Vec3& s) {
        return (r[a1] - p[a1]) * (s[a2] - p[a2]) - (r[a2] - p[a2]) * (s[a1] - p[a1]);
      };
      const double area = orient(c[0], c[1], c[2]);
      map.for_each_vertex_in(f, c[0], c[1], c[2], M3::Cube_surface_map<K>::none, [&](std::uint32_t w) {
        const Vec3& p = map.surface_points()[w];
        double error;
        if(measure == M3::Surface_error::GEOMETRIC) {
          error = distance_to_triangle(p, q[0], q[1], q[2]);
        } else {
          const Vec3& x = map.cube_points()[w];
          const double l0 = orient(x, c[1], c[2]) / area, l1 = orient(c[0], x, c[2]) / area;
          error = norm(p - (l0 * q[0] + l1 * q[1] + (1. - l0 - l1) * q[2]));
        }
        best[w] = std::min(best[w], error);
      });
      Vec3 normal = cross(q[1] - q[0], q[2] - q[0]);
      normal = (1. / norm(normal)) * normal;
      for(int k = 0; k < 3; ++k) {
        const Vec3 gap = map.to_surface(f, 0.5 * (c[k] + c[(k + 1) % 3])) - 0.5 * (q[k] + q[(k + 1) % 3]);
        const double error = measure == M3::Surface_error::GEOMETRIC ? std::abs(dot(gap, normal)) : norm(gap);
        midpoints_beyond += error > tolerance * (1. + 1e-9);
      }
    }
  });
  EXPECT_GT(faces, 0u);
  const std::size_t uncovered = std::count(best.begin(), best.end(), INFINITY);
  EXPECT_EQ(uncovered, 0u) << "surface vertices in no boundary face";
  const std::size_t beyond = std::count_if(best.begin(), best.end(), [&](double e) { return e > tolerance * (1. + 1e-9); });
  EXPECT_EQ(beyond, 0u) << "surface vertices out of tolerance over " << faces << " boundary faces";
  EXPECT_EQ(midpoints_beyond, 0u);
}

TEST(RefineToSurface, CriterionHoldsOnEveryBoundaryFace)
{
  for(const Mesh& m : {accepted(ellipsoid(4, 2., 1., 0.6)), accepted_file("bear_bis.off")}) {
    const auto mapped_surface = mapped(m);
    for(M3::Surface_error measure : {M3::Surface_error::GEOMETRIC, M3::Surface_error::PARAMETRIC}) {
      Nested_mesh mesh;
      M3::Surface_refinement_options options;
      options.tolerance = 0.002 * mapped_surface->diagonal;
      options.measure = measure;
      const M3::Surface_refinement_report report = M3::refine_to_surface(mesh, mapped_surface->map, options);
      ASSERT_EQ(report.status, M3::Error_code::SUCCESS) << report.message;
      EXPECT_LE(report.max_error, options.tolerance);
      EXPECT_EQ(report.tetrahedra, mesh.number_of_leaves());
      EXPECT_GT(report.boundary_faces, 100u);
      expect_conforming(mesh);
      expect_within(mesh, mapped_surface->map, options.tolerance, measure);
      // No tetrahedron alone in the right angle at a cube edge.
      std::size_t wedges = 0;
      mesh.for_each_leaf([&](Index e) {
        int boundary = 0;
        for(int j = 0; j < 4; ++j) boundary += mesh.boundary_face_id(e, j) != 0;
        wedges += boundary >= 2;
      });
      EXPECT_EQ(wedges, 0u);
    }
  }
}

// A torus's polycube (8 cells across, its grid moved so that the surface gets its charts) refined
// until its boundary's image approximates the torus: the criterion holds on every boundary face of
// every square, and the mesh conforms. (By the geometric measure: the charts' maps distort so much
// that the parametric one takes millions of tetrahedra; see the benchmarks' history.)
TEST(RefineToSurface, CriterionHoldsOnAPolycube)
{
  const Mesh surface = surface_of(torus(2., 0.5, 64, 24));
  const Arrays a = arrays_of(surface);
  M3::Voxel_polycube_report voxels;
  const M3::Polycube polycube = M3::voxel_polycube(surface, voxels, 8, 8, {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}}, {0.31, 0.17, 0.43});
  ASSERT_EQ(voxels.status, M3::Error_code::SUCCESS) << voxels.message;
  M3::Polycube_partition partition;
  const auto charts = M3::partition_surface_onto_polycube(a.points, a.triangles, polycube, {voxels.axes, voxels.origin, voxels.cell_size}, partition);
  ASSERT_EQ(charts.status, M3::Error_code::SUCCESS) << charts.message;
  M3::Cube_surface_map<K> map;
  ASSERT_EQ(map.build(polycube, partition).status, M3::Error_code::SUCCESS);
  Nested_mesh mesh(polycube);
  M3::Surface_refinement_options options;
  options.tolerance = 0.002 * M3::internal::box_diagonal(CGAL::Polygon_mesh_processing::bbox(surface));
  options.measure = M3::Surface_error::GEOMETRIC;
  const M3::Surface_refinement_report report = M3::refine_to_surface(mesh, map, options);
  ASSERT_EQ(report.status, M3::Error_code::SUCCESS) << report.message;
  EXPECT_LE(report.max_error, options.tolerance);
  EXPECT_GT(report.boundary_faces, 2 * polycube.boundary().size()); // refined: the roots have two per square
  // The volumes of tetrahedra dozens of levels deep sum exactly only to rounding.
  expect_conforming(mesh, false, &polycube);
  expect_within(mesh, map, options.tolerance, options.measure);
}

TEST(RefineToSurface, ParametricMeasureRefinesMore)
{
  const auto s = mapped(accepted(star_blob(4)));
  M3::Surface_refinement_options options;
  options.tolerance = 0.003 * s->diagonal;
  Nested_mesh geometric, parametric;
  const auto g = M3::refine_to_surface(geometric, s->map, options);
  options.measure = M3::Surface_error::PARAMETRIC;
  const auto p = M3::refine_to_surface(parametric, s->map, options);
  EXPECT_GE(p.boundary_faces, g.boundary_faces);
}

TEST(RefineToSurface, RefusesACoarsenedMesh)
{
  const auto s = mapped(accepted(star_blob(4)));
  M3::Surface_refinement_options options;
  options.tolerance = 0.01 * s->diagonal;
  Nested_mesh mesh;
  mesh.refine_uniformly(4);
  mesh.for_each_leaf([&](Index e) { mesh.set_mark(e, -1); });
  ASSERT_GT(mesh.coarsen_marked(), 0u);
  const auto report = M3::refine_to_surface(mesh, s->map, options);
  EXPECT_EQ(report.status, M3::Error_code::INVALID_PARAMETER);
  EXPECT_NE(report.message.find("coarsened"), std::string::npos) << report.message;
}

// A stop between rounds leaves a conforming mesh whose report measures it: the leaves bisected in the
// last round were measured before the stop, so the report reads no error it has not computed.
TEST(RefineToSurface, StopLeavesAMeasuredConformingMesh)
{
  const auto s = mapped(accepted(star_blob(4)));
  M3::Surface_refinement_options options;
  options.tolerance = 0.002 * s->diagonal;
  Nested_mesh full;
  const auto complete = M3::refine_to_surface(full, s->map, options);
  ASSERT_EQ(complete.status, M3::Error_code::SUCCESS) << complete.message;
  ASSERT_GT(complete.rounds, 4);
  int calls = 0;
  options.stop_requested = [&] { return ++calls == 4; };
  Nested_mesh mesh;
  const auto report = M3::refine_to_surface(mesh, s->map, options);
  EXPECT_EQ(report.status, M3::Error_code::INTERRUPTED) << report.message;
  EXPECT_EQ(report.rounds, 4);
  EXPECT_EQ(report.tetrahedra, mesh.number_of_leaves());
  EXPECT_LT(report.tetrahedra, complete.tetrahedra);
  EXPECT_GT(report.max_error, options.tolerance) << "four rounds do not reach the tolerance";
  EXPECT_LT(report.max_error, 2 * s->diagonal);
  expect_conforming(mesh);
}

TEST(RefineToSurface, Limits)
{
  const auto s = mapped(accepted(star_blob(4)));
  M3::Surface_refinement_options options;
  options.tolerance = 0.002 * s->diagonal;
  {
    Nested_mesh mesh;
    options.max_level = 9;
    const auto report = M3::refine_to_surface(mesh, s->map, options);
    EXPECT_EQ(report.status, M3::Error_code::REFINEMENT_LIMIT_REACHED);
    EXPECT_LE(report.max_level, 9 + 3) << "only the closure of conformity and of the cube-edge wedges goes beyond";
    EXPECT_GT(report.max_error, options.tolerance);
    options.max_level = 150;
  }
  {
    Nested_mesh mesh;
    options.max_tetrahedra = 500;
    EXPECT_EQ(M3::refine_to_surface(mesh, s->map, options).status, M3::Error_code::REFINEMENT_LIMIT_REACHED);
    options.max_tetrahedra = 50000000;
  }
  {
    Nested_mesh mesh;
    options.max_edge_length = 0.1;
    ASSERT_EQ(M3::refine_to_surface(mesh, s->map, options).status, M3::Error_code::SUCCESS);
    double longest = 0;
    mesh.for_each_leaf([&](Index e) {
      const auto& v = mesh.element(e).vertices;
      for(int i = 0; i < 4; ++i)
        for(int j = i + 1; j < 4; ++j) longest = std::max(longest, norm(mesh.point(v[i]) - mesh.point(v[j])));
    });
    EXPECT_LE(longest, 0.1);
    options.max_edge_length = std::numeric_limits<double>::infinity();
  }
  {
    Nested_mesh free_mesh, graded;
    const auto report = M3::refine_to_surface(free_mesh, s->map, options);
    options.max_level_jump = 1;
    const auto limited = M3::refine_to_surface(graded, s->map, options);
    ASSERT_EQ(limited.status, M3::Error_code::SUCCESS);
    EXPECT_LE(limited.max_level_jump, 1);
    EXPECT_GE(limited.tetrahedra, report.tetrahedra);
    int jump = 0;
    graded.for_each_leaf([&](Index e) {
      for(Index n : graded.element(e).neighbors)
        if(n != Nested_mesh::none) jump = std::max(jump, std::abs(int(graded.element(n).level) - int(graded.element(e).level)));
    });
    EXPECT_EQ(jump, limited.max_level_jump) << "report " << report.max_level_jump << " tets " << limited.tetrahedra << " vs " << report.tetrahedra;
    expect_conforming(graded);
  }
  Nested_mesh mesh;
  options.tolerance = 0;
  EXPECT_EQ(M3::refine_to_surface(mesh, s->map, options).status, M3::Error_code::INVALID_PARAMETER);
}

} // namespace
