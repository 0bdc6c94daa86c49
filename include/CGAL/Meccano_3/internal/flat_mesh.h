// Copyright (c) 2026 The Meccano_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What the stages on meshes kept as flat arrays share: the tetrahedra around each vertex, and loops
// over indices that run in parallel when TBB is linked.

#ifndef CGAL_MECCANO_3_INTERNAL_FLAT_MESH_H
#define CGAL_MECCANO_3_INTERNAL_FLAT_MESH_H

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#endif

namespace CGAL {
namespace Meccano_3 {
namespace internal {

// The tetrahedra around each vertex: those of v are star[begin[v]] .. star[begin[v + 1] - 1], in
// increasing order.
struct Vertex_stars
{
  std::vector<std::size_t> begin;
  std::vector<std::uint32_t> star;

  Vertex_stars(std::size_t vertices, const std::vector<std::array<std::uint32_t, 4>>& tetrahedra)
    : begin(vertices + 1, 0)
  {
    for(const auto& t : tetrahedra)
      for(std::uint32_t v : t) ++begin[v + 1];
    for(std::size_t v = 0; v < vertices; ++v) begin[v + 1] += begin[v];
    star.resize(begin[vertices]);
    std::vector<std::size_t> fill(begin.begin(), begin.end() - 1);
    for(std::uint32_t t = 0; t < tetrahedra.size(); ++t)
      for(std::uint32_t v : tetrahedra[t]) star[fill[v]++] = t;
  }
};

// f(i) for i in [0, count), in parallel when asked, linked with TBB and worth it (f must not depend
// on the order); `grain` indices at least per task.
template <class Function>
void for_each_index(std::size_t count, Function&& f, bool parallel = true, std::size_t grain = 1024)
{
#ifdef CGAL_LINKED_WITH_TBB
  if(parallel && count > 256) {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, count, grain), [&](const tbb::blocked_range<std::size_t>& r) {
      for(std::size_t i = r.begin(); i != r.end(); ++i) f(i);
    });
    return;
  }
#else
  (void)parallel;
  (void)grain;
#endif
  for(std::size_t i = 0; i < count; ++i) f(i);
}

} // namespace internal
} // namespace Meccano_3
} // namespace CGAL

#endif // CGAL_MECCANO_3_INTERNAL_FLAT_MESH_H
