// Copyright (c) 2026 The Meccano_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The stress family of the robustness tests: solids far from a cube, generated deterministically
// (tubes, blades and bent bars from `generated_shapes.h`; legs, ears and a pedestal united with a body
// by CGAL's corefinement).

#ifndef MECCANO_3_TEST_STRESS_SHAPES_H
#define MECCANO_3_TEST_STRESS_SHAPES_H

#include "generated_shapes.h"

#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Surface_mesh.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace meccano_test {

inline CGAL::Surface_mesh<Point> surface_of(const Soup& s)
{
  CGAL::Surface_mesh<Point> m;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(s.points, s.polygons, m);
  return m;
}

inline CGAL::Surface_mesh<Point> united(CGAL::Surface_mesh<Point> a, CGAL::Surface_mesh<Point> b)
{
  CGAL::Surface_mesh<Point> out;
  if(!CGAL::Polygon_mesh_processing::corefine_and_compute_union(a, b, out))
    throw std::runtime_error("the union of two generated solids is not a closed manifold");
  return out;
}

// The soup of a surface mesh.
inline Soup soup_of(const CGAL::Surface_mesh<Point>& m)
{
  Soup s;
  for(auto v : m.vertices()) s.points.push_back(m.point(v));
  for(auto f : m.faces()) {
    std::vector<std::size_t> polygon;
    for(auto v : vertices_around_face(m.halfedge(f), m)) polygon.push_back(std::size_t(v));
    s.polygons.push_back(polygon);
  }
  return s;
}

// `s` turned by `yaw` about z after `pitch` about y, then moved to `at`.
inline Soup placed(const Soup& s, double yaw, double pitch, const Point& at)
{
  return transformed(s, [=](const Point& p) {
    const double x = p.x() * std::cos(pitch) - p.z() * std::sin(pitch), z = p.x() * std::sin(pitch) + p.z() * std::cos(pitch);
    return Point(x * std::cos(yaw) - p.y() * std::sin(yaw) + at.x(), x * std::sin(yaw) + p.y() * std::cos(yaw) + at.y(),
                 z + at.z());
  });
}

// An ellipsoidal body with eight legs of length 1.5 and radius 1/30 of it, four on each side, sloping
// down.
inline Soup eight_legs()
{
  const double pi = 3.14159265358979323846, length = 1.5;
  auto body = surface_of(ellipsoid(4, 1.0, 0.6, 0.4));
  for(int side : {-1, 1})
    for(int k = 0; k < 4; ++k) {
      const double yaw = side * (pi / 2 + (k - 1.5) * 0.5);
      const Point root(0.24 * std::cos(yaw), 0.24 * std::sin(yaw), 0.05);
      body = united(body, surface_of(placed(straight_tube(length, length / 30, length / 30, 16), yaw, 0.35, root)));
    }
  return soup_of(body);
}

// A round body (diameter 2) with two flat ears of thickness 1/50 of it on top.
inline Soup thin_ears()
{
  auto body = surface_of(ellipsoid(4, 1.0, 1.0, 0.35));
  for(int side : {-1, 1})
    body = united(body, surface_of(transformed(ellipsoid(4, 0.45, 0.02, 0.35), [=](const Point& p) {
                    return Point(p.x() + side * 0.75, p.y() + 0.013, p.z() + 0.55);
                  })));
  return soup_of(body);
}

// A star-shaped blob sunk into the top of a box pedestal: a sharp concave crease all around.
inline Soup blob_on_pedestal()
{
  const auto blob = surface_of(transformed(star_blob(4), [](const Point& p) {
    return Point(0.6 * p.x(), 0.6 * p.y(), 0.6 * p.z() + 0.45);
  }));
  const auto pedestal = surface_of(transformed(box(6), [](const Point& p) {
    return Point(2. * p.x() - 1., 2. * p.y() - 1., 0.5 * p.z() - 0.4877);
  }));
  return soup_of(united(blob, pedestal));
}

// A square spool: a shaft of 3 x 0.6 x 0.6 along x between two flanges of 0.3 x 2 x 2 (sharp
// concave edges all around the shaft at both ends).
inline Soup square_spool()
{
  return soup_of(united(united(surface_of(box_between(Point(-1.5, -0.3, -0.3), Point(1.5, 0.3, 0.3))),
                               surface_of(box_between(Point(-1.5, -1, -1), Point(-1.2, 1, 1)))),
                        surface_of(box_between(Point(1.2, -1, -1), Point(1.5, 1, 1)))));
}

struct Stress_shape
{
  std::string name;
  Soup soup;
};

// Capsules and flat blades of aspect 1:5, 1:10 and 1:20, L- and U-bent bars, eight legs, thin ears,
// a blob on a pedestal.
inline std::vector<Stress_shape> stress_shapes()
{
  const double pi = 3.14159265358979323846;
  std::vector<Stress_shape> shapes;
  for(int aspect : {5, 10, 20}) {
    // Length 2 aspect (with the rounded ends) over a diameter or width of 2.
    shapes.push_back({"capsule_1_" + std::to_string(aspect), straight_tube(2. * aspect - 2., 1., 1.)});
    shapes.push_back({"blade_1_" + std::to_string(aspect), straight_tube(2. * aspect - 2., 1., 0.15)});
  }
  shapes.push_back({"L_bar", bent_bar(6., 2., pi / 2, 1.)});
  shapes.push_back({"U_bar", bent_bar(6., 2., pi, 1.)});
  shapes.push_back({"eight_legs", eight_legs()});
  shapes.push_back({"thin_ears", thin_ears()});
  shapes.push_back({"blob_on_pedestal", blob_on_pedestal()});
  return shapes;
}

} // namespace meccano_test

#endif
