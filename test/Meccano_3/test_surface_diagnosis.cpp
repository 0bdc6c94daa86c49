// Copyright (c) 2026 The Meccano_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The input check: verdicts and figures on generated shapes and on CGAL's real bad inputs.

#include "generated_shapes.h"

#include <CGAL/Meccano_3/surface_diagnosis.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>

#include <gtest/gtest.h>

#include <fstream>
#include <string>

namespace {

using namespace meccano_test;
using CGAL::Meccano_3::Error_code;
using CGAL::Meccano_3::Surface_diagnosis;
using Mesh = CGAL::Surface_mesh<Point>;

Surface_diagnosis diagnose(const Soup& s, Mesh& out)
{
  return CGAL::Meccano_3::diagnose_polygon_soup(s.points, s.polygons, out);
}

Surface_diagnosis diagnose(const Soup& s)
{
  Mesh out;
  return diagnose(s, out);
}

Surface_diagnosis diagnose_file(const std::string& name, Mesh& out)
{
  return CGAL::Meccano_3::diagnose_surface_file(std::string(MECCANO_DATA_DIR) + "/" + name, out);
}

Soup reversed(Soup s)
{
  for(auto& p : s.polygons) std::reverse(p.begin(), p.end());
  return s;
}

// Two soups side by side; `shared` pairs identify vertices of the second with vertices of the first.
Soup joined(const Soup& a, Soup b, const Point& offset, const std::vector<std::pair<std::size_t, std::size_t>>& shared = {})
{
  Soup s = a;
  std::vector<std::size_t> index(b.points.size());
  for(std::size_t i = 0; i < b.points.size(); ++i) {
    index[i] = s.points.size();
    s.points.emplace_back(b.points[i].x() + offset.x(), b.points[i].y() + offset.y(), b.points[i].z() + offset.z());
  }
  for(const auto& [in_b, in_a] : shared) index[in_b] = in_a;
  for(auto p : b.polygons) {
    for(auto& v : p) v = index[v];
    s.polygons.push_back(p);
  }
  return s;
}

Soup tetrahedron_soup()
{
  Soup s;
  s.points = {Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0), Point(0, 0, 1)};
  s.polygons = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  return s;
}

TEST(SurfaceDiagnosis, SphereIsAccepted)
{
  Mesh out;
  const Surface_diagnosis d = diagnose(icosphere(3), out);
  EXPECT_EQ(d.status, Error_code::SUCCESS) << d.message;
  EXPECT_EQ(d.vertices, 642u);
  EXPECT_EQ(d.faces, 1280u);
  EXPECT_EQ(d.edges, 1920u);
  EXPECT_EQ(d.genus, 0);
  EXPECT_EQ(d.components, 1u);
  EXPECT_FALSE(d.reversed_inward_orientation);
  EXPECT_EQ(num_faces(out), 1280u);
  EXPECT_TRUE(CGAL::Polygon_mesh_processing::is_outward_oriented(out));
}

TEST(SurfaceDiagnosis, EllipsoidAndStarBlobAreAccepted)
{
  EXPECT_EQ(diagnose(ellipsoid(3, 2., 1., 0.5)).status, Error_code::SUCCESS);
  EXPECT_EQ(diagnose(star_blob(4)).status, Error_code::SUCCESS);
}

TEST(SurfaceDiagnosis, InwardSurfaceIsReversedAndSaidSo)
{
  Mesh out;
  const Surface_diagnosis d = diagnose(reversed(icosphere(2)), out);
  ASSERT_EQ(d.status, Error_code::SUCCESS) << d.message;
  EXPECT_TRUE(d.reversed_inward_orientation);
  EXPECT_FALSE(d.notes.empty());
  EXPECT_TRUE(CGAL::Polygon_mesh_processing::is_outward_oriented(out));
}

TEST(SurfaceDiagnosis, InconsistentFacesAreFlipped)
{
  Soup s = icosphere(2);
  for(std::size_t i = 0; i < s.polygons.size(); i += 3) std::reverse(s.polygons[i].begin(), s.polygons[i].end());
  Mesh out;
  const Surface_diagnosis d = diagnose(s, out);
  ASSERT_EQ(d.status, Error_code::SUCCESS) << d.message;
  EXPECT_GT(d.reoriented_polygons, 0u);
  EXPECT_TRUE(CGAL::Polygon_mesh_processing::is_outward_oriented(out));
}

TEST(SurfaceDiagnosis, TorusHasGenusOne)
{
  Mesh out;
  const Surface_diagnosis d = diagnose(torus(2., 0.5, 24, 12), out);
  EXPECT_EQ(d.status, Error_code::NONZERO_GENUS);
  EXPECT_EQ(d.genus, 1);
  EXPECT_NE(d.message.find("genus 1"), std::string::npos) << d.message;
  EXPECT_EQ(num_vertices(out), 0u) << "nothing is built from a refused input";
}

TEST(SurfaceDiagnosis, OpenBoxIsNotClosed)
{
  const Surface_diagnosis d = diagnose(box(4, true));
  EXPECT_EQ(d.status, Error_code::NOT_CLOSED);
  EXPECT_EQ(d.border_edges, 16u);
  EXPECT_EQ(d.border_cycles, 1u);
  EXPECT_NE(d.message.find("16 border edges"), std::string::npos) << d.message;
}

TEST(SurfaceDiagnosis, ClosedBoxIsAccepted)
{
  const Surface_diagnosis d = diagnose(box(3));
  EXPECT_EQ(d.status, Error_code::SUCCESS) << d.message;
  EXPECT_EQ(d.faces, 6u * 9u * 2u);
}

TEST(SurfaceDiagnosis, TwoSpheresAreTwoComponents)
{
  const Surface_diagnosis apart = diagnose(joined(icosphere(1), icosphere(1), Point(3, 0, 0)));
  EXPECT_EQ(apart.status, Error_code::SEVERAL_COMPONENTS);
  EXPECT_EQ(apart.components, 2u);
  EXPECT_EQ(apart.self_intersecting_pairs, 0u);
  const Surface_diagnosis overlapping = diagnose(joined(icosphere(2), icosphere(2), Point(1, 0, 0)));
  EXPECT_EQ(overlapping.status, Error_code::SEVERAL_COMPONENTS);
  EXPECT_GT(overlapping.self_intersecting_pairs, 0u);
}

TEST(SurfaceDiagnosis, SharedEdgeAndSharedVertexAreNonManifold)
{
  const Soup t = tetrahedron_soup();
  // Second tetrahedron shares the edge (0,1) of the first: that edge has four faces.
  const Surface_diagnosis edge = diagnose(joined(t, t, Point(0, -1, -1), {{2, 0}, {3, 1}}));
  EXPECT_EQ(edge.status, Error_code::NON_MANIFOLD);
  EXPECT_EQ(edge.non_manifold_edges, 1u);
  const Surface_diagnosis vertex = diagnose(joined(t, t, Point(-1, -1, -1), {{3, 0}}));
  EXPECT_EQ(vertex.status, Error_code::NON_MANIFOLD);
  EXPECT_EQ(vertex.non_manifold_edges, 0u);
  EXPECT_EQ(vertex.non_manifold_vertices, 1u);
}

TEST(SurfaceDiagnosis, ZeroAreaFaceIsDegenerate)
{
  // Split edge (a, b) of the cube on one side only and close the slit with the flat triangle (m, a, b).
  Soup s = box(1);
  const std::vector<std::size_t> tri = s.polygons[0];
  const std::size_t a = tri[0], b = tri[1], c = tri[2];
  s.points.push_back(CGAL::midpoint(s.points[a], s.points[b]));
  const std::size_t m = s.points.size() - 1;
  s.polygons[0] = {a, m, c};
  s.polygons.push_back({m, b, c});
  s.polygons.push_back({m, a, b});
  const Surface_diagnosis d = diagnose(s);
  EXPECT_EQ(d.status, Error_code::DEGENERATE_FACES) << d.message;
  EXPECT_EQ(d.degenerate_faces, 1u);
  EXPECT_EQ(d.border_edges, 0u);
}

TEST(SurfaceDiagnosis, FaceCollapsedByMergingIsNotASurface)
{
  // Found by the fuzzer: merging the two corners at one place left no face, and it was accepted.
  Soup s;
  s.points = {Point(0, 0, 0), Point(1, 0, 0), Point(0, 0, 0)};
  s.polygons = {{0, 1, 2}};
  Mesh out;
  const Surface_diagnosis d = diagnose(s, out);
  EXPECT_EQ(d.status, Error_code::NOT_CLOSED) << d.message;
  EXPECT_EQ(d.border_edges, 3u);
  EXPECT_EQ(num_faces(out), 0u);
}

// A prism over a hexagon: two hexagonal caps and six quads.
Soup hexagonal_prism()
{
  Soup s;
  for(int z = 0; z < 2; ++z)
    for(int i = 0; i < 6; ++i)
      s.points.emplace_back(std::cos(i * CGAL_PI / 3), std::sin(i * CGAL_PI / 3), z);
  s.polygons = {{5, 4, 3, 2, 1, 0}, {6, 7, 8, 9, 10, 11}};
  for(std::size_t i = 0; i < 6; ++i)
    s.polygons.push_back({i, (i + 1) % 6, 6 + (i + 1) % 6, 6 + i});
  return s;
}

TEST(SurfaceDiagnosis, PolygonsAreTriangulatedWhenSimple)
{
  Mesh out;
  const Surface_diagnosis d = diagnose(hexagonal_prism(), out);
  EXPECT_EQ(d.status, Error_code::SUCCESS) << d.message;
  EXPECT_EQ(d.triangulated_polygons, 8u);
  EXPECT_EQ(num_faces(out), 20u);

  // A cap vertex moved across the cap's centre: the hexagon crosses itself (found by the fuzzer:
  // CGAL's triangulation of such a face writes out of bounds).
  Soup crossed = hexagonal_prism();
  crossed.points[6] = Point(-1.5, 0.2, 1);
  const Surface_diagnosis c = diagnose(crossed, out);
  EXPECT_EQ(c.status, Error_code::DEGENERATE_FACES) << c.message;
  EXPECT_EQ(c.non_simple_polygons, 1u);
  EXPECT_NE(c.message.find("not a simple polygon"), std::string::npos) << c.message;
  EXPECT_EQ(num_faces(out), 0u);
}

TEST(SurfaceDiagnosis, SphereThroughItselfIsSelfIntersecting)
{
  Soup s = icosphere(2);
  s.points[0] = Point(-s.points[0].x() * 1.8, -s.points[0].y() * 1.8, -s.points[0].z() * 1.8);
  const Surface_diagnosis d = diagnose(s);
  EXPECT_EQ(d.status, Error_code::SELF_INTERSECTING) << d.message;
  EXPECT_EQ(d.genus, 0);
  EXPECT_GT(d.self_intersecting_pairs, 0u);
}

TEST(SurfaceDiagnosis, EmptyAndUnreadable)
{
  EXPECT_EQ(diagnose(Soup()).status, Error_code::EMPTY_INPUT);
  Mesh out;
  EXPECT_EQ(CGAL::Meccano_3::diagnose_surface_file("/nonexistent/file.off", out).status,
            Error_code::UNREADABLE_INPUT);
  const std::string garbage = testing::TempDir() + "/garbage.off";
  std::ofstream(garbage) << "this is not a mesh\n";
  EXPECT_EQ(CGAL::Meccano_3::diagnose_surface_file(garbage, out).status, Error_code::UNREADABLE_INPUT);
}

TEST(SurfaceDiagnosis, MeshInputGoesThroughTheSameCheck)
{
  Mesh torus_mesh, out;
  const Soup t = torus(2., 0.5, 16, 8);
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(t.points, t.polygons, torus_mesh);
  EXPECT_EQ(CGAL::Meccano_3::diagnose_surface(torus_mesh, out).status, Error_code::NONZERO_GENUS);
}

// CGAL's data set: one real case per refusal.
TEST(SurfaceDiagnosisData, RealBadInputs)
{
  Mesh out;
  Surface_diagnosis d = diagnose_file("knot1.off", out);
  EXPECT_EQ(d.status, Error_code::NONZERO_GENUS);
  EXPECT_EQ(d.genus, 1);
  d = diagnose_file("elephant.off", out);
  EXPECT_EQ(d.status, Error_code::NONZERO_GENUS);
  EXPECT_EQ(d.genus, 3);
  d = diagnose_file("mushroom.off", out);
  EXPECT_EQ(d.status, Error_code::NOT_CLOSED);
  EXPECT_EQ(d.border_edges, 64u);
  d = diagnose_file("lion.off", out);
  EXPECT_EQ(d.status, Error_code::NOT_CLOSED);
  EXPECT_EQ(d.border_edges, 205u);
  d = diagnose_file("bones.off", out);
  EXPECT_EQ(d.status, Error_code::SEVERAL_COMPONENTS);
  EXPECT_EQ(d.components, 26u);
  EXPECT_GT(d.self_intersecting_pairs, 0u);
  for(const char* name : {"cow.off", "camel.off"}) {
    d = diagnose_file(name, out);
    EXPECT_EQ(d.status, Error_code::SELF_INTERSECTING) << name;
    EXPECT_EQ(d.genus, 0) << name;
    EXPECT_EQ(d.components, 1u) << name;
    EXPECT_EQ(d.border_edges, 0u) << name;
    EXPECT_EQ(num_faces(out), 0u) << name;
  }
}

TEST(SurfaceDiagnosisData, RepairedInputs)
{
  Mesh out;
  Surface_diagnosis d = diagnose_file("cube_quad.off", out);
  EXPECT_EQ(d.status, Error_code::SUCCESS) << d.message;
  EXPECT_EQ(d.triangulated_polygons, 6u);
  EXPECT_EQ(num_faces(out), 12u);
  d = diagnose_file("tetrahedron.off", out);
  EXPECT_EQ(d.status, Error_code::SUCCESS) << d.message;
  EXPECT_TRUE(d.reversed_inward_orientation);
  EXPECT_TRUE(CGAL::Polygon_mesh_processing::is_outward_oriented(out));
  d = diagnose_file("sphere.stl", out);
  EXPECT_EQ(d.status, Error_code::SUCCESS) << d.message;
  d = diagnose_file("armadillo.off", out);
  EXPECT_EQ(d.status, Error_code::SUCCESS) << d.message;
  EXPECT_EQ(d.vertices, 26002u);
  EXPECT_EQ(d.faces, 52000u);
}

} // namespace
