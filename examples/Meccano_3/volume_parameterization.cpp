// Copyright (c) 2026 The Meccano_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The volume parameterization: every vertex of the mesh has its point in the unit cube, and the mesh
// maps the cube onto the solid tetrahedron by tetrahedron. This example maps points of the cube into
// the solid and back, through the barycentric coordinates of the tetrahedron that contains them.
// usage: volume_parameterization [INPUT.off]

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Meccano_3/Tetrahedron_soup.h>
#include <CGAL/Meccano_3/surface_diagnosis.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/meccano_mesh_3.h>

#include <boost/property_map/property_map.hpp>
#include <boost/unordered_map.hpp>

#include <array>
#include <cmath>
#include <iostream>
#include <optional>

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
namespace M3 = CGAL::Meccano_3;
using Soup = M3::Tetrahedron_soup<Point>;

// The tetrahedron of `from` that contains p and p's barycentric coordinates in it (a linear search:
// fine for an example; an AABB tree of the tetrahedra serves many queries).
std::optional<std::pair<std::size_t, std::array<double, 4>>> locate(const Soup& from, const Point& p)
{
  for(std::size_t t = 0; t < from.tetrahedra.size(); ++t) {
    const auto& q = from.tetrahedra[t];
    const Point &a = from.points[q[0]], &b = from.points[q[1]], &c = from.points[q[2]], &d = from.points[q[3]];
    const double v = CGAL::volume(a, b, c, d);
    const std::array<double, 4> w = {CGAL::volume(p, b, c, d) / v, CGAL::volume(a, p, c, d) / v,
                                     CGAL::volume(a, b, p, d) / v, CGAL::volume(a, b, c, p) / v};
    if(w[0] >= 0 && w[1] >= 0 && w[2] >= 0 && w[3] >= 0) return std::make_pair(t, w);
  }
  return std::nullopt;
}

// The point with the same barycentric coordinates in the same tetrahedron of `to`.
Point transfer(const Soup& to, std::size_t t, const std::array<double, 4>& w)
{
  double x[3] = {0, 0, 0};
  for(int i = 0; i < 4; ++i)
    for(int k = 0; k < 3; ++k) x[k] += w[i] * to.points[to.tetrahedra[t][i]][k];
  return Point(x[0], x[1], x[2]);
}

int main(int argc, char** argv)
{
  const std::string input = argc > 1 ? argv[1] : CGAL::data_file_path("meshes/bear_bis.off");
  CGAL::Surface_mesh<Point> surface;
  if(!M3::diagnose_surface_file(input, surface).accepted()) return 1;

  // The parameterization is an output property map: vertex handle -> point of the unit cube.
  using C3T3 = M3::Default_mesh_complex_3<K>::type;
  C3T3 c3t3;
  boost::unordered_map<C3T3::Vertex_handle, Point> cube_point;
  const auto result = CGAL::meccano_mesh_3(
    surface, c3t3, M3::parameters::relative_tolerance(0.003).parameterization_map(boost::make_assoc_property_map(cube_point)));
  if(!result.success()) {
    std::cerr << result.message << "\n";
    return 1;
  }

  // The mesh and the same tetrahedra with their vertices in the cube.
  Soup solid;
  boost::unordered_map<C3T3::Vertex_handle, std::uint32_t> index;
  M3::c3t3_to_tetrahedron_soup(c3t3, solid, &index);
  Soup cube = solid;
  for(const auto& [v, i] : index) cube.points[i] = cube_point.at(v);

  // Cube -> solid -> cube gives the point back.
  double worst = 0;
  for(const Point& c : {Point(0.5, 0.5, 0.5), Point(0.1, 0.7, 0.3), Point(0.9, 0.2, 0.6)}) {
    const auto in_cube = locate(cube, c);
    if(!in_cube) return 1;
    const Point s = transfer(solid, in_cube->first, in_cube->second);
    const auto in_solid = locate(solid, s);
    if(!in_solid) return 1;
    const Point back = transfer(cube, in_solid->first, in_solid->second);
    worst = std::max(worst, std::sqrt(CGAL::squared_distance(c, back)));
    std::cout << "cube " << c << " -> solid " << s << " -> cube " << back << "\n";
  }
  std::cout << "largest round-trip error " << worst << "\n";
  return worst < 1e-9 ? 0 : 1;
}
