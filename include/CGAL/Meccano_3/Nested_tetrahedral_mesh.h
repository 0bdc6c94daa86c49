// Copyright (c) 2026 The Meccano_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The nested tetrahedral mesh of the meccano: the Kuhn subdivision of a box (one cell or a block of
// cells) in six tetrahedra per cell,
// refined by Kossaczky's conforming recursive bisection (ALBERTA's rules) and coarsened by its exact
// inverse. The whole refinement tree is kept in flat arrays with 32-bit indices, so that the sequence
// of meshes stays nested and the mesh can be refined again later.

#ifndef CGAL_MECCANO_3_NESTED_TETRAHEDRAL_MESH_H
#define CGAL_MECCANO_3_NESTED_TETRAHEDRAL_MESH_H

#include <CGAL/license/Meccano_3.h>

#include <CGAL/Meccano_3/Polycube.h>
#include <CGAL/Meccano_3/internal/Growing_array.h>
#include <CGAL/Meccano_3/internal/tetrahedron.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <vector>

namespace CGAL {
namespace Meccano_3 {

/// \ingroup PkgMeccano3Ref
/// A conforming tetrahedral mesh of the box [0,a]x[0,b]x[0,c] obtained from Kuhn tetrahedra by
/// Kossaczky bisection, with its refinement tree.
///
/// Every element (leaf or not) has a local vertex order (v0, v1, v2, v3) whose refinement edge is v0v1,
/// a type t in {0,1,2} (t = level mod 3 here), a level and a mark. Bisecting an element inserts the
/// midpoint m of v0v1 and creates the children (v0, v2, v3, m) and (v1, v3, v2, m) for t = 0,
/// (v1, v2, v3, m) for t = 1, 2, both of type t+1 mod 3. An element is always bisected together with
/// every element around its refinement edge, those being first refined recursively until they share
/// that refinement edge, so the mesh never has a hanging vertex. From the Kuhn cube this produces at
/// most three similarity classes of tetrahedra, whatever the sequence of local refinements.
///
/// Storage is one array of elements (44 bytes each: vertices, neighbours, parent, first child, type,
/// level, mark, flags; the two children of an element are consecutive) and one array of points.
/// A mesh with L leaves holds about 2L elements and L/5 vertices, that is about 95 bytes per leaf.
class Nested_tetrahedral_mesh
{
public:
  using Index = std::uint32_t;
  using Point = std::array<double, 3>;
  static constexpr Index none = UINT32_MAX;

  struct Element
  {
    std::array<Index, 4> vertices;  ///< local order; the refinement edge is vertices[0] vertices[1]
    std::array<Index, 4> neighbors; ///< across the face opposite each vertex, `none` on the boundary (valid for leaves)
    Index parent;                   ///< `none` for the roots (the Kuhn tetrahedra of the cells)
    Index first_child;              ///< `none` for a leaf; the second child is first_child + 1
    std::uint8_t type;
    std::uint8_t level;
    std::int8_t mark;               ///< bisections wanted (> 0) or coarsenings wanted (< 0)
    std::uint8_t flags;             ///< bit 0: (v0, v1, v2, v3) is negatively oriented; bit 1: free slot
  };

  /// The box [0,extent[0]] x [0,extent[1]] x [0,extent[2]] as a block of `cubes[0]` x `cubes[1]` x
  /// `cubes[2]` cells, each in the six Kuhn tetrahedra around its main diagonal from its lowest corner to
  /// its highest, all of type 0. The cells are translates of one another, so the tetrahedra match
  /// across the cells' faces and Kossaczky bisection keeps its three similarity classes (a box meccano).
  /// Vertex `i + (n0 + 1) (j + (n1 + 1) k)` is the grid point (i, j, k); the elements are listed cell
  /// by cell in the same order, six per cell.
  explicit Nested_tetrahedral_mesh(const Point& extent = {1., 1., 1.}, const std::array<Index, 3>& cubes = {1, 1, 1})
    : extent_(extent)
  {
    if(cubes[0] < 1 || cubes[1] < 1 || cubes[2] < 1 ||
       double(cubes[0]) * cubes[1] * cubes[2] > double(none) / 64)
      throw std::length_error("Nested_tetrahedral_mesh: the number of cubes is out of range");
    build(Polycube::block({int(cubes[0]), int(cubes[1]), int(cubes[2])}), [&](const Polycube::Cell& g) {
      return Point{extent[0] * g[0] / cubes[0], extent[1] * g[1] / cubes[1], extent[2] * g[2] / cubes[2]};
    });
  }

  /// The polycube `p` in its grid's coordinates, each cell in the six Kuhn tetrahedra of a box
  /// meccano's cell: they match across shared faces whatever the cells, so the mesh conforms and
  /// keeps the three similarity classes. The vertices are the cells' corners in the order of z, y,
  /// x; the elements are listed cell by cell in the order of `p.cells()`, six per cell. `extent()` is
  /// the highest corner of the cells. Throws `std::invalid_argument` when `p.check()` is not valid
  /// (around an edge or a corner where cells meet alone, a bisection would miss the cells on the
  /// other side).
  explicit Nested_tetrahedral_mesh(const Polycube& p)
  {
    if(double(p.cells().size()) > double(none) / 64)
      throw std::length_error("Nested_tetrahedral_mesh: the number of cubes is out of range");
    if(!p.check().is_valid()) throw std::invalid_argument("Nested_tetrahedral_mesh: the polycube is not valid");
    extent_ = {-INFINITY, -INFINITY, -INFINITY};
    for(const Polycube::Cell& c : p.cells())
      for(int a = 0; a < 3; ++a) extent_[a] = std::max(extent_[a], c[a] + 1.);
    build(p, [](const Polycube::Cell& g) { return Point{double(g[0]), double(g[1]), double(g[2])}; });
  }

  /// \name Access
  /// @{
  const Point& extent() const { return extent_; }
  std::size_t number_of_elements() const { return elements_.size() - 2 * free_pairs_.size(); }
  std::size_t number_of_leaves() const { return leaves_; }
  /// The roots are the elements 0 .. number_of_roots() - 1: six Kuhn tetrahedra per cell of the box.
  Index number_of_roots() const { return roots_; }
  std::size_t number_of_vertices() const { return live_vertices_; }
  /// One past the largest element index (indices of coarsened elements are free slots below it).
  std::size_t element_index_end() const { return elements_.size(); }
  /// One past the largest vertex index.
  std::size_t vertex_index_end() const { return points_.size(); }
  const Element& element(Index e) const { return elements_[e]; }
  const Point& point(Index v) const { return points_[v]; }
  bool is_free(Index e) const { return (elements_[e].flags & free_flag) != 0; }
  bool is_leaf(Index e) const { return elements_[e].first_child == none && !is_free(e); }
  bool is_vertex(Index v) const { return v < points_.size() && (vertex_free_.empty() || !vertex_free_[v]); }

  /// The element's vertices in an order that is positively oriented.
  std::array<Index, 4> positively_oriented(Index e) const
  {
    std::array<Index, 4> v = elements_[e].vertices;
    if(elements_[e].flags & negative_flag) std::swap(v[2], v[3]);
    return v;
  }

  /// Calls `f(e)` for every leaf, in increasing index order.
  template <class Function>
  void for_each_leaf(Function f) const
  {
    for(Index e = 0; e < elements_.size(); ++e)
      if(is_leaf(e)) f(e);
  }

  /// The cube face id (1 = +X, 2 = -X, 3 = +Y, 4 = -Y, 5 = +Z, 6 = -Z) of face `f` (opposite local
  /// vertex f) of leaf `e` when that face is on the boundary of the box, 0 otherwise; on a polycube's
  /// boundary, the id of the direction of its outward normal.
  int boundary_face_id(Index e, int f) const { return boundary_face_id_of_element(e, f); }

  /// The cube face id on which face `f` of element `e` (a leaf or not) lies, 0 if none. A face is on
  /// the boundary when it has no neighbour (an element keeps the neighbours it had when bisected);
  /// it lies in a plane normal to an axis, and the element's fourth vertex tells the side.
  int boundary_face_id_of_element(Index e, int f) const
  {
    if(elements_[e].neighbors[f] != none) return 0;
    const auto& v = elements_[e].vertices;
    const Point &a = points_[v[(f + 1) % 4]], &b = points_[v[(f + 2) % 4]], &c = points_[v[(f + 3) % 4]];
    for(int axis = 0; axis < 3; ++axis)
      if(a[axis] == b[axis] && a[axis] == c[axis]) return 2 * axis + (points_[v[f]][axis] < a[axis] ? 1 : 2);
    return 0;
  }

  /// The leaves as a plain mesh, with vertices renumbered 0..n-1 in increasing nested index.
  struct Leaf_mesh
  {
    std::vector<Point> points;                           ///< meccano coordinates
    std::vector<std::array<Index, 4>> tetrahedra;        ///< positively oriented, in leaf index order
    std::vector<std::array<Index, 3>> boundary_triangles; ///< outward
    std::vector<std::uint8_t> boundary_patches;          ///< cube face id of each boundary triangle
    std::vector<Index> boundary_elements;                ///< the leaf of each boundary triangle
    std::vector<std::uint8_t> vertex_face;               ///< a cube face id the vertex lies on, 0 inside
    std::vector<Index> nested_vertex;                    ///< the vertex's index in the nested mesh
    std::vector<Index> elements;                         ///< the leaf of each tetrahedron
  };

  Leaf_mesh leaf_mesh() const
  {
    Leaf_mesh m;
    m.points.reserve(live_vertices_);
    m.nested_vertex.reserve(live_vertices_);
    m.tetrahedra.reserve(leaves_);
    m.elements.reserve(leaves_);
    std::vector<Index> index(points_.size(), none);
    for_each_leaf([&](Index e) {
      for(Index v : elements_[e].vertices) index[v] = 0;
    });
    for(Index v = 0; v < points_.size(); ++v)
      if(index[v] == 0) {
        index[v] = static_cast<Index>(m.points.size());
        m.points.push_back(points_[v]);
        m.nested_vertex.push_back(v);
      }
    for_each_leaf([&](Index e) { add_leaf(e, index, m); });
    set_vertex_faces(m);
    return m;
  }

  /// A vertex made by a bisection, with the ends of the edge it halves.
  struct Made_vertex
  {
    Index vertex, a, b;
  };
  /// Starts recording the leaves and vertices that the next refinements and coarsenings make, for
  /// `update_leaf_mesh()`, and forgets those recorded before.
  void record_changes()
  {
    recording_ = true;
    made_leaves_.clear();
    unmade_leaves_.clear();
    made_vertices_.clear();
  }
  /// The vertices made since `record_changes()`, in the order they were made (a slot freed and
  /// made again appears twice).
  const std::vector<Made_vertex>& recorded_vertices() const { return made_vertices_; }
  /// Brings `m`, the leaf mesh of this mesh when `record_changes()` was called, up to date: it
  /// becomes what `leaf_mesh()` gives, at a cost of a pass over its arrays and a byte per element,
  /// besides the work on the leaves made since. Stops recording.
  void update_leaf_mesh(Leaf_mesh& m)
  {
    recording_ = false;
    // Per element: 1 if it left the leaves (bisected, freed, or made again), 2 if it is a new leaf.
    std::vector<std::uint8_t> state(elements_.size(), 0);
    for(Index e : unmade_leaves_) state[e] = 1;
    for(Index e : made_leaves_)
      if(is_leaf(e)) state[e] = 2;
    std::vector<Index> made;
    for(Index e = 0; e < state.size(); ++e)
      if(state[e] == 2) made.push_back(e);
    // The vertices: those kept (a slot made again is new) merged with the new ones, by nested index.
    std::vector<char> remade(points_.size(), 0);
    std::vector<Index> added;
    for(const Made_vertex& x : made_vertices_) {
      remade[x.vertex] = 1;
      if(is_vertex(x.vertex)) added.push_back(x.vertex);
    }
    std::sort(added.begin(), added.end());
    added.erase(std::unique(added.begin(), added.end()), added.end());
    // A refinement that reused no freed slot (as on a mesh never coarsened) keeps every vertex and
    // leaf index and puts the new ones after them: the kept arrays are compacted in place.
    const bool appended =
      (added.empty() || m.nested_vertex.empty() || added.front() > m.nested_vertex.back()) &&
      (made.empty() || m.elements.empty() || made.front() > m.elements.back()) &&
      std::all_of(m.nested_vertex.begin(), m.nested_vertex.end(), [&](Index v) { return is_vertex(v) && !remade[v]; });
    if(appended) append_to_leaf_mesh(m, state, made, added);
    else merge_into_leaf_mesh(m, state, made, remade, added);
    made_leaves_.clear();
    unmade_leaves_.clear();
  }
  /// The refinement edge whose bisection created each vertex ({none, none} for the box's corners
  /// and for free slots): the nested structure in the vertices.
  std::vector<std::array<Index, 2>> vertex_parents() const
  {
    std::vector<std::array<Index, 2>> parents(points_.size(), {none, none});
    for(Index e = 0; e < elements_.size(); ++e)
      if(!is_free(e) && elements_[e].first_child != none)
        parents[elements_[elements_[e].first_child].vertices[3]] = {elements_[e].vertices[0], elements_[e].vertices[1]};
    return parents;
  }
  /// @}

  /// \name Refinement
  /// @{
  /// Asks for `m` more bisections of leaf `e` (or `-m` coarsenings when `m` is negative).
  void set_mark(Index e, int m) { elements_[e].mark = static_cast<std::int8_t>(std::clamp(m, -127, 127)); }

  /// Bisects every leaf with a positive mark as many times as marked, with the elements conformity
  /// needs. Children inherit their parent's mark minus one. Returns the number of elements bisected.
  /// Throws std::length_error beyond 2^32 elements or level 255.
  std::size_t refine_marked()
  {
    worklist_.clear();
    for(Index e = 0; e < elements_.size(); ++e)
      if(is_leaf(e) && elements_[e].mark > 0) worklist_.push_back(e);
    return process_worklist();
  }

  /// Bisects the leaves `elements` (once, or as marked if more), as `refine_marked()` does, without
  /// looking at the other leaves' marks.
  template <class IndexRange>
  std::size_t refine(const IndexRange& elements)
  {
    worklist_.clear();
    for(Index e : elements)
      if(is_leaf(e)) {
        elements_[e].mark = std::max<std::int8_t>(elements_[e].mark, 1);
        worklist_.push_back(e);
      }
    return process_worklist();
  }

  /// Bisects every leaf `levels` times.
  void refine_uniformly(int levels = 1)
  {
    for(int l = 0; l < levels; ++l) {
      reserve(elements_.size() + 2 * leaves_, points_.size() + leaves_ / 4);
      for_each_leaf([&](Index e) { elements_[e].mark = 1; });
      refine_marked();
    }
  }

  /// Undoes bisections whose children are leaves marked negative, together with every bisection
  /// made at the same time around the same edge (all of which must qualify, or none is undone); this
  /// removes exactly the midpoint of that edge. Repeats while something changes. Returns the number
  /// of elements restored as leaves.
  std::size_t coarsen_marked()
  {
    std::vector<Index> marked;
    for_each_leaf([&](Index e) {
      if(elements_[e].mark < 0) marked.push_back(e);
    });
    return coarsen(marked, [](Index, Index) {});
  }

  /// Coarsens as `coarsen_marked()` does, looking only at the parents of the leaves `marked` (those
  /// with a negative mark count) and at the parents of the elements it restores. Before each element
  /// is restored, `restored_element(element, first_child)` is called (it may change the children's
  /// marks: the element's mark becomes the larger of theirs plus one).
  template <class IndexRange, class Restored>
  std::size_t coarsen(const IndexRange& marked, Restored restored_element)
  {
    std::vector<Index> candidates, next;
    auto add_parent = [&](Index e) {
      if(e < elements_.size() && !is_free(e) && elements_[e].parent != none) next.push_back(elements_[e].parent);
    };
    for(Index e : marked) add_parent(e);
    std::size_t restored = 0;
    // In increasing index order, pass after pass, as a scan of every element would go.
    while(!next.empty()) {
      candidates.swap(next);
      next.clear();
      std::sort(candidates.begin(), candidates.end());
      candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
      for(Index p : candidates) {
        if(!coarsenable(p)) continue;
        ring_.clear();
        gather_ring(p, ring_);
        if(!std::all_of(ring_.begin(), ring_.end(), [&](Index q) { return coarsenable(q); })) continue;
        const Index m = elements_[elements_[p].first_child].vertices[3];
        for(Index q : ring_) {
          restored_element(q, elements_[q].first_child);
          restore(q);
          if(elements_[q].mark < 0) add_parent(q);
        }
        free_vertex(m);
        restored += ring_.size();
      }
    }
    return restored;
  }

  /// Reserves room for this many elements and vertices (to keep the peak memory at what is used).
  void reserve(std::size_t elements, std::size_t vertices)
  {
    elements_.reserve(elements);
    points_.reserve(vertices);
  }

  /// Bytes held by the mesh's arrays (their capacities).
  std::size_t memory_bytes() const
  {
    return elements_.capacity() * sizeof(Element) + points_.capacity() * sizeof(Point) +
           (free_pairs_.capacity() + free_vertices_.capacity() + worklist_.capacity() + ring_.capacity() +
            made_leaves_.capacity() + unmade_leaves_.capacity()) * sizeof(Index) + made_vertices_.capacity() * sizeof(Made_vertex) +
           vertex_free_.capacity() / 8;
  }
  /// @}

private:
  static constexpr std::uint8_t negative_flag = 1, free_flag = 2;

  // Appends leaf e to `m`: its tetrahedron and its boundary triangles, vertices numbered by `index`.
  void add_leaf(Index e, const std::vector<Index>& index, Leaf_mesh& m) const
  {
    const std::array<Index, 4> v = positively_oriented(e);
    m.tetrahedra.push_back({index[v[0]], index[v[1]], index[v[2]], index[v[3]]});
    m.elements.push_back(e);
    for(int j = 0; j < 4; ++j) {
      // The local face of the stored order opposite v[j]: v[2] and v[3] swap when negative.
      const int stored = (elements_[e].flags & negative_flag) && j >= 2 ? 5 - j : j;
      const int id = boundary_face_id(e, stored);
      if(id == 0) continue;
      std::array<Index, 3> t;
      for(int k = 0; k < 3; ++k) t[k] = index[v[internal::outward_face[j][k]]];
      m.boundary_triangles.push_back(t);
      m.boundary_patches.push_back(static_cast<std::uint8_t>(id));
      m.boundary_elements.push_back(e);
    }
  }

  // Each vertex's cube face: that of the first boundary triangle at it.
  static void set_vertex_faces(Leaf_mesh& m)
  {
    m.vertex_face.assign(m.points.size(), 0);
    for(std::size_t t = 0; t < m.boundary_triangles.size(); ++t)
      for(Index x : m.boundary_triangles[t])
        if(m.vertex_face[x] == 0) m.vertex_face[x] = m.boundary_patches[t];
  }

  std::size_t process_worklist()
  {
    const std::size_t before = bisections_;
    // In increasing index order, so that the result depends only on the marks.
    if(std::is_sorted(worklist_.begin(), worklist_.end())) std::reverse(worklist_.begin(), worklist_.end());
    else std::sort(worklist_.begin(), worklist_.end(), std::greater<Index>());
    while(!worklist_.empty()) {
      const Index e = worklist_.back();
      worklist_.pop_back();
      if(is_leaf(e) && elements_[e].mark > 0) bisect(e);
    }
    return bisections_ - before;
  }

  double orientation(const std::array<Index, 4>& v) const
  {
    return internal::orientation_determinant(points_[v[0]], points_[v[1]], points_[v[2]], points_[v[3]]);
  }

  // The cells of `p` in six Kuhn tetrahedra each; `point(g)` places grid point g. The cells' corners
  // are numbered in the order of z, y, x (for a block, every grid point in that order).
  template <class Place>
  void build(const Polycube& p, Place point)
  {
    auto corner_of = [](const Polycube::Cell& c, int bits) {
      return Polycube::Cell{c[0] + (bits & 1), c[1] + (bits >> 1 & 1), c[2] + (bits >> 2 & 1)};
    };
    const auto by_z_y_x = &Polycube::by_z_y_x;
    std::vector<Polycube::Cell> corners;
    for(const Polycube::Cell& c : p.cells())
      for(int bits = 0; bits < 8; ++bits) corners.push_back(corner_of(c, bits));
    std::sort(corners.begin(), corners.end(), by_z_y_x);
    corners.erase(std::unique(corners.begin(), corners.end()), corners.end());
    for(const Polycube::Cell& g : corners) points_.push_back(point(g));
    live_vertices_ = points_.size();
    // For each permutation (i, j, k) of the axes: (0, e_i + e_j + e_k, e_i + e_j, e_i) from the cell's corner.
    static const int permutations[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
    for(const Polycube::Cell& c : p.cells())
      for(const auto& q : permutations) {
        auto corner = [&](int bits) {
          return Index(std::lower_bound(corners.begin(), corners.end(), corner_of(c, bits), by_z_y_x) - corners.begin());
        };
        Element e{};
        e.vertices = {corner(0), corner(7), corner((1 << q[0]) | (1 << q[1])), corner(1 << q[0])};
        e.neighbors = {none, none, none, none};
        e.parent = e.first_child = none;
        e.flags = orientation(e.vertices) < 0 ? negative_flag : 0;
        elements_.push_back(e);
      }
    leaves_ = roots_ = static_cast<Index>(elements_.size());
    connect_roots();
  }

  // Face adjacency of the roots, by matching their sorted vertex triples.
  void connect_roots()
  {
    std::vector<std::pair<std::array<Index, 3>, Index>> faces; // (sorted face, 4 element + local face)
    for(Index e = 0; e < elements_.size(); ++e)
      for(Index f = 0; f < 4; ++f) {
        std::array<Index, 3> t;
        for(Index k = 0, n = 0; k < 4; ++k)
          if(k != f) t[n++] = elements_[e].vertices[k];
        std::sort(t.begin(), t.end());
        faces.push_back({t, 4 * e + f});
      }
    std::sort(faces.begin(), faces.end());
    for(std::size_t i = 0; i + 1 < faces.size(); ++i)
      if(faces[i].first == faces[i + 1].first) {
        const Index a = faces[i].second, b = faces[i + 1].second;
        elements_[a / 4].neighbors[a % 4] = b / 4;
        elements_[b / 4].neighbors[b % 4] = a / 4;
      }
  }

  bool has_refinement_edge(Index e, Index a, Index b) const
  {
    const auto& v = elements_[e].vertices;
    return (v[0] == a && v[1] == b) || (v[0] == b && v[1] == a);
  }

  // Appends to `ring` the elements around the refinement edge of `e` (e first), walking through the
  // two faces that contain the edge. For a parent the walk uses the adjacency it had when it was
  // bisected, which its neighbours keep: the other parents bisected with it.
  void gather_ring(Index e, std::vector<Index>& ring) const
  {
    const Index a = elements_[e].vertices[0], b = elements_[e].vertices[1];
    ring.push_back(e);
    // Leave e through its face opposite v3, then turn around the edge until back at e or at the boundary.
    auto walk = [&](int exit_face) {
      Index prev = e, cur = elements_[e].neighbors[exit_face];
      while(cur != none && cur != e) {
        ring.push_back(cur);
        const Element& c = elements_[cur];
        int arrival = 0;
        while(c.neighbors[arrival] != prev) ++arrival;
        int exit = 0;
        while(exit == arrival || c.vertices[exit] == a || c.vertices[exit] == b) ++exit;
        prev = cur;
        cur = c.neighbors[exit];
      }
      return cur == e;
    };
    if(!walk(3)) walk(2); // an open ring (a boundary edge): the rest lies the other way round
  }

  // update_leaf_mesh() when the kept leaves and vertices keep their indices: the gone leaves
  // (`state` 1) are compacted out, the `added` vertices and the `made` leaves put after the rest.
  void append_to_leaf_mesh(Leaf_mesh& m, const std::vector<std::uint8_t>& state, const std::vector<Index>& made,
                           const std::vector<Index>& added) const
  {
    std::size_t kept = 0;
    for(std::size_t t = 0; t < m.elements.size(); ++t)
      if(state[m.elements[t]] == 0) {
        m.tetrahedra[kept] = m.tetrahedra[t];
        m.elements[kept++] = m.elements[t];
      }
    m.tetrahedra.resize(kept);
    m.elements.resize(kept);
    kept = 0;
    for(std::size_t b = 0; b < m.boundary_elements.size(); ++b)
      if(state[m.boundary_elements[b]] == 0) {
        m.boundary_triangles[kept] = m.boundary_triangles[b];
        m.boundary_patches[kept] = m.boundary_patches[b];
        m.boundary_elements[kept++] = m.boundary_elements[b];
      }
    m.boundary_triangles.resize(kept);
    m.boundary_patches.resize(kept);
    m.boundary_elements.resize(kept);
    for(Index v : added) {
      m.nested_vertex.push_back(v);
      m.points.push_back(points_[v]);
    }
    std::vector<Index> index(points_.size(), none);
    for(std::size_t i = 0; i < m.nested_vertex.size(); ++i) index[m.nested_vertex[i]] = static_cast<Index>(i);
    for(Index e : made) add_leaf(e, index, m);
    set_vertex_faces(m);
  }

  // update_leaf_mesh() in general: the kept vertices and leaves renumbered and merged with the new
  // ones (`added`, `made`) by nested index, into a new leaf mesh.
  void merge_into_leaf_mesh(Leaf_mesh& m, const std::vector<std::uint8_t>& state, const std::vector<Index>& made,
                            const std::vector<char>& remade, const std::vector<Index>& added) const
  {
    std::vector<Index> index(points_.size(), none);
    Leaf_mesh n;
    n.nested_vertex.reserve(live_vertices_);
    std::vector<Index> renumbered(m.nested_vertex.size(), none);
    std::size_t j = 0;
    auto add_vertex = [&](Index v) {
      index[v] = static_cast<Index>(n.nested_vertex.size());
      n.nested_vertex.push_back(v);
    };
    for(std::size_t i = 0; i < m.nested_vertex.size(); ++i) {
      const Index v = m.nested_vertex[i];
      if(!is_vertex(v) || remade[v]) continue;
      while(j < added.size() && added[j] < v) add_vertex(added[j++]);
      add_vertex(v);
      renumbered[i] = index[v];
    }
    while(j < added.size()) add_vertex(added[j++]);
    n.points.reserve(n.nested_vertex.size());
    for(Index v : n.nested_vertex) n.points.push_back(points_[v]);
    // The leaves: those kept, renumbered, merged with the new ones, by element index.
    n.tetrahedra.reserve(leaves_);
    n.elements.reserve(leaves_);
    std::size_t next = 0, triangle = 0;
    n.boundary_triangles.reserve(m.boundary_triangles.size() + made.size());
    n.boundary_patches.reserve(m.boundary_triangles.size() + made.size());
    n.boundary_elements.reserve(m.boundary_triangles.size() + made.size());
    for(std::size_t t = 0; t < m.elements.size(); ++t) {
      const Index e = m.elements[t];
      while(next < made.size() && made[next] < e) add_leaf(made[next++], index, n);
      for(; triangle < m.boundary_elements.size() && m.boundary_elements[triangle] < e; ++triangle) {}
      if(state[e] != 0) continue; // gone, or made again (then added as new)
      const auto& q = m.tetrahedra[t];
      n.tetrahedra.push_back({renumbered[q[0]], renumbered[q[1]], renumbered[q[2]], renumbered[q[3]]});
      n.elements.push_back(e);
      for(; triangle < m.boundary_elements.size() && m.boundary_elements[triangle] == e; ++triangle) {
        const auto& b = m.boundary_triangles[triangle];
        n.boundary_triangles.push_back({renumbered[b[0]], renumbered[b[1]], renumbered[b[2]]});
        n.boundary_patches.push_back(m.boundary_patches[triangle]);
        n.boundary_elements.push_back(e);
      }
    }
    while(next < made.size()) add_leaf(made[next++], index, n);
    set_vertex_faces(n);
    m = std::move(n);
  }

  Index new_vertex(const Point& p)
  {
    ++live_vertices_;
    if(!free_vertices_.empty()) {
      const Index v = free_vertices_.back();
      free_vertices_.pop_back();
      points_[v] = p;
      vertex_free_[v] = false;
      return v;
    }
    if(points_.size() >= none) throw std::length_error("Nested_tetrahedral_mesh: too many vertices");
    points_.push_back(p);
    if(!vertex_free_.empty()) vertex_free_.push_back(false);
    return static_cast<Index>(points_.size() - 1);
  }

  void free_vertex(Index v)
  {
    if(vertex_free_.empty()) vertex_free_.assign(points_.size(), false);
    vertex_free_[v] = true;
    free_vertices_.push_back(v);
    --live_vertices_;
  }

  Index new_pair()
  {
    if(!free_pairs_.empty()) {
      const Index c = free_pairs_.back();
      free_pairs_.pop_back();
      return c;
    }
    if(elements_.size() + 2 >= none) throw std::length_error("Nested_tetrahedral_mesh: too many elements");
    elements_.emplace_back();
    elements_.emplace_back();
    return static_cast<Index>(elements_.size() - 2);
  }

  void replace_neighbor(Index e, Index from, Index to)
  {
    if(e == none) return;
    for(Index& n : elements_[e].neighbors)
      if(n == from) {
        n = to;
        return;
      }
  }

  // Bisects leaf e and the elements around its refinement edge, refining those first as needed.
  void bisect(Index e)
  {
    const std::size_t start = ring_.size();
    for(;;) {
      ring_.resize(start);
      gather_ring(e, ring_);
      const Index a = elements_[e].vertices[0], b = elements_[e].vertices[1];
      Index incompatible = none;
      for(std::size_t i = start; i < ring_.size() && incompatible == none; ++i)
        if(!has_refinement_edge(ring_[i], a, b)) incompatible = ring_[i];
      if(incompatible == none) break;
      bisect(incompatible); // then look again around the edge: it now meets one of the children
    }
    bisect_ring(start);
    ring_.resize(start);
  }

  // Bisects ring_[start..] (leaves sharing their refinement edge) around one new midpoint.
  void bisect_ring(std::size_t start)
  {
    const Element& first = elements_[ring_[start]];
    const Point &pa = points_[first.vertices[0]], &pb = points_[first.vertices[1]];
    const Index m = new_vertex({(pa[0] + pb[0]) / 2, (pa[1] + pb[1]) / 2, (pa[2] + pb[2]) / 2});
    if(recording_) made_vertices_.push_back({m, first.vertices[0], first.vertices[1]});
    for(std::size_t i = start; i < ring_.size(); ++i) {
      const Index x = ring_[i];
      const Index c = new_pair(); // may reallocate: take references afterwards
      Element& p = elements_[x];
      if(p.level == 255) throw std::length_error("Nested_tetrahedral_mesh: level 255 reached");
      p.first_child = c;
      const auto& v = p.vertices;
      Element& c0 = elements_[c];
      Element& c1 = elements_[c + 1];
      const std::uint8_t type = static_cast<std::uint8_t>((p.type + 1) % 3);
      const std::int8_t mark = static_cast<std::int8_t>(p.mark > 0 ? p.mark - 1 : 0);
      c0.vertices = {v[0], v[2], v[3], m};
      c1.vertices = p.type == 0 ? std::array<Index, 4>{v[1], v[3], v[2], m} : std::array<Index, 4>{v[1], v[2], v[3], m};
      c0.flags = p.flags & negative_flag;
      c1.flags = p.type == 0 ? c0.flags : static_cast<std::uint8_t>(c0.flags ^ negative_flag);
      for(Element* ch : {&c0, &c1}) {
        ch->parent = x;
        ch->first_child = none;
        ch->type = type;
        ch->level = static_cast<std::uint8_t>(p.level + 1);
        ch->mark = mark;
      }
      p.mark = 0;
      if(recording_) {
        unmade_leaves_.push_back(x);
        made_leaves_.push_back(c);
        made_leaves_.push_back(c + 1);
      }
      if(mark > 0) {
        worklist_.push_back(c + 1);
        worklist_.push_back(c);
      }
    }
    for(std::size_t i = start; i < ring_.size(); ++i) link_children(ring_[i]);
    leaves_ += ring_.size() - start;
    bisections_ += ring_.size() - start;
  }

  // Neighbours of the two children of x, whose ring neighbours already have children.
  void link_children(Index x)
  {
    const Element& p = elements_[x];
    const Index c0 = p.first_child, c1 = c0 + 1;
    Element& k0 = elements_[c0];
    Element& k1 = elements_[c1];
    k0.neighbors[0] = c1;
    k1.neighbors[0] = c0;
    // The faces opposite m are the parent's faces opposite v1 (child 0) and v0 (child 1).
    k0.neighbors[3] = p.neighbors[1];
    replace_neighbor(p.neighbors[1], x, c0);
    k1.neighbors[3] = p.neighbors[0];
    replace_neighbor(p.neighbors[0], x, c1);
    // Halves of the parent's faces opposite v2 and v3, shared with the children of the ring neighbours.
    for(int f = 2; f <= 3; ++f) {
      const Index y = p.neighbors[f];
      const int face0 = f == 2 ? 1 : 2;                                // child 0 = (v0, v2, v3, m)
      const int face1 = p.type == 0 ? (f == 2 ? 2 : 1) : (f == 2 ? 1 : 2); // child 1 = (v1, v3, v2, m) or (v1, v2, v3, m)
      if(y == none) {
        k0.neighbors[face0] = k1.neighbors[face1] = none;
        continue;
      }
      const Element& q = elements_[y];
      const bool same = q.vertices[0] == p.vertices[0];
      k0.neighbors[face0] = same ? q.first_child : q.first_child + 1;
      k1.neighbors[face1] = same ? q.first_child + 1 : q.first_child;
    }
  }

  bool coarsenable(Index p) const
  {
    const Element& e = elements_[p];
    if(e.first_child == none || (e.flags & free_flag)) return false;
    const Element& c0 = elements_[e.first_child];
    const Element& c1 = elements_[e.first_child + 1];
    return c0.first_child == none && c1.first_child == none && c0.mark < 0 && c1.mark < 0;
  }

  void restore(Index x)
  {
    Element& p = elements_[x];
    const Index c0 = p.first_child, c1 = c0 + 1;
    p.neighbors[1] = elements_[c0].neighbors[3];
    p.neighbors[0] = elements_[c1].neighbors[3];
    replace_neighbor(p.neighbors[1], c0, x);
    replace_neighbor(p.neighbors[0], c1, x);
    p.mark = static_cast<std::int8_t>(std::max(elements_[c0].mark, elements_[c1].mark) + 1);
    p.first_child = none;
    elements_[c0].flags = elements_[c1].flags = free_flag;
    free_pairs_.push_back(c0);
    if(recording_) {
      made_leaves_.push_back(x);
      unmade_leaves_.push_back(c0);
      unmade_leaves_.push_back(c1);
    }
    --leaves_;
  }

  internal::Growing_array<Element> elements_;
  std::vector<Point> points_;
  std::vector<Index> free_pairs_, free_vertices_;
  std::vector<bool> vertex_free_; // empty until the first coarsening
  std::vector<Index> worklist_, ring_;
  bool recording_ = false;
  std::vector<Index> made_leaves_, unmade_leaves_; // since record_changes()
  std::vector<Made_vertex> made_vertices_;
  std::size_t leaves_ = 0, live_vertices_ = 0, bisections_ = 0;
  Index roots_ = 0;
  Point extent_;
};

} // namespace Meccano_3
} // namespace CGAL

#endif // CGAL_MECCANO_3_NESTED_TETRAHEDRAL_MESH_H
