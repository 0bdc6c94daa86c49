// Copyright (c) 2026 The Meccano_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The input check of the meccano method: is this the closed, manifold, connected, genus-zero,
// non-degenerate, self-intersection-free surface of a solid? Every refusal has its own code and the
// figures behind it; nothing is built from a refused input.

#ifndef CGAL_MECCANO_3_SURFACE_DIAGNOSIS_H
#define CGAL_MECCANO_3_SURFACE_DIAGNOSIS_H

#include <CGAL/license/Meccano_3.h>

#include <CGAL/Meccano_3/Meccano_result.h>
#include <CGAL/Meccano_3/internal/polygon_soup_topology.h>
#include <CGAL/Meccano_3/internal/surface_file_counts.h>

#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/polygon_mesh_to_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Polygon_mesh_processing/shape_predicates.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/tags.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <istream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Meccano_3 {

namespace internal {

// The largest polygon the check triangulates (its simplicity test is quadratic in the vertices).
constexpr std::size_t max_triangulated_polygon = 10000;

inline void describe_diagnosis(Surface_diagnosis& d)
{
  std::ostringstream problems;
  auto add = [&](const std::string& s) {
    if(problems.tellp() > 0) problems << "; ";
    problems << s;
  };
  auto plural = [](std::size_t n, const char* one, const char* many) {
    return std::to_string(n) + " " + (n == 1 ? one : many);
  };
  Error_code first = Error_code::SUCCESS;
  auto refuse = [&](Error_code c, const std::string& s) {
    if(first == Error_code::SUCCESS) first = c;
    add(s);
  };

  if(d.non_manifold_edges > 0 || d.non_manifold_vertices > 0) {
    std::string what;
    if(d.non_manifold_edges > 0)
      what = plural(d.non_manifold_edges, "edge", "edges") + " shared by more than two faces";
    if(d.non_manifold_vertices > 0)
      what += (what.empty() ? "" : ", ") + plural(d.non_manifold_vertices, "vertex", "vertices") +
              " whose faces form several fans";
    refuse(Error_code::NON_MANIFOLD, "not manifold: " + what);
  }
  else if(!d.orientable)
    refuse(Error_code::NON_MANIFOLD, "not orientable: the faces cannot be oriented consistently");
  if(d.border_edges > 0)
    refuse(Error_code::NOT_CLOSED, "not closed: " + plural(d.border_edges, "border edge", "border edges") +
                                     (d.border_cycles > 0
                                        ? " around " + plural(d.border_cycles, "hole", "holes")
                                        : std::string()));
  if(d.components > 1)
    refuse(Error_code::SEVERAL_COMPONENTS,
           std::to_string(d.components) + " connected components (one is needed)");
  if(d.genus > 0)
    refuse(Error_code::NONZERO_GENUS,
           "genus " + std::to_string(d.genus) + " (a single-cube meccano needs genus 0)");
  if(d.degenerate_faces > 0)
    refuse(Error_code::DEGENERATE_FACES, plural(d.degenerate_faces, "face", "faces") + " of zero area");
  if(d.non_simple_polygons > 0)
    refuse(Error_code::DEGENERATE_FACES,
           plural(d.non_simple_polygons, "face", "faces") + " of more than four vertices that " +
             (d.non_simple_polygons == 1 ? "is" : "are") + " not a simple polygon in its plane (or has more than " +
             std::to_string(max_triangulated_polygon) + " vertices): it cannot be triangulated");
  if(d.self_intersecting_pairs > 0)
    refuse(Error_code::SELF_INTERSECTING,
           "self-intersecting: " + plural(d.self_intersecting_pairs, "pair", "pairs") +
             " of intersecting faces");

  d.status = first;
  std::ostringstream msg;
  if(first == Error_code::SUCCESS) {
    msg << "accepted: closed manifold surface, one component, genus 0, " << d.vertices
        << " vertices, " << d.faces << " triangles, no degenerate face, no self-intersection";
  } else {
    msg << "refused (" << error_name(first) << "): " << problems.str();
  }
  d.message = msg.str();
}

// Removes repeated consecutive vertices; returns false when fewer than three distinct ones remain
// or when a vertex repeats further apart (a pinched polygon).
template <class Polygon>
bool simplify_polygon(Polygon& polygon)
{
  Polygon kept;
  for(std::size_t i = 0; i < polygon.size(); ++i)
    if(polygon[i] != polygon[(i + 1) % polygon.size()]) kept.push_back(polygon[i]);
  polygon.swap(kept);
  Polygon sorted = polygon;
  std::sort(sorted.begin(), sorted.end());
  return polygon.size() >= 3 && std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end();
}

// Whether a polygon of more than four vertices is simple, with a clearance, seen along its Newell
// normal: then CGAL's triangulation of a face (a constrained Delaunay triangulation of the polygon in
// that projection) gets no crossing or touching constraint, which it does not survive.
template <class Point, class Polygon>
bool is_simple_in_its_plane(const std::vector<Point>& points, const Polygon& polygon)
{
  const std::size_t k = polygon.size();
  if(k > max_triangulated_polygon) return false;
  std::vector<std::array<double, 3>> p(k);
  for(std::size_t i = 0; i < k; ++i) {
    const Point& point = points[polygon[i]];
    p[i] = {CGAL::to_double(point.x()), CGAL::to_double(point.y()), CGAL::to_double(point.z())};
  }
  std::array<double, 3> n = {0, 0, 0};
  for(std::size_t i = 0; i < k; ++i) {
    const std::array<double, 3>& a = p[i], & b = p[(i + 1) % k];
    n[0] += (a[1] - b[1]) * (a[2] + b[2]);
    n[1] += (a[2] - b[2]) * (a[0] + b[0]);
    n[2] += (a[0] - b[0]) * (a[1] + b[1]);
  }
  const double length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  if(!(length > 0) || !std::isfinite(length)) return false;
  for(double& c : n) c /= length;
  // An orthonormal basis (u, v) of the plane orthogonal to n.
  std::array<double, 3> u = std::abs(n[0]) < 0.6 ? std::array<double, 3>{0, -n[2], n[1]}
                                                 : std::array<double, 3>{-n[1], n[0], 0};
  const double u_length = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
  for(double& c : u) c /= u_length;
  const std::array<double, 3> v = {n[1] * u[2] - n[2] * u[1], n[2] * u[0] - n[0] * u[2], n[0] * u[1] - n[1] * u[0]};
  std::vector<std::array<double, 2>> q(k);
  double extent = 0;
  for(std::size_t i = 0; i < k; ++i) {
    q[i] = {u[0] * p[i][0] + u[1] * p[i][1] + u[2] * p[i][2], v[0] * p[i][0] + v[1] * p[i][1] + v[2] * p[i][2]};
    extent = std::max({extent, std::abs(q[i][0] - q[0][0]), std::abs(q[i][1] - q[0][1])});
  }
  const double clearance = 1e-9 * extent;
  auto cross = [&](std::size_t a, std::size_t b, std::size_t c) {
    return (q[b][0] - q[a][0]) * (q[c][1] - q[a][1]) - (q[b][1] - q[a][1]) * (q[c][0] - q[a][0]);
  };
  // The distance from vertex j to edge (a, b), compared with the clearance.
  auto clear_of_edge = [&](std::size_t j, std::size_t a, std::size_t b) {
    const double ex = q[b][0] - q[a][0], ey = q[b][1] - q[a][1];
    const double wx = q[j][0] - q[a][0], wy = q[j][1] - q[a][1];
    const double l2 = ex * ex + ey * ey;
    const double t = l2 > 0 ? std::clamp((wx * ex + wy * ey) / l2, 0., 1.) : 0.;
    const double dx = wx - t * ex, dy = wy - t * ey;
    return dx * dx + dy * dy > clearance * clearance;
  };
  for(std::size_t a = 0; a < k; ++a) {
    const std::size_t b = (a + 1) % k;
    for(std::size_t j = 0; j < k; ++j)
      if(j != a && j != b && !clear_of_edge(j, a, b)) return false;
    // With every vertex clear of every other edge, two edges meet only by crossing.
    for(std::size_t c = b + 1; c < k; ++c) {
      const std::size_t e = (c + 1) % k;
      if(e == a) continue;
      const bool straddles = (cross(a, b, c) > 0) != (cross(a, b, e) > 0) &&
                             (cross(c, e, a) > 0) != (cross(c, e, b) > 0);
      if(straddles) return false;
    }
  }
  return true;
}

// Keeps the polygons simplify_polygon() accepts; returns how many it dropped.
template <class Polygon>
std::size_t drop_degenerate_polygons(std::vector<Polygon>& polygons)
{
  std::vector<Polygon> kept;
  kept.reserve(polygons.size());
  for(Polygon& polygon : polygons)
    if(simplify_polygon(polygon)) kept.push_back(std::move(polygon));
  const std::size_t dropped = polygons.size() - kept.size();
  polygons.swap(kept);
  return dropped;
}

inline void set_topology(const Polygon_soup_topology& t, Surface_diagnosis& d)
{
  d.edges = t.edges;
  d.border_edges = t.border_edges;
  d.non_manifold_edges = t.non_manifold_edges;
  d.non_manifold_vertices = t.non_manifold_vertices;
  d.components = t.components;
}

// The checks before any repair: something to read, finite coordinates, existing points.
template <class Point, class Polygon>
bool refuse_unreadable_soup(const std::vector<Point>& points, const std::vector<Polygon>& polygons,
                            Surface_diagnosis& d)
{
  if(points.empty() || polygons.empty()) {
    d.status = Error_code::EMPTY_INPUT;
    d.message = "refused (empty_input): " + std::to_string(points.size()) + " points and " +
                std::to_string(polygons.size()) + " faces";
    return true;
  }
  for(const Point& p : points)
    if(!std::isfinite(CGAL::to_double(p.x())) || !std::isfinite(CGAL::to_double(p.y())) ||
       !std::isfinite(CGAL::to_double(p.z()))) {
      d.status = Error_code::UNREADABLE_INPUT;
      d.message = "refused (unreadable_input): a point has a coordinate that is not a finite number";
      return true;
    }
  // Readers do not all check the indices (OBJ's are 1-based, 0 becomes -1).
  for(std::size_t f = 0; f < polygons.size(); ++f)
    for(const auto v : polygons[f])
      if(!(static_cast<std::size_t>(v) < points.size())) {
        d.status = Error_code::UNREADABLE_INPUT;
        d.message = "refused (unreadable_input): face " + std::to_string(f) + " refers to point " +
                    std::to_string(static_cast<long long>(v)) + ", which does not exist (" +
                    std::to_string(points.size()) + " points, numbered from 0)";
        return true;
      }
  return false;
}

// Coincident points are merged only where that stitches borders (STL repeats every vertex) without
// pinching the surface: two distinct vertices at one place on a closed surface are a
// self-intersection, which the geometric check reports as such.
template <class Point, class Polygon>
void merge_points_that_stitch_borders(std::vector<Point>& points, std::vector<Polygon>& polygons,
                                      std::vector<Polygon_edge_use>& uses, Surface_diagnosis& d)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  if(d.border_edges == 0) return;
  std::vector<Point> merged_points = points;
  std::vector<Polygon> merged_polygons = polygons;
  const std::size_t merged = PMP::merge_duplicate_points_in_polygon_soup(merged_points, merged_polygons);
  Surface_diagnosis m = d;
  std::vector<Polygon_edge_use> merged_uses;
  if(merged > 0) {
    // Merging can collapse a polygon's vertices (a face with two corners at one place).
    m.degenerate_faces += drop_degenerate_polygons(merged_polygons);
    m.isolated_points += PMP::remove_isolated_points_in_polygon_soup(merged_points, merged_polygons);
    merged_uses = sorted_edge_uses(merged_polygons);
    set_topology(polygon_soup_topology(merged_points.size(), merged_polygons, merged_uses), m);
  }
  const bool pure_soup = d.border_edges == d.edges;
  if(merged > 0 && !merged_polygons.empty() && m.border_edges < d.border_edges &&
     (pure_soup || m.non_manifold_edges + m.non_manifold_vertices <=
                     d.non_manifold_edges + d.non_manifold_vertices)) {
    d = m;
    d.merged_points = merged;
    d.notes.push_back("merged " + std::to_string(merged) + " duplicate points");
    points.swap(merged_points);
    polygons.swap(merged_polygons);
    uses.swap(merged_uses);
  }
}

// Orients a manifold soup consistently and counts the polygons to triangulate; false when it is not
// orientable or a polygon is not simple (`d` then says why).
template <class Point, class Polygon>
bool orient_polygon_soup(const std::vector<Point>& points, std::vector<Polygon>& polygons,
                         const std::vector<Polygon_edge_use>& uses, Surface_diagnosis& d)
{
  const std::vector<Polygon> as_read = polygons;
  d.orientable = orient_manifold_polygon_soup(polygons, uses);
  if(!d.orientable) return false;
  for(std::size_t i = 0; i < polygons.size(); ++i)
    if(polygons[i] != as_read[i]) ++d.reoriented_polygons;
  if(d.reoriented_polygons > 0)
    d.notes.push_back("flipped " + std::to_string(d.reoriented_polygons) + " faces to agree with their neighbours");
  for(const Polygon& polygon : polygons) {
    if(polygon.size() > 3) ++d.triangulated_polygons;
    if(polygon.size() > 4 && !is_simple_in_its_plane(points, polygon)) ++d.non_simple_polygons;
  }
  return d.non_simple_polygons == 0;
}

// The counts of the triangle mesh made from the soup: borders, genus, degenerate faces, self-intersections.
template <class TriangleMesh>
void count_triangle_mesh(const TriangleMesh& mesh, Surface_diagnosis& d)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  d.vertices = num_vertices(mesh);
  d.edges = num_edges(mesh);
  d.faces = num_faces(mesh);
  d.border_edges = 0;
  for(auto h : halfedges(mesh))
    if(is_border(h, mesh)) ++d.border_edges;
  std::vector<typename boost::graph_traits<TriangleMesh>::halfedge_descriptor> cycles;
  PMP::extract_boundary_cycles(mesh, std::back_inserter(cycles));
  d.border_cycles = cycles.size();
  // Euler: the sum over components of (2 - 2g - b) is V - E + F.
  const long long chi = static_cast<long long>(d.vertices) - static_cast<long long>(d.edges) +
                        static_cast<long long>(d.faces);
  d.genus = static_cast<int>((2 * static_cast<long long>(d.components) - chi -
                              static_cast<long long>(d.border_cycles)) / 2);

  for(auto f : faces(mesh))
    if(PMP::is_degenerate_triangle_face(f, mesh)) ++d.degenerate_faces;

  // CGAL reports each degenerate face as a pair (f, f): those are counted above, not here.
  std::vector<std::pair<typename boost::graph_traits<TriangleMesh>::face_descriptor,
                        typename boost::graph_traits<TriangleMesh>::face_descriptor>> pairs;
  PMP::self_intersections<CGAL::Parallel_if_available_tag>(faces(mesh), mesh, std::back_inserter(pairs));
  d.self_intersecting_pairs = static_cast<std::size_t>(
    std::count_if(pairs.begin(), pairs.end(), [](const auto& p) { return p.first != p.second; }));
  d.self_intersections_checked = true;
}

} // namespace internal

/// \ingroup PkgMeccano3Mesh
/// Diagnoses a polygon soup and, when it is accepted, fills `out` with the triangulated surface,
/// oriented outward. Exact duplicate points are merged and unused points dropped; polygons with more
/// than three vertices are triangulated; an inward or inconsistent orientation is fixed. Each of these
/// repairs is said in `notes`. When the input is refused `out` is left empty.
template <class Point, class Polygon, class TriangleMesh>
Surface_diagnosis diagnose_polygon_soup(std::vector<Point> points, std::vector<Polygon> polygons,
                                        TriangleMesh& out)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  Surface_diagnosis d;
  clear(out);
  d.input_points = points.size();
  d.input_polygons = polygons.size();
  if(internal::refuse_unreadable_soup(points, polygons, d)) return d;

  d.degenerate_faces += internal::drop_degenerate_polygons(polygons);
  d.isolated_points = PMP::remove_isolated_points_in_polygon_soup(points, polygons);
  if(d.isolated_points > 0)
    d.notes.push_back("dropped " + std::to_string(d.isolated_points) + " points used by no face");
  if(polygons.empty()) {
    d.status = Error_code::EMPTY_INPUT;
    d.message = "refused (empty_input): no face with three distinct vertices";
    return d;
  }

  // The sorted edge uses serve the topology and, later, the orientation.
  std::vector<internal::Polygon_edge_use> uses = internal::sorted_edge_uses(polygons);
  internal::set_topology(internal::polygon_soup_topology(points.size(), polygons, uses), d);
  internal::merge_points_that_stitch_borders(points, polygons, uses, d);
  d.vertices = points.size();
  if(d.non_manifold_edges > 0 || d.non_manifold_vertices > 0 || !internal::orient_polygon_soup(points, polygons, uses, d)) {
    internal::describe_diagnosis(d);
    return d;
  }

  PMP::polygon_soup_to_polygon_mesh(points, polygons, out);
  if(d.triangulated_polygons > 0) {
    PMP::triangulate_faces(out);
    d.notes.push_back("triangulated " + std::to_string(d.triangulated_polygons) + " polygons");
  }
  internal::count_triangle_mesh(out, d);
  internal::describe_diagnosis(d);
  if(d.accepted()) {
    if(!PMP::is_outward_oriented(out)) {
      PMP::reverse_face_orientations(out);
      d.reversed_inward_orientation = true;
      d.notes.push_back("the surface faced inward: reversed to face outward");
    }
  } else {
    clear(out);
  }
  return d;
}

/// \ingroup PkgMeccano3Mesh
/// Reads any file that `CGAL::IO::read_polygon_soup()` reads (OFF, OBJ, STL, PLY, ...) and
/// diagnoses it as `diagnose_polygon_soup()` does.
template <class TriangleMesh>
Surface_diagnosis diagnose_surface_file(const std::string& path, TriangleMesh& out)
{
  using Point = typename boost::property_traits<
    typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::type>::value_type;
  std::vector<Point> points;
  std::vector<std::vector<std::size_t>> polygons;
  clear(out);
  Surface_diagnosis d;
  if(!std::ifstream(path)) {
    d.status = Error_code::UNREADABLE_INPUT;
    d.message = "refused (unreadable_input): cannot open '" + path + "'";
    return d;
  }
  std::string why;
  {
    std::ifstream header(path, std::ios::binary);
    std::error_code size_error;
    const std::uintmax_t bytes = std::filesystem::file_size(path, size_error);
    if(!size_error && !internal::counts_fit_file(header, bytes, why)) {
      d.status = Error_code::UNREADABLE_INPUT;
      d.message = "refused (unreadable_input): '" + path + "' is malformed: " + why;
      return d;
    }
  }
  bool read = false;
  try {
    read = CGAL::IO::read_polygon_soup(path, points, polygons, CGAL::parameters::verbose(false));
  } catch(const std::exception& e) { // a count in the file too large to allocate, or CGAL's own checks
    why = e.what();
  }
  if(!read) {
    d.status = Error_code::UNREADABLE_INPUT;
    d.message = "refused (unreadable_input): '" + path +
                "' is not a surface file CGAL reads (OFF, OBJ, STL, PLY, VTP, GOCAD, 3MF)" +
                (why.empty() ? std::string() : ": " + why);
    return d;
  }
  try {
    return diagnose_polygon_soup(std::move(points), std::move(polygons), out);
  } catch(const std::exception& e) { // CGAL's checks on a file no sane writer makes, or memory
    clear(out);
    d.status = Error_code::UNREADABLE_INPUT;
    d.message = "refused (unreadable_input): '" + path + "' could not be checked: " + e.what();
    return d;
  }
}

namespace internal {

// The surface as a polygon soup in the output's number type (doubles for the package's kernel).
template <class FaceGraph, class VertexPointMap, class Out_point>
void surface_to_soup(const FaceGraph& surface, VertexPointMap vpm, std::vector<Out_point>& converted,
                     std::vector<std::vector<std::size_t>>& polygons)
{
  using Point = typename boost::property_traits<VertexPointMap>::value_type;
  std::vector<Point> points;
  CGAL::Polygon_mesh_processing::polygon_mesh_to_polygon_soup(surface, points, polygons,
                                                              CGAL::parameters::vertex_point_map(vpm));
  converted.reserve(points.size());
  for(const Point& p : points)
    converted.emplace_back(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
}

// `surface`, which the caller says is the output of the accepted `diagnosis`, copied to `out`
// without the geometric checks: only what costs no more than the copy is verified (the counts,
// triangles, one closed, oriented, manifold piece of Euler characteristic 2), and a surface that does
// not match is refused as a parameter error.
template <class FaceGraph, class TriangleMesh, class VertexPointMap>
Surface_diagnosis copy_diagnosed_surface(const FaceGraph& surface, const Surface_diagnosis& diagnosis,
                                         TriangleMesh& out, VertexPointMap vpm)
{
  using Out_point = typename boost::property_traits<
    typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::type>::value_type;
  clear(out);
  if(!diagnosis.accepted()) return diagnosis;
  std::vector<Out_point> points;
  std::vector<std::vector<std::size_t>> polygons;
  surface_to_soup(surface, vpm, points, polygons);
  const bool triangles = std::all_of(polygons.begin(), polygons.end(), [](const auto& p) { return p.size() == 3; });
  if(triangles && points.size() == diagnosis.vertices && polygons.size() == diagnosis.faces) {
    const std::vector<Polygon_edge_use> uses = sorted_edge_uses(polygons);
    const Polygon_soup_topology topology = polygon_soup_topology(points.size(), polygons, uses);
    bool oriented = true; // every edge has two uses (no border, no non-manifold edge) in opposite directions
    for(std::size_t i = 0; i + 1 < uses.size() && oriented; i += 2)
      oriented = uses[i].forward != uses[i + 1].forward;
    const long long chi = static_cast<long long>(points.size()) - static_cast<long long>(topology.edges) +
                          static_cast<long long>(polygons.size());
    if(topology.border_edges == 0 && topology.non_manifold_edges == 0 && topology.non_manifold_vertices == 0 &&
       topology.components == 1 && oriented && chi == 2) {
      CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, polygons, out);
      return diagnosis;
    }
  }
  Surface_diagnosis refused;
  refused.status = Error_code::INVALID_PARAMETER;
  refused.message = "the input_diagnosis given is not that of this surface: it accepted " +
                    std::to_string(diagnosis.vertices) + " vertices and " + std::to_string(diagnosis.faces) +
                    " triangles of one closed genus-zero surface, the surface has " + std::to_string(points.size()) +
                    " vertices and " + std::to_string(polygons.size()) + " faces" +
                    (triangles ? "" : ", not all triangles");
  return refused;
}

} // namespace internal

/// \ingroup PkgMeccano3Mesh
/// Diagnoses a surface the caller already holds in any face graph; `out` receives the accepted,
/// triangulated, outward-oriented copy.
template <class FaceGraph, class TriangleMesh, class VertexPointMap>
Surface_diagnosis diagnose_surface(const FaceGraph& surface, TriangleMesh& out, VertexPointMap vpm)
{
  using Out_point = typename boost::property_traits<
    typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::type>::value_type;
  std::vector<Out_point> points;
  std::vector<std::vector<std::size_t>> polygons;
  internal::surface_to_soup(surface, vpm, points, polygons);
  return diagnose_polygon_soup(std::move(points), std::move(polygons), out);
}

/// \ingroup PkgMeccano3Mesh
template <class FaceGraph, class TriangleMesh>
Surface_diagnosis diagnose_surface(const FaceGraph& surface, TriangleMesh& out)
{
  return diagnose_surface(surface, out, get(CGAL::vertex_point, surface));
}

} // namespace Meccano_3
} // namespace CGAL

#endif // CGAL_MECCANO_3_SURFACE_DIAGNOSIS_H
