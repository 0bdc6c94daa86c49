// Copyright (c) 2026 The Meccano_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MECCANO_3_INTERNAL_POLYGON_SOUP_TOPOLOGY_H
#define CGAL_MECCANO_3_INTERNAL_POLYGON_SOUP_TOPOLOGY_H

#include <CGAL/Meccano_3/internal/Disjoint_sets.h>

#include <algorithm>
#include <cstdint>
#include <utility>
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

// A use of the edge {a < b} by a polygon: its corners at a and at b (the polygons' corners numbered
// in order), and whether the polygon runs from a to b.
struct Polygon_edge_use
{
  std::uint32_t a, b, corner_a, corner_b, polygon;
  bool forward;
};

// Every edge use of the soup, sorted by edge, then corner.
template <class PolygonRange>
std::vector<Polygon_edge_use> sorted_edge_uses(const PolygonRange& polygons)
{
  std::vector<Polygon_edge_use> uses;
  std::uint32_t first_corner = 0;
  for(std::uint32_t p = 0; p < polygons.size(); ++p) {
    const auto& polygon = polygons[p];
    const std::size_t n = polygon.size();
    for(std::size_t i = 0; i < n; ++i) {
      const std::uint32_t u = static_cast<std::uint32_t>(polygon[i]);
      const std::uint32_t v = static_cast<std::uint32_t>(polygon[(i + 1) % n]);
      const std::uint32_t cu = first_corner + static_cast<std::uint32_t>(i);
      const std::uint32_t cv = first_corner + static_cast<std::uint32_t>((i + 1) % n);
      if(u < v) uses.push_back({u, v, cu, cv, p, true});
      else uses.push_back({v, u, cv, cu, p, false});
    }
    first_corner += static_cast<std::uint32_t>(n);
  }
  std::sort(uses.begin(), uses.end(), [](const Polygon_edge_use& x, const Polygon_edge_use& y) {
    return x.a != y.a ? x.a < y.a : (x.b != y.b ? x.b < y.b : x.corner_a < y.corner_a);
  });
  return uses;
}

// Edge and vertex manifoldness and connected components measured on the soup itself, so that
// inputs no halfedge mesh can hold are measured too; `uses` are the polygons' sorted edge uses.
template <class PolygonRange>
Polygon_soup_topology polygon_soup_topology(std::size_t n_points, const PolygonRange& polygons,
                                            const std::vector<Polygon_edge_use>& uses)
{
  std::vector<std::uint32_t> corner_vertex; // in the corners' order of sorted_edge_uses()
  for(const auto& polygon : polygons)
    for(const auto& v : polygon) corner_vertex.push_back(static_cast<std::uint32_t>(v));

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

template <class PolygonRange>
Polygon_soup_topology polygon_soup_topology(std::size_t n_points, const PolygonRange& polygons)
{
  return polygon_soup_topology(n_points, polygons, sorted_edge_uses(polygons));
}

// Orients the polygons of a soup whose edges and vertices are manifold consistently, each connected
// part as its first polygon is (a polygon turned keeps its first vertex): a walk across the edges.
// Returns false when a part is not orientable. Much faster than PMP::orient_polygon_soup(), which
// also splits non-manifold vertices, refused here before. `uses` are the polygons' sorted edge uses.
template <class PolygonRange>
bool orient_manifold_polygon_soup(PolygonRange& polygons, const std::vector<Polygon_edge_use>& uses)
{
  // The polygons across each edge of a polygon, and whether the two run the same way along it.
  std::vector<std::size_t> begin(polygons.size() + 1, 0);
  for(std::size_t i = 0; i + 1 < uses.size(); ++i)
    if(uses[i].a == uses[i + 1].a && uses[i].b == uses[i + 1].b) {
      ++begin[uses[i].polygon + 1];
      ++begin[uses[i + 1].polygon + 1];
    }
  for(std::size_t p = 0; p < polygons.size(); ++p) begin[p + 1] += begin[p];
  std::vector<std::pair<std::uint32_t, bool>> across(begin.back());
  std::vector<std::size_t> fill(begin.begin(), begin.end() - 1);
  for(std::size_t i = 0; i + 1 < uses.size(); ++i)
    if(uses[i].a == uses[i + 1].a && uses[i].b == uses[i + 1].b) {
      const bool same = uses[i].forward == uses[i + 1].forward;
      across[fill[uses[i].polygon]++] = {uses[i + 1].polygon, same};
      across[fill[uses[i + 1].polygon]++] = {uses[i].polygon, same};
    }
  // flip[p]: 0 kept, 1 turned, -1 not reached yet.
  std::vector<signed char> flip(polygons.size(), -1);
  std::vector<std::uint32_t> stack;
  for(std::uint32_t seed = 0; seed < polygons.size(); ++seed) {
    if(flip[seed] >= 0) continue;
    flip[seed] = 0;
    stack.push_back(seed);
    while(!stack.empty()) {
      const std::uint32_t p = stack.back();
      stack.pop_back();
      for(std::size_t k = begin[p]; k < begin[p + 1]; ++k) {
        const auto [q, same] = across[k];
        const signed char wanted = static_cast<signed char>(flip[p] ^ (same ? 1 : 0));
        if(flip[q] < 0) {
          flip[q] = wanted;
          stack.push_back(q);
        } else if(flip[q] != wanted) {
          return false;
        }
      }
    }
  }
  for(std::size_t p = 0; p < polygons.size(); ++p)
    if(flip[p] == 1) std::reverse(polygons[p].begin() + 1, polygons[p].end());
  return true;
}

} // namespace internal
} // namespace Meccano_3
} // namespace CGAL

#endif
