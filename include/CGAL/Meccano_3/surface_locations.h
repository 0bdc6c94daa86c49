// Copyright (c) 2026 The Meccano_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The boundary correspondence: where each boundary vertex of a mesh lies on the input surface (its
// triangle and barycentric coordinates there).

#ifndef CGAL_MECCANO_3_SURFACE_LOCATIONS_H
#define CGAL_MECCANO_3_SURFACE_LOCATIONS_H

#include <CGAL/license/Meccano_3.h>

#include <CGAL/Meccano_3/Tetrahedron_soup.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Polygon_mesh_processing/locate.h>

#include <array>
#include <cstdint>
#include <limits>
#include <vector>

namespace CGAL {
namespace Meccano_3 {

/// \ingroup PkgMeccano3Mesh
/// Where a point lies on a triangle mesh: the triangle (its face index), its three vertices (their
/// indices: the source and the target of `halfedge(f)`, then the target of the next halfedge, as in
/// `Polygon_mesh_processing::locate()`) and the point's barycentric coordinates with respect to them. `triangle == Surface_location::none` for a point not located (an
/// inner vertex of a mesh).
struct Surface_location
{
  static constexpr std::uint32_t none = std::numeric_limits<std::uint32_t>::max();
  std::uint32_t triangle = none;
  std::array<std::uint32_t, 3> vertices{{none, none, none}};
  std::array<double, 3> barycentric{{0., 0., 0.}};
};

/// \ingroup PkgMeccano3Mesh
/// The boundary correspondence of `soup`, a mesh of the solid bounded by `surface`: for every vertex of
/// its boundary triangles, the triangle of `surface` it lies on and its barycentric coordinates there;
/// `Surface_location::none` for the other vertices. A meccano mesh's boundary vertices lie on the
/// surface (the face maps put them there and the sliding keeps them there), so the triangle nearest to
/// each is one it lies on, and the barycentric point is the vertex up to rounding. `TriangleMesh` is
/// a model of `FaceListGraph` with indices as descriptors (`CGAL::Surface_mesh`).
template <class TriangleMesh, class Point>
std::vector<Surface_location> boundary_locations(const Tetrahedron_soup<Point>& soup, const TriangleMesh& surface)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  using K = typename CGAL::Kernel_traits<typename boost::property_traits<
    typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::const_type>::value_type>::Kernel;
  using VPM = typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::const_type;
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, CGAL::AABB_face_graph_triangle_primitive<TriangleMesh, VPM>>>;
  std::vector<Surface_location> locations(soup.points.size());
  Tree tree;
  PMP::build_AABB_tree(surface, tree);
  for(const auto& t : soup.boundary_triangles)
    for(std::uint32_t v : t) {
      Surface_location& l = locations[v];
      if(l.triangle != Surface_location::none) continue;
      const Point& p = soup.points[v];
      const auto at = PMP::locate_with_AABB_tree(
        typename K::Point_3(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())), tree, surface);
      l.triangle = static_cast<std::uint32_t>(at.first);
      const auto h = CGAL::halfedge(at.first, surface);
      l.vertices = {static_cast<std::uint32_t>(CGAL::source(h, surface)), static_cast<std::uint32_t>(CGAL::target(h, surface)),
                    static_cast<std::uint32_t>(CGAL::target(CGAL::next(h, surface), surface))};
      for(int k = 0; k < 3; ++k) l.barycentric[k] = CGAL::to_double(at.second[k]);
    }
  return locations;
}

} // namespace Meccano_3
} // namespace CGAL

#endif // CGAL_MECCANO_3_SURFACE_LOCATIONS_H
