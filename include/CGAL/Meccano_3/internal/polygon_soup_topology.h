// Copyright (c) 2026 The Meccano_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MECCANO_3_INTERNAL_POLYGON_SOUP_TOPOLOGY_H
#define CGAL_MECCANO_3_INTERNAL_POLYGON_SOUP_TOPOLOGY_H

#include <CGAL/Meccano_3/internal/Disjoint_sets.h>

#include <algorithm>
#include <cstdint>
#include <vector>

namespace CGAL {
namespace Meccano_3 {
namespace internal {

struct Polygon_soup_topology
{
  std::size_t edges = 0;
  std::size_t border_edges = 0;          // edges of one polygon
  std::size_t non_manifold_edges = 0;    // edges of more than two polygons
  std::size_t non_manifold_vertices = 0; // vertices whose polygons form more than one fan
  std::size_t components = 0;            // connected through edges, over the points polygons use
};

// Edge and vertex manifoldness and connected components measured on the soup itself, so that
// inputs no halfedge mesh can hold are measured too.
template <class PolygonRange>
Polygon_soup_topology polygon_soup_topology(std::size_t n_points, const PolygonRange& polygons)
{
  struct Edge_use { std::uint32_t a, b, corner_a, corner_b; };
  std::vector<Edge_use> uses;
  std::vector<std::uint32_t> corner_vertex;
  for(const auto& polygon : polygons) {
    const std::uint32_t first_corner = static_cast<std::uint32_t>(corner_vertex.size());
    const std::size_t n = polygon.size();
    for(std::size_t i = 0; i < n; ++i) {
      const std::uint32_t u = static_cast<std::uint32_t>(polygon[i]);
      const std::uint32_t v = static_cast<std::uint32_t>(polygon[(i + 1) % n]);
      const std::uint32_t cu = first_corner + static_cast<std::uint32_t>(i);
      const std::uint32_t cv = first_corner + static_cast<std::uint32_t>((i + 1) % n);
      if(u < v) uses.push_back({u, v, cu, cv});
      else uses.push_back({v, u, cv, cu});
    }
    for(const auto& v : polygon) corner_vertex.push_back(static_cast<std::uint32_t>(v));
  }
  std::sort(uses.begin(), uses.end(), [](const Edge_use& x, const Edge_use& y) {
    return x.a != y.a ? x.a < y.a : (x.b != y.b ? x.b < y.b : x.corner_a < y.corner_a);
  });

  Polygon_soup_topology result;
  Disjoint_sets fans(corner_vertex.size()), parts(n_points);
  for(std::size_t i = 0; i < uses.size();) {
    std::size_t j = i;
    while(j < uses.size() && uses[j].a == uses[i].a && uses[j].b == uses[i].b) ++j;
    ++result.edges;
    parts.unite(uses[i].a, uses[i].b);
    if(j - i == 1) ++result.border_edges;
    else if(j - i > 2) ++result.non_manifold_edges;
    else {
      // The two corners at each end of a manifold edge belong to the same fan.
      fans.unite(uses[i].corner_a, uses[i + 1].corner_a);
      fans.unite(uses[i].corner_b, uses[i + 1].corner_b);
    }
    i = j;
  }

  std::vector<std::uint32_t> fan_of_vertex(n_points, UINT32_MAX);
  std::vector<char> non_manifold(n_points, 0);
  for(std::uint32_t c = 0; c < corner_vertex.size(); ++c) {
    const std::uint32_t v = corner_vertex[c], root = fans.find(c);
    if(fan_of_vertex[v] == UINT32_MAX) fan_of_vertex[v] = root;
    else if(fan_of_vertex[v] != root) non_manifold[v] = 1;
  }
  result.non_manifold_vertices =
    static_cast<std::size_t>(std::count(non_manifold.begin(), non_manifold.end(), 1));
  for(std::uint32_t v = 0; v < n_points; ++v)
    if(fan_of_vertex[v] != UINT32_MAX && parts.find(v) == v) ++result.components;
  return result;
}

} // namespace internal
} // namespace Meccano_3
} // namespace CGAL

#endif
