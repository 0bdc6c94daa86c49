// Copyright (c) 2026 The Meccano_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The first volume map from the meccano to the solid: boundary vertices onto the surface through phi,
// inner vertices at the discrete harmonic extension of the boundary. The mesh is then tangled in
// places but has the right topology; the optimizer finishes the work.

#ifndef CGAL_MECCANO_3_VOLUME_MAP_H
#define CGAL_MECCANO_3_VOLUME_MAP_H

#include <CGAL/license/Meccano_3.h>

#include <CGAL/Meccano_3/Cube_surface_map.h>
#include <CGAL/Meccano_3/Meccano_result.h>
#include <CGAL/Meccano_3/internal/flat_mesh.h>
#include <CGAL/Meccano_3/internal/tetrahedron.h>
#include <CGAL/Meccano_3/internal/vec3.h>

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/Sparse>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/parallel_for.h>
#endif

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
    count += !(orientation_determinant(a, b, c, d) > 0);
  }
  return count;
}

// The index of edge (i, j) of a tetrahedron among its six, i < j in this order.
constexpr int tetrahedron_edge[4][4] = {{-1, 0, 1, 2}, {0, -1, 3, 4}, {1, 3, -1, 5}, {2, 4, 5, -1}};

// The stiffness weights -N_i.N_j / (9 V) of the six edges of each tetrahedron (0 for one not positive).
inline std::vector<std::array<double, 6>> stiffness_weights(const std::vector<Vec3>& reference,
                                                            const std::vector<std::array<std::uint32_t, 4>>& tetrahedra)
{
  std::vector<std::array<double, 6>> weight(tetrahedra.size());
  for_each_index(tetrahedra.size(), [&](std::size_t k) {
    const auto& t = tetrahedra[k];
    weight[k].fill(0.);
    Vec3 area[4]; // outward area vectors of the faces
    for(int i = 0; i < 4; ++i) {
      const Vec3& a = reference[t[outward_face[i][0]]];
      area[i] = 0.5 * cross(reference[t[outward_face[i][1]]] - a, reference[t[outward_face[i][2]]] - a);
    }
    const double volume = orientation_determinant(reference[t[0]], reference[t[1]], reference[t[2]], reference[t[3]]) / 6.;
    if(!(volume > 0)) return;
    for(int i = 0; i < 4; ++i)
      for(int j = i + 1; j < 4; ++j) weight[k][tetrahedron_edge[i][j]] = -dot(area[i], area[j]) / (9. * volume);
  });
  return weight;
}

// The harmonic extension's linear system: one unknown per free vertex, the diagonal sum of the weights,
// -w to each free neighbour, and w x_q of each fixed neighbour q on the right-hand side. It is
// symmetric: the rows are its columns.
struct Harmonic_system
{
  std::vector<int> unknown; // of each vertex, -1 if fixed
  Eigen::SparseMatrix<double> matrix;
  Eigen::MatrixXd rhs;
  bool positive = true; // every diagonal entry
  Harmonic_system(const std::vector<Vec3>& reference, const std::vector<std::array<std::uint32_t, 4>>& tetrahedra,
                  const std::vector<char>& fixed, const std::vector<Vec3>& positions)
    : unknown(reference.size(), -1)
  {
    for(std::uint32_t v = 0; v < reference.size(); ++v)
      if(!fixed[v]) {
        unknown[v] = int(free_vertex.size());
        free_vertex.push_back(v);
      }
    if(free_vertex.empty()) return;
    weight = stiffness_weights(reference, tetrahedra);
    const Vertex_stars stars(reference.size(), tetrahedra);
    // A row's neighbours are gathered twice, to size and then to fill the rows, rather than kept.
    const Eigen::Index count = Eigen::Index(free_vertex.size());
    std::vector<Eigen::Index> row_begin(free_vertex.size() + 1, 0);
    for_each_index(free_vertex.size(), [&](std::size_t r) {
      thread_local std::vector<std::pair<std::uint32_t, double>> row;
      neighbours(free_vertex[r], tetrahedra, stars, row);
      Eigen::Index size = 1;
      for(const auto& [q, w] : row) size += unknown[q] >= 0;
      row_begin[r + 1] = size;
    });
    for(std::size_t r = 0; r < free_vertex.size(); ++r) row_begin[r + 1] += row_begin[r];
    matrix.resize(count, count);
    matrix.resizeNonZeros(row_begin.back());
    std::copy(row_begin.begin(), row_begin.end(), matrix.outerIndexPtr());
    rhs = Eigen::MatrixXd::Zero(count, 3);
    std::atomic<bool> all_positive{true}; // written by the rows' threads
    for_each_index(free_vertex.size(), [&](std::size_t r) {
      thread_local std::vector<std::pair<std::uint32_t, double>> row;
      neighbours(free_vertex[r], tetrahedra, stars, row);
      Eigen::Index at = row_begin[r], diagonal = -1;
      double sum = 0;
      for(const auto& [q, w] : row) {
        sum += w;
        if(unknown[q] < 0) {
          for(int k = 0; k < 3; ++k) rhs(Eigen::Index(r), k) += w * positions[q][k];
          continue;
        }
        if(diagonal < 0 && unknown[q] > int(r)) diagonal = at++;
        matrix.innerIndexPtr()[at] = unknown[q];
        matrix.valuePtr()[at++] = -w;
      }
      if(diagonal < 0) diagonal = at;
      matrix.innerIndexPtr()[diagonal] = int(r);
      matrix.valuePtr()[diagonal] = sum;
      if(!(sum > 0)) all_positive = false;
    });
    positive = all_positive;
  }
  std::size_t size() const { return free_vertex.size(); }

private:
  std::vector<std::uint32_t> free_vertex;
  std::vector<std::array<double, 6>> weight;

  // The weights from v to its neighbours, summed over its star, in the neighbours' order.
  void neighbours(std::uint32_t v, const std::vector<std::array<std::uint32_t, 4>>& tetrahedra, const Vertex_stars& stars,
                  std::vector<std::pair<std::uint32_t, double>>& out) const
  {
    out.clear();
    for(std::size_t k = stars.begin[v]; k < stars.begin[v + 1]; ++k) {
      const auto& t = tetrahedra[stars.star[k]];
      int i = 0;
      while(t[i] != v) ++i;
      for(int j = 0; j < 4; ++j)
        if(j != i) out.emplace_back(t[j], weight[stars.star[k]][tetrahedron_edge[i][j]]);
    }
    std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    std::size_t m = 0;
    for(std::size_t k = 0; k < out.size(); ++k) {
      if(m > 0 && out[m - 1].first == out[k].first) out[m - 1].second += out[k].second;
      else out[m++] = out[k];
    }
    out.resize(m);
  }
};

// Solves the system by conjugate gradients, one coordinate per thread; false if one did not converge.
inline bool solve_by_coordinate(const Harmonic_system& system, Eigen::MatrixXd& x)
{
  x.resize(Eigen::Index(system.size()), 3);
  std::atomic<bool> converged{true};
  auto solve = [&](std::size_t k) {
    Eigen::ConjugateGradient<Eigen::SparseMatrix<double>, Eigen::Lower | Eigen::Upper> solver;
    solver.setTolerance(1e-8);
    solver.compute(system.matrix);
    x.col(Eigen::Index(k)) = solver.solve(system.rhs.col(Eigen::Index(k)));
    if(solver.info() != Eigen::Success) converged = false;
  };
#ifdef CGAL_LINKED_WITH_TBB
  tbb::parallel_for(std::size_t(0), std::size_t(3), solve);
#else
  for(std::size_t k = 0; k < 3; ++k) solve(k);
#endif
  return converged;
}

} // namespace internal

/// \ingroup PkgMeccano3Stages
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

/// \ingroup PkgMeccano3Stages
/// Moves the vertices not `fixed` to the discrete harmonic extension of the fixed ones: for each
/// free vertex i, sum_j w_ij (x_j - x_i) = 0, with the stiffness (cotangent) weights
/// w_ij = -N_i.N_j / (9 V) of the tetrahedra of the `reference` positions (N_i the outward area
/// vector of the face opposite i). These weights reproduce linear maps exactly and, on the meccano's
/// non-obtuse Kossaczky tetrahedra, are non-negative, so the map obeys a discrete maximum principle.
/// The system (symmetric positive definite) is assembled row by row in parallel and solved by
/// conjugate gradients, one coordinate per thread: on meshes of this kind, much faster than a sparse
/// Cholesky factorization, whose fill-in grows quickly in 3D.
inline Relocation_report harmonic_relocation(const std::vector<std::array<double, 3>>& reference,
                                             const std::vector<std::array<std::uint32_t, 4>>& tetrahedra,
                                             const std::vector<char>& fixed,
                                             std::vector<std::array<double, 3>>& positions)
{
  using namespace internal;
  const auto start = std::chrono::steady_clock::now();
  Relocation_report report;
  const Harmonic_system system(reference, tetrahedra, fixed, positions);
  report.free_vertices = system.size();
  if(system.size() == 0) return report;
  if(!system.positive) {
    report.status = Error_code::INVERTED_TETRAHEDRA;
    report.message = "the harmonic system is singular: a free vertex has no valid tetrahedron";
    return report;
  }
  Eigen::MatrixXd x;
  if(!solve_by_coordinate(system, x)) {
    report.status = Error_code::INVERTED_TETRAHEDRA;
    report.message = "the harmonic system could not be solved";
    return report;
  }
  for(std::size_t v = 0; v < positions.size(); ++v)
    if(system.unknown[v] >= 0) positions[v] = {x(system.unknown[v], 0), x(system.unknown[v], 1), x(system.unknown[v], 2)};
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return report;
}

} // namespace Meccano_3
} // namespace CGAL

#endif // CGAL_MECCANO_3_VOLUME_MAP_H
