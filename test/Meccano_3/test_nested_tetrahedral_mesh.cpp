// Copyright (c) 2026 The Meccano_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Kossaczky bisection of the Kuhn cube: conformity, volume, similarity classes, nestedness, coarsening;
// polycubes: their checks, their boundary rectangles and their Kuhn meshes.

#include "nested_mesh_checks.h"

#include <CGAL/Meccano_3/Nested_tetrahedral_mesh.h>
#include <CGAL/Meccano_3/mesh_quality.h>

#include <gtest/gtest.h>

#include <limits>
#include <map>
#include <random>
#include <set>
#include <string>
#include <vector>

namespace {

using namespace meccano_test;
using Mesh = Nested_mesh;

std::set<double> qualities(const Mesh& m)
{
  std::set<double> q;
  m.for_each_leaf([&](Index e) {
    const auto v = m.positively_oriented(e);
    const double r = CGAL::Meccano_3::mean_ratio(m.point(v[0]), m.point(v[1]), m.point(v[2]), m.point(v[3]));
    q.insert(std::round(r * 1e9) / 1e9);
  });
  return q;
}

// Leaves as sets of vertex positions, to compare meshes whatever the numbering.
std::set<std::vector<double>> leaf_shapes(const Mesh& m)
{
  std::set<std::vector<double>> s;
  m.for_each_leaf([&](Index e) {
    std::vector<std::array<double, 3>> p;
    for(Index v : m.element(e).vertices) p.push_back(m.point(v));
    std::sort(p.begin(), p.end());
    std::vector<double> key;
    for(const auto& x : p) key.insert(key.end(), x.begin(), x.end());
    s.insert(key);
  });
  return s;
}

TEST(NestedMesh, KuhnCube)
{
  Mesh m;
  EXPECT_EQ(m.number_of_leaves(), 6u);
  EXPECT_EQ(m.number_of_vertices(), 8u);
  expect_conforming(m);
  std::size_t boundary = 0;
  m.for_each_leaf([&](Index e) {
    EXPECT_EQ(m.element(e).vertices[0], 0u);
    EXPECT_EQ(m.element(e).vertices[1], 7u) << "every root is refined along the main diagonal";
    for(int f = 0; f < 4; ++f) boundary += m.boundary_face_id(e, f) != 0;
  });
  EXPECT_EQ(boundary, 12u);
  EXPECT_EQ(qualities(m), std::set<double>{0.755952630});
}

TEST(NestedMesh, UniformRefinementCountsAndClasses)
{
  Mesh m;
  m.refine_uniformly(1);
  EXPECT_EQ(m.number_of_leaves(), 12u) << "the first bisection splits the six roots at once";
  EXPECT_EQ(m.number_of_vertices(), 9u);
  for(int level = 2; level <= 9; ++level) {
    m.refine_uniformly(1);
    EXPECT_EQ(m.number_of_leaves(), 6u << level);
    expect_conforming(m);
  }
  // After 9 bisections (three rounds of three) the Kuhn cube is back at 1/8 size: a 8x8x8 grid.
  EXPECT_EQ(m.number_of_vertices(), 9u * 9u * 9u);
  EXPECT_EQ(qualities(m), std::set<double>{0.755952630});
  Mesh a, b;
  a.refine_uniformly(1);
  b.refine_uniformly(2);
  EXPECT_EQ(qualities(a), std::set<double>{0.761952505}) << "type 1";
  EXPECT_EQ(qualities(b), std::set<double>{0.800000000}) << "type 2";
}

// A few deep marks per round on random leaves (strongly graded meshes): conforming after every round,
// and in the Kuhn cube's three similarity classes at the end.
void expect_random_refinement_in_three_classes(Mesh& m, unsigned seed, int rounds)
{
  std::mt19937 random(seed);
  for(int round = 0; round < rounds && m.number_of_leaves() < 20000; ++round) {
    std::vector<Index> leaves;
    m.for_each_leaf([&](Index e) { leaves.push_back(e); });
    for(int k = 0; k < 6; ++k) m.set_mark(leaves[random() % leaves.size()], 1 + int(random() % 3));
    m.refine_marked();
    expect_conforming(m);
  }
  EXPECT_GT(m.number_of_leaves(), 5000u);
  const std::set<double> classes = qualities(m);
  EXPECT_LE(classes.size(), 3u);
  for(double q : classes) EXPECT_TRUE(q == 0.755952630 || q == 0.761952505 || q == 0.8) << q;
}

TEST(NestedMesh, RandomLocalRefinementStaysConformingInThreeClasses)
{
  for(unsigned seed : {1u, 2u, 3u}) {
    Mesh m;
    expect_random_refinement_in_three_classes(m, seed, 40);
  }
}

TEST(NestedMesh, RefinementIsNestedAndDeterministic)
{
  Mesh m, twin;
  m.refine_uniformly(3);
  twin.refine_uniformly(3);
  std::mt19937 random(7);
  for(int round = 0; round < 8; ++round) {
    std::vector<std::array<double, 3>> before;
    for(Index v = 0; v < m.vertex_index_end(); ++v) before.push_back(m.point(v));
    std::vector<Index> leaves;
    m.for_each_leaf([&](Index e) { leaves.push_back(e); });
    for(Index e : leaves)
      if(random() % 8 == 0) {
        m.set_mark(e, 1);
        twin.set_mark(e, 1);
      }
    m.refine_marked();
    twin.refine_marked();
    for(Index v = 0; v < before.size(); ++v) EXPECT_EQ(m.point(v), before[v]) << "vertex " << v << " moved or vanished";
    // Every leaf descends from a leaf of the previous mesh.
    const std::set<Index> previous(leaves.begin(), leaves.end());
    m.for_each_leaf([&](Index e) {
      Index a = e;
      while(a != Mesh::none && !previous.count(a)) a = m.element(a).parent;
      EXPECT_NE(a, Mesh::none);
    });
  }
  ASSERT_EQ(m.element_index_end(), twin.element_index_end());
  for(Index e = 0; e < m.element_index_end(); ++e) EXPECT_EQ(m.element(e).vertices, twin.element(e).vertices);
  // Every vertex but the cube's corners is the midpoint of the refinement edge that made it.
  const auto parents = m.vertex_parents();
  ASSERT_EQ(parents.size(), m.vertex_index_end());
  std::size_t made = 0;
  for(Index v = 0; v < parents.size(); ++v) {
    const auto [a, b] = parents[v];
    if(a == Mesh::none) {
      EXPECT_LT(v, 8u) << "vertex " << v << " has no parents";
      continue;
    }
    ++made;
    ASSERT_TRUE(m.is_vertex(a) && m.is_vertex(b));
    for(int i = 0; i < 3; ++i) EXPECT_EQ(m.point(v)[i], 0.5 * (m.point(a)[i] + m.point(b)[i]));
  }
  EXPECT_EQ(made, m.vertex_index_end() - 8);
}

TEST(NestedMesh, CoarseningRestoresTheEarlierMeshExactly)
{
  Mesh m;
  m.refine_uniformly(3);
  const auto shapes = leaf_shapes(m);
  const std::size_t vertices = m.number_of_vertices();
  std::mt19937 random(11);
  for(int round = 0; round < 6; ++round) {
    std::vector<Index> leaves;
    m.for_each_leaf([&](Index e) { leaves.push_back(e); });
    for(Index e : leaves)
      if(random() % 6 == 0) m.set_mark(e, 1 + int(random() % 2));
    m.refine_marked();
  }
  ASSERT_GT(m.number_of_leaves(), 5 * shapes.size());
  // Coarsen everything finer than level 3, in as many passes as it takes.
  for(int pass = 0; pass < 64 && m.number_of_leaves() > shapes.size(); ++pass) {
    m.for_each_leaf([&](Index e) {
      if(m.element(e).level > 3) m.set_mark(e, -1);
    });
    m.coarsen_marked();
    expect_conforming(m);
  }
  EXPECT_EQ(m.number_of_leaves(), shapes.size());
  EXPECT_EQ(m.number_of_vertices(), vertices);
  EXPECT_EQ(leaf_shapes(m), shapes);
}

void expect_same_leaf_mesh(const Mesh::Leaf_mesh& a, const Mesh::Leaf_mesh& b, int round)
{
  EXPECT_EQ(a.points, b.points) << "round " << round;
  EXPECT_EQ(a.tetrahedra, b.tetrahedra) << "round " << round;
  EXPECT_EQ(a.boundary_triangles, b.boundary_triangles) << "round " << round;
  EXPECT_EQ(a.boundary_patches, b.boundary_patches) << "round " << round;
  EXPECT_EQ(a.boundary_elements, b.boundary_elements) << "round " << round;
  EXPECT_EQ(a.vertex_face, b.vertex_face) << "round " << round;
  EXPECT_EQ(a.nested_vertex, b.nested_vertex) << "round " << round;
  EXPECT_EQ(a.elements, b.elements) << "round " << round;
}

// The leaf mesh brought up to date after refinements, coarsenings (which free slots) and both at
// once (which make freed slots again) is the one built anew, array for array.
TEST(NestedMesh, UpdatedLeafMeshIsTheLeafMesh)
{
  Mesh m({2., 1., 1.}, {2, 1, 1});
  m.refine_uniformly(4);
  Mesh::Leaf_mesh leaves = m.leaf_mesh();
  std::mt19937 random(5);
  std::size_t remade = 0;
  for(int round = 0; round < 30; ++round) {
    std::vector<Index> all;
    m.for_each_leaf([&](Index e) { all.push_back(e); });
    m.record_changes();
    const int kind = round % 3; // refine, coarsen, coarsen then refine
    if(kind != 0) {
      for(Index e : all)
        if(m.element(e).level > 4 && random() % 2 == 0) m.set_mark(e, -1);
      m.coarsen_marked();
      m.for_each_leaf([&](Index e) { m.set_mark(e, 0); });
    }
    if(kind != 1) {
      all.clear();
      m.for_each_leaf([&](Index e) { all.push_back(e); });
      for(int k = 0; k < 20; ++k) m.set_mark(all[random() % all.size()], 1 + int(random() % 3));
      m.refine_marked();
    }
    if(kind == 2)
      for(const auto& x : m.recorded_vertices()) remade += !std::count(leaves.nested_vertex.begin(), leaves.nested_vertex.end(), x.vertex) ? 0 : 1;
    m.update_leaf_mesh(leaves);
    expect_same_leaf_mesh(leaves, m.leaf_mesh(), round);
  }
  EXPECT_GT(remade, 0u) << "no freed vertex slot was made again: the test misses that case";
}

TEST(NestedMesh, CoarseningNeedsTheWholeRing)
{
  Mesh m;
  m.refine_uniformly(1); // the six roots bisected around the main diagonal
  // Mark only one child: the ring of six parents cannot be coarsened.
  m.set_mark(m.element(0).first_child, -1);
  EXPECT_EQ(m.coarsen_marked(), 0u);
  EXPECT_EQ(m.number_of_leaves(), 12u);
  m.for_each_leaf([&](Index e) { m.set_mark(e, -1); });
  EXPECT_EQ(m.coarsen_marked(), 6u);
  EXPECT_EQ(m.number_of_leaves(), 6u);
  EXPECT_EQ(m.number_of_vertices(), 8u);
  expect_conforming(m);
  // The freed slots are reused by the next refinement.
  const std::size_t end = m.element_index_end();
  m.refine_uniformly(1);
  EXPECT_EQ(m.element_index_end(), end);
  expect_conforming(m);
}

TEST(NestedMesh, BoxMeccano)
{
  Mesh m({2., 1., 0.5});
  m.refine_uniformly(4);
  expect_conforming(m);
  std::mt19937 random(5);
  std::vector<Index> leaves;
  m.for_each_leaf([&](Index e) { leaves.push_back(e); });
  for(Index e : leaves)
    if(random() % 4 == 0) m.set_mark(e, 2);
  m.refine_marked();
  expect_conforming(m);
}

// A block of 3 x 2 x 1 unit cells (a box meccano): the cells' Kuhn tetrahedra match across the cells,
// and random local refinement stays conforming in the cube's three similarity classes.
TEST(NestedMesh, BlockOfCubesStaysConformingInThreeClasses)
{
  Mesh m({3., 2., 1.}, {3, 2, 1});
  EXPECT_EQ(m.number_of_leaves(), 36u);
  EXPECT_EQ(m.number_of_vertices(), 24u);
  expect_conforming(m);
  std::size_t boundary_faces = 0;
  m.for_each_leaf([&](Index e) {
    for(int f = 0; f < 4; ++f) boundary_faces += m.element(e).neighbors[f] == Mesh::none;
  });
  EXPECT_EQ(boundary_faces, 4u * (6 + 3 + 2)); // two triangles per unit square of the box's faces
  expect_random_refinement_in_three_classes(m, 7, 30);
  // A block with cells of other sizes (1/3 and 1/5 of the unit box) stays conforming too.
  Mesh unit({1., 1., 1.}, {3, 1, 5});
  unit.refine_uniformly(5);
  std::mt19937 random(7);
  std::vector<Index> leaves;
  unit.for_each_leaf([&](Index e) { leaves.push_back(e); });
  for(Index e : leaves)
    if(random() % 5 == 0) unit.set_mark(e, 3);
  unit.refine_marked();
  expect_conforming(unit, /* exact_volume = */ false);
  EXPECT_THROW(Mesh({1., 1., 1.}, {0, 1, 1}), std::length_error);
}

using CGAL::Meccano_3::Cube_face;
using CGAL::Meccano_3::Polycube;

// A layer of `rows` (strings of '#' and '.', x along a string, y from row to row) at z = 0.
Polycube layer(const std::vector<std::string>& rows, int height = 1)
{
  std::vector<Polycube::Cell> cells;
  for(int k = 0; k < height; ++k)
    for(int j = 0; j < int(rows.size()); ++j)
      for(int i = 0; i < int(rows[j].size()); ++i)
        if(rows[j][i] == '#') cells.push_back({i, j, k});
  return Polycube(cells);
}

// Valid polycubes of genus 0, 1 and 2, with their exact counts (V - E + F of the boundary).
TEST(Polycube, GenusOfValidPolycubes)
{
  const auto block = Polycube::block({3, 2, 1}).check();
  EXPECT_TRUE(block.is_valid());
  EXPECT_EQ(block.boundary_squares, 22u);
  EXPECT_EQ(block.euler_characteristic, 2);
  EXPECT_EQ(block.genus, 0);
  const auto u = layer({"###", "#.#", "#.#"}).check();
  EXPECT_TRUE(u.is_valid());
  EXPECT_EQ(u.genus, 0);
  const auto ring = layer({"###", "#.#", "###"}).check();
  EXPECT_TRUE(ring.is_valid());
  EXPECT_EQ(ring.boundary_squares, 32u);
  EXPECT_EQ(ring.genus, 1);
  const auto two_holes = layer({"#####", "#.#.#", "#####"}, 2).check();
  EXPECT_TRUE(two_holes.is_valid());
  EXPECT_EQ(two_holes.genus, 2);
  const auto three_holes = layer({"#######", "#.#.#.#", "#######"}).check();
  EXPECT_EQ(three_holes.genus, 3);
}

// What a meccano cannot be: cells meeting at an edge or a vertex alone, several pieces, a cavity.
TEST(Polycube, InvalidPolycubesAreFound)
{
  // Two cells along an edge, joined over a bridge above: one piece, one non-manifold edge.
  const auto edge = Polycube({{0, 0, 0}, {1, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}}).check();
  EXPECT_EQ(edge.components, 1u);
  EXPECT_EQ(edge.nonmanifold_edges, 1u);
  EXPECT_EQ(edge.nonmanifold_vertices, 2u); // the ends of the edge
  EXPECT_FALSE(edge.is_valid());
  EXPECT_EQ(edge.genus, -1);
  const auto vertex = Polycube({{0, 0, 0}, {1, 1, 1}}).check();
  EXPECT_EQ(vertex.components, 2u);
  EXPECT_EQ(vertex.nonmanifold_edges, 0u);
  EXPECT_EQ(vertex.nonmanifold_vertices, 1u);
  EXPECT_FALSE(vertex.is_valid());
  // Two blocks whose corners touch, joined by a path of cells: one piece, one non-manifold vertex.
  const Polycube pinched_cells({{0, 0, 0}, {0, -1, 0}, {0, -2, 0}, {1, -2, 0}, {2, -2, 0}, {3, -2, 0}, {3, -2, 1},
                                {3, -1, 1}, {3, 0, 1}, {3, 1, 1}, {2, 1, 1}, {1, 1, 1}});
  const auto pinched = pinched_cells.check();
  EXPECT_EQ(pinched.components, 1u);
  EXPECT_EQ(pinched.nonmanifold_edges, 0u);
  EXPECT_EQ(pinched.nonmanifold_vertices, 1u);
  EXPECT_FALSE(pinched.is_valid());
  std::vector<Polycube::Cell> hollow;
  const Polycube block = Polycube::block({3, 3, 3});
  for(const auto& c : block.cells())
    if(c != Polycube::Cell{1, 1, 1}) hollow.push_back(c);
  const auto cavity = Polycube(hollow).check();
  EXPECT_EQ(cavity.boundary_components, 2u);
  EXPECT_FALSE(cavity.is_valid());
  EXPECT_FALSE(Polycube({}).check().is_valid());
}

// The boundary rectangles cover every boundary square once, each square of its plane and side.
TEST(Polycube, RectanglesCoverTheBoundaryOnce)
{
  for(const Polycube& p : {Polycube::block({3, 2, 1}), layer({"###", "#.#", "###"}), layer({"###", "#.#", "#.#"}, 2),
                           layer({"#######", "#.#.#.#", "#######"})}) {
    std::map<std::array<int, 5>, int> cover; // (face, plane, u, v) -> rectangles over it
    for(const Polycube::Rectangle& r : p.rectangles()) {
      ASSERT_LT(r.low[0], r.high[0]);
      ASSERT_LT(r.low[1], r.high[1]);
      for(int u = r.low[0]; u < r.high[0]; ++u)
        for(int v = r.low[1]; v < r.high[1]; ++v) ++cover[{int(r.face), r.coordinate, u, v, 0}];
    }
    std::size_t covered = 0;
    for(const Polycube::Square& s : p.boundary()) {
      const int a = CGAL::Meccano_3::normal_axis(s.face);
      const auto [u, v] = Polycube::in_plane_axes(a);
      EXPECT_EQ((cover[{int(s.face), s.cell[a] + CGAL::Meccano_3::face_coordinate(s.face), s.cell[u], s.cell[v], 0}]), 1);
      ++covered;
    }
    EXPECT_EQ(cover.size(), covered) << "rectangles over squares that are not on the boundary";
  }
  // The block's faces are its six rectangles; the ring's top is cut into four (its first row, then
  // two columns from the second row, then what is left of the last).
  EXPECT_EQ(Polycube::block({3, 2, 1}).rectangles().size(), 6u);
  const auto ring = layer({"###", "#.#", "###"}).rectangles();
  EXPECT_EQ(std::count_if(ring.begin(), ring.end(), [](const Polycube::Rectangle& r) { return r.face == Cube_face::POSITIVE_Z; }), 4);
}

// The Kuhn mesh of a polycube: six tetrahedra per cell, conforming across the cells, every boundary
// face with the id of its outward side; local refinement keeps it so, in the cube's three classes.
TEST(NestedMesh, PolycubeMeshesConformInThreeClasses)
{
  unsigned seed = 11;
  for(const Polycube& p : {layer({"###", "#.#", "#.#"}), layer({"###", "#.#", "###"}), layer({"#####", "#.#.#", "#####"}, 2)}) {
    ASSERT_TRUE(p.check().is_valid());
    Mesh m(p);
    EXPECT_EQ(m.number_of_leaves(), 6 * p.cells().size());
    std::size_t boundary_faces = 0;
    m.for_each_leaf([&](Index e) {
      for(int f = 0; f < 4; ++f) boundary_faces += m.boundary_face_id(e, f) != 0;
    });
    EXPECT_EQ(boundary_faces, 2 * p.boundary().size());
    expect_conforming(m, true, &p);
    m.refine_uniformly(3);
    expect_conforming(m, true, &p);
    std::mt19937 random(seed++);
    for(int round = 0; round < 20; ++round) {
      std::vector<Index> leaves;
      m.for_each_leaf([&](Index e) { leaves.push_back(e); });
      for(int k = 0; k < 6; ++k) m.set_mark(leaves[random() % leaves.size()], 1 + int(random() % 3));
      m.refine_marked();
    }
    expect_conforming(m, true, &p);
    const std::set<double> classes = qualities(m);
    EXPECT_LE(classes.size(), 3u);
    for(double q : classes) EXPECT_TRUE(q == 0.755952630 || q == 0.761952505 || q == 0.8) << q;
  }
  // No mesh of what is not a polycube meccano, nor of cells beyond the coordinates' range.
  EXPECT_THROW(Mesh(Polycube({{0, 0, 0}, {1, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}})), std::invalid_argument);
  EXPECT_THROW(Mesh(Polycube({})), std::invalid_argument);
  EXPECT_THROW(Polycube({{0, 0, std::numeric_limits<int>::max()}}), std::out_of_range);
  // A block as a polycube is the box meccano of unit cells, vertex for vertex.
  Mesh box({3., 2., 1.}, {3, 2, 1}), block(Polycube::block({3, 2, 1}));
  ASSERT_EQ(box.number_of_vertices(), block.number_of_vertices());
  for(Index v = 0; v < box.vertex_index_end(); ++v) EXPECT_EQ(box.point(v), block.point(v));
  for(Index e = 0; e < box.element_index_end(); ++e) EXPECT_EQ(box.element(e).vertices, block.element(e).vertices);
}

// The element array grows by realloc (internal::Growing_array): copies and moves must be deep and whole.
TEST(NestedMesh, CopiesAreIndependentAndEqual)
{
  Mesh m;
  m.refine_uniformly(5);
  const auto shapes = leaf_shapes(m);
  Mesh copy(m);
  Mesh assigned;
  assigned = m;
  EXPECT_EQ(leaf_shapes(copy), shapes);
  EXPECT_EQ(leaf_shapes(assigned), shapes);
  copy.refine_uniformly(1);
  EXPECT_EQ(copy.number_of_leaves(), 2 * m.number_of_leaves());
  EXPECT_EQ(leaf_shapes(m), shapes);
  expect_conforming(copy);
  Mesh moved(std::move(assigned));
  EXPECT_EQ(leaf_shapes(moved), shapes);
  expect_conforming(moved);
}

} // namespace
