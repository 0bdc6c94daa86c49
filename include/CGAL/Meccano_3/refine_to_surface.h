// Copyright (c) 2026 The Meccano_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Surface-driven refinement of the nested mesh of the meccano: bisect, level after level, every
// tetrahedron with a boundary face whose image by phi does not approximate the surface within the
// tolerance.

#ifndef CGAL_MECCANO_3_REFINE_TO_SURFACE_H
#define CGAL_MECCANO_3_REFINE_TO_SURFACE_H

#include <CGAL/license/Meccano_3.h>

#include <CGAL/Meccano_3/Cube_surface_map.h>
#include <CGAL/Meccano_3/Meccano_result.h>
#include <CGAL/Meccano_3/Nested_tetrahedral_mesh.h>
#include <CGAL/Meccano_3/internal/cube_topology.h>
#include <CGAL/Meccano_3/internal/distance_to_triangle.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Meccano_3 {

/// \ingroup PkgMeccano3Stages
/// How the approximation of the surface by the image of a boundary face F is measured, F's vertices
/// being mapped by phi and F's image being the triangle L_F(F) of their images.
enum class Surface_error
{
  /// The largest |phi(x) - L_F(x)| over F, where L_F interpolates phi linearly on F: phi is piecewise
  /// linear, so this maximum is attained at the surface vertices whose cube points lie in F and where
  /// F's edges cross the surface's edges, and both are measured (which covers the edge midpoints of the
  /// reference definition, and judges the faces with no surface vertex inside). As every
  /// point of the mesh boundary, L_F(x), is that close to the surface point phi(x) and conversely, the
  /// largest value over the boundary faces bounds the two-sided Hausdorff distance between the mesh
  /// boundary and the surface. The reference definition, with the crossings added.
  PARAMETRIC,
  /// Only the heights of the same points over the plane of L_F(F): the tangential part of the
  /// parameterization's error is not counted. Refines less on smooth surfaces, but across sharp creases
  /// the boundary can then stray from the surface by more than the tolerance.
  GEOMETRIC
};

/// \ingroup PkgMeccano3Stages
/// Options of `refine_to_surface()`.
struct Surface_refinement_options
{
  double tolerance = 0.;            ///< absolute, in the surface's units (required, > 0)
  Surface_error measure = Surface_error::PARAMETRIC;
  /// No tetrahedron is bisected beyond this level (three levels halve the size; the coordinates of
  /// the nested mesh stay exact in doubles up to level 156).
  int max_level = 150;
  /// Largest edge length of a tetrahedron in the meccano's coordinates (the unit cube); refined
  /// after the surface criterion holds. Infinity: no limit.
  double max_edge_length = std::numeric_limits<double>::infinity();
  /// Largest level difference between tetrahedra sharing a face (0: no limit; the nested mesh is
  /// graded by construction, see the report's `max_level_jump`).
  int max_level_jump = 0;
  /// Bisects the tetrahedra that alone fill the right angle of the cube along one of its edges (two
  /// boundary faces sharing an edge): phi flattens that angle to about 180 degrees, which no vertex
  /// motion can make valid; two tetrahedra around every such edge can.
  bool split_cube_edge_wedges = true;
  std::size_t max_tetrahedra = 50000000;
  /// What `max_tetrahedra` stands for in the refinement's messages (a memory limit may have set it).
  std::string max_tetrahedra_reason;
  /// Checked after every round's measure: the refinement stops with `INTERRUPTED` when it returns
  /// true, and the report holds the figures of the mesh as it is.
  std::function<bool()> stop_requested;
};

namespace internal {

template <class K>
class Surface_refiner
{
  using Mesh = Nested_tetrahedral_mesh;
  using Index = Mesh::Index;
  static constexpr Index none = Mesh::none;

public:
  Surface_refiner(Mesh& mesh, const Cube_surface_map<K>& map, const Surface_refinement_options& options)
    : mesh_(mesh), map_(map), options_(options)
  {}

  Surface_refinement_report run()
  {
    const auto start = std::chrono::steady_clock::now();
    Surface_refinement_report report;
    locate_points();
    report.surface_points = points_.size();
    std::size_t new_from = 0; // elements with this index or more are new since the last round
    for(;;) {
      ++report.rounds;
      const std::size_t end = mesh_.element_index_end();
      descend_points(new_from);
      const std::size_t marked = evaluate_faces(new_from);
      new_from = end;
      // Here, between evaluating and bisecting, every leaf has its error, which the report measures.
      if(options_.stop_requested && options_.stop_requested()) {
        report.status = Error_code::INTERRUPTED;
        report.message = "stopped at the caller's request";
        break;
      }
      if(marked == 0) {
        // The other limits bisect too, and a bisected face can be farther from the surface than its
        // parent: what they create is measured in the next round.
        refine_interior();
        if(options_.split_cube_edge_wedges) split_wedges();
        if(options_.max_level_jump > 0) limit_level_jumps();
        if(mesh_.element_index_end() == end) break;
        continue;
      }
      if(mesh_.number_of_leaves() + 2 * marked > options_.max_tetrahedra) {
        report.status = Error_code::REFINEMENT_LIMIT_REACHED;
        report.message = "more than " + std::to_string(options_.max_tetrahedra) + " tetrahedra would be needed" +
                         options_.max_tetrahedra_reason;
        break;
      }
      mesh_.refine(marked_);
    }
    measure(report);
    if(report.status == Error_code::SUCCESS && report.max_error > options_.tolerance) {
      report.status = Error_code::REFINEMENT_LIMIT_REACHED;
      std::ostringstream text;
      text.precision(3);
      text << "the boundary is still " << report.max_error / options_.tolerance
           << " times the tolerance away from the surface at level " << options_.max_level;
      report.message = text.str();
    }
    if(report.status == Error_code::SUCCESS) report.message = "the boundary approximates the surface within the tolerance";
    report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return report;
  }

private:
  struct Located
  {
    Index element;
    int face;
  };

  int cube_face_of_point(Index i) const
  {
    // The patch of a triangle around the vertex tells the face; any of them on a cube edge.
    return map_.patches()[incident_triangle_[i]];
  }

  // 2D coordinates of a cube point on face f.
  static std::array<double, 2> on_face(int f, const std::array<double, 3>& c)
  {
    return {c[face_plane_axis(f, 0)], c[face_plane_axis(f, 1)]};
  }

  static double orient2(const std::array<double, 2>& a, const std::array<double, 2>& b, const std::array<double, 2>& c)
  {
    return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
  }

  std::array<Index, 3> face_vertices(Index e, int j) const
  {
    const auto& v = mesh_.element(e).vertices;
    return {v[(j + 1) % 4], v[(j + 2) % 4], v[(j + 3) % 4]};
  }

  void locate_points()
  {
    const auto& tris = map_.triangles();
    incident_triangle_.assign(map_.cube_points().size(), 0);
    for(Index t = 0; t < tris.size(); ++t)
      for(Index v : tris[t]) incident_triangle_[v] = t;
    points_.resize(map_.cube_points().size());
    next_point_.assign(points_.size(), none);
    first_point_.assign(mesh_.element_index_end(), none);
    // The boundary faces of the roots (the Kuhn tetrahedra of the meccano's cells), by cube face, by
    // the plane they lie on and by the unit square of their centroid (one group per face of the cube
    // and of the box, whose points lie in [0,1]^3; one per square of a polycube in its grid).
    std::map<std::array<long long, 4>, std::vector<Located>> root_faces;
    for(Index e = 0; e < mesh_.number_of_roots(); ++e)
      for(int j = 0; j < 4; ++j)
        if(const int f = mesh_.boundary_face_id_of_element(e, j)) {
          const auto v = face_vertices(e, j);
          const auto a = mesh_.point(v[0]), b = mesh_.point(v[1]), c = mesh_.point(v[2]);
          const auto centroid = on_face(f, {(a[0] + b[0] + c[0]) / 3, (a[1] + b[1] + c[1]) / 3, (a[2] + b[2] + c[2]) / 3});
          root_faces[{f, std::llround(a[face_axis(f)]), std::llround(std::floor(centroid[0])), std::llround(std::floor(centroid[1]))}]
            .push_back({e, j});
        }
    static const std::vector<Located> no_faces;
    auto faces_at = [&](int f, long long plane, long long u, long long v) -> const std::vector<Located>& {
      const auto at = root_faces.find({f, plane, u, v});
      return at == root_faces.end() ? no_faces : at->second;
    };
    for(Index i = 0; i < points_.size(); ++i) {
      const int f = cube_face_of_point(i);
      const auto p = on_face(f, map_.cube_points()[i]);
      const long long plane = std::llround(map_.cube_points()[i][face_axis(f)]);
      const long long u = std::llround(std::floor(p[0])), v = std::llround(std::floor(p[1]));
      double best = -INFINITY;
      // Among the roots' boundary faces on face f, in the squares around the point's (on a side, or
      // past it by rounding, it may lie in the next), the one containing p (largest smallest
      // barycentric coordinate); descend_points() takes it down to the leaves.
      for(long long du : {-1, 0, 1})
        for(long long dv : {-1, 0, 1})
          for(const Located& root : faces_at(f, plane, u + du, v + dv)) {
            const auto w = face_vertices(root.element, root.face);
            const auto a = on_face(f, mesh_.point(w[0])), b = on_face(f, mesh_.point(w[1])), c = on_face(f, mesh_.point(w[2]));
            const double area = orient2(a, b, c);
            const double score = std::min({orient2(p, b, c) / area, orient2(a, p, c) / area, orient2(a, b, p) / area});
            if(score > best) {
              best = score;
              points_[i] = root;
            }
          }
      attach(i);
    }
  }

  // Puts point i in the list of its element.
  void attach(Index i)
  {
    next_point_[i] = first_point_[points_[i].element];
    first_point_[points_[i].element] = i;
  }

  // Moves the points of every element bisected since element `new_from` was created (the parents of
  // the newer elements) down to the leaf whose boundary face contains them, following the face
  // through the bisections (a face splits in two or goes whole to one child).
  void descend_points(std::size_t new_from)
  {
    first_point_.resize(mesh_.element_index_end(), none);
    for(Index e = static_cast<Index>(new_from); e < mesh_.element_index_end(); ++e) {
      const Index parent = mesh_.element(e).parent;
      if(parent == none) continue;
      Index i = first_point_[parent];
      first_point_[parent] = none;
      while(i != none) {
        const Index next = next_point_[i];
        descend_point(i);
        attach(i);
        i = next;
      }
    }
  }

  // Takes point i down to the leaf whose boundary face contains it.
  void descend_point(Index i)
  {
    Located& at = points_[i];
    const int f = cube_face_of_point(i);
    const auto p = on_face(f, map_.cube_points()[i]);
    while(!mesh_.is_leaf(at.element)) {
      const auto& el = mesh_.element(at.element);
      const auto face = face_vertices(at.element, at.face);
      const Index v0 = el.vertices[0], v1 = el.vertices[1], c0 = el.first_child;
      const Index m = mesh_.element(c0).vertices[3];
      const bool has0 = std::find(face.begin(), face.end(), v0) != face.end();
      const bool has1 = std::find(face.begin(), face.end(), v1) != face.end();
      std::array<Index, 3> child_face = face;
      Index child;
      if(has0 && has1) {
        Index x = face[0];
        for(Index v : face)
          if(v != v0 && v != v1) x = v;
        const auto pm = on_face(f, mesh_.point(m)), px = on_face(f, mesh_.point(x)), p0 = on_face(f, mesh_.point(v0));
        const bool side0 = orient2(pm, px, p) * orient2(pm, px, p0) >= 0;
        child = side0 ? c0 : c0 + 1;
        child_face = {side0 ? v0 : v1, m, x};
      } else {
        child = has1 ? c0 + 1 : c0;
      }
      const auto& cv = mesh_.element(child).vertices;
      int j = 0;
      while(std::find(child_face.begin(), child_face.end(), cv[j]) != child_face.end()) ++j;
      at = {child, j};
    }
  }

  struct Image
  {
    internal::Vec3 point;
    Index triangle = Cube_surface_map<K>::none; // of the map, containing the cube point: a hint nearby
  };

  // phi at a cube point of face f, by a short walk from the hint.
  Image image(int f, const std::array<double, 3>& c, Index hint) const
  {
    std::array<double, 3> b;
    const Index t = map_.locate(f, c, b, hint);
    const auto& tri = map_.triangles()[t];
    const auto& p = map_.surface_points();
    return {b[0] * p[tri[0]] + b[1] * p[tri[1]] + b[2] * p[tri[2]], t};
  }

  // phi at the vertices of a face, computed once per vertex (from a known neighbour as hint).
  void vertex_images(const std::array<Index, 3>& v, int f, const Image* out[3])
  {
    if(images_.size() < mesh_.vertex_index_end()) {
      images_.resize(mesh_.vertex_index_end());
      edges_to_older_.resize(mesh_.vertex_index_end());
    }
    Index hint = Cube_surface_map<K>::none;
    for(Index x : v)
      if(images_[x].triangle != Cube_surface_map<K>::none) hint = images_[x].triangle;
    for(int k = 0; k < 3; ++k) {
      Image& image_k = images_[v[k]];
      if(image_k.triangle == Cube_surface_map<K>::none) {
        image_k = image(f, mesh_.point(v[k]), hint);
        hint = image_k.triangle;
      }
      out[k] = &image_k;
    }
  }

  // The approximation error of boundary face j of leaf e (on cube face f) at the surface points
  // [first, last) whose cube points lie in it and where its edges cross the surface's edges; as soon
  // as it exceeds `stop_above`, a lower bound above it (the face is bisected anyway): the points
  // first, the crossings (which cost a walk) last.
  double face_error(Index e, int j, int f, const Index* first, const Index* last, double stop_above)
  {
    using namespace internal;
    const auto v = face_vertices(e, j);
    const Image* image_of[3];
    vertex_images(v, f, image_of);
    const Vec3 q[3] = {image_of[0]->point, image_of[1]->point, image_of[2]->point};
    const bool geometric = options_.measure == Surface_error::GEOMETRIC;
    Vec3 normal = cross(q[1] - q[0], q[2] - q[0]);
    const double length = norm(normal);
    if(length > 0) normal = (1. / length) * normal;
    double error = 0;
    // The surface's vertices inside F.
    if(geometric) {
      for(const Index* it = first; it != last; ++it)
        error = std::max(error, distance_to_triangle(map_.surface_points()[*it], q[0], q[1], q[2]));
    } else {
      const std::array<double, 2> a = on_face(f, mesh_.point(v[0])), b = on_face(f, mesh_.point(v[1])),
                                  c = on_face(f, mesh_.point(v[2]));
      const double area = orient2(a, b, c);
      for(const Index* it = first; it != last; ++it) {
        const auto p = on_face(f, map_.cube_points()[*it]);
        const double l0 = orient2(p, b, c) / area, l1 = orient2(a, p, c) / area, l2 = 1. - l0 - l1;
        error = std::max(error, norm(map_.surface_points()[*it] - (l0 * q[0] + l1 * q[1] + l2 * q[2])));
      }
    }
    // The crossings of F's edges with the surface's edges. PARAMETRIC: phi - L_F is largest along the
    // edges there, so that with the vertices inside this is the maximum over F of the piecewise
    // linear |phi - L_F|; along an edge it depends on the edge alone, and is kept for the other face
    // of the edge (by the edge's newer vertex, which the edge's bisection made). GEOMETRIC: where phi
    // bends along F's edges, the points where the surface is farthest from the plane of phi(F).
    for(int k = 0; k < 3 && error <= stop_above; ++k) {
      const Index a = v[k], b = v[(k + 1) % 3];
      if(geometric) {
        if(!(length > 0)) break;
        map_.for_each_crossing(f, mesh_.point(a), mesh_.point(b), image_of[k]->triangle,
                               [&](const Vec3& p, double) { error = std::max(error, std::abs(dot(p - q[k], normal))); });
        continue;
      }
      Edges_to_older& kept = edges_to_older_[std::max(a, b)];
      const Index older = std::min(a, b);
      int slot = 0;
      while(slot < 4 && kept.end[slot] != older && kept.end[slot] != none) ++slot;
      if(slot < 4 && kept.end[slot] == older) {
        error = std::max(error, kept.error[slot]);
        continue;
      }
      double largest = 0;
      map_.for_each_crossing(f, mesh_.point(a), mesh_.point(b), image_of[k]->triangle, [&](const Vec3& p, double s) {
        largest = std::max(largest, norm(p - ((1. - s) * q[k] + s * q[(k + 1) % 3])));
      });
      if(slot < 4) {
        kept.end[slot] = older;
        kept.error[slot] = largest;
      }
      error = std::max(error, largest);
    }
    return error;
  }

  // Measures the boundary faces of the leaves of index >= new_from (the new ones: the others are
  // unchanged) and lists in marked_ those with a face out of tolerance. Returns the count.
  std::size_t evaluate_faces(std::size_t new_from)
  {
    if(error_.size() < mesh_.element_index_end()) error_.resize(mesh_.element_index_end(), 0.f);
    marked_.clear();
    for(Index e = static_cast<Index>(new_from); e < mesh_.element_index_end(); ++e) {
      if(!mesh_.is_leaf(e)) continue;
      for(auto& points : face_points_) points.clear();
      for(Index i = first_point_[e]; i != none; i = next_point_[i]) face_points_[points_[i].face].push_back(i);
      double error = 0;
      // A tetrahedron at the deepest level is not bisected: its error is measured in full, for the report.
      const double stop_above = mesh_.element(e).level < options_.max_level ? options_.tolerance : INFINITY;
      for(int j = 0; j < 4 && error <= stop_above; ++j) {
        const int f = mesh_.boundary_face_id(e, j);
        const auto& points = face_points_[j];
        if(f != 0) error = std::max(error, face_error(e, j, f, points.data(), points.data() + points.size(), stop_above));
      }
      error_[e] = static_cast<float>(error);
      if(error > options_.tolerance && mesh_.element(e).level < options_.max_level) marked_.push_back(e);
    }
    return marked_.size();
  }

  double longest_edge(Index e) const
  {
    const auto& v = mesh_.element(e).vertices;
    double longest = 0;
    for(int i = 0; i < 4; ++i)
      for(int j = i + 1; j < 4; ++j) {
        const auto &a = mesh_.point(v[i]), &b = mesh_.point(v[j]);
        longest = std::max(longest, std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                                              (a[2] - b[2]) * (a[2] - b[2])));
      }
    return longest;
  }

  void refine_interior()
  {
    if(!(options_.max_edge_length < std::numeric_limits<double>::infinity())) return;
    for(;;) {
      std::size_t marked = 0;
      mesh_.for_each_leaf([&](Index e) {
        if(longest_edge(e) > options_.max_edge_length) {
          mesh_.set_mark(e, 1);
          ++marked;
        }
      });
      if(marked == 0) return;
      mesh_.refine_marked();
    }
  }

  // Does leaf e have two boundary faces (which then share an edge on a cube edge)?
  bool is_wedge(Index e) const
  {
    int boundary = 0;
    for(int j = 0; j < 4; ++j) boundary += mesh_.boundary_face_id(e, j) != 0;
    return boundary >= 2;
  }

  // Only new leaves can be new wedges: the scan starts where the last one ended.
  void split_wedges()
  {
    for(;;) {
      marked_.clear();
      for(Index e = wedges_checked_; e < mesh_.element_index_end(); ++e)
        if(mesh_.is_leaf(e) && is_wedge(e)) marked_.push_back(e);
      wedges_checked_ = static_cast<Index>(mesh_.element_index_end());
      if(marked_.empty()) return;
      mesh_.refine(marked_);
    }
  }

  void limit_level_jumps()
  {
    for(;;) {
      std::size_t marked = 0;
      mesh_.for_each_leaf([&](Index e) {
        const int level = mesh_.element(e).level;
        for(Index n : mesh_.element(e).neighbors)
          if(n != none && int(mesh_.element(n).level) - level > options_.max_level_jump) {
            mesh_.set_mark(e, 1);
            ++marked;
            break;
          }
      });
      if(marked == 0) return;
      mesh_.refine_marked();
    }
  }

  // The figures of the final mesh; every leaf's boundary error was measured when it appeared.
  void measure(Surface_refinement_report& report)
  {
    std::vector<char> boundary_vertex(mesh_.vertex_index_end(), 0);
    // The leaves' levels, for the jumps to the neighbours of smaller index (visited before, and read
    // from this small array rather than from their elements, scattered over the whole mesh).
    std::vector<std::uint8_t> level(mesh_.element_index_end());
    mesh_.for_each_leaf([&](Index e) {
      const auto& el = mesh_.element(e);
      level[e] = el.level;
      report.max_level = std::max<int>(report.max_level, el.level);
      for(Index n : el.neighbors)
        if(n < e) report.max_level_jump = std::max(report.max_level_jump, std::abs(int(level[n]) - int(el.level)));
      for(int j = 0; j < 4; ++j) {
        if(el.neighbors[j] != none || mesh_.boundary_face_id_of_element(e, j) == 0) continue;
        ++report.boundary_faces;
        for(Index v : face_vertices(e, j)) boundary_vertex[v] = 1;
        report.max_error = std::max(report.max_error, double(error_[e]));
      }
    });
    report.tetrahedra = mesh_.number_of_leaves();
    report.vertices = mesh_.number_of_vertices();
    report.boundary_vertices = static_cast<std::size_t>(std::count(boundary_vertex.begin(), boundary_vertex.end(), 1));
  }

  Mesh& mesh_;
  const Cube_surface_map<K>& map_;
  const Surface_refinement_options& options_;
  std::vector<Index> incident_triangle_;
  std::vector<Located> points_;
  // The points of each element, as lists: the first per element and the next per point.
  std::vector<Index> first_point_, next_point_;
  std::array<std::vector<Index>, 4> face_points_; // of the element being measured, per local face
  std::vector<Image> images_; // per vertex of the nested mesh, once computed
  // PARAMETRIC: the largest error along the measured boundary edges, per vertex for the edges to
  // vertices of smaller index. A vertex is newer than its neighbours in a mesh without free slots,
  // and then at most four boundary edges were made with it; beyond four, edges are not kept.
  struct Edges_to_older
  {
    std::array<Index, 4> end = {none, none, none, none};
    std::array<double, 4> error;
  };
  std::vector<Edges_to_older> edges_to_older_;
  std::vector<float> error_; // per element, its largest boundary face error when it was a new leaf
  std::vector<Index> marked_;
  Index wedges_checked_ = 0; // the elements below are not wedges, or not leaves
};

} // namespace internal

/// \ingroup PkgMeccano3Stages
/// Refines `mesh` (the meccano's nested mesh in `map`'s coordinates: the unit cube, or a polycube's
/// grid) until the image by `map` of its boundary triangulation approximates the surface within
/// `options.tolerance`, as measured by `options.measure` (see `Surface_error`): for every boundary
/// face F, at every surface vertex whose cube point lies in F and where F's edges cross the surface's
/// edges, so that faces with no vertex inside are judged too.
/// Marking and bisection alternate, level after level; then the interior size and grading limits apply.
/// `mesh` must never have been coarsened (INVALID_PARAMETER otherwise).
template <class K>
Surface_refinement_report refine_to_surface(Nested_tetrahedral_mesh& mesh, const Cube_surface_map<K>& map,
                                            const Surface_refinement_options& options)
{
  Surface_refinement_report report;
  report.status = Error_code::INVALID_PARAMETER;
  if(!(options.tolerance > 0)) {
    report.message = "the tolerance must be positive";
    return report;
  }
  // The refiner tells the new elements and vertices of a round by their indices, which a coarsened
  // mesh would reuse.
  for(std::size_t e = 0; e < mesh.element_index_end(); ++e)
    if(mesh.is_free(static_cast<Nested_tetrahedral_mesh::Index>(e))) {
      report.message = "the mesh has been coarsened (element " + std::to_string(e) +
                       " is a free slot): refine a mesh that has only been refined";
      return report;
    }
  return internal::Surface_refiner<K>(mesh, map, options).run();
}

} // namespace Meccano_3
} // namespace CGAL

#endif // CGAL_MECCANO_3_REFINE_TO_SURFACE_H
