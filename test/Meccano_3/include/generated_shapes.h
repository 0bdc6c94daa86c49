// Copyright (c) 2026 The Meccano_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Closed (and a few deliberately broken) surfaces generated for the tests, as polygon soups.

#ifndef MECCANO_3_TEST_GENERATED_SHAPES_H
#define MECCANO_3_TEST_GENERATED_SHAPES_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <map>
#include <utility>
#include <vector>

namespace meccano_test {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;

struct Soup
{
  std::vector<Point> points;
  std::vector<std::vector<std::size_t>> polygons;
};

// Unit sphere: an icosahedron subdivided `levels` times (20 * 4^levels triangles), outward.
inline Soup icosphere(int levels)
{
  const double t = (1. + std::sqrt(5.)) / 2.;
  std::vector<std::array<double, 3>> v = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0},
                                          {0, -1, t}, {0, 1, t}, {0, -1, -t}, {0, 1, -t},
                                          {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  std::vector<std::array<std::size_t, 3>> f = {
    {0, 11, 5}, {0, 5, 1}, {0, 1, 7}, {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
    {11, 10, 2}, {10, 7, 6}, {7, 1, 8}, {3, 9, 4}, {3, 4, 2}, {3, 2, 6}, {3, 6, 8},
    {3, 8, 9}, {4, 9, 5}, {2, 4, 11}, {6, 2, 10}, {8, 6, 7}, {9, 8, 1}};
  auto normalize = [](std::array<double, 3> p) {
    const double n = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    return std::array<double, 3>{p[0] / n, p[1] / n, p[2] / n};
  };
  for(auto& p : v) p = normalize(p);
  for(int l = 0; l < levels; ++l) {
    std::map<std::pair<std::size_t, std::size_t>, std::size_t> mid;
    auto midpoint = [&](std::size_t a, std::size_t b) {
      auto key = std::minmax(a, b);
      auto it = mid.find(key);
      if(it != mid.end()) return it->second;
      v.push_back(normalize({(v[a][0] + v[b][0]) / 2, (v[a][1] + v[b][1]) / 2, (v[a][2] + v[b][2]) / 2}));
      mid[key] = v.size() - 1;
      return v.size() - 1;
    };
    std::vector<std::array<std::size_t, 3>> g;
    for(const auto& tri : f) {
      const std::size_t a = midpoint(tri[0], tri[1]), b = midpoint(tri[1], tri[2]), c = midpoint(tri[2], tri[0]);
      g.push_back({tri[0], a, c});
      g.push_back({tri[1], b, a});
      g.push_back({tri[2], c, b});
      g.push_back({a, b, c});
    }
    f.swap(g);
  }
  Soup s;
  for(const auto& p : v) s.points.emplace_back(p[0], p[1], p[2]);
  for(const auto& tri : f) s.polygons.push_back({tri[0], tri[1], tri[2]});
  return s;
}

// Moves every point radially (or anyhow) by `map`; keeps the connectivity.
inline Soup transformed(Soup s, const std::function<Point(const Point&)>& map)
{
  for(Point& p : s.points) p = map(p);
  return s;
}

// The rotation of v by `angle` about the unit axis k (Rodrigues).
inline std::array<double, 3> rotated(const std::array<double, 3>& v, const std::array<double, 3>& k, double angle)
{
  const double c = std::cos(angle), s = std::sin(angle), d = (1 - c) * (k[0] * v[0] + k[1] * v[1] + k[2] * v[2]);
  const std::array<double, 3> kv{k[1] * v[2] - k[2] * v[1], k[2] * v[0] - k[0] * v[2], k[0] * v[1] - k[1] * v[0]};
  return {c * v[0] + s * kv[0] + d * k[0], c * v[1] + s * kv[1] + d * k[1], c * v[2] + s * kv[2] + d * k[2]};
}

// `s` turned by `angle` about the unit axis k through the origin.
inline Soup turned(const Soup& s, const std::array<double, 3>& k, double angle)
{
  return transformed(s, [&](const Point& p) {
    const std::array<double, 3> q = rotated({p.x(), p.y(), p.z()}, k, angle);
    return Point(q[0], q[1], q[2]);
  });
}

inline Soup ellipsoid(int levels, double a, double b, double c)
{
  return transformed(icosphere(levels), [=](const Point& p) { return Point(a * p.x(), b * p.y(), c * p.z()); });
}

// A star-shaped blob: the sphere with its radius modulated by a few low-frequency bumps.
inline Soup star_blob(int levels)
{
  return transformed(icosphere(levels), [](const Point& p) {
    const double r = 1. + 0.35 * std::sin(3 * p.x()) * std::cos(2 * p.y()) + 0.25 * p.z() * p.z() * p.x();
    return Point(r * p.x(), r * p.y(), r * p.z());
  });
}

// Torus of radii R > r, n x m quads split in triangles, outward.
inline Soup torus(double R, double r, std::size_t n, std::size_t m)
{
  Soup s;
  const double pi = 3.14159265358979323846;
  for(std::size_t i = 0; i < n; ++i)
    for(std::size_t j = 0; j < m; ++j) {
      const double u = 2 * pi * double(i) / double(n), w = 2 * pi * double(j) / double(m);
      s.points.emplace_back((R + r * std::cos(w)) * std::cos(u), (R + r * std::cos(w)) * std::sin(u), r * std::sin(w));
    }
  auto id = [&](std::size_t i, std::size_t j) { return (i % n) * m + (j % m); };
  for(std::size_t i = 0; i < n; ++i)
    for(std::size_t j = 0; j < m; ++j) {
      s.polygons.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      s.polygons.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return s;
}

// The boundary of [0,1]^3 with every face split into n x n quads and triangulated, outward;
// `open_top` leaves out the face z = 1 (a box without lid).
inline Soup box(std::size_t n, bool open_top = false)
{
  Soup s;
  std::map<std::array<long, 3>, std::size_t> index;
  auto vertex = [&](long x, long y, long z) {
    const std::array<long, 3> key{x, y, z};
    auto it = index.find(key);
    if(it != index.end()) return it->second;
    s.points.emplace_back(double(x) / double(n), double(y) / double(n), double(z) / double(n));
    index[key] = s.points.size() - 1;
    return s.points.size() - 1;
  };
  const long N = static_cast<long>(n);
  for(int axis = 0; axis < 3; ++axis)
    for(int side = 0; side < 2; ++side) {
      if(open_top && axis == 2 && side == 1) continue;
      for(long i = 0; i < N; ++i)
        for(long j = 0; j < N; ++j) {
          auto at = [&](long a, long b) {
            std::array<long, 3> c;
            c[axis] = side * N;
            c[(axis + 1) % 3] = a;
            c[(axis + 2) % 3] = b;
            return vertex(c[0], c[1], c[2]);
          };
          const std::size_t p00 = at(i, j), p10 = at(i + 1, j), p11 = at(i + 1, j + 1), p01 = at(i, j + 1);
          // (axis+1, axis+2, axis) is right-handed: counter-clockwise seen from +axis.
          if(side == 1) {
            s.polygons.push_back({p00, p10, p11});
            s.polygons.push_back({p00, p11, p01});
          } else {
            s.polygons.push_back({p00, p11, p10});
            s.polygons.push_back({p00, p01, p11});
          }
        }
    }
  return s;
}

// The box [lo, hi]: `box(4)` moved there.
inline Soup box_between(const Point& lo, const Point& hi)
{
  return transformed(box(4), [=](const Point& p) {
    return Point(lo.x() + p.x() * (hi.x() - lo.x()), lo.y() + p.y() * (hi.y() - lo.y()), lo.z() + p.z() * (hi.z() - lo.z()));
  });
}

// A tube around a planar centre line (in the xy-plane) with rounded ends: elliptical cross-sections of
// half-width `a` in the plane and half-thickness `b` along z, `around` points each, `rings` of them
// along the line, closed at each end by a half ellipsoid of depth `a`. `centre(t)` and `tangent(t)`
// (a unit vector) describe the line for t in [0, 1]. Outward.
inline Soup tube(const std::function<std::array<double, 2>(double)>& centre,
                 const std::function<std::array<double, 2>(double)>& tangent, double a, double b,
                 std::size_t rings, std::size_t around, std::size_t cap_rings)
{
  Soup s;
  const double pi = 3.14159265358979323846;
  std::vector<std::size_t> ring_start;
  // One ring: the section at t, moved by `shift` along the tangent and scaled by `scale`.
  auto add_ring = [&](double t, double shift, double scale) {
    const auto c = centre(t), d = tangent(t);
    ring_start.push_back(s.points.size());
    for(std::size_t j = 0; j < around; ++j) {
      const double w = 2 * pi * double(j) / double(around);
      // In-plane normal (-d_y, d_x); (normal, z, tangent) is right-handed.
      const double u = a * scale * std::cos(w), v = b * scale * std::sin(w);
      s.points.emplace_back(c[0] + shift * d[0] - u * d[1], c[1] + shift * d[1] + u * d[0], v);
    }
  };
  const std::size_t south = 0;
  {
    const auto c = centre(0.), d = tangent(0.);
    s.points.emplace_back(c[0] - a * d[0], c[1] - a * d[1], 0.);
  }
  for(std::size_t m = cap_rings - 1; m >= 1; --m) {
    const double alpha = 0.5 * pi * double(m) / double(cap_rings);
    add_ring(0., -a * std::sin(alpha), std::cos(alpha));
  }
  for(std::size_t k = 0; k <= rings; ++k) add_ring(double(k) / double(rings), 0., 1.);
  for(std::size_t m = 1; m < cap_rings; ++m) {
    const double alpha = 0.5 * pi * double(m) / double(cap_rings);
    add_ring(1., a * std::sin(alpha), std::cos(alpha));
  }
  const std::size_t north = s.points.size();
  {
    const auto c = centre(1.), d = tangent(1.);
    s.points.emplace_back(c[0] + a * d[0], c[1] + a * d[1], 0.);
  }
  // j grows counter-clockwise about the tangent: outward, a quad is (p, q1, p1) and (p, q, q1).
  for(std::size_t r = 0; r + 1 < ring_start.size(); ++r)
    for(std::size_t j = 0; j < around; ++j) {
      const std::size_t p = ring_start[r] + j, q = ring_start[r] + (j + 1) % around;
      const std::size_t p1 = ring_start[r + 1] + j, q1 = ring_start[r + 1] + (j + 1) % around;
      s.polygons.push_back({p, q1, p1});
      s.polygons.push_back({p, q, q1});
    }
  for(std::size_t j = 0; j < around; ++j) {
    s.polygons.push_back({south, ring_start.front() + (j + 1) % around, ring_start.front() + j});
    s.polygons.push_back({north, ring_start.back() + j, ring_start.back() + (j + 1) % around});
  }
  return s;
}

// A straight tube of the given length (of its straight part) along x, from the origin.
inline Soup straight_tube(double length, double a, double b, std::size_t around = 32)
{
  const double spacing = 2 * 3.14159265358979323846 * a / double(around);
  const std::size_t rings = std::max<std::size_t>(2, std::size_t(std::ceil(length / spacing)));
  return tube([=](double t) { return std::array<double, 2>{length * t, 0.}; },
              [](double) { return std::array<double, 2>{1., 0.}; }, a, b, rings, around, around / 4);
}

// A bar of radius r bent by `turn` radians (pi/2: an L, pi: a U) around a circle of radius `bend`,
// with straight arms of length `arm` on both sides.
inline Soup bent_bar(double arm, double bend, double turn, double r, std::size_t around = 32)
{
  const double arc = bend * turn, length = 2 * arm + arc;
  auto centre = [=](double t) -> std::array<double, 2> {
    const double s = t * length;
    if(s <= arm) return {s - arm, 0.};
    if(s <= arm + arc) {
      const double phi = (s - arm) / bend;
      return {bend * std::sin(phi), bend * (1 - std::cos(phi))};
    }
    const double d = s - arm - arc;
    return {bend * std::sin(turn) + d * std::cos(turn), bend * (1 - std::cos(turn)) + d * std::sin(turn)};
  };
  auto tangent = [=](double t) -> std::array<double, 2> {
    const double s = t * length, phi = std::clamp((s - arm) / bend, 0., turn);
    return {std::cos(phi), std::sin(phi)};
  };
  const double spacing = 2 * 3.14159265358979323846 * r / double(around);
  const std::size_t rings = std::size_t(std::ceil(length / spacing));
  return tube(centre, tangent, r, r, rings, around, around / 4);
}

// A closed tube of radius r around the closed curve `centre(t)`, t in [0, 1), `rings` sections of
// `around` points: a solid torus, knotted as the curve is. The sections' frames are transported along
// the curve and the twist left at the end spread over them, so the tube closes without a seam.
inline Soup closed_tube(const std::function<std::array<double, 3>(double)>& centre, double r, std::size_t rings,
                        std::size_t around)
{
  using V = std::array<double, 3>;
  auto sub = [](const V& a, const V& b) { return V{a[0] - b[0], a[1] - b[1], a[2] - b[2]}; };
  auto dot = [](const V& a, const V& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; };
  auto cross = [](const V& a, const V& b) { return V{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}; };
  auto unit = [&](const V& a) { const double l = std::sqrt(dot(a, a)); return V{a[0] / l, a[1] / l, a[2] / l}; };
  auto along = [&](const V& n, const V& t) { // n without its part along t, unit
    const double c = dot(n, t);
    return unit(V{n[0] - c * t[0], n[1] - c * t[1], n[2] - c * t[2]});
  };
  std::vector<V> c(rings), t(rings), n(rings);
  for(std::size_t i = 0; i < rings; ++i) c[i] = centre(double(i) / double(rings));
  for(std::size_t i = 0; i < rings; ++i) t[i] = unit(sub(c[(i + 1) % rings], c[(i + rings - 1) % rings]));
  n[0] = along(std::abs(t[0][0]) < 0.9 ? V{1., 0., 0.} : V{0., 1., 0.}, t[0]);
  for(std::size_t i = 1; i < rings; ++i) n[i] = along(n[i - 1], t[i]);
  const V back = along(n[rings - 1], t[0]);
  const double twist = std::atan2(dot(cross(n[0], back), t[0]), dot(n[0], back));
  Soup s;
  const double pi = 3.14159265358979323846;
  for(std::size_t i = 0; i < rings; ++i) {
    const double turn = -twist * double(i) / double(rings), ct = std::cos(turn), st = std::sin(turn);
    const V b0 = cross(t[i], n[i]);
    const V ni{ct * n[i][0] + st * b0[0], ct * n[i][1] + st * b0[1], ct * n[i][2] + st * b0[2]};
    const V bi = cross(t[i], ni);
    for(std::size_t j = 0; j < around; ++j) {
      const double w = 2 * pi * double(j) / double(around), u = r * std::cos(w), v = r * std::sin(w);
      s.points.emplace_back(c[i][0] + u * ni[0] + v * bi[0], c[i][1] + u * ni[1] + v * bi[1], c[i][2] + u * ni[2] + v * bi[2]);
    }
  }
  // (n, b, t) is right-handed: as in tube(), a quad is (p, q1, p1) and (p, q, q1), outward.
  for(std::size_t i = 0; i < rings; ++i)
    for(std::size_t j = 0; j < around; ++j) {
      const std::size_t p = i * around + j, q = i * around + (j + 1) % around;
      const std::size_t p1 = (i + 1) % rings * around + j, q1 = (i + 1) % rings * around + (j + 1) % around;
      s.polygons.push_back({p, q1, p1});
      s.polygons.push_back({p, q, q1});
    }
  return s;
}

// The trefoil knot, the (2, 3) torus knot on the torus of radii 2 and 1.
inline std::array<double, 3> trefoil(double t)
{
  const double a = 2 * 3.14159265358979323846 * t;
  return {(2 + std::cos(3 * a)) * std::cos(2 * a), (2 + std::cos(3 * a)) * std::sin(2 * a), std::sin(3 * a)};
}

} // namespace meccano_test

#endif
