// Copyright (c) 2026 The Meccano_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Simultaneous untangling and smoothing on hand-made tangled meshes.

#include <CGAL/Meccano_3/mesh_quality.h>
#include <CGAL/Meccano_3/untangle_and_smooth.h>
#include <CGAL/Meccano_3/untangle_globally.h>

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <map>
#include <set>

namespace {

namespace M3 = CGAL::Meccano_3;
using Vec3 = std::array<double, 3>;
using Tet = std::array<std::uint32_t, 4>;

// The Kuhn triangulation of an n x n x n grid of unit cubes, positively oriented.
struct Grid
{
  std::vector<Vec3> points;
  std::vector<Tet> tetrahedra;
  std::vector<char> boundary;
  std::size_t n;

  explicit Grid(std::size_t size) : n(size)
  {
    auto id = [&](std::size_t i, std::size_t j, std::size_t k) { return std::uint32_t((k * (n + 1) + j) * (n + 1) + i); };
    for(std::size_t k = 0; k <= n; ++k)
      for(std::size_t j = 0; j <= n; ++j)
        for(std::size_t i = 0; i <= n; ++i) {
          points.push_back({double(i), double(j), double(k)});
          boundary.push_back(i == 0 || j == 0 || k == 0 || i == n || j == n || k == n);
        }
    const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
    for(std::size_t k = 0; k < n; ++k)
      for(std::size_t j = 0; j < n; ++j)
        for(std::size_t i = 0; i < n; ++i)
          for(const auto& p : perms) {
            std::size_t c[3] = {i, j, k}, a[3] = {i, j, k}, b[3] = {i, j, k};
            a[p[0]] += 1;
            a[p[1]] += 1;
            b[p[0]] += 1;
            Tet t{id(c[0], c[1], c[2]), id(i + 1, j + 1, k + 1), id(a[0], a[1], a[2]), id(b[0], b[1], b[2])};
            if(M3::mean_ratio(points[t[0]], points[t[1]], points[t[2]], points[t[3]]) < 0) std::swap(t[2], t[3]);
            tetrahedra.push_back(t);
          }
  }

  // Moves every inner vertex by up to `amplitude` along each axis (seeded: the same every run).
  void shake_inner_vertices(unsigned seed, double amplitude)
  {
    std::mt19937 random(seed);
    std::uniform_real_distribution<double> shake(-amplitude, amplitude);
    for(std::size_t v = 0; v < points.size(); ++v)
      if(!boundary[v])
        for(double& x : points[v]) x += shake(random);
  }

  std::vector<M3::Vertex_freedom> freedom() const
  {
    std::vector<M3::Vertex_freedom> f(points.size(), M3::Vertex_freedom::FREE);
    for(std::size_t v = 0; v < f.size(); ++v)
      if(boundary[v]) f[v] = M3::Vertex_freedom::FIXED;
    return f;
  }
};

M3::Mesh_quality quality(const std::vector<Vec3>& points, const std::vector<Tet>& tetrahedra)
{
  std::vector<CGAL::Epick::Point_3> p;
  for(const auto& x : points) p.emplace_back(x[0], x[1], x[2]);
  return M3::measure_mesh_quality(p, tetrahedra);
}

TEST(UntangleAndSmooth, OneVertexPushedThroughItsStar)
{
  Grid g(4);
  const std::uint32_t v = (2 * 5 + 2) * 5 + 2; // the centre (2, 2, 2)
  g.points[v] = {3.7, 2.1, 1.2};                // beyond its neighbours
  const auto before = quality(g.points, g.tetrahedra);
  ASSERT_GT(before.inverted, 0u);
  const auto fixed_points = g.points;
  const M3::Untangling_report r = M3::untangle_and_smooth(g.points, g.tetrahedra, g.freedom());
  EXPECT_EQ(r.inverted_before, before.inverted);
  EXPECT_EQ(r.inverted_after, 0u);
  const auto after = quality(g.points, g.tetrahedra);
  EXPECT_EQ(after.inverted + after.degenerate, 0u);
  EXPECT_GT(after.min_mean_ratio, 0.5);
  for(std::size_t w = 0; w < g.points.size(); ++w)
    if(g.boundary[w]) EXPECT_EQ(g.points[w], fixed_points[w]) << "fixed vertices do not move";
}

// A free vertex (0) at the origin inside an octahedron whose centre is 0.01 above it, and just beside it
// a tetrahedron of its star 100,000 times smaller than the others, its triangle at height z = `height`
// and oriented so that it is valid with the vertex below that plane.
struct Octahedron_with_a_small_tetrahedron
{
  std::vector<Vec3> points{{0, 0, 0}, {1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1.01}, {0, 0, -0.99}};
  std::vector<Tet> tetrahedra;
  std::vector<M3::Vertex_freedom> freedom;

  explicit Octahedron_with_a_small_tetrahedron(double height)
  {
    for(std::uint32_t x : {1u, 2u})
      for(std::uint32_t y : {3u, 4u})
        for(std::uint32_t z : {5u, 6u}) tetrahedra.push_back(oriented({0, x, y, z}));
    const double h = 1e-5;
    points.push_back({h, 0, height});
    points.push_back({0, h, height});
    points.push_back({-h, -h, height});
    points[0] = {0, 0, height - 1e-7};
    tetrahedra.push_back(oriented({0, 7, 8, 9}));
    points[0] = {0, 0, 0};
    freedom.assign(points.size(), M3::Vertex_freedom::FIXED);
    freedom[0] = M3::Vertex_freedom::FREE;
  }
  Tet oriented(Tet t) const
  {
    if(M3::mean_ratio(points[t[0]], points[t[1]], points[t[2]], points[t[3]]) < 0) std::swap(t[2], t[3]);
    return t;
  }
  M3::Untangling_report untangle(const M3::Untangling_options& options)
  {
    const M3::Untangling_report r = M3::untangle_and_smooth(points, tetrahedra, freedom, options);
    EXPECT_EQ(quality(points, tetrahedra).inverted, r.inverted_after);
    return r;
  }
};

// The small tetrahedron inverted by 1e-7: the octahedron pulls the vertex up, and the regularization
// of the large tetrahedra hides the small one's sign (h is nearly delta around 0) until epsilon is
// lowered to its scale: more than three lowerings by 1000 at most.
TEST(UntangleAndSmooth, TinyInvertedTetrahedronAmongLargeOnes)
{
  auto untangle = [](int lowerings, std::vector<Vec3>& points) {
    Octahedron_with_a_small_tetrahedron star(-1e-7);
    M3::Untangling_options options;
    options.epsilon_lowerings = lowerings;
    const M3::Untangling_report r = star.untangle(options);
    EXPECT_EQ(r.inverted_before, 1u);
    points = star.points;
    return r.inverted_after;
  };
  std::vector<Vec3> points;
  EXPECT_EQ(untangle(0, points), 1u) << "the regularization hides the small tetrahedron";
  EXPECT_EQ(untangle(M3::Untangling_options().epsilon_lowerings, points), 1u);
  EXPECT_EQ(untangle(2 * M3::Untangling_options().epsilon_lowerings, points), 0u);
  EXPECT_LT(points[0][2], -1e-7);
}

// The small tetrahedron valid, its triangle 1e-7 above the vertex: the octahedron pulls the vertex
// up through it. The regularization of the valid star (its smallest sigma far below epsilon) lets it
// pass and invert the small tetrahedron; with `keep_valid`, the star stays valid, at any power.
TEST(UntangleAndSmooth, KeepValidNeverInvertsAValidStar)
{
  Octahedron_with_a_small_tetrahedron regularized(1e-7);
  const M3::Untangling_report r = regularized.untangle(M3::Untangling_options());
  EXPECT_EQ(r.inverted_before, 0u);
  EXPECT_EQ(r.inverted_after, 1u);
  EXPECT_GT(regularized.points[0][2], 1e-7);
  for(double p : {1., 6., 48.}) {
    M3::Untangling_options options;
    options.power = p;
    options.keep_valid = true;
    Octahedron_with_a_small_tetrahedron kept(1e-7);
    EXPECT_EQ(kept.untangle(options).inverted_after, 0u) << "p = " << p;
    EXPECT_LT(kept.points[0][2], 1e-7) << "p = " << p;
  }
}

TEST(UntangleAndSmooth, RandomlyTangledGrid)
{
  Grid g(6);
  g.shake_inner_vertices(17, 0.75);
  const auto before = quality(g.points, g.tetrahedra);
  ASSERT_GT(before.inverted, 50u);
  M3::Untangling_options options;
  options.max_sweeps = 60;
  const M3::Untangling_report r = M3::untangle_and_smooth(g.points, g.tetrahedra, g.freedom(), options);
  EXPECT_EQ(r.inverted_after, 0u);
  const auto after = quality(g.points, g.tetrahedra);
  EXPECT_EQ(after.inverted + after.degenerate, 0u);
  EXPECT_GT(after.min_mean_ratio, 0.4);
  EXPECT_GT(after.mean_mean_ratio, 0.7);
  EXPECT_EQ(r.inverted_per_sweep.size(), std::size_t(r.sweeps));
  EXPECT_NEAR(r.min_quality_after, after.min_mean_ratio, 1e-12);
}

TEST(UntangleAndSmooth, HighPowerRaisesTheMinimum)
{
  Grid g(6);
  g.shake_inner_vertices(5, 0.3);
  auto p1 = g.points, p6 = g.points;
  M3::Untangling_options options;
  const auto r1 = M3::untangle_and_smooth(p1, g.tetrahedra, g.freedom(), options);
  options.power = 6;
  options.full_sweeps = options.max_sweeps;
  const auto r6 = M3::untangle_and_smooth(p6, g.tetrahedra, g.freedom(), options);
  EXPECT_GT(r1.min_quality_after, r1.min_quality_before);
  EXPECT_GE(r6.min_quality_after, r1.min_quality_after);
}

// The global untangler's energy has the gradient it computes (central differences), tangled or not.
TEST(UntangleGlobally, EnergyGradientMatchesFiniteDifferences)
{
  Grid g(3);
  const std::vector<Vec3> reference = g.points;
  g.shake_inner_vertices(3, 0.9);
  std::vector<int> unknown(g.points.size(), -1);
  std::vector<std::uint32_t> free_vertices, region;
  for(std::uint32_t v = 0; v < g.points.size(); ++v)
    if(!g.boundary[v]) {
      unknown[v] = int(free_vertices.size());
      free_vertices.push_back(v);
    }
  for(std::uint32_t t = 0; t < g.tetrahedra.size(); ++t) region.push_back(t);
  ASSERT_GT(quality(g.points, g.tetrahedra).inverted, 0u);
  M3::internal::Foldover_free_energy energy(g.tetrahedra, reference, region, unknown, 0.5);
  for(double epsilon : {1., 0.1, 1e-3}) {
    energy.epsilon = epsilon;
    std::vector<double> gradient(3 * free_vertices.size(), 0.);
    const double e0 = energy(g.points, &gradient);
    EXPECT_TRUE(std::isfinite(e0) && e0 > 0);
    for(std::size_t i = 0; i < free_vertices.size(); ++i)
      for(int k = 0; k < 3; ++k) {
        auto p = g.points;
        const double h = 1e-6;
        p[free_vertices[i]][k] += h;
        const double plus = energy(p, nullptr);
        p[free_vertices[i]][k] -= 2 * h;
        const double minus = energy(p, nullptr);
        const double numeric = (plus - minus) / (2 * h);
        EXPECT_NEAR(gradient[3 * i + k], numeric, 1e-5 * std::max(1., std::abs(numeric))) << "epsilon " << epsilon;
      }
  }
}

// Tangles left in a grid are removed by moving all the free vertices around them at once; the fixed
// vertices and the vertices outside the region stay where they are.
TEST(UntangleGlobally, UntanglesAShakenGrid)
{
  for(unsigned seed : {11u, 12u, 13u}) {
    Grid g(6);
    const std::vector<Vec3> reference = g.points;
    g.shake_inner_vertices(seed, 0.9);
    const auto before = quality(g.points, g.tetrahedra);
    ASSERT_GT(before.inverted, 50u);
    const auto start = g.points;
    M3::Global_untangling_options options;
    options.rings = 1;
    const M3::Global_untangling_report r = M3::untangle_globally(g.points, g.tetrahedra, g.freedom(), reference, options);
    EXPECT_EQ(r.inverted_before, before.inverted);
    EXPECT_EQ(r.inverted_after, 0u) << "seed " << seed;
    EXPECT_GT(r.min_determinant, 0.);
    const auto after = quality(g.points, g.tetrahedra);
    EXPECT_EQ(after.inverted + after.degenerate, 0u) << "seed " << seed;
    for(std::size_t v = 0; v < g.points.size(); ++v)
      if(g.boundary[v]) EXPECT_EQ(g.points[v], start[v]);
  }
  // A valid mesh is left as it is.
  Grid valid(3);
  const auto points = valid.points;
  const auto r = M3::untangle_globally(valid.points, valid.tetrahedra, valid.freedom(), points);
  EXPECT_EQ(r.inverted_before, 0u);
  EXPECT_EQ(valid.points, points);
}

// A smooth, valid distortion of the whole grid is what Gauss-Seidel smoothing undoes slowly; over-
// relaxed sweeps get further in the same number of sweeps, and leave the mesh valid.
TEST(UntangleAndSmooth, OverRelaxationConvergesFasterFromAWholeDistortion)
{
  Grid g(8);
  const double pi = 3.14159265358979323846;
  for(std::size_t v = 0; v < g.points.size(); ++v)
    if(!g.boundary[v]) {
      Vec3& p = g.points[v];
      const double bump = std::sin(pi * p[0] / 8.) * std::sin(pi * p[1] / 8.) * std::sin(pi * p[2] / 8.);
      p[0] += 2.2 * bump;
      p[1] += 1.4 * bump;
    }
  const auto before = quality(g.points, g.tetrahedra);
  ASSERT_EQ(before.inverted + before.degenerate, 0u);
  auto plain = g.points, relaxed = g.points;
  M3::Untangling_options options;
  options.max_sweeps = options.full_sweeps = 4;
  options.over_relaxation = 1.;
  const auto r1 = M3::untangle_and_smooth(plain, g.tetrahedra, g.freedom(), options);
  options.over_relaxation = 1.5;
  const auto r15 = M3::untangle_and_smooth(relaxed, g.tetrahedra, g.freedom(), options);
  EXPECT_EQ(r1.inverted_after, 0u);
  EXPECT_EQ(r15.inverted_after, 0u);
  EXPECT_GT(r1.mean_quality_after, before.mean_mean_ratio);
  EXPECT_GT(r15.mean_quality_after, r1.mean_quality_after + 0.005)
    << "before " << before.mean_mean_ratio << ", plain " << r1.mean_quality_after;
}

TEST(UntangleAndSmooth, DeterministicWhateverTheThreads)
{
  Grid g(16); // colour classes large enough to run in parallel
  g.shake_inner_vertices(23, 0.6);
  auto a = g.points, b = g.points, c = g.points;
  M3::Untangling_options options;
  M3::untangle_and_smooth(a, g.tetrahedra, g.freedom(), options);
  M3::untangle_and_smooth(b, g.tetrahedra, g.freedom(), options);
  options.parallel = false;
  M3::untangle_and_smooth(c, g.tetrahedra, g.freedom(), options);
  EXPECT_EQ(a, b);
  EXPECT_EQ(a, c);
}

// Vertices of the face z = 0 slide in that plane; the moves are taken if `accept`.
struct Plane_sliding
{
  std::vector<Vec3>& points;
  bool accept = true;
  std::set<std::uint32_t> committed;
  void tangent(std::uint32_t, Vec3* J) const
  {
    J[0] = {1., 0., 0.};
    J[1] = {0., 1., 0.};
  }
  bool move(std::uint32_t v, double du, double dv, Vec3& x)
  {
    x = {points[v][0] + du, points[v][1] + dv, 0.};
    return true;
  }
  void take(std::uint32_t) {}
  bool commit(std::uint32_t v)
  {
    if(accept) committed.insert(v);
    return accept;
  }
};

// The bottom face's inner vertices shaken in their plane, and made SLIDING.
std::vector<M3::Vertex_freedom> shake_bottom_face(Grid& g)
{
  std::mt19937 random(29);
  std::uniform_real_distribution<double> shake(-0.4, 0.4);
  auto freedom = g.freedom();
  for(std::size_t v = 0; v < g.points.size(); ++v) {
    const auto& p = g.points[v];
    const bool bottom = p[2] == 0 && p[0] > 0 && p[0] < g.n && p[1] > 0 && p[1] < g.n;
    if(bottom) {
      freedom[v] = M3::Vertex_freedom::SLIDING;
      g.points[v][0] += shake(random);
      g.points[v][1] += shake(random);
    }
  }
  return freedom;
}

// Runs of one Untangler (stars, colouring and qualities built once) give what as many calls of
// untangle_and_smooth() give, run after run, bit for bit, sliding vertices included.
TEST(UntangleAndSmooth, UntanglerRunsAreSeparateCalls)
{
  Grid g(6);
  const auto freedom = shake_bottom_face(g);
  g.shake_inner_vertices(31, 0.6);
  auto a = g.points, b = g.points;
  Plane_sliding sliding_a{a}, sliding_b{b};
  M3::Untangling_options first;
  first.full_sweeps = 1;
  first.newton_steps = 1;
  M3::Untangling_options second = first;
  second.full_sweeps = 0;
  second.power = 6;
  M3::Untangler<Plane_sliding> untangler(a, g.tetrahedra, freedom, &sliding_a);
  const M3::Untangling_report a1 = untangler.run(first), a2 = untangler.run(second);
  const M3::Untangling_report b1 = M3::untangle_and_smooth(b, g.tetrahedra, freedom, first, &sliding_b);
  const M3::Untangling_report b2 = M3::untangle_and_smooth(b, g.tetrahedra, freedom, second, &sliding_b);
  EXPECT_GT(a1.inverted_before, 0u);
  EXPECT_EQ(a2.inverted_after, 0u);
  EXPECT_EQ(a, b);
  EXPECT_EQ(a1.min_quality_per_sweep, b1.min_quality_per_sweep);
  EXPECT_EQ(a2.min_quality_before, b2.min_quality_before);
  EXPECT_EQ(a2.mean_quality_before, b2.mean_quality_before);
  EXPECT_EQ(a2.moved_per_sweep, b2.moved_per_sweep);
  EXPECT_EQ(a2.colours, b2.colours);
  EXPECT_EQ(sliding_a.committed, sliding_b.committed);
}

TEST(UntangleAndSmooth, SlidingVerticesStayOnTheirSurface)
{
  Grid g(5);
  const auto freedom = shake_bottom_face(g);
  Plane_sliding sliding{g.points};
  const auto r = M3::untangle_and_smooth(g.points, g.tetrahedra, freedom, M3::Untangling_options(), &sliding);
  EXPECT_EQ(r.inverted_after, 0u);
  EXPECT_GT(r.min_quality_after, r.min_quality_before);
  for(std::size_t v = 0; v < g.points.size(); ++v)
    if(freedom[v] == M3::Vertex_freedom::SLIDING) EXPECT_EQ(g.points[v][2], 0.);
  EXPECT_FALSE(sliding.committed.empty());
}

double distance(const Vec3& a, const Vec3& b)
{
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

// Plane sliding whose commits refuse the positions farther than `limit` from where each vertex began.
struct Bounded_plane_sliding
{
  std::vector<Vec3>& points;
  const std::vector<Vec3> origin;
  double limit;
  std::map<std::uint32_t, Vec3> last, trial;
  void tangent(std::uint32_t, Vec3* J) const
  {
    J[0] = {1., 0., 0.};
    J[1] = {0., 1., 0.};
  }
  bool move(std::uint32_t v, double du, double dv, Vec3& x)
  {
    x = last[v] = {points[v][0] + du, points[v][1] + dv, 0.};
    return true;
  }
  void take(std::uint32_t v) { trial[v] = last[v]; }
  bool commit(std::uint32_t v) { return distance(trial[v], origin[v]) <= limit; }
};

// The steps of a visit are checked once, at its end; when that check refuses them, the vertex takes
// them again one by one, each checked: it still moves, as far as its constraint allows.
TEST(UntangleAndSmooth, RefusedVisitsAreTakenAgainStepByStep)
{
  Grid g(5);
  const auto freedom = shake_bottom_face(g);
  Bounded_plane_sliding sliding{g.points, g.points, 0.05};
  M3::untangle_and_smooth(g.points, g.tetrahedra, freedom, M3::Untangling_options(), &sliding);
  std::size_t moved = 0;
  for(std::size_t v = 0; v < g.points.size(); ++v) {
    if(freedom[v] != M3::Vertex_freedom::SLIDING) continue;
    EXPECT_LE(distance(g.points[v], sliding.origin[v]), 0.05);
    EXPECT_EQ(g.points[v][2], 0.);
    moved += g.points[v] != sliding.origin[v];
  }
  EXPECT_GT(moved, 0u);
}

TEST(UntangleAndSmooth, RefusedCommitsLeaveSlidingVerticesInPlace)
{
  Grid g(5);
  const auto freedom = shake_bottom_face(g);
  const auto before = g.points;
  Plane_sliding sliding{g.points, false};
  M3::untangle_and_smooth(g.points, g.tetrahedra, freedom, M3::Untangling_options(), &sliding);
  std::size_t inner_moved = 0;
  for(std::size_t v = 0; v < g.points.size(); ++v) {
    if(freedom[v] == M3::Vertex_freedom::SLIDING) EXPECT_EQ(g.points[v], before[v]);
    inner_moved += freedom[v] == M3::Vertex_freedom::FREE && g.points[v] != before[v];
  }
  EXPECT_GT(inner_moved, 0u);
}

TEST(UntangleAndSmooth, CubeRootMatchesTheStandardOne)
{
  double worst = 0;
  for(double x = 1e-200; x < 1e200; x *= 1.37) {
    const double expected = std::cbrt(x);
    worst = std::max(worst, std::abs(CGAL::Meccano_3::internal::cube_root(x) - expected) / expected);
  }
  EXPECT_LT(worst, 1e-14);
  EXPECT_EQ(CGAL::Meccano_3::internal::cube_root(0.), 0.);
  EXPECT_EQ(CGAL::Meccano_3::internal::cube_root(-8.), -2.);
}

} // namespace
