// Copyright (c) 2026 The Meccano_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A plain tetrahedral mesh (points and index quadruples) and its conversion to and from CGAL's
// Mesh_complex_3_in_triangulation_3. The conversion keeps the mesh exactly as it is: a meccano mesh
// is not a Delaunay triangulation, so it is stored with CGAL's tet-soup builder, never re-inserted.

#ifndef CGAL_MECCANO_3_TETRAHEDRON_SOUP_H
#define CGAL_MECCANO_3_TETRAHEDRON_SOUP_H

#include <CGAL/Mesh_3/tet_soup_to_c3t3.h>
#include <CGAL/Mesh_complex_3_in_triangulation_3.h>
#include <CGAL/Mesh_triangulation_3.h>
#include <CGAL/Polyhedral_mesh_domain_3.h>
#include <CGAL/Surface_mesh.h>

#include <boost/unordered_map.hpp>

#include <algorithm>
#include <array>
#include <cstdint>
#include <map>
#include <vector>

namespace CGAL {
namespace Meccano_3 {

/// \ingroup PkgMeccano3Ref
/// A tetrahedral mesh as flat arrays. Tetrahedra of a valid mesh are positively oriented;
/// boundary triangles face outward and carry a surface patch id (the cube face id 1..6 for a meccano
/// mesh, 0 when unknown).
template <class Point_3>
struct Tetrahedron_soup
{
  using Point = Point_3;
  std::vector<Point> points;
  std::vector<std::array<std::uint32_t, 4>> tetrahedra;
  std::vector<std::array<std::uint32_t, 3>> boundary_triangles;
  std::vector<int> boundary_patches;
};

/// \ingroup PkgMeccano3Ref
/// The C3T3 type the package fills by default: the one `CGAL::make_mesh_3()` produces for a
/// `Polyhedral_mesh_domain_3` of a `Surface_mesh` with integer patch ids, so that the surface patch
/// index of a boundary facet is its cube face id. Any C3T3 whose surface patch index is
/// constructible from an `int` can be filled.
template <class K>
struct Default_mesh_complex_3
{
  using Mesh_domain =
    CGAL::Polyhedral_mesh_domain_3<CGAL::Surface_mesh<typename K::Point_3>, K, CGAL::Default, int>;
  using Triangulation = typename CGAL::Mesh_triangulation_3<Mesh_domain>::type;
  using type = CGAL::Mesh_complex_3_in_triangulation_3<Triangulation>;
};

/// \ingroup PkgMeccano3Ref
/// The faces of `tetrahedra` that belong to one tetrahedron only, oriented outward (for positively
/// oriented tetrahedra), in the order of the tetrahedra. `overshared_faces` receives the number of
/// faces shared by more than two tetrahedra, which a conforming mesh never has.
template <class TetrahedronRange>
std::vector<std::array<std::uint32_t, 3>> boundary_faces(const TetrahedronRange& tetrahedra,
                                                         std::size_t* overshared_faces = nullptr)
{
  // Face i of (v0, v1, v2, v3) is opposite v_i, listed so that its normal points out of the tetrahedron.
  static const int face_vertex[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};
  struct Face_use { std::array<std::uint32_t, 3> key; std::uint32_t tet; std::uint8_t face; };
  std::vector<Face_use> uses;
  uses.reserve(4 * tetrahedra.size());
  std::uint32_t t = 0;
  for(const auto& tet : tetrahedra) {
    for(std::uint8_t i = 0; i < 4; ++i) {
      std::array<std::uint32_t, 3> key{tet[face_vertex[i][0]], tet[face_vertex[i][1]], tet[face_vertex[i][2]]};
      std::sort(key.begin(), key.end());
      uses.push_back({key, t, i});
    }
    ++t;
  }
  std::sort(uses.begin(), uses.end(), [](const Face_use& a, const Face_use& b) {
    return a.key != b.key ? a.key < b.key : (a.tet != b.tet ? a.tet < b.tet : a.face < b.face);
  });
  std::vector<std::pair<std::uint32_t, std::uint8_t>> single;
  std::size_t overshared = 0;
  for(std::size_t i = 0; i < uses.size();) {
    std::size_t j = i;
    while(j < uses.size() && uses[j].key == uses[i].key) ++j;
    if(j - i == 1) single.emplace_back(uses[i].tet, uses[i].face);
    else if(j - i > 2) ++overshared;
    i = j;
  }
  std::sort(single.begin(), single.end());
  std::vector<std::array<std::uint32_t, 3>> result;
  result.reserve(single.size());
  for(const auto& [tet, face] : single) {
    const auto& v = tetrahedra[tet];
    result.push_back({v[face_vertex[face][0]], v[face_vertex[face][1]], v[face_vertex[face][2]]});
  }
  if(overshared_faces) *overshared_faces = overshared;
  return result;
}

/// \ingroup PkgMeccano3Ref
/// Fills `c3t3` with the tetrahedra of `soup`, every cell in subdomain 1 and every boundary facet in
/// the complex with its patch id. The triangulation is valid combinatorially (it is not Delaunay:
/// never give it to Mesh_3's optimizers). Returns false, leaving `c3t3` empty, when the soup is not
/// a conforming mesh with a closed manifold boundary.
template <class Point_3, class C3T3>
bool tetrahedron_soup_to_c3t3(const Tetrahedron_soup<Point_3>& soup, C3T3& c3t3)
{
  using Tr = typename C3T3::Triangulation;
  using Patch = typename Tr::Cell::Surface_patch_index;
  c3t3.clear();
  if(soup.points.empty() || soup.tetrahedra.empty()) return false;

  std::vector<typename Tr::Point> points;
  points.reserve(soup.points.size());
  for(const Point_3& p : soup.points) points.emplace_back(p);
  std::vector<std::array<int, 5>> cells;
  cells.reserve(soup.tetrahedra.size());
  for(const auto& t : soup.tetrahedra)
    cells.push_back({int(t[0]), int(t[1]), int(t[2]), int(t[3]), 1});
  std::map<std::array<int, 3>, Patch> facets;
  for(std::size_t i = 0; i < soup.boundary_triangles.size(); ++i) {
    // The builder looks facets up with their smallest index first, in either orientation.
    std::array<int, 3> f{int(soup.boundary_triangles[i][0]), int(soup.boundary_triangles[i][1]),
                         int(soup.boundary_triangles[i][2])};
    std::rotate(f.begin(), std::min_element(f.begin(), f.end()), f.end());
    facets[f] = Patch(i < soup.boundary_patches.size() ? soup.boundary_patches[i] : 0);
  }

  std::vector<typename Tr::Vertex_handle> handles;
  Tr& tr = c3t3.triangulation();
  const bool built = CGAL::build_triangulation<Tr, true>(tr, points, cells, facets, handles) &&
                     tr.tds().is_valid(false);
  if(!built) {
    c3t3.clear();
    return false;
  }
  c3t3.rescan_after_load_of_triangulation();
  // Boundary vertices lie on a surface patch (dimension 2), the others inside (dimension 3).
  for(std::size_t i = 0; i < soup.boundary_triangles.size(); ++i)
    for(std::uint32_t v : soup.boundary_triangles[i]) {
      handles[v + 1]->set_dimension(2);
      handles[v + 1]->set_index(Patch(i < soup.boundary_patches.size() ? soup.boundary_patches[i] : 0));
    }
  return true;
}

/// \ingroup PkgMeccano3Ref
/// The cells of `c3t3`'s complex as a soup: points in the order of the triangulation's vertices that
/// the cells use, tetrahedra positively oriented as stored, and the complex's facets oriented out of
/// the complex with their patch ids. `vertex_index` (optional) receives the index of every used vertex.
template <class C3T3, class Point_3>
void c3t3_to_tetrahedron_soup(const C3T3& c3t3, Tetrahedron_soup<Point_3>& soup,
                              boost::unordered_map<typename C3T3::Vertex_handle, std::uint32_t>* vertex_index = nullptr)
{
  using Vertex_handle = typename C3T3::Vertex_handle;
  const auto& tr = c3t3.triangulation();
  auto point_of = tr.geom_traits().construct_point_3_object();
  soup = Tetrahedron_soup<Point_3>();
  boost::unordered_map<Vertex_handle, std::uint32_t> local;
  auto& index = vertex_index ? *vertex_index : local;
  index.clear();
  auto id = [&](Vertex_handle v) {
    auto [it, inserted] = index.emplace(v, static_cast<std::uint32_t>(soup.points.size()));
    if(inserted) {
      const auto& p = point_of(tr.point(v));
      soup.points.emplace_back(p.x(), p.y(), p.z());
    }
    return it->second;
  };
  for(auto c = c3t3.cells_in_complex_begin(); c != c3t3.cells_in_complex_end(); ++c)
    soup.tetrahedra.push_back({id(c->vertex(0)), id(c->vertex(1)), id(c->vertex(2)), id(c->vertex(3))});
  for(auto it = c3t3.facets_in_complex_begin(); it != c3t3.facets_in_complex_end(); ++it) {
    auto f = *it;
    if(!c3t3.is_in_complex(f.first)) f = tr.mirror_facet(f);
    // CGAL lists a facet's vertices with the normal pointing into its cell: reverse them.
    const int i = f.second;
    soup.boundary_triangles.push_back({id(f.first->vertex(tr.vertex_triple_index(i, 0))),
                                       id(f.first->vertex(tr.vertex_triple_index(i, 2))),
                                       id(f.first->vertex(tr.vertex_triple_index(i, 1)))});
    soup.boundary_patches.push_back(int(c3t3.surface_patch_index(f)));
  }
}

} // namespace Meccano_3
} // namespace CGAL

#endif // CGAL_MECCANO_3_TETRAHEDRON_SOUP_H
