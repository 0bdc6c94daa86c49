// Copyright (c) 2026 The Meccano_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A plain tetrahedral mesh (points and index quadruples) and its conversion to and from CGAL's
// Mesh_complex_3_in_triangulation_3. The conversion keeps the mesh exactly as it is: a meccano mesh
// is not a Delaunay triangulation, so it is stored with CGAL's tet-soup builder, never re-inserted.

#ifndef CGAL_MECCANO_3_TETRAHEDRON_SOUP_H
#define CGAL_MECCANO_3_TETRAHEDRON_SOUP_H

#include <CGAL/license/Meccano_3.h>

#include <CGAL/Meccano_3/internal/flat_mesh.h>
#include <CGAL/Meccano_3/internal/tetrahedron.h>

#include <CGAL/Mesh_complex_3_in_triangulation_3.h>
#include <CGAL/Mesh_triangulation_3.h>
#include <CGAL/Polyhedral_mesh_domain_3.h>
#include <CGAL/Surface_mesh.h>

#include <boost/unordered_map.hpp>

#include <algorithm>
#include <array>
#include <climits>
#include <cstdint>
#include <iterator>
#include <type_traits>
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

/// \ingroup PkgMeccano3Mesh
/// The C3T3 type the package fills by default: the one `CGAL::make_mesh_3()` produces for a
/// `Polyhedral_mesh_domain_3` of a `Surface_mesh` with integer patch ids, so that the surface patch
/// index of a boundary facet is its cube face id. Any C3T3 can be filled whose surface patch index is
/// made from an `int` and whose points from the soup's (Epick's, for `meccano_mesh_3()`: K = Epick).
template <class K>
struct Default_mesh_complex_3
{
  using Mesh_domain =
    CGAL::Polyhedral_mesh_domain_3<CGAL::Surface_mesh<typename K::Point_3>, K, CGAL::Default, int>;
  using Triangulation = typename CGAL::Mesh_triangulation_3<Mesh_domain>::type;
  using type = CGAL::Mesh_complex_3_in_triangulation_3<Triangulation>;
};

namespace internal {

// One face of one tetrahedron (face i is opposite vertex i): its sorted vertex triple (a, b, c) packed
// in two words, so that sorting compares two integers, and 4 t + i.
struct Face_use
{
  std::uint64_t ab, c_use;
  std::array<std::uint32_t, 3> key() const { return {std::uint32_t(ab >> 32), std::uint32_t(ab), std::uint32_t(c_use >> 32)}; }
  std::uint32_t tet() const { return std::uint32_t(c_use) >> 2; }
  int face() const { return int(c_use & 3); }
  bool same_face(const Face_use& o) const { return ab == o.ab && (c_use >> 32) == (o.c_use >> 32); }
  bool operator<(const Face_use& o) const { return ab != o.ab ? ab < o.ab : c_use < o.c_use; }
};

// The faces of all tetrahedra, sorted: the uses of one face are consecutive, in tetrahedron order.
// Made in parallel, then counting-sorted by their smallest vertex, each (small) bucket sorted last:
// several times faster than one sort of all the faces.
template <class TetrahedronRange>
std::vector<Face_use> sorted_face_uses(const TetrahedronRange& tetrahedra)
{
  const std::size_t n = std::size(tetrahedra);

  std::vector<Face_use> faces(4 * n);
  for_each_index(n, [&](std::size_t t) {
    const auto& tet = tetrahedra[t];
    for(std::uint32_t i = 0; i < 4; ++i) {
      std::array<std::uint32_t, 3> key{std::uint32_t(tet[(i + 1) % 4]), std::uint32_t(tet[(i + 2) % 4]),
                                       std::uint32_t(tet[(i + 3) % 4])};
      std::sort(key.begin(), key.end());
      faces[4 * t + i] = {(std::uint64_t(key[0]) << 32) | key[1], (std::uint64_t(key[2]) << 32) | std::uint32_t(4 * t + i)};
    }
  });
  std::vector<std::size_t> begin;
  for(const Face_use& u : faces) {
    const std::size_t smallest = std::size_t(u.ab >> 32);
    if(begin.size() < smallest + 2) begin.resize(smallest + 2, 0);
    ++begin[smallest + 1];
  }
  for(std::size_t k = 1; k < begin.size(); ++k) begin[k] += begin[k - 1];
  std::vector<Face_use> uses(faces.size());
  {
    std::vector<std::size_t> fill(begin);
    for(const Face_use& u : faces) uses[fill[std::size_t(u.ab >> 32)]++] = u;
  }
  for_each_index(begin.empty() ? 0 : begin.size() - 1,
                 [&](std::size_t k) { std::sort(uses.begin() + begin[k], uses.begin() + begin[k + 1]); });
  return uses;
}

// `boundary_faces()` from the sorted face uses of the tetrahedra.
template <class TetrahedronRange>
std::vector<std::array<std::uint32_t, 3>> boundary_faces(const TetrahedronRange& tetrahedra,
                                                         const std::vector<Face_use>& uses, std::size_t* overshared_faces)
{
  std::vector<std::pair<std::uint32_t, std::uint8_t>> single;
  std::size_t overshared = 0;
  for(std::size_t i = 0; i < uses.size();) {
    std::size_t j = i;
    while(j < uses.size() && uses[j].same_face(uses[i])) ++j;
    if(j - i == 1) single.emplace_back(uses[i].tet(), std::uint8_t(uses[i].face()));
    else if(j - i > 2) ++overshared;
    i = j;
  }
  std::sort(single.begin(), single.end());
  std::vector<std::array<std::uint32_t, 3>> result;
  result.reserve(single.size());
  for(const auto& [tet, face] : single) {
    const auto& v = tetrahedra[tet];
    result.push_back({v[outward_face[face][0]], v[outward_face[face][1]], v[outward_face[face][2]]});
  }
  if(overshared_faces) *overshared_faces = overshared;
  return result;
}

} // namespace internal

/// \ingroup PkgMeccano3Mesh
/// The faces of `tetrahedra` that belong to one tetrahedron only, oriented outward (for positively
/// oriented tetrahedra), in the order of the tetrahedra. `overshared_faces` receives the number of
/// faces shared by more than two tetrahedra, which a conforming mesh never has.
template <class TetrahedronRange>
std::vector<std::array<std::uint32_t, 3>> boundary_faces(const TetrahedronRange& tetrahedra,
                                                         std::size_t* overshared_faces = nullptr)
{
  return internal::boundary_faces(tetrahedra, internal::sorted_face_uses(tetrahedra), overshared_faces);
}

namespace internal {

// The patch ids of the soup's boundary triangles, by sorted vertex triple.
template <class Point_3>
std::vector<std::pair<std::array<std::uint32_t, 3>, int>> patches_by_triangle(const Tetrahedron_soup<Point_3>& soup)
{
  std::vector<std::pair<std::array<std::uint32_t, 3>, int>> patches;
  for(std::size_t i = 0; i < soup.boundary_triangles.size(); ++i) {
    std::array<std::uint32_t, 3> key = soup.boundary_triangles[i];
    std::sort(key.begin(), key.end());
    patches.emplace_back(key, i < soup.boundary_patches.size() ? soup.boundary_patches[i] : 0);
  }
  std::sort(patches.begin(), patches.end());
  return patches;
}

// An edge of the boundary, seen from face `face` of an infinite cell.
template <class Cell_handle>
struct Infinite_edge_use
{
  std::uint32_t a, b;
  Cell_handle cell;
  int face;
};

// An infinite cell on facet f of c, oriented as CGAL's builder does, the facet and its vertices given
// the patch `id`; the edges of the cell's three faces that hold the infinite vertex go to `edges`.
template <class Tr, class Vertex_handle, class Cell_handle>
void add_infinite_cell(Tr& tr, Cell_handle c, int f, const std::array<std::uint32_t, 3>& face_key, int id,
                       const std::vector<Vertex_handle>& handles, std::vector<Infinite_edge_use<Cell_handle>>& edges)
{
  using Patch = typename Tr::Cell::Surface_patch_index;
  auto& tds = tr.tds();
  const Cell_handle o = (f == 0 || f == 2)
                          ? tds.create_cell(tr.infinite_vertex(), c->vertex((f + 2) % 4), c->vertex((f + 1) % 4), c->vertex((f + 3) % 4))
                          : tds.create_cell(tr.infinite_vertex(), c->vertex((f + 3) % 4), c->vertex((f + 1) % 4), c->vertex((f + 2) % 4));
  tds.set_adjacency(c, f, o, 0);
  if(tr.infinite_vertex()->cell() == Cell_handle()) tr.infinite_vertex()->set_cell(o);
  c->set_surface_patch_index(f, Patch(id));
  o->set_surface_patch_index(0, Patch(id));
  for(std::uint32_t x : face_key) {
    handles[x]->set_dimension(2);
    handles[x]->set_index(Patch(id));
  }
  // Face k of the infinite cell (k = 1, 2, 3) holds the infinite vertex and two finite ones.
  for(int k = 1; k < 4; ++k) {
    std::uint32_t e[2];
    int n = 0;
    for(int m = 1; m < 4; ++m)
      if(m != k)
        for(int q = 0; q < 3; ++q)
          if(handles[face_key[q]] == o->vertex(m)) e[n++] = face_key[q];
    edges.push_back({std::min(e[0], e[1]), std::max(e[0], e[1]), o, k});
  }
}

// Makes the infinite cells across each boundary edge neighbours; false if an edge is not on exactly
// two of them (the boundary is not a closed manifold surface).
template <class Tds, class Cell_handle>
bool connect_infinite_cells(Tds& tds, std::vector<Infinite_edge_use<Cell_handle>>& edges)
{
  std::sort(edges.begin(), edges.end(), [](const auto& x, const auto& y) { return x.a != y.a ? x.a < y.a : x.b < y.b; });
  for(std::size_t i = 0; i < edges.size(); i += 2) {
    if(i + 1 >= edges.size() || edges[i].a != edges[i + 1].a || edges[i].b != edges[i + 1].b ||
       (i + 2 < edges.size() && edges[i + 2].a == edges[i].a && edges[i + 2].b == edges[i].b))
      return false;
    tds.set_adjacency(edges[i].cell, edges[i].face, edges[i + 1].cell, edges[i + 1].face);
  }
  return true;
}

// `tetrahedron_soup_to_c3t3()` with the sorted face uses of the soup's tetrahedra.
template <class Point_3, class C3T3>
bool tetrahedron_soup_to_c3t3(const Tetrahedron_soup<Point_3>& soup, const std::vector<Face_use>& uses, C3T3& c3t3,
                              std::vector<typename C3T3::Vertex_handle>* vertex_handles)
{
  using Tr = typename C3T3::Triangulation;
  using Vertex_handle = typename Tr::Vertex_handle;
  using Cell_handle = typename Tr::Cell_handle;
  c3t3.clear();
  if(soup.points.empty() || soup.tetrahedra.empty()) return false;
  Tr& tr = c3t3.triangulation();
  auto& tds = tr.tds();
  tds.clear();
  tds.set_dimension(3); // before the adjacencies, which CGAL's assertions check against it

  std::vector<Vertex_handle> handles(soup.points.size());
  tr.set_infinite_vertex(tds.create_vertex());
  for(std::size_t i = 0; i < soup.points.size(); ++i) {
    handles[i] = tds.create_vertex();
    handles[i]->set_point(typename Tr::Point(soup.points[i]));
    handles[i]->set_dimension(3);
  }
  std::vector<Cell_handle> cells(soup.tetrahedra.size());
  for(std::size_t t = 0; t < soup.tetrahedra.size(); ++t) {
    const auto& v = soup.tetrahedra[t];
    cells[t] = tds.create_cell(handles[v[0]], handles[v[1]], handles[v[2]], handles[v[3]]);
    cells[t]->set_subdomain_index(1);
    for(std::uint32_t x : v)
      if(handles[x]->cell() == Cell_handle()) handles[x]->set_cell(cells[t]);
  }

  // Faces of the tetrahedra, matched in pairs; the single ones are the boundary, each given an
  // infinite cell, and the boundary's edges connect the infinite cells with each other.
  const auto patches = patches_by_triangle(soup);
  std::vector<Infinite_edge_use<Cell_handle>> edges;
  for(std::size_t i = 0; i < uses.size();) {
    std::size_t j = i;
    while(j < uses.size() && uses[j].same_face(uses[i])) ++j;
    if(j - i == 2) {
      tds.set_adjacency(cells[uses[i].tet()], uses[i].face(), cells[uses[i + 1].tet()], uses[i + 1].face());
    } else if(j - i == 1) {
      const std::array<std::uint32_t, 3> face_key = uses[i].key();
      const auto patch = std::lower_bound(patches.begin(), patches.end(), std::make_pair(face_key, INT_MIN));
      const int id = patch != patches.end() && patch->first == face_key ? patch->second : 0;
      add_infinite_cell(tr, cells[uses[i].tet()], uses[i].face(), face_key, id, handles, edges);
    } else {
      c3t3.clear();
      return false;
    }
    i = j;
  }
  if(!connect_infinite_cells(tds, edges)) {
    c3t3.clear();
    return false;
  }
  c3t3.rescan_after_load_of_triangulation();
  if(vertex_handles) vertex_handles->swap(handles);
  return true;
}

} // namespace internal

/// \ingroup PkgMeccano3Mesh
/// Fills `c3t3` with the tetrahedra of `soup`, every cell in subdomain 1 and every boundary facet in
/// the complex with its patch id. The triangulation is valid combinatorially (it is not Delaunay:
/// never give it to Mesh_3's optimizers): its data structure is built directly as CGAL's tet-soup
/// builder (`CGAL::build_triangulation()`) does, with one infinite cell on each boundary facet, but
/// matching faces in sorted arrays, which is deterministic and several times faster. Returns false,
/// leaving `c3t3` empty, when the soup is not a conforming mesh with a closed manifold boundary.
/// `vertex_handles` (optional) receives the vertex of each point.
template <class Point_3, class C3T3>
bool tetrahedron_soup_to_c3t3(const Tetrahedron_soup<Point_3>& soup, C3T3& c3t3,
                              std::vector<typename C3T3::Vertex_handle>* vertex_handles = nullptr)
{
  return internal::tetrahedron_soup_to_c3t3(soup, internal::sorted_face_uses(soup.tetrahedra), c3t3, vertex_handles);
}

/// \ingroup PkgMeccano3Mesh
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
  index.reserve(tr.number_of_vertices());
  soup.points.reserve(tr.number_of_vertices());
  soup.tetrahedra.reserve(c3t3.number_of_cells_in_complex());
  soup.boundary_triangles.reserve(c3t3.number_of_facets_in_complex());
  soup.boundary_patches.reserve(c3t3.number_of_facets_in_complex());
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
    // Patch ids that are not integers (Mesh_3's pairs of subdomains) are not kept.
    const auto patch = c3t3.surface_patch_index(f);
    if constexpr(std::is_convertible<decltype(patch), int>::value) soup.boundary_patches.push_back(int(patch));
    else soup.boundary_patches.push_back(0);
  }
}

} // namespace Meccano_3
} // namespace CGAL

#endif // CGAL_MECCANO_3_TETRAHEDRON_SOUP_H
