// Copyright (c) 2026 The Meccano_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Simultaneous untangling and smoothing of tetrahedral meshes (Escobar, Rodriguez, Montenegro, Montero,
// Gonzalez-Yuste 2003): each free vertex minimizes, over its star, the sum of the inverse mean ratios
// computed with a modified determinant that stays positive on tangled meshes, so one objective both
// untangles and improves the quality.

#ifndef CGAL_MECCANO_3_UNTANGLE_AND_SMOOTH_H
#define CGAL_MECCANO_3_UNTANGLE_AND_SMOOTH_H

#include <CGAL/license/Meccano_3.h>

#include <CGAL/Meccano_3/Meccano_result.h>
#include <CGAL/Meccano_3/internal/flat_mesh.h>
#include <CGAL/Meccano_3/internal/tetrahedron.h>
#include <CGAL/Meccano_3/internal/vec3.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>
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
  /// Whether the full sweeps move the SLIDING vertices too. False: they move the FREE vertices, and
  /// the sliding ones only at the worst tetrahedra, as the later sweeps do (a sliding vertex's moves
  /// are checked against the surface, which costs several times its Newton steps).
  bool full_sweeps_slide = true;
  /// In the full sweeps but the last, a free vertex with a valid star goes this many times its step
  /// from where it was (successive over-relaxation) when its star's objective stays below the
  /// starting one: smoothing a valid mesh from a whole distortion then converges in fewer sweeps (the
  /// last full sweep relaxes what was overshot). 1: off. `meccano_mesh_3()` leaves it off with the
  /// boundary fixed, where the mesh is still tangled (on some hard models the path it takes ends in
  /// tangles that the later sweeps keep), and sets it to 1.4 in the sliding's full sweeps, where the
  /// mesh is valid (figures in benchmark/Meccano_3/README.md).
  double over_relaxation = 1.;
  double active_quality = 0.3;
  int newton_steps = 4;         ///< Newton iterations per vertex and sweep
  double power = 1.;            ///< p of the objective sum (eta)^p; larger weighs the worst tetrahedra more
  /// epsilon of the modified determinant, relative to the mean |sigma| of the vertex's star
  /// (delta = sqrt(epsilon (epsilon - sigma_min)) when sigma_min < epsilon).
  double relative_epsilon = 1e-2;
  /// A vertex whose star is valid moves only where it stays valid, to lower the plain sum of its
  /// inverse mean ratios to the power p (delta = 0 there). False: the regularization acts on a valid
  /// star too once its smallest sigma is below epsilon, which lets a tetrahedron pass through flat
  /// while a mesh is being untangled, but on a valid mesh makes a small tetrahedron look better than
  /// it is, so that steps (a high power's most) flatten or invert it.
  bool keep_valid = false;
  /// Where a vertex's star still holds an inverted tetrahedron far smaller than the others (its
  /// |sigma| below a tenth of epsilon: the regularization hides its sign), epsilon is lowered to its
  /// scale, by a factor of 1000 at most each time, up to this many times per visit, as the global
  /// untangler lowers it (Garanzha et al.). The meccano mesher doubles it when the sweeps stall on
  /// tangles: the smaller tetrahedra are reached then, and only then.
  int epsilon_lowerings = 3;
  /// Stop once `patience` sweeps in a row removed no inverted tetrahedron and raised the minimum and
  /// the mean quality by less than `stop_improvement` (after the full sweeps).
  double stop_improvement = 1e-3;
  int patience = 2;
  /// The run stops after the sweep in which it has visited this many vertices in all (a bound on its
  /// work that does not depend on the number of threads).
  double max_visits = std::numeric_limits<double>::infinity();
  /// Checked before every sweep: the run stops when it returns true (the caller wants to stop).
  std::function<bool()> stop_requested;
  bool parallel = true;         ///< colour the vertices and move those of a colour in parallel (TBB)
};

/// \ingroup PkgMeccano3Stages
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

// x^(-1/3) for a positive normal x without a division: a first guess from the bits (within 3.5%),
// then four Newton steps (within 1e-15).
inline double inverse_cube_root(double x)
{
  std::uint64_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  bits = 0x553EF00000000000ull - bits / 3;
  double y;
  std::memcpy(&y, &bits, sizeof y);
  const double third_x = x / 3.;
  for(int i = 0; i < 4; ++i) y *= 4. / 3. - third_x * (y * y * y);
  return y;
}

// The objective over the star of a vertex x, one term per tetrahedron (a, b, c, x) positively
// oriented when valid: eta = |S|^2 / (3 h(sigma)^(2/3)), S = A W^-1, with its gradient and Hessian in x.
// For the equilateral reference W, |S|^2 = |b - a|^2 + |2c - a - b|^2 / 3 + 3/2 |x - g|^2 (g the centroid
// of abc) and sigma = sqrt(2) ((b - a) x (c - a)).(x - a): both simple in x. The terms are stored by
// component and evaluated in loops without branches, so that the terms' roots overlap in the pipeline.
class Star_objective
{
public:
  void clear() { n_ = 0; }
  std::size_t size() const { return n_; }
  // A term, from the face (a, b, c) opposite the vertex.
  void add(const Vec3& a, const Vec3& b, const Vec3& c)
  {
    if(n_ == g_[0].size())
      for(auto* v : {&g_[0], &g_[1], &g_[2], &s_[0], &s_[1], &s_[2], &c0_, &s0_, &F_, &h_, &h1_, &h2_}) v->resize(2 * n_ + 16);
    const Vec3 g = (1. / 3.) * (a + b + c);
    const Vec3 s = std::sqrt(2.) * cross(b - a, c - a);
    const Vec3 ab = b - a, m = 2. * c - a - b;
    for(int i = 0; i < 3; ++i) {
      g_[i][n_] = g[i];
      s_[i][n_] = s[i];
    }
    s0_[n_] = dot(s, g - a);
    c0_[n_] = dot(ab, ab) + dot(m, m) / 3.;
    ++n_;
  }
  double sigma(std::size_t k, const Vec3& x) const
  {
    return s0_[k] + s_[0][k] * (x[0] - g_[0][k]) + s_[1][k] * (x[1] - g_[1][k]) + s_[2][k] * (x[2] - g_[2][k]);
  }

  // The value at x; with `gradient`, adds the gradient and the Hessian there too.
  double operator()(const Vec3& x, double delta, double p, Vec3* gradient = nullptr, double (*hessian)[3] = nullptr)
  {
    if(!modified_determinants(x, delta, gradient != nullptr)) return std::numeric_limits<double>::infinity();
    if(p == 1.) return gradient ? sum<true, true>(x, p, gradient, hessian) : sum<true, false>(x, p, gradient, hessian);
    return gradient ? sum<false, true>(x, p, gradient, hessian) : sum<false, false>(x, p, gradient, hessian);
  }

private:
  // |S|^2 and h(sigma) of every term (and h', h'' when asked); false when an h is not positive.
  bool modified_determinants(const Vec3& x, double delta, bool derivatives)
  {
    double h_low = INFINITY, h_high = 0;
    for(std::size_t k = 0; k < n_; ++k) {
      const double dx = x[0] - g_[0][k], dy = x[1] - g_[1][k], dz = x[2] - g_[2][k];
      F_[k] = c0_[k] + 1.5 * (dx * dx + dy * dy + dz * dz);
      h_[k] = s0_[k] + s_[0][k] * dx + s_[1][k] * dy + s_[2][k] * dz;
    }
    // h(sigma) = sigma when delta = 0 (a valid star, the common case).
    if(delta != 0.) {
      const double dd = 4. * delta * delta;
      for(std::size_t k = 0; k < n_; ++k) {
        const double sg = h_[k], r = std::sqrt(sg * sg + dd);
        h_[k] = sg > 0 ? 0.5 * (sg + r) : 0.5 * dd / (r - sg); // no cancellation
        if(derivatives) {
          h1_[k] = 0.5 * (1. + sg / r);
          h2_[k] = 0.5 * dd / (r * r * r);
        }
      }
    } else if(derivatives) {
      std::fill(h1_.begin(), h1_.begin() + n_, 1.);
      std::fill(h2_.begin(), h2_.begin() + n_, 0.);
    }
    for(std::size_t k = 0; k < n_; ++k) {
      h_low = std::min(h_low, h_[k]);
      h_high = std::max(h_high, h_[k]);
    }
    in_range_ = h_low > 1e-300 && h_high < 1e300; // of inverse_cube_root()
    return h_low > 0;
  }

  template <bool unit_power, bool derivatives>
  double sum(const Vec3& x, double p, Vec3* gradient, double (*hessian)[3]) const
  {
    double value = 0, g0 = 0, g1 = 0, g2 = 0, H00 = 0, H01 = 0, H02 = 0, H11 = 0, H12 = 0, H22 = 0;
    for(std::size_t k = 0; k < n_; ++k) {
      const double r = in_range_ ? inverse_cube_root(h_[k]) : 1. / std::cbrt(h_[k]), inverse_h23 = r * r, F = F_[k];
      const double eta = F * inverse_h23 / 3.; // F / D with D = 3 h^(2/3)
      const double term = unit_power ? eta : power(eta, p);
      value += term;
      if(!derivatives) continue;
      const double d[3] = {x[0] - g_[0][k], x[1] - g_[1][k], x[2] - g_[2][k]};
      const double s[3] = {s_[0][k], s_[1][k], s_[2][k]};
      const double h1 = h1_[k], h2 = h2_[k], inverse_h = inverse_h23 * r, inverse_D = inverse_h23 / 3.;
      const double dD = 2. * h1 * r;                                   // times s
      const double ddD = 2. * r * (h2 - h1 * h1 * inverse_h / 3.);     // times s s^T
      // grad eta = 3 d / D - F dD s / D^2
      const double a1 = inverse_h23, a2 = -F * dD * inverse_D * inverse_D;
      const double ge[3] = {a1 * d[0] + a2 * s[0], a1 * d[1] + a2 * s[1], a1 * d[2] + a2 * s[2]};
      // hess eta = 3 I / D - 3 (d s^T + s d^T) dD / D^2 + (2 F dD^2 / D^3 - F ddD / D^2) s s^T
      const double b1 = -3. * dD * inverse_D * inverse_D;
      const double b2 = F * inverse_D * inverse_D * (2. * dD * dD * inverse_D - ddD);
      const double w = unit_power ? 1. : p * term / eta;
      const double w2 = unit_power ? 0. : (p - 1.) * w / eta;
      auto entry = [&](int i, int j) {
        return w * ((i == j ? a1 : 0.) + b1 * (d[i] * s[j] + s[i] * d[j]) + b2 * s[i] * s[j]) + w2 * ge[i] * ge[j];
      };
      g0 += w * ge[0];
      g1 += w * ge[1];
      g2 += w * ge[2];
      H00 += entry(0, 0);
      H01 += entry(0, 1);
      H02 += entry(0, 2);
      H11 += entry(1, 1);
      H12 += entry(1, 2);
      H22 += entry(2, 2);
    }
    if(derivatives) {
      *gradient = {(*gradient)[0] + g0, (*gradient)[1] + g1, (*gradient)[2] + g2};
      hessian[0][0] += H00;
      hessian[0][1] += H01;
      hessian[0][2] += H02;
      hessian[1][0] += H01;
      hessian[1][1] += H11;
      hessian[1][2] += H12;
      hessian[2][0] += H02;
      hessian[2][1] += H12;
      hessian[2][2] += H22;
    }
    return value;
  }

  std::size_t n_ = 0;
  bool in_range_ = true;
  std::array<std::vector<double>, 3> g_, s_; // the face centroid, the gradient of sigma
  std::vector<double> c0_, s0_;              // the constant part of |S|^2, sigma at x = g
  std::vector<double> F_, h_, h1_, h2_;      // at the point evaluated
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

/// \ingroup PkgMeccano3Stages
/// What `untangle_and_smooth()` builds on a mesh (its vertex stars, the colouring of its movable
/// vertices, the quality of every tetrahedron) kept from one `run()` to the next, so that runs with
/// other options over the same vertices (sweeps with a higher power after the first ones, say) do
/// not build it again. The points and tetrahedra are held by reference; between two runs, the
/// points may change only through `run()`.
template <class Sliding = No_sliding>
class Untangler
{
  using Tetrahedron = std::array<std::uint32_t, 4>;
  using Vec3 = internal::Vec3;

public:
  Untangler(std::vector<std::array<double, 3>>& points, const std::vector<std::array<std::uint32_t, 4>>& tetrahedra,
            const std::vector<Vertex_freedom>& freedom, Sliding* sliding = nullptr)
    : points_(points), tetrahedra_(tetrahedra), freedom_(freedom), sliding_(sliding), stars_(points.size(), tetrahedra)
  {
    for(std::uint32_t v = 0; v < points.size(); ++v)
      if(freedom[v] != Vertex_freedom::FIXED && (freedom[v] != Vertex_freedom::SLIDING || sliding)) movable_.push_back(v);
    colour_movable_vertices();
  }

  /// Untangles and smooths, as `untangle_and_smooth()` does.
  Untangling_report run(const Untangling_options& options = Untangling_options())
  {
    const auto start = std::chrono::steady_clock::now();
    Untangling_report report;
    if(quality_.size() != tetrahedra_.size()) {
      quality_.resize(tetrahedra_.size());
      for_each(tetrahedra_.size(), options, [&](std::size_t t) { quality_[t] = signed_quality(tetrahedra_[t]); });
    }
    Quality_summary now = summary(options.parallel);
    report.inverted_before = now.inverted;
    report.min_quality_before = now.min;
    report.mean_quality_before = now.mean;
    report.colours = int(classes_.size());
    int stalled = 0;
    double visits = 0;
    active_.assign(points_.size(), 1);
    for(report.sweeps = 0; report.sweeps < options.max_sweeps && visits < options.max_visits &&
                           !(options.stop_requested && options.stop_requested());) {
      const bool full = report.sweeps < options.full_sweeps;
      if(!full || !options.full_sweeps_slide) mark_active(full, options.active_quality);
      // The over-relaxation of the sweep: in the full sweeps but the last.
      const double omega = report.sweeps + 1 < options.full_sweeps ? options.over_relaxation : 1.;
      ++report.sweeps;
      sweep(options, omega);
      update_qualities(full, options);
      const Quality_summary previous = now;
      now = summary(options.parallel);
      report.inverted_per_sweep.push_back(now.inverted);
      report.moved_per_sweep.push_back(visited_.size());
      visits += double(visited_.size());
      report.min_quality_per_sweep.push_back(now.min);
      const bool slow = now.inverted >= previous.inverted && now.min - previous.min < options.stop_improvement &&
                        now.mean - previous.mean < options.stop_improvement;
      stalled = report.sweeps > options.full_sweeps && slow ? stalled + 1 : 0;
      if(stalled >= options.patience) break;
    }
    report.inverted_after = now.inverted;
    report.min_quality_after = now.min;
    report.mean_quality_after = now.mean;
    report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return report;
  }

private:
  struct Quality_summary
  {
    std::size_t inverted = 0;
    double min = INFINITY, mean = 0;
  };

  // What one visit of a vertex works with: the terms of its star (v last in each tetrahedron) and
  // the regularization of the objective.
  struct Visit
  {
    std::uint32_t v;
    internal::Star_objective& terms;
    double p, eps, delta;
    bool slides;
    double converged_step_square; // a step shorter than this converges
    Vec3 refused{{NAN, NAN, NAN}}; // the end of the steps the commit refused, not tried again
    double start_value = 0;

    double objective(const Vec3& x, Vec3* g, double (*H)[3]) const
    {
      if(g) {
        *g = {0., 0., 0.};
        for(int i = 0; i < 3; ++i) H[i][0] = H[i][1] = H[i][2] = 0.;
      }
      return terms(x, delta, p, g, H);
    }
  };

  template <class F>
  static void for_each(std::size_t count, const Untangling_options& options, F&& f)
  {
    internal::for_each_index(count, f, options.parallel, 64);
  }

  // Greedy colouring of the movable vertices: two vertices of a tetrahedron get different colours.
  void colour_movable_vertices()
  {
    const std::vector<std::size_t>& star_begin = stars_.begin;
    const std::vector<std::uint32_t>& star = stars_.star;
    std::vector<int> colour(points_.size(), -1);
    // The smallest colour unused around v: from a bit set of the first 64 colours (the meshes here
    // need about 30), from the sorted colours beyond.
    std::vector<int> used;
    for(std::uint32_t v : movable_) {
      std::uint64_t taken = 0;
      bool many = false;
      for(std::size_t k = star_begin[v]; k < star_begin[v + 1]; ++k)
        for(std::uint32_t w : tetrahedra_[star[k]]) {
          const int u = colour[w];
          if(u >= 64) many = true;
          else if(u >= 0) taken |= std::uint64_t(1) << u;
        }
      int c = 0;
      while(c < 64 && (taken >> c & 1)) ++c;
      if(c == 64 && many) {
        used.clear();
        for(std::size_t k = star_begin[v]; k < star_begin[v + 1]; ++k)
          for(std::uint32_t w : tetrahedra_[star[k]])
            if(colour[w] >= 64) used.push_back(colour[w]);
        std::sort(used.begin(), used.end());
        for(int u : used)
          if(u == c) ++c;
          else if(u > c) break;
      }
      colour[v] = c;
      if(int(classes_.size()) <= c) classes_.resize(c + 1);
      classes_[c].push_back(v);
    }
  }

  // The mean ratio, negative when the tetrahedron is inverted.
  double signed_quality(const Tetrahedron& t) const
  {
    return internal::signed_mean_ratio(points_[t[0]], points_[t[1]], points_[t[2]], points_[t[3]]);
  }

  // The inverted count, the minimum and the mean of the qualities: over blocks of a fixed size in
  // parallel, then over the blocks in order, so that the sum is the same with any number of threads.
  Quality_summary summary(bool parallel) const
  {
    const std::size_t block = 1024, blocks = (tetrahedra_.size() + block - 1) / block;
    std::vector<Quality_summary> of_block(blocks);
    internal::for_each_index(blocks, [&](std::size_t i) {
      Quality_summary s;
      for(std::size_t t = i * block; t < std::min(tetrahedra_.size(), (i + 1) * block); ++t) {
        s.inverted += !(quality_[t] > 0);
        s.min = std::min(s.min, quality_[t]);
        s.mean += quality_[t];
      }
      of_block[i] = s;
    }, parallel, 1);
    Quality_summary all;
    double sum = 0;
    for(const Quality_summary& s : of_block) {
      all.inverted += s.inverted;
      all.min = std::min(all.min, s.min);
      sum += s.mean;
    }
    all.mean = tetrahedra_.empty() ? 0. : sum / double(tetrahedra_.size());
    return all;
  }

  // The vertices of the worst tetrahedra, from one pass over the qualities; in a full sweep, every
  // free vertex besides.
  void mark_active(bool full, double active_quality)
  {
    std::fill(active_.begin(), active_.end(), 0);
    for(std::size_t t = 0; t < tetrahedra_.size(); ++t)
      if(quality_[t] < active_quality)
        for(std::uint32_t v : tetrahedra_[t]) active_[v] = 1;
    if(full)
      for(std::uint32_t v : movable_)
        if(freedom_[v] == Vertex_freedom::FREE) active_[v] = 1;
  }

  // Visits the active vertices colour by colour, those of a colour in parallel; they go to visited_.
  void sweep(const Untangling_options& options, double omega)
  {
    visited_.clear();
    for(const auto& vertices : classes_) {
      batch_.clear();
      for(std::uint32_t v : vertices)
        if(active_[v]) batch_.push_back(v);
      visited_.insert(visited_.end(), batch_.begin(), batch_.end());
      for_each(batch_.size(), options, [&](std::size_t i) { optimize_vertex(batch_[i], options, omega); });
    }
  }

  // The qualities after a sweep: of every tetrahedron after a full one, else of the stars of the
  // visited vertices, each tetrahedron once.
  void update_qualities(bool full, const Untangling_options& options)
  {
    if(full) {
      for_each(tetrahedra_.size(), options, [&](std::size_t t) { quality_[t] = signed_quality(tetrahedra_[t]); });
      return;
    }
    if(tetrahedron_stamp_.size() != tetrahedra_.size()) tetrahedron_stamp_.assign(tetrahedra_.size(), 0);
    touched_.clear();
    ++stamp_;
    for(std::uint32_t v : visited_)
      for(std::size_t k = stars_.begin[v]; k < stars_.begin[v + 1]; ++k)
        if(tetrahedron_stamp_[stars_.star[k]] != stamp_) {
          tetrahedron_stamp_[stars_.star[k]] = stamp_;
          touched_.push_back(stars_.star[k]);
        }
    for_each(touched_.size(), options, [&](std::size_t i) { quality_[touched_[i]] = signed_quality(tetrahedra_[touched_[i]]); });
  }

  // One visit of v: Newton steps on its star's objective, with epsilon lowered where a tiny
  // tetrahedron is left inverted, then the over-relaxation `omega` where the star is valid.
  void optimize_vertex(std::uint32_t v, const Untangling_options& options, double omega)
  {
    using namespace internal;
    // The even permutation of each tetrahedron that puts a given vertex last.
    static const int last[4][3] = {{1, 3, 2}, {0, 2, 3}, {0, 3, 1}, {0, 1, 2}};
    const std::size_t b = stars_.begin[v], e = stars_.begin[v + 1];
    if(b == e) return;
    thread_local Star_objective terms;
    terms.clear();
    double sigma_min = INFINITY, sigma_abs = 0;
    for(std::size_t k = b; k < e; ++k) {
      const auto& t = tetrahedra_[stars_.star[k]];
      int at = 0;
      while(t[at] != v) ++at;
      terms.add(points_[t[last[at][0]]], points_[t[last[at][1]]], points_[t[last[at][2]]]);
      const double sg = terms.sigma(k - b, points_[v]);
      sigma_min = std::min(sigma_min, sg);
      sigma_abs += std::abs(sg);
    }
    const double eps = options.relative_epsilon * sigma_abs / double(e - b);
    // A step below a thousandth of the star's size (edge length ~ cbrt of the mean |sigma|) converges.
    const bool regularized = sigma_min < eps && !(options.keep_valid && sigma_min > 0);
    Visit visit{v, terms, options.power, eps, regularized ? std::sqrt(eps * (eps - sigma_min)) : 0.,
                freedom_[v] == Vertex_freedom::SLIDING, 1e-6 * std::cbrt(std::pow(sigma_abs / double(e - b), 2.))};
    const Vec3 start = points_[v];
    descend(visit, false, options.newton_steps);
    if(visit.slides && points_[v] != start && !sliding_->commit(v)) {
      visit.refused = points_[v];
      points_[v] = start;
      descend(visit, true, options.newton_steps);
    }
    // A tetrahedron far smaller than its neighbours, still inverted: the objective with this epsilon
    // hardly sees its sign (h is nearly delta around 0). Lower epsilon to its scale, as the global
    // untangler does (Garanzha et al.), and descend again.
    for(int lowering = 0; lowering < options.epsilon_lowerings; ++lowering) {
      double s_min = INFINITY;
      for(std::size_t k = b; k < e; ++k) s_min = std::min(s_min, terms.sigma(k - b, points_[v]));
      if(s_min > 0 || !(-s_min < 0.1 * visit.eps)) break;
      visit.eps = std::max(-s_min, 1e-3 * visit.eps);
      visit.delta = std::sqrt(visit.eps * (visit.eps - s_min));
      descend(visit, visit.slides, options.newton_steps); // a sliding vertex's steps each checked on the surface
    }
    // Only where the star is valid (delta = 0: an inverted tetrahedron makes the objective
    // infinite), so that over-relaxation never works against the untangling.
    if(omega != 1. && !visit.slides && visit.delta == 0. && points_[v] != start) {
      const Vec3 x = start + omega * (points_[v] - start);
      if(visit.objective(x, nullptr, nullptr) < visit.start_value) points_[v] = x;
    }
  }

  // Newton steps from the vertex's position, each with a backtracking line search. A sliding vertex's
  // steps are trial positions, each committed when `check_each` (the line search goes on when a
  // commit is refused).
  void descend(Visit& visit, bool check_each, int newton_steps)
  {
    using namespace internal;
    const std::uint32_t v = visit.v;
    for(int step = 0; step < newton_steps; ++step) {
      Vec3 g;
      double H[3][3];
      const double value = visit.objective(points_[v], &g, H);
      if(step == 0) visit.start_value = value;
      Vec3 direction;
      if(!(visit.slides ? sliding_direction(v, g, H, direction) : newton_direction(H, g, 3, direction))) break;
      double alpha = 1.;
      bool moved = false;
      Vec3 step_taken{0., 0., 0.};
      // Checked steps go down to an eighth of Newton's only: the vertex is then held by its check,
      // and shorter steps are not worth more checks.
      for(int k = 0; k < (check_each ? 4 : 12); ++k, alpha *= 0.5) {
        Vec3 x;
        if(visit.slides) {
          if(!sliding_->move(v, alpha * direction[0], alpha * direction[1], x)) continue;
        } else {
          x = points_[v] + alpha * direction;
        }
        if(x == visit.refused || !(visit.objective(x, nullptr, nullptr) < value)) continue;
        if(visit.slides) {
          sliding_->take(v);
          if(check_each && !sliding_->commit(v)) continue;
        }
        step_taken = x - points_[v];
        points_[v] = x;
        moved = true;
        break;
      }
      if(!moved || dot(step_taken, step_taken) < visit.converged_step_square) break;
    }
  }

  // The Newton direction of a sliding vertex in its local coordinates: from the gradient J^T g and
  // the Hessian J^T H J along the derivatives J of its position (one of them zero on a curve).
  bool sliding_direction(std::uint32_t v, const Vec3& g, double (*H)[3], Vec3& direction) const
  {
    using namespace internal;
    Vec3 J[2];
    sliding_->tangent(v, J);
    const int dimension = dot(J[1], J[1]) > 0 ? 2 : 1;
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
    if(!newton_direction(Hl, gl, dimension, direction)) return false;
    if(dimension == 1) direction[1] = 0.;
    return true;
  }

  std::vector<std::array<double, 3>>& points_;
  const std::vector<std::array<std::uint32_t, 4>>& tetrahedra_;
  const std::vector<Vertex_freedom> freedom_;
  Sliding* const sliding_;
  const internal::Vertex_stars stars_;
  std::vector<std::uint32_t> movable_;
  std::vector<std::vector<std::uint32_t>> classes_; // the movable vertices by colour
  std::vector<double> quality_;                     // of every tetrahedron, from the first run on
  // The sweeps' working sets: the vertices to visit, those of a colour, those visited; the
  // tetrahedra whose quality changed, found by a stamp.
  std::vector<char> active_;
  std::vector<std::uint32_t> batch_, visited_, touched_;
  std::vector<int> tetrahedron_stamp_;
  int stamp_ = 0;
};

/// \ingroup PkgMeccano3Ref
/// Untangles and smooths the tetrahedral mesh (`points`, `tetrahedra` whose valid orientation is
/// positive): every vertex that is not FIXED moves to lower, over its star of m tetrahedra,
///   K(x) = sum_m ( |S_m|_F^2 / (3 h(sigma_m)^(2/3)) )^p,   S_m = A_m W^-1, sigma_m = det S_m,
///   h(sigma) = (sigma + sqrt(sigma^2 + 4 delta^2)) / 2,
/// where W is the equilateral tetrahedron, delta = sqrt(eps (eps - sigma_min)) when the star's smallest
/// sigma is below eps = `relative_epsilon` times its mean |sigma| (0 otherwise, and on a valid star
/// with `keep_valid`: K is then the sum of the inverse mean ratios, infinite where a tetrahedron is
/// inverted, so the star stays valid). h > 0 everywhere, so K is defined on tangled meshes and its
/// minimum untangles them. Each vertex takes damped Newton steps with a backtracking line search (analytic gradient and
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
  const auto start = std::chrono::steady_clock::now();
  Untangling_report report = Untangler<Sliding>(points, tetrahedra, freedom, sliding).run(options);
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return report;
}

} // namespace Meccano_3
} // namespace CGAL

#endif // CGAL_MECCANO_3_UNTANGLE_AND_SMOOTH_H
