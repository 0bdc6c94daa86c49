// Copyright (c) 2026 The Meccano_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The surface half of the meccano: placement, the partition into six patches compatible with the
// cube, and the face maps, with every check, on CGAL's closed genus-zero models and generated shapes;
// the polycube of a solid of any genus.

#include "meccano_test_data.h"
#include "nested_mesh_checks.h"
#include "stress_shapes.h"

#include <CGAL/Meccano_3/Cube_surface_map.h>
#include <CGAL/Meccano_3/Meccano_placement.h>
#include <CGAL/Meccano_3/Polycube_surface_partition.h>
#include <CGAL/Meccano_3/Surface_partition.h>
#include <CGAL/Meccano_3/parameters.h>
#include <CGAL/Meccano_3/internal/cube_topology.h>
#include <CGAL/Meccano_3/voxel_polycube.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Side_of_triangle_mesh.h>

#include <gtest/gtest.h>

#include <numeric>
#include <set>
#include <tuple>
#include <random>

namespace {

using namespace meccano_test;
namespace M3 = CGAL::Meccano_3;
using namespace CGAL::Meccano_3::internal; // Vec3 and its operators

// Partitions and maps `m` and checks everything the map promises.
void expect_partition_and_maps(const Mesh& m, const std::string& name)
{
  const M3::Meccano_placement placement = M3::place_meccano<K>(m);
  ASSERT_GT(placement.size, 0.) << name;
  const CGAL::Side_of_triangle_mesh<Mesh, K> inside(m);
  EXPECT_EQ(inside(Point(placement.center[0], placement.center[1], placement.center[2])), CGAL::ON_BOUNDED_SIDE) << name;

  const Arrays a = arrays_of(m);
  M3::Partition_options options;
  options.axes = placement.axes;
  M3::Surface_partition partition;
  const M3::Partition_report report = M3::partition_surface(a.points, a.triangles, partition, options);
  ASSERT_EQ(report.status, M3::Error_code::SUCCESS) << name << ": " << report.message;
  ASSERT_TRUE(report.check.compatible) << name << ": " << report.check.problem;
  for(std::size_t c : report.check.patch_components) EXPECT_EQ(c, 1u) << name;
  EXPECT_EQ(report.check.corner_vertices, 8u) << name;
  EXPECT_GE(partition.triangles.size(), a.triangles.size()) << name;

  // The partition, checked again independently of the report.
  M3::internal::Triangle_surface s;
  s.points = partition.points;
  s.triangles = partition.triangles;
  ASSERT_TRUE(s.build_adjacency()) << name << ": the refined triangulation is a closed manifold";
  EXPECT_TRUE(M3::internal::check_partition(s, partition.patch).compatible) << name;

  M3::Cube_surface_map<K> map;
  const M3::Face_map_report maps = map.build(partition);
  ASSERT_EQ(maps.status, M3::Error_code::SUCCESS) << name << ": " << maps.message;
  EXPECT_EQ(maps.non_positive_triangles, 0u) << name;
  EXPECT_LT(maps.max_area_defect, 1e-9) << name << ": the six parameter triangulations tile the six squares";
  EXPECT_LT(maps.border_discrepancy, 1e-12) << name << ": both patches put a shared border at the same points";

  // Every vertex on the boundary of [0,1]^3 on its patch's face; the two ends of an edge between two
  // patches on the cube edge of their faces.
  const auto& cube = map.cube_points();
  for(std::size_t t = 0; t < map.triangles().size(); ++t) {
    const int f = map.patches()[t];
    for(auto v : map.triangles()[t]) EXPECT_EQ(cube[v][M3::internal::face_axis(f)], double(M3::internal::face_side(f))) << name;
  }
  M3::internal::Triangle_surface adjacency;
  adjacency.points = map.surface_points();
  adjacency.triangles = map.triangles();
  ASSERT_TRUE(adjacency.build_adjacency());
  std::size_t border_edges = 0, off_edge = 0;
  for(std::uint32_t h = 0; h < adjacency.opposite.size(); ++h) {
    const int f = map.patches()[h / 3], g = map.patches()[adjacency.opposite[h] / 3];
    if(f == g) continue;
    ++border_edges;
    for(auto v : {adjacency.source(h), adjacency.target(h)})
      off_edge += cube[v][M3::internal::face_axis(f)] != M3::internal::face_side(f) ||
                  cube[v][M3::internal::face_axis(g)] != M3::internal::face_side(g);
  }
  EXPECT_GT(border_edges, 0u) << name;
  EXPECT_EQ(off_edge, 0u) << name << ": the shared borders lie on the cube edges of both faces";

  // phi and its inverse: both ways at every vertex, and cube -> surface -> cube at random points.
  double worst_forward = 0, worst_inverse = 0, scale = 0;
  for(const auto& p : map.surface_points()) scale = std::max({scale, std::abs(p[0]), std::abs(p[1]), std::abs(p[2])});
  for(std::size_t v = 0; v < cube.size(); v += 3) {
    int f = 0;
    for(int axis = 0; axis < 3 && f == 0; ++axis)
      if(cube[v][axis] == 0. || cube[v][axis] == 1.) f = M3::internal::face_id(axis, cube[v][axis] == 1.);
    const auto p = map.to_surface(f, cube[v]);
    worst_forward = std::max(worst_forward, M3::internal::norm(p - map.surface_points()[v]));
    const auto& q = map.surface_points()[v];
    const M3::Cube_point c = map.to_cube(Point(q[0], q[1], q[2]));
    worst_inverse = std::max(worst_inverse, M3::internal::norm(c.point - cube[v]));
  }
  EXPECT_LT(worst_forward, 1e-9 * scale) << name;
  EXPECT_LT(worst_inverse, 1e-9) << name;
  std::mt19937 random(3);
  std::uniform_real_distribution<double> unit(0.01, 0.99);
  double worst_round_trip = 0;
  for(int k = 0; k < 200; ++k) {
    const int f = 1 + k % 6;
    Vec3 c;
    c[M3::internal::face_axis(f)] = M3::internal::face_side(f);
    c[M3::internal::face_plane_axis(f, 0)] = unit(random);
    c[M3::internal::face_plane_axis(f, 1)] = unit(random);
    const auto p = map.to_surface(f, c);
    const M3::Cube_point back = map.to_cube(Point(p[0], p[1], p[2]));
    worst_round_trip = std::max(worst_round_trip, M3::internal::norm(back.point - c));
  }
  // The closest point of a point on the surface is itself, up to the AABB tree's rounding.
  EXPECT_LT(worst_round_trip, 1e-6) << name;
}

// The crossings of a segment that starts on an edge of the parameter triangulation, walked from
// either triangle of the edge (the one the segment leaves at once too: rounding puts the start on
// either side), are those of every edge of the face it crosses.
void expect_crossings_from_either_side(const Mesh& m, const std::string& name)
{
  const Arrays a = arrays_of(m);
  M3::Partition_options options;
  options.axes = M3::place_meccano<K>(m).axes;
  M3::Surface_partition partition;
  ASSERT_EQ(M3::partition_surface(a.points, a.triangles, partition, options).status, M3::Error_code::SUCCESS) << name;
  M3::Cube_surface_map<K> map;
  ASSERT_EQ(map.build(partition).status, M3::Error_code::SUCCESS) << name;
  const auto& cube = map.cube_points();
  const auto& triangles = map.triangles();
  M3::internal::Triangle_surface adjacency;
  adjacency.points = map.surface_points();
  adjacency.triangles = triangles;
  ASSERT_TRUE(adjacency.build_adjacency());
  std::mt19937 random(5);
  std::uniform_real_distribution<double> unit(0.05, 0.95);
  std::size_t segments = 0, crossings = 0;
  for(std::uint32_t h = 0; h < adjacency.opposite.size(); h += 7) {
    const std::uint32_t t = h / 3, n = adjacency.opposite[h] / 3;
    const int f = map.patches()[t];
    if(map.patches()[n] != f) continue;
    const int u = face_plane_axis(f, 0), w = face_plane_axis(f, 1);
    auto orient = [&](const Vec3& p, const Vec3& q, const Vec3& r) { return face_orient(f, p, q, r); };
    const std::uint32_t p = adjacency.source(h), q = adjacency.target(h);
    const double x = unit(random);
    const Vec3 start = (1. - x) * cube[p] + x * cube[q];
    Vec3 end = start;
    end[u] = unit(random);
    end[w] = unit(random);
    // Every edge of the face the segment crosses, but the one it starts on.
    std::set<std::pair<std::uint32_t, std::uint32_t>> crossed;
    for(std::uint32_t k = 0; k < triangles.size(); ++k) {
      if(map.patches()[k] != f) continue;
      for(int i = 0; i < 3; ++i) {
        const std::uint32_t c = triangles[k][i], d = triangles[k][(i + 1) % 3];
        if(std::minmax(c, d) == std::minmax(p, q)) continue;
        const double sc = orient(start, end, cube[c]), sd = orient(start, end, cube[d]);
        const double ss = orient(cube[c], cube[d], start), se = orient(cube[c], cube[d], end);
        if(sc * sd < 0 && ss * se < 0 && -ss / (se - ss) > 1e-6) crossed.insert(std::minmax(c, d));
      }
    }
    for(std::uint32_t hint : {t, n}) {
      std::size_t found = 0;
      map.for_each_crossing(f, start, end, hint, [&](const Vec3&, double s) { found += s > 1e-6; });
      EXPECT_EQ(found, crossed.size()) << name << ": from triangle " << hint << " of the edge " << p << "-" << q;
    }
    ++segments;
    crossings += crossed.size();
  }
  EXPECT_GT(segments, 50u) << name;
  EXPECT_GT(crossings, segments) << name;
}

TEST(CubeSurfaceMap, CrossingsFromEitherSideOfAnEdge)
{
  expect_crossings_from_either_side(accepted(icosphere(3)), "sphere");
  expect_crossings_from_either_side(accepted(box(6)), "box");
}

class GenusZeroModel : public testing::TestWithParam<std::string>
{};

TEST_P(GenusZeroModel, PartitionedAndMapped) { expect_partition_and_maps(accepted_file(GetParam()), GetParam()); }

INSTANTIATE_TEST_SUITE_P(CGALData, GenusZeroModel, testing::ValuesIn(genus_zero_models()),
                         [](const testing::TestParamInfo<std::string>& info) { return model_test_name(info.param); });

TEST(SurfacePartition, GeneratedShapes)
{
  expect_partition_and_maps(accepted(icosphere(4)), "sphere");
  expect_partition_and_maps(accepted(ellipsoid(4, 3., 1., 0.5)), "ellipsoid");
  expect_partition_and_maps(accepted(star_blob(4)), "star blob");
  expect_partition_and_maps(accepted(box(6)), "box");
}

// A capsule of aspect 1:10 on a box of 10 x 1 x 1 cells: the patches' areas follow the box's faces
// (the ends 1, the sides 10), where the cube's partition gives each end a large share of the sides.
TEST(SurfacePartition, BoxPatchesFollowTheFaceAreas)
{
  const Mesh m = accepted(straight_tube(18., 1., 1.));
  const M3::Meccano_placement placement = M3::place_meccano<K>(m);
  EXPECT_NEAR(placement.extents[0] / placement.extents[1], 10., 0.1);
  const std::array<unsigned, 3> cubes = M3::meccano_cubes_for(placement.extents, M3::defaults::box_elongation);
  ASSERT_EQ(cubes, (std::array<unsigned, 3>{{10, 1, 1}}));
  const Arrays a = arrays_of(m);
  M3::Partition_options options;
  options.axes = placement.axes;
  options.face_areas = {1., 10., 10.};
  M3::Surface_partition partition;
  const M3::Partition_report report = M3::partition_surface(a.points, a.triangles, partition, options);
  ASSERT_EQ(report.status, M3::Error_code::SUCCESS) << report.message;
  std::array<double, 7> area{};
  for(std::size_t t = 0; t < partition.triangles.size(); ++t) {
    const auto& v = partition.triangles[t];
    area[partition.patch[t]] += 0.5 * norm(cross(partition.points[v[1]] - partition.points[v[0]],
                                                 partition.points[v[2]] - partition.points[v[0]]));
  }
  // Each end a face of area 1 out of 42; each side 10 of 42.
  const double total = std::accumulate(area.begin(), area.end(), 0.);
  for(int f = 1; f <= 6; ++f) {
    const double wanted = (f <= 2 ? 1. : 10.) / 42.;
    EXPECT_GT(area[f] / total, 0.5 * wanted) << "patch " << f;
    EXPECT_LT(area[f] / total, 2. * wanted) << "patch " << f;
  }
  EXPECT_GT(report.balance, 0.5);
  EXPECT_GT(report.stretch[0], 1.) << "the ends' cones on the flowed sphere narrowed";
}

TEST(MeccanoPlacement, BoxesForElongatedSolids)
{
  const double elongation = M3::defaults::box_elongation;
  EXPECT_EQ(M3::meccano_cubes_for({1., 1., 1.}, elongation), (std::array<unsigned, 3>{{1, 1, 1}}));
  EXPECT_EQ(M3::meccano_cubes_for({2.9, 1., 1.}, elongation), (std::array<unsigned, 3>{{1, 1, 1}}));
  EXPECT_EQ(M3::meccano_cubes_for({1., 5., 1.}, elongation), (std::array<unsigned, 3>{{1, 5, 1}}));
  // A flat blade: two cells across, one through the thickness.
  EXPECT_EQ(M3::meccano_cubes_for({10., 2., 0.3}, elongation), (std::array<unsigned, 3>{{10, 2, 1}}));
  // A flat disc is not elongated; at most 16 cells along an axis.
  EXPECT_EQ(M3::meccano_cubes_for({5., 5., 1.}, elongation), (std::array<unsigned, 3>{{1, 1, 1}}));
  EXPECT_EQ(M3::meccano_cubes_for({100., 1., 1.}, elongation), (std::array<unsigned, 3>{{16, 1, 1}}));
  // The candidates: the first choice, the cube, the box of the extents, then small blocks along the
  // longest axes, none twice.
  const auto c = M3::meccano_candidates({1., 3., 2.}, elongation, 10);
  const std::vector<std::array<unsigned, 3>> expected{{{1, 1, 1}}, {{1, 3, 2}}, {{1, 2, 1}}, {{1, 2, 2}}, {{2, 3, 2}}};
  EXPECT_EQ(c, expected);
  EXPECT_EQ(M3::meccano_candidates({1., 3., 2.}, elongation, 2).size(), 2u);
  // A box and its point of the solid: the cells' edge `size` along each axis.
  M3::Meccano_placement p;
  p.cubes = {3, 1, 2};
  p.size = 2.;
  EXPECT_EQ(p.to_solid({1., 1., 1.}), (std::array<double, 3>{{3., 1., 2.}}));
  EXPECT_EQ(p.face_cells(0), 2.);
  EXPECT_EQ(p.face_cells(2), 3.);
}

// The frame along the faces of a turned box of 3 x 2 x 1: its edges' directions, longest first, with
// every triangle aligned; a sphere's normals are aligned with no frame.
TEST(MeccanoPlacement, FrameAlongTheFaces)
{
  const Vec3 k = (1. / std::sqrt(14.)) * Vec3{1., 2., 3.};
  const double angle = 0.7;
  const Mesh m = accepted(turned(box_between(Point(0, 0, 0), Point(1, 3, 2)), k, angle));
  std::vector<Vec3> normals;
  std::vector<double> areas;
  M3::internal::face_normals(m, normals, areas);
  double aligned = 0;
  const std::array<Vec3, 3> axes =
    M3::internal::by_decreasing_extent(m, M3::internal::normal_aligned_axes(normals, areas, M3::place_meccano<K>(m).axes, aligned));
  EXPECT_EQ(aligned, 1.);
  const std::array<Vec3, 3> edges{rotated({0., 1., 0.}, k, angle), rotated({0., 0., 1.}, k, angle), rotated({1., 0., 0.}, k, angle)};
  for(int i = 0; i < 3; ++i) EXPECT_NEAR(std::abs(dot(axes[i], edges[i])), 1., 1e-9) << "axis " << i;
  EXPECT_NEAR(dot(cross(axes[0], axes[1]), axes[2]), 1., 1e-12) << "right-handed";
  const std::array<double, 3> extents = M3::internal::extents_along(m, axes);
  EXPECT_NEAR(extents[0], 3., 1e-9);
  EXPECT_NEAR(extents[1], 2., 1e-9);
  EXPECT_NEAR(extents[2], 1., 1e-9);

  const Mesh sphere = accepted(icosphere(4));
  normals.clear();
  areas.clear();
  M3::internal::face_normals(sphere, normals, areas);
  M3::internal::normal_aligned_axes(normals, areas, M3::place_meccano<K>(sphere).axes, aligned);
  EXPECT_LT(aligned, M3::defaults::face_alignment);
}

// The patches labelled by the normals: a box's are its six faces, cut at its edges and corners.
TEST(SurfacePartition, ByNormalsTheBoxFacesAreThePatches)
{
  const Mesh m = accepted(box_between(Point(0, 0, 0), Point(3, 2, 1)));
  const Arrays a = arrays_of(m);
  M3::Partition_options options;
  options.label_by_normals = true;
  M3::Surface_partition partition;
  const M3::Partition_report report = M3::partition_surface(a.points, a.triangles, partition, options);
  ASSERT_EQ(report.status, M3::Error_code::SUCCESS) << report.message;
  EXPECT_TRUE(report.by_normals);
  EXPECT_EQ(report.relabelled_triangles, 0u);
  EXPECT_EQ(report.flow_steps, 0) << "no flow to the sphere";
  for(std::size_t t = 0; t < partition.triangles.size(); ++t) {
    const auto& v = partition.triangles[t];
    const Vec3 n = cross(partition.points[v[1]] - partition.points[v[0]], partition.points[v[2]] - partition.points[v[0]]);
    const int f = partition.patch[t], axis = M3::internal::face_axis(f);
    EXPECT_GT(std::abs(n[axis]), 0.);
    EXPECT_EQ(n[axis] > 0, M3::internal::face_side(f) == 1) << "triangle " << t;
  }
  for(int c = 0; c < 8; ++c) {
    const Vec3& p = partition.points[partition.corners[c]];
    EXPECT_EQ(p, (Vec3{c & 1 ? 3. : 0., c & 2 ? 2. : 0., c & 4 ? 1. : 0.})) << "corner " << c;
  }
}

// The islands of a square spool's normals (a shaft between two flanges): each flange's inner face
// (its normal along the shaft) and rims are pieces of patches elsewhere. Keeping opposite patches
// apart, both orders give compatible partitions: the smallest pieces first make each flange whole
// the cap of its end; the largest first share each inner face out among the shaft's four sides.
TEST(SurfacePartition, IslandsMergedKeepingOppositesApart)
{
  const Arrays a = arrays_of(accepted(square_spool()));
  M3::internal::Triangle_surface s;
  s.points.assign(a.points.begin(), a.points.end());
  s.triangles = a.triangles;
  ASSERT_TRUE(s.build_adjacency());
  std::vector<double> area(s.triangles.size());
  for(std::uint32_t f = 0; f < s.triangles.size(); ++f) area[f] = s.area(f);
  const std::array<Vec3, 3> axes{{{1., 0., 0.}, {0., 1., 0.}, {0., 0., 1.}}};
  for(auto order : {M3::internal::Island_merge::SMALLEST_FIRST, M3::internal::Island_merge::LARGEST_FIRST}) {
    const bool smallest = order == M3::internal::Island_merge::SMALLEST_FIRST;
    std::vector<std::uint8_t> label(s.triangles.size());
    for(std::uint32_t f = 0; f < s.triangles.size(); ++f) label[f] = M3::internal::label_of_direction(axes, s.normal(f));
    M3::internal::merge_islands(s, area, label, order);
    const M3::Partition_check check = M3::internal::check_partition(s, label);
    ASSERT_TRUE(check.compatible) << check.problem << (smallest ? " (smallest first)" : " (largest first)");
    std::array<std::array<std::size_t, 7>, 2> on_inner_face{}; // per flange, triangles by patch
    for(std::uint32_t f = 0; f < s.triangles.size(); ++f) {
      const Vec3 n = s.normal(f), p = s.points[s.triangles[f][0]];
      if(n[1] == 0 && n[2] == 0 && std::abs(std::abs(p[0]) - 1.2) < 1e-12) ++on_inner_face[p[0] > 0][label[f]];
    }
    for(int flange = 0; flange < 2; ++flange) {
      const int cap = flange == 1 ? 1 : 2; // the patch of the flange's end
      if(smallest) {
        EXPECT_GT(on_inner_face[flange][cap], 0u) << "flange " << flange;
        for(int f = 1; f <= 6; ++f)
          if(f != cap) EXPECT_EQ(on_inner_face[flange][f], 0u) << "flange " << flange << ", patch " << f;
      } else {
        EXPECT_EQ(on_inner_face[flange][1] + on_inner_face[flange][2], 0u) << "flange " << flange;
        for(int f = 3; f <= 6; ++f) EXPECT_GT(on_inner_face[flange][f], 0u) << "flange " << flange << ", patch " << f;
      }
    }
  }
}

TEST(SurfacePartition, ChecksRefuseIncompatibleLabels)
{
  const Mesh m = accepted(icosphere(3));
  M3::internal::Triangle_surface s;
  const Arrays a = arrays_of(m);
  s.points.assign(a.points.begin(), a.points.end());
  s.triangles = a.triangles;
  ASSERT_TRUE(s.build_adjacency());
  // One patch only.
  EXPECT_FALSE(M3::internal::check_partition(s, std::vector<std::uint8_t>(s.triangles.size(), 1)).compatible);
  // Central projection onto the axes is compatible; swapping two opposite labels is not (the cube's
  // cyclic order at the corners breaks).
  std::vector<std::uint8_t> label(s.triangles.size());
  for(std::uint32_t f = 0; f < s.triangles.size(); ++f) {
    const Vec3 d = s.points[s.triangles[f][0]] + s.points[s.triangles[f][1]] + s.points[s.triangles[f][2]];
    int axis = 0;
    for(int k = 1; k < 3; ++k)
      if(std::abs(d[k]) > std::abs(d[axis])) axis = k;
    label[f] = static_cast<std::uint8_t>(M3::internal::face_id(axis, d[axis] > 0));
  }
  EXPECT_TRUE(M3::internal::check_partition(s, label).compatible);
  std::vector<std::uint8_t> swapped = label;
  for(auto& l : swapped) l = l == 1 ? 2 : l == 2 ? 1 : l;
  const M3::Partition_check c = M3::internal::check_partition(s, swapped);
  EXPECT_FALSE(c.compatible);
  EXPECT_FALSE(c.problem.empty());
  // Merging two adjacent patches leaves opposite patches in contact.
  std::vector<std::uint8_t> merged = label;
  for(auto& l : merged) l = l == 3 ? 1 : l;
  EXPECT_FALSE(M3::internal::check_partition(s, merged).compatible);
}

// The polycube of generated solids of genus 0 to 3: valid, of the solid's genus, its cells those
// inside less those cut off plus those added, and its Kuhn mesh conforming.
// The cells inside, found row by row, are those Side_of_triangle_mesh finds cell by cell: on a
// turned torus (every row crosses the surface inside triangles) and on a box whose faces hold rows,
// whose triangles' edges and vertices rows pass through, and whose faces hold cell centres (on the
// boundary: outside).
TEST(VoxelPolycube, InsideCellsRowByRowAsCellByCell)
{
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, CGAL::AABB_face_graph_triangle_primitive<Mesh>>>;
  auto compare = [](const std::string& name, const Mesh& surface, const std::array<double, 3>& origin, double h,
                    const std::array<int, 3>& n) {
    Tree tree(faces(surface).first, faces(surface).second, surface);
    const CGAL::Side_of_triangle_mesh<Mesh, K> inside(tree);
    M3::internal::Cell_grid grid(n);
    const std::size_t count = M3::internal::mark_inside_cells(surface, tree, inside, origin, h, n, grid);
    std::size_t expected = 0, differing = 0;
    for(std::size_t i = 0; i < grid.size(); ++i) {
      const M3::Polycube::Cell c = grid.cell(i);
      const Point centre(origin[0] + (c[0] + 0.5) * h, origin[1] + (c[1] + 0.5) * h, origin[2] + (c[2] + 0.5) * h);
      const bool in = inside(centre) == CGAL::ON_BOUNDED_SIDE;
      expected += in;
      differing += in != grid.full(i);
    }
    EXPECT_EQ(differing, 0u) << name;
    EXPECT_EQ(count, expected) << name;
    return count;
  };
  const Mesh torus_surface = surface_of(turned(torus(2., 0.5, 64, 24), {0., 0.6, 0.8}, 0.7));
  EXPECT_GT(compare("turned torus", torus_surface, {-3., -3., -3.}, 0.1, {60, 60, 60}), 5000u);
  const Mesh box_surface = surface_of(box_between(Point(0, 0, 0), Point(2, 2, 2)));
  // Centres at -1.2, -0.6, 0, 0.6, ...: rows in the planes y = 0 and z = 0, centres on the face x = 0;
  // inside, the 3 x 3 x 3 centres at 0.6, 1.2 and 1.8.
  EXPECT_EQ(compare("box, rows on its faces", box_surface, {-1.5, -1.5, -1.5}, 0.6, {8, 8, 8}), 27u);
  // Centres at -1.25, -0.75, ...: every row meets the faces x = 0 and x = 2 on a diagonal of their
  // triangles; inside, the 4 x 4 x 4 centres at 0.25 to 1.75.
  EXPECT_EQ(compare("box, rows on its edges", box_surface, {-1.5, -1.5, -1.5}, 0.5, {9, 9, 9}), 64u);
}

TEST(VoxelPolycube, GeneratedSolidsOfAnyGenus)
{
  const double pi = 3.14159265358979323846;
  auto moved = [](Soup s, double dx) {
    for(Point& p : s.points) p = Point(p.x() + dx, p.y(), p.z());
    return s;
  };
  const Soup ring = torus(1.5, 0.5, 64, 24);
  const std::vector<std::pair<std::string, std::pair<Mesh, int>>> solids{
    {"sphere", {surface_of(icosphere(3)), 0}},
    {"U-bent bar", {surface_of(bent_bar(2., 1., pi, 0.4)), 0}},
    {"torus", {surface_of(torus(2., 0.5, 64, 24)), 1}},
    {"trefoil knot tube", {surface_of(closed_tube(trefoil, 0.3, 240, 16)), 1}},
    {"two tori", {united(surface_of(moved(ring, -1.7)), surface_of(moved(ring, 1.7))), 2}},
    {"three tori", {united(united(surface_of(moved(ring, -3.4)), surface_of(ring)), surface_of(moved(ring, 3.4))), 3}}};
  for(const auto& [name, solid] : solids) {
    const auto& [surface, genus] = solid;
    M3::Voxel_polycube_report report;
    const M3::Polycube polycube = M3::voxel_polycube(surface, report);
    EXPECT_EQ(report.status, M3::Error_code::SUCCESS) << name << ": " << report.message;
    EXPECT_EQ(report.surface_genus, genus) << name;
    EXPECT_TRUE(report.check.is_valid()) << name;
    EXPECT_EQ(report.check.genus, genus) << name;
    EXPECT_EQ(polycube.cells().size(), report.inside_cells - report.removed_cells + report.added_cells) << name;
    EXPECT_EQ(report.check.cells, polycube.cells().size()) << name;
    Nested_mesh mesh(polycube);
    expect_conforming(mesh, true, &polycube);
  }
  // Along the axes of a turned torus, the polycube of the torus before the turn.
  const std::array<double, 3> k{1. / std::sqrt(14.), 2. / std::sqrt(14.), 3. / std::sqrt(14.)};
  Soup unit_vectors;
  unit_vectors.points = {Point(1, 0, 0), Point(0, 1, 0), Point(0, 0, 1)};
  const Soup turned_axes = turned(unit_vectors, k, 0.7);
  std::array<std::array<double, 3>, 3> axes;
  for(int a = 0; a < 3; ++a) axes[a] = {turned_axes.points[a].x(), turned_axes.points[a].y(), turned_axes.points[a].z()};
  M3::Voxel_polycube_report straight, along;
  const M3::Polycube upright = M3::voxel_polycube(surface_of(torus(2., 0.5, 64, 24)), straight);
  const M3::Polycube turned_back = M3::voxel_polycube(surface_of(turned(torus(2., 0.5, 64, 24), k, 0.7)), along, 8, 128, axes);
  EXPECT_EQ(along.status, M3::Error_code::SUCCESS) << along.message;
  EXPECT_EQ(along.axes, axes);
  EXPECT_EQ(along.resolution, straight.resolution);
  EXPECT_EQ(turned_back.cells(), upright.cells());
  for(int a = 0; a < 3; ++a) EXPECT_NEAR(along.origin[a], straight.origin[a], 1e-12);
  M3::Voxel_polycube_report skewed;
  axes[0][1] += 0.01;
  EXPECT_TRUE(M3::voxel_polycube(surface_of(torus(2., 0.5, 64, 24)), skewed, 8, 128, axes).cells().empty());
  EXPECT_EQ(skewed.status, M3::Error_code::INVALID_PARAMETER);

  // A handle thinner than the cells of the largest resolution allowed: a clear failure.
  M3::Voxel_polycube_report thin;
  M3::voxel_polycube(surface_of(torus(2., 0.04, 96, 8)), thin, 4, 16);
  EXPECT_EQ(thin.status, M3::Error_code::PLACEMENT_FAILED);
  EXPECT_EQ(thin.resolutions_tried, 3);
  EXPECT_NE(thin.message.find("no polycube of the surface's genus 1 up to 16 cells along the longest side"), std::string::npos)
    << thin.message;
}

// The charts of a partition onto a polycube, checked from the partition alone: every point on the
// input surface and the area kept; each chart one disk (connected, Euler characteristic 1) through
// its square's four corners; each border a path of edges from the corner of its first grid point
// to that of its second, with the charts of the two squares at its polycube edge on its two sides.
void expect_polycube_charts(const Mesh& surface, const M3::Polycube& polycube, const M3::Polycube_partition& p)
{
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, CGAL::AABB_face_graph_triangle_primitive<Mesh>>>;
  Tree tree(faces(surface).first, faces(surface).second, surface);
  double farthest = 0, area = 0;
  for(const auto& q : p.points) farthest = std::max(farthest, tree.squared_distance(Point(q[0], q[1], q[2])));
  EXPECT_LT(farthest, 1e-24);
  Triangle_surface s;
  for(const auto& q : p.points) s.points.push_back(q);
  s.triangles = p.triangles;
  ASSERT_TRUE(s.build_adjacency());
  for(std::uint32_t f = 0; f < s.triangles.size(); ++f) area += s.area(f);
  EXPECT_NEAR(area, CGAL::to_double(CGAL::Polygon_mesh_processing::area(surface)), 1e-9 * area);
  const std::size_t squares = polycube.boundary().size();
  ASSERT_EQ(p.chart.size(), p.triangles.size());
  std::vector<std::vector<std::uint32_t>> charts(squares);
  for(std::uint32_t f = 0; f < p.chart.size(); ++f) {
    ASSERT_LT(p.chart[f], squares);
    charts[p.chart[f]].push_back(f);
  }
  auto corner = [&](const M3::Polycube::Cell& c) {
    const auto at = std::lower_bound(p.corner_points.begin(), p.corner_points.end(), c, M3::Polycube::by_z_y_x);
    return at != p.corner_points.end() && *at == c ? p.corners[std::size_t(at - p.corner_points.begin())] : Triangle_surface::none;
  };
  std::size_t bad = 0;
  for(std::uint32_t q = 0; q < squares; ++q) {
    std::set<std::uint32_t> vertices, reached{charts[q].empty() ? 0u : charts[q][0]}, border;
    std::vector<std::uint32_t> stack(reached.begin(), reached.end());
    std::size_t halfedges_out = 0;
    for(std::uint32_t f : charts[q])
      for(int e = 0; e < 3; ++e) {
        vertices.insert(s.triangles[f][e]);
        if(p.chart[Triangle_surface::face(s.opposite[3 * f + e])] != q) ++halfedges_out, border.insert(s.triangles[f][e]);
      }
    while(!stack.empty()) {
      const std::uint32_t f = stack.back();
      stack.pop_back();
      for(int e = 0; e < 3; ++e) {
        const std::uint32_t g = Triangle_surface::face(s.opposite[3 * f + e]);
        if(p.chart[g] == q && reached.insert(g).second) stack.push_back(g);
      }
    }
    const long euler = long(vertices.size()) - long(3 * charts[q].size() + halfedges_out) / 2 + long(charts[q].size());
    bool corners_on_border = true;
    for(const auto& c : M3::internal::Polycube_boundary::corners(polycube, q)) corners_on_border = corners_on_border && border.count(corner(c)) == 1;
    bad += charts[q].empty() || reached.size() != charts[q].size() || euler != 1 || !corners_on_border;
  }
  EXPECT_EQ(bad, 0u);
  // Borders: one per polycube boundary edge (vertices + squares - edges = 2 - 2 genus).
  const int genus = polycube.check().genus;
  EXPECT_EQ(long(p.corner_points.size()) + long(squares) - long(p.borders.size()), 2 - 2 * genus);
  std::size_t broken = 0;
  for(const auto& b : p.borders) {
    M3::Polycube::Cell to = b.from;
    ++to[b.axis];
    broken += b.path.size() < 2 || b.path.front() != corner(b.from) || b.path.back() != corner(to);
    std::set<std::uint32_t> sides;
    for(std::size_t i = 0; i + 1 < b.path.size(); ++i) {
      std::uint32_t h = s.out_halfedge[b.path[i]];
      while(s.target(h) != b.path[i + 1] && s.next_around_source(h) != s.out_halfedge[b.path[i]]) h = s.next_around_source(h);
      if(s.target(h) != b.path[i + 1]) {
        ++broken;
        break;
      }
      sides.insert(p.chart[Triangle_surface::face(h)]);
      sides.insert(p.chart[Triangle_surface::face(s.opposite[h])]);
    }
    broken += sides.size() != 2;
  }
  EXPECT_EQ(broken, 0u);
}

// The charts mapped onto their squares: every parameter triangle in its chart's square and
// positively oriented there, the squares tiled, the two charts along a polycube edge meeting on it,
// and phi both ways at the vertices and at random points of random squares.
void expect_polycube_map(const M3::Polycube& polycube, const M3::Polycube_partition& partition, const std::string& name)
{
  M3::Cube_surface_map<K> map;
  const M3::Face_map_report maps = map.build(polycube, partition);
  ASSERT_EQ(maps.status, M3::Error_code::SUCCESS) << name << ": " << maps.message;
  EXPECT_EQ(maps.non_positive_triangles, 0u) << name;
  EXPECT_GT(maps.min_parameter_area, 0.) << name;
  EXPECT_LT(maps.max_area_defect, 1e-9) << name << ": each chart's parameter triangles tile its unit square";
  EXPECT_LT(maps.border_discrepancy, 1e-12) << name;
  EXPECT_EQ(std::accumulate(maps.patch_triangles.begin(), maps.patch_triangles.end(), std::size_t(0)), partition.triangles.size());
  const auto& squares = polycube.boundary();
  const auto& cube = map.cube_points();
  auto in_square = [&](std::uint32_t q, const Vec3& c) {
    const M3::Polycube::Square& s = squares[q];
    const int axis = M3::normal_axis(s.face);
    bool inside = c[axis] == s.cell[axis] + M3::face_coordinate(s.face);
    for(int a = 0; a < 3; ++a)
      if(a != axis) inside = inside && c[a] >= s.cell[a] && c[a] <= s.cell[a] + 1;
    return inside;
  };
  Triangle_surface adjacency;
  adjacency.points = map.surface_points();
  adjacency.triangles = map.triangles();
  ASSERT_TRUE(adjacency.build_adjacency());
  std::size_t outside = 0, off_edge = 0, wrong_face = 0;
  for(std::uint32_t t = 0; t < partition.triangles.size(); ++t) {
    wrong_face += map.patches()[t] != int(squares[partition.chart[t]].face);
    for(std::uint32_t v : partition.triangles[t]) outside += !in_square(partition.chart[t], cube[v]);
  }
  for(std::uint32_t h = 0; h < adjacency.opposite.size(); ++h) {
    const std::uint32_t q = partition.chart[h / 3], r = partition.chart[adjacency.opposite[h] / 3];
    if(q != r)
      for(std::uint32_t v : {adjacency.source(h), adjacency.target(h)}) off_edge += !in_square(q, cube[v]) || !in_square(r, cube[v]);
  }
  EXPECT_EQ(wrong_face, 0u) << name;
  EXPECT_EQ(outside, 0u) << name << ": every vertex of a chart in its square";
  EXPECT_EQ(off_edge, 0u) << name << ": the charts along a border meet on their squares' common edge";

  double scale = 0, worst_forward = 0, worst_inverse = 0, worst_round_trip = 0;
  for(const auto& p : map.surface_points()) scale = std::max({scale, std::abs(p[0]), std::abs(p[1]), std::abs(p[2])});
  for(std::uint32_t t = 0; t < partition.triangles.size(); t += 7) {
    const std::uint32_t v = partition.triangles[t][t % 3];
    worst_forward = std::max(worst_forward, norm(map.to_surface(map.patches()[t], cube[v]) - map.surface_points()[v]));
    const auto& q = map.surface_points()[v];
    worst_inverse = std::max(worst_inverse, norm(map.to_cube(Point(q[0], q[1], q[2])).point - cube[v]));
  }
  EXPECT_LT(worst_forward, 1e-9 * scale) << name;
  EXPECT_LT(worst_inverse, 1e-9) << name;
  std::mt19937 random(5);
  std::uniform_real_distribution<double> unit(0.01, 0.99);
  for(int k = 0; k < 300; ++k) {
    const M3::Polycube::Square& s = squares[random() % squares.size()];
    const int axis = M3::normal_axis(s.face);
    Vec3 c;
    for(int a = 0; a < 3; ++a) c[a] = a == axis ? s.cell[a] + M3::face_coordinate(s.face) : s.cell[a] + unit(random);
    const auto p = map.to_surface(int(s.face), c);
    const M3::Cube_point back = map.to_cube(Point(p[0], p[1], p[2]));
    worst_round_trip = std::max(worst_round_trip, norm(back.point - c));
    EXPECT_EQ(back.face, int(s.face)) << name;
  }
  EXPECT_LT(worst_round_trip, 1e-6) << name;
  // Against another polycube (one cell: charts beyond its six squares), refused, and nothing kept.
  const M3::Face_map_report other = map.build(M3::Polycube::block({1, 1, 1}), partition);
  EXPECT_EQ(other.status, M3::Error_code::INVALID_PARAMETER) << name;
  EXPECT_TRUE(map.cube_points().empty() && map.triangles().empty()) << name;
}

// Generated solids of genus 1 to 3 against their voxel polycubes of 8 to 32 cells on four grids
// (centred on the box, and moved by fractions of a cell): each result either valid charts, mapped
// onto their squares and the same bit for bit twice, or a failure that says why and gives nothing. The torus gets its charts at 8
// on the second grid (118 charts) and at 32 on the first; the others do not yet on any of these
// (see the benchmarks' history).
TEST(PolycubeSurfacePartition, ChartsOfSolidsOfAnyGenus)
{
  auto moved = [](Soup s, double dx) {
    for(Point& q : s.points) q = Point(q.x() + dx, q.y(), q.z());
    return s;
  };
  const Soup ring = torus(1.5, 0.5, 64, 24);
  const std::array<std::array<double, 3>, 3> identity{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
  const std::array<std::array<double, 3>, 4> shifts{{{0, 0, 0}, {0.31, 0.17, 0.43}, {-0.23, 0.37, -0.11}, {0.41, -0.29, 0.19}}};
  const std::vector<std::pair<std::string, Mesh>> solids{
    {"torus", surface_of(torus(2., 0.5, 64, 24))},
    {"two tori", united(surface_of(moved(ring, -1.7)), surface_of(moved(ring, 1.7)))},
    {"trefoil knot tube", surface_of(closed_tube(trefoil, 0.3, 240, 16))},
    {"three tori", united(united(surface_of(moved(ring, -3.4)), surface_of(ring)), surface_of(moved(ring, 3.4)))}};
  for(const auto& [name, surface] : solids) {
    std::vector<Vec3> points;
    std::vector<std::array<std::uint32_t, 3>> triangles;
    triangle_soup(surface, points, triangles);
    for(int resolution = 8; resolution <= 32; resolution *= 2)
    for(const auto& shift : shifts) {
      M3::Voxel_polycube_report voxels;
      const M3::Polycube polycube = M3::voxel_polycube(surface, voxels, resolution, resolution, identity, shift);
      if(voxels.status != M3::Error_code::SUCCESS) continue;
      const M3::Polycube_grid grid{voxels.axes, voxels.origin, voxels.cell_size};
      M3::Polycube_partition partition, again;
      const M3::Polycube_partition_report report = M3::partition_surface_onto_polycube(points, triangles, polycube, grid, partition);
      const std::string at = name + " at " + std::to_string(resolution) + ", shift " + std::to_string(shift[0]) + ": " + report.message;
      if(name == "torus" && ((resolution == 8 && shift == shifts[1]) || (resolution == 32 && shift == shifts[0])))
        EXPECT_EQ(report.status, M3::Error_code::SUCCESS) << at;
      if(report.status != M3::Error_code::SUCCESS) {
        EXPECT_EQ(report.status, M3::Error_code::PARTITION_FAILED) << at;
        EXPECT_FALSE(report.message.empty()) << at;
        EXPECT_TRUE(partition.points.empty() && partition.triangles.empty() && partition.chart.empty()) << at;
        continue;
      }
      EXPECT_EQ(report.charts, polycube.boundary().size()) << at;
      EXPECT_EQ(report.pieces, partition.corner_points.size()) << at;
      expect_polycube_charts(surface, polycube, partition);
      expect_polycube_map(polycube, partition, at);
      M3::partition_surface_onto_polycube(points, triangles, polycube, grid, again);
      EXPECT_TRUE(again.points == partition.points && again.triangles == partition.triangles && again.chart == partition.chart &&
                  again.corners == partition.corners) << at;
    }
  }
  // The sphere against the torus's polycube and grid: it does not separate the polycube's centres.
  M3::Voxel_polycube_report voxels;
  const Mesh torus_surface = surface_of(torus(2., 0.5, 64, 24));
  const M3::Polycube polycube = M3::voxel_polycube(torus_surface, voxels, 32, 32);
  std::vector<Vec3> points;
  std::vector<std::array<std::uint32_t, 3>> triangles;
  triangle_soup(surface_of(transformed(icosphere(4), [](const Point& q) { return Point(2 * q.x(), 2 * q.y(), 2 * q.z()); })), points, triangles);
  M3::Polycube_partition partition;
  const M3::Polycube_grid grid{voxels.axes, voxels.origin, voxels.cell_size};
  const auto wrong = M3::partition_surface_onto_polycube(points, triangles, polycube, grid, partition);
  EXPECT_EQ(wrong.status, M3::Error_code::PARTITION_FAILED);
  EXPECT_FALSE(wrong.message.empty());
  EXPECT_TRUE(partition.points.empty() && partition.chart.empty());
  const auto invalid = M3::partition_surface_onto_polycube(points, triangles, M3::Polycube({{0, 0, 0}, {1, 1, 0}}), grid, partition);
  EXPECT_EQ(invalid.status, M3::Error_code::INVALID_PARAMETER);
  // A grid moved by half a cell would leave inside cells in the block's outer layer: refused.
  M3::Voxel_polycube_report beyond;
  EXPECT_TRUE(M3::voxel_polycube(torus_surface, beyond, 8, 8, identity, {0.5, 0., 0.}).cells().empty());
  EXPECT_EQ(beyond.status, M3::Error_code::INVALID_PARAMETER);
  // Cells far too small for the surface (it would be cut into billions of pieces): refused.
  const auto tiny = M3::partition_surface_onto_polycube(points, triangles, polycube, {grid.axes, grid.origin, 1e-6}, partition);
  EXPECT_EQ(tiny.status, M3::Error_code::INVALID_PARAMETER);
  EXPECT_NE(tiny.message.find("more than 600 cells"), std::string::npos) << tiny.message;
}

} // namespace
