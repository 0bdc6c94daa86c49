// Copyright (c) 2026 The Meccano_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The meccano mesh as the stages build it and as it is adapted later: the nested mesh with its
// refinement tree, its leaves, their positions in the solid and their points on the cube.

#ifndef CGAL_MECCANO_3_INTERNAL_MECCANO_VOLUME_H
#define CGAL_MECCANO_3_INTERNAL_MECCANO_VOLUME_H

#include <CGAL/Meccano_3/Cube_surface_map.h>
#include <CGAL/Meccano_3/Nested_tetrahedral_mesh.h>
#include <CGAL/Meccano_3/internal/vec3.h>

#include <cstdint>
#include <vector>

namespace CGAL {
namespace Meccano_3 {
namespace internal {

struct Meccano_volume
{
  Nested_tetrahedral_mesh nested;
  Nested_tetrahedral_mesh::Leaf_mesh leaves; // of `nested`
  std::vector<Vec3> positions;               // per vertex of `leaves`, in the solid
  std::vector<Vec3> cube_points;             // per vertex of `leaves` (the sliding moves them on the boundary)
};

// Changes the nested mesh with `change(volume.nested)` (bisections or coarsenings) and carries the
// positions and cube points over to its new leaves. A new vertex gets the midpoint of its edge's
// current cube points, and in the solid the midpoint of its edge inside (bisecting a valid tetrahedron
// at an edge's midpoint keeps it valid) or its point through phi on the boundary. Returns the new
// vertices, as indices of the new leaf mesh in increasing order. The cost follows the change, besides
// a pass over the leaf mesh's arrays.
template <class K, class Change>
std::vector<std::uint32_t> change_volume(Meccano_volume& volume, const Cube_surface_map<K>& map, Change change)
{
  using Index = Nested_tetrahedral_mesh::Index;
  constexpr Index none = Nested_tetrahedral_mesh::none;
  Nested_tetrahedral_mesh& nested = volume.nested;
  const std::vector<Index> old_vertex = volume.leaves.nested_vertex;
  nested.record_changes();
  change(nested);
  nested.update_leaf_mesh(volume.leaves);
  const auto& leaves = volume.leaves;
  // Where every vertex is, by nested index: those kept from before, then the new ones (a slot made
  // again is new), parents first.
  std::vector<Vec3> position(nested.vertex_index_end()), cube(nested.vertex_index_end());
  std::vector<char> known(nested.vertex_index_end(), 0);
  for(std::size_t v = 0; v < old_vertex.size(); ++v) {
    const Index n = old_vertex[v];
    position[n] = volume.positions[v];
    cube[n] = volume.cube_points[v];
    known[n] = 1;
  }
  std::vector<std::array<Index, 2>> parents(nested.vertex_index_end(), {none, none});
  for(const auto& x : nested.recorded_vertices()) {
    known[x.vertex] = 0;
    parents[x.vertex] = {x.a, x.b};
  }
  std::vector<std::uint32_t> fresh;
  for(std::size_t v = 0; v < leaves.points.size(); ++v)
    if(!known[leaves.nested_vertex[v]]) fresh.push_back(std::uint32_t(v));
  if(!fresh.empty()) {
    std::vector<std::uint8_t> face_of(nested.vertex_index_end(), 0);
    for(std::uint32_t v : fresh) face_of[leaves.nested_vertex[v]] = leaves.vertex_face[v];
    // The triangle of phi last found on each face: the new vertices come in bisection order, near
    // each other, so that finding the next one is a short walk.
    std::array<typename Cube_surface_map<K>::Index, 7> hint;
    hint.fill(Cube_surface_map<K>::none);
    std::vector<Index> stack;
    for(std::uint32_t f : fresh) {
      stack.push_back(leaves.nested_vertex[f]);
      while(!stack.empty()) {
        const Index x = stack.back();
        const auto [a, b] = parents[x];
        if(known[x]) stack.pop_back();
        else if(!known[a]) stack.push_back(a);
        else if(!known[b]) stack.push_back(b);
        else {
          cube[x] = 0.5 * (cube[a] + cube[b]);
          position[x] = face_of[x] ? map.to_surface(face_of[x], cube[x], hint[face_of[x]], &hint[face_of[x]])
                                   : 0.5 * (position[a] + position[b]);
          known[x] = 1;
          stack.pop_back();
        }
      }
    }
  }
  volume.positions.resize(leaves.points.size());
  volume.cube_points.resize(leaves.points.size());
  for(std::size_t v = 0; v < leaves.points.size(); ++v) {
    volume.positions[v] = position[leaves.nested_vertex[v]];
    volume.cube_points[v] = cube[leaves.nested_vertex[v]];
  }
  return fresh;
}

} // namespace internal
} // namespace Meccano_3
} // namespace CGAL

#endif // CGAL_MECCANO_3_INTERNAL_MECCANO_VOLUME_H
