// Copyright (c) 2026 The Meccano_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A polycube of a solid's genus from the cells of a grid whose centres lie inside it: the topology of
// a polycube meccano, found automatically. The grid is refined until the cells have the solid's genus.

#ifndef CGAL_MECCANO_3_VOXEL_POLYCUBE_H
#define CGAL_MECCANO_3_VOXEL_POLYCUBE_H

#include <CGAL/license/Meccano_3.h>

#include <CGAL/Meccano_3/Meccano_result.h>
#include <CGAL/Meccano_3/Polycube.h>
#include <CGAL/Meccano_3/internal/vec3.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/copy_face_graph.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace CGAL {
namespace Meccano_3 {
namespace internal {

// Which cells of a block of n[0] x n[1] x n[2] are full, in one flat array (x fastest).
class Cell_grid
{
public:
  explicit Cell_grid(const std::array<int, 3>& n) : n_(n), full_(std::size_t(n[0]) * n[1] * n[2], 0) {}

  std::size_t size() const { return full_.size(); }
  std::size_t index(const Polycube::Cell& c) const { return std::size_t(c[0]) + std::size_t(n_[0]) * (c[1] + std::size_t(n_[1]) * c[2]); }
  Polycube::Cell cell(std::size_t i) const { return {int(i % n_[0]), int(i / n_[0] % n_[1]), int(i / n_[0] / n_[1])}; }
  bool in_block(const Polycube::Cell& c) const
  {
    return c[0] >= 0 && c[1] >= 0 && c[2] >= 0 && c[0] < n_[0] && c[1] < n_[1] && c[2] < n_[2];
  }
  bool full(std::size_t i) const { return full_[i] != 0; }
  void set(std::size_t i, bool full) { full_[i] = full; }

  // Marks in `reached` the cells of the same state (full or empty) as `seed` that it reaches
  // through shared faces; returns how many.
  std::size_t flood(std::size_t seed, std::vector<std::uint8_t>& reached) const
  {
    std::vector<std::size_t> stack{seed};
    reached[seed] = 1;
    std::size_t count = 0;
    while(!stack.empty()) {
      const std::size_t i = stack.back();
      stack.pop_back();
      ++count;
      for(int id = 1; id <= 6; ++id) {
        const Polycube::Cell n = Polycube::neighbor(cell(i), cube_face(id));
        if(!in_block(n)) continue;
        const std::size_t j = index(n);
        if(!reached[j] && full_[j] == full_[seed]) {
          reached[j] = 1;
          stack.push_back(j);
        }
      }
    }
    return count;
  }

  // Empties the full cells outside the largest face-connected piece (the first in index order among
  // pieces of one size); returns how many. Two floods over the grid whatever the number of pieces.
  std::size_t keep_largest_piece()
  {
    std::vector<std::uint8_t> reached(size(), 0);
    std::size_t best_seed = size(), best_count = 0, total = 0;
    for(std::size_t i = 0; i < size(); ++i)
      if(full_[i] && !reached[i]) {
        const std::size_t count = flood(i, reached);
        total += count;
        if(count > best_count) {
          best_count = count;
          best_seed = i;
        }
      }
    if(best_seed == size()) return 0;
    std::vector<std::uint8_t> best(size(), 0);
    flood(best_seed, best);
    for(std::size_t i = 0; i < size(); ++i) full_[i] = full_[i] && best[i];
    return total - best_count;
  }

  // Fills the empty cells that do not reach the block's outer layer; returns how many.
  std::size_t fill_cavities()
  {
    std::vector<std::uint8_t> outside(size(), 0);
    for(std::size_t i = 0; i < size(); ++i) {
      const Polycube::Cell c = cell(i);
      const bool outer = c[0] == 0 || c[1] == 0 || c[2] == 0 || c[0] == n_[0] - 1 || c[1] == n_[1] - 1 || c[2] == n_[2] - 1;
      if(outer && !full_[i] && !outside[i]) flood(i, outside);
    }
    std::size_t filled = 0;
    for(std::size_t i = 0; i < size(); ++i)
      if(!full_[i] && !outside[i]) {
        full_[i] = 1;
        ++filled;
      }
    return filled;
  }

  std::vector<Polycube::Cell> full_cells() const
  {
    std::vector<Polycube::Cell> cells;
    for(std::size_t i = 0; i < size(); ++i)
      if(full_[i]) cells.push_back(cell(i));
    return cells;
  }

private:
  std::array<int, 3> n_;
  std::vector<std::uint8_t> full_;
};

// Marks the cells of `grid` (n cells along each axis from `origin`, of edge `h`) whose centre is
// inside the solid bounded by `tm`, row by row along x: the crossings of the row's line with the
// surface, sorted, tell each centre's side by their parity. A row whose line meets the surface other
// than across the inside of triangles (on an edge or a vertex, or in a triangle's plane), and a
// centre within rounding of a crossing, are decided by `inside` (a ray of its own per point), so that
// the result is that of `inside` for every cell, in a line query per row instead of a ray per cell.
template <class TriangleMesh, class Tree, class Side>
std::size_t mark_inside_cells(const TriangleMesh& tm, const Tree& tree, const Side& inside,
                              const std::array<double, 3>& origin, double h, const std::array<int, 3>& n,
                              Cell_grid& grid)
{
  using Point = typename boost::property_traits<typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::const_type>::value_type;
  using K = typename CGAL::Kernel_traits<Point>::Kernel;
  using Point_2 = typename K::Point_2;
  using face_descriptor = typename boost::graph_traits<TriangleMesh>::face_descriptor;
  const auto vpm = get(CGAL::vertex_point, tm);
  const double rounding = 1e-9 * h;
  std::vector<face_descriptor> hit;
  std::vector<double> crossings;
  std::size_t count = 0;
  for(int k = 0; k < n[2]; ++k)
    for(int j = 0; j < n[1]; ++j) {
      const double y = origin[1] + (j + 0.5) * h, z = origin[2] + (k + 0.5) * h;
      hit.clear();
      tree.all_intersected_primitives(typename K::Line_3(Point(origin[0], y, z), typename K::Vector_3(1, 0, 0)),
                                      std::back_inserter(hit));
      crossings.clear();
      bool clean = true;
      const Point_2 at(y, z);
      for(face_descriptor f : hit) {
        const auto h0 = halfedge(f, tm);
        const Point p[3] = {get(vpm, source(h0, tm)), get(vpm, target(h0, tm)), get(vpm, target(next(h0, tm), tm))};
        const Point_2 q[3] = {{p[0].y(), p[0].z()}, {p[1].y(), p[1].z()}, {p[2].y(), p[2].z()}};
        const CGAL::Orientation whole = CGAL::orientation(q[0], q[1], q[2]);
        double w[3], sum = 0;
        for(int i = 0; i < 3 && clean; ++i) {
          clean = CGAL::orientation(q[(i + 1) % 3], q[(i + 2) % 3], at) == whole && whole != CGAL::COLLINEAR;
          w[i] = (q[(i + 2) % 3].x() - q[(i + 1) % 3].x()) * (z - q[(i + 1) % 3].y()) -
                 (q[(i + 2) % 3].y() - q[(i + 1) % 3].y()) * (y - q[(i + 1) % 3].x());
          sum += w[i];
        }
        if(!clean) break;
        crossings.push_back((w[0] * p[0].x() + w[1] * p[1].x() + w[2] * p[2].x()) / sum);
      }
      clean = clean && crossings.size() % 2 == 0;
      std::sort(crossings.begin(), crossings.end());
      std::size_t before = 0; // crossings left of the centre
      for(int i = 0; i < n[0]; ++i) {
        const Point centre(origin[0] + (i + 0.5) * h, y, z);
        const double x = centre.x();
        while(before < crossings.size() && crossings[before] < x - rounding) ++before;
        const bool near = before < crossings.size() && crossings[before] <= x + rounding;
        const bool in = clean && !near ? before % 2 == 1 : inside(centre) == CGAL::ON_BOUNDED_SIDE;
        const std::size_t index = grid.index({i, j, k});
        grid.set(index, in);
        count += in;
      }
    }
  return count;
}

// `voxel_polycube()` along the coordinate axes of `tm`, `report` holding the axes already.
template <class TriangleMesh>
Polycube voxel_polycube_along_coordinates(const TriangleMesh& tm, Voxel_polycube_report& report, int resolution,
                                          int max_resolution, const std::array<double, 3>& shift)
{
  using Point = typename boost::property_traits<typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::const_type>::value_type;
  using K = typename CGAL::Kernel_traits<Point>::Kernel;
  using Primitive = CGAL::AABB_face_graph_triangle_primitive<TriangleMesh>;
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;
  const auto start = std::chrono::steady_clock::now();
  report.surface_genus = int(2 - (long(num_vertices(tm)) - long(num_edges(tm)) + long(num_faces(tm)))) / 2;
  Tree tree(faces(tm).first, faces(tm).second, tm);
  const CGAL::Side_of_triangle_mesh<TriangleMesh, K> inside(tree);
  const CGAL::Bbox_3 box = CGAL::Polygon_mesh_processing::bbox(tm);
  const double longest = std::max({box.xmax() - box.xmin(), box.ymax() - box.ymin(), box.zmax() - box.zmin()});
  Polycube polycube({});
  for(int n = std::max(resolution, 1); n <= std::min(max_resolution, 256); n *= 2) {
    ++report.resolutions_tried;
    report.resolution = n;
    report.cell_size = longest / n;
    // The solid's box centred in a block with an empty layer around it.
    std::array<int, 3> cells;
    for(int a = 0; a < 3; ++a) {
      const double extent = box.max(a) - box.min(a);
      cells[a] = int(std::ceil(extent / report.cell_size)) + 2;
      report.origin[a] = 0.5 * (box.min(a) + box.max(a)) + (shift[a] - 0.5 * cells[a]) * report.cell_size;
    }
    internal::Cell_grid grid(cells);
    report.inside_cells = internal::mark_inside_cells(tm, tree, inside, report.origin, report.cell_size, cells, grid);
    report.removed_cells = grid.keep_largest_piece();
    report.added_cells = 0;
    // Each round fills cells next to the polycube; a round limit keeps them within the block.
    for(int round = 0; round < n; ++round) {
      report.added_cells += grid.fill_cavities();
      polycube = Polycube(grid.full_cells());
      const std::vector<Polycube::Cell> pinched = polycube.nonmanifold_vertices();
      if(pinched.empty()) break;
      for(const Polycube::Cell& p : pinched)
        for(int o = 0; o < 8; ++o) {
          const Polycube::Cell c{p[0] - 1 + (o & 1), p[1] - 1 + (o >> 1 & 1), p[2] - 1 + (o >> 2 & 1)};
          if(grid.in_block(c) && !grid.full(grid.index(c))) {
            grid.set(grid.index(c), true);
            ++report.added_cells;
          }
        }
    }
    report.check = polycube.check();
    if(report.check.is_valid() && report.check.genus == report.surface_genus) break;
  }
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if(!report.check.is_valid() || report.check.genus != report.surface_genus) {
    report.status = Error_code::PLACEMENT_FAILED;
    report.message = "no polycube of the surface's genus " + std::to_string(report.surface_genus) + " up to " +
                     std::to_string(report.resolution) + " cells along the longest side (there: " +
                     (report.check.is_valid() ? "genus " + std::to_string(report.check.genus)
                                              : std::to_string(report.check.cells) + " cells, " +
                                                  std::to_string(report.check.components) + " pieces") + ")";
  }
  return polycube;
}

} // namespace internal

/// \ingroup PkgMeccano3Stages
/// A polycube of the genus of the closed surface `tm` (one component), from a grid of cubic cells
/// along `axes` (orthonormal, right-handed: `INVALID_PARAMETER` otherwise), aligned with the solid's
/// bounding box along them, `resolution` cells along the box's longest side: the cells whose
/// centre is inside the solid, the largest face-connected piece of them, its cavities filled, and
/// around each grid point where its boundary is not a disk the eight cells filled, until it is a
/// valid polycube (`Polycube_check::is_valid()`). When its genus is not the surface's (a handle
/// thinner than the cells is lost, or cells close a gap), the resolution doubles, up to
/// `max_resolution` (at most 256: up to 16.8 million cells). The grid point (i, j, k) lies at
/// `report.origin` + (i, j, k) `report.cell_size` in the axes' coordinates (see
/// `Voxel_polycube_report`); the block has a layer of empty cells all around the solid. The grid
/// is centred on the box, moved by `shift` cells along the axes (each within +-0.45, so that the
/// layer stays empty: `INVALID_PARAMETER` otherwise): another grid of the same cells for a surface
/// that meets the first one too nearly at places (see `partition_surface_onto_polycube()`).
/// `report.status` is `Error_code::PLACEMENT_FAILED` when no resolution gives a valid polycube of
/// the surface's genus.
template <class TriangleMesh>
Polycube voxel_polycube(const TriangleMesh& tm, Voxel_polycube_report& report, int resolution = 8,
                        int max_resolution = 128,
                        const std::array<std::array<double, 3>, 3>& axes = {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}},
                        const std::array<double, 3>& shift = {0, 0, 0})
{
  using Point = typename boost::property_traits<typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::const_type>::value_type;
  report = Voxel_polycube_report();
  using internal::dot;
  const auto& a = axes;
  const bool shift_within = std::abs(shift[0]) <= 0.45 && std::abs(shift[1]) <= 0.45 && std::abs(shift[2]) <= 0.45;
  if(!internal::is_orthonormal_right_handed(axes) || !shift_within) {
    report.status = Error_code::INVALID_PARAMETER;
    report.message = shift_within ? "the grid's axes are not orthonormal and right-handed" : "the grid's shift is beyond 0.45 cell";
    return Polycube({});
  }
  report.axes = axes;
  if(axes == Voxel_polycube_report().axes)
    return internal::voxel_polycube_along_coordinates(tm, report, resolution, max_resolution, shift);
  // The surface in the axes' coordinates.
  CGAL::Surface_mesh<Point> turned;
  CGAL::copy_face_graph(tm, turned);
  for(auto v : vertices(turned)) {
    const internal::Vec3 p{turned.point(v).x(), turned.point(v).y(), turned.point(v).z()};
    turned.point(v) = Point(dot(a[0], p), dot(a[1], p), dot(a[2], p));
  }
  return internal::voxel_polycube_along_coordinates(turned, report, resolution, max_resolution, shift);
}

} // namespace Meccano_3
} // namespace CGAL

#endif // CGAL_MECCANO_3_VOXEL_POLYCUBE_H
