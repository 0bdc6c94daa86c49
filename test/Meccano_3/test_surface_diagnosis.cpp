// Copyright (c) 2026 The Meccano_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The input check: verdicts and figures on generated shapes and on CGAL's real bad inputs.

#include "meccano_test_data.h"

#include <CGAL/Meccano_3/surface_diagnosis.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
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
  return CGAL::Meccano_3::diagnose_surface_file(data_path(name), out);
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

// Binary files written byte by byte: the tetrahedron's points and faces.
struct Binary_writer
{
  std::string bytes;
  bool big_endian = true;
  template <class T>
  Binary_writer& put(T value)
  {
    char b[sizeof(T)];
    std::memcpy(b, &value, sizeof(T));
    if(big_endian) std::reverse(b, b + sizeof(T)); // the machine is little-endian (x86-64, AArch64)
    bytes.append(b, sizeof(T));
    return *this;
  }
  Binary_writer& text(const std::string& t)
  {
    bytes += t;
    return *this;
  }
};

const float tetrahedron_points[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
const std::int32_t tetrahedron_faces[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};

// "OFF BINARY" (with normals if `normals`), the second face's count replaced by `second_count`.
std::string binary_off(bool normals, std::int32_t second_count, std::int32_t points = 4)
{
  Binary_writer w;
  w.text(normals ? "NOFF BINARY\n" : "OFF BINARY\n").put(points).put(std::int32_t(4)).put(std::int32_t(0));
  for(const auto& p : tetrahedron_points)
    for(int k = 0; k < (normals ? 6 : 3); ++k) w.put(k < 3 ? p[k] : 1.f);
  for(int f = 0; f < 4; ++f) {
    w.put(f == 1 ? second_count : std::int32_t(3));
    for(std::int32_t v : tetrahedron_faces[f]) w.put(v);
  }
  return w.bytes;
}

// A PLY of the tetrahedron, its vertices with an extra uchar, its faces' lists counted by
// `count_type`, the second face's count `second_count`.
std::string ply(const std::string& format, const std::string& count_type, long long second_count)
{
  Binary_writer w;
  w.big_endian = format == "binary_big_endian";
  w.text("ply\nformat " + format + " 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
         "property uchar quality\nelement face 4\nproperty list " + count_type + " int vertex_indices\nend_header\n");
  for(const auto& p : tetrahedron_points) {
    if(format == "ascii") {
      w.text(std::to_string(p[0]) + " " + std::to_string(p[1]) + " " + std::to_string(p[2]) + " 7\n");
    } else {
      w.put(p[0]).put(p[1]).put(p[2]).put(std::uint8_t(7));
    }
  }
  for(int f = 0; f < 4; ++f) {
    const long long n = f == 1 ? second_count : 3;
    if(format == "ascii") {
      w.text(std::to_string(n) + " " + std::to_string(tetrahedron_faces[f][0]) + " " + std::to_string(tetrahedron_faces[f][1]) +
             " " + std::to_string(tetrahedron_faces[f][2]) + "\n");
      continue;
    }
    if(count_type == "uchar") w.put(std::uint8_t(n));
    else if(count_type == "int") w.put(std::int32_t(n));
    else w.put(std::uint32_t(n));
    for(std::int32_t v : tetrahedron_faces[f]) w.put(v);
  }
  return w.bytes;
}

Surface_diagnosis diagnose_bytes(const std::string& name, const std::string& bytes)
{
  const std::string path = testing::TempDir() + "/" + name;
  std::ofstream(path, std::ios::binary) << bytes;
  Mesh out;
  return CGAL::Meccano_3::diagnose_surface_file(path, out);
}

// A face's or a list's length beyond the file is refused before CGAL's reader allocates by it (it
// took 16 GB and 40 s for a length of 2^31), in binary OFF and in every PLY format; the same files
// with a sound length are read.
TEST(SurfaceDiagnosis, LengthsBeyondTheFileRefusedBeforeReading)
{
  for(bool normals : {false, true}) {
    EXPECT_EQ(diagnose_bytes("fine.off", binary_off(normals, 3)).status, Error_code::SUCCESS) << normals;
    for(std::int32_t bad : {std::int32_t(0x7fffffff), std::int32_t(-5)}) {
      const Surface_diagnosis d = diagnose_bytes("wide.off", binary_off(normals, bad));
      EXPECT_EQ(d.status, Error_code::UNREADABLE_INPUT);
      EXPECT_NE(d.message.find("is malformed: face 1 announces " + std::to_string(bad) + " vertices"), std::string::npos) << d.message;
    }
  }
  // The keyword ends at any character but a letter or a digit, as CGAL's reader scans it (the fuzzer's).
  const Surface_diagnosis glued = diagnose_bytes(
    "glued.off", "OFF\x8a" "4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3000000000 0 1 3\n3 0 3 2\n3 1 2 3\n");
  EXPECT_NE(glued.message.find("is malformed: face 1 announces 3000000000 vertices"), std::string::npos) << glued.message;
  // The counts as the reader's `>> int` takes them: a word may hold two (the fuzzer's).
  const Surface_diagnosis glued_counts = diagnose_bytes(
    "glued_counts.off", "OFF\n1000000000+4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n");
  EXPECT_EQ(glued_counts.status, Error_code::UNREADABLE_INPUT);
  EXPECT_NE(glued_counts.message.find("its header announces 1000000000 points, 4 faces, more than its"), std::string::npos)
    << glued_counts.message;
  EXPECT_EQ(diagnose_bytes("split_counts.off", "OFF\n4+4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n").status,
            Error_code::SUCCESS);
  // BINARY as the reader scans a keyword: up to its first other character (the fuzzer's).
  const Surface_diagnosis glued_binary = diagnose_bytes("glued_binary.off", std::string("OFF\nBINARY\x10" "000\x1a" "4 p\n0 0 0\n1 0\xe8\x03 3\n"));
  EXPECT_EQ(glued_binary.status, Error_code::UNREADABLE_INPUT) << glued_binary.message;
  EXPECT_NE(glued_binary.message.find("its header announces 807415840 points, 805974304 faces, more than its 33 bytes"),
            std::string::npos) << glued_binary.message;
  // A PLY element's count as the reader reads it, into a std::size_t: "-1e-..." is 2^64 - 1, over
  // which it looped (the fuzzer's).
  const Surface_diagnosis wrapped = diagnose_bytes("wrapped.ply", "ply\nformat ascii 1.0\nelement ve -1e-x 0\nend_header\n");
  EXPECT_EQ(wrapped.status, Error_code::UNREADABLE_INPUT) << wrapped.message;
  EXPECT_NE(wrapped.message.find("its header announces -1 ve elements"), std::string::npos) << wrapped.message;
  // A list length of an integer type written as a float: the reader takes its integer part, 368
  // million, and would allocate and loop over it (the fuzzer's, with the list on the vertices).
  const Surface_diagnosis glued_length = diagnose_bytes(
    "glued_length.ply", "ply\nformat ascii 1.0\nelement vertex 2\nproperty float y\nproperty list int32 int i\nend_header\n"
                        "94e-9 0\n929776480e-9 368124552e-9 0\n");
  EXPECT_EQ(glued_length.status, Error_code::UNREADABLE_INPUT) << glued_length.message;
  EXPECT_NE(glued_length.message.find("vertex 1's list length \"368124552e-9\" is not an integer"), std::string::npos)
    << glued_length.message;
  const Surface_diagnosis counts = diagnose_bytes("counts.off", binary_off(false, 3, 100000000));
  EXPECT_NE(counts.message.find("its header announces 100000000 points, 4 faces, more than its"), std::string::npos) << counts.message;
  for(const std::string format : {"ascii", "binary_little_endian", "binary_big_endian"})
    for(const std::string count_type : {"uchar", "int", "uint"}) {
      EXPECT_EQ(diagnose_bytes("fine.ply", ply(format, count_type, 3)).status, Error_code::SUCCESS) << format << " " << count_type;
      if(count_type == "uchar") continue; // at most 255: always read
      for(long long bad : {4294967280ll, -5ll}) {
        if(count_type == "uint" && bad < 0) continue;
        const long long announced = format != "ascii" && count_type == "int" && bad > 0 ? -16 : bad;
        const Surface_diagnosis d = diagnose_bytes("wide.ply", ply(format, count_type, bad));
        EXPECT_EQ(d.status, Error_code::UNREADABLE_INPUT) << format << " " << count_type << " " << bad;
        EXPECT_NE(d.message.find("is malformed: face 1's list announces " + std::to_string(announced) + " vertices"),
                  std::string::npos) << d.message;
      }
    }
}

// CGAL's text OFF reader reads normals, texture coordinates and colours past a line's numbers (found
// by the fuzzer: a COFF whose points have a colour, then none, read beyond the line's numbers). A
// point's line needs its format's numbers, and a coloured OFF as many colour numbers on every line
// (0, 1, 3 or 4); the same files with sound lines are read.
TEST(SurfaceDiagnosis, OffLinesShortOfTheirNumbersRefusedBeforeReading)
{
  const std::string faces = "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
  auto off = [&](const std::string& keyword, const std::array<std::string, 4>& points, const std::string& f) {
    return keyword + "\n4 4 0\n" + points[0] + "\n" + points[1] + "\n" + points[2] + "\n" + points[3] + "\n" + f;
  };
  const std::array<std::string, 4> plain{"0 0 0", "1 0 0", "0 1 0", "0 0 1"};
  const std::array<std::string, 4> coloured{"0 0 0 1 0 0", "1 0 0 0 1 0", "0 1 0 0 0 1", "0 0 1 1 1 1"};
  EXPECT_EQ(diagnose_bytes("plain.off", off("OFF", plain, faces)).status, Error_code::SUCCESS);
  EXPECT_EQ(diagnose_bytes("coloured.off", off("COFF", coloured, faces)).status, Error_code::SUCCESS);
  EXPECT_EQ(diagnose_bytes("uncoloured.off", off("COFF", plain, faces)).status, Error_code::SUCCESS);
  EXPECT_EQ(diagnose_bytes("face_colours.off", off("COFF", plain, "3 0 2 1 4\n3 0 1 3 5\n3 0 3 2 6\n3 1 2 3 7\n")).status,
            Error_code::SUCCESS);
  const std::array<std::string, 4> some{"0 0 0 1 0 0", "1 0 0 0 1 0", "0 1 0", "0 0 1 1 1 1"};
  const Surface_diagnosis mixed = diagnose_bytes("mixed.off", off("COFF", some, faces));
  EXPECT_EQ(mixed.status, Error_code::UNREADABLE_INPUT);
  EXPECT_NE(mixed.message.find("point 2 has 0 colour numbers"), std::string::npos) << mixed.message;
  const Surface_diagnosis two = diagnose_bytes("two.off", off("COFF", plain, "3 0 2 1 1 1\n3 0 1 3 1 1\n3 0 3 2 1 1\n3 1 2 3 1 1\n"));
  EXPECT_NE(two.message.find("face 0 has 2 colour numbers"), std::string::npos) << two.message;
  const Surface_diagnosis index = diagnose_bytes("index.off", off("COFF", plain, "3 0 2 1 400\n3 0 1 3 5\n3 0 3 2 6\n3 1 2 3 7\n"));
  EXPECT_NE(index.message.find("face 0's colour index is not one of the 149"), std::string::npos) << index.message;
  const std::array<std::string, 4> short_normals{"0 0 0 0 0 1", "1 0 0 0 0 1", "0 1 0", "0 0 1 0 0 1"};
  const Surface_diagnosis normals = diagnose_bytes("normals.off", off("NOFF", short_normals, faces));
  EXPECT_EQ(normals.status, Error_code::UNREADABLE_INPUT);
  EXPECT_NE(normals.message.find("point 2 has 3 numbers, fewer than the 6 its format needs"), std::string::npos)
    << normals.message;
}

// The check reads a line of plain numbers without a stream, and falls back on one for the rest: the
// numbers are those an istream takes either way.
TEST(SurfaceDiagnosis, OffLineNumbersAsAStreamReadsThem)
{
  for(const std::string line : {"3 0 1 2", "  1.5e3 -2 .5 5. +7 # 8 9", "1.5abc 2", "1 2 inf 3", "0x10 2", "1e 2",
                                "\t-0.0\r", "1e-310 4E+2 -.25e1", "- 1", "+-1 2", "", "# only a comment", "1.2.3 4", "1e400 2", "1e-400 3", "-1e309"}) {
    std::vector<double> expected;
    std::istringstream fields(line.substr(0, line.find('#')));
    for(double d; fields >> d;) expected.push_back(d);
    std::vector<double> numbers{42.};
    CGAL::Meccano_3::internal::off_line_numbers(line, numbers);
    EXPECT_EQ(numbers, expected) << "'" << line << "'";
  }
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
