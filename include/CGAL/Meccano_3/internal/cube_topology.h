// Copyright (c) 2026 The Meccano_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Faces, corners and edges of the unit cube [0,1]^3 with the package's numbering: the face ids of
// `Cube_face` (1 = +X, x = 1, to 6 = -Z, z = 0) as plain ints; corner c has coordinates
// (c & 1, (c >> 1) & 1, (c >> 2) & 1).

#ifndef CGAL_MECCANO_3_INTERNAL_CUBE_TOPOLOGY_H
#define CGAL_MECCANO_3_INTERNAL_CUBE_TOPOLOGY_H

#include <CGAL/Meccano_3/Meccano_result.h>
#include <CGAL/Meccano_3/internal/vec3.h>

#include <array>

namespace CGAL {
namespace Meccano_3 {
namespace internal {

inline int face_axis(int face) { return normal_axis(Cube_face(face)); }
inline int face_side(int face) { return face_coordinate(Cube_face(face)); } // 1 for the face at coordinate 1
inline int face_id(int axis, int side) { return 2 * axis + (side ? 1 : 2); }
inline bool faces_adjacent(int f, int g) { return face_axis(f) != face_axis(g); }
// The two axes of the plane of `face` (k = 0, 1), in the order that makes its coordinates right-handed
// with the face's axis.
inline int face_plane_axis(int face, int k) { return (face_axis(face) + 1 + k) % 3; }

// Twice the signed area of the triangle (p, q, r) of cube points, in the two coordinates of `face`.
inline double face_orient(int face, const Vec3& p, const Vec3& q, const Vec3& r)
{
  const int a1 = face_plane_axis(face, 0), a2 = face_plane_axis(face, 1);
  return (q[a1] - p[a1]) * (r[a2] - p[a2]) - (q[a2] - p[a2]) * (r[a1] - p[a1]);
}

inline Vec3 face_normal(int face)
{
  Vec3 n{0., 0., 0.};
  n[face_axis(face)] = face_side(face) ? 1. : -1.;
  return n;
}

inline Vec3 corner_point(int corner)
{
  return {double(corner & 1), double((corner >> 1) & 1), double((corner >> 2) & 1)};
}

// The three faces at a corner, ordered counter-clockwise seen from outside the cube.
inline std::array<int, 3> corner_faces(int corner)
{
  std::array<int, 3> f{face_id(0, corner & 1), face_id(1, (corner >> 1) & 1), face_id(2, (corner >> 2) & 1)};
  if(dot(cross(face_normal(f[0]), face_normal(f[1])), face_normal(f[2])) < 0) std::swap(f[1], f[2]);
  return f;
}

// The corner where three mutually adjacent faces meet, or -1.
inline int corner_of_faces(int a, int b, int c)
{
  int bits[3] = {-1, -1, -1};
  for(int f : {a, b, c}) {
    if(bits[face_axis(f)] != -1) return -1;
    bits[face_axis(f)] = face_side(f);
  }
  return bits[0] | (bits[1] << 1) | (bits[2] << 2);
}

// The twelve edges as pairs of corners (the lower corner first) and the two faces they join.
struct Cube_edge
{
  int corner[2];
  int face[2];
};

inline const std::array<Cube_edge, 12>& cube_edges()
{
  static const std::array<Cube_edge, 12> edges = [] {
    std::array<Cube_edge, 12> e{};
    int k = 0;
    for(int axis = 0; axis < 3; ++axis)
      for(int c = 0; c < 8; ++c) {
        if(c & (1 << axis)) continue;
        const int d = c | (1 << axis);
        const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
        e[k++] = {{c, d}, {face_id(a1, (c >> a1) & 1), face_id(a2, (c >> a2) & 1)}};
      }
    return e;
  }();
  return edges;
}

} // namespace internal
} // namespace Meccano_3
} // namespace CGAL

#endif
