// Copyright (c) 2026 The Meccano_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The partition of a closed surface of any genus into charts, one per boundary square of a voxel
// polycube of it, with the polycube's boundary structure: each chart a disk with four corners, charts
// meeting along one path per polycube edge and at one vertex per polycube vertex.
//
// The surface is cut by the planes through the cells' centres. Those planes bound the dual cells,
// one around each grid point; where the surface separates the polycube's cell centres from the
// others, crossing each segment between an inside and an outside centre once and no other, and
// meets each dual cell in one disk or not at all, the pieces of the cut surface are dual to the
// polycube's boundary: a piece per boundary vertex, an arc of plane between two pieces per boundary
// edge, a crossing of a centres' segment per boundary square. Spokes from a vertex inside each piece
// to the middle of its arcs then cut the pieces into the charts. Every condition is checked: where one
// does not hold, the partition fails with the reason (a finer polycube may meet it).

#ifndef CGAL_MECCANO_3_POLYCUBE_SURFACE_PARTITION_H
#define CGAL_MECCANO_3_POLYCUBE_SURFACE_PARTITION_H

#include <CGAL/license/Meccano_3.h>

#include <CGAL/Meccano_3/Meccano_result.h>
#include <CGAL/Meccano_3/Polycube.h>
#include <CGAL/Meccano_3/internal/Disjoint_sets.h>
#include <CGAL/Meccano_3/internal/Triangle_surface.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <functional>
#include <map>
#include <queue>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Meccano_3 {

/// \ingroup PkgMeccano3Stages
/// A closed surface cut into charts, one per boundary square of a polycube (`Polycube::boundary()`).
/// The triangulation refines the input's without moving it: every point lies on an input triangle.
struct Polycube_partition
{
  using Point = std::array<double, 3>;
  /// A boundary edge of the polycube, from grid point `from` to `from` + 1 along `axis`, and the path
  /// of surface vertices between the charts of its two squares, from the corner of `from` on.
  struct Border
  {
    Polycube::Cell from;
    int axis;
    std::vector<std::uint32_t> path;
  };
  std::vector<Point> points;
  std::vector<std::array<std::uint32_t, 3>> triangles; ///< outward oriented
  std::vector<std::uint32_t> chart;                   ///< per triangle, its square's index in `Polycube::boundary()`
  std::vector<Polycube::Cell> corner_points;          ///< the polycube's boundary vertices, by z, y, x
  std::vector<std::uint32_t> corners;                 ///< per boundary vertex, the surface vertex there
  std::vector<Border> borders;                        ///< by `from` (z, y, x), then axis
};

/// \ingroup PkgMeccano3Stages
/// Where the grid of a voxel polycube lies: grid point (i, j, k) at sum_a (origin[a] + (i, j, k)[a]
/// cell_size) axes[a] (the frame of `Voxel_polycube_report`).
struct Polycube_grid
{
  std::array<std::array<double, 3>, 3> axes{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
  std::array<double, 3> origin{};
  double cell_size = 1;
};

namespace internal {

// The surface cut by the planes through cell centres, each vertex with its level along each axis:
// (coordinate - origin) / cell_size - 1/2, an integer on a plane, kept exact there through the cuts.
// A level within 1e-9 of an integer is that integer: a vertex so near a plane is on it, which
// spares the cuts slivers that rounding would flatten into the plane.
struct Leveled_surface
{
  Triangle_surface s;
  std::vector<std::array<double, 3>> level;

  static double snapped(double l)
  {
    const double k = std::round(l);
    return std::abs(l - k) < 1e-9 ? k : l;
  }

  std::uint32_t add_between(std::uint32_t u, std::uint32_t w, double t)
  {
    if(u > w) std::swap(u, w), t = 1 - t; // one point per edge, whichever triangle asks
    s.points.push_back(s.points[u] + t * (s.points[w] - s.points[u]));
    std::array<double, 3> l;
    for(int a = 0; a < 3; ++a) l[a] = level[u][a] == level[w][a] ? level[u][a] : snapped(level[u][a] + t * (level[w][a] - level[u][a]));
    level.push_back(l);
    return std::uint32_t(s.points.size() - 1);
  }
};

inline std::uint64_t edge_key(std::uint32_t u, std::uint32_t w)
{
  return (std::uint64_t(std::min(u, w)) << 32) | std::max(u, w);
}

// Splits the edges `marked` holds (edge keys, in any order, repeated or not) at their midpoints,
// each triangle into two, three or four.
inline void split_edges(Leveled_surface& ls, std::vector<std::uint64_t> marked)
{
  std::sort(marked.begin(), marked.end());
  marked.erase(std::unique(marked.begin(), marked.end()), marked.end());
  Triangle_surface& s = ls.s;
  std::unordered_map<std::uint64_t, std::uint32_t> midpoint;
  auto middle = [&](std::uint32_t u, std::uint32_t w) {
    const auto [at, fresh] = midpoint.emplace(edge_key(u, w), 0);
    if(fresh) at->second = ls.add_between(u, w, 0.5);
    return at->second;
  };
  std::vector<std::array<std::uint32_t, 3>> triangles;
  triangles.reserve(s.triangles.size());
  for(const auto& t : s.triangles) {
    std::array<std::uint32_t, 3> m;
    int count = 0, first = 0;
    for(int i = 0; i < 3; ++i) {
      const bool split = std::binary_search(marked.begin(), marked.end(), edge_key(t[i], t[(i + 1) % 3]));
      m[i] = split ? middle(t[i], t[(i + 1) % 3]) : Triangle_surface::none;
      if(split && (count++ == 0 || m[(i + 2) % 3] == Triangle_surface::none)) first = i;
    }
    const std::uint32_t a = t[first], b = t[(first + 1) % 3], c = t[(first + 2) % 3];
    const std::uint32_t mab = m[first], mbc = m[(first + 1) % 3], mca = m[(first + 2) % 3];
    if(count == 0) triangles.push_back(t);
    else if(count == 1) triangles.insert(triangles.end(), {{a, mab, c}, {mab, b, c}});
    else if(count == 2) triangles.insert(triangles.end(), {{mab, b, mbc}, {a, mab, mbc}, {a, mbc, c}});
    else triangles.insert(triangles.end(), {{a, mab, mca}, {mab, b, mbc}, {mca, mbc, c}, {mab, mbc, mca}});
  }
  s.triangles.swap(triangles);
  s.build_adjacency();
}

// Splits every edge longer than `length` until none is.
inline void split_long_edges(Leveled_surface& ls, double length)
{
  for(;;) {
    std::vector<std::uint64_t> marked;
    for(const auto& t : ls.s.triangles)
      for(int i = 0; i < 3; ++i)
        if(norm(ls.s.points[t[i]] - ls.s.points[t[(i + 1) % 3]]) > length) marked.push_back(edge_key(t[i], t[(i + 1) % 3]));
    if(marked.empty()) return;
    split_edges(ls, std::move(marked));
  }
}

// Cuts every triangle by the integer levels along `axis` strictly between its vertices' levels: a
// convex polygon cut slab by slab, each slab's part in a fan.
inline void cut_by_planes(Leveled_surface& ls, int axis)
{
  Triangle_surface& s = ls.s;
  std::unordered_map<std::uint64_t, std::vector<std::pair<long, std::uint32_t>>> cuts; // per edge, per level
  auto cut_point = [&](std::uint32_t u, std::uint32_t w, long k) {
    auto& on_edge = cuts[edge_key(u, w)];
    for(const auto& [level, v] : on_edge)
      if(level == k) return v;
    const double lu = ls.level[std::min(u, w)][axis], lw = ls.level[std::max(u, w)][axis];
    const std::uint32_t v = ls.add_between(std::min(u, w), std::max(u, w), (double(k) - lu) / (lw - lu));
    ls.level[v][axis] = double(k);
    on_edge.push_back({k, v});
    return v;
  };
  std::vector<std::array<std::uint32_t, 3>> triangles;
  triangles.reserve(s.triangles.size());
  // A polygon vertex and the triangle's side it lies on (its edge from corner e), or a corner.
  struct Corner
  {
    std::uint32_t v;
    int edge; // -1: the triangle's corner v itself
  };
  std::vector<Corner> polygon, below, above;
  auto emit = [&](const std::vector<Corner>& p) {
    for(std::size_t i = 1; i + 1 < p.size(); ++i) triangles.push_back({p[0].v, p[i].v, p[i + 1].v});
  };
  for(const auto& t : s.triangles) {
    double low = ls.level[t[0]][axis], high = low;
    for(std::uint32_t v : t) low = std::min(low, ls.level[v][axis]), high = std::max(high, ls.level[v][axis]);
    polygon = {{t[0], -1}, {t[1], -1}, {t[2], -1}};
    auto side_of = [&](const Corner& c, int i) { return c.edge < 0 ? c.v == t[i] || c.v == t[(i + 1) % 3] : c.edge == i; };
    for(long k = long(std::floor(low)) + 1; double(k) < high; ++k) {
      if(double(k) <= low) continue;
      below.clear();
      above.clear();
      for(std::size_t i = 0; i < polygon.size(); ++i) {
        const Corner& c = polygon[i];
        const Corner& n = polygon[(i + 1) % polygon.size()];
        const double dc = ls.level[c.v][axis] - double(k), dn = ls.level[n.v][axis] - double(k);
        if(dc <= 0) below.push_back(c);
        if(dc >= 0) above.push_back(c);
        if((dc < 0 && dn > 0) || (dc > 0 && dn < 0)) {
          int e = 0;
          while(!(side_of(c, e) && side_of(n, e))) ++e;
          const Corner cut{cut_point(t[e], t[(e + 1) % 3], k), e};
          below.push_back(cut);
          above.push_back(cut);
        }
      }
      emit(below);
      polygon.swap(above);
    }
    emit(polygon);
  }
  s.triangles.swap(triangles);
  s.build_adjacency();
}

// The polycube's boundary as the partition needs it: its vertices, its squares by the grid face
// they lie on (the lower cell along the normal axis, and the axis).
struct Polycube_boundary
{
  std::vector<Polycube::Cell> vertices;                             // by z, y, x
  std::vector<std::pair<std::array<int, 4>, std::uint32_t>> squares; // (lower cell, axis) -> square, sorted

  explicit Polycube_boundary(const Polycube& p)
  {
    const auto& boundary = p.boundary();
    for(std::uint32_t i = 0; i < boundary.size(); ++i) {
      for(const Polycube::Cell& c : corners(p, i)) vertices.push_back(c);
      const int a = normal_axis(boundary[i].face);
      Polycube::Cell low = boundary[i].cell;
      if(!face_coordinate(boundary[i].face)) --low[a];
      squares.push_back({{low[0], low[1], low[2], a}, i});
    }
    std::sort(vertices.begin(), vertices.end(), Polycube::by_z_y_x);
    vertices.erase(std::unique(vertices.begin(), vertices.end()), vertices.end());
    std::sort(squares.begin(), squares.end());
  }

  // The corners of square i, counter-clockwise seen from outside.
  static std::array<Polycube::Cell, 4> corners(const Polycube& p, std::uint32_t i)
  {
    const Polycube::Square& q = p.boundary()[i];
    const int a = normal_axis(q.face);
    const auto [u, v] = Polycube::in_plane_axes(a);
    Polycube::Cell c = q.cell;
    c[a] += face_coordinate(q.face);
    Polycube::Cell cu = c, cuv = c, cv = c;
    ++cu[u], ++cuv[u], ++cuv[v], ++cv[v];
    const bool counter_clockwise = face_coordinate(q.face) == (a != 1); // (u, v, a) right-handed unless a = 1
    return counter_clockwise ? std::array<Polycube::Cell, 4>{c, cu, cuv, cv} : std::array<Polycube::Cell, 4>{c, cv, cuv, cu};
  }

  std::uint32_t vertex(const Polycube::Cell& c) const
  {
    const auto at = std::lower_bound(vertices.begin(), vertices.end(), c, Polycube::by_z_y_x);
    return at != vertices.end() && *at == c ? std::uint32_t(at - vertices.begin()) : Triangle_surface::none;
  }
  std::uint32_t square(const Polycube::Cell& low, int axis) const
  {
    const std::array<int, 4> key{low[0], low[1], low[2], axis};
    const auto at = std::lower_bound(squares.begin(), squares.end(), std::make_pair(key, std::uint32_t(0)));
    return at != squares.end() && at->first == key ? at->second : Triangle_surface::none;
  }
};

// The pieces of the cut surface, each at a polycube boundary vertex.
struct Surface_pieces
{
  std::vector<Polycube::Cell> point;                 // per triangle, the grid point of its dual cell
  std::vector<std::uint32_t> piece;                  // per triangle
  std::vector<std::uint32_t> corner;                 // per piece, its polycube boundary vertex
  std::vector<std::vector<std::uint32_t>> triangles; // per piece
};

// A piece's boundary loop, counter-clockwise (the piece on its left), from its first halfedge.
inline std::vector<std::uint32_t> piece_loop(const Triangle_surface& s, const std::vector<std::uint32_t>& piece,
                                             std::uint32_t id, std::uint32_t start)
{
  std::vector<std::uint32_t> loop;
  std::uint32_t h = start;
  do {
    loop.push_back(h);
    std::uint32_t g = Triangle_surface::next(h);
    while(piece[Triangle_surface::face(s.opposite[g])] == id) g = Triangle_surface::next(s.opposite[g]);
    h = g;
  } while(h != start && loop.size() <= 3 * s.triangles.size());
  return loop;
}

// The spokes that cut a piece into the corners of its charts.
class Piece_cutter
{
public:
  Piece_cutter(const Triangle_surface& s, const std::vector<std::uint32_t>& piece)
      : s_(s), piece_(piece), mark_(s.points.size(), 0), distance_(s.points.size(), infinity), before_(s.points.size(), 0)
  {}

  // Cuts piece `id` (boundary halfedges `loop`, each arc's middle vertex `middle`, in the loop's
  // order) by spokes from a vertex inside it; stores the spokes (from that vertex to each middle, arc
  // by arc) and returns false when no spokes were found.
  bool cut(std::uint32_t id, const std::vector<std::uint32_t>& loop, const std::vector<std::uint32_t>& middle,
           std::vector<std::vector<std::uint32_t>>& spokes)
  {
    const std::size_t k = middle.size();
    spokes.assign(k, {});
    // Centres to try: vertices two edges or more from the loop (their ring inside the piece) with at
    // least a ring vertex per spoke first, the farthest from the loop, then of the largest degree.
    std::vector<std::uint32_t> vertices, front;
    for(std::uint32_t h : loop) {
      mark(s_.source(h), on_loop, vertices);
      front.push_back(s_.source(h));
    }
    std::vector<std::pair<std::array<long, 4>, std::uint32_t>> centres;
    for(long depth = 1; !front.empty(); ++depth) {
      std::vector<std::uint32_t> next;
      for(std::uint32_t v : front)
        for_each_neighbor(v, [&](std::uint32_t w) {
          if(mark_[w] == free_vertex && piece_[Triangle_surface::face(s_.out_halfedge[w])] == id) {
            mark(w, inside, vertices);
            next.push_back(w);
          }
        });
      for(std::uint32_t v : next) {
        long degree = 0;
        for_each_neighbor(v, [&](std::uint32_t) { ++degree; });
        centres.push_back({{depth >= 2 && degree >= long(k), depth, degree, -long(v)}, v});
      }
      front.swap(next);
    }
    std::sort(centres.rbegin(), centres.rend());
    // The spokes as the forest's paths from a centre; where two middles fall in one tree, spoke
    // after spoke through ring vertices in the arcs' order, each path apart from those before. A
    // path may pass round the ring and shut the next ring vertex off from its arc: the spokes then
    // start from another arc, or from another centre.
    std::vector<std::uint32_t> turned(k);
    bool ok = false;
    for(std::size_t c = 0; c < std::min<std::size_t>(centres.size(), 16) && !ok; ++c)
      ok = forest_spokes(centres[c].second, middle, spokes);
    for(std::size_t c = 0; c < std::min<std::size_t>(centres.size(), 3) && !ok; ++c)
      for(std::size_t first = 0; first < k && !ok; ++first) {
        for(std::size_t j = 0; j < k; ++j) turned[j] = middle[(first + j) % k];
        ok = ring_slots(centres[c].second, turned, spokes);
        for(std::size_t j = 0; ok && j < k; ++j) ok = path(spokes[j], turned[j]);
        if(ok) std::rotate(spokes.rbegin(), spokes.rbegin() + long(first), spokes.rend());
        for(std::uint32_t v : vertices)
          if(mark_[v] == taken) mark_[v] = inside;
      }
    for(std::uint32_t v : vertices) mark_[v] = free_vertex;
    return ok;
  }

private:
  enum : std::uint8_t { free_vertex = 0, on_loop = 1, inside = 2, taken = 3 };

  void mark(std::uint32_t v, std::uint8_t m, std::vector<std::uint32_t>& touched)
  {
    mark_[v] = m;
    touched.push_back(v);
  }

  template <class F>
  void for_each_neighbor(std::uint32_t v, const F& f) const
  {
    const std::uint32_t first = s_.out_halfedge[v];
    std::uint32_t h = first;
    do {
      f(s_.target(h));
      h = s_.next_around_source(h);
    } while(h != first);
  }

  // The spokes' first edges: ring vertices of the centre in the arcs' order, each inside the piece
  // or the arc's middle itself, nearest to its middle with room left for the spokes after it;
  // spokes[j] = {centre, ring vertex}.
  bool ring_slots(std::uint32_t centre, const std::vector<std::uint32_t>& middle, std::vector<std::vector<std::uint32_t>>& spokes)
  {
    std::vector<std::uint32_t> ring;
    for_each_neighbor(centre, [&](std::uint32_t w) { ring.push_back(w); });
    const std::size_t d = ring.size(), k = middle.size();
    if(d < k) return false;
    const std::size_t none = std::size_t(-1);
    auto best_in = [&](std::size_t from, std::size_t to, std::size_t j) { // among ring positions [from, to]
      std::size_t best = none;
      double best_distance = 0;
      for(std::size_t r = from; r <= to; ++r) {
        const std::uint32_t w = ring[r % d];
        if(mark_[w] != inside && w != middle[j]) continue;
        const double distance = norm(s_.points[w] - s_.points[middle[j]]);
        if(best == none || distance < best_distance) best = r, best_distance = distance;
      }
      return best;
    };
    const std::size_t first = best_in(0, d - 1, 0);
    if(first == none) return false;
    spokes[0] = {centre, ring[first]};
    for(std::size_t j = 1, previous = first; j < k; ++j) {
      previous = best_in(previous + 1, first + d - (k - j), j);
      if(previous == none) return false;
      spokes[j] = {centre, ring[previous % d]};
    }
    mark_[centre] = taken;
    for(const auto& spoke : spokes)
      if(mark_[spoke[1]] == inside) mark_[spoke[1]] = taken;
    return true;
  }

  // Shortest paths through free inside vertices from `sources` (each at distance 0, each the root of
  // its tree), reaching the vertices `ends` without passing through them, until `wanted` of them are
  // reached. Leaves `distance_` and `before_` set on the vertices it adds to `touched`.
  void grow(const std::vector<std::uint32_t>& sources, const std::vector<std::uint32_t>& ends, std::size_t wanted,
            std::vector<std::uint32_t>& touched)
  {
    using Entry = std::pair<double, std::uint32_t>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
    for(std::uint32_t v : sources) {
      distance_[v] = 0;
      before_[v] = v;
      touched.push_back(v);
      queue.push({0., v});
    }
    std::size_t reached = 0;
    while(!queue.empty() && reached < wanted) {
      const auto [dist, v] = queue.top();
      queue.pop();
      if(dist > distance_[v]) continue;
      if(std::find(ends.begin(), ends.end(), v) != ends.end()) { // reached, not passed through
        ++reached;
        continue;
      }
      for_each_neighbor(v, [&, dist = dist, v = v](std::uint32_t w) {
        if(mark_[w] != inside && std::find(ends.begin(), ends.end(), w) == ends.end()) return;
        const double through = dist + norm(s_.points[w] - s_.points[v]);
        if(through >= distance_[w]) return;
        if(distance_[w] == infinity) touched.push_back(w);
        distance_[w] = through;
        before_[w] = v;
        queue.push({through, w});
      });
    }
  }

  // The path of the tree `grow()` left from its root to `end`, empty when it did not reach it.
  std::vector<std::uint32_t> traced(std::uint32_t end) const
  {
    std::vector<std::uint32_t> path;
    if(distance_[end] == infinity) return path;
    for(std::uint32_t v = end;; v = before_[v]) {
      path.push_back(v);
      if(before_[v] == v) break;
    }
    std::reverse(path.begin(), path.end());
    return path;
  }

  // The spokes as the paths of a shortest-path forest grown from the centre's ring vertices inside
  // the piece: paths of different trees never meet, so spokes whose middles lie in different trees
  // are the spokes wanted, in the arcs' order. False when two middles lie in one tree.
  bool forest_spokes(std::uint32_t centre, const std::vector<std::uint32_t>& middle, std::vector<std::vector<std::uint32_t>>& spokes)
  {
    std::vector<std::uint32_t> ring, touched, roots;
    for_each_neighbor(centre, [&](std::uint32_t w) {
      if(mark_[w] == inside) ring.push_back(w);
    });
    mark_[centre] = taken; // no path passes through it
    grow(ring, middle, middle.size(), touched);
    mark_[centre] = inside;
    for(std::size_t j = 0; j < middle.size(); ++j) {
      spokes[j] = traced(middle[j]);
      if(spokes[j].empty()) break;
      spokes[j].insert(spokes[j].begin(), centre);
      roots.push_back(spokes[j][1]);
    }
    for(std::uint32_t v : touched) distance_[v] = infinity;
    std::sort(roots.begin(), roots.end());
    return roots.size() == middle.size() && std::adjacent_find(roots.begin(), roots.end()) == roots.end();
  }

  // Extends spoke {centre, ring vertex} along a shortest path through free inside vertices to `end`.
  bool path(std::vector<std::uint32_t>& spoke, std::uint32_t end)
  {
    if(spoke[1] == end) return true;
    std::vector<std::uint32_t> touched;
    grow({spoke[1]}, {end}, 1, touched);
    const std::vector<std::uint32_t> rest = traced(end);
    for(std::size_t i = 1; i < rest.size(); ++i) {
      spoke.push_back(rest[i]);
      if(rest[i] != end) mark_[rest[i]] = taken;
    }
    for(std::uint32_t v : touched) distance_[v] = infinity;
    return !rest.empty();
  }

  static constexpr double infinity = 1e300;

  const Triangle_surface& s_;
  const std::vector<std::uint32_t>& piece_;
  std::vector<std::uint8_t> mark_;
  std::vector<double> distance_;
  std::vector<std::uint32_t> before_;
};

// The input in flat arrays with its levels along the grid, its edges split to half a cell (so that
// most pieces hold vertices of their own), cut by the planes through the cell centres.
// Returns the reason when the input is not a closed oriented manifold, or spans more cells than
// any polycube's grid (`voxel_polycube()` takes up to 256 along the longest side).
template <class PointRange, class TriangleRange>
std::string cut_surface(const PointRange& points, const TriangleRange& triangles, const Polycube_grid& grid, Leveled_surface& ls)
{
  ls = Leveled_surface();
  for(const auto& p : points) {
    const Vec3 q{double(p[0]), double(p[1]), double(p[2])};
    ls.s.points.push_back(q);
    std::array<double, 3> l;
    for(int a = 0; a < 3; ++a) l[a] = Leveled_surface::snapped((dot(grid.axes[a], q) - grid.origin[a]) / grid.cell_size - 0.5);
    ls.level.push_back(l);
  }
  for(const auto& l : ls.level)
    for(double x : l)
      if(!(std::abs(x) <= 600)) return "the surface spans more than 600 cells of the grid";
  for(const auto& t : triangles) {
    ls.s.triangles.push_back({std::uint32_t(t[0]), std::uint32_t(t[1]), std::uint32_t(t[2])});
    for(std::uint32_t v : ls.s.triangles.back())
      if(v >= ls.s.points.size()) return "a triangle's vertex index is beyond the points";
  }
  if(ls.s.triangles.empty() || !ls.s.build_adjacency()) return "the surface is not a closed oriented manifold";
  split_long_edges(ls, 0.5 * grid.cell_size);
  for(int a = 0; a < 3; ++a) cut_by_planes(ls, a);
  return {};
}

inline bool is_integer(double x) { return x == std::floor(x); }

// The components of the cut surface in the dual cells: the triangles of a cell connected through
// edges, in the order of the cells (z, y, x), then of their first triangle. Empty when a triangle
// lies in a plane through cell centres.
inline std::vector<std::vector<std::uint32_t>> cell_components(const Leveled_surface& ls, std::vector<Polycube::Cell>& point,
                                                               std::vector<std::uint32_t>& component)
{
  const Triangle_surface& s = ls.s;
  const std::uint32_t n = std::uint32_t(s.triangles.size());
  point.resize(n);
  for(std::uint32_t f = 0; f < n; ++f)
    for(int a = 0; a < 3; ++a) {
      const double centroid = (ls.level[s.triangles[f][0]][a] + ls.level[s.triangles[f][1]][a] + ls.level[s.triangles[f][2]][a]) / 3;
      if(is_integer(centroid)) return {};
      point[f][a] = int(std::floor(centroid)) + 1;
    }
  std::vector<std::uint32_t> order(n);
  for(std::uint32_t f = 0; f < n; ++f) order[f] = f;
  std::stable_sort(order.begin(), order.end(), [&](std::uint32_t x, std::uint32_t y) { return Polycube::by_z_y_x(point[x], point[y]); });
  component.assign(n, Triangle_surface::none);
  std::vector<std::vector<std::uint32_t>> components;
  for(std::uint32_t seed : order) {
    if(component[seed] != Triangle_surface::none) continue;
    const std::uint32_t id = std::uint32_t(components.size());
    components.emplace_back(1, seed);
    component[seed] = id;
    for(std::size_t j = 0; j < components[id].size(); ++j)
      for(int e = 0; e < 3; ++e) {
        const std::uint32_t g = Triangle_surface::face(s.opposite[3 * components[id][j] + e]);
        if(component[g] == Triangle_surface::none && point[g] == point[seed]) {
          component[g] = id;
          components[id].push_back(g);
        }
      }
  }
  return components;
}

// Joins each group of components without a crossing, where the surface dips across a plane between
// centres (near a point or a line where it touches the plane), to its neighbours in the dual cell
// it shares most boundary with (all of them there: a dip that leaves a cell and comes back splits
// that cell's piece in two, which it joins again), until none is left. `members` and `crossing`
// are per group root: its components, and the one with crossings (none while it has none).
inline void join_dips(const Triangle_surface& s, const std::vector<std::vector<std::uint32_t>>& components,
                      const std::vector<std::uint32_t>& component, const std::vector<Polycube::Cell>& point, Disjoint_sets& groups,
                      std::vector<std::vector<std::uint32_t>>& members, std::vector<std::uint32_t>& crossing)
{
  const std::uint32_t m = std::uint32_t(components.size());
  std::vector<std::uint32_t> shared(m, 0), neighbors;
  for(bool merged = true; merged;) {
    merged = false;
    for(std::uint32_t c = 0; c < m; ++c) {
      if(groups.find(c) != c || crossing[c] != Triangle_surface::none) continue;
      neighbors.clear();
      for(std::uint32_t d : members[c])
        for(std::uint32_t f : components[d])
          for(int e = 0; e < 3; ++e) {
            const std::uint32_t g = groups.find(component[Triangle_surface::face(s.opposite[3 * f + e])]);
            if(g != c && shared[g]++ == 0) neighbors.push_back(g);
          }
      if(neighbors.empty()) continue;
      auto cell_of = [&](std::uint32_t g) { return point[components[crossing[g] != Triangle_surface::none ? crossing[g] : g][0]]; };
      std::sort(neighbors.begin(), neighbors.end(), [&](std::uint32_t x, std::uint32_t y) { return Polycube::by_z_y_x(cell_of(x), cell_of(y)); });
      std::size_t best = 0, best_shared = 0;
      for(std::size_t i = 0, j; i < neighbors.size(); i = j) {
        std::size_t total = 0;
        for(j = i; j < neighbors.size() && cell_of(neighbors[j]) == cell_of(neighbors[i]); ++j) total += shared[neighbors[j]];
        if(total > best_shared) best = i, best_shared = total;
      }
      const Polycube::Cell target = cell_of(neighbors[best]);
      for(std::uint32_t g : neighbors) shared[g] = 0;
      for(std::size_t i = best; i < neighbors.size() && cell_of(neighbors[i]) == target; ++i) {
        const std::uint32_t g = neighbors[i], root = groups.find(c), kept = std::min(crossing[root], crossing[g]);
        groups.unite(root, g);
        const std::uint32_t joined = groups.find(root), other = joined == root ? g : root;
        crossing[joined] = kept;
        members[joined].insert(members[joined].end(), members[other].begin(), members[other].end());
        members[other].clear();
      }
      merged = true;
    }
  }
}

// The pieces: the components that hold a crossing, each with the dips it joins. Returns the reason
// when a triangle lies in a plane, or the pieces are not one per polycube boundary vertex.
inline std::string find_pieces(const Leveled_surface& ls, const Polycube_boundary& boundary,
                               const std::vector<std::uint32_t>& square_of, Surface_pieces& pieces)
{
  const Triangle_surface& s = ls.s;
  pieces = Surface_pieces();
  std::vector<std::uint32_t> component;
  const std::vector<std::vector<std::uint32_t>> components = cell_components(ls, pieces.point, component);
  if(components.empty()) return "a triangle lies in a plane through cell centres";
  const std::uint32_t m = std::uint32_t(components.size());
  std::vector<std::vector<std::uint32_t>> members(m);
  std::vector<std::uint32_t> crossing(m, Triangle_surface::none);
  for(std::uint32_t c = 0; c < m; ++c) {
    members[c] = {c};
    for(std::uint32_t f : components[c])
      for(std::uint32_t v : s.triangles[f])
        if(square_of[v] != Triangle_surface::none) crossing[c] = c;
  }
  Disjoint_sets groups(m);
  join_dips(s, components, component, pieces.point, groups, members, crossing);
  // One piece per group, in the order of their crossing components.
  std::vector<std::uint32_t> roots;
  for(std::uint32_t c = 0; c < m; ++c)
    if(groups.find(c) == c) roots.push_back(c);
  std::sort(roots.begin(), roots.end(), [&](std::uint32_t x, std::uint32_t y) { return crossing[x] < crossing[y]; });
  pieces.piece.assign(s.triangles.size(), Triangle_surface::none);
  std::vector<char> reached(boundary.vertices.size(), 0);
  std::size_t twice = 0, stray = 0;
  for(std::uint32_t root : roots) {
    const std::uint32_t id = std::uint32_t(pieces.triangles.size());
    std::sort(members[root].begin(), members[root].end());
    pieces.triangles.emplace_back();
    for(std::uint32_t c : members[root])
      for(std::uint32_t f : components[c]) {
        pieces.piece[f] = id;
        pieces.triangles[id].push_back(f);
      }
    const std::uint32_t corner = crossing[root] == Triangle_surface::none
                                   ? Triangle_surface::none : boundary.vertex(pieces.point[components[crossing[root]][0]]);
    pieces.corner.push_back(corner);
    if(corner == Triangle_surface::none) ++stray;
    else twice += reached[corner]++ != 0;
  }
  const std::size_t missing = std::size_t(std::count(reached.begin(), reached.end(), 0));
  if(twice + stray + missing == 0) return {};
  return "the surface meets " + std::to_string(twice) + " dual cells in several pieces, " + std::to_string(stray) +
         " away from the polycube's boundary, and misses " + std::to_string(missing) + " of its " +
         std::to_string(boundary.vertices.size()) + " boundary vertices";
}

// Per vertex, the boundary square whose cells' centres it lies between (none off the centres'
// segments, and on a segment between centres on one side, which the surface crosses where it dips
// across it, an even number of times). Returns the reason unless each square has exactly one.
inline std::string find_crossings(const Leveled_surface& ls, const Polycube_boundary& boundary,
                                  std::vector<std::uint32_t>& square_of)
{
  square_of.assign(ls.s.points.size(), Triangle_surface::none);
  std::vector<std::uint32_t> count(boundary.squares.size(), 0);
  for(std::uint32_t v = 0; v < ls.s.points.size(); ++v) {
    const auto& l = ls.level[v];
    const int off = int(!is_integer(l[0])) + int(!is_integer(l[1])) + int(!is_integer(l[2]));
    if(off == 0) return "the surface passes through a cell centre";
    if(off > 1) continue;
    const int a = !is_integer(l[0]) ? 0 : !is_integer(l[1]) ? 1 : 2;
    Polycube::Cell low;
    for(int b = 0; b < 3; ++b) low[b] = int(std::floor(l[b]));
    square_of[v] = boundary.square(low, a);
    if(square_of[v] != Triangle_surface::none) ++count[square_of[v]];
  }
  const std::size_t twice = std::size_t(std::count_if(count.begin(), count.end(), [](std::uint32_t c) { return c > 1; }));
  const std::size_t never = std::size_t(std::count(count.begin(), count.end(), 0u));
  if(twice + never == 0) return {};
  return "the surface crosses " + std::to_string(twice) + " of the " + std::to_string(count.size()) +
         " segments across the polycube's boundary more than once and " + std::to_string(never) + " never";
}

// The boundary loop of the triangles `faces` labelled `id`, counter-clockwise, when they form a
// disk (one simple loop, Euler characteristic 1); empty otherwise.
inline std::vector<std::uint32_t> disk_loop(const Triangle_surface& s, const std::vector<std::uint32_t>& label, std::uint32_t id,
                                            const std::vector<std::uint32_t>& faces)
{
  std::vector<std::uint32_t> vertices;
  std::uint32_t start = Triangle_surface::none;
  std::size_t border = 0;
  for(std::uint32_t f : faces)
    for(int e = 0; e < 3; ++e) {
      vertices.push_back(s.triangles[f][e]);
      if(label[Triangle_surface::face(s.opposite[3 * f + e])] != id) {
        ++border;
        if(start == Triangle_surface::none) start = 3 * f + e;
      }
    }
  if(start == Triangle_surface::none) return {};
  std::sort(vertices.begin(), vertices.end());
  vertices.erase(std::unique(vertices.begin(), vertices.end()), vertices.end());
  std::vector<std::uint32_t> loop = piece_loop(s, label, id, start), loop_vertices;
  for(std::uint32_t h : loop) loop_vertices.push_back(s.source(h));
  std::sort(loop_vertices.begin(), loop_vertices.end());
  const bool disk = loop.size() == border && std::adjacent_find(loop_vertices.begin(), loop_vertices.end()) == loop_vertices.end() &&
                    long(vertices.size()) - long(3 * faces.size() + border) / 2 + long(faces.size()) == 1;
  return disk ? loop : std::vector<std::uint32_t>();
}

// A piece's boundary split at its crossings into arcs, one per polycube edge at its vertex.
struct Piece_arcs
{
  std::vector<std::uint32_t> loop;     // its boundary halfedges, counter-clockwise
  std::vector<std::size_t> crossing;   // the loop positions whose source is a crossing
  std::vector<std::uint32_t> middle;   // per arc (crossing j to j + 1), its middle vertex
  std::vector<std::uint32_t> neighbor; // per arc, the piece across it
};

enum class Piece_status { cut, too_small, broken };

// The vertex of `inner` nearest the middle of the path first, inner..., last by length (the first
// of two as near): the spokes then meet their arc across it where they would run along it to a
// middle by count among unevenly spaced vertices (and a chart's map squeeze what lies between).
inline std::uint32_t middle_by_length(const Triangle_surface& s, std::uint32_t first, const std::vector<std::uint32_t>& inner,
                                      std::uint32_t last)
{
  std::vector<double> at(inner.size());
  double length = 0;
  for(std::size_t i = 0; i < inner.size(); ++i) at[i] = length += norm(s.points[inner[i]] - s.points[i > 0 ? inner[i - 1] : first]);
  length += norm(s.points[last] - s.points[inner.back()]);
  std::size_t best = 0;
  for(std::size_t i = 1; i < inner.size(); ++i)
    if(std::abs(2 * at[i] - length) < std::abs(2 * at[best] - length)) best = i;
  return inner[best];
}

// The arcs of piece `id`, when it is a disk whose boundary goes from crossing to crossing along
// arcs each next to one piece. An arc's middle is the same from both sides.
inline Piece_status piece_arcs(const Triangle_surface& s, const Surface_pieces& pieces, const std::vector<std::uint32_t>& square_of,
                               std::uint32_t id, Piece_arcs& arcs)
{
  arcs = Piece_arcs();
  arcs.loop = disk_loop(s, pieces.piece, id, pieces.triangles[id]);
  if(arcs.loop.empty()) return Piece_status::broken;
  for(std::size_t i = 0; i < arcs.loop.size(); ++i)
    if(square_of[s.source(arcs.loop[i])] != Triangle_surface::none) arcs.crossing.push_back(i);
  const std::size_t k = arcs.crossing.size(), n = arcs.loop.size();
  if(k < 3) return Piece_status::broken;
  bool small = false;
  for(std::size_t j = 0; j < k; ++j) {
    const std::size_t from = arcs.crossing[j], to = arcs.crossing[(j + 1) % k] + (j + 1 == k ? n : 0);
    const std::uint32_t across = pieces.piece[Triangle_surface::face(s.opposite[arcs.loop[from]])];
    std::vector<std::uint32_t> inner;
    for(std::size_t i = from; i < to; ++i) {
      if(pieces.piece[Triangle_surface::face(s.opposite[arcs.loop[i % n]])] != across) return Piece_status::broken;
      if(i > from) inner.push_back(s.source(arcs.loop[i % n]));
    }
    std::uint32_t first = s.source(arcs.loop[from]), last = s.source(arcs.loop[to % n]);
    if(first > last) std::reverse(inner.begin(), inner.end()), std::swap(first, last);
    small = small || inner.empty();
    arcs.middle.push_back(inner.empty() ? Triangle_surface::none : middle_by_length(s, first, inner, last));
    arcs.neighbor.push_back(across);
  }
  return small ? Piece_status::too_small : Piece_status::cut;
}

// Labels the triangles of a cut piece with the square of the crossing in each sector between
// consecutive spokes; false when a sector holds two crossings or a triangle no crossing.
inline bool label_sectors(const Triangle_surface& s, const Surface_pieces& pieces, const std::vector<std::uint32_t>& square_of,
                          std::uint32_t id, const Piece_arcs& arcs, const std::vector<std::vector<std::uint32_t>>& spokes,
                          std::vector<std::uint32_t>& chart)
{
  std::vector<std::uint64_t> cuts;
  for(const auto& spoke : spokes)
    for(std::size_t i = 0; i + 1 < spoke.size(); ++i) cuts.push_back(edge_key(spoke[i], spoke[i + 1]));
  std::sort(cuts.begin(), cuts.end());
  std::size_t labelled = 0;
  for(std::size_t position : arcs.crossing) {
    const std::uint32_t seed = Triangle_surface::face(arcs.loop[position]);
    const std::uint32_t square = square_of[s.source(arcs.loop[position])];
    if(chart[seed] != Triangle_surface::none) return false;
    std::vector<std::uint32_t> stack{seed};
    chart[seed] = square;
    while(!stack.empty()) {
      const std::uint32_t f = stack.back();
      stack.pop_back();
      ++labelled;
      for(int e = 0; e < 3; ++e) {
        const std::uint32_t h = 3 * f + e, g = Triangle_surface::face(s.opposite[h]);
        if(pieces.piece[g] != id || std::binary_search(cuts.begin(), cuts.end(), edge_key(s.source(h), s.target(h)))) continue;
        if(chart[g] == square) continue;
        if(chart[g] != Triangle_surface::none) return false;
        chart[g] = square;
        stack.push_back(g);
      }
    }
  }
  return labelled == pieces.triangles[id].size();
}

// Cuts every piece into its charts' sectors, and sets the corners and the borders. Returns the
// pieces too small for their spokes; `why` says what else is wrong, if anything.
inline std::vector<std::uint32_t> cut_pieces(const Triangle_surface& s, const Polycube_boundary& boundary, const Surface_pieces& pieces,
                                             const std::vector<std::uint32_t>& square_of, Polycube_partition& out, std::string& why)
{
  out.chart.assign(s.triangles.size(), Triangle_surface::none);
  out.corners.assign(boundary.vertices.size(), Triangle_surface::none);
  std::map<std::array<int, 4>, std::array<std::vector<std::uint32_t>, 2>> halves; // per edge, from each end
  Piece_cutter cutter(s, pieces.piece);
  std::vector<std::uint32_t> small;
  Piece_arcs arcs;
  std::vector<std::vector<std::uint32_t>> spokes;
  std::size_t broken = 0, mixed = 0;
  for(std::uint32_t id = 0; id < pieces.triangles.size(); ++id) {
    const Piece_status status = piece_arcs(s, pieces, square_of, id, arcs);
    if(status == Piece_status::broken) ++broken;
    if(status == Piece_status::too_small || (status == Piece_status::cut && !cutter.cut(id, arcs.loop, arcs.middle, spokes))) {
      small.push_back(id);
    }
    if(status != Piece_status::cut || !small.empty() || broken > 0) continue;
    if(!label_sectors(s, pieces, square_of, id, arcs, spokes, out.chart)) {
      ++mixed;
      continue;
    }
    out.corners[pieces.corner[id]] = spokes[0][0];
    const Polycube::Cell& p = boundary.vertices[pieces.corner[id]];
    for(std::size_t j = 0; j < spokes.size(); ++j) {
      const Polycube::Cell& q = boundary.vertices[pieces.corner[arcs.neighbor[j]]];
      int axis = 0, apart = 0;
      for(int a = 0; a < 3; ++a)
        if(p[a] != q[a]) axis = a, apart += std::abs(p[a] - q[a]);
      if(apart != 1) ++broken;
      const Polycube::Cell& from = p[axis] < q[axis] ? p : q;
      halves[{from[0], from[1], from[2], axis}][p[axis] < q[axis] ? 0 : 1] = spokes[j];
    }
  }
  if(broken + mixed > 0)
    why = std::to_string(broken) + " pieces are not disks bounded by arcs from crossing to crossing, " + std::to_string(mixed) +
          " have a sector of two crossings";
  if(!why.empty() || !small.empty()) return small;
  out.borders.clear();
  for(auto& [edge, half] : halves) {
    std::vector<std::uint32_t> path = half[0];
    path.insert(path.end(), half[1].rbegin() + 1, half[1].rend());
    out.borders.push_back({{edge[0], edge[1], edge[2]}, edge[3], std::move(path)});
  }
  std::stable_sort(out.borders.begin(), out.borders.end(), [](const Polycube_partition::Border& a, const Polycube_partition::Border& b) {
    return Polycube::by_z_y_x(a.from, b.from) || (a.from == b.from && a.axis < b.axis);
  });
  return small;
}

// How many squares' charts are not disks through their square's four corners in its order.
inline std::size_t bad_charts(const Triangle_surface& s, const Polycube& polycube, const Polycube_boundary& boundary,
                              const Polycube_partition& out)
{
  std::vector<std::vector<std::uint32_t>> faces(polycube.boundary().size());
  for(std::uint32_t f = 0; f < out.chart.size(); ++f) faces[out.chart[f]].push_back(f);
  std::size_t bad = 0;
  for(std::uint32_t q = 0; q < faces.size(); ++q) {
    const std::vector<std::uint32_t> loop = faces[q].empty() ? std::vector<std::uint32_t>() : disk_loop(s, out.chart, q, faces[q]);
    std::vector<std::size_t> at;
    for(const Polycube::Cell& c : Polycube_boundary::corners(polycube, q)) {
      const std::uint32_t v = out.corners[boundary.vertex(c)];
      std::size_t i = 0;
      while(i < loop.size() && s.source(loop[i]) != v) ++i;
      at.push_back(i);
    }
    const std::size_t n = loop.size();
    bool in_order = n > 0;
    for(int i = 0; i < 4 && in_order; ++i)
      in_order = at[i] < n && (at[(i + 1) % 4] + n - at[i]) % n < (at[(i + 2) % 4] + n - at[i]) % n;
    bad += !in_order;
  }
  return bad;
}

} // namespace internal

/// \ingroup PkgMeccano3Stages
/// Partitions the closed surface (`points`, outward `triangles`) into one chart per boundary square
/// of `polycube`, a polycube of it on `grid` (as `voxel_polycube()` builds and reports them), with
/// the polycube's boundary structure (see `Polycube_partition`). The surface's edges are split to
/// half a cell, the surface cut by the planes through the cells' centres, and the pieces too small
/// for their spokes split again, up to `max_split_rounds` times. `PARTITION_FAILED`, with the
/// reason, when the surface does not separate the polycube's cell centres from the others as the
/// partition needs (a finer or shifted grid may: see the file's head); `INVALID_PARAMETER` for an invalid
/// polycube or grid, a surface that is not a closed oriented manifold, or one that spans more than
/// 600 cells of the grid.
template <class PointRange, class TriangleRange>
Polycube_partition_report partition_surface_onto_polycube(const PointRange& points, const TriangleRange& triangles,
                                                          const Polycube& polycube, const Polycube_grid& grid,
                                                          Polycube_partition& out, int max_split_rounds = 6)
{
  const auto start = std::chrono::steady_clock::now();
  Polycube_partition_report report;
  out = Polycube_partition();
  auto fail = [&](Error_code code, const std::string& message) {
    report.status = code;
    report.message = message;
    out = Polycube_partition();
    report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return report;
  };
  if(!polycube.check().is_valid() || !(grid.cell_size > 0) || !internal::is_orthonormal_right_handed(grid.axes))
    return fail(Error_code::INVALID_PARAMETER, "the polycube or its grid is not valid");
  report.input_triangles = std::size_t(std::distance(triangles.begin(), triangles.end()));
  internal::Leveled_surface ls;
  const std::string unusable = internal::cut_surface(points, triangles, grid, ls);
  if(!unusable.empty()) return fail(Error_code::INVALID_PARAMETER, unusable);
  const internal::Polycube_boundary boundary(polycube);
  internal::Surface_pieces pieces;
  std::vector<std::uint32_t> square_of;
  for(;; ++report.split_rounds) {
    std::string why = internal::find_crossings(ls, boundary, square_of);
    if(why.empty()) why = internal::find_pieces(ls, boundary, square_of, pieces);
    const std::vector<std::uint32_t> small = why.empty() ? internal::cut_pieces(ls.s, boundary, pieces, square_of, out, why)
                                                         : std::vector<std::uint32_t>();
    if(!why.empty()) return fail(Error_code::PARTITION_FAILED, why);
    if(small.empty()) break;
    if(report.split_rounds == max_split_rounds)
      return fail(Error_code::PARTITION_FAILED, std::to_string(small.size()) + " pieces too small for their spokes after " +
                                                    std::to_string(max_split_rounds) + " rounds of splits");
    std::vector<std::uint64_t> marked;
    for(std::uint32_t id : small)
      for(std::uint32_t f : pieces.triangles[id])
        for(int e = 0; e < 3; ++e) marked.push_back(internal::edge_key(ls.s.triangles[f][e], ls.s.triangles[f][(e + 1) % 3]));
    internal::split_edges(ls, std::move(marked));
  }
  report.pieces = pieces.triangles.size();
  report.charts = polycube.boundary().size();
  report.borders = out.borders.size();
  report.split_edges = internal::split_dividing_edges(ls.s, out.chart, out.borders,
                                                      [](const Polycube_partition::Border& b) -> const auto& { return b.path; });
  report.triangles = ls.s.triangles.size();
  if(const std::size_t bad = internal::bad_charts(ls.s, polycube, boundary, out))
    return fail(Error_code::PARTITION_FAILED, std::to_string(bad) + " charts are not disks through their square's corners");
  out.points = ls.s.points;
  out.triangles = ls.s.triangles;
  out.corner_points = boundary.vertices;
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return report;
}

} // namespace Meccano_3
} // namespace CGAL

#endif // CGAL_MECCANO_3_POLYCUBE_SURFACE_PARTITION_H
