// Copyright (c) 2026 The Meccano_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The quality toolkit against hand-computed values, the boundary checks, and the C3T3 round trip.
// CGAL's own checks are on here, whatever the build type: the C3T3 is built through the TDS's
// low-level calls, whose preconditions only a Debug build of a user's program would check otherwise.
#undef NDEBUG
#undef CGAL_NDEBUG

#include "generated_shapes.h"

#include <CGAL/Meccano_3/mesh_quality.h>
#include <CGAL/Meccano_3/Tetrahedron_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Surface_mesh.h>

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

namespace {

using namespace meccano_test;
using CGAL::Meccano_3::mean_ratio;
using CGAL::Meccano_3::dihedral_angles;
using Tet = std::array<std::uint32_t, 4>;
using Soup3 = CGAL::Meccano_3::Tetrahedron_soup<Point>;

const double kuhn_quality = 12. * std::pow(0.5, 2. / 3.) / 10.;

std::array<Point, 4> regular()
{
  return {Point(1, 1, 1), Point(1, -1, -1), Point(-1, -1, 1), Point(-1, 1, -1)};
}

// The Kuhn (Freudenthal) triangulation of the cubes at the given integer corners: six tetrahedra
// per cube around its main diagonal, conforming across shared faces.
Soup3 kuhn_cubes(const std::vector<std::array<int, 3>>& corners)
{
  Soup3 s;
  std::map<std::array<int, 3>, std::uint32_t> index;
  auto vertex = [&](std::array<int, 3> p) {
    auto it = index.find(p);
    if(it != index.end()) return it->second;
    index[p] = static_cast<std::uint32_t>(s.points.size());
    s.points.emplace_back(p[0], p[1], p[2]);
    return static_cast<std::uint32_t>(s.points.size() - 1);
  };
  const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for(const auto& c : corners)
    for(const auto& p : perms) {
      std::array<int, 3> v0 = c, v1 = {c[0] + 1, c[1] + 1, c[2] + 1}, v2 = c, v3 = c;
      v2[p[0]] += 1;
      v2[p[1]] += 1;
      v3[p[0]] += 1;
      Tet t{vertex(v0), vertex(v1), vertex(v2), vertex(v3)};
      if(CGAL::orientation(s.points[t[0]], s.points[t[1]], s.points[t[2]], s.points[t[3]]) != CGAL::POSITIVE)
        std::swap(t[2], t[3]);
      s.tetrahedra.push_back(t);
    }
  s.boundary_triangles = CGAL::Meccano_3::boundary_faces(s.tetrahedra);
  for(const auto& tri : s.boundary_triangles) {
    // Patch id: the axis and side of the face's outward normal, as cube face ids 1..6.
    const auto n = CGAL::normal(s.points[tri[0]], s.points[tri[1]], s.points[tri[2]]);
    const double c[3] = {n.x(), n.y(), n.z()};
    int axis = 0;
    for(int i = 1; i < 3; ++i)
      if(std::abs(c[i]) > std::abs(c[axis])) axis = i;
    s.boundary_patches.push_back(2 * axis + (c[axis] > 0 ? 1 : 2));
  }
  return s;
}

TEST(MeanRatio, HandComputedValues)
{
  const auto r = regular();
  EXPECT_NEAR(mean_ratio(r[0], r[1], r[2], r[3]), 1., 1e-14);
  EXPECT_NEAR(mean_ratio(r[0], r[1], r[3], r[2]), -1., 1e-14) << "inverted tetrahedra are negative";
  EXPECT_NEAR(mean_ratio(Point(0, 0, 0), Point(1, 1, 1), Point(1, 0, 0), Point(1, 1, 0)), kuhn_quality, 1e-14);
  EXPECT_NEAR(kuhn_quality, 0.7560, 5e-5);
  EXPECT_EQ(mean_ratio(Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0), Point(1, 1, 0)), 0.);
  // A needle: q = 12 (3V)^(2/3) / sum l^2 with V = h/6 for the right corner tetrahedron of height h.
  const double h = 100.;
  const double expected = 12. * std::cbrt(0.25 * h * h) / (1 + 1 + h * h + 2 + (1 + h * h) * 2);
  EXPECT_NEAR(mean_ratio(Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0), Point(0, 0, h)), expected, 1e-15);
  // Invariant under scaling and translation.
  EXPECT_NEAR(mean_ratio(Point(5, 5, 5), Point(7, 5, 5), Point(5, 7, 5), Point(5, 5, 7)),
              mean_ratio(Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0), Point(0, 0, 1)), 1e-14);
}

TEST(DihedralAngles, HandComputedValues)
{
  const auto r = regular();
  for(double a : dihedral_angles(r[0], r[1], r[2], r[3]))
    EXPECT_NEAR(a, std::acos(1. / 3.) * 180. / M_PI, 1e-10);
  auto k = dihedral_angles(Point(0, 0, 0), Point(1, 1, 1), Point(1, 1, 0), Point(1, 0, 0));
  std::sort(k.begin(), k.end());
  const double expected[6] = {45, 45, 60, 90, 90, 90};
  for(int i = 0; i < 6; ++i) EXPECT_NEAR(k[i], expected[i], 1e-10);
  // The same angles for the inverted copy: the angles are geometric.
  auto inv = dihedral_angles(Point(0, 0, 0), Point(1, 1, 1), Point(1, 0, 0), Point(1, 1, 0));
  std::sort(inv.begin(), inv.end());
  for(int i = 0; i < 6; ++i) EXPECT_NEAR(inv[i], expected[i], 1e-10);
}

TEST(MeshQuality, KuhnCubeFigures)
{
  const Soup3 s = kuhn_cubes({{0, 0, 0}});
  const auto m = CGAL::Meccano_3::measure_mesh_quality(s.points, s.tetrahedra);
  EXPECT_EQ(m.tetrahedra, 6u);
  EXPECT_EQ(m.vertices, 8u);
  EXPECT_EQ(m.inverted, 0u);
  EXPECT_EQ(m.degenerate, 0u);
  EXPECT_TRUE(m.valid());
  EXPECT_NEAR(m.min_mean_ratio, kuhn_quality, 1e-14);
  EXPECT_NEAR(m.mean_mean_ratio, kuhn_quality, 1e-14);
  EXPECT_EQ(m.below_0_3, 0u);
  EXPECT_EQ(m.histogram[15], 6u); // 0.756 is in [0.75, 0.80)
  EXPECT_NEAR(m.min_dihedral_angle, 45., 1e-10);
  EXPECT_NEAR(m.max_dihedral_angle, 90., 1e-10);
}

TEST(MeshQuality, InvertedAndFlatTetrahedraAreCounted)
{
  const auto r = regular();
  std::vector<Point> pts(r.begin(), r.end());
  // Four points of the plane z = 0 for a flat tetrahedron.
  for(const Point& p : {Point(2, 2, 0), Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0)}) pts.push_back(p);
  const std::vector<Tet> tets = {{0, 1, 2, 3}, {0, 1, 3, 2}, {5, 6, 7, 4}};
  const auto m = CGAL::Meccano_3::measure_mesh_quality(pts, tets);
  EXPECT_EQ(m.tetrahedra, 3u);
  EXPECT_EQ(m.inverted, 1u);
  EXPECT_EQ(m.degenerate, 1u);
  EXPECT_FALSE(m.valid());
  EXPECT_NEAR(m.min_mean_ratio, -1., 1e-14);
  EXPECT_NEAR(m.mean_mean_ratio, 0., 1e-14);
  EXPECT_EQ(m.below_0_1, 2u);
  EXPECT_EQ(m.histogram[19], 1u);
  EXPECT_NEAR(m.min_dihedral_angle, 0., 1e-10);
  EXPECT_NEAR(m.max_dihedral_angle, 180., 1e-10);
}

TEST(BoundaryCheck, ClosedManifoldAndBrokenBoundaries)
{
  const Soup3 s = kuhn_cubes({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
  const auto b = CGAL::Meccano_3::check_boundary(s.points.size(), s.tetrahedra);
  EXPECT_TRUE(b.closed());
  EXPECT_TRUE(b.manifold());
  EXPECT_EQ(b.boundary_triangles, 2u * 14u); // an L of three unit squares per side: 14 unit squares
  EXPECT_EQ(b.components, 1u);
  // Two tetrahedra that touch at one edge only: the boundary is pinched there.
  std::vector<Point> pts = {Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0), Point(0, 0, 1),
                            Point(0, -1, 0), Point(0, 0, -1)};
  const auto edge = CGAL::Meccano_3::check_boundary(pts.size(), std::vector<Tet>{{0, 1, 2, 3}, {0, 1, 5, 4}});
  EXPECT_TRUE(edge.closed());
  EXPECT_FALSE(edge.manifold());
  EXPECT_EQ(edge.non_manifold_edges, 1u);
  // Three tetrahedra on one face: not a mesh.
  pts.push_back(Point(0.2, 0.2, 0.2));
  const auto three = CGAL::Meccano_3::check_boundary(pts.size(), std::vector<Tet>{{0, 1, 2, 3}, {0, 2, 1, 5}, {0, 1, 2, 6}});
  EXPECT_EQ(three.overshared_faces, 1u);
  EXPECT_FALSE(three.manifold());
}

TEST(HausdorffDistance, BoundaryAgainstSurface)
{
  using Mesh = CGAL::Surface_mesh<Point>;
  const Soup3 s = kuhn_cubes({{0, 0, 0}});
  const Soup cube = box(2);
  Mesh surface, shifted;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(cube.points, cube.polygons, surface);
  EXPECT_LT(CGAL::Meccano_3::two_sided_Hausdorff_distance(s.points, s.boundary_triangles, surface), 1e-12);
  const Soup moved = transformed(cube, [](const Point& p) { return Point(p.x() + 0.1, p.y(), p.z()); });
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(moved.points, moved.polygons, shifted);
  EXPECT_NEAR(CGAL::Meccano_3::two_sided_Hausdorff_distance(s.points, s.boundary_triangles, shifted), 0.1, 1e-9);
}

TEST(C3T3, RoundTripOfANonConvexMesh)
{
  using C3T3 = CGAL::Meccano_3::Default_mesh_complex_3<K>::type;
  const Soup3 s = kuhn_cubes({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 1, 1}});
  C3T3 c3t3;
  ASSERT_TRUE(CGAL::Meccano_3::tetrahedron_soup_to_c3t3(s, c3t3));
  EXPECT_EQ(c3t3.number_of_cells_in_complex(), s.tetrahedra.size());
  EXPECT_EQ(c3t3.number_of_facets_in_complex(), s.boundary_triangles.size());
  EXPECT_EQ(c3t3.triangulation().number_of_vertices(), s.points.size());
  for(auto c = c3t3.cells_in_complex_begin(); c != c3t3.cells_in_complex_end(); ++c)
    EXPECT_EQ(c->subdomain_index(), 1);

  Soup3 back;
  CGAL::Meccano_3::c3t3_to_tetrahedron_soup(c3t3, back);
  ASSERT_EQ(back.points.size(), s.points.size());
  ASSERT_EQ(back.tetrahedra.size(), s.tetrahedra.size());
  ASSERT_EQ(back.boundary_triangles.size(), s.boundary_triangles.size());
  // Same tetrahedra (as positively oriented point quadruples up to even permutations) and same
  // boundary triangles with the same patch ids, whatever the numbering.
  auto canonical_tets = [](const Soup3& m) {
    std::set<std::vector<double>> out;
    for(const auto& t : m.tetrahedra) {
      EXPECT_EQ(CGAL::orientation(m.points[t[0]], m.points[t[1]], m.points[t[2]], m.points[t[3]]), CGAL::POSITIVE);
      std::vector<std::array<double, 3>> p;
      for(auto v : t) p.push_back({m.points[v].x(), m.points[v].y(), m.points[v].z()});
      std::sort(p.begin(), p.end());
      std::vector<double> key;
      for(const auto& x : p) key.insert(key.end(), x.begin(), x.end());
      out.insert(key);
    }
    return out;
  };
  auto canonical_faces = [](const Soup3& m) {
    std::map<std::vector<double>, int> out;
    for(std::size_t i = 0; i < m.boundary_triangles.size(); ++i) {
      const auto& t = m.boundary_triangles[i];
      // Rotate so the lexicographically smallest point is first: keeps the orientation.
      std::array<std::array<double, 3>, 3> p;
      for(int k = 0; k < 3; ++k) p[k] = {m.points[t[k]].x(), m.points[t[k]].y(), m.points[t[k]].z()};
      std::rotate(p.begin(), std::min_element(p.begin(), p.end()), p.end());
      std::vector<double> key;
      for(const auto& x : p) key.insert(key.end(), x.begin(), x.end());
      out[key] = m.boundary_patches[i];
    }
    return out;
  };
  EXPECT_EQ(canonical_tets(back), canonical_tets(s));
  EXPECT_EQ(canonical_faces(back), canonical_faces(s));

  const auto q = CGAL::Meccano_3::measure_mesh_quality(c3t3);
  EXPECT_EQ(q.tetrahedra, s.tetrahedra.size());
  EXPECT_NEAR(q.min_mean_ratio, kuhn_quality, 1e-14);
}

TEST(C3T3, RefusesANonConformingSoup)
{
  using C3T3 = CGAL::Meccano_3::Default_mesh_complex_3<K>::type;
  Soup3 s;
  s.points = {Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0), Point(0, 0, 1), Point(0, 0, -1), Point(0.1, 0.1, 0.1)};
  s.tetrahedra = {{0, 1, 2, 3}, {0, 2, 1, 4}, {0, 1, 2, 5}};
  C3T3 c3t3;
  EXPECT_FALSE(CGAL::Meccano_3::tetrahedron_soup_to_c3t3(s, c3t3));
  EXPECT_EQ(c3t3.number_of_cells_in_complex(), 0u);
}

} // namespace
