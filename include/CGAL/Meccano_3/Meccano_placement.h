// Copyright (c) 2026 The Meccano_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Where the meccano (a cube) sits in the solid: a centre well inside (the centroid is often outside a
// non-convex solid), axes along the solid's principal directions, and a size that keeps it inside.

#ifndef CGAL_MECCANO_3_MECCANO_PLACEMENT_H
#define CGAL_MECCANO_3_MECCANO_PLACEMENT_H

#include <CGAL/license/Meccano_3.h>

#include <CGAL/Meccano_3/Meccano_result.h>
#include <CGAL/Meccano_3/internal/vec3.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Side_of_triangle_mesh.h>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <vector>

namespace CGAL {
namespace Meccano_3 {

/// \ingroup PkgMeccano3Stages
/// The cells of a box meccano for a solid of the given extents along the meccano's axes: the cube
/// ({1, 1, 1}) unless the longest extent is at least `elongation` times the middle one. Otherwise the
/// cells' edge is the shortest extent, or half the middle one for a flat solid (a blade gets two cells
/// across, one through its thickness), and each axis gets its extent over that edge, rounded, from 1
/// to `max_cells` cells.
inline std::array<unsigned, 3> meccano_cubes_for(const std::array<double, 3>& extents, double elongation,
                                                 unsigned max_cells = 16)
{
  std::array<double, 3> e = extents;
  std::sort(e.begin(), e.end());
  std::array<unsigned, 3> cubes{{1, 1, 1}};
  if(!(e[0] > 0) || !(e[2] >= elongation * e[1])) return cubes;
  const double edge = std::max(e[0], 0.5 * e[1]);
  for(int i = 0; i < 3; ++i)
    cubes[i] = static_cast<unsigned>(std::clamp(std::round(extents[i] / edge), 1., double(max_cells)));
  return cubes;
}

/// \ingroup PkgMeccano3Stages
/// The meccanos that `meccano_mesh_3()` tries in turn for a solid of the given extents, at most
/// `count` of them and none twice: `meccano_cubes_for(extents, elongation)`, the cube, the box of
/// `meccano_cubes_for(extents, 1)`, then blocks of 2 x 1 x 1, 2 x 2 x 1 and 3 x 2 x 2 cells along the
/// axes from the longest extent down. Where a partition, a face map or the untangling fails on one
/// meccano, another often succeeds: the patches and the tetrahedra are different.
inline std::vector<std::array<unsigned, 3>> meccano_candidates(const std::array<double, 3>& extents, double elongation,
                                                               int count)
{
  std::array<int, 3> rank{0, 1, 2}; // axes by decreasing extent
  std::stable_sort(rank.begin(), rank.end(), [&](int a, int b) { return extents[a] > extents[b]; });
  std::vector<std::array<unsigned, 3>> candidates{meccano_cubes_for(extents, elongation), {{1, 1, 1}},
                                                  meccano_cubes_for(extents, 1.)};
  for(const std::array<unsigned, 3>& by_rank : {std::array<unsigned, 3>{{2, 1, 1}}, {{2, 2, 1}}, {{3, 2, 2}}}) {
    std::array<unsigned, 3> cubes;
    for(int i = 0; i < 3; ++i) cubes[rank[i]] = by_rank[i];
    candidates.push_back(cubes);
  }
  std::vector<std::array<unsigned, 3>> distinct;
  for(const auto& c : candidates)
    if(int(distinct.size()) < count && std::find(distinct.begin(), distinct.end(), c) == distinct.end()) distinct.push_back(c);
  return distinct;
}

namespace internal {

// Principal axes of the surface's area distribution, largest extent first, right-handed, each with
// its largest component positive (so the result does not depend on the eigen solver's signs).
template <class TriangleMesh, class VPM>
std::array<Vec3, 3> principal_axes(const TriangleMesh& tm, VPM vpm)
{
  Eigen::Matrix3d moment = Eigen::Matrix3d::Zero();
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  double area = 0;
  std::vector<std::array<Eigen::Vector3d, 3>> corners;
  for(auto f : faces(tm)) {
    std::array<Eigen::Vector3d, 3> p;
    int i = 0;
    for(auto v : vertices_around_face(halfedge(f, tm), tm)) {
      const auto q = get(vpm, v);
      p[i++] = Eigen::Vector3d(CGAL::to_double(q.x()), CGAL::to_double(q.y()), CGAL::to_double(q.z()));
    }
    const double a = 0.5 * (p[1] - p[0]).cross(p[2] - p[0]).norm();
    area += a;
    mean += a * (p[0] + p[1] + p[2]) / 3.;
    corners.push_back(p);
  }
  mean /= area;
  for(const auto& p : corners) {
    const double a = 0.5 * (p[1] - p[0]).cross(p[2] - p[0]).norm();
    // Exact second moment of a triangle: (sum of outer products + outer product of the sum) / 12.
    Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for(const auto& x : p) {
      m += (x - mean) * (x - mean).transpose();
      sum += x - mean;
    }
    moment += a / 12. * (m + sum * sum.transpose());
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(moment);
  std::array<Vec3, 3> axes;
  for(int i = 0; i < 2; ++i) {
    Eigen::Vector3d e = solver.eigenvectors().col(2 - i);
    int largest = 0;
    for(int k = 1; k < 3; ++k)
      if(std::abs(e[k]) > std::abs(e[largest])) largest = k;
    if(e[largest] < 0) e = -e;
    axes[i] = {e[0], e[1], e[2]};
  }
  axes[2] = cross(axes[0], axes[1]);
  return axes;
}

// The extent of the surface's vertices along each of the (unit) axes.
template <class TriangleMesh>
std::array<double, 3> extents_along(const TriangleMesh& tm, const std::array<Vec3, 3>& axes)
{
  std::array<double, 3> low{INFINITY, INFINITY, INFINITY}, high{-INFINITY, -INFINITY, -INFINITY};
  for(auto v : vertices(tm)) {
    const auto q = get(CGAL::vertex_point, tm, v);
    const Vec3 p{CGAL::to_double(q.x()), CGAL::to_double(q.y()), CGAL::to_double(q.z())};
    for(int i = 0; i < 3; ++i) {
      low[i] = std::min(low[i], dot(axes[i], p));
      high[i] = std::max(high[i], dot(axes[i], p));
    }
  }
  return {high[0] - low[0], high[1] - low[1], high[2] - low[2]};
}

// The fraction of the area of the triangles (unit normals `normals`, areas `areas`) whose normal is
// within 10 degrees of one of the axes.
inline double aligned_area(const std::vector<Vec3>& normals, const std::vector<double>& areas, const std::array<Vec3, 3>& axes)
{
  const double cos10 = 0.98480775301220806;
  double aligned = 0, total = 0;
  for(std::size_t f = 0; f < normals.size(); ++f) {
    total += areas[f];
    if(std::max({std::abs(dot(normals[f], axes[0])), std::abs(dot(normals[f], axes[1])), std::abs(dot(normals[f], axes[2]))}) > cos10)
      aligned += areas[f];
  }
  return total > 0 ? aligned / total : 0.;
}

// The unit normals and the areas of the triangles of `tm` (those of positive area).
template <class TriangleMesh>
void face_normals(const TriangleMesh& tm, std::vector<Vec3>& normals, std::vector<double>& areas)
{
  for(auto f : faces(tm)) {
    std::array<Vec3, 3> p;
    int i = 0;
    for(auto v : vertices_around_face(halfedge(f, tm), tm)) p[i++] = to_vec(get(CGAL::vertex_point, tm, v));
    const Vec3 n = cross(p[1] - p[0], p[2] - p[0]);
    const double length = norm(n);
    if(!(length > 0)) continue;
    normals.push_back((1. / length) * n);
    areas.push_back(0.5 * length);
  }
}

// The frame best aligned with the unit `normals` of triangles of `areas`, from `start` and from the
// normals of the two largest nearly orthogonal triangles: the rotation maximizing the area-weighted
// sum of (n . r_k)^4 (1 when every normal is along an axis), by the fixed point
// R <- polar(sum_f a_f n_f (n_f . r_k)^3) column by column. Returns the more aligned of the two
// (`aligned_area()` of it in `aligned`).
inline std::array<Vec3, 3> normal_aligned_axes(const std::vector<Vec3>& normals, const std::vector<double>& areas,
                                               const std::array<Vec3, 3>& start, double& aligned)
{
  std::vector<std::array<Vec3, 3>> starts{start};
  std::vector<std::size_t> by_area(areas.size());
  std::iota(by_area.begin(), by_area.end(), std::size_t(0));
  std::stable_sort(by_area.begin(), by_area.end(), [&](std::size_t a, std::size_t b) { return areas[a] > areas[b]; });
  if(!by_area.empty()) {
    const Vec3 e0 = normals[by_area.front()];
    for(std::size_t f : by_area)
      if(std::abs(dot(normals[f], e0)) < 0.1) {
        const Vec3 e1 = normals[f] - dot(normals[f], e0) * e0, u1 = (1. / norm(e1)) * e1;
        starts.push_back({e0, u1, cross(e0, u1)});
        break;
      }
  }
  std::array<Vec3, 3> best = start;
  aligned = -1;
  for(std::array<Vec3, 3> r : starts) {
    for(int iteration = 0; iteration < 30; ++iteration) {
      Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
      for(std::size_t f = 0; f < normals.size(); ++f)
        for(int k = 0; k < 3; ++k) {
          const double c = dot(normals[f], r[k]), w = areas[f] * c * c * c;
          for(int j = 0; j < 3; ++j) m(j, k) += w * normals[f][j];
        }
      const Eigen::JacobiSVD<Eigen::Matrix3d> svd(m, Eigen::ComputeFullU | Eigen::ComputeFullV);
      Eigen::Matrix3d u = svd.matrixU();
      if((u * svd.matrixV().transpose()).determinant() < 0) u.col(2) = -u.col(2);
      const Eigen::Matrix3d rotation = u * svd.matrixV().transpose();
      for(int k = 0; k < 3; ++k) r[k] = {rotation(0, k), rotation(1, k), rotation(2, k)};
    }
    const double a = aligned_area(normals, areas, r);
    if(a > aligned) {
      aligned = a;
      best = r;
    }
  }
  return best;
}

// The axes in order of decreasing extent of the surface along them, right-handed, each with its
// largest component positive (so that the result depends on neither the solver's signs nor order).
template <class TriangleMesh>
std::array<Vec3, 3> by_decreasing_extent(const TriangleMesh& tm, const std::array<Vec3, 3>& axes)
{
  const std::array<double, 3> e = extents_along(tm, axes);
  std::array<int, 3> rank{0, 1, 2};
  std::stable_sort(rank.begin(), rank.end(), [&](int a, int b) { return e[a] > e[b]; });
  std::array<Vec3, 3> sorted;
  for(int i = 0; i < 2; ++i) {
    Vec3 a = axes[rank[i]];
    int largest = 0;
    for(int k = 1; k < 3; ++k)
      if(std::abs(a[k]) > std::abs(a[largest])) largest = k;
    if(a[largest] < 0) a = -1. * a;
    sorted[i] = a;
  }
  sorted[2] = cross(sorted[0], sorted[1]);
  return sorted;
}

} // namespace internal

/// \ingroup PkgMeccano3Stages
/// Places a cube in the closed surface `tm`: its centre is `center` when given, otherwise the sampled
/// inside point farthest from the surface (a grid over the bounding box, then two finer grids around
/// the best point); its size that of the largest cube with that centre whose circumscribed sphere is
/// inside; its axes the solid's principal axes when `principal_axes` is true and the coordinate axes
/// otherwise; `extents` the solid's extents along them. The result is a cube (`cubes` {1, 1, 1}): the
/// caller may make it a box. A centre outside the solid gives a size of 0.
template <class K, class TriangleMesh>
Meccano_placement place_meccano(const TriangleMesh& tm, bool principal_axes = true,
                                const std::array<double, 3>* center = nullptr, int grid = 12)
{
  using Point = typename K::Point_3;
  using Primitive = CGAL::AABB_face_graph_triangle_primitive<TriangleMesh>;
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;
  Tree tree(faces(tm).first, faces(tm).second, tm);
  tree.accelerate_distance_queries();
  const CGAL::Side_of_triangle_mesh<TriangleMesh, K> inside(tree);
  const CGAL::Bbox_3 box = CGAL::Polygon_mesh_processing::bbox(tm);

  Meccano_placement placement;
  double best = -1;
  auto consider = [&](double x, double y, double z) {
    const Point p(x, y, z);
    if(inside(p) != CGAL::ON_BOUNDED_SIDE) return;
    const double d = tree.squared_distance(p);
    // Farther by a relative 1e-9 (2e-9 squared): the samples of a symmetric solid that are equally
    // far tie whatever the rounding of its units, and the first in grid order keeps its place.
    if(d > best * (1 + 2e-9)) {
      best = d;
      placement.center = {x, y, z};
    }
  };
  const double step[3] = {(box.xmax() - box.xmin()) / grid, (box.ymax() - box.ymin()) / grid,
                          (box.zmax() - box.zmin()) / grid};
  if(center) {
    consider((*center)[0], (*center)[1], (*center)[2]);
    placement.center = *center;
    grid = 0; // no search
  }
  for(int i = 0; i < grid; ++i)
    for(int j = 0; j < grid; ++j)
      for(int k = 0; k < grid; ++k)
        consider(box.xmin() + (i + 0.5) * step[0], box.ymin() + (j + 0.5) * step[1], box.zmin() + (k + 0.5) * step[2]);
  for(double scale : {1. / 3., 1. / 9.}) {
    if(center) break;
    const auto c = placement.center;
    for(int i = -3; i <= 3; ++i)
      for(int j = -3; j <= 3; ++j)
        for(int k = -3; k <= 3; ++k)
          consider(c[0] + i * scale * step[0], c[1] + j * scale * step[1], c[2] + k * scale * step[2]);
  }
  placement.clearance = best > 0 ? std::sqrt(best) : 0.;
  placement.size = 2. * placement.clearance / std::sqrt(3.);
  if(principal_axes) placement.axes = internal::principal_axes(tm, get(CGAL::vertex_point, tm));
  placement.extents = internal::extents_along(tm, placement.axes);
  return placement;
}

} // namespace Meccano_3
} // namespace CGAL

#endif // CGAL_MECCANO_3_MECCANO_PLACEMENT_H
