// Copyright (c) 2026 The Meccano_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The meshers Meccano_3 is compared with, each filling a tetrahedron soup from a closed surface:
// TetGen through its library (libtet) and CGAL Mesh_3 on its polyhedral domain. Shared by the
// comparison benchmark and the comparison tests, so that both measure the same meshes.

#ifndef MECCANO_3_BENCHMARK_OTHER_MESHERS_H
#define MECCANO_3_BENCHMARK_OTHER_MESHERS_H

#include <CGAL/Meccano_3/Tetrahedron_soup.h>
#include <CGAL/Mesh_complex_3_in_triangulation_3.h>
#include <CGAL/Mesh_criteria_3.h>
#include <CGAL/Mesh_triangulation_3.h>
#include <CGAL/Polyhedral_mesh_domain_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/make_mesh_3.h>

#include <tetgen.h>

#include <cmath>
#include <string>
#include <vector>

namespace meccano_benchmark {

// The mean volume and the mean edge length of the tetrahedra: what the other meshers' sizes are
// matched to.
template <class Point>
std::pair<double, double> mean_volume_and_edge(const CGAL::Meccano_3::Tetrahedron_soup<Point>& soup)
{
  double volume = 0, edges = 0;
  for(const auto& t : soup.tetrahedra) {
    const Point &a = soup.points[t[0]], &b = soup.points[t[1]], &c = soup.points[t[2]], &d = soup.points[t[3]];
    volume += CGAL::to_double(CGAL::volume(a, b, c, d));
    for(int i = 0; i < 4; ++i)
      for(int j = i + 1; j < 4; ++j) edges += std::sqrt(CGAL::to_double(CGAL::squared_distance(soup.points[t[i]], soup.points[t[j]])));
  }
  const double n = double(std::max<std::size_t>(1, soup.tetrahedra.size()));
  return {volume / n, edges / (6 * n)};
}

// TetGen with the given switches (for instance "pq1.414a0.1Q") on the surface.
template <class Point>
bool tetgen_mesh(const CGAL::Surface_mesh<Point>& surface, const std::string& switches,
                 CGAL::Meccano_3::Tetrahedron_soup<Point>& soup)
{
  tetgenio in, out;
  in.firstnumber = 0;
  in.numberofpoints = static_cast<int>(surface.number_of_vertices());
  in.pointlist = new REAL[3 * in.numberofpoints];
  for(auto v : vertices(surface))
    for(int k = 0; k < 3; ++k) in.pointlist[3 * std::size_t(v) + k] = CGAL::to_double(surface.point(v)[k]);
  in.numberoffacets = static_cast<int>(surface.number_of_faces());
  in.facetlist = new tetgenio::facet[in.numberoffacets];
  for(auto f : faces(surface)) {
    tetgenio::facet& facet = in.facetlist[std::size_t(f)];
    tetgenio::init(&facet);
    facet.numberofpolygons = 1;
    facet.polygonlist = new tetgenio::polygon[1];
    tetgenio::polygon& polygon = facet.polygonlist[0];
    tetgenio::init(&polygon);
    polygon.numberofvertices = 3;
    polygon.vertexlist = new int[3];
    int i = 0;
    for(auto v : vertices_around_face(halfedge(f, surface), surface)) polygon.vertexlist[i++] = int(v);
  }
  std::vector<char> s(switches.begin(), switches.end());
  s.push_back('\0');
  try {
    tetrahedralize(s.data(), &in, &out);
  } catch(...) { // TetGen throws an int on failure
    return false;
  }
  soup = CGAL::Meccano_3::Tetrahedron_soup<Point>();
  for(int i = 0; i < out.numberofpoints; ++i)
    soup.points.emplace_back(out.pointlist[3 * i], out.pointlist[3 * i + 1], out.pointlist[3 * i + 2]);
  for(int t = 0; t < out.numberoftetrahedra; ++t) {
    const int* c = out.tetrahedronlist + t * out.numberofcorners;
    soup.tetrahedra.push_back({std::uint32_t(c[0]), std::uint32_t(c[1]), std::uint32_t(c[2]), std::uint32_t(c[3])});
  }
  soup.boundary_triangles = CGAL::Meccano_3::boundary_faces(soup.tetrahedra);
  return !soup.tetrahedra.empty();
}

// Mesh_3 with facet and cell sizes `edge`, facet distance `distance`, angle 25 degrees and radius-edge
// ratio 3; with `optimize`, ODT smoothing, perturbation and exudation, otherwise none.
template <class K>
bool mesh_3_mesh(const CGAL::Surface_mesh<typename K::Point_3>& surface, double edge, double distance, bool optimize,
                 CGAL::Meccano_3::Tetrahedron_soup<typename K::Point_3>& soup)
{
  // Mesh_3's own domain of a polyhedral surface, with its default patch ids.
  using Domain = CGAL::Polyhedral_mesh_domain_3<CGAL::Surface_mesh<typename K::Point_3>, K>;
  using Triangulation = typename CGAL::Mesh_triangulation_3<Domain>::type;
  using C3T3 = CGAL::Mesh_complex_3_in_triangulation_3<Triangulation>;
  using Criteria = CGAL::Mesh_criteria_3<Triangulation>;
  const Domain domain(surface);
  namespace P = CGAL::parameters;
  const Criteria criteria(P::facet_angle = 25, P::facet_size = edge, P::facet_distance = distance,
                          P::cell_radius_edge_ratio = 3, P::cell_size = edge);
  const C3T3 c3t3 = optimize ? CGAL::make_mesh_3<C3T3>(domain, criteria, P::odt(), P::perturb(), P::exude())
                             : CGAL::make_mesh_3<C3T3>(domain, criteria, P::no_perturb(), P::no_exude());
  CGAL::Meccano_3::c3t3_to_tetrahedron_soup(c3t3, soup);
  return !soup.tetrahedra.empty();
}

} // namespace meccano_benchmark

#endif // MECCANO_3_BENCHMARK_OTHER_MESHERS_H
