// Copyright (c) 2026 The Meccano_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The bijection phi between the boundary of the unit cube [0,1]^3 (or of a polycube) and the solid's
// surface: each patch of a cube-compatible partition (each chart of a polycube's) is mapped onto its
// cube face (its square) by Floater's mean value parameterization (CGAL Surface_mesh_parameterization),
// with its border on the square by chord length, side by side.

#ifndef CGAL_MECCANO_3_CUBE_SURFACE_MAP_H
#define CGAL_MECCANO_3_CUBE_SURFACE_MAP_H

#include <CGAL/license/Meccano_3.h>

#include <CGAL/Meccano_3/Meccano_result.h>
#include <CGAL/Meccano_3/Polycube.h>
#include <CGAL/Meccano_3/Polycube_surface_partition.h>
#include <CGAL/Meccano_3/Surface_partition.h>
#include <CGAL/Meccano_3/internal/cube_topology.h>
#include <CGAL/Meccano_3/internal/vec3.h>

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Eigen_solver_traits.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_parameterization/Mean_value_coordinates_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Square_border_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/parameterize.h>

#include <Eigen/SparseLU>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <type_traits>
#include <unordered_map>
#include <vector>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/parallel_for.h>
#endif

namespace CGAL {
namespace Meccano_3 {
namespace internal {

// Eigen's SparseLU for Surface_mesh_parameterization, as CGAL::Eigen_solver_traits gives it, but
// factoring once for the two systems of a patch: the parameterizer solves for u and for v with the
// same matrix, and CGAL's traits factor it for each.
class Sparse_lu_factored_once
{
  using Eigen_matrix = CGAL::Eigen_sparse_matrix<double>::EigenType;

public:
  using NT = double;
  using Vector = CGAL::Eigen_vector<double>;
  using Matrix = CGAL::Eigen_sparse_matrix<double>;

  bool linear_solver(const Matrix& A, const Vector& B, Vector& X, NT& D)
  {
    D = 1;
    const Eigen_matrix& a = A.eigen_object();
    State& s = *state_;
    if(!s.factored || !same(a, s.matrix)) {
      s.matrix = a;
      s.solver.compute(s.matrix);
      s.factored = s.solver.info() == Eigen::Success;
      if(!s.factored) return false;
    }
    X = Eigen::VectorXd(s.solver.solve(static_cast<const Eigen::VectorXd&>(B)));
    return s.solver.info() == Eigen::Success;
  }

private:
  static bool same(const Eigen_matrix& a, const Eigen_matrix& b)
  {
    const auto n = a.nonZeros();
    return a.isCompressed() && b.isCompressed() && a.rows() == b.rows() && a.cols() == b.cols() &&
           n == b.nonZeros() && std::equal(a.outerIndexPtr(), a.outerIndexPtr() + a.outerSize() + 1, b.outerIndexPtr()) &&
           std::equal(a.innerIndexPtr(), a.innerIndexPtr() + n, b.innerIndexPtr()) &&
           std::equal(a.valuePtr(), a.valuePtr() + n, b.valuePtr());
  }

  // Shared between copies, as in CGAL::Eigen_solver_traits: the parameterizer copies its traits.
  struct State
  {
    Eigen_matrix matrix; // the matrix factored, when `factored`
    Eigen::SparseLU<Eigen_matrix> solver;
    bool factored = false;
  };
  std::shared_ptr<State> state_ = std::make_shared<State>();
};

} // namespace internal

/// \ingroup PkgMeccano3Stages
/// A point of the cube's boundary: its face id (1..6) and its point of [0,1]^3.
struct Cube_point
{
  int face = 0;
  std::array<double, 3> point{};
};

/// \ingroup PkgMeccano3Stages
/// The bijection between the boundary of [0,1]^3 and a surface partitioned into six patches, piecewise
/// linear on the (refined) surface triangulation: every vertex has a point on the cube and the
/// triangles of each patch tile its face. Built from a partition onto a polycube instead, it is the
/// bijection between the polycube's boundary (in its grid's coordinates) and the surface, each chart
/// tiling its square; a face id is then a direction, the charts' squares of that normal. Queries go
/// both ways: `to_surface()` locates a cube point in its face's parameter triangulation (a walk from a
/// hint, or an AABB tree of the flattened surface), `to_cube()` finds the closest surface point (an
/// AABB tree) and interpolates.
///
/// \tparam K a CGAL kernel of double coordinates, `Exact_predicates_inexact_constructions_kernel` (the one
///         the package uses and tests): the map computes in doubles, K gives the types of its search trees
///         and of the parameterization.
template <class K>
class Cube_surface_map
{
  static_assert(std::is_same<typename K::FT, double>::value,
                "Meccano_3 computes in doubles: K must be a kernel of double coordinates, such as Epick");

public:
  using Point = std::array<double, 3>;
  using Index = std::uint32_t;
  static constexpr Index none = UINT32_MAX;

  /// Maps each patch of `partition` onto its face. Returns the status with the figures; on failure
  /// the map is empty.
  Face_map_report build(const Surface_partition& partition)
  {
    using namespace internal;
    const auto start = std::chrono::steady_clock::now();
    start_build(partition.points, partition.triangles);
    patch_ = partition.patch;
    chart_.resize(patch_.size());
    for(std::size_t t = 0; t < patch_.size(); ++t) chart_[t] = patch_[t] - 1u;
    const auto& edges = cube_edges();
    for(int k = 0; k < 12; ++k)
      set_border(partition.borders[k], corner_point(edges[k].corner[0]), corner_point(edges[k].corner[1]));
    std::vector<Chart> charts(6);
    for(int f = 1; f <= 6; ++f) {
      Chart& chart = charts[f - 1];
      chart.face = f;
      chart.plane = face_side(f);
      chart.name = "patch " + std::to_string(f);
      for(int c = 0; c < 8; ++c) {
        const auto faces = corner_faces(c);
        if(std::find(faces.begin(), faces.end(), f) != faces.end()) chart.corners.push_back({partition.corners[c], corner_point(c)});
      }
    }
    return finish_build(charts, "six patches mapped one-to-one onto their faces", start);
  }

  /// Maps each chart of `partition` (a partition of a surface onto `polycube`'s boundary) onto its
  /// square: the cube points are then the polycube's grid coordinates, and a triangle's face id is the
  /// direction of its square's outward normal. The border paths are laid on the polycube's edges by
  /// chord length, so the two charts along an edge agree. Returns the status with the figures
  /// (`INVALID_PARAMETER` for a partition that is not one onto `polycube`); on failure the map is
  /// empty.
  Face_map_report build(const Polycube& polycube, const Polycube_partition& partition)
  {
    const auto start = std::chrono::steady_clock::now();
    const auto& squares = polycube.boundary();
    if(!is_partition_onto(polycube, partition)) {
      clear();
      Face_map_report report;
      report.status = Error_code::INVALID_PARAMETER;
      report.message = "the partition is not one onto this polycube's boundary";
      return report;
    }
    start_build(partition.points, partition.triangles);
    chart_ = partition.chart;
    patch_.resize(chart_.size());
    for(std::size_t t = 0; t < chart_.size(); ++t) patch_[t] = std::uint8_t(squares[chart_[t]].face);
    auto grid_point = [](const Polycube::Cell& c) { return Point{double(c[0]), double(c[1]), double(c[2])}; };
    for(const Polycube_partition::Border& b : partition.borders) {
      Polycube::Cell to = b.from;
      ++to[b.axis];
      set_border(b.path, grid_point(b.from), grid_point(to));
    }
    std::vector<Chart> charts(squares.size());
    for(std::size_t s = 0; s < squares.size(); ++s) {
      const Polycube::Square& square = squares[s];
      Chart& chart = charts[s];
      chart.face = int(square.face);
      chart.plane = square.cell[normal_axis(square.face)] + face_coordinate(square.face);
      chart.name = "chart " + std::to_string(s);
      for(const Polycube::Cell& c : Polycube::square_corners(square)) {
        const auto at = std::lower_bound(partition.corner_points.begin(), partition.corner_points.end(), c, Polycube::by_z_y_x);
        chart.corners.push_back({partition.corners[std::size_t(at - partition.corner_points.begin())], grid_point(c)});
      }
    }
    return finish_build(charts, std::to_string(squares.size()) + " charts mapped one-to-one onto their squares", start);
  }

  void clear()
  {
    points_.clear();
    cube_.clear();
    triangles_.clear();
    patch_.clear();
    chart_.clear();
    tree_.reset();
    for(auto& tree : flat_trees_) tree.reset();
  }

  /// Moves every surface point to `f(point)`, a similarity such as a change of units: the cube points,
  /// the triangles and the patches stay.
  template <class Similarity>
  void transform_surface(const Similarity& f)
  {
    for(Point& p : points_) p = f(p);
    if(!points_.empty()) build_queries();
  }

  /// \name The piecewise linear map
  /// @{
  const std::vector<Point>& surface_points() const { return points_; }
  /// The point of every vertex on the boundary of [0,1]^3.
  const std::vector<Point>& cube_points() const { return cube_; }
  const std::vector<std::array<Index, 3>>& triangles() const { return triangles_; }
  /// The cube face id (1..6) of every triangle.
  const std::vector<std::uint8_t>& patches() const { return patch_; }
  /// @}

  /// The surface point of the cube point `c` (on face `face` of [0,1]^3). `hint`, a triangle near
  /// `c` (from an earlier `locate()`), makes the query a short walk; `triangle`, if given, receives
  /// the triangle of `c`.
  Point to_surface(int face, const Point& c, Index hint = none, Index* triangle = nullptr) const
  {
    using namespace internal;
    std::array<double, 3> bary;
    const Index t = locate(face, c, bary, hint);
    if(triangle) *triangle = t;
    const auto& v = triangles_[t];
    return bary[0] * points_[v[0]] + bary[1] * points_[v[1]] + bary[2] * points_[v[2]];
  }

  /// The triangle of face `face`'s parameter triangulation that contains the cube point `c`, and the
  /// barycentric coordinates of `c` in it (clamped to the triangle when `c` is outside by rounding).
  /// From `hint` it walks towards `c` across the triangles' edges; without a hint, or when the walk
  /// goes astray, the flattened surface's AABB tree answers.
  Index locate(int face, const Point& c, std::array<double, 3>& bary, Index hint = none) const
  {
    Index t = hint;
    if(t != none && patch_[t] == face && walk(face, c, t, bary)) return t;
    // One tree per face: on a cube edge, the closest triangle of all could lie on the adjacent face,
    // and the walks that start from the answer must start in `face`.
    const auto closest = flat_trees_[face]->closest_point_and_primitive(typename K::Point_3(c[0], c[1], c[2]));
    t = flat_index_[face][closest.second - flat_triangles_[face].begin()];
    barycentric(t, face, c, bary);
    clamp(bary);
    return t;
  }

  /// The triangle of the map that contains the cube point of every vertex of `triangles`, a
  /// triangulation of (part of) the cube's boundary with the cube face of each triangle in `faces`;
  /// `none` for the points no triangle uses. Each is a short walk from a neighbour's, in the order of
  /// the triangles. `barycentrics`, if given, receives the coordinates in those triangles.
  std::vector<Index> locate_vertices(const std::vector<Point>& cube_points,
                                     const std::vector<std::array<std::uint32_t, 3>>& triangles,
                                     const std::vector<std::uint8_t>& faces,
                                     std::vector<std::array<double, 3>>* barycentrics = nullptr) const
  {
    std::vector<Index> triangle(cube_points.size(), none);
    if(barycentrics) barycentrics->assign(cube_points.size(), {0., 0., 0.});
    std::array<Index, 7> last_on_face;
    last_on_face.fill(none);
    for(std::size_t t = 0; t < triangles.size(); ++t) {
      const int f = faces[t];
      Index hint = last_on_face[f];
      for(std::uint32_t v : triangles[t])
        if(triangle[v] != none && patch_[triangle[v]] == f) hint = triangle[v];
      for(std::uint32_t v : triangles[t]) {
        if(triangle[v] != none) continue;
        std::array<double, 3> b;
        triangle[v] = hint = locate(f, cube_points[v], b, hint);
        if(barycentrics) (*barycentrics)[v] = b;
      }
      last_on_face[f] = hint;
    }
    return triangle;
  }

  /// Calls `f(v)` for every vertex v of the map whose cube point lies in the triangle (a, b, c) of face
  /// `face`, searching from `hint`, a triangle of that face near the triangle.
  template <class Function>
  void for_each_vertex_in(int face, const Point& a, const Point& b, const Point& c, Index hint, Function f) const
  {
    using namespace internal;
    auto orient = [&](const Point& p, const Point& q, const Point& r) { return face_orient(face, p, q, r); };
    const double area = orient(a, b, c);
    Point low, high;
    for(int i = 0; i < 3; ++i) {
      low[i] = std::min({a[i], b[i], c[i]});
      high[i] = std::max({a[i], b[i], c[i]});
    }
    for_each_vertex_in_box(face, low, high, (1. / 3.) * (a + b + c), hint, [&](Index v) {
      const Point& p = cube_[v];
      if(area * orient(p, b, c) >= 0 && area * orient(a, p, c) >= 0 && area * orient(a, b, p) >= 0) f(v);
    });
  }

  /// Calls `f(v)` for the vertices v of the map's triangles of face `face` whose cube points lie in
  /// the box [low, high] (in the face's two coordinates) widened by a billionth of its size, so that
  /// rounding drops none, searching from the point `start` of the box (located from `hint`). The box
  /// must be connected to `start` through the face: a triangle or a fan of them containing it.
  template <class Function>
  void for_each_vertex_in_box(int face, const Point& low, const Point& high, const Point& start, Index hint,
                              Function f) const
  {
    using namespace internal;
    const int a1 = face_plane_axis(face, 0), a2 = face_plane_axis(face, 1);
    auto overlaps = [&](Index t) {
      double u0 = INFINITY, u1 = -INFINITY, v0 = INFINITY, v1 = -INFINITY;
      for(Index v : triangles_[t]) {
        u0 = std::min(u0, cube_[v][a1]);
        u1 = std::max(u1, cube_[v][a1]);
        v0 = std::min(v0, cube_[v][a2]);
        v1 = std::max(v1, cube_[v][a2]);
      }
      return u1 >= low[a1] && u0 <= high[a1] && v1 >= low[a2] && v0 <= high[a2];
    };
    // Visit stamps, per thread, so that a search costs what it visits.
    thread_local std::vector<Index> stack, triangle_stamp, vertex_stamp;
    thread_local Index stamp = 0;
    if(triangle_stamp.size() != triangles_.size() || vertex_stamp.size() != cube_.size() || stamp == none - 1) {
      triangle_stamp.assign(triangles_.size(), 0);
      vertex_stamp.assign(cube_.size(), 0);
      stamp = 0;
    }
    const double margin = 1e-9 * std::max(high[a1] - low[a1], high[a2] - low[a2]);
    const double u_low = low[a1] - margin, u_high = high[a1] + margin, v_low = low[a2] - margin,
                 v_high = high[a2] + margin;
    ++stamp;
    stack.clear();
    std::array<double, 3> bary;
    stack.push_back(locate(face, start, bary, hint));
    triangle_stamp[stack.back()] = stamp;
    while(!stack.empty()) {
      const Index t = stack.back();
      stack.pop_back();
      for(Index v : triangles_[t]) {
        if(vertex_stamp[v] == stamp) continue;
        vertex_stamp[v] = stamp;
        const Point& p = cube_[v];
        if(p[a1] >= u_low && p[a1] <= u_high && p[a2] >= v_low && p[a2] <= v_high) f(v);
      }
      for(int i = 0; i < 3; ++i) {
        const Index n = neighbor_[3 * t + i];
        if(n == none || patch_[n] != face || triangle_stamp[n] == stamp) continue;
        triangle_stamp[n] = stamp;
        if(overlaps(n)) stack.push_back(n);
      }
    }
  }

  /// Calls `f(p, s)` for every crossing of the segment [a, b] of face `face` with an edge of the face's
  /// parameter triangulation (where phi bends along the segment): p is the surface point, s in (0, 1)
  /// where the crossing is along [a, b]. Walks from `hint`. With the map's vertices inside a triangle,
  /// these are where the piecewise linear phi departs most from its linear interpolation.
  template <class Function>
  void for_each_crossing(int face, const Point& a, const Point& b, Index hint, Function f) const
  {
    using namespace internal;
    const int a1 = face_plane_axis(face, 0), a2 = face_plane_axis(face, 1);
    auto cross2 = [&](const Point& p, const Point& q, const Point& r) { return face_orient(face, p, q, r); };
    // Along the face's border (a cube edge, a polycube's grid line) the crossings are the map's
    // vertices on the segment, where a walk would stop at the first one: they are found as the
    // vertices "in" the flat triangle (a, b, a).
    for(int axis : {a1, a2})
      if(a[axis] == b[axis] && a[axis] == std::round(a[axis])) {
        const int other = axis == a1 ? a2 : a1;
        for_each_vertex_in(face, a, b, a, hint, [&](Index v) {
          const Point& p = cube_[v];
          const double s = (p[other] - a[other]) / (b[other] - a[other]);
          if(p[axis] == a[axis] && s > 0 && s < 1) f(points_[v], s);
        });
        return;
      }
    std::array<double, 3> bary;
    Index t = locate(face, a, bary, hint);
    Index previous = none;
    double position = 0; // how far along [a, b] the walk is
    // Where the segment meets a vertex of the triangulation (flat faces get an affine map, whose
    // vertices then lie on the mesh's dyadic lines), no edge of t is crossed beyond `position`: the
    // walk goes on from a triangle just beyond the vertex.
    auto step_beyond = [&](double s) {
      const double next = s + 1e-9;
      if(next >= 1) return false;
      Point x;
      for(int i = 0; i < 3; ++i) x[i] = a[i] + next * (b[i] - a[i]);
      t = locate(face, x, bary, t);
      previous = none;
      position = next;
      return true;
    };
    for(std::size_t step = 0; step < triangles_.size() + 64; ++step) {
      const auto& tri = triangles_[t];
      double exit_at;
      const int exit = exit_edge(face, a, b, t, previous, position, exit_at);
      if(exit < 0 || exit_at >= 1) {
        // b is in t, unless the segment runs along an edge of t (on from the vertex ahead on it) or
        // only touches t, from a vertex or an edge of t (within rounding) into the triangle beyond
        // (on from just beyond).
        double next_vertex;
        const int at = vertex_ahead(face, a, b, t, position, next_vertex);
        if(at >= 0 && next_vertex < 1) {
          f(points_[tri[at]], next_vertex);
          if(!step_beyond(next_vertex)) return;
          continue;
        }
        barycentric(t, face, b, bary);
        if(std::min({bary[0], bary[1], bary[2]}) >= -1e-9 || !step_beyond(position)) return;
        continue;
      }
      const Point &p = cube_[tri[exit]], &q = cube_[tri[(exit + 1) % 3]];
      const double sp = cross2(a, b, p), sq = cross2(a, b, q);
      if(sp == 0 || sq == 0) { // through a vertex
        f(points_[tri[sp == 0 ? exit : (exit + 1) % 3]], exit_at);
        if(!step_beyond(exit_at)) return;
        continue;
      }
      const double w = sp / (sp - sq); // where the crossing is on pq
      f((1. - w) * points_[tri[exit]] + w * points_[tri[(exit + 1) % 3]], exit_at);
      const Index n = neighbor_[3 * t + exit];
      if(n == none || patch_[n] != face) return; // the segment runs along the face's border
      previous = t;
      t = n;
      position = exit_at;
    }
  }

  /// The cube point of the surface point closest to `p`.
  template <class Point_3>
  Cube_point to_cube(const Point_3& p) const
  {
    using namespace internal;
    const typename K::Point_3 q(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
    const auto closest = tree_->closest_point_and_primitive(q);
    const Index t = static_cast<Index>(closest.second - triangle_3_.begin());
    const auto& v = triangles_[t];
    const Vec3 x = to_vec(closest.first);
    // Barycentric coordinates in the triangle's plane.
    const Vec3 e1 = points_[v[1]] - points_[v[0]], e2 = points_[v[2]] - points_[v[0]], d = x - points_[v[0]];
    const double a = dot(e1, e1), b = dot(e1, e2), c = dot(e2, e2), r = dot(d, e1), s = dot(d, e2);
    const double det = a * c - b * b;
    double l1 = det > 0 ? (c * r - b * s) / det : 0., l2 = det > 0 ? (a * s - b * r) / det : 0.;
    l1 = std::clamp(l1, 0., 1.);
    l2 = std::clamp(l2, 0., 1. - l1);
    Cube_point result;
    result.face = patch_[t];
    result.point = (1. - l1 - l2) * cube_[v[0]] + l1 * cube_[v[1]] + l2 * cube_[v[2]];
    return result;
  }

private:
  // The edge of triangle t of face `face` (not the one shared with `previous`) through which the
  // segment [a, b] leaves t first beyond `position`, and in `at` where along [a, b]; -1 if none.
  int exit_edge(int face, const Point& a, const Point& b, Index t, Index previous, double position, double& at) const
  {
    using internal::face_orient;
    const auto& tri = triangles_[t];
    int exit = -1;
    at = INFINITY;
    for(int i = 0; i < 3; ++i) {
      if(neighbor_[3 * t + i] == previous) continue;
      const Point &p = cube_[tri[i]], &q = cube_[tri[(i + 1) % 3]];
      const double sp = face_orient(face, a, b, p), sq = face_orient(face, a, b, q);
      if((sp > 0 && sq > 0) || (sp < 0 && sq < 0)) continue;
      const double denominator = face_orient(face, p, q, b) - face_orient(face, p, q, a);
      if(denominator == 0) continue;
      const double s = -face_orient(face, p, q, a) / denominator;
      if(s > position && s < at) {
        exit = i;
        at = s;
      }
    }
    return exit;
  }

  // The vertex of triangle t of face `face` on the line of [a, b] that comes first beyond `position`
  // (its index in t, -1 if none), and in `at` where along [a, b].
  int vertex_ahead(int face, const Point& a, const Point& b, Index t, double position, double& at) const
  {
    const int a1 = internal::face_plane_axis(face, 0), a2 = internal::face_plane_axis(face, 1);
    const auto& tri = triangles_[t];
    int vertex = -1;
    at = INFINITY;
    const double length2 = (b[a1] - a[a1]) * (b[a1] - a[a1]) + (b[a2] - a[a2]) * (b[a2] - a[a2]);
    for(int i = 0; i < 3; ++i) {
      const Point& p = cube_[tri[i]];
      if(internal::face_orient(face, a, b, p) != 0) continue;
      const double s = ((p[a1] - a[a1]) * (b[a1] - a[a1]) + (p[a2] - a[a2]) * (b[a2] - a[a2])) / length2;
      if(s > position && s < at) {
        vertex = i;
        at = s;
      }
    }
    return vertex;
  }

  void barycentric(Index t, int face, const Point& c, std::array<double, 3>& b) const
  {
    const int a1 = internal::face_plane_axis(face, 0), a2 = internal::face_plane_axis(face, 1);
    const auto& tri = triangles_[t];
    const double x0 = cube_[tri[0]][a1], y0 = cube_[tri[0]][a2];
    const double x1 = cube_[tri[1]][a1], y1 = cube_[tri[1]][a2];
    const double x2 = cube_[tri[2]][a1], y2 = cube_[tri[2]][a2];
    const double u = c[a1], v = c[a2];
    const double det = (x1 - x0) * (y2 - y0) - (x2 - x0) * (y1 - y0);
    b[1] = ((u - x0) * (y2 - y0) - (x2 - x0) * (v - y0)) / det;
    b[2] = ((x1 - x0) * (v - y0) - (u - x0) * (y1 - y0)) / det;
    b[0] = 1. - b[1] - b[2];
  }

  static void clamp(std::array<double, 3>& b)
  {
    if(std::min({b[0], b[1], b[2]}) >= 0) return;
    for(double& x : b) x = std::max(x, 0.);
    const double sum = b[0] + b[1] + b[2];
    for(double& x : b) x /= sum;
  }

  // Visibility walk in the parameter triangulation of `face`: across the edge facing c, the most
  // negative barycentric coordinate first. Gives up (returns false) after a bounded number of steps
  // or at the face's border, where the caller's fallback takes over.
  bool walk(int face, const Point& c, Index& t, std::array<double, 3>& b) const
  {
    const double tolerance = -1e-12;
    for(int step = 0; step < 256; ++step) {
      barycentric(t, face, c, b);
      int k = 0;
      for(int i = 1; i < 3; ++i)
        if(b[i] < b[k]) k = i;
      if(b[k] >= tolerance) {
        clamp(b);
        return true;
      }
      // The edge opposite corner k is halfedge (k + 1) mod 3 of the triangle.
      const Index next = neighbor_[3 * t + (k + 1) % 3];
      if(next == none || patch_[next] != face) return false;
      t = next;
    }
    return false;
  }

  // Whether the partition's charts, corners and borders are those of the polycube's boundary (what
  // the map reads of them: the map checks the rest).
  static bool is_partition_onto(const Polycube& polycube, const Polycube_partition& p)
  {
    if(p.chart.size() != p.triangles.size() || p.corners.size() != p.corner_points.size() ||
       !std::is_sorted(p.corner_points.begin(), p.corner_points.end(), Polycube::by_z_y_x))
      return false;
    for(const auto& t : p.triangles)
      for(std::uint32_t v : t)
        if(v >= p.points.size()) return false;
    for(std::uint32_t c : p.chart)
      if(c >= polycube.boundary().size()) return false;
    for(std::uint32_t v : p.corners)
      if(v >= p.points.size()) return false;
    for(const auto& b : p.borders) {
      if(b.axis < 0 || b.axis > 2) return false;
      for(std::uint32_t v : b.path)
        if(v >= p.points.size()) return false;
    }
    for(const Polycube::Square& s : polycube.boundary())
      for(const Polycube::Cell& c : Polycube::square_corners(s))
        if(!std::binary_search(p.corner_points.begin(), p.corner_points.end(), c, Polycube::by_z_y_x)) return false;
    return true;
  }

  // A disk of the surface and the square it maps onto: the square's plane (`face`'s normal
  // coordinate `plane`) and its four corners, each a surface vertex and its cube point.
  struct Chart
  {
    int face = 0;
    double plane = 0;
    std::string name;
    std::vector<std::pair<Index, Point>> corners;
    std::vector<Index> triangles;
  };

  void start_build(const std::vector<Point>& points, const std::vector<std::array<Index, 3>>& triangles)
  {
    points_ = points;
    triangles_ = triangles;
    cube_.assign(points_.size(), Point{0., 0., 0.});
    border_.assign(points_.size(), 0);
  }

  Face_map_report finish_build(std::vector<Chart>& charts, const std::string& success,
                               std::chrono::steady_clock::time_point start)
  {
    Face_map_report report;
    for(Index t = 0; t < triangles_.size(); ++t)
      if(chart_[t] < charts.size()) charts[chart_[t]].triangles.push_back(t);
    map_charts(charts, report);
    if(report.status == Error_code::SUCCESS) check(charts.size(), report);
    if(report.status != Error_code::SUCCESS) {
      clear();
    } else {
      build_queries();
      report.message = success;
    }
    report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return report;
  }

  // The points of a border path's vertices, by chord length from `c0` to `c1`: computed once per
  // border, so both charts that share it agree exactly.
  void set_border(const std::vector<Index>& path, const Point& c0, const Point& c1)
  {
    using namespace internal;
    std::vector<double> length(path.size(), 0.);
    for(std::size_t i = 1; i < path.size(); ++i) length[i] = length[i - 1] + norm(points_[path[i]] - points_[path[i - 1]]);
    for(std::size_t i = 0; i < path.size(); ++i) {
      const double t = i + 1 == path.size() ? 1. : length[i] / length.back();
      cube_[path[i]] = c0 + t * (c1 - c0);
      border_[path[i]] = 1;
    }
  }

  // The charts are independent (each writes the cube points of its inner vertices): mapped in
  // parallel, their figures gathered in chart order, by face.
  void map_charts(const std::vector<Chart>& charts, Face_map_report& report)
  {
    std::vector<Face_map_report> chart_reports(charts.size());
    auto map_one = [&](std::size_t c) { map_chart(charts[c], chart_reports[c]); };
#ifdef CGAL_LINKED_WITH_TBB
    tbb::parallel_for(std::size_t(0), charts.size(), map_one);
#else
    for(std::size_t c = 0; c < charts.size(); ++c) map_one(c);
#endif
    for(std::size_t c = 0; c < charts.size(); ++c) {
      const Face_map_report& r = chart_reports[c];
      const int f = charts[c].face - 1;
      report.patch_vertices[f] += r.patch_vertices[f];
      report.patch_triangles[f] += r.patch_triangles[f];
      report.border_discrepancy = std::max(report.border_discrepancy, r.border_discrepancy);
      if(r.status != Error_code::SUCCESS && report.status == Error_code::SUCCESS) {
        report.status = r.status;
        report.message = r.message;
      }
    }
  }

  using Patch_mesh = CGAL::Surface_mesh<typename K::Point_3>;

  // The chart's triangles as a mesh of their own; `global` gives each of its vertices' index in the
  // surface. False if they do not make a manifold surface.
  bool chart_mesh(const Chart& chart, Patch_mesh& mesh, std::vector<Index>& global) const
  {
    using vertex_descriptor = typename Patch_mesh::Vertex_index;
    std::unordered_map<Index, vertex_descriptor> local;
    for(Index t : chart.triangles) {
      std::array<vertex_descriptor, 3> v;
      for(int i = 0; i < 3; ++i) {
        const Index g = triangles_[t][i];
        const auto inserted = local.insert({g, vertex_descriptor()});
        if(inserted.second) {
          inserted.first->second = mesh.add_vertex(typename K::Point_3(points_[g][0], points_[g][1], points_[g][2]));
          global.push_back(g);
        }
        v[i] = inserted.first->second;
      }
      if(mesh.add_face(v[0], v[1], v[2]) == Patch_mesh::null_face()) return false;
    }
    return true;
  }

  // The chart's corners on its border, in the order of its border cycle, and their cube points.
  static void border_corners(const Chart& chart, const Patch_mesh& mesh, const std::vector<Index>& global,
                             typename Patch_mesh::Halfedge_index border,
                             std::vector<typename Patch_mesh::Vertex_index>& corners, std::vector<Point>& corner_points)
  {
    for(auto h : CGAL::halfedges_around_face(border, mesh)) {
      const Index g = global[mesh.source(h)];
      for(const auto& [vertex, point] : chart.corners)
        if(vertex == g) {
          corners.push_back(mesh.source(h));
          corner_points.push_back(point);
        }
    }
  }

  void map_chart(const Chart& chart, Face_map_report& report)
  {
    namespace SMP = CGAL::Surface_mesh_parameterization;
    using namespace internal;
    using Mesh = Patch_mesh;
    using vertex_descriptor = typename Mesh::Vertex_index;
    const int f = chart.face;
    auto fail = [&](const std::string& why) {
      report.status = Error_code::FACE_MAP_FAILED;
      report.message = chart.name + why;
    };
    Mesh mesh;
    std::vector<Index> global;
    if(!chart_mesh(chart, mesh, global)) return fail(" is not a manifold surface");
    report.patch_vertices[f - 1] = num_vertices(mesh);
    report.patch_triangles[f - 1] = num_faces(mesh);

    typename Mesh::Halfedge_index border;
    for(auto h : mesh.halfedges())
      if(mesh.is_border(h)) {
        border = h;
        break;
      }
    std::vector<vertex_descriptor> corners;
    std::vector<Point> corner_points;
    border_corners(chart, mesh, global, border, corners, corner_points);
    if(corners.size() != 4) return fail(" has " + std::to_string(corners.size()) + " corners on its border instead of 4");

    using Border = SMP::Square_border_arc_length_parameterizer_3<Mesh>;
    using Parameterizer = SMP::Mean_value_coordinates_parameterizer_3<Mesh, Border, Sparse_lu_factored_once>;
    auto uv = mesh.template add_property_map<vertex_descriptor, typename K::Point_2>("v:uv").first;
    const SMP::Error_code status =
      SMP::parameterize(mesh, Parameterizer(Border(corners[0], corners[1], corners[2], corners[3])), border, uv);
    if(status != SMP::OK) return fail(std::string(": ") + SMP::get_error_message(status));

    // The unit square onto the chart's square: each corner's (u, v) is one of the square's corners.
    Vec3 at[2][2];
    bool placed[2][2] = {{false, false}, {false, false}};
    for(std::size_t i = 0; i < 4; ++i) {
      const auto p = get(uv, corners[i]);
      const int u = p.x() > 0.5, v = p.y() > 0.5;
      at[u][v] = corner_points[i];
      placed[u][v] = true;
    }
    const Vec3 origin = at[0][0], du = at[1][0] - at[0][0], dv = at[0][1] - at[0][0];
    const bool square = placed[0][0] && placed[1][0] && placed[0][1] && placed[1][1] &&
                        std::abs(dot(du, du) - 1) + std::abs(dot(dv, dv) - 1) + std::abs(dot(du, dv)) == 0 &&
                        at[1][1] == origin + du + dv && origin[face_axis(f)] == chart.plane &&
                        du[face_axis(f)] == 0 && dv[face_axis(f)] == 0;
    if(!square) return fail(": its corners are not those of its square");
    for(vertex_descriptor v : mesh.vertices()) {
      const auto p = get(uv, v);
      const Vec3 c = origin + CGAL::to_double(p.x()) * du + CGAL::to_double(p.y()) * dv;
      const Index g = global[v];
      if(border_[g]) {
        // Compare with the shared chord-length points, which are kept.
        report.border_discrepancy = std::max(report.border_discrepancy, norm(c - cube_[g]));
      } else {
        cube_[g] = c;
      }
    }
  }

  // Every parameter triangle positively oriented on its face, and the charts' triangulations tiling
  // their unit squares: positive areas that sum to 1 per chart, with the borders fixed on the squares' sides.
  void check(std::size_t charts, Face_map_report& report) const
  {
    using namespace internal;
    std::vector<double> area(charts, 0.);
    report.min_parameter_area = INFINITY;
    for(Index t = 0; t < triangles_.size(); ++t) {
      const int f = patch_[t];
      const Vec3 n = cross(cube_[triangles_[t][1]] - cube_[triangles_[t][0]],
                           cube_[triangles_[t][2]] - cube_[triangles_[t][0]]);
      const double a = 0.5 * dot(n, face_normal(f));
      if(!(a > 0)) ++report.non_positive_triangles;
      report.min_parameter_area = std::min(report.min_parameter_area, a);
      area[chart_[t]] += a;
    }
    for(double a : area) report.max_area_defect = std::max(report.max_area_defect, std::abs(1. - a));
    if(report.non_positive_triangles > 0 || report.max_area_defect > 1e-9) {
      report.status = Error_code::FACE_MAP_FAILED;
      report.message = std::to_string(report.non_positive_triangles) +
                       " parameter triangles are not positively oriented; the largest area defect of a face is " +
                       std::to_string(report.max_area_defect);
    }
  }

  void build_queries()
  {
    // Triangle adjacency (across the edge from corner i to corner i+1) for the walks.
    internal::Triangle_surface adjacency;
    adjacency.points = points_;
    adjacency.triangles = triangles_;
    adjacency.build_adjacency();
    neighbor_.resize(adjacency.opposite.size());
    for(std::size_t h = 0; h < neighbor_.size(); ++h) neighbor_[h] = internal::Triangle_surface::face(adjacency.opposite[h]);
    auto triangle = [&](const std::vector<Point>& p, const std::array<Index, 3>& t) {
      auto point = [&](Index v) { return typename K::Point_3(p[v][0], p[v][1], p[v][2]); };
      return typename K::Triangle_3(point(t[0]), point(t[1]), point(t[2]));
    };
    triangle_3_.clear();
    for(int f = 1; f <= 6; ++f) {
      flat_triangles_[f].clear();
      flat_index_[f].clear();
    }
    for(Index t = 0; t < triangles_.size(); ++t) {
      triangle_3_.push_back(triangle(points_, triangles_[t]));
      flat_triangles_[patch_[t]].push_back(triangle(cube_, triangles_[t]));
      flat_index_[patch_[t]].push_back(t);
    }
    tree_ = std::make_unique<Tree>(triangle_3_.begin(), triangle_3_.end());
    tree_->accelerate_distance_queries();
    for(int f = 1; f <= 6; ++f) {
      flat_trees_[f] = std::make_unique<Tree>(flat_triangles_[f].begin(), flat_triangles_[f].end());
      flat_trees_[f]->accelerate_distance_queries();
    }
  }

  using Triangle_iterator = typename std::vector<typename K::Triangle_3>::const_iterator;
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, CGAL::AABB_triangle_primitive<K, Triangle_iterator>>>;

  std::vector<Point> points_, cube_;
  std::vector<std::array<Index, 3>> triangles_;
  std::vector<std::uint8_t> patch_;
  std::vector<Index> chart_; // per triangle, its chart (the cube's: its face id - 1)
  std::vector<char> border_;
  std::vector<Index> neighbor_; // per halfedge, the triangle across it
  std::vector<typename K::Triangle_3> triangle_3_;
  std::unique_ptr<Tree> tree_;
  // The flattened triangles of each face (index 1..6), their triangle ids and their trees.
  std::array<std::vector<typename K::Triangle_3>, 7> flat_triangles_;
  std::array<std::vector<Index>, 7> flat_index_;
  std::array<std::unique_ptr<Tree>, 7> flat_trees_;
};

} // namespace Meccano_3
} // namespace CGAL

#endif // CGAL_MECCANO_3_CUBE_SURFACE_MAP_H
