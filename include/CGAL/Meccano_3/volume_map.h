// Copyright (c) 2026 The Meccano_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The first volume map from the meccano to the solid: boundary vertices onto the surface through phi,
// inner vertices at the discrete harmonic extension of the boundary. The mesh is then tangled in
// places but has the right topology; the optimizer finishes the work.

#ifndef CGAL_MECCANO_3_VOLUME_MAP_H
#define CGAL_MECCANO_3_VOLUME_MAP_H

#include <CGAL/Meccano_3/Cube_surface_map.h>
#include <CGAL/Meccano_3/Error_code.h>
#include <CGAL/Meccano_3/internal/vec3.h>

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <array>
#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

namespace CGAL {
namespace Meccano_3 {
namespace internal {

// The tetrahedra that are not positively oriented (inverted or flat) at `positions`.
inline std::size_t count_inverted(const std::vector<Vec3>& positions,
                                  const std::vector<std::array<std::uint32_t, 4>>& tetrahedra)
{
  std::size_t count = 0;
  for(const auto& t : tetrahedra) {
    const Vec3 &a = positions[t[0]], &b = positions[t[1]], &c = positions[t[2]], &d = positions[t[3]];
    count += !(dot(b - a, cross(c - a, d - a)) > 0);
  }
  return count;
}

} // namespace internal

/// \ingroup PkgMeccano3Ref
/// Moves every vertex of the boundary triangles (on the cube faces `boundary_patches`) from its cube
/// point `cube_points[v]` to its image on the surface. The boundary triangles give the order and the hints
/// of the point location, so each query is a short walk.
template <class K>
void map_boundary_to_surface(const Cube_surface_map<K>& map, const std::vector<std::array<double, 3>>& cube_points,
                             const std::vector<std::array<std::uint32_t, 3>>& boundary_triangles,
                             const std::vector<std::uint8_t>& boundary_patches,
                             std::vector<std::array<double, 3>>& positions)
{
  using namespace internal;
  std::vector<std::array<double, 3>> bary;
  const auto triangle = map.locate_vertices(cube_points, boundary_triangles, boundary_patches, &bary);
  const auto& p = map.surface_points();
  for(std::size_t v = 0; v < triangle.size(); ++v) {
    if(triangle[v] == Cube_surface_map<K>::none) continue;
    const auto& tri = map.triangles()[triangle[v]];
    positions[v] = bary[v][0] * p[tri[0]] + bary[v][1] * p[tri[1]] + bary[v][2] * p[tri[2]];
  }
}

/// \ingroup PkgMeccano3Ref
/// Figures of `harmonic_relocation()`.
struct Relocation_report
{
  Error_code status = Error_code::SUCCESS;
  std::string message;
  std::size_t free_vertices = 0;
  double seconds = 0;
};

/// \ingroup PkgMeccano3Ref
/// Moves the vertices not `fixed` to the discrete harmonic extension of the fixed ones: for each
/// free vertex i, sum_j w_ij (x_j - x_i) = 0, with the stiffness (cotangent) weights
/// w_ij = -N_i.N_j / (9 V) of the tetrahedra of the `reference` positions (N_i the outward area
/// vector of the face opposite i). These weights reproduce linear maps exactly and, on the meccano's
/// non-obtuse Kossaczky tetrahedra, are non-negative, so the map obeys a discrete maximum principle.
/// One sparse Cholesky factorization.
inline Relocation_report harmonic_relocation(const std::vector<std::array<double, 3>>& reference,
                                             const std::vector<std::array<std::uint32_t, 4>>& tetrahedra,
                                             const std::vector<char>& fixed,
                                             std::vector<std::array<double, 3>>& positions)
{
  using namespace internal;
  const auto start = std::chrono::steady_clock::now();
  Relocation_report report;
  const std::size_t n = reference.size();
  std::vector<int> unknown(n, -1);
  int count = 0;
  for(std::size_t v = 0; v < n; ++v)
    if(!fixed[v]) unknown[v] = count++;
  report.free_vertices = static_cast<std::size_t>(count);
  if(count == 0) return report;

  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(16 * tetrahedra.size());
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(count, 3);
  static const int face_vertex[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};
  for(const auto& t : tetrahedra) {
    Vec3 area[4]; // outward area vectors of the faces
    for(int i = 0; i < 4; ++i) {
      const Vec3& a = reference[t[face_vertex[i][0]]];
      area[i] = 0.5 * cross(reference[t[face_vertex[i][1]]] - a, reference[t[face_vertex[i][2]]] - a);
    }
    const double volume =
      dot(reference[t[1]] - reference[t[0]], cross(reference[t[2]] - reference[t[0]], reference[t[3]] - reference[t[0]])) / 6.;
    if(!(volume > 0)) continue;
    for(int i = 0; i < 4; ++i)
      for(int j = i + 1; j < 4; ++j) {
        const double w = -dot(area[i], area[j]) / (9. * volume);
        const std::uint32_t a = t[i], b = t[j];
        for(const auto& [p, q] : {std::pair<std::uint32_t, std::uint32_t>{a, b}, {b, a}}) {
          if(unknown[p] < 0) continue;
          triplets.emplace_back(unknown[p], unknown[p], w);
          if(unknown[q] >= 0) triplets.emplace_back(unknown[p], unknown[q], -w);
          else
            for(int k = 0; k < 3; ++k) rhs(unknown[p], k) += w * positions[q][k];
        }
      }
  }
  Eigen::SparseMatrix<double> system(count, count);
  system.setFromTriplets(triplets.begin(), triplets.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(system);
  if(solver.info() != Eigen::Success) {
    report.status = Error_code::INVERTED_TETRAHEDRA;
    report.message = "the harmonic system could not be factorized";
    return report;
  }
  const Eigen::MatrixXd x = solver.solve(rhs);
  for(std::size_t v = 0; v < n; ++v)
    if(unknown[v] >= 0) positions[v] = {x(unknown[v], 0), x(unknown[v], 1), x(unknown[v], 2)};
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return report;
}

} // namespace Meccano_3
} // namespace CGAL

#endif // CGAL_MECCANO_3_VOLUME_MAP_H
