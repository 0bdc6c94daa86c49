// Copyright (c) 2026 The Meccano_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Conformity of a nested tetrahedral mesh, checked independently of its own bookkeeping.

#ifndef MECCANO_3_TEST_NESTED_MESH_CHECKS_H
#define MECCANO_3_TEST_NESTED_MESH_CHECKS_H

#include <CGAL/Meccano_3/Nested_tetrahedral_mesh.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace meccano_test {

using Nested_mesh = CGAL::Meccano_3::Nested_tetrahedral_mesh;
using Index = Nested_mesh::Index;

inline double signed_volume6(const Nested_mesh& m, const std::array<Index, 4>& v)
{
  const auto &p = m.point(v[0]), &q = m.point(v[1]), &r = m.point(v[2]), &s = m.point(v[3]);
  const double a[3] = {q[0] - p[0], q[1] - p[1], q[2] - p[2]};
  const double b[3] = {r[0] - p[0], r[1] - p[1], r[2] - p[2]};
  const double c[3] = {s[0] - p[0], s[1] - p[1], s[2] - p[2]};
  return a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0]);
}

// The id of the boundary face with corners a, b, c found from the geometry alone: the side of the
// box (`polycube` null) or of the polycube whose plane holds it and toward which no cell lies; 0 when
// it is on no such plane.
inline int expected_boundary_id(const Nested_mesh& m, const CGAL::Meccano_3::Polycube* polycube,
                                const std::array<double, 3>& a, const std::array<double, 3>& b,
                                const std::array<double, 3>& c)
{
  for(int axis = 0; axis < 3; ++axis) {
    if(a[axis] != b[axis] || a[axis] != c[axis]) continue;
    const double x = a[axis];
    if(!polycube) return x == 0. ? 2 * axis + 2 : x == m.extent()[axis] ? 2 * axis + 1 : 0;
    if(x != std::floor(x)) return 0;
    CGAL::Meccano_3::Polycube::Cell above, below;
    for(int k = 0; k < 3; ++k) above[k] = int(std::floor((a[k] + b[k] + c[k]) / 3.));
    above[axis] = int(x);
    below = above;
    --below[axis];
    const bool up = polycube->contains(above), down = polycube->contains(below);
    return up == down ? 0 : down ? 2 * axis + 1 : 2 * axis + 2;
  }
  return 0;
}

// Checks that the leaves form a conforming mesh of the box (or of `polycube`): matching neighbours,
// every face of one leaf on the boundary with the id of its side, no vertex in the middle of a leaf
// edge, positive orientation, exact volume (to rounding only when the cells' coordinates are not
// dyadic, as in a block of 3 cells).
inline void expect_conforming(const Nested_mesh& m, bool exact_volume = true,
                              const CGAL::Meccano_3::Polycube* polycube = nullptr)
{
  struct Face_use { std::array<Index, 3> key; Index element; int face; };
  std::vector<Face_use> faces;
  std::vector<std::array<double, 3>> vertex_points;
  for(Index v = 0; v < m.vertex_index_end(); ++v)
    if(m.is_vertex(v)) vertex_points.push_back(m.point(v));
  std::sort(vertex_points.begin(), vertex_points.end());
  std::vector<char> used(m.vertex_index_end(), 0);
  double volume6 = 0;
  std::size_t leaves = 0, hanging = 0, misoriented = 0, wrong_type = 0;
  m.for_each_leaf([&](Index e) {
    ++leaves;
    const auto& el = m.element(e);
    wrong_type += el.type != el.level % 3;
    const double det = signed_volume6(m, m.positively_oriented(e));
    misoriented += !(det > 0);
    volume6 += det;
    for(int f = 0; f < 4; ++f) {
      std::array<Index, 3> key{el.vertices[(f + 1) % 4], el.vertices[(f + 2) % 4], el.vertices[(f + 3) % 4]};
      std::sort(key.begin(), key.end());
      faces.push_back({key, e, f});
    }
    for(int i = 0; i < 4; ++i) {
      used[el.vertices[i]] = 1;
      for(int j = i + 1; j < 4; ++j) {
        const auto &a = m.point(el.vertices[i]), &b = m.point(el.vertices[j]);
        const std::array<double, 3> mid{(a[0] + b[0]) / 2, (a[1] + b[1]) / 2, (a[2] + b[2]) / 2};
        hanging += std::binary_search(vertex_points.begin(), vertex_points.end(), mid);
      }
    }
  });
  EXPECT_EQ(wrong_type, 0u);
  EXPECT_EQ(misoriented, 0u);
  EXPECT_EQ(hanging, 0u) << "vertices in the middle of leaf edges";
  EXPECT_EQ(leaves, m.number_of_leaves());
  EXPECT_EQ(std::size_t(std::count(used.begin(), used.end(), 1)), m.number_of_vertices());
  const auto& x = m.extent();
  const double volume = polycube ? double(polycube->cells().size()) : x[0] * x[1] * x[2];
  if(exact_volume) EXPECT_EQ(volume6, 6. * volume);
  else EXPECT_NEAR(volume6, 6. * volume, 1e-12 * volume);
  std::sort(faces.begin(), faces.end(), [](const Face_use& a, const Face_use& b) { return a.key < b.key; });
  std::size_t overshared = 0, bad_boundary = 0, bad_neighbours = 0;
  for(std::size_t i = 0; i < faces.size();) {
    std::size_t j = i;
    while(j < faces.size() && faces[j].key == faces[i].key) ++j;
    const Face_use& u = faces[i];
    if(j - i > 2) ++overshared;
    else if(j - i == 1) {
      const int expected = expected_boundary_id(m, polycube, m.point(u.key[0]), m.point(u.key[1]), m.point(u.key[2]));
      bad_boundary += m.element(u.element).neighbors[u.face] != Nested_mesh::none || expected == 0 ||
                      m.boundary_face_id(u.element, u.face) != expected;
    }
    else {
      const Face_use& w = faces[i + 1];
      bad_neighbours += m.element(u.element).neighbors[u.face] != w.element ||
                        m.element(w.element).neighbors[w.face] != u.element;
    }
    i = j;
  }
  EXPECT_EQ(overshared, 0u);
  EXPECT_EQ(bad_boundary, 0u) << "faces of one leaf not on the boundary, or with another side's id";
  EXPECT_EQ(bad_neighbours, 0u);
}

} // namespace meccano_test

#endif
