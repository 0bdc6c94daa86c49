// Copyright (c) 2026 The Meccano_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Boundary vertices of a meccano mesh sliding on the solid's surface: each moves its point on the
// cube's boundary (the natural local parameter space) and is mapped back onto the surface by phi.

#ifndef CGAL_MECCANO_3_CUBE_SURFACE_SLIDING_H
#define CGAL_MECCANO_3_CUBE_SURFACE_SLIDING_H

#include <CGAL/license/Meccano_3.h>

#include <CGAL/Meccano_3/Cube_surface_map.h>
#include <CGAL/Meccano_3/internal/cube_topology.h>
#include <CGAL/Meccano_3/internal/tetrahedron.h>
#include <CGAL/Meccano_3/refine_to_surface.h>
#include <CGAL/Meccano_3/untangle_and_smooth.h>

#include <array>
#include <cstdint>
#include <vector>

namespace CGAL {
namespace Meccano_3 {

/// \ingroup PkgMeccano3Stages
/// The sliding constraint of `untangle_and_smooth()` for a meccano mesh: a vertex inside a cube face
/// moves in the face's two coordinates, a vertex on a cube edge along the edge, and stays on the
/// surface through `Cube_surface_map::to_surface()`. The cube points of the vertices are updated as
/// they move: they remain the mesh's volume parameterization, which a move never inverts (every
/// tetrahedron around the vertex stays positively oriented in the cube). A move is also refused when
/// a boundary triangle around the vertex would leave the surface by more than the tolerance, measured
/// as `refine_to_surface()` measures it: at the surface vertices it covers and where its edges cross
/// the surface's edges.
template <class K>
class Cube_surface_sliding
{
public:
  using Point = std::array<double, 3>;
  using Index = typename Cube_surface_map<K>::Index;

  /// `cube_points[v]` is the point of vertex v on [0,1]^3; `vertex_face[v]` a cube face id it lies on
  /// (0 for inner vertices).
  /// `positions` are the vertices' current places in the solid (updated by the optimizer),
  /// `boundary_triangles` and `boundary_patches` the mesh's boundary with the cube face of each
  /// triangle, `tolerance` the largest distance allowed between the boundary and the surface.
  Cube_surface_sliding(const Cube_surface_map<K>& map, std::vector<Point>& cube_points,
                       const std::vector<std::uint8_t>& vertex_face,
                       const std::vector<std::array<std::uint32_t, 4>>& tetrahedra, const std::vector<Point>& positions,
                       const std::vector<std::array<std::uint32_t, 3>>& boundary_triangles,
                       const std::vector<std::uint8_t>& boundary_patches, double tolerance,
                       Surface_error measure = Surface_error::PARAMETRIC)
    : map_(map), cube_(cube_points), face_(vertex_face), tetrahedra_(tetrahedra), positions_(positions),
      boundary_triangles_(boundary_triangles), boundary_patches_(boundary_patches), tolerance_(tolerance),
      measure_(measure),
      pending_(cube_points.size()), trial_(cube_points.size()), tried_(cube_points.size(), 0),
      star_begin_(cube_points.size() + 1, 0), fan_begin_(cube_points.size() + 1, 0)
  {
    for(const auto& t : boundary_triangles)
      for(std::uint32_t v : t) ++fan_begin_[v + 1];
    for(std::size_t v = 0; v < cube_.size(); ++v) fan_begin_[v + 1] += fan_begin_[v];
    fan_.resize(fan_begin_.back());
    {
      std::vector<std::size_t> fill(fan_begin_.begin(), fan_begin_.end() - 1);
      for(std::uint32_t t = 0; t < boundary_triangles.size(); ++t)
        for(std::uint32_t v : boundary_triangles[t]) fan_[fill[v]++] = t;
    }
    // The tetrahedra around each boundary vertex, to keep the parameterization valid.
    for(const auto& t : tetrahedra)
      for(std::uint32_t v : t)
        if(face_[v]) ++star_begin_[v + 1];
    for(std::size_t v = 0; v < cube_.size(); ++v) star_begin_[v + 1] += star_begin_[v];
    star_.resize(star_begin_.back());
    std::vector<std::size_t> fill(star_begin_.begin(), star_begin_.end() - 1);
    for(std::uint32_t t = 0; t < tetrahedra.size(); ++t)
      for(std::uint32_t v : tetrahedra[t])
        if(face_[v]) star_[fill[v]++] = t;
    // Every vertex's triangle of the map, a hint for its moves.
    triangle_ = map_.locate_vertices(cube_, boundary_triangles, boundary_patches);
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
    Index t = trial_[v].triangle;
    if(!tried_[v]) {
      std::array<double, 3> bary;
      t = triangle_[v] = map_.locate(f, cube_[v], bary, triangle_[v]);
    }
    const auto& tri = map_.triangles()[t];
    const int a1 = face_plane_axis(f, 0), a2 = face_plane_axis(f, 1);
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
      J[0] = along[a1];
      J[1] = along[a2];
    }
  }

  bool move(std::uint32_t v, double du, double dv, Point& position)
  {
    using namespace internal;
    const int f = face_[v];
    const Point& from = tried_[v] ? trial_[v].cube_point : cube_[v];
    Point c = from;
    const int axis = edge_axis(c);
    if(axis >= 0) {
      c[axis] += du;
    } else {
      c[face_plane_axis(f, 0)] += du;
      c[face_plane_axis(f, 1)] += dv;
    }
    // Stay strictly inside the face (or the edge): the vertex keeps its place in the cube's structure.
    const double margin = 1e-12;
    for(int a = 0; a < 3; ++a)
      if(c[a] != from[a] && !(c[a] > margin && c[a] < 1. - margin)) return false;
    for(std::size_t k = star_begin_[v]; k < star_begin_[v + 1]; ++k) {
      const auto& t = tetrahedra_[star_[k]];
      const Point& p0 = t[0] == v ? c : cube_[t[0]];
      const Point& p1 = t[1] == v ? c : cube_[t[1]];
      const Point& p2 = t[2] == v ? c : cube_[t[2]];
      const Point& p3 = t[3] == v ? c : cube_[t[3]];
      if(!(orientation_determinant(p0, p1, p2, p3) > 0)) return false;
    }
    std::array<double, 3> bary;
    const Index t = map_.locate(f, c, bary, tried_[v] ? trial_[v].triangle : triangle_[v]);
    const auto& tri = map_.triangles()[t];
    const auto& P = map_.surface_points();
    position = bary[0] * P[tri[0]] + bary[1] * P[tri[1]] + bary[2] * P[tri[2]];
    pending_[v] = {c, position, t};
    return true;
  }

  void take(std::uint32_t v)
  {
    trial_[v] = pending_[v];
    tried_[v] = 1;
  }

  /// Moves v to its trial position if its boundary triangles stay within the tolerance there.
  bool commit(std::uint32_t v)
  {
    if(!tried_[v]) return true;
    tried_[v] = 0;
    const Pending& p = trial_[v];
    if(!close_to_surface(v, p.cube_point, p.position, p.triangle)) return false;
    cube_[v] = p.cube_point;
    triangle_[v] = p.triangle;
    return true;
  }

  /// Whether the boundary triangles around v are within the tolerance of the surface where they are
  /// (the edges opposite v are not measured).
  bool within_tolerance(std::uint32_t v) const { return close_to_surface(v, cube_[v], positions_[v], triangle_[v]); }

private:
  // A boundary triangle around the vertex being moved, with the vertex at its new place.
  struct Fan_triangle
  {
    int face;
    std::array<std::uint32_t, 3> vertex;
    Point cube[3], position[3];
    internal::Vec3 normal;
    std::array<double, 2> gradient[2]; // of the barycentric coordinates b0 and b1, in the face's (u, w)
  };

  // Are the boundary triangles around v, with v at cube point c and position x, within the tolerance
  // of the surface? The error is piecewise linear on the overlay of a triangle with the face's
  // parameter triangulation, so it is largest at the overlay's vertices: the surface vertices that
  // the triangle covers and the crossings of its edges (it is zero at the triangle's corners).
  bool close_to_surface(std::uint32_t v, const Point& c, const Point& x, Index hint) const
  {
    // A hint per cube face: a vertex on a cube edge has triangles on two faces, and the other face's
    // hint comes from a neighbour located there (a tree query otherwise).
    std::array<Index, 7> face_hint;
    face_hint.fill(Cube_surface_map<K>::none);
    face_hint[map_.patches()[hint]] = hint;
    thread_local std::vector<Fan_triangle> fan;
    return make_fan(v, c, x, fan, face_hint) && edges_close(v, fan, face_hint) && covered_vertices_close(c, fan, face_hint);
  }

  // The boundary triangles around v, with v at cube point c and position x; false if one of them is
  // flat. `face_hint` gets a triangle of phi near them on each of their cube faces.
  bool make_fan(std::uint32_t v, const Point& c, const Point& x, std::vector<Fan_triangle>& fan,
                std::array<Index, 7>& face_hint) const
  {
    using namespace internal;
    fan.clear();
    for(std::size_t k = fan_begin_[v]; k < fan_begin_[v + 1]; ++k) {
      const auto& t = boundary_triangles_[fan_[k]];
      Fan_triangle& ft = fan.emplace_back();
      ft.face = boundary_patches_[fan_[k]];
      for(int i = 0; i < 3; ++i) {
        ft.vertex[i] = t[i];
        ft.cube[i] = t[i] == v ? c : cube_[t[i]];
        ft.position[i] = t[i] == v ? x : positions_[t[i]];
        if(face_hint[ft.face] == Cube_surface_map<K>::none && triangle_[t[i]] != Cube_surface_map<K>::none &&
           map_.patches()[triangle_[t[i]]] == ft.face)
          face_hint[ft.face] = triangle_[t[i]];
      }
      ft.normal = cross(ft.position[1] - ft.position[0], ft.position[2] - ft.position[0]);
      const double length = norm(ft.normal);
      if(!(length > 0)) return false;
      ft.normal = (1. / length) * ft.normal;
      const double area = face_orient(ft.face, ft.cube[0], ft.cube[1], ft.cube[2]);
      // The barycentric coordinates b0 = orient(p, c1, c2) / area and b1 = orient(p, c2, c0) / area
      // are affine in p: 1 and 0 at c0, plus their gradients times p - c0 in the face's coordinates
      // (u, w). Relative to a corner, since the triangles are so small that absolute coordinates
      // would cancel.
      const int u = face_plane_axis(ft.face, 0), w = face_plane_axis(ft.face, 1);
      for(int i = 0; i < 2; ++i) {
        const Point &q = ft.cube[(i + 1) % 3], &r = ft.cube[(i + 2) % 3];
        ft.gradient[i] = {(q[w] - r[w]) / area, (r[u] - q[u]) / area};
      }
    }
    return true;
  }

  // Whether the error at a cube point, given by its barycentric coordinates b in a triangle of the
  // fan, is within the tolerance.
  bool close(const Fan_triangle& ft, const Point& surface_point, const std::array<double, 3>& b) const
  {
    using namespace internal;
    const Point linear = b[0] * ft.position[0] + b[1] * ft.position[1] + b[2] * ft.position[2];
    return (measure_ == Surface_error::PARAMETRIC ? norm(surface_point - linear)
                                                  : std::abs(dot(surface_point - linear, ft.normal))) <= tolerance_;
  }

  // The error where the fan's edges cross the surface's edges. PARAMETRIC: the error along an edge
  // depends on the edge alone, so the edges opposite v keep their errors and each edge from v is
  // measured once (it has two triangles). GEOMETRIC: the triangles' planes move, all their edges are
  // measured.
  bool edges_close(std::uint32_t v, const std::vector<Fan_triangle>& fan, const std::array<Index, 7>& face_hint) const
  {
    const bool parametric = measure_ == Surface_error::PARAMETRIC;
    thread_local std::vector<std::uint32_t> measured; // the other ends of the edges from v measured
    measured.clear();
    for(const Fan_triangle& ft : fan)
      for(int j = 0; j < 3; ++j) {
        if(parametric) {
          const std::uint32_t from = ft.vertex[j], to = ft.vertex[(j + 1) % 3];
          if(from != v && to != v) continue;
          const std::uint32_t other = from == v ? to : from;
          if(std::find(measured.begin(), measured.end(), other) != measured.end()) continue;
          measured.push_back(other);
        }
        // The walk starts at v's end when the edge has one: the hint's triangle holds it.
        const int from = ft.vertex[(j + 1) % 3] == v ? (j + 1) % 3 : j, to = from == j ? (j + 1) % 3 : j;
        bool ok = true;
        map_.for_each_crossing(ft.face, ft.cube[from], ft.cube[to], face_hint[ft.face], [&](const Point& p, double s) {
          std::array<double, 3> b{0., 0., 0.};
          b[from] = 1. - s;
          b[to] = s;
          ok = ok && close(ft, p, b);
        });
        if(!ok) return false;
      }
    return true;
  }

  // The error at the surface vertices the fan covers: one search per cube face over the box of the
  // fan's triangles there (c, the moved vertex's cube point, starts it).
  bool covered_vertices_close(const Point& c, const std::vector<Fan_triangle>& fan, const std::array<Index, 7>& face_hint) const
  {
    using namespace internal;
    for(int f = 1; f <= 6; ++f) {
      Point low{INFINITY, INFINITY, INFINITY}, high{-INFINITY, -INFINITY, -INFINITY};
      bool on_face = false;
      for(const Fan_triangle& ft : fan) {
        if(ft.face != f) continue;
        on_face = true;
        for(const Point& p : ft.cube)
          for(int i = 0; i < 3; ++i) {
            low[i] = std::min(low[i], p[i]);
            high[i] = std::max(high[i], p[i]);
          }
      }
      if(!on_face) continue;
      bool ok = true;
      const int u = face_plane_axis(f, 0), w = face_plane_axis(f, 1);
      map_.for_each_vertex_in_box(f, low, high, c, face_hint[f], [&](Index m) {
        const Point& p = map_.cube_points()[m];
        for(const Fan_triangle& ft : fan) {
          if(!ok) return;
          if(ft.face != f) continue;
          const auto &g0 = ft.gradient[0], &g1 = ft.gradient[1];
          const double du = p[u] - ft.cube[0][u], dw = p[w] - ft.cube[0][w];
          const double b0 = 1. + g0[0] * du + g0[1] * dw, b1 = g1[0] * du + g1[1] * dw;
          const double b2 = 1. - b0 - b1;
          // Rounding may put a vertex on an edge of the fan just outside both its triangles.
          const double inside = -1e-12;
          if(b0 >= inside && b1 >= inside && b2 >= inside) ok = close(ft, map_.surface_points()[m], {b0, b1, b2});
        }
      });
      if(!ok) return false;
    }
    return true;
  }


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
  const std::vector<Point>& positions_;
  const std::vector<std::array<std::uint32_t, 3>>& boundary_triangles_;
  const std::vector<std::uint8_t>& boundary_patches_;
  double tolerance_;
  Surface_error measure_;
  std::vector<Index> triangle_;
  struct Pending
  {
    Point cube_point, position;
    Index triangle;
  };
  std::vector<Pending> pending_, trial_; // the last move, the trial position of each vertex
  std::vector<char> tried_;              // has the vertex a trial position away from its own?
  std::vector<std::size_t> star_begin_, fan_begin_;
  std::vector<std::uint32_t> star_, fan_;
};

} // namespace Meccano_3
} // namespace CGAL

#endif // CGAL_MECCANO_3_CUBE_SURFACE_SLIDING_H
