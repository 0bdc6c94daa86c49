// Copyright (c) 2026 The Meccano_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Conformalized mean curvature flow (Kazhdan, Solomon, Ben-Chen 2012) of a genus-zero surface to a
// star-shaped, nearly round surface: it only decides the partition, the face maps are computed on the
// input surface.

#ifndef CGAL_MECCANO_3_INTERNAL_CONFORMAL_FLOW_H
#define CGAL_MECCANO_3_INTERNAL_CONFORMAL_FLOW_H

#include <CGAL/Meccano_3/internal/Triangle_surface.h>

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <cmath>
#include <vector>

namespace CGAL {
namespace Meccano_3 {
namespace internal {

struct Conformal_flow
{
  std::vector<Vec3> positions; // flowed, centred at the origin, area 4 pi
  int steps = 0;
  bool star_shaped = false;    // every triangle faces away from the origin
  double roundness = 0;        // smallest over largest distance to the origin
};

// Translates the area centroid to the origin and scales the area to that of the unit sphere.
inline void normalize_to_unit_area(const Triangle_surface& s, std::vector<Vec3>& x)
{
  double area = 0;
  Vec3 centre{0, 0, 0};
  for(const auto& t : s.triangles) {
    const double a = 0.5 * norm(cross(x[t[1]] - x[t[0]], x[t[2]] - x[t[0]]));
    area += a;
    centre = centre + (a / 3.) * (x[t[0]] + x[t[1]] + x[t[2]]);
  }
  if(!(area > 0)) return;
  centre = (1. / area) * centre;
  const double scale = std::sqrt(4. * 3.14159265358979323846 / area);
  for(Vec3& p : x) p = scale * (p - centre);
}

// Repeats (M - dt L) X' = M X with the cotangent Laplacian L of the input (cotangents clamped at 0,
// which keeps the operator a diffusion on badly shaped triangles) and the lumped mass M of the current
// positions, until the surface is star-shaped and `target_roundness` is reached, or `max_steps`.
inline Conformal_flow conformal_flow_to_sphere(const Triangle_surface& s, int max_steps = 30,
                                               double time_step = 0.2, double target_roundness = 0.8)
{
  Conformal_flow flow;
  const Eigen::Index n = static_cast<Eigen::Index>(s.points.size());
  flow.positions = s.points;
  std::vector<Vec3>& x = flow.positions;
  normalize_to_unit_area(s, x);

  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(12 * s.triangles.size() + s.points.size());
  for(const auto& t : s.triangles)
    for(int i = 0; i < 3; ++i) {
      const std::uint32_t a = t[i], b = t[(i + 1) % 3], c = t[(i + 2) % 3];
      const Vec3 u = x[a] - x[c], w = x[b] - x[c];
      const double sine = norm(cross(u, w));
      const double cotangent = sine > 0 ? std::max(0., dot(u, w) / sine) : 0.;
      const double weight = 0.5 * cotangent;
      triplets.emplace_back(a, b, -weight);
      triplets.emplace_back(b, a, -weight);
      triplets.emplace_back(a, a, weight);
      triplets.emplace_back(b, b, weight);
    }
  for(Eigen::Index i = 0; i < n; ++i) triplets.emplace_back(i, i, 0.); // room for the mass
  Eigen::SparseMatrix<double> stiffness(n, n); // -L: symmetric positive semi-definite
  stiffness.setFromTriplets(triplets.begin(), triplets.end());

  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver;
  Eigen::VectorXd mass(n);
  Eigen::MatrixXd rhs(n, 3);
  Eigen::SparseMatrix<double> system = time_step * stiffness;
  bool analysed = false;
  for(flow.steps = 1; flow.steps <= max_steps; ++flow.steps) {
    mass.setZero();
    for(const auto& t : s.triangles) {
      const double a = norm(cross(x[t[1]] - x[t[0]], x[t[2]] - x[t[0]])) / 6.;
      for(std::uint32_t v : t) mass[v] += a;
    }
    system = time_step * stiffness;
    for(Eigen::Index i = 0; i < n; ++i) system.coeffRef(i, i) += mass[i];
    if(!analysed) {
      solver.analyzePattern(system);
      analysed = true;
    }
    solver.factorize(system);
    if(solver.info() != Eigen::Success) break;
    for(Eigen::Index i = 0; i < n; ++i)
      for(int k = 0; k < 3; ++k) rhs(i, k) = mass[i] * x[i][k];
    const Eigen::MatrixXd y = solver.solve(rhs);
    for(Eigen::Index i = 0; i < n; ++i) x[i] = {y(i, 0), y(i, 1), y(i, 2)};
    normalize_to_unit_area(s, x);

    flow.star_shaped = true;
    for(const auto& t : s.triangles)
      if(dot(cross(x[t[1]] - x[t[0]], x[t[2]] - x[t[0]]), x[t[0]] + x[t[1]] + x[t[2]]) <= 0) {
        flow.star_shaped = false;
        break;
      }
    double r_min = INFINITY, r_max = 0;
    for(const Vec3& p : x) {
      r_min = std::min(r_min, norm(p));
      r_max = std::max(r_max, norm(p));
    }
    flow.roundness = r_max > 0 ? r_min / r_max : 0;
    if(flow.star_shaped && flow.roundness >= target_roundness) break;
  }
  flow.steps = std::min(flow.steps, max_steps);
  return flow;
}

} // namespace internal
} // namespace Meccano_3
} // namespace CGAL

#endif
