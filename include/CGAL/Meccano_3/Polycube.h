// Copyright (c) 2026 The Meccano_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A polycube, the meccano of a solid of any genus: unit cells of the integer grid. The cells' Kuhn
// tetrahedra conform across shared faces whatever the set, so a polycube is a coarse mesh for the
// nested refinement as the cube and the box are; what it must be for that is checked here, and its
// boundary is cut into the rectangles that the surface's charts map onto.

#ifndef CGAL_MECCANO_3_POLYCUBE_H
#define CGAL_MECCANO_3_POLYCUBE_H

#include <CGAL/license/Meccano_3.h>

#include <CGAL/Meccano_3/Meccano_result.h>
#include <CGAL/Meccano_3/internal/Disjoint_sets.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <stdexcept>
#include <tuple>
#include <vector>

namespace CGAL {
namespace Meccano_3 {

/// \ingroup PkgMeccano3Stages
/// A polycube: a set of unit cells [i, i+1] x [j, j+1] x [k, k+1] of the integer grid, kept sorted by
/// z, then y, then x (the order of the cells of a box meccano). Its boundary is the set of the cells'
/// faces that no other cell shares. A polycube can be a meccano when `check()` finds it valid: its cells
/// face-connected and its boundary one closed 2-manifold surface, whose genus is that of the solids it
/// can mesh.
class Polycube
{
public:
  using Cell = std::array<int, 3>;

  /// A face of a cell on the boundary, named by the cell and the direction of its outward normal.
  struct Square
  {
    Cell cell;
    Cube_face face;
  };

  /// An axis-aligned rectangle of the boundary: on the plane `normal_axis(face) = coordinate`, the
  /// points whose two other coordinates (in increasing axis order) lie in [low[0], high[0]] x
  /// [low[1], high[1]]; its outward normal is that of `face`.
  struct Rectangle
  {
    Cube_face face;
    int coordinate;
    std::array<int, 2> low, high;
  };

  /// The polycube of `cells` (in any order; repeated cells count once). Throws `std::out_of_range`
  /// when a coordinate lies beyond +-2^30 (the cells' corners and neighbours must stay in `int`).
  explicit Polycube(std::vector<Cell> cells) : cells_(std::move(cells))
  {
    for(const Cell& c : cells_)
      for(int x : c)
        if(x < -(1 << 30) || x > (1 << 30)) throw std::out_of_range("Polycube: a cell coordinate beyond 2^30");
    if(!std::is_sorted(cells_.begin(), cells_.end(), by_z_y_x)) std::sort(cells_.begin(), cells_.end(), by_z_y_x);
    cells_.erase(std::unique(cells_.begin(), cells_.end()), cells_.end());
    std::vector<std::uint8_t> open(cells_.size(), 0); // bit id - 1: no cell across face id
    for(int id = 1; id <= 6; ++id) {
      const std::vector<std::size_t> across = neighbors_across(cube_face(id));
      for(std::size_t c = 0; c < cells_.size(); ++c)
        if(across[c] == cells_.size()) open[c] |= std::uint8_t(1u << (id - 1));
    }
    for(std::size_t c = 0; c < cells_.size(); ++c)
      for(int id = 1; id <= 6; ++id)
        if(open[c] >> (id - 1) & 1) boundary_.push_back({cells_[c], cube_face(id)});
  }

  /// The block of `n[0]` x `n[1]` x `n[2]` cells from the origin: the box meccano.
  static Polycube block(const std::array<int, 3>& n)
  {
    std::vector<Cell> cells;
    for(int k = 0; k < n[2]; ++k)
      for(int j = 0; j < n[1]; ++j)
        for(int i = 0; i < n[0]; ++i) cells.push_back({i, j, k});
    return Polycube(std::move(cells));
  }

  const std::vector<Cell>& cells() const { return cells_; }
  bool contains(const Cell& c) const { return std::binary_search(cells_.begin(), cells_.end(), c, by_z_y_x); }
  /// The boundary squares, cell by cell in the order of the cells, then by face id.
  const std::vector<Square>& boundary() const { return boundary_; }

  /// The cell next to `c` across its face `f`.
  static Cell neighbor(Cell c, Cube_face f)
  {
    c[normal_axis(f)] += face_coordinate(f) ? 1 : -1;
    return c;
  }

  /// Whether the polycube can be a meccano, and its genus.
  Polycube_check check() const
  {
    Polycube_check r;
    r.cells = cells_.size();
    r.boundary_squares = boundary_.size();
    if(cells_.empty()) return r;
    internal::Disjoint_sets cell_sets(cells_.size());
    for(int id : {1, 3, 5}) {
      const std::vector<std::size_t> across = neighbors_across(cube_face(id));
      for(std::uint32_t c = 0; c < cells_.size(); ++c)
        if(across[c] != cells_.size()) cell_sets.unite(c, std::uint32_t(across[c]));
    }
    for(std::uint32_t c = 0; c < cells_.size(); ++c) r.components += cell_sets.find(c) == c;
    // The boundary's edges (a grid point and an axis) and vertices, each with the squares at it.
    std::vector<std::pair<std::array<int, 4>, std::uint32_t>> edges;
    for(std::uint32_t s = 0; s < boundary_.size(); ++s)
      for(const auto& [corner, axis] : square_edges(boundary_[s])) edges.push_back({{corner[0], corner[1], corner[2], axis}, s});
    std::sort(edges.begin(), edges.end());
    const std::vector<Cell> vertices = boundary_vertices();
    internal::Disjoint_sets square_sets(boundary_.size());
    std::size_t edge_count = 0;
    for(std::size_t i = 0; i < edges.size();) {
      std::size_t j = i;
      while(j < edges.size() && edges[j].first == edges[i].first) square_sets.unite(edges[i].second, edges[j++].second);
      ++edge_count;
      r.nonmanifold_edges += j - i != 2;
      i = j;
    }
    for(std::uint32_t s = 0; s < boundary_.size(); ++s) r.boundary_components += square_sets.find(s) == s;
    r.nonmanifold_vertices = std::size_t(std::count_if(vertices.begin(), vertices.end(), [this](const Cell& v) { return !is_manifold_vertex(v); }));
    r.euler_characteristic = long(vertices.size()) - long(edge_count) + long(boundary_.size());
    if(r.is_valid()) r.genus = int((2 - r.euler_characteristic) / 2);
    return r;
  }

  /// The boundary cut into rectangles, face plane by face plane: in each, the first square left (by
  /// its second coordinate, then its first) starts a rectangle, which grows along the first
  /// coordinate, then row by row along the second while the whole row is there. Every square is in
  /// exactly one rectangle; where a corner of one rectangle lies on a side of another, the charts that
  /// map onto them meet at that point.
  std::vector<Rectangle> rectangles() const
  {
    // Each square as (face, plane coordinate, second, first coordinate): the planes in turn, each
    // in rows.
    std::vector<std::array<int, 4>> squares;
    for(const Square& s : boundary_) {
      const int a = normal_axis(s.face);
      const auto [u, v] = in_plane_axes(a);
      squares.push_back({int(s.face), s.cell[a] + face_coordinate(s.face), s.cell[v], s.cell[u]});
    }
    std::sort(squares.begin(), squares.end());
    std::vector<bool> used(squares.size(), false);
    auto find = [&](int face, int plane, int v, int u) {
      const auto at = std::lower_bound(squares.begin(), squares.end(), std::array<int, 4>{face, plane, v, u});
      return at != squares.end() && *at == std::array<int, 4>{face, plane, v, u} && !used[std::size_t(at - squares.begin())]
               ? std::size_t(at - squares.begin()) : squares.size();
    };
    std::vector<Rectangle> result;
    for(std::size_t s = 0; s < squares.size(); ++s) {
      if(used[s]) continue;
      const auto [face, plane, v0, u0] = squares[s];
      int u1 = u0 + 1, v1 = v0 + 1;
      used[s] = true;
      for(std::size_t n; (n = find(face, plane, v0, u1)) != squares.size(); ++u1) used[n] = true;
      for(;; ++v1) {
        int u = u0;
        while(u < u1 && find(face, plane, v1, u) != squares.size()) ++u;
        if(u < u1) break;
        for(u = u0; u < u1; ++u) used[find(face, plane, v1, u)] = true;
      }
      result.push_back({cube_face(face), plane, {u0, v0}, {u1, v1}});
    }
    return result;
  }

  /// The grid points of the boundary around which it is not one disk: the cells of the eight around
  /// the point, or the empty ones, are not face-connected among themselves. (With no two cells
  /// meeting at an edge alone, the cells' corners at the point then form a disk on a small sphere
  /// around it; two cells meeting at an edge alone make both ends of the edge such points.) In the
  /// order of z, y, x.
  std::vector<Cell> nonmanifold_vertices() const
  {
    std::vector<Cell> points;
    for(const Cell& p : boundary_vertices())
      if(!is_manifold_vertex(p)) points.push_back(p);
    return points;
  }

  /// The order of cells and grid points: by z, then y, then x.
  static bool by_z_y_x(const Cell& a, const Cell& b)
  {
    return std::tie(a[2], a[1], a[0]) < std::tie(b[2], b[1], b[0]);
  }

  /// The four corners of a boundary square, around it (the first is its lowest).
  static std::array<Cell, 4> square_corners(const Square& s)
  {
    const auto edges = square_edges(s);
    Cell far = edges[2].first;
    ++far[edges[2].second];
    return {edges[0].first, edges[2].first, far, edges[3].first};
  }

  /// The two axes other than `axis`, in increasing order.
  static std::pair<int, int> in_plane_axes(int axis) { return {axis == 0 ? 1 : 0, axis == 2 ? 1 : 2}; }

private:

  // For each cell, the index of its neighbour across `f` (the number of cells if there is none): the
  // neighbours of cells in z, y, x order come in that order too, so one merge finds them all.
  std::vector<std::size_t> neighbors_across(Cube_face f) const
  {
    std::vector<std::size_t> index(cells_.size(), cells_.size());
    std::size_t j = 0;
    for(std::size_t c = 0; c < cells_.size(); ++c) {
      const Cell n = neighbor(cells_[c], f);
      while(j < cells_.size() && by_z_y_x(cells_[j], n)) ++j;
      if(j < cells_.size() && cells_[j] == n) index[c] = j;
    }
    return index;
  }

  // The four edges of a boundary square, each as its lower end and its axis.
  static std::array<std::pair<Cell, int>, 4> square_edges(const Square& s)
  {
    const int a = normal_axis(s.face);
    const auto [u, v] = in_plane_axes(a);
    Cell low = s.cell;
    low[a] += face_coordinate(s.face);
    Cell low_u = low, low_v = low;
    ++low_u[u];
    ++low_v[v];
    return {{{low, u}, {low, v}, {low_u, v}, {low_v, u}}};
  }

  // The corners of the boundary squares, in the order of z, y, x.
  std::vector<Cell> boundary_vertices() const
  {
    std::vector<Cell> points;
    for(const Square& s : boundary_) {
      for(const Cell& c : square_corners(s)) points.push_back(c);
    }
    std::sort(points.begin(), points.end(), by_z_y_x);
    points.erase(std::unique(points.begin(), points.end()), points.end());
    return points;
  }

  bool is_manifold_vertex(const Cell& p) const
  {
    unsigned occupied = 0;
    for(unsigned o = 0; o < 8; ++o)
      if(contains({p[0] - 1 + int(o & 1), p[1] - 1 + int(o >> 1 & 1), p[2] - 1 + int(o >> 2 & 1)})) occupied |= 1u << o;
    auto connected = [](unsigned set) {
      if(set == 0) return true;
      unsigned reached = set & (~set + 1), grown = 0;
      while(grown != reached) {
        grown = reached;
        for(unsigned o = 0; o < 8; ++o)
          if(reached >> o & 1)
            for(unsigned bit : {1u, 2u, 4u}) reached |= set & (1u << (o ^ bit));
      }
      return reached == set;
    };
    return connected(occupied) && connected(~occupied & 0xffu);
  }

  std::vector<Cell> cells_;
  std::vector<Square> boundary_;
};

} // namespace Meccano_3
} // namespace CGAL

#endif // CGAL_MECCANO_3_POLYCUBE_H
