// Copyright (c) 2026 The Meccano_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The partition of a genus-zero surface into six patches with the face structure of a cube: each
// patch a disk, patch i meeting exactly the four patches of the faces adjacent to face i along one
// path each, and eight corners where three patches meet in the cube's cyclic order.

#ifndef CGAL_MECCANO_3_SURFACE_PARTITION_H
#define CGAL_MECCANO_3_SURFACE_PARTITION_H

#include <CGAL/license/Meccano_3.h>

#include <CGAL/Meccano_3/Meccano_result.h>
#include <CGAL/Meccano_3/internal/Triangle_surface.h>
#include <CGAL/Meccano_3/internal/conformal_flow.h>
#include <CGAL/Meccano_3/internal/cube_topology.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <queue>
#include <string>
#include <vector>

namespace CGAL {
namespace Meccano_3 {

/// \ingroup PkgMeccano3Stages
/// A triangulated surface split into six patches, one per cube face. The triangulation is the input's,
/// possibly refined (midpoint subdivision of a coarse input, splits of dividing edges): its geometry is
/// the input surface's.
struct Surface_partition
{
  using Point = std::array<double, 3>;
  std::vector<Point> points;
  std::vector<std::array<std::uint32_t, 3>> triangles; ///< outward oriented
  std::vector<std::uint8_t> patch;                    ///< cube face id 1..6 of each triangle
  std::array<std::uint32_t, 8> corners{};              ///< the vertex at cube corner c = (x | y << 1 | z << 2)
  /// The vertices along each cube edge, from its first corner to its second (edges listed by
  /// `internal::cube_edges()`: along x, then y, then z).
  std::array<std::vector<std::uint32_t>, 12> borders;
};

/// \ingroup PkgMeccano3Stages
/// Options of `partition_surface()`.
struct Partition_options
{
  /// Coarser inputs are subdivided (1 to 4, geometry unchanged) until they have this many triangles.
  std::size_t minimum_triangles = 8000;
  int max_flow_steps = 30;
  double flow_time_step = 0.2;
  /// Rotations of the cube on the flowed sphere tried, best balanced first, before giving up.
  int rotation_candidates = 64;
  /// The cube's axes in the input's frame (the first rotation tried).
  std::array<std::array<double, 3>, 3> axes{{{1., 0., 0.}, {0., 1., 0.}, {0., 0., 1.}}};
  /// The areas of the meccano's faces along each axis, relative to one another (a box's rectangles;
  /// equal for the cube). When they differ, the labelling box on the flowed sphere is stretched along
  /// each axis until the patches' areas on the surface are in these proportions, and the rotations
  /// are ranked by their balance against them.
  std::array<double, 3> face_areas{{1., 1., 1.}};
  /// Rounds of that stretching.
  int area_fitting_rounds = 12;
  /// Whether to label each triangle by the axis its normal is nearest to instead of by the flowed
  /// sphere (for a solid whose faces lie along the axes, as a CAD solid's do: the patches are then its
  /// own faces, the cube's edges its sharp edges). The partition fails when those labels are not
  /// compatible after the repairs.
  bool label_by_normals = false;
};

namespace internal {

// The vertices and triangles of a triangle mesh as the arrays `partition_surface()` takes, the
// vertices in their index order.
template <class TriangleMesh>
void triangle_soup(const TriangleMesh& surface, std::vector<Vec3>& points,
                   std::vector<std::array<std::uint32_t, 3>>& triangles)
{
  points.clear();
  triangles.clear();
  for(auto v : vertices(surface)) points.push_back(to_vec(surface.point(v)));
  for(auto f : faces(surface)) {
    std::array<std::uint32_t, 3> t;
    int i = 0;
    for(auto v : vertices_around_face(halfedge(f, surface), surface)) t[i++] = static_cast<std::uint32_t>(v);
    triangles.push_back(t);
  }
}

// 1-to-4 midpoint subdivision: the same surface with four times the triangles.
inline void subdivide(Triangle_surface& s)
{
  std::vector<std::uint32_t> midpoint(3 * s.triangles.size(), Triangle_surface::none);
  std::vector<std::array<std::uint32_t, 3>> triangles;
  triangles.reserve(4 * s.triangles.size());
  for(std::uint32_t h = 0; h < 3 * s.triangles.size(); ++h) {
    if(midpoint[h] != Triangle_surface::none) continue;
    midpoint[h] = midpoint[s.opposite[h]] = static_cast<std::uint32_t>(s.points.size());
    s.points.push_back(0.5 * (s.points[s.source(h)] + s.points[s.target(h)]));
  }
  for(std::uint32_t f = 0; f < s.triangles.size(); ++f) {
    const auto& t = s.triangles[f];
    const std::uint32_t m0 = midpoint[3 * f], m1 = midpoint[3 * f + 1], m2 = midpoint[3 * f + 2];
    triangles.push_back({t[0], m0, m2});
    triangles.push_back({t[1], m1, m0});
    triangles.push_back({t[2], m2, m1});
    triangles.push_back({m0, m1, m2});
  }
  s.triangles.swap(triangles);
  s.build_adjacency();
}

// The face of the box of half-extents `stretch` along `axes` that the ray of direction d meets.
inline std::uint8_t label_of_direction(const std::array<Vec3, 3>& axes, const Vec3& d,
                                       const std::array<double, 3>& stretch = {1., 1., 1.})
{
  int best = 0;
  double best_value = -1;
  double sign = 1;
  for(int k = 0; k < 3; ++k) {
    const double c = dot(axes[k], d) / stretch[k];
    if(std::abs(c) > best_value) {
      best_value = std::abs(c);
      best = k;
      sign = c;
    }
  }
  return static_cast<std::uint8_t>(face_id(best, sign > 0));
}

// Labels of the edge-connected components of each patch.
inline std::vector<std::uint32_t> patch_components(const Triangle_surface& s, const std::vector<std::uint8_t>& label,
                                                   std::uint32_t& count)
{
  std::vector<std::uint32_t> component(s.triangles.size(), Triangle_surface::none), stack;
  count = 0;
  for(std::uint32_t f = 0; f < s.triangles.size(); ++f) {
    if(component[f] != Triangle_surface::none) continue;
    component[f] = count;
    stack.push_back(f);
    while(!stack.empty()) {
      const std::uint32_t g = stack.back();
      stack.pop_back();
      for(int i = 0; i < 3; ++i) {
        const std::uint32_t n = Triangle_surface::face(s.opposite[3 * g + i]);
        if(component[n] == Triangle_surface::none && label[n] == label[g]) {
          component[n] = count;
          stack.push_back(n);
        }
      }
    }
    ++count;
  }
  return component;
}

// Gives each triangle of label 0 the label of the nearest labelled triangle (Dijkstra over the
// triangles' centroids, from every labelled triangle next to an unlabelled one).
inline void grow_into_unlabelled(const Triangle_surface& s, std::vector<std::uint8_t>& label)
{
  const std::size_t n = s.triangles.size();
  std::vector<Vec3> centroid(n);
  for(std::uint32_t f = 0; f < n; ++f) {
    const auto& t = s.triangles[f];
    centroid[f] = (1. / 3.) * (s.points[t[0]] + s.points[t[1]] + s.points[t[2]]);
  }
  std::vector<double> distance(n, INFINITY);
  using Entry = std::pair<double, std::uint32_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  for(std::uint32_t f = 0; f < n; ++f)
    if(label[f] != 0) {
      distance[f] = 0;
      for(int i = 0; i < 3; ++i)
        if(label[Triangle_surface::face(s.opposite[3 * f + i])] == 0) {
          queue.push({0., f});
          break;
        }
    }
  while(!queue.empty()) {
    const auto [d, f] = queue.top();
    queue.pop();
    if(d > distance[f]) continue;
    for(int i = 0; i < 3; ++i) {
      const std::uint32_t g = Triangle_surface::face(s.opposite[3 * f + i]);
      const double dg = d + norm(centroid[g] - centroid[f]);
      if(dg < distance[g]) {
        distance[g] = dg;
        label[g] = label[f];
        queue.push({dg, g});
      }
    }
  }
}

// How `merge_islands()` moves the pieces of a patch that are not its largest.
enum class Island_merge
{
  ALL_AT_ONCE,    // each to the neighbouring patch it shares most edges with
  SMALLEST_FIRST, // keeping opposite patches apart, a round at a time, the smallest pieces first
  LARGEST_FIRST   // the same, the largest pieces first
};

// The edge-connected pieces of the patches of `labels`: each piece's area and label, and its patch's largest.
struct Patch_pieces
{
  std::uint32_t count = 0;
  std::vector<std::uint32_t> component; // of each triangle
  std::vector<double> area;
  std::vector<std::uint8_t> label;
  std::array<std::uint32_t, 7> largest; // of each label
  Patch_pieces(const Triangle_surface& s, const std::vector<double>& triangle_area, const std::vector<std::uint8_t>& labels)
    : component(patch_components(s, labels, count)), area(count, 0.), label(count, 0)
  {
    for(std::uint32_t f = 0; f < s.triangles.size(); ++f) {
      area[component[f]] += triangle_area[f];
      label[component[f]] = labels[f];
    }
    largest.fill(Triangle_surface::none);
    for(std::uint32_t c = 0; c < count; ++c) {
      std::uint32_t& l = largest[label[c]];
      if(l == Triangle_surface::none || area[c] > area[l]) l = c;
    }
  }
};

// Where each piece but its patch's largest goes (0: it stays; 7: shared out among its neighbours),
// and in `most` its most common neighbouring label.
inline std::vector<std::uint8_t> island_targets(const Triangle_surface& s, const std::vector<std::uint8_t>& label,
                                                const Patch_pieces& pieces, bool keep_opposites_apart,
                                                std::vector<std::uint8_t>& most)
{
  std::vector<std::array<std::uint32_t, 7>> contacts(pieces.count);
  for(auto& c : contacts) c.fill(0);
  for(std::uint32_t h = 0; h < 3 * s.triangles.size(); ++h) {
    const std::uint32_t f = Triangle_surface::face(h), g = Triangle_surface::face(s.opposite[h]);
    if(label[f] != label[g]) ++contacts[pieces.component[f]][label[g]];
  }
  std::vector<std::uint8_t> target(pieces.count, 0);
  most.assign(pieces.count, 0);
  for(std::uint32_t c = 0; c < pieces.count; ++c) {
    if(pieces.largest[pieces.label[c]] == c) continue;
    target[c] = most[c] =
      static_cast<std::uint8_t>(std::max_element(contacts[c].begin() + 1, contacts[c].end()) - contacts[c].begin());
    if(!keep_opposites_apart) continue;
    std::uint32_t best = 0;
    for(std::uint8_t l = 1; l <= 6; ++l) {
      bool apart = contacts[c][l] > best;
      for(std::uint8_t m = 1; m <= 6 && apart; ++m) apart = contacts[c][m] == 0 || m == l || faces_adjacent(l, m);
      if(apart) {
        best = contacts[c][l];
        target[c] = l;
      }
    }
    if(best == 0) target[c] = 7;
  }
  return target;
}

// The targets hold for pieces whose neighbours stay: none next to another moved in the same round,
// the pieces taken by area in `order`.
inline void one_move_per_neighbourhood(const Triangle_surface& s, const Patch_pieces& pieces, Island_merge order,
                                       std::vector<std::uint8_t>& target)
{
  std::vector<std::pair<std::uint32_t, std::uint32_t>> touching;
  for(std::uint32_t h = 0; h < 3 * s.triangles.size(); ++h) {
    const std::uint32_t c = pieces.component[Triangle_surface::face(h)];
    const std::uint32_t d = pieces.component[Triangle_surface::face(s.opposite[h])];
    if(c != d) touching.emplace_back(c, d);
  }
  std::sort(touching.begin(), touching.end());
  touching.erase(std::unique(touching.begin(), touching.end()), touching.end());
  std::vector<std::uint32_t> by_area;
  for(std::uint32_t c = 0; c < pieces.count; ++c)
    if(target[c] != 0) by_area.push_back(c);
  std::stable_sort(by_area.begin(), by_area.end(), [&](std::uint32_t a, std::uint32_t b) {
    return order == Island_merge::SMALLEST_FIRST ? pieces.area[a] < pieces.area[b] : pieces.area[a] > pieces.area[b];
  });
  std::vector<char> blocked(pieces.count, 0);
  for(std::uint32_t c : by_area) {
    if(blocked[c]) {
      target[c] = 0;
      continue;
    }
    auto n = std::lower_bound(touching.begin(), touching.end(), std::make_pair(c, std::uint32_t(0)));
    for(; n != touching.end() && n->first == c; ++n) blocked[n->second] = 1;
  }
}

// The pieces shared out (target 7, their triangles unlabelled) are grown into by their neighbours; a
// piece whose sharing made opposite patches meet (grown into from both sides) joins `most` whole.
inline void share_out_pieces(const Triangle_surface& s, const Patch_pieces& pieces, const std::vector<std::uint8_t>& target,
                             const std::vector<std::uint8_t>& most, std::vector<std::uint8_t>& label)
{
  grow_into_unlabelled(s, label);
  std::vector<char> opposite_met(pieces.count, 0);
  for(std::uint32_t h = 0; h < 3 * s.triangles.size(); ++h) {
    const std::uint32_t f = Triangle_surface::face(h), g = Triangle_surface::face(s.opposite[h]);
    if(target[pieces.component[f]] == 7 && label[f] != label[g] && !faces_adjacent(label[f], label[g]))
      opposite_met[pieces.component[f]] = 1;
  }
  for(std::uint32_t f = 0; f < s.triangles.size(); ++f)
    if(opposite_met[pieces.component[f]]) label[f] = most[pieces.component[f]];
}

// Makes each patch one edge-connected piece: smaller pieces join the neighbouring patch they share
// most edges with. Keeping opposite patches apart, the one among those whose face is adjacent to
// every other neighbour's (joining any other would make opposite patches meet); a piece without one
// is shared out among its neighbours, each of its triangles to the nearest (an annulus around a
// shaft splits into the shaft's quadrants). Returns the number of triangles moved.
inline std::size_t merge_islands(const Triangle_surface& s, const std::vector<double>& area, std::vector<std::uint8_t>& label,
                                 Island_merge order = Island_merge::ALL_AT_ONCE)
{
  const bool keep_opposites_apart = order != Island_merge::ALL_AT_ONCE;
  std::size_t moved = 0;
  for(int iteration = 0; iteration < (keep_opposites_apart ? 256 : 32); ++iteration) {
    const Patch_pieces pieces(s, area, label);
    if(pieces.count <= 6) return moved;
    std::vector<std::uint8_t> most;
    std::vector<std::uint8_t> target = island_targets(s, label, pieces, keep_opposites_apart, most);
    if(keep_opposites_apart) one_move_per_neighbourhood(s, pieces, order, target);
    bool changed = false, shared = false;
    for(std::uint32_t f = 0; f < s.triangles.size(); ++f)
      if(target[pieces.component[f]] != 0) {
        label[f] = target[pieces.component[f]] == 7 ? 0 : target[pieces.component[f]];
        shared = shared || label[f] == 0;
        ++moved;
        changed = true;
      }
    if(shared) share_out_pieces(s, pieces, target, most, label);
    if(!changed) return moved;
  }
  return moved;
}

// A triangle whose neighbours across two of its edges share another label takes it: removes spikes.
inline std::size_t smooth_labels(const Triangle_surface& s, std::vector<std::uint8_t>& label, int passes)
{
  std::size_t moved = 0;
  for(int pass = 0; pass < passes; ++pass) {
    std::vector<std::uint8_t> next = label;
    for(std::uint32_t f = 0; f < s.triangles.size(); ++f) {
      std::uint8_t n[3];
      for(int i = 0; i < 3; ++i) n[i] = label[Triangle_surface::face(s.opposite[3 * f + i])];
      for(int i = 0; i < 3; ++i)
        if(n[i] != label[f] && (n[i] == n[(i + 1) % 3] || n[i] == n[(i + 2) % 3])) {
          next[f] = n[i];
          ++moved;
          break;
        }
    }
    label.swap(next);
  }
  return moved;
}

// The labels of the faces around vertex v, counter-clockwise.
inline void labels_around(const Triangle_surface& s, const std::vector<std::uint8_t>& label, std::uint32_t v,
                          std::vector<std::uint8_t>& out)
{
  out.clear();
  const std::uint32_t start = s.out_halfedge[v];
  std::uint32_t h = start;
  do {
    out.push_back(label[Triangle_surface::face(h)]);
    h = s.next_around_source(h);
  } while(h != start);
}

// The eight corners of a partition, vertices where three patches meet in the cube's order; counts
// them and the vertices that are neither inside a patch, on one border, nor such a corner in `c`.
inline std::array<std::uint32_t, 8> partition_corners(const Triangle_surface& s, const std::vector<std::uint8_t>& label,
                                                      Partition_check& c)
{
  std::array<std::uint32_t, 8> corners;
  corners.fill(Triangle_surface::none);
  std::vector<std::uint8_t> around, changes;
  for(std::uint32_t v = 0; v < s.points.size(); ++v) {
    labels_around(s, label, v, around);
    changes.clear();
    for(std::size_t i = 0; i < around.size(); ++i)
      if(around[i] != around[(i + 1) % around.size()]) changes.push_back(around[(i + 1) % around.size()]);
    std::vector<std::uint8_t> distinct = changes;
    std::sort(distinct.begin(), distinct.end());
    distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
    if(changes.empty() || (changes.size() == 2 && distinct.size() == 2)) continue;
    if(changes.size() != 3 || distinct.size() != 3) {
      ++c.bad_vertices;
      continue;
    }
    ++c.corner_vertices;
    const int corner = corner_of_faces(changes[0], changes[1], changes[2]);
    const std::array<int, 3> expected = corner_faces(corner);
    const int first = int(std::find(expected.begin(), expected.end(), changes[0]) - expected.begin());
    const bool same_order = expected[(first + 1) % 3] == changes[1];
    if(!same_order || corners[corner] != Triangle_surface::none) {
      ++c.bad_vertices;
      continue;
    }
    corners[corner] = v;
  }
  return corners;
}

// The path of border edges between patches f and g from corner vertex `from`, as far as it goes
// (at most `edges` + 1 vertices).
inline std::vector<std::uint32_t> border_path(const Triangle_surface& s, const std::vector<std::uint8_t>& label, int f,
                                              int g, std::uint32_t from, std::uint32_t to, std::size_t edges)
{
  std::vector<std::uint32_t> path{from};
  std::uint32_t previous = Triangle_surface::none;
  while(path.back() != to && path.size() <= edges + 1) {
    const std::uint32_t v = path.back(), start = s.out_halfedge[v];
    std::uint32_t h = start, next = Triangle_surface::none;
    do {
      const std::uint8_t a = label[Triangle_surface::face(h)], b = label[Triangle_surface::face(s.opposite[h])];
      if(((a == f && b == g) || (a == g && b == f)) && s.target(h) != previous) next = s.target(h);
      h = s.next_around_source(h);
    } while(h != start && next == Triangle_surface::none);
    if(next == Triangle_surface::none) break;
    previous = v;
    path.push_back(next);
  }
  return path;
}

// Checks every condition of a cube-compatible partition of the closed surface `s` labelled by
// `label` (a cube face id per triangle); when compatible, fills the corners and borders of `out`.
inline Partition_check check_partition(const Triangle_surface& s, const std::vector<std::uint8_t>& label,
                                       Surface_partition* out = nullptr)
{
  Partition_check c;
  for(std::uint8_t l : label) ++c.patch_triangles[l - 1];
  std::uint32_t count = 0;
  const std::vector<std::uint32_t> component = patch_components(s, label, count);
  std::vector<char> seen(count, 0);
  for(std::uint32_t f = 0; f < s.triangles.size(); ++f)
    if(!seen[component[f]]) {
      seen[component[f]] = 1;
      ++c.patch_components[label[f] - 1];
    }
  for(int i = 0; i < 6; ++i)
    if(c.patch_components[i] != 1) {
      c.problem = "patch " + std::to_string(i + 1) + " has " + std::to_string(c.patch_components[i]) +
                  " connected pieces";
      return c;
    }

  // Edges between opposite patches, and the number of edges between each pair of patches.
  std::array<std::array<std::size_t, 7>, 7> edges_between{};
  for(std::uint32_t h = 0; h < 3 * s.triangles.size(); ++h) {
    const std::uint8_t a = label[Triangle_surface::face(h)], b = label[Triangle_surface::face(s.opposite[h])];
    if(a < b) {
      ++edges_between[a][b];
      if(!faces_adjacent(a, b)) ++c.opposite_contacts;
    }
  }
  if(c.opposite_contacts > 0) {
    c.problem = std::to_string(c.opposite_contacts) + " edges between patches of opposite faces";
    return c;
  }

  const std::array<std::uint32_t, 8> corners = partition_corners(s, label, c);
  if(c.bad_vertices > 0 || c.corner_vertices != 8) {
    c.problem = std::to_string(c.corner_vertices) + " vertices where three patches meet (8 are needed), " +
                std::to_string(c.bad_vertices) + " vertices where four or more meet, a patch is pinched, or the "
                "cube's order is broken";
    return c;
  }

  // Each cube edge is one path of border edges between its two corners.
  std::array<std::vector<std::uint32_t>, 12> borders;
  const auto& cube = cube_edges();
  for(int k = 0; k < 12; ++k) {
    const int f = cube[k].face[0], g = cube[k].face[1];
    const std::size_t expected = edges_between[std::min(f, g)][std::max(f, g)];
    const std::uint32_t to = corners[cube[k].corner[1]];
    borders[k] = border_path(s, label, f, g, corners[cube[k].corner[0]], to, expected);
    if(expected == 0 || borders[k].back() != to || borders[k].size() != expected + 1) {
      c.problem = "the border between patches " + std::to_string(f) + " and " + std::to_string(g) +
                  " is not one path between their two corners";
      return c;
    }
  }
  c.compatible = true;
  if(out) {
    out->corners = corners;
    out->borders = borders;
  }
  return c;
}

// The length of a border path and, between paths of equal length, how far its vertices stray from
// the chord c0 c1, both counted in `quantum`s: integers, so that the paths of a symmetric solid that
// are equally short tie exactly whatever the rounding of its units, and the tie goes to the path
// that hugs the chord (on a flat, regularly triangulated patch, the staircase along the cube edge's
// line rather than one around a corner of the grid), then to the smaller vertex.
struct Border_path_cost
{
  std::int64_t length = INT64_MAX, deviation = INT64_MAX;
  bool operator<(const Border_path_cost& o) const
  {
    return length != o.length ? length < o.length : deviation < o.deviation;
  }
};

// The quanta of `Border_path_cost`: powers of two (exact in any units) about 2^-30 of the longest edge
// for the lengths and of the surface's extent for the deviations, so that a path's sums, over at
// most 2^32 vertices, stay below 2^62.
struct Border_quanta
{
  double length = 1, deviation = 1;
  explicit Border_quanta(const Triangle_surface& s)
  {
    double longest = 0;
    for(std::uint32_t h = 0; h < 3 * s.triangles.size(); ++h)
      longest = std::max(longest, norm(s.points[s.target(h)] - s.points[s.source(h)]));
    Vec3 low = s.points.front(), high = low;
    for(const Vec3& p : s.points)
      for(int k = 0; k < 3; ++k) {
        low[k] = std::min(low[k], p[k]);
        high[k] = std::max(high[k], p[k]);
      }
    const double extent = norm(high - low);
    int exponent = 0;
    std::frexp(longest, &exponent);
    length = std::ldexp(1., exponent - 30);
    std::frexp(extent, &exponent);
    deviation = std::ldexp(1., exponent - 30);
  }
};

// The shortest edge path from vertex c0 to c1 through the `inside` vertices, along edges of two
// triangles of the region (by `Border_path_cost`): `from[v]` is the halfedge that reaches v (none if
// unreached).
template <class InRegion>
void shortest_path_in_region(const Triangle_surface& s, const InRegion& in_region, const std::vector<char>& inside,
                             std::uint32_t c0, std::uint32_t c1, const Border_quanta& quantum,
                             std::vector<Border_path_cost>& cost, std::vector<std::uint32_t>& from)
{
  std::fill(cost.begin(), cost.end(), Border_path_cost{});
  std::fill(from.begin(), from.end(), Triangle_surface::none);
  const Vec3 a = s.points[c0], chord = s.points[c1] - a;
  const double chord2 = dot(chord, chord);
  auto deviation = [&](std::uint32_t w) {
    const Vec3 d = s.points[w] - a;
    const double t = chord2 > 0 ? std::clamp(dot(d, chord) / chord2, 0., 1.) : 0.;
    return std::int64_t(std::llround(norm(d - t * chord) / quantum.deviation));
  };
  using Entry = std::pair<Border_path_cost, std::uint32_t>;
  auto later = [](const Entry& x, const Entry& y) { return y.first < x.first || (!(x.first < y.first) && x.second > y.second); };
  std::priority_queue<Entry, std::vector<Entry>, decltype(later)> queue(later);
  cost[c0] = {0, 0};
  queue.push({cost[c0], c0});
  while(!queue.empty()) {
    const auto [d, u] = queue.top();
    queue.pop();
    if(cost[u] < d || u == c1) continue;
    const std::uint32_t start = s.out_halfedge[u];
    std::uint32_t h = start;
    do {
      const std::uint32_t w = s.target(h);
      if((inside[w] || w == c1) && in_region(Triangle_surface::face(h)) &&
         in_region(Triangle_surface::face(s.opposite[h]))) {
        const Border_path_cost dw{d.length + std::llround(norm(s.points[w] - s.points[u]) / quantum.length),
                                  d.deviation + deviation(w)};
        if(dw < cost[w]) {
          cost[w] = dw;
          from[w] = h;
          queue.push({dw, w});
        }
      }
      h = s.next_around_source(h);
    } while(h != start);
  }
}

// Floods f's side (`side[t] = f`) of the region of patches f and g from its triangles along f's
// other borders, without crossing the `cut` halfedges; false if it reaches g's other borders (the
// cut does not separate the sides).
template <class InRegion>
bool flood_side(const Triangle_surface& s, const std::vector<std::uint8_t>& label, const InRegion& in_region,
                const std::vector<char>& cut, std::uint8_t f, std::uint8_t g, std::vector<std::uint8_t>& side)
{
  std::fill(side.begin(), side.end(), 0);
  std::vector<std::uint32_t> stack;
  for(std::uint32_t h = 0; h < cut.size(); ++h) {
    const std::uint32_t t = Triangle_surface::face(h);
    if(label[t] == f && !in_region(Triangle_surface::face(s.opposite[h])) && !side[t]) {
      side[t] = f;
      stack.push_back(t);
    }
  }
  bool crossed = false;
  while(!stack.empty() && !crossed) {
    const std::uint32_t t = stack.back();
    stack.pop_back();
    for(int i = 0; i < 3; ++i) {
      const std::uint32_t h = 3 * t + i, n = Triangle_surface::face(s.opposite[h]);
      if(cut[h] || side[n] || !in_region(n)) continue;
      for(int j = 0; j < 3; ++j)
        if(label[n] == g && !in_region(Triangle_surface::face(s.opposite[3 * n + j]))) crossed = true;
      side[n] = f;
      stack.push_back(n);
    }
  }
  return !crossed;
}

// Re-routes each border as the shortest edge path between its two corners through the inside of
// the union of its two patches, then gives each side of it to the patch whose other borders it
// touches: the projected cube edges zigzag over the triangles, and a border that turns back on
// itself folds the tetrahedra along that cube edge. Returns the number of triangles moved.
inline std::size_t straighten_borders(const Triangle_surface& s, std::vector<std::uint8_t>& label,
                                      const std::array<std::vector<std::uint32_t>, 12>& borders)
{
  const auto& cube = cube_edges();
  std::size_t moved = 0;
  const Border_quanta quantum(s);
  std::vector<Border_path_cost> cost(s.points.size());
  std::vector<std::uint32_t> from(s.points.size());
  std::vector<char> inside(s.points.size()), cut(3 * s.triangles.size());
  std::vector<std::uint8_t> side(s.triangles.size());
  for(int k = 0; k < 12; ++k) {
    const std::uint8_t f = static_cast<std::uint8_t>(cube[k].face[0]), g = static_cast<std::uint8_t>(cube[k].face[1]);
    const std::uint32_t c0 = borders[k].front(), c1 = borders[k].back();
    auto in_region = [&](std::uint32_t face) { return label[face] == f || label[face] == g; };
    for(std::uint32_t v = 0; v < s.points.size(); ++v) {
      bool all = true;
      const std::uint32_t start = s.out_halfedge[v];
      std::uint32_t h = start;
      do {
        all = all && in_region(Triangle_surface::face(h));
        h = s.next_around_source(h);
      } while(h != start && all);
      inside[v] = all;
    }
    shortest_path_in_region(s, in_region, inside, c0, c1, quantum, cost, from);
    if(from[c1] == Triangle_surface::none) continue;
    std::fill(cut.begin(), cut.end(), 0);
    for(std::uint32_t v = c1; v != c0; v = s.source(from[v])) cut[from[v]] = cut[s.opposite[from[v]]] = 1;
    if(!flood_side(s, label, in_region, cut, f, g, side)) continue;
    for(std::uint32_t t = 0; t < s.triangles.size(); ++t) {
      if(!in_region(t)) continue;
      const std::uint8_t l = side[t] ? f : g;
      if(l != label[t]) {
        label[t] = l;
        ++moved;
      }
    }
  }
  return moved;
}

// The area of each patch of `label`.
inline std::array<double, 6> patch_areas(const std::vector<double>& area, const std::vector<std::uint8_t>& label)
{
  std::array<double, 6> a{};
  for(std::uint32_t f = 0; f < label.size(); ++f) a[label[f] - 1] += area[f];
  return a;
}

// The smallest over the largest patch area, each relative to its face's area in `face_areas`.
inline double patch_balance(const std::vector<double>& area, const std::vector<std::uint8_t>& label,
                            const std::array<double, 3>& face_areas)
{
  std::array<double, 6> a = patch_areas(area, label);
  for(int i = 0; i < 6; ++i) a[i] /= face_areas[face_axis(i + 1)];
  return *std::min_element(a.begin(), a.end()) / *std::max_element(a.begin(), a.end());
}

// Rotations of the cube: `axes`, then `count` - 1 turns of them about directions spread over the
// sphere (a golden-angle spiral), by 15, 45 or 75 degrees.
inline std::vector<std::array<Vec3, 3>> cube_rotations(const std::array<Vec3, 3>& axes, int count)
{
  std::vector<std::array<Vec3, 3>> rotations{axes};
  const double golden = 3.14159265358979323846 * (3. - std::sqrt(5.));
  for(int i = 1; i < count; ++i) {
    const double z = 1. - 2. * (i + 0.5) / count, r = std::sqrt(1. - z * z);
    const Vec3 k{r * std::cos(golden * i), r * std::sin(golden * i), z};
    const double angle = (15. + 30. * (i % 3)) * 3.14159265358979323846 / 180.;
    std::array<Vec3, 3> turned;
    for(int a = 0; a < 3; ++a) { // Rodrigues' rotation of each axis about k
      const Vec3& v = axes[a];
      turned[a] = std::cos(angle) * v + std::sin(angle) * cross(k, v) + ((1 - std::cos(angle)) * dot(k, v)) * k;
    }
    rotations.push_back(turned);
  }
  return rotations;
}

// The label of each triangle from its `direction` (of its centroid on the flowed sphere).
inline std::vector<std::uint8_t> labels_of_directions(const std::array<Vec3, 3>& axes, const std::vector<Vec3>& direction,
                                                      const std::array<double, 3>& stretch)
{
  std::vector<std::uint8_t> label(direction.size());
  for(std::uint32_t f = 0; f < direction.size(); ++f) label[f] = label_of_direction(axes, direction[f], stretch);
  return label;
}

// For a box: the labelling box stretched along the axes whose faces are too small on the surface,
// so that the patches' areas approach the faces' `options.face_areas`.
inline void fit_face_areas(const std::vector<double>& area, const std::vector<Vec3>& direction,
                           const Partition_options& options, std::array<double, 3>& stretch)
{
  const auto& target = options.face_areas;
  if(target[0] == target[1] && target[1] == target[2]) return;
  for(int round = 0; round < options.area_fitting_rounds; ++round) {
    const std::array<double, 6> a = patch_areas(area, labels_of_directions(options.axes, direction, stretch));
    const double total = std::accumulate(a.begin(), a.end(), 0.), target_total = target[0] + target[1] + target[2];
    for(int k = 0; k < 3; ++k) {
      const double share = (a[2 * k] + a[2 * k + 1]) / total, wanted = target[k] / target_total;
      // A face too small on the surface gets a wider cone of directions: its half-extent shrinks.
      stretch[k] *= std::clamp(std::sqrt(std::max(share, 1e-6) / wanted), 0.5, 2.);
    }
    const double mean = std::cbrt(stretch[0] * stretch[1] * stretch[2]);
    for(double& x : stretch) x /= mean;
  }
}

// Whether the labels `label` make a compatible partition after the repairs (its borders and
// corners in `out`). The flowed sphere's borders zigzag: straighter ones are kept when the
// partition stays compatible (the borders of the normals' labels are the solid's own edges).
inline bool repaired_and_compatible(const Triangle_surface& s, const std::vector<double>& area, Island_merge order,
                                    std::vector<std::uint8_t>& label, Surface_partition& out, Partition_report& report)
{
  report.relabelled_triangles = smooth_labels(s, label, 2);
  report.relabelled_triangles += merge_islands(s, area, label, order);
  report.check = check_partition(s, label, &out);
  if(!report.check.compatible || order != Island_merge::ALL_AT_ONCE) return report.check.compatible;
  std::vector<std::uint8_t> straight = label;
  const std::size_t straightened = straighten_borders(s, straight, out.borders);
  Surface_partition attempt;
  const Partition_check check = check_partition(s, straight, &attempt);
  if(check.compatible) {
    label.swap(straight);
    out.borders = attempt.borders;
    out.corners = attempt.corners;
    report.check = check;
    report.relabelled_triangles += straightened;
  }
  return true;
}

// The labels by the cube's central projection of the surface flowed to a sphere: the rotations of
// the cube tried from the best balanced until one is compatible after the repairs.
inline void label_by_flowed_sphere(const Triangle_surface& s, const std::vector<double>& area,
                                   const Partition_options& options, std::vector<std::uint8_t>& label,
                                   Surface_partition& out, Partition_report& report)
{
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  const Conformal_flow flow = conformal_flow_to_sphere(s, options.max_flow_steps, options.flow_time_step);
  report.flow_steps = flow.steps;
  report.star_shaped = flow.star_shaped;
  report.roundness = flow.roundness;
  const auto t1 = Clock::now();
  report.seconds_flow = std::chrono::duration<double>(t1 - t0).count();

  std::vector<Vec3> direction(s.triangles.size());
  for(std::uint32_t f = 0; f < s.triangles.size(); ++f) {
    const auto& t = s.triangles[f];
    direction[f] = flow.positions[t[0]] + flow.positions[t[1]] + flow.positions[t[2]];
  }
  const std::vector<std::array<Vec3, 3>> rotations = cube_rotations(options.axes, options.rotation_candidates);
  fit_face_areas(area, direction, options, report.stretch);
  std::vector<std::pair<double, int>> order;
  for(int i = 0; i < int(rotations.size()); ++i)
    order.emplace_back(-patch_balance(area, labels_of_directions(rotations[i], direction, report.stretch), options.face_areas), i);
  std::stable_sort(order.begin(), order.end());
  for(const auto& candidate : order) {
    ++report.rotations_tried;
    label = labels_of_directions(rotations[candidate.second], direction, report.stretch);
    if(repaired_and_compatible(s, area, Island_merge::ALL_AT_ONCE, label, out, report)) break;
  }
  report.seconds_labels = std::chrono::duration<double>(Clock::now() - t1).count();
}

} // namespace internal

/// \ingroup PkgMeccano3Stages
/// Splits the closed genus-zero triangle surface (`points`, outward `triangles`) into six patches
/// compatible with the cube. The surface is flowed to a sphere by conformalized mean curvature flow;
/// the cube, centred on the sphere, labels each triangle by central projection; rotations of the cube
/// are tried from the best balanced (areas of the patches on the input) until one gives a compatible
/// partition after the repairs (label smoothing, merging of islands). Dividing edges are then split.
template <class PointRange, class TriangleRange>
Partition_report partition_surface(const PointRange& points, const TriangleRange& triangles, Surface_partition& out,
                                   const Partition_options& options = Partition_options())
{
  using namespace internal;
  Partition_report report;
  Triangle_surface s;
  for(const auto& p : points) s.points.push_back({double(p[0]), double(p[1]), double(p[2])});
  for(const auto& t : triangles)
    s.triangles.push_back({std::uint32_t(t[0]), std::uint32_t(t[1]), std::uint32_t(t[2])});
  report.input_triangles = s.triangles.size();
  if(!s.build_adjacency()) {
    report.status = Error_code::PARTITION_FAILED;
    report.message = "the surface is not a closed oriented manifold";
    return report;
  }
  while(s.triangles.size() < options.minimum_triangles) {
    subdivide(s);
    ++report.subdivisions;
  }

  std::vector<double> area(s.triangles.size());
  for(std::uint32_t f = 0; f < s.triangles.size(); ++f) area[f] = s.area(f);
  std::vector<std::uint8_t> label;
  if(options.label_by_normals) {
    // Which pieces move first changes which patches meet: both orders are tried.
    report.by_normals = true;
    for(Island_merge order : {Island_merge::SMALLEST_FIRST, Island_merge::LARGEST_FIRST}) {
      label.resize(s.triangles.size());
      for(std::uint32_t f = 0; f < s.triangles.size(); ++f) label[f] = label_of_direction(options.axes, s.normal(f));
      if(repaired_and_compatible(s, area, order, label, out, report)) break;
    }
  } else {
    label_by_flowed_sphere(s, area, options, label, out, report);
  }
  if(!report.check.compatible) {
    report.status = Error_code::PARTITION_FAILED;
    report.message = report.by_normals ? "the labels of the triangles' normals are not compatible with the cube after the "
                                         "repairs: " + report.check.problem
                                       : "no compatible partition after " + std::to_string(report.rotations_tried) +
                                           " rotations of the cube; the last one failed because " + report.check.problem;
    return report;
  }

  report.split_edges = split_dividing_edges(s, label, out.borders, [](const std::vector<std::uint32_t>& path) -> const auto& { return path; });
  if(report.split_edges > 0) report.check = check_partition(s, label, &out);
  area.resize(s.triangles.size());
  for(std::uint32_t f = 0; f < s.triangles.size(); ++f) area[f] = s.area(f);
  report.balance = patch_balance(area, label, options.face_areas);
  report.triangles = s.triangles.size();
  out.points = s.points;
  out.triangles = s.triangles;
  out.patch = label;
  report.message = "six patches compatible with the cube";
  return report;
}

} // namespace Meccano_3
} // namespace CGAL

#endif // CGAL_MECCANO_3_SURFACE_PARTITION_H
