// Copyright (c) 2026 The Meccano_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Quality and validity measures of tetrahedral meshes, the same for every mesher we compare:
// the mean ratio, dihedral angles, inverted and degenerate tetrahedra, the boundary's topology and
// its two-sided Hausdorff distance to a reference surface.

#ifndef CGAL_MECCANO_3_MESH_QUALITY_H
#define CGAL_MECCANO_3_MESH_QUALITY_H

#include <CGAL/license/Meccano_3.h>

#include <CGAL/Meccano_3/Meccano_result.h>
#include <CGAL/Meccano_3/Tetrahedron_soup.h>
#include <CGAL/Meccano_3/internal/Unit_box.h>
#include <CGAL/Meccano_3/internal/flat_mesh.h>
#include <CGAL/Meccano_3/internal/polygon_soup_topology.h>
#include <CGAL/Meccano_3/internal/tetrahedron.h>
#include <CGAL/Meccano_3/internal/vec3.h>

#include <CGAL/AABB_traits.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/distance.h>
#include <CGAL/Random.h>
#include <CGAL/spatial_sort.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/enum.h>
#include <CGAL/number_utils.h>
#include <CGAL/tags.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/parallel_for.h>
#endif

namespace CGAL {
namespace Meccano_3 {

/// \ingroup PkgMeccano3Mesh
/// The mean ratio of the tetrahedron (p0, p1, p2, p3): q = 12 (3|V|)^(2/3) / sum of the squared edge
/// lengths, 1 for the regular tetrahedron. It carries the sign of the volume V, so that an inverted
/// tetrahedron has q < 0 and a flat one q = 0. This equals Knupp's algebraic measure
/// 3 sigma^(2/3) / |A W^-1|_F^2 used by the meccano paper.
inline double mean_ratio(const std::array<double, 3>& p0, const std::array<double, 3>& p1,
                         const std::array<double, 3>& p2, const std::array<double, 3>& p3)
{
  return internal::signed_mean_ratio(p0, p1, p2, p3);
}

/// \ingroup PkgMeccano3Mesh
template <class Point>
double mean_ratio(const Point& p0, const Point& p1, const Point& p2, const Point& p3)
{
  using internal::to_vec;
  return mean_ratio(to_vec(p0), to_vec(p1), to_vec(p2), to_vec(p3));
}

/// \ingroup PkgMeccano3Mesh
/// The six interior dihedral angles of a tetrahedron in degrees, at the edges
/// (0,1), (0,2), (0,3), (1,2), (1,3), (2,3). A flat tetrahedron has angles of 0 or 180.
inline std::array<double, 6> dihedral_angles(const std::array<double, 3>& p0, const std::array<double, 3>& p1,
                                             const std::array<double, 3>& p2, const std::array<double, 3>& p3)
{
  using namespace internal;
  Vec3 e[3] = {p1 - p0, p2 - p0, p3 - p0};
  scale_to_unit_size(e);
  const Vec3 p[4] = {{0., 0., 0.}, e[0], e[1], e[2]};
  Vec3 n[4]; // normal of the face opposite vertex k, pointing away from vertex k
  for(int k = 0; k < 4; ++k) {
    const Vec3& a = p[outward_face[k][0]];
    n[k] = cross(p[outward_face[k][1]] - a, p[outward_face[k][2]] - a);
    if(dot(n[k], p[k] - a) > 0) n[k] = {-n[k][0], -n[k][1], -n[k][2]};
  }
  // The dihedral angle at edge (i, j) lies between the faces opposite the two other vertices.
  static const int edge[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
  std::array<double, 6> angles;
  for(int e = 0; e < 6; ++e) {
    int k = -1, l = -1;
    for(int v = 0; v < 4; ++v)
      if(v != edge[e][0] && v != edge[e][1]) (k < 0 ? k : l) = v;
    const double norms = std::sqrt(dot(n[k], n[k]) * dot(n[l], n[l]));
    const double c = norms > 0 ? std::clamp(-dot(n[k], n[l]) / norms, -1., 1.) : 1.;
    angles[e] = std::acos(c) * 180. / 3.14159265358979323846;
  }
  return angles;
}

/// \ingroup PkgMeccano3Mesh
template <class Point>
std::array<double, 6> dihedral_angles(const Point& p0, const Point& p1, const Point& p2, const Point& p3)
{
  using internal::to_vec;
  return dihedral_angles(to_vec(p0), to_vec(p1), to_vec(p2), to_vec(p3));
}

/// \ingroup PkgMeccano3Ref
/// Measures the tetrahedra (quadruples of indices into `points`).
template <class PointRange, class TetrahedronRange>
Mesh_quality measure_mesh_quality(const PointRange& points, const TetrahedronRange& tetrahedra)
{
  // Fixed chunks, measured in parallel and merged in order: the figures do not depend on the threads.
  const std::size_t count = tetrahedra.size(), chunk = 16384, chunks = (count + chunk - 1) / chunk;
  std::vector<Mesh_quality> parts(chunks);
  std::vector<double> sums(chunks, 0.);
  auto measure_chunk = [&](std::size_t k) {
    Mesh_quality& m = parts[k];
    m.min_mean_ratio = std::numeric_limits<double>::infinity();
    m.min_dihedral_angle = 180.;
    for(std::size_t i = k * chunk; i < std::min(count, (k + 1) * chunk); ++i) {
      const auto& t = tetrahedra[i];
      const auto &a = points[t[0]], &b = points[t[1]], &c = points[t[2]], &d = points[t[3]];
      const CGAL::Orientation o = CGAL::orientation(a, b, c, d);
      if(o == CGAL::NEGATIVE) ++m.inverted;
      else if(o == CGAL::COPLANAR) ++m.degenerate;
      double q = mean_ratio(a, b, c, d);
      if(o == CGAL::COPLANAR) q = 0.; // trust the exact predicate over the rounded volume
      else if((q > 0) != (o == CGAL::POSITIVE)) q = -q;
      ++m.tetrahedra;
      sums[k] += q;
      m.min_mean_ratio = std::min(m.min_mean_ratio, q);
      if(q < 0.1) ++m.below_0_1;
      if(q < 0.2) ++m.below_0_2;
      if(q < 0.3) ++m.below_0_3;
      if(q > 0) ++m.histogram[std::min<std::size_t>(19, static_cast<std::size_t>(q * 20.))];
      for(double angle : dihedral_angles(a, b, c, d)) {
        m.min_dihedral_angle = std::min(m.min_dihedral_angle, angle);
        m.max_dihedral_angle = std::max(m.max_dihedral_angle, angle);
      }
    }
  };
#ifdef CGAL_LINKED_WITH_TBB
  tbb::parallel_for(std::size_t(0), chunks, measure_chunk);
#else
  for(std::size_t k = 0; k < chunks; ++k) measure_chunk(k);
#endif
  Mesh_quality m;
  m.vertices = points.size();
  m.min_mean_ratio = std::numeric_limits<double>::infinity();
  m.min_dihedral_angle = 180.;
  double sum = 0.;
  for(std::size_t k = 0; k < chunks; ++k) {
    const Mesh_quality& p = parts[k];
    m.tetrahedra += p.tetrahedra;
    m.inverted += p.inverted;
    m.degenerate += p.degenerate;
    m.below_0_1 += p.below_0_1;
    m.below_0_2 += p.below_0_2;
    m.below_0_3 += p.below_0_3;
    for(std::size_t h = 0; h < m.histogram.size(); ++h) m.histogram[h] += p.histogram[h];
    m.min_mean_ratio = std::min(m.min_mean_ratio, p.min_mean_ratio);
    m.min_dihedral_angle = std::min(m.min_dihedral_angle, p.min_dihedral_angle);
    m.max_dihedral_angle = std::max(m.max_dihedral_angle, p.max_dihedral_angle);
    sum += sums[k];
  }
  if(m.tetrahedra == 0) {
    m.min_mean_ratio = 0.;
    m.min_dihedral_angle = 0.;
  } else {
    m.mean_mean_ratio = sum / static_cast<double>(m.tetrahedra);
  }
  return m;
}

/// \ingroup PkgMeccano3Ref
/// Measures the cells of a C3T3's complex.
template <class C3T3>
Mesh_quality measure_mesh_quality(const C3T3& c3t3)
{
  using Point = typename C3T3::Triangulation::Geom_traits::Point_3;
  Tetrahedron_soup<Point> soup;
  c3t3_to_tetrahedron_soup(c3t3, soup);
  return measure_mesh_quality(soup.points, soup.tetrahedra);
}

namespace internal {

// `check_boundary()` with the sorted face uses of the tetrahedra.
template <class TetrahedronRange>
Boundary_check check_boundary(std::size_t number_of_points, const TetrahedronRange& tetrahedra,
                              const std::vector<Face_use>& uses)
{
  Boundary_check b;
  const auto triangles = boundary_faces(tetrahedra, uses, &b.overshared_faces);
  const internal::Polygon_soup_topology t = internal::polygon_soup_topology(number_of_points, triangles);
  b.boundary_triangles = triangles.size();
  std::vector<char> used(number_of_points, 0);
  for(const auto& tri : triangles)
    for(std::uint32_t v : tri) used[v] = 1;
  b.boundary_vertices = static_cast<std::size_t>(std::count(used.begin(), used.end(), 1));
  b.boundary_edges = t.edges;
  b.border_edges = t.border_edges;
  b.non_manifold_edges = t.non_manifold_edges;
  b.non_manifold_vertices = t.non_manifold_vertices;
  b.components = t.components;
  return b;
}

} // namespace internal

/// \ingroup PkgMeccano3Mesh
template <class TetrahedronRange>
Boundary_check check_boundary(std::size_t number_of_points, const TetrahedronRange& tetrahedra)
{
  return internal::check_boundary(number_of_points, tetrahedra, internal::sorted_face_uses(tetrahedra));
}

namespace internal {

// The largest distance from `samples` to `tm`. The samples are sorted along a space-filling curve
// so that each query starts from the answer to the one before, and the queries run over fixed blocks
// in parallel, each block's walk starting afresh: the same figure with any number of threads.
template <class Point, class TriangleMesh>
double max_distance_to_mesh(std::vector<Point> samples, const TriangleMesh& tm)
{
  CGAL::spatial_sort(samples.begin(), samples.end());
  using K = typename Kernel_traits<Point>::Kernel;
  // The triangles stored flat (as the face graph primitive makes them, so that the tree is the same):
  // a query then reads them directly instead of walking the halfedges.
  using Triangles = std::vector<typename K::Triangle_3>;
  Triangles triangles;
  triangles.reserve(num_faces(tm));
  const auto vpm = get(CGAL::vertex_point, tm);
  for(auto f : faces(tm)) {
    const auto h = halfedge(f, tm);
    triangles.emplace_back(get(vpm, target(h, tm)), get(vpm, target(next(h, tm), tm)), get(vpm, source(h, tm)));
  }
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, CGAL::AABB_triangle_primitive<K, typename Triangles::const_iterator>>>;
  Tree tree(triangles.begin(), triangles.end());
  tree.build();
  tree.accelerate_distance_queries(); // built now, not lazily by the first query of some thread
  const std::size_t block = 1024, blocks = (samples.size() + block - 1) / block;
  std::vector<double> largest(blocks, 0.);
  for_each_index(blocks, [&](std::size_t b) {
    Point closest = tree.closest_point(samples[b * block]);
    for(std::size_t i = b * block; i < std::min(samples.size(), (b + 1) * block); ++i) {
      if(i > b * block) closest = tree.closest_point(samples[i], closest);
      largest[b] = std::max(largest[b], CGAL::to_double(CGAL::squared_distance(closest, samples[i])));
    }
  }, true, 1);
  return std::sqrt(blocks ? *std::max_element(largest.begin(), largest.end()) : 0.);
}

} // namespace internal

/// \ingroup PkgMeccano3Mesh
/// The two-sided approximate Hausdorff distance between the triangles (indices into `points`) and
/// `surface`, sampled as `PMP::approximate_Hausdorff_distance()` does: about `samples` points are
/// drawn on each side (with a fixed seed, so the figure is reproducible) besides the vertices and
/// edges. The distances are computed in parallel when TBB is linked.
template <class PointRange, class TriangleRange, class TriangleMesh>
double two_sided_Hausdorff_distance(const PointRange& points, const TriangleRange& triangles,
                                    const TriangleMesh& surface, std::size_t samples = 100000)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  using Point = typename boost::property_traits<
    typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::const_type>::value_type;
  // Both are measured in the surface's unit box (the sample density is per unit area: it must not
  // depend on the units), the distance given back in the surface's units.
  const internal::Unit_box unit = internal::Unit_box::of(PMP::bbox(surface));
  auto to_unit = [&](const auto& p) {
    const internal::Vec3 u = unit.to_unit(internal::to_vec(p));
    return Point(u[0], u[1], u[2]);
  };
  TriangleMesh unit_surface = surface;
  for(auto v : vertices(unit_surface)) put(CGAL::vertex_point, unit_surface, v, to_unit(get(CGAL::vertex_point, surface, v)));
  // Only the points the triangles use: sampling takes every vertex of the mesh.
  std::vector<std::size_t> index(points.size(), SIZE_MAX);
  std::vector<Point> pts;
  std::vector<std::array<std::size_t, 3>> tris;
  tris.reserve(triangles.size());
  for(const auto& t : triangles) {
    std::array<std::size_t, 3> tri;
    for(int i = 0; i < 3; ++i) {
      if(index[t[i]] == SIZE_MAX) {
        index[t[i]] = pts.size();
        pts.push_back(to_unit(points[t[i]]));
      }
      tri[i] = index[t[i]];
    }
    tris.push_back(tri);
  }
  TriangleMesh boundary;
  PMP::polygon_soup_to_polygon_mesh(pts, tris, boundary);
  // CGAL 5.5 samples inside each face with the default generator, whatever the seed given: it is
  // seeded before each side, so that the same meshes always give the same figure, and given back
  // to the caller as it was.
  auto sample = [samples](const TriangleMesh& tm) {
    std::vector<Point> drawn;
    CGAL::get_default_random() = CGAL::Random(1);
    PMP::sample_triangle_mesh(tm, std::back_inserter(drawn),
                              CGAL::parameters::number_of_points_per_area_unit(double(samples) / PMP::area(tm))
                                .random_seed(1));
    return drawn;
  };
  const CGAL::Random callers = CGAL::get_default_random();
  const std::vector<Point> on_boundary = sample(boundary), on_surface = sample(unit_surface);
  CGAL::get_default_random() = callers;
  return unit.from_unit((std::max)(internal::max_distance_to_mesh(on_boundary, unit_surface),
                                   internal::max_distance_to_mesh(on_surface, boundary)));
}

namespace internal {

// Where the tetrahedra that are not positively oriented lie, in words: their bounding box, how many
// of their vertices are on the boundary (`vertex_face`, the cube face of each vertex, 0 inside) and
// the cube faces those touch.
inline const CGAL::Epick::Point_3 as_exact_point(const Vec3& p) { return {p[0], p[1], p[2]}; }
template <class Point>
const Point& as_exact_point(const Point& p) { return p; }

template <class Point>
std::string where_inverted(const std::vector<Point>& points, const std::vector<std::array<std::uint32_t, 4>>& tetrahedra,
                           const std::vector<std::uint8_t>& vertex_face)
{
  auto at = [&](std::uint32_t v) { return as_exact_point(points[v]); };
  std::array<double, 3> low{INFINITY, INFINITY, INFINITY}, high{-INFINITY, -INFINITY, -INFINITY};
  std::array<std::size_t, 5> by_boundary_vertices{};
  std::array<bool, 7> faces{};
  std::size_t count = 0;
  for(const auto& t : tetrahedra) {
    if(CGAL::orientation(at(t[0]), at(t[1]), at(t[2]), at(t[3])) == CGAL::POSITIVE) continue;
    ++count;
    int on_boundary = 0;
    for(std::uint32_t v : t) {
      for(int k = 0; k < 3; ++k) {
        low[k] = std::min(low[k], CGAL::to_double(points[v][k]));
        high[k] = std::max(high[k], CGAL::to_double(points[v][k]));
      }
      if(vertex_face[v]) {
        ++on_boundary;
        faces[vertex_face[v]] = true;
      }
    }
    ++by_boundary_vertices[on_boundary];
  }
  if(count == 0) return "none is left";
  std::ostringstream text;
  text.precision(6);
  text << "they lie in [" << low[0] << ", " << high[0] << "] x [" << low[1] << ", " << high[1] << "] x [" << low[2]
       << ", " << high[2] << "]; by vertices on the surface (0 to 4):";
  for(std::size_t b : by_boundary_vertices) text << " " << b;
  text << "; cube faces touched:";
  bool any = false;
  for(int f = 1; f <= 6; ++f)
    if(faces[f]) {
      text << " " << f;
      any = true;
    }
  if(!any) text << " none";
  return text.str();
}

} // namespace internal

} // namespace Meccano_3
} // namespace CGAL

#endif // CGAL_MECCANO_3_MESH_QUALITY_H
