// Copyright (c) 2026 The Meccano_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MECCANO_3_INTERNAL_TRIANGLE_SURFACE_H
#define CGAL_MECCANO_3_INTERNAL_TRIANGLE_SURFACE_H

#include <CGAL/Meccano_3/internal/vec3.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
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

} // namespace internal
} // namespace Meccano_3
} // namespace CGAL

#endif
