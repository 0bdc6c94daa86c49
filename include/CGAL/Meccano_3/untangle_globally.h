// Copyright (c) 2026 The Meccano_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Global untangling (Garanzha, Kaporin, Kudryavtseva, Protais, Ray, Sokolov, "Foldover-free maps in 50
// lines of code", ACM TOG 2021): the regularized energy of all the free vertices around the inverted
// tetrahedra minimized at once by L-BFGS, with the regularization lowered from one solve to the next.
// Where node-by-node sweeps stall (a tangle that no single vertex can undo), moving the whole region
// together does.

#ifndef CGAL_MECCANO_3_UNTANGLE_GLOBALLY_H
#define CGAL_MECCANO_3_UNTANGLE_GLOBALLY_H

#include <CGAL/license/Meccano_3.h>

#include <CGAL/Meccano_3/Meccano_result.h>
#include <CGAL/Meccano_3/internal/flat_mesh.h>
#include <CGAL/Meccano_3/internal/tetrahedron.h>
#include <CGAL/Meccano_3/internal/vec3.h>
#include <CGAL/Meccano_3/untangle_and_smooth.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <deque>
#include <vector>

namespace CGAL {
namespace Meccano_3 {

/// \ingroup PkgMeccano3Stages
/// Options of `untangle_globally()`.
struct Global_untangling_options
{
  /// The unknowns are the free vertices within this many rings of the inverted tetrahedra (0: every
  /// free vertex of the mesh).
  int rings = 4;
  int max_solves = 40;       ///< L-BFGS solves, each with its regularization
  int max_iterations = 400;  ///< L-BFGS iterations per solve
  int history = 8;           ///< L-BFGS memory
  double theta = 0.5;        ///< weight of the volume term against the shape term
  /// A solve stops when the largest gradient component falls below this fraction of the first one.
  double gradient_reduction = 1e-4;
  /// The whole run stops after this many evaluations of a tetrahedron's energy (about 20 ns each):
  /// its cost is bounded whatever the region.
  double max_tetrahedron_evaluations = 1e7;
};

namespace internal {

// The energy of the region's tetrahedra (each with its reference's barycentric gradients and volume)
// and its gradient in the unknowns.
class Foldover_free_energy
{
public:
  Foldover_free_energy(const std::vector<std::array<std::uint32_t, 4>>& tetrahedra, const std::vector<Vec3>& reference,
                       std::vector<std::uint32_t> region_tetrahedra, const std::vector<int>& unknown, double theta)
    : tetrahedra_(tetrahedra), unknown_(unknown), region_(std::move(region_tetrahedra)), theta_(theta)
  {
    gradients_.resize(region_.size());
    volume_.resize(region_.size());
    for(std::size_t k = 0; k < region_.size(); ++k) {
      const auto& t = tetrahedra_[region_[k]];
      const Vec3 e1 = reference[t[1]] - reference[t[0]], e2 = reference[t[2]] - reference[t[0]],
                 e3 = reference[t[3]] - reference[t[0]];
      const double det = dot(e1, cross(e2, e3));
      // The rows of the inverse of [e1 e2 e3]: the barycentric gradients of vertices 1, 2, 3.
      auto& g = gradients_[k];
      g[1] = (1. / det) * cross(e2, e3);
      g[2] = (1. / det) * cross(e3, e1);
      g[3] = (1. / det) * cross(e1, e2);
      g[0] = -1. * (g[1] + g[2] + g[3]);
      volume_[k] = det / 6.;
    }
  }

  double epsilon = 1.;

  // det J of every region tetrahedron at `points` (the smallest in `min_det`, the non-positive ones
  // counted).
  std::size_t determinants(const std::vector<Vec3>& points, double& min_det) const
  {
    std::size_t inverted = 0;
    min_det = INFINITY;
    for(std::size_t k = 0; k < region_.size(); ++k) {
      std::array<Vec3, 3> J;
      jacobian(k, points, J);
      const double D = dot(J[0], cross(J[1], J[2]));
      min_det = std::min(min_det, D);
      inverted += !(D > 0);
    }
    return inverted;
  }

  // The energy at `points`; adds its gradient to `gradient` (3 per unknown) when given.
  double operator()(const std::vector<Vec3>& points, std::vector<double>* gradient) const
  {
    double energy = 0;
    for(std::size_t k = 0; k < region_.size(); ++k) {
      std::array<Vec3, 3> J;
      jacobian(k, points, J);
      // The cofactors: det J = J[d] . C[d] for each row d.
      const std::array<Vec3, 3> C{cross(J[1], J[2]), cross(J[2], J[0]), cross(J[0], J[1])};
      const double D = dot(J[0], C[0]);
      const double root = std::sqrt(epsilon * epsilon + D * D);
      const double chi = D > 0 ? 0.5 * (D + root) : 0.5 * epsilon * epsilon / (root - D);
      const double chi1 = 0.5 * (1. + D / root);
      const double chi23 = std::cbrt(chi * chi);
      const double frobenius = dot(J[0], J[0]) + dot(J[1], J[1]) + dot(J[2], J[2]);
      const double shape = frobenius / chi23, size = (D * D + 1.) / chi;
      energy += volume_[k] * ((1. - theta_) * shape + theta_ * size);
      if(!gradient) continue;
      const auto& t = tetrahedra_[region_[k]];
      for(int d = 0; d < 3; ++d) {
        // d f / d J[d], a row.
        const Vec3 row = volume_[k] * ((1. - theta_) * ((2. / chi23) * J[d] - (2. * shape * chi1 / (3. * chi)) * C[d]) +
                                       theta_ * ((2. * D - size * chi1) / chi) * C[d]);
        for(int i = 0; i < 4; ++i)
          if(unknown_[t[i]] >= 0) (*gradient)[3 * std::size_t(unknown_[t[i]]) + d] += dot(row, gradients_[k][i]);
      }
    }
    return energy;
  }

private:
  void jacobian(std::size_t k, const std::vector<Vec3>& points, std::array<Vec3, 3>& J) const
  {
    const auto& t = tetrahedra_[region_[k]];
    const auto& g = gradients_[k];
    for(int d = 0; d < 3; ++d) {
      J[d] = {0., 0., 0.};
      for(int i = 0; i < 4; ++i) J[d] = J[d] + points[t[i]][d] * g[i];
    }
  }

  const std::vector<std::array<std::uint32_t, 4>>& tetrahedra_;
  const std::vector<int>& unknown_;
  std::vector<std::uint32_t> region_;
  std::vector<std::array<Vec3, 4>> gradients_;
  std::vector<double> volume_;
  double theta_;
};

// Six times the signed volume of t.
inline double volume6(const std::vector<Vec3>& p, const std::array<std::uint32_t, 4>& t)
{
  return orientation_determinant(p[t[0]], p[t[1]], p[t[2]], p[t[3]]);
}

// The unknowns of the global untangling: the free vertices within `rings` of the inverted tetrahedra
// (by breadth-first layers; all of them when rings <= 0), and the tetrahedra at them.
struct Untangling_region
{
  std::vector<int> unknown; // per vertex: its unknown, -1 if it has none
  std::vector<std::uint32_t> free_vertices, tetrahedra;
};

inline Untangling_region untangling_region(const std::vector<Vec3>& points,
                                           const std::vector<std::array<std::uint32_t, 4>>& tetrahedra,
                                           const std::vector<Vertex_freedom>& freedom, int rings)
{
  const std::size_t n = points.size();
  Untangling_region region;
  const Vertex_stars stars(n, tetrahedra);
  std::vector<int> ring(n, -1);
  std::vector<std::uint32_t> layer;
  for(const auto& t : tetrahedra)
    if(!(volume6(points, t) > 0))
      for(std::uint32_t v : t)
        if(ring[v] < 0) {
          ring[v] = 0;
          layer.push_back(v);
        }
  if(layer.empty()) return region;
  for(int r = 1; rings <= 0 || r <= rings; ++r) {
    std::vector<std::uint32_t> next;
    for(std::uint32_t v : layer)
      for(std::size_t k = stars.begin[v]; k < stars.begin[v + 1]; ++k)
        for(std::uint32_t w : tetrahedra[stars.star[k]])
          if(ring[w] < 0) {
            ring[w] = r;
            next.push_back(w);
          }
    if(next.empty()) break;
    layer.swap(next);
  }
  region.unknown.assign(n, -1);
  for(std::uint32_t v = 0; v < n; ++v)
    if(ring[v] >= 0 && freedom[v] == Vertex_freedom::FREE) {
      region.unknown[v] = int(region.free_vertices.size());
      region.free_vertices.push_back(v);
    }
  for(std::uint32_t t = 0; t < tetrahedra.size(); ++t)
    if(std::any_of(tetrahedra[t].begin(), tetrahedra[t].end(), [&](std::uint32_t v) { return region.unknown[v] >= 0; }))
      region.tetrahedra.push_back(t);
  return region;
}

inline double dot_n(const std::vector<double>& a, const std::vector<double>& b)
{
  double s = 0;
  for(std::size_t i = 0; i < a.size(); ++i) s += a[i] * b[i];
  return s;
}

inline double max_abs(const std::vector<double>& a)
{
  double s = 0;
  for(double v : a) s = std::max(s, std::abs(v));
  return s;
}

// L-BFGS from x with a backtracking (Armijo) line search: `evaluate(x, g)` gives the energy at x and
// its gradient in g. It stops when the largest gradient component falls below `gradient_reduction`
// times the first one, when the energy stalls or no step is accepted, after `max_iterations`, or
// when `go_on()` is false. Returns the energy at x; the iterations are added to `iterations`.
template <class Evaluate, class Go_on>
double minimize_lbfgs(std::vector<double>& x, Evaluate&& evaluate, Go_on&& go_on, const Global_untangling_options& options,
                      int& iterations)
{
  const std::size_t m = x.size();
  std::vector<double> g(m), d(m), x_new(m), g_new(m), alpha(options.history);
  std::deque<std::vector<double>> S, Y;
  std::deque<double> rho;
  double E = evaluate(x, g);
  const double g0 = max_abs(g);
  for(int it = 0; it < options.max_iterations && max_abs(g) > options.gradient_reduction * g0 && go_on(); ++it) {
    ++iterations;
    // Two-loop recursion.
    d = g;
    for(std::size_t j = S.size(); j-- > 0;) {
      alpha[j] = rho[j] * dot_n(S[j], d);
      for(std::size_t i = 0; i < m; ++i) d[i] -= alpha[j] * Y[j][i];
    }
    const double gamma = S.empty() ? 1. / std::max(1e-300, std::sqrt(dot_n(g, g))) : dot_n(S.back(), Y.back()) / dot_n(Y.back(), Y.back());
    for(double& v : d) v *= gamma;
    for(std::size_t j = 0; j < S.size(); ++j) {
      const double beta = rho[j] * dot_n(Y[j], d);
      for(std::size_t i = 0; i < m; ++i) d[i] += (alpha[j] - beta) * S[j][i];
    }
    for(double& v : d) v = -v;
    double slope = dot_n(g, d);
    if(!(slope < 0)) { // not a descent direction: steepest descent, history dropped
      S.clear();
      Y.clear();
      rho.clear();
      for(std::size_t i = 0; i < m; ++i) d[i] = -g[i] / std::max(1e-300, std::sqrt(dot_n(g, g)));
      slope = dot_n(g, d);
    }
    double step = 1, E_new = E;
    bool accepted = false;
    for(int k = 0; k < 50 && !accepted; ++k, step *= 0.5) {
      for(std::size_t i = 0; i < m; ++i) x_new[i] = x[i] + step * d[i];
      E_new = evaluate(x_new, g_new);
      accepted = E_new <= E + 1e-4 * step * slope;
    }
    if(!accepted) break;
    std::vector<double> s(m), y(m);
    for(std::size_t i = 0; i < m; ++i) {
      s[i] = x_new[i] - x[i];
      y[i] = g_new[i] - g[i];
    }
    const double sy = dot_n(s, y);
    if(sy > 1e-300) {
      S.push_back(std::move(s));
      Y.push_back(std::move(y));
      rho.push_back(1. / sy);
      if(int(S.size()) > options.history) {
        S.pop_front();
        Y.pop_front();
        rho.pop_front();
      }
    }
    const bool stalled = std::abs(E - E_new) <= 1e-14 * std::abs(E);
    x.swap(x_new);
    g.swap(g_new);
    E = E_new;
    if(stalled) break;
  }
  return E;
}

// The regularization of the next solve (Garanzha et al.): from the energy's relative decrease s
// of the last one and the smallest det J, the epsilon that makes chi(D_min) (1 - s) times what it is.
inline double lowered_epsilon(double epsilon, double min_det, double s)
{
  const double root = std::sqrt(epsilon * epsilon + min_det * min_det);
  const double chi = min_det > 0 ? 0.5 * (min_det + root) : 0.5 * epsilon * epsilon / (root - min_det);
  const double mu = (1. - s) * chi;
  return min_det < mu ? 2. * std::sqrt(mu * (mu - min_det)) : 1e-10;
}

} // namespace internal

/// \ingroup PkgMeccano3Stages
/// Untangles the mesh (`points`, `tetrahedra`, positively oriented when valid) by moving the FREE
/// vertices near its inverted tetrahedra all at once. Each tetrahedron t has a reference, its own
/// shape at `reference` (for the meccano, its tetrahedron in the box), scaled so that the region's
/// reference volume is its current volume; J_t is the Jacobian of the affine map from the reference
/// to the current tetrahedron and D_t = det J_t. The energy
///   E = sum_t vol_t ((1 - theta) |J_t|_F^2 / chi(D_t)^(2/3) + theta (D_t^2 + 1) / chi(D_t)),
///   chi(D) = (D + sqrt(eps^2 + D^2)) / 2 > 0,
/// is minimized by L-BFGS for a sequence of eps: eps = 1 first, then after each solve, with
/// s = max(1 - E / E_before, 0.1) and mu = (1 - s) chi(D_min), eps = 2 sqrt(mu (mu - D_min)) if
/// D_min < mu, else 1e-10. It stops as soon as the region is untangled, or after `max_solves` solves.
/// The result does not depend on the number of threads.
inline Global_untangling_report untangle_globally(std::vector<std::array<double, 3>>& points,
                                                  const std::vector<std::array<std::uint32_t, 4>>& tetrahedra,
                                                  const std::vector<Vertex_freedom>& freedom,
                                                  const std::vector<std::array<double, 3>>& reference,
                                                  const Global_untangling_options& options = Global_untangling_options())
{
  using namespace internal;
  const auto start = std::chrono::steady_clock::now();
  Global_untangling_report report;
  const Untangling_region region = untangling_region(points, tetrahedra, freedom, options.rings);
  const std::vector<std::uint32_t>& free_vertices = region.free_vertices;
  report.free_vertices = free_vertices.size();
  report.tetrahedra = region.tetrahedra.size();
  for(std::uint32_t t : region.tetrahedra) report.inverted_before += !(volume6(points, tetrahedra[t]) > 0);
  if(free_vertices.empty()) {
    report.inverted_after = report.inverted_before;
    return report;
  }

  // The reference scaled to the region's current volume (or its absolute volume if that is not
  // positive), so that D = 1 is the size the region has.
  double current = 0, absolute = 0, wanted = 0;
  for(std::uint32_t t : region.tetrahedra) {
    const double v = volume6(points, tetrahedra[t]);
    current += v;
    absolute += std::abs(v);
    wanted += volume6(reference, tetrahedra[t]);
  }
  const double scale = std::cbrt((current > 0 ? current : absolute) / wanted);
  std::vector<Vec3> scaled(reference);
  for(Vec3& p : scaled) p = scale * p;
  Foldover_free_energy energy(tetrahedra, scaled, region.tetrahedra, region.unknown, options.theta);

  // The unknowns' coordinates, 3 per free vertex.
  std::vector<Vec3> trial = points;
  auto set = [&](const std::vector<double>& x, std::vector<Vec3>& p) {
    for(std::size_t i = 0; i < free_vertices.size(); ++i) p[free_vertices[i]] = {x[3 * i], x[3 * i + 1], x[3 * i + 2]};
  };
  double evaluations = 0;
  auto evaluate = [&](const std::vector<double>& x, std::vector<double>& g) {
    evaluations += double(region.tetrahedra.size());
    set(x, trial);
    std::fill(g.begin(), g.end(), 0.);
    return energy(trial, &g);
  };
  auto within_budget = [&] { return evaluations < options.max_tetrahedron_evaluations; };
  std::vector<double> x(3 * free_vertices.size()), scratch(x.size());
  for(std::size_t i = 0; i < free_vertices.size(); ++i)
    for(int k = 0; k < 3; ++k) x[3 * i + k] = points[free_vertices[i]][k];

  double min_det = 0;
  std::size_t inverted = energy.determinants(trial, min_det);
  while(inverted > 0 && report.solves < options.max_solves && within_budget()) {
    ++report.solves;
    const double before = evaluate(x, scratch);
    const double after = minimize_lbfgs(x, evaluate, within_budget, options, report.iterations);
    set(x, trial);
    inverted = energy.determinants(trial, min_det);
    energy.epsilon = lowered_epsilon(energy.epsilon, min_det, std::max(1. - after / before, 0.1));
  }
  // Kept only if it untangled more than it tangled.
  std::size_t after = 0;
  for(std::uint32_t t : region.tetrahedra) after += !(volume6(trial, tetrahedra[t]) > 0);
  if(after < report.inverted_before) {
    points = trial;
    report.inverted_after = after;
  } else {
    report.inverted_after = report.inverted_before;
  }
  report.min_determinant = min_det;
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return report;
}

} // namespace Meccano_3
} // namespace CGAL

#endif // CGAL_MECCANO_3_UNTANGLE_GLOBALLY_H
