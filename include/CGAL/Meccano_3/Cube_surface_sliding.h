// Copyright (c) 2026 The Meccano_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Boundary vertices of a meccano mesh sliding on the solid's surface: each moves its point on the
// cube's boundary (the natural local parameter space) and is mapped back onto the surface by phi.

#ifndef CGAL_MECCANO_3_CUBE_SURFACE_SLIDING_H
#define CGAL_MECCANO_3_CUBE_SURFACE_SLIDING_H

#include <CGAL/Meccano_3/Cube_surface_map.h>
#include <CGAL/Meccano_3/internal/cube_topology.h>
#include <CGAL/Meccano_3/untangle_and_smooth.h>

#include <array>
#include <cstdint>
#include <vector>

namespace CGAL {
namespace Meccano_3 {

/// \ingroup PkgMeccano3Ref
/// The sliding constraint of `untangle_and_smooth()` for a meccano mesh: a vertex inside a cube face
/// moves in the face's two coordinates, a vertex on a cube edge along the edge, and stays on the
/// surface through `Cube_surface_map::to_surface()`. The cube points of the vertices are updated as
/// they move: they remain the mesh's volume parametrization, which a move never inverts (every
/// tetrahedron around the vertex stays positively oriented in the cube).
template <class K>
class Cube_surface_sliding
{
public:
  using Point = std::array<double, 3>;
  using Index = typename Cube_surface_map<K>::Index;

  /// `cube_points[v]` is the point of vertex v on [0,1]^3; `vertex_face[v]` a cube face id it lies on
  /// (0 for inner vertices).
  Cube_surface_sliding(const Cube_surface_map<K>& map, std::vector<Point>& cube_points,
                       const std::vector<std::uint8_t>& vertex_face,
                       const std::vector<std::array<std::uint32_t, 4>>& tetrahedra)
    : map_(map), cube_(cube_points), face_(vertex_face), tetrahedra_(tetrahedra),
      triangle_(cube_points.size(), Cube_surface_map<K>::none), pending_(cube_points.size()),
      star_begin_(cube_points.size() + 1, 0)
  {
    // The tetrahedra around each boundary vertex, to keep the parametrization valid.
    for(const auto& t : tetrahedra)
      for(std::uint32_t v : t)
        if(face_[v]) ++star_begin_[v + 1];
    for(std::size_t v = 0; v < cube_.size(); ++v) star_begin_[v + 1] += star_begin_[v];
    star_.resize(star_begin_.back());
    std::vector<std::size_t> fill(star_begin_.begin(), star_begin_.end() - 1);
    for(std::uint32_t t = 0; t < tetrahedra.size(); ++t)
      for(std::uint32_t v : tetrahedra[t])
        if(face_[v]) star_[fill[v]++] = t;
  }

  /// The freedom of each vertex for `untangle_and_smooth()`: inner vertices FREE, vertices inside a
  /// face or on an edge SLIDING, the eight corners FIXED.
  std::vector<Vertex_freedom> freedom() const
  {
    std::vector<Vertex_freedom> result(cube_.size(), Vertex_freedom::FREE);
    for(std::size_t v = 0; v < cube_.size(); ++v)
      if(face_[v] != 0) result[v] = on_sides(cube_[v]) == 3 ? Vertex_freedom::FIXED : Vertex_freedom::SLIDING;
    return result;
  }

  void tangent(std::uint32_t v, Point* J)
  {
    using namespace internal;
    const int f = face_[v];
    std::array<double, 3> bary;
    triangle_[v] = map_.locate(f, cube_[v], bary, triangle_[v]);
    const auto& tri = map_.triangles()[triangle_[v]];
    // The triangle's own face gives the coordinates (it may be the other face at a cube edge).
    const int g = map_.patches()[triangle_[v]];
    const int a1 = (face_axis(g) + 1) % 3, a2 = (face_axis(g) + 2) % 3;
    const auto& c = map_.cube_points();
    const auto& P = map_.surface_points();
    const double x0 = c[tri[0]][a1], y0 = c[tri[0]][a2], x1 = c[tri[1]][a1], y1 = c[tri[1]][a2];
    const double x2 = c[tri[2]][a1], y2 = c[tri[2]][a2];
    const double det = (x1 - x0) * (y2 - y0) - (x2 - x0) * (y1 - y0);
    const Vec3 e1 = P[tri[1]] - P[tri[0]], e2 = P[tri[2]] - P[tri[0]];
    Point along[3] = {{0., 0., 0.}, {0., 0., 0.}, {0., 0., 0.}}; // d position / d cube coordinate
    along[a1] = ((y2 - y0) / det) * e1 + (-(y1 - y0) / det) * e2;
    along[a2] = (-(x2 - x0) / det) * e1 + ((x1 - x0) / det) * e2;
    const int axis = edge_axis(cube_[v]);
    if(axis >= 0) {
      J[0] = along[axis];
      J[1] = {0., 0., 0.};
    } else {
      const int b1 = (face_axis(f) + 1) % 3, b2 = (face_axis(f) + 2) % 3;
      J[0] = along[b1];
      J[1] = along[b2];
    }
  }

  bool move(std::uint32_t v, double du, double dv, Point& position)
  {
    using namespace internal;
    const int f = face_[v];
    Point c = cube_[v];
    const int axis = edge_axis(c);
    if(axis >= 0) {
      c[axis] += du;
    } else {
      c[(face_axis(f) + 1) % 3] += du;
      c[(face_axis(f) + 2) % 3] += dv;
    }
    // Stay strictly inside the face (or the edge): the vertex keeps its place in the cube's structure.
    const double margin = 1e-12;
    for(int a = 0; a < 3; ++a)
      if(c[a] != cube_[v][a] && !(c[a] > margin && c[a] < 1. - margin)) return false;
    for(std::size_t k = star_begin_[v]; k < star_begin_[v + 1]; ++k) {
      const auto& t = tetrahedra_[star_[k]];
      const Point& p0 = t[0] == v ? c : cube_[t[0]];
      const Point& p1 = t[1] == v ? c : cube_[t[1]];
      const Point& p2 = t[2] == v ? c : cube_[t[2]];
      const Point& p3 = t[3] == v ? c : cube_[t[3]];
      if(!(dot(p1 - p0, cross(p2 - p0, p3 - p0)) > 0)) return false;
    }
    std::array<double, 3> bary;
    const Index t = map_.locate(f, c, bary, triangle_[v]);
    const auto& tri = map_.triangles()[t];
    const auto& P = map_.surface_points();
    position = bary[0] * P[tri[0]] + bary[1] * P[tri[1]] + bary[2] * P[tri[2]];
    pending_[v] = {c, t};
    return true;
  }

  void commit(std::uint32_t v)
  {
    cube_[v] = pending_[v].first;
    triangle_[v] = pending_[v].second;
  }

private:
  static int on_sides(const Point& c)
  {
    int n = 0;
    for(double x : c) n += x == 0. || x == 1.;
    return n;
  }
  // The axis of the cube edge the point lies on, -1 when it is inside a face.
  static int edge_axis(const Point& c)
  {
    if(on_sides(c) != 2) return -1;
    for(int a = 0; a < 3; ++a)
      if(c[a] != 0. && c[a] != 1.) return a;
    return -1;
  }

  const Cube_surface_map<K>& map_;
  std::vector<Point>& cube_;
  const std::vector<std::uint8_t>& face_;
  const std::vector<std::array<std::uint32_t, 4>>& tetrahedra_;
  std::vector<Index> triangle_;
  std::vector<std::pair<Point, Index>> pending_;
  std::vector<std::size_t> star_begin_;
  std::vector<std::uint32_t> star_;
};

} // namespace Meccano_3
} // namespace CGAL

#endif // CGAL_MECCANO_3_CUBE_SURFACE_SLIDING_H
