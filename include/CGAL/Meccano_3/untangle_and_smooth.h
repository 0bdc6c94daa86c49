// Copyright (c) 2026 The Meccano_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Simultaneous untangling and smoothing of tetrahedral meshes (Escobar, Rodriguez, Montenegro, Montero,
// Gonzalez-Yuste 2003): each free vertex minimizes, over its star, the sum of the inverse mean ratios
// computed with a modified determinant that stays positive on tangled meshes, so one objective both
// untangles and improves the quality.

#ifndef CGAL_MECCANO_3_UNTANGLE_AND_SMOOTH_H
#define CGAL_MECCANO_3_UNTANGLE_AND_SMOOTH_H

#include <CGAL/Meccano_3/internal/flat_mesh.h>
#include <CGAL/Meccano_3/internal/vec3.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace CGAL {
namespace Meccano_3 {

/// \ingroup PkgMeccano3Ref
/// How each vertex may move during `untangle_and_smooth()`.
enum class Vertex_freedom : std::uint8_t
{
  FIXED = 0,   ///< does not move
  SLIDING = 1, ///< moves on a surface through the sliding constraint's local coordinates
  FREE = 3     ///< moves in space
};

/// \ingroup PkgMeccano3Ref
/// Options of `untangle_and_smooth()`.
struct Untangling_options
{
  int max_sweeps = 30;          ///< Gauss-Seidel sweeps
  /// The first sweeps move every movable vertex; the later ones only the vertices of tetrahedra
  /// that are inverted or of quality below `active_quality`, where the work is.
  int full_sweeps = 3;
  /// In the full sweeps but the last, a free vertex with a valid star goes this many times its step
  /// from where it was (successive over-relaxation) when its star's objective stays below the
  /// starting one: smoothing a valid mesh from a whole distortion then converges in fewer sweeps (the
  /// last full sweep relaxes what was overshot). 1: off. `meccano_mesh_3()` leaves it off: on the
  /// armadillo 1.5 with a fourth full sweep raises the mean quality by 0.009, but on some hard
  /// models (tripod, beam) that other path ends in tangles that the later sweeps keep.
  double over_relaxation = 1.;
  double active_quality = 0.3;
  int newton_steps = 4;         ///< Newton iterations per vertex and sweep
  double power = 1.;            ///< p of the objective sum (eta)^p; larger weighs the worst tetrahedra more
  /// epsilon of the modified determinant, relative to the mean |sigma| of the vertex's star
  /// (delta = sqrt(epsilon (epsilon - sigma_min)) when sigma_min < epsilon).
  double relative_epsilon = 1e-2;
  /// Stop once `patience` sweeps in a row removed no inverted tetrahedron and raised the minimum and
  /// the mean quality by less than `stop_improvement` (after the full sweeps).
  double stop_improvement = 1e-3;
  int patience = 2;
  bool parallel = true;         ///< colour the vertices and move those of a colour in parallel (TBB)
};

/// \ingroup PkgMeccano3Ref
/// Figures of `untangle_and_smooth()`.
struct Untangling_report
{
  std::size_t inverted_before = 0, inverted_after = 0;
  double min_quality_before = 0, mean_quality_before = 0;
  double min_quality_after = 0, mean_quality_after = 0;
  int sweeps = 0;
  int colours = 0;
  std::vector<std::size_t> inverted_per_sweep;
  std::vector<double> min_quality_per_sweep;
  std::vector<std::size_t> moved_per_sweep; ///< vertices the sweep visited
  double seconds = 0;
};

/// \ingroup PkgMeccano3Ref
/// The sliding constraint of meshes without SLIDING vertices (they stay where they are).
struct No_sliding
{
  void tangent(std::uint32_t, std::array<double, 3>* J) const { J[0] = J[1] = {0., 0., 0.}; }
  bool move(std::uint32_t, double, double, std::array<double, 3>&) const { return false; }
  void take(std::uint32_t) const {}
  bool commit(std::uint32_t) const { return false; }
};

namespace internal {

// x^p, by products when p is a small whole number (the default powers), std::pow otherwise.
inline double power(double x, double p)
{
  if(!(p > 0 && p <= 16 && p == std::floor(p))) return std::pow(x, p);
  double result = x;
  for(int i = 1; i < int(p); ++i) result *= x;
  return result;
}

// The objective of one tetrahedron (a, b, c, x) in x, positively oriented when valid:
// eta = |S|^2 / (3 h(sigma)^(2/3)), S = A W^-1, with its gradient and Hessian in x.
// For the equilateral reference W, |S|^2 = |b - a|^2 + |2c - a - b|^2 / 3 + 3/2 |x - g|^2 (g the centroid
// of abc) and sigma = sqrt(2) ((b - a) x (c - a)).(x - a): both simple in x.
struct Tetrahedron_term
{
  Vec3 g, s;     // the face centroid, the gradient of sigma
  double c0, s0; // the constant part of |S|^2, sigma at x = g

  Tetrahedron_term(const Vec3& a, const Vec3& b, const Vec3& c)
  {
    g = (1. / 3.) * (a + b + c);
    const Vec3 n = cross(b - a, c - a);
    s = std::sqrt(2.) * n;
    s0 = dot(s, g - a);
    const Vec3 ab = b - a, m = 2. * c - a - b;
    c0 = dot(ab, ab) + dot(m, m) / 3.;
  }
  double sigma(const Vec3& x) const { return s0 + dot(s, x - g); }

  // Value; adds p-weighted gradient and Hessian when asked.
  double evaluate(const Vec3& x, double delta, double p, Vec3* gradient, double (*hessian)[3]) const
  {
    const Vec3 d = x - g;
    const double F = c0 + 1.5 * dot(d, d);
    const double sg = s0 + dot(s, d);
    // h(sigma) and its derivatives; h = sigma when delta = 0 (a valid star, the common case).
    double h = sg, h1 = 1., h2 = 0.;
    if(delta != 0.) {
      const double r = std::sqrt(sg * sg + 4. * delta * delta);
      h = sg > 0 ? 0.5 * (sg + r) : 2. * delta * delta / (r - sg); // no cancellation
      h1 = 0.5 * (1. + sg / r);
      h2 = 2. * delta * delta / (r * r * r);
    }
    if(!(h > 0)) return std::numeric_limits<double>::infinity();
    const double h13 = cube_root(h), inverse_h23 = 1. / (h13 * h13);
    const double eta = F * inverse_h23 / 3.; // F / D with D = 3 h^(2/3)
    const double value = p == 1. ? eta : power(eta, p);
    if(!gradient) return value;
    const double inverse_h13 = h13 * inverse_h23, inverse_D = inverse_h23 / 3.;
    const double dD = 2. * h1 * inverse_h13;                                   // times s
    const double ddD = 2. * inverse_h13 * (h2 - h1 * h1 * inverse_h13 * inverse_h23 / 3.); // times s s^T
    // grad eta = 3 d / D - F dD s / D^2
    const double a1 = inverse_h23, a2 = -F * dD * inverse_D * inverse_D;
    const Vec3 ge = a1 * d + a2 * s;
    // hess eta = 3 I / D - 3 (d s^T + s d^T) dD / D^2 + (2 F dD^2 / D^3 - F ddD / D^2) s s^T
    const double b1 = -3. * dD * inverse_D * inverse_D;
    const double b2 = F * inverse_D * inverse_D * (2. * dD * dD * inverse_D - ddD);
    const double w = p == 1. ? 1. : p * value / eta;
    const double w2 = p == 1. ? 0. : (p - 1.) * w / eta;
    for(int i = 0; i < 3; ++i) {
      (*gradient)[i] += w * ge[i];
      for(int j = i; j < 3; ++j) {
        const double hij = w * ((i == j ? a1 : 0.) + b1 * (d[i] * s[j] + s[i] * d[j]) + b2 * s[i] * s[j]) +
                           w2 * ge[i] * ge[j];
        hessian[i][j] += hij;
        if(j != i) hessian[j][i] += hij;
      }
    }
    return value;
  }
};

// Solves the symmetric 3x3 (or 2x2 when n = 2) system H d = -g, shifting H until it is positive
// definite (Levenberg style). Returns false when g vanishes.
inline bool newton_direction(double (*H)[3], const Vec3& g, int n, Vec3& d)
{
  double scale = 0;
  for(int i = 0; i < n; ++i) scale = std::max(scale, std::abs(H[i][i]));
  if(!(scale > 0)) return false;
  for(double shift = 0.; shift < 1e12 * scale; shift = shift == 0. ? 1e-8 * scale : shift * 10.) {
    double a[3][3];
    for(int i = 0; i < n; ++i)
      for(int j = 0; j < n; ++j) a[i][j] = H[i][j] + (i == j ? shift : 0.);
    // Cholesky
    double l[3][3] = {{0}};
    bool ok = true;
    for(int i = 0; i < n && ok; ++i)
      for(int j = 0; j <= i; ++j) {
        double sum = a[i][j];
        for(int k = 0; k < j; ++k) sum -= l[i][k] * l[j][k];
        if(i == j) {
          if(!(sum > 0)) {
            ok = false;
            break;
          }
          l[i][i] = std::sqrt(sum);
        } else {
          l[i][j] = sum / l[j][j];
        }
      }
    if(!ok) continue;
    double y[3];
    for(int i = 0; i < n; ++i) {
      double sum = -g[i];
      for(int k = 0; k < i; ++k) sum -= l[i][k] * y[k];
      y[i] = sum / l[i][i];
    }
    d = {0., 0., 0.};
    for(int i = n - 1; i >= 0; --i) {
      double sum = y[i];
      for(int k = i + 1; k < n; ++k) sum -= l[k][i] * d[k];
      d[i] = sum / l[i][i];
    }
    return true;
  }
  return false;
}

} // namespace internal

/// \ingroup PkgMeccano3Ref
/// Untangles and smooths the tetrahedral mesh (`points`, `tetrahedra` whose valid orientation is
/// positive): every vertex that is not FIXED moves to lower, over its star of m tetrahedra,
///   K(x) = sum_m ( |S_m|_F^2 / (3 h(sigma_m)^(2/3)) )^p,   S_m = A_m W^-1, sigma_m = det S_m,
///   h(sigma) = (sigma + sqrt(sigma^2 + 4 delta^2)) / 2,
/// where W is the equilateral tetrahedron, delta = sqrt(eps (eps - sigma_min)) when the star's smallest
/// sigma is below eps = `relative_epsilon` times its mean |sigma| (0 otherwise, when K is the sum of the
/// inverse mean ratios). h > 0 everywhere, so K is defined on tangled meshes and its minimum untangles
/// them. Each vertex takes damped Newton steps with a backtracking line search (analytic gradient and
/// Hessian) in Gauss-Seidel sweeps; vertices of one colour of a greedy colouring of the vertex graph are
/// independent and move in parallel, so the result does not depend on the number of threads.
///
/// SLIDING vertices move on a surface through `sliding`, a model with
///   `void tangent(std::uint32_t v, std::array<double,3> J[2])`: the derivatives of the vertex's
///     trial position along its two local coordinates (the second one zero for a vertex on a curve);
///   `bool move(std::uint32_t v, double du, double dv, std::array<double,3>& position)`: the position
///     after the displacement (du, dv) of the trial position's local coordinates, or false if it is
///     not allowed;
///   `void take(std::uint32_t v)`: the last position computed by `move` for v becomes its trial
///     position (at first, the trial position is the vertex's position);
///   `bool commit(std::uint32_t v)`: makes the trial position the vertex's position, or returns false
///     if it is refused after all (a costlier check) and takes the trial position back to the
///     vertex's position.
/// A sliding vertex's Newton steps are checked by `commit` once, at the end of its visit; only when
/// that fails does it take them again from where it was, with each step checked.
template <class Sliding = No_sliding>
Untangling_report untangle_and_smooth(std::vector<std::array<double, 3>>& points,
                                      const std::vector<std::array<std::uint32_t, 4>>& tetrahedra,
                                      const std::vector<Vertex_freedom>& freedom,
                                      const Untangling_options& options = Untangling_options(),
                                      Sliding* sliding = nullptr)
{
  using namespace internal;
  const auto start = std::chrono::steady_clock::now();
  Untangling_report report;
  const std::size_t n = points.size();

  // Stars: the tetrahedra around each vertex.
  const Vertex_stars stars(n, tetrahedra);
  const std::vector<std::size_t>& star_begin = stars.begin;
  const std::vector<std::uint32_t>& star = stars.star;

  // The even permutation of each tetrahedron that puts a given vertex last.
  static const int last[4][3] = {{1, 3, 2}, {0, 2, 3}, {0, 3, 1}, {0, 1, 2}};
  auto quality_of = [&](const std::array<std::uint32_t, 4>& t) {
    const Vec3 &a = points[t[0]], &b = points[t[1]], &c = points[t[2]], &d = points[t[3]];
    const Vec3 ab = b - a, ac = c - a, ad = d - a, bc = c - b, bd = d - b, cd = d - c;
    const double det = dot(ab, cross(ac, ad));
    const double squares = dot(ab, ab) + dot(ac, ac) + dot(ad, ad) + dot(bc, bc) + dot(bd, bd) + dot(cd, cd);
    const double q = squares > 0 ? 12. * cube_root(0.25 * det * det) / squares : 0.;
    return det > 0 ? q : -q;
  };
  auto for_each_vertex_or_tetrahedron = [&](std::size_t count, auto&& f) { for_each_index(count, f, options.parallel, 64); };

  // The quality of every tetrahedron, kept up to date after each sweep (only the stars of the
  // visited vertices change), and its summary, summed in a fixed order.
  std::vector<double> quality(tetrahedra.size());
  for_each_vertex_or_tetrahedron(tetrahedra.size(), [&](std::size_t t) { quality[t] = quality_of(tetrahedra[t]); });
  auto measure = [&](std::size_t& inverted, double& min_q, double& mean_q) {
    inverted = 0;
    min_q = INFINITY;
    double sum = 0;
    for(double q : quality) {
      inverted += !(q > 0);
      min_q = std::min(min_q, q);
      sum += q;
    }
    mean_q = tetrahedra.empty() ? 0. : sum / double(tetrahedra.size());
  };
  measure(report.inverted_before, report.min_quality_before, report.mean_quality_before);

  // Greedy colouring of the movable vertices: two vertices of a tetrahedron get different colours.
  std::vector<std::uint32_t> movable;
  for(std::uint32_t v = 0; v < n; ++v)
    if(freedom[v] != Vertex_freedom::FIXED && (freedom[v] != Vertex_freedom::SLIDING || sliding)) movable.push_back(v);
  std::vector<int> colour(n, -1);
  std::vector<std::vector<std::uint32_t>> classes;
  {
    // The smallest colour unused around v: from a bit set of the first 64 colours (the meshes here
    // need about 30), from the sorted colours beyond.
    std::vector<int> used;
    for(std::uint32_t v : movable) {
      std::uint64_t taken = 0;
      bool many = false;
      for(std::size_t k = star_begin[v]; k < star_begin[v + 1]; ++k)
        for(std::uint32_t w : tetrahedra[star[k]]) {
          const int u = colour[w];
          if(u >= 64) many = true;
          else if(u >= 0) taken |= std::uint64_t(1) << u;
        }
      int c = 0;
      while(c < 64 && (taken >> c & 1)) ++c;
      if(c == 64 && many) {
        used.clear();
        for(std::size_t k = star_begin[v]; k < star_begin[v + 1]; ++k)
          for(std::uint32_t w : tetrahedra[star[k]])
            if(colour[w] >= 64) used.push_back(colour[w]);
        std::sort(used.begin(), used.end());
        for(int u : used)
          if(u == c) ++c;
          else if(u > c) break;
      }
      colour[v] = c;
      if(int(classes.size()) <= c) classes.resize(c + 1);
      classes[c].push_back(v);
    }
  }
  report.colours = int(classes.size());

  const double p = options.power;
  double omega = 1.; // the over-relaxation of the current sweep
  auto optimize_vertex = [&](std::uint32_t v) {
    const std::size_t b = star_begin[v], e = star_begin[v + 1];
    if(b == e) return;
    // Terms of the star with v last; delta from the star's sigmas.
    thread_local std::vector<Tetrahedron_term> terms;
    terms.clear();
    double sigma_min = INFINITY, sigma_abs = 0;
    for(std::size_t k = b; k < e; ++k) {
      const auto& t = tetrahedra[star[k]];
      int at = 0;
      while(t[at] != v) ++at;
      terms.emplace_back(points[t[last[at][0]]], points[t[last[at][1]]], points[t[last[at][2]]]);
      const double sg = terms.back().sigma(points[v]);
      sigma_min = std::min(sigma_min, sg);
      sigma_abs += std::abs(sg);
    }
    const double eps = options.relative_epsilon * sigma_abs / double(e - b);
    // A step below a thousandth of the star's size (edge length ~ cbrt of the mean |sigma|) converges.
    const double converged_step_square = 1e-6 * std::cbrt(std::pow(sigma_abs / double(e - b), 2.));
    const double delta = sigma_min < eps ? std::sqrt(eps * (eps - sigma_min)) : 0.;
    auto objective = [&](const Vec3& x, Vec3* g, double (*H)[3]) {
      if(g) {
        *g = {0., 0., 0.};
        for(int i = 0; i < 3; ++i) H[i][0] = H[i][1] = H[i][2] = 0.;
      }
      double sum = 0;
      for(std::size_t k = 0; k < e - b; ++k) sum += terms[k].evaluate(x, delta, p, g, H);
      return sum;
    };
    const bool slides = freedom[v] == Vertex_freedom::SLIDING;
    const Vec3 start = points[v];
    Vec3 refused{NAN, NAN, NAN}; // the end of the steps the commit refused, not tried again
    double start_value = 0;
    // Newton steps from points[v]. A sliding vertex's steps are trial positions, each committed when
    // check_each (the line search goes on when a commit is refused).
    auto descend = [&](bool check_each) {
      for(int step = 0; step < options.newton_steps; ++step) {
        Vec3 g;
        double H[3][3];
        const double value = objective(points[v], &g, H);
        if(step == 0) start_value = value;
        Vec3 direction;
        Vec3 J[2];
        int dimension = 3;
        if(slides) {
          sliding->tangent(v, J);
          dimension = dot(J[1], J[1]) > 0 ? 2 : 1;
          // Gradient and Hessian in the local coordinates: J^T g, J^T H J.
          Vec3 gl{0., 0., 0.};
          double Hl[3][3] = {{0}};
          for(int i = 0; i < dimension; ++i) {
            gl[i] = dot(J[i], g);
            for(int j = 0; j < dimension; ++j) {
              const Vec3 HJ{dot(Vec3{H[0][0], H[0][1], H[0][2]}, J[j]), dot(Vec3{H[1][0], H[1][1], H[1][2]}, J[j]),
                            dot(Vec3{H[2][0], H[2][1], H[2][2]}, J[j])};
              Hl[i][j] = dot(J[i], HJ);
            }
          }
          if(dimension == 1) Hl[1][1] = 1.;
          if(!newton_direction(Hl, gl, dimension, direction)) break;
          if(dimension == 1) direction[1] = 0.;
        } else if(!newton_direction(H, g, 3, direction)) {
          break;
        }
        // Backtracking line search on the objective.
        double alpha = 1.;
        bool moved = false;
        Vec3 step_taken{0., 0., 0.};
        // Checked steps go down to an eighth of Newton's only: the vertex is then held by its check,
        // and shorter steps are not worth more checks.
        for(int k = 0; k < (check_each ? 4 : 12); ++k, alpha *= 0.5) {
          Vec3 x;
          if(slides) {
            if(!sliding->move(v, alpha * direction[0], alpha * direction[1], x)) continue;
          } else {
            x = points[v] + alpha * direction;
          }
          if(x == refused || !(objective(x, nullptr, nullptr) < value)) continue;
          if(slides) {
            sliding->take(v);
            if(check_each && !sliding->commit(v)) continue;
          }
          step_taken = x - points[v];
          points[v] = x;
          moved = true;
          break;
        }
        if(!moved || dot(step_taken, step_taken) < converged_step_square) break;
      }
    };
    descend(false);
    if(slides && points[v] != start && !sliding->commit(v)) {
      refused = points[v];
      points[v] = start;
      descend(true);
    }
    // Only where the star is valid (delta = 0: an inverted tetrahedron makes the objective
    // infinite), so that over-relaxation never works against the untangling.
    if(omega != 1. && !slides && delta == 0. && points[v] != start) {
      const Vec3 x = start + omega * (points[v] - start);
      if(objective(x, nullptr, nullptr) < start_value) points[v] = x;
    }
  };

  double min_q = report.min_quality_before, mean_q = report.mean_quality_before;
  std::size_t inverted = report.inverted_before;
  int stalled = 0;
  std::vector<char> active(n, 1);
  std::vector<std::uint32_t> batch, visited;
  for(report.sweeps = 0; report.sweeps < options.max_sweeps;) {
    const bool full = report.sweeps < options.full_sweeps;
    if(!full) {
      std::fill(active.begin(), active.end(), 0);
      for(std::size_t t = 0; t < tetrahedra.size(); ++t)
        if(quality[t] < options.active_quality)
          for(std::uint32_t v : tetrahedra[t]) active[v] = 1;
    }
    omega = report.sweeps + 1 < options.full_sweeps ? options.over_relaxation : 1.;
    ++report.sweeps;
    visited.clear();
    for(const auto& vertices : classes) {
      batch.clear();
      for(std::uint32_t v : vertices)
        if(active[v]) batch.push_back(v);
      visited.insert(visited.end(), batch.begin(), batch.end());
      for_each_vertex_or_tetrahedron(batch.size(), [&](std::size_t i) { optimize_vertex(batch[i]); });
    }
    if(full) {
      for_each_vertex_or_tetrahedron(tetrahedra.size(), [&](std::size_t t) { quality[t] = quality_of(tetrahedra[t]); });
    } else {
      for(std::uint32_t v : visited)
        for(std::size_t k = star_begin[v]; k < star_begin[v + 1]; ++k) quality[star[k]] = quality_of(tetrahedra[star[k]]);
    }
    const double previous_min = min_q, previous_mean = mean_q;
    const std::size_t previous_inverted = inverted;
    measure(inverted, min_q, mean_q);
    report.inverted_per_sweep.push_back(inverted);
    report.moved_per_sweep.push_back(visited.size());
    report.min_quality_per_sweep.push_back(min_q);
    const bool slow = inverted >= previous_inverted && min_q - previous_min < options.stop_improvement &&
                      mean_q - previous_mean < options.stop_improvement;
    stalled = report.sweeps > options.full_sweeps && slow ? stalled + 1 : 0;
    if(stalled >= options.patience) break;
  }
  report.inverted_after = inverted;
  report.min_quality_after = min_q;
  report.mean_quality_after = mean_q;
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return report;
}

} // namespace Meccano_3
} // namespace CGAL

#endif // CGAL_MECCANO_3_UNTANGLE_AND_SMOOTH_H
