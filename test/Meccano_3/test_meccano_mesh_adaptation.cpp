// Copyright (c) 2026 The Meccano_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The mesh object after meshing: refine() and coarsen() keep a valid, conforming mesh whose boundary
// stays within the tolerance of the input surface and whose parameterization stays a valid mesh of the
// cube; refining then coarsening gives the same mesh back bit for bit; cell_size bounds every edge.

#include "meccano_test_data.h"

#include <CGAL/Meccano_3/Meccano_mesh_3.h>
#include <CGAL/Meccano_3/mesh_quality.h>
#include <CGAL/meccano_mesh_3.h>

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

namespace {

using namespace meccano_test;
namespace M3 = CGAL::Meccano_3;
using Meccano_mesh = M3::Meccano_mesh_3<K>;

// Everything a mesh must be after any call: valid (exact orientation), conforming and closed, its
// boundary within the tolerance of the input surface (measured on the input, both ways), its
// parameterization a valid mesh of the cube with the boundary vertices on their faces.
void expect_valid(const Meccano_mesh& mesh, const Mesh& surface, const std::string& what)
{
  const M3::Tetrahedron_soup<K::Point_3> soup = mesh.tetrahedron_soup();
  const M3::Mesh_quality q = M3::measure_mesh_quality(soup.points, soup.tetrahedra);
  EXPECT_EQ(q.inverted + q.degenerate, 0u) << what;
  const M3::Boundary_check b = M3::check_boundary(soup.points.size(), soup.tetrahedra);
  EXPECT_TRUE(b.closed() && b.manifold()) << what;
  EXPECT_EQ(b.overshared_faces, 0u) << what << ": a face of three tetrahedra";
  EXPECT_EQ(b.components, 1u) << what;
  EXPECT_EQ(b.boundary_triangles, soup.boundary_triangles.size()) << what << ": a hanging vertex leaves a face unmatched";
  EXPECT_LE(M3::two_sided_Hausdorff_distance(soup.points, soup.boundary_triangles, surface, 20000),
            mesh.result().tolerance)
    << what;
  const std::vector<K::Point_3> cube = mesh.cube_points();
  const M3::Mesh_quality pq = M3::measure_mesh_quality(cube, soup.tetrahedra);
  EXPECT_EQ(pq.inverted + pq.degenerate, 0u) << what << ": the parameterization is a valid mesh of the cube";
  for(std::size_t t = 0; t < soup.boundary_triangles.size(); ++t) {
    const int f = soup.boundary_patches[t];
    for(auto v : soup.boundary_triangles[t]) EXPECT_EQ(cube[v][(f - 1) / 2], f % 2 ? 1. : 0.) << what;
  }
}

// The tetrahedra whose centroid is within `radius` of `p`.
std::vector<std::uint32_t> near(const Meccano_mesh& mesh, const K::Point_3& p, double radius)
{
  std::vector<std::uint32_t> cells;
  for(std::uint32_t t = 0; t < mesh.number_of_tetrahedra(); ++t) {
    const auto& q = mesh.tetrahedra()[t];
    const auto c = CGAL::centroid(mesh.point(q[0]), mesh.point(q[1]), mesh.point(q[2]), mesh.point(q[3]));
    if(CGAL::squared_distance(c, p) < radius * radius) cells.push_back(t);
  }
  return cells;
}

struct Snapshot
{
  M3::Tetrahedron_soup<K::Point_3> soup;
  std::vector<K::Point_3> cube;
  bool operator==(const Snapshot& o) const
  {
    return soup.points == o.soup.points && soup.tetrahedra == o.soup.tetrahedra && cube == o.cube &&
           soup.boundary_triangles == o.soup.boundary_triangles && soup.boundary_patches == o.soup.boundary_patches;
  }
};
Snapshot snapshot(const Meccano_mesh& m) { return {m.tetrahedron_soup(), m.cube_points()}; }

TEST(MeccanoMeshAdaptation, RefineNearABoundaryPointStaysValidAndWithinTolerance)
{
  const Mesh surface = accepted(star_blob(4));
  Meccano_mesh mesh;
  ASSERT_TRUE(mesh.build(surface, M3::parameters::relative_tolerance(0.004)).success());
  expect_valid(mesh, surface, "built");
  const K::Point_3 p = surface.point(*vertices(surface).begin());
  for(int k = 1; k <= 3; ++k) {
    const std::size_t before = mesh.number_of_tetrahedra();
    const std::vector<std::uint32_t> cells = near(mesh, p, 0.3);
    ASSERT_FALSE(cells.empty());
    const M3::Adaptation_report r = mesh.refine(cells);
    ASSERT_TRUE(r.success()) << r.message;
    EXPECT_GT(mesh.number_of_tetrahedra(), before + cells.size() - 1) << "each marked tetrahedron is bisected";
    EXPECT_EQ(r.tetrahedra_after, mesh.number_of_tetrahedra());
    for(std::uint32_t t = 0; t < mesh.number_of_tetrahedra(); ++t) EXPECT_LE(mesh.generation(t), std::uint32_t(k));
    expect_valid(mesh, surface, "refinement " + std::to_string(k));
  }
}

TEST(MeccanoMeshAdaptation, RefineThenCoarsenGivesTheSameMeshBitForBit)
{
  const Mesh surface = accepted(ellipsoid(3, 2., 1., 0.7));
  Meccano_mesh mesh;
  ASSERT_TRUE(mesh.build(surface, M3::parameters::relative_tolerance(0.004)).success());
  std::vector<Snapshot> steps{snapshot(mesh)};
  const K::Point_3 p(1.5, 0.3, 0.2);
  for(int k = 1; k <= 3; ++k) {
    ASSERT_TRUE(mesh.refine(near(mesh, p, 0.6)).success());
    steps.push_back(snapshot(mesh));
    EXPECT_FALSE(steps[k] == steps[k - 1]);
  }
  for(int k = 3; k >= 1; --k) {
    const M3::Adaptation_report r = mesh.coarsen([&](std::uint32_t t) { return mesh.generation(t) == std::uint32_t(k); });
    ASSERT_TRUE(r.success()) << r.message;
    EXPECT_TRUE(snapshot(mesh) == steps[k - 1]) << "coarsening refinement " << k;
    expect_valid(mesh, surface, "coarsened back to step " + std::to_string(k - 1));
  }
}

TEST(MeccanoMeshAdaptation, CoarseningNeverGoesBelowTheBuiltMesh)
{
  const Mesh surface = accepted(icosphere(3));
  Meccano_mesh mesh;
  ASSERT_TRUE(mesh.build(surface, M3::parameters::relative_tolerance(0.004)).success());
  const Snapshot built = snapshot(mesh);
  M3::Adaptation_report r = mesh.coarsen([](std::uint32_t) { return true; });
  EXPECT_TRUE(r.success());
  EXPECT_TRUE(snapshot(mesh) == built) << "the tolerance needs every bisection of build()";
  // Coarsening everything after a refinement undoes that refinement, nothing more.
  ASSERT_TRUE(mesh.refine(near(mesh, K::Point_3(0, 0, 0), 0.5)).success());
  r = mesh.coarsen([](std::uint32_t) { return true; });
  EXPECT_TRUE(r.success());
  EXPECT_TRUE(snapshot(mesh) == built);
}

TEST(MeccanoMeshAdaptation, SameCallsGiveTheSameMesh)
{
  const Mesh surface = accepted(star_blob(3));
  Snapshot runs[2];
  for(Snapshot& s : runs) {
    Meccano_mesh mesh;
    ASSERT_TRUE(mesh.build(surface, M3::parameters::relative_tolerance(0.005)).success());
    ASSERT_TRUE(mesh.refine([&](std::uint32_t t) { return t % 5 == 0; }).success());
    // Only some tetrahedra around a bisected edge: those bisections stay.
    ASSERT_TRUE(mesh.coarsen([&](std::uint32_t t) { return t % 3 == 0; }).success());
    expect_valid(mesh, surface, "partly coarsened");
    s = snapshot(mesh);
  }
  EXPECT_TRUE(runs[0] == runs[1]);
}

TEST(MeccanoMeshAdaptation, AnEmptyMeshRefusesToChange)
{
  Meccano_mesh mesh;
  EXPECT_EQ(mesh.refine(std::vector<std::uint32_t>{0}).status, M3::Error_code::INVALID_PARAMETER);
  EXPECT_EQ(mesh.coarsen(std::vector<std::uint32_t>{0}).status, M3::Error_code::INVALID_PARAMETER);
  // A failed build leaves the mesh empty too.
  Mesh open;
  EXPECT_FALSE(mesh.build(open).success());
  EXPECT_TRUE(mesh.empty());
}

double longest_edge(const M3::Tetrahedron_soup<K::Point_3>& soup)
{
  double longest = 0;
  for(const auto& q : soup.tetrahedra)
    for(int i = 0; i < 4; ++i)
      for(int j = i + 1; j < 4; ++j) longest = std::max(longest, std::sqrt(CGAL::squared_distance(soup.points[q[i]], soup.points[q[j]])));
  return longest;
}

TEST(MeccanoMeshAdaptation, CellSizeBoundsEveryEdgeAndKeepsTheTolerance)
{
  const Mesh surface = accepted(icosphere(3));
  Meccano_mesh coarse;
  ASSERT_TRUE(coarse.build(surface, M3::parameters::relative_tolerance(0.004)).success());
  const double without = longest_edge(coarse.tetrahedron_soup());
  const double h = 0.4 * without;
  Meccano_mesh mesh;
  const M3::Meccano_result r = mesh.build(surface, M3::parameters::relative_tolerance(0.004).cell_size(h));
  ASSERT_TRUE(r.success()) << r.message;
  EXPECT_LE(longest_edge(mesh.tetrahedron_soup()), h);
  EXPECT_GT(mesh.number_of_tetrahedra(), 2 * coarse.number_of_tetrahedra());
  expect_valid(mesh, surface, "cell_size");
  // Through meccano_mesh_3() too.
  M3::Default_mesh_complex_3<K>::type c3t3;
  ASSERT_TRUE(CGAL::meccano_mesh_3(surface, c3t3, M3::parameters::relative_tolerance(0.004).cell_size(h)).success());
  M3::Tetrahedron_soup<K::Point_3> soup;
  M3::c3t3_to_tetrahedron_soup(c3t3, soup);
  EXPECT_LE(longest_edge(soup), h);
  EXPECT_EQ(soup.tetrahedra.size(), mesh.number_of_tetrahedra());
}

TEST(MeccanoMeshAdaptation, GradedCellSizeIsFollowed)
{
  // Fine at the centre, coarse outwards: h(p) = 0.04 + 0.2 |p|, on the unit sphere (a loose
  // tolerance, so that the field decides the sizes).
  const Mesh surface = accepted(icosphere(4));
  auto field = [](const K::Point_3& p) { return 0.04 + 0.2 * std::sqrt(CGAL::squared_distance(p, K::Point_3(CGAL::ORIGIN))); };
  Meccano_mesh mesh;
  const M3::Meccano_result r = mesh.build(surface, M3::parameters::relative_tolerance(0.01).cell_size(field));
  ASSERT_TRUE(r.success()) << r.message;
  expect_valid(mesh, surface, "graded");
  const M3::Tetrahedron_soup<K::Point_3> soup = mesh.tetrahedron_soup();
  // The mean edge length in bands of distance from the centre, against the field at the band's middle.
  std::map<int, std::pair<double, int>> bands;
  for(const auto& q : soup.tetrahedra)
    for(int i = 0; i < 4; ++i)
      for(int j = i + 1; j < 4; ++j) {
        const K::Point_3 m = CGAL::midpoint(soup.points[q[i]], soup.points[q[j]]);
        const double length = std::sqrt(CGAL::squared_distance(soup.points[q[i]], soup.points[q[j]]));
        EXPECT_LE(length, field(m) * 1.6) << "an edge is far longer than the field at its middle";
        auto& band = bands[int(5 * std::sqrt(CGAL::squared_distance(m, K::Point_3(CGAL::ORIGIN))))];
        band.first += length;
        ++band.second;
      }
  ASSERT_GE(bands.size(), 4u);
  for(const auto& [band, sum] : bands) {
    if(band >= 5) continue; // the last band is cut by the surface
    const double mean = sum.first / sum.second, h = 0.04 + 0.2 * (band + 0.5) / 5;
    EXPECT_LE(mean, 2 * h) << "band " << band;
    EXPECT_GE(mean, h / 2) << "band " << band;
  }
}

} // namespace
