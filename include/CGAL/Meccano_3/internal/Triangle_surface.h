// Copyright (c) 2026 The Meccano_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MECCANO_3_INTERNAL_TRIANGLE_SURFACE_H
#define CGAL_MECCANO_3_INTERNAL_TRIANGLE_SURFACE_H

#include <CGAL/Meccano_3/internal/vec3.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

namespace CGAL {
namespace Meccano_3 {
namespace internal {

// A closed triangulated surface in flat arrays with halfedge adjacency: halfedge 3f+i goes from
// corner i to corner i+1 of triangle f.
struct Triangle_surface
{
  static constexpr std::uint32_t none = UINT32_MAX;
  std::vector<Vec3> points;
  std::vector<std::array<std::uint32_t, 3>> triangles;
  std::vector<std::uint32_t> opposite;     // per halfedge
  std::vector<std::uint32_t> out_halfedge; // per vertex, one halfedge leaving it

  static std::uint32_t face(std::uint32_t h) { return h / 3; }
  static std::uint32_t next(std::uint32_t h) { return h - h % 3 + (h % 3 + 1) % 3; }
  static std::uint32_t prev(std::uint32_t h) { return h - h % 3 + (h % 3 + 2) % 3; }
  std::uint32_t source(std::uint32_t h) const { return triangles[h / 3][h % 3]; }
  std::uint32_t target(std::uint32_t h) const { return triangles[h / 3][(h % 3 + 1) % 3]; }
  // The next halfedge leaving the same vertex, counter-clockwise around it (outward orientation).
  std::uint32_t next_around_source(std::uint32_t h) const { return opposite[prev(h)]; }

  // Returns false unless every edge has exactly two opposite halfedges (a closed oriented manifold).
  bool build_adjacency()
  {
    const std::size_t H = 3 * triangles.size();
    std::vector<std::uint64_t> keys(H);
    std::vector<std::uint32_t> order(H);
    for(std::uint32_t h = 0; h < H; ++h) {
      const std::uint64_t a = source(h), b = target(h);
      keys[h] = (std::min(a, b) << 32) | std::max(a, b);
      order[h] = h;
    }
    std::sort(order.begin(), order.end(), [&](std::uint32_t x, std::uint32_t y) {
      return keys[x] != keys[y] ? keys[x] < keys[y] : x < y;
    });
    opposite.assign(H, none);
    for(std::size_t i = 0; i < H;) {
      std::size_t j = i;
      while(j < H && keys[order[j]] == keys[order[i]]) ++j;
      if(j - i != 2 || source(order[i]) != target(order[i + 1])) return false;
      opposite[order[i]] = order[i + 1];
      opposite[order[i + 1]] = order[i];
      i = j;
    }
    out_halfedge.assign(points.size(), none);
    for(std::uint32_t h = 0; h < H; ++h)
      if(out_halfedge[source(h)] == none) out_halfedge[source(h)] = h;
    return true;
  }

  Vec3 normal(std::uint32_t f) const // twice the area, outward
  {
    const auto& t = triangles[f];
    return cross(points[t[1]] - points[t[0]], points[t[2]] - points[t[0]]);
  }
  double area(std::uint32_t f) const { return 0.5 * norm(normal(f)); }
};

// Splits every interior edge of a chart (its two triangles of one label) whose two ends lie on one
// border path (`path_of(b)` for each `b` of `borders`): the map would lay such an edge on a side of
// the chart's square and flatten its triangles. New vertices at the midpoints, on no border. Returns
// the count.
template <class Label, class Borders, class PathOf>
std::size_t split_dividing_edges(Triangle_surface& s, std::vector<Label>& label, const Borders& borders, PathOf path_of)
{
  // The borders through each vertex, sorted: `on[first[v]] .. on[first[v + 1]]`.
  std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
  std::uint32_t id = 0;
  for(const auto& b : borders) {
    for(std::uint32_t v : path_of(b)) pairs.push_back({v, id});
    ++id;
  }
  std::sort(pairs.begin(), pairs.end());
  std::vector<std::uint32_t> first(s.points.size() + 1, 0), on;
  for(const auto& [v, b] : pairs) {
    ++first[v + 1];
    on.push_back(b);
  }
  for(std::size_t v = 0; v < s.points.size(); ++v) first[v + 1] += first[v];
  const std::size_t old_points = s.points.size();
  auto share_a_border = [&](std::uint32_t u, std::uint32_t w) {
    if(u >= old_points || w >= old_points) return false;
    for(std::uint32_t i = first[u]; i < first[u + 1]; ++i)
      if(std::binary_search(on.begin() + first[w], on.begin() + first[w + 1], on[i])) return true;
    return false;
  };
  std::size_t split = 0;
  for(bool more = true; more;) {
    // A round splits dividing edges that share no triangle, then rebuilds the adjacency.
    more = false;
    std::vector<char> touched(s.triangles.size(), 0);
    const std::size_t halfedges = 3 * s.triangles.size();
    for(std::uint32_t h = 0; h < halfedges; ++h) {
      const std::uint32_t o = s.opposite[h];
      const std::uint32_t f = Triangle_surface::face(h), g = Triangle_surface::face(o);
      if(h > o || label[f] != label[g]) continue;
      const std::uint32_t u = s.source(h), w = s.target(h);
      if(!share_a_border(u, w)) continue;
      if(touched[f] || touched[g]) {
        more = true;
        continue;
      }
      touched[f] = touched[g] = 1;
      const std::uint32_t x = s.target(Triangle_surface::next(h)), y = s.target(Triangle_surface::next(o));
      const std::uint32_t m = static_cast<std::uint32_t>(s.points.size());
      s.points.push_back(0.5 * (s.points[u] + s.points[w]));
      s.triangles[f] = {u, m, x};
      s.triangles[g] = {w, m, y};
      s.triangles.push_back({m, w, x});
      s.triangles.push_back({m, u, y});
      const Label l = label[f];
      label.push_back(l);
      label.push_back(l);
      ++split;
    }
    s.build_adjacency();
  }
  return split;
}

} // namespace internal
} // namespace Meccano_3
} // namespace CGAL

#endif
