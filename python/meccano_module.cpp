// Copyright (c) 2026 The Meccano_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The Python module `meccano` (pybind11): numpy arrays in, numpy arrays out.
//   meccano.mesh(vertices, faces, relative_tolerance=0.001, tolerance=None, threads=None, ...)
//   meccano.mesh_file(path, ...)
//   meccano.untangle(points, tetrahedra, fixed, max_sweeps=100)
// A refused input or a failed run raises meccano.MeccanoError, whose `code` is the error's name
// ("not_closed", "inverted_tetrahedra", ...) and whose message has the figures.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Meccano_3/mesh_quality.h>
#include <CGAL/Meccano_3/surface_diagnosis.h>
#include <CGAL/Meccano_3/surface_locations.h>
#include <CGAL/Meccano_3/untangle_and_smooth.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/meccano_mesh_3.h>

#include "report.h"

#include <boost/unordered_map.hpp>

#include <pybind11/eval.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/global_control.h>
#endif

#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace py = pybind11;
namespace M3 = CGAL::Meccano_3;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Surface = CGAL::Surface_mesh<K::Point_3>;

namespace {

template <class T>
using Array = py::array_t<T, py::array::c_style | py::array::forcecast>;

// Raises meccano.MeccanoError(code, message), its `code` attribute the error's name.
[[noreturn]] void raise(M3::Error_code code, const std::string& message)
{
  const py::object type = py::module_::import("meccano").attr("MeccanoError");
  const py::object error = type(std::string(M3::error_name(code)) + ": " + message);
  error.attr("code") = M3::error_name(code);
  PyErr_SetObject(type.ptr(), error.ptr());
  throw py::error_already_set();
}

// An n x columns array of `values`.
template <class T, class Row>
Array<T> rows(const std::vector<Row>& values, std::size_t columns)
{
  Array<T> a({values.size(), columns});
  T* out = a.mutable_data();
  for(const Row& r : values)
    for(std::size_t k = 0; k < columns; ++k) *out++ = static_cast<T>(r[k]);
  return a;
}

template <class T>
Array<T> column(const std::vector<T>& values)
{
  Array<T> a(values.size());
  std::copy(values.begin(), values.end(), a.mutable_data());
  return a;
}

// The report as a dict, through its JSON (the same figures as `meccano_mesh_3 --stats`).
py::object as_dict(const M3::Meccano_result& result)
{
  std::ostringstream text;
  {
    M3::IO::Json_writer json(text);
    json.begin_object();
    M3::IO::write_json(json, "result", result);
    json.end_object();
  }
  return py::module_::import("json").attr("loads")(text.str())["result"];
}

struct Mesh_options
{
  double relative_tolerance;
  std::optional<double> tolerance;
  std::optional<int> threads;
  int max_level, max_sweeps, repair_rounds, tolerance_retries, quality_refinement_rounds;
  double retry_tolerance_factor, max_work;
  bool boundary_sliding;
  std::optional<double> size;
};

// Meshes the accepted `surface` with the GIL released, and gives the mesh as arrays.
// `surface` is the output of the accepted `diagnosis`: the library does not check it again.
py::dict mesh_surface(const Surface& surface, const M3::Surface_diagnosis& diagnosis, const Mesh_options& o)
{
  using C3T3 = M3::Default_mesh_complex_3<K>::type;
  C3T3 c3t3;
  boost::unordered_map<C3T3::Vertex_handle, K::Point_3> cube_of;
  M3::Meccano_result result;
  M3::Tetrahedron_soup<K::Point_3> soup;
  std::vector<M3::Surface_location> locations;
  std::vector<double> quality;
  std::vector<std::array<double, 3>> cube_points;
  {
    py::gil_scoped_release unlocked;
#ifdef CGAL_LINKED_WITH_TBB
    std::unique_ptr<tbb::global_control> threads;
    if(o.threads)
      threads = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, *o.threads);
#endif
    result = CGAL::meccano_mesh_3(surface, c3t3,
                                  M3::parameters::parameterization_map(boost::make_assoc_property_map(cube_of))
                                    .relative_tolerance(o.relative_tolerance)
                                    .tolerance(o.tolerance.value_or(0.))
                                    .max_level(o.max_level)
                                    .max_sweeps(o.max_sweeps)
                                    .repair_rounds(o.repair_rounds)
                                    .tolerance_retries(o.tolerance_retries)
                                    .retry_tolerance_factor(o.retry_tolerance_factor)
                                    .quality_refinement_rounds(o.quality_refinement_rounds)
                                    .max_work(o.max_work)
                                    .boundary_sliding(o.boundary_sliding)
                                    .cell_size(o.size.value_or(std::numeric_limits<double>::infinity()))
                                    .input_diagnosis(diagnosis));
    if(result.success()) {
      boost::unordered_map<C3T3::Vertex_handle, std::uint32_t> index;
      M3::c3t3_to_tetrahedron_soup(c3t3, soup, &index);
      cube_points.resize(soup.points.size());
      for(const auto& [v, i] : index) {
        const K::Point_3& c = cube_of.at(v);
        cube_points[i] = {c.x(), c.y(), c.z()};
      }
      for(const auto& t : soup.tetrahedra)
        quality.push_back(M3::mean_ratio(soup.points[t[0]], soup.points[t[1]], soup.points[t[2]], soup.points[t[3]]));
      locations = M3::boundary_locations(soup, surface);
    }
  }
  if(!result.success()) raise(result.status, result.message);
  std::vector<std::array<double, 3>> points;
  for(const auto& p : soup.points) points.push_back({p.x(), p.y(), p.z()});
  std::vector<std::int64_t> triangle;
  std::vector<std::array<double, 3>> barycentric;
  for(const M3::Surface_location& l : locations) {
    triangle.push_back(l.triangle == M3::Surface_location::none ? -1 : std::int64_t(l.triangle));
    barycentric.push_back(l.barycentric);
  }
  std::vector<std::array<double, 3>> surface_points;
  for(auto v : vertices(surface)) {
    const K::Point_3& p = surface.point(v);
    surface_points.push_back({p.x(), p.y(), p.z()});
  }
  std::vector<std::array<std::uint32_t, 3>> surface_triangles;
  for(auto f : faces(surface)) {
    const auto h = halfedge(f, surface);
    surface_triangles.push_back({std::uint32_t(source(h, surface)), std::uint32_t(target(h, surface)),
                                 std::uint32_t(target(next(h, surface), surface))});
  }
  std::vector<std::int32_t> patches(soup.boundary_patches.begin(), soup.boundary_patches.end());
  py::dict d;
  d["points"] = rows<double>(points, 3);
  d["tetrahedra"] = rows<std::int64_t>(soup.tetrahedra, 4);
  d["cube_points"] = rows<double>(cube_points, 3);
  d["boundary_faces"] = rows<std::int64_t>(soup.boundary_triangles, 3);
  d["boundary_patches"] = column(patches);
  d["quality"] = column(quality);
  d["surface_points"] = rows<double>(surface_points, 3);
  d["surface_triangles"] = rows<std::int64_t>(surface_triangles, 3);
  d["surface_triangle"] = column(triangle);
  d["barycentric"] = rows<double>(barycentric, 3);
  d["stats"] = as_dict(result);
  return d;
}

py::dict mesh_arrays(const Array<double>& vertices, const Array<std::int64_t>& faces, const Mesh_options& o)
{
  if(vertices.ndim() != 2 || vertices.shape(1) != 3) throw py::value_error("vertices must be an n x 3 array");
  if(faces.ndim() != 2 || faces.shape(1) != 3) throw py::value_error("faces must be an m x 3 array of triangles");
  std::vector<K::Point_3> points;
  const double* v = vertices.data();
  for(py::ssize_t i = 0; i < vertices.shape(0); ++i, v += 3) points.emplace_back(v[0], v[1], v[2]);
  std::vector<std::vector<std::size_t>> polygons;
  const std::int64_t* f = faces.data();
  for(py::ssize_t i = 0; i < faces.shape(0); ++i, f += 3) {
    for(int k = 0; k < 3; ++k)
      if(f[k] < 0 || f[k] >= vertices.shape(0))
        throw py::index_error("faces[" + std::to_string(i) + "] refers to vertex " + std::to_string(f[k]) + " of " +
                              std::to_string(vertices.shape(0)));
    polygons.push_back({std::size_t(f[0]), std::size_t(f[1]), std::size_t(f[2])});
  }
  Surface surface;
  const M3::Surface_diagnosis diagnosis = M3::diagnose_polygon_soup(points, polygons, surface);
  if(!diagnosis.accepted()) raise(diagnosis.status, diagnosis.message);
  return mesh_surface(surface, diagnosis, o);
}

py::dict mesh_file(const std::string& path, const Mesh_options& o)
{
  Surface surface;
  const M3::Surface_diagnosis diagnosis = M3::diagnose_surface_file(path, surface);
  if(!diagnosis.accepted()) raise(diagnosis.status, path + ": " + diagnosis.message);
  return mesh_surface(surface, diagnosis, o);
}

// Untangles and smooths `points` (moved in a copy) with the vertices where `fixed` is true held.
py::tuple untangle(const Array<double>& points, const Array<std::int64_t>& tetrahedra, const Array<bool>& fixed,
                   int max_sweeps)
{
  if(points.ndim() != 2 || points.shape(1) != 3) throw py::value_error("points must be an n x 3 array");
  if(tetrahedra.ndim() != 2 || tetrahedra.shape(1) != 4) throw py::value_error("tetrahedra must be an m x 4 array");
  if(fixed.ndim() != 1 || fixed.shape(0) != points.shape(0)) throw py::value_error("fixed must have one value per point");
  if(max_sweeps < 0) throw py::value_error("max_sweeps must be at least 0");
  std::vector<std::array<double, 3>> p(std::size_t(points.shape(0)));
  std::copy(points.data(), points.data() + 3 * p.size(), p.front().data());
  std::vector<std::array<std::uint32_t, 4>> t(std::size_t(tetrahedra.shape(0)));
  const std::int64_t* id = tetrahedra.data();
  for(auto& tet : t)
    for(auto& v : tet) {
      if(*id < 0 || *id >= points.shape(0)) throw py::index_error("a tetrahedron refers to a vertex out of range");
      v = std::uint32_t(*id++);
    }
  std::vector<M3::Vertex_freedom> freedom(p.size(), M3::Vertex_freedom::FREE);
  for(std::size_t v = 0; v < p.size(); ++v)
    if(fixed.data()[v]) freedom[v] = M3::Vertex_freedom::FIXED;
  M3::Untangling_options options;
  options.max_sweeps = max_sweeps;
  M3::Untangling_report report;
  {
    py::gil_scoped_release unlocked;
    report = M3::untangle_and_smooth(p, t, freedom, options);
  }
  std::ostringstream text;
  {
    M3::IO::Json_writer json(text);
    json.begin_object();
    M3::IO::write_json(json, "untangling", report);
    json.end_object();
  }
  return py::make_tuple(rows<double>(p, 3), py::module_::import("json").attr("loads")(text.str())["untangling"]);
}

} // namespace

PYBIND11_MODULE(meccano, m)
{
  m.doc() = "The meccano method (Meccano_3): a tetrahedral mesh of a closed genus-zero solid and its volume "
            "parameterization onto a cube.";
  // The error type: `code` is the error's name, its message has the figures.
  py::exec("class MeccanoError(RuntimeError):\n"
           "    \"\"\"A refused input or a failed run; `code` is the error's name (not_closed, ...).\"\"\"\n"
           "    code = None\n",
           m.attr("__dict__"));
  auto options = [](double relative_tolerance, std::optional<double> tolerance, std::optional<int> threads,
                    int max_level, int max_sweeps, int repair_rounds, int tolerance_retries,
                    double retry_tolerance_factor, int quality_refinement_rounds, double max_work,
                    bool boundary_sliding, std::optional<double> size) {
    if(threads && *threads < 1) throw py::value_error("threads must be at least 1");
    if(size && !(*size > 0 && std::isfinite(*size)))
      throw py::value_error("size must be a positive finite length, not " + std::to_string(*size));
    return Mesh_options{relative_tolerance, tolerance, threads, max_level, max_sweeps, repair_rounds,
                        tolerance_retries, quality_refinement_rounds, retry_tolerance_factor, max_work,
                        boundary_sliding, size};
  };
  const char* returns =
    "Returns a dict of numpy arrays: points (n x 3), tetrahedra (m x 4, positively oriented), cube_points (n x "
    "3, each vertex's point of the unit cube), boundary_faces (k x 3, outward), boundary_patches (k, the cube "
    "face id 1..6), quality (m, mean ratio), surface_points and surface_triangles (the surface as the input "
    "check accepted it), surface_triangle (n, the surface triangle each boundary vertex lies on, -1 for inner "
    "vertices) and barycentric (n x 3, its coordinates there, with respect to surface_triangles' vertices); "
    "and stats, the figures of every stage (those of meccano_mesh_3 --stats). size, if given, bounds every edge's "
    "length in the solid (in the input's units), besides the tolerance (meccano_mesh_3 --size). Raises "
    "MeccanoError.";
  m.def(
    "mesh",
    [options](const Array<double>& vertices, const Array<std::int64_t>& faces, double relative_tolerance,
              std::optional<double> tolerance, std::optional<int> threads, int max_level, int max_sweeps,
              int repair_rounds, int tolerance_retries, double retry_tolerance_factor, int quality_refinement_rounds,
              double max_work, bool boundary_sliding, std::optional<double> size) {
      return mesh_arrays(vertices, faces,
                         options(relative_tolerance, tolerance, threads, max_level, max_sweeps, repair_rounds,
                                 tolerance_retries, retry_tolerance_factor, quality_refinement_rounds, max_work,
                                 boundary_sliding, size));
    },
    py::arg("vertices"), py::arg("faces"), py::arg("relative_tolerance") = M3::defaults::relative_tolerance,
    py::arg("tolerance") = py::none(), py::arg("threads") = py::none(), py::arg("max_level") = M3::defaults::max_level,
    py::arg("max_sweeps") = M3::defaults::max_sweeps, py::arg("repair_rounds") = M3::defaults::repair_rounds,
    py::arg("tolerance_retries") = M3::defaults::tolerance_retries,
    py::arg("retry_tolerance_factor") = M3::defaults::retry_tolerance_factor,
    py::arg("quality_refinement_rounds") = M3::defaults::quality_refinement_rounds, py::arg("max_work") = M3::defaults::max_work,
    py::arg("boundary_sliding") = true, py::arg("size") = py::none(),
    (std::string("Meshes the solid bounded by the closed genus-zero triangle surface (vertices: n x 3, faces: "
                 "m x 3 vertex indices). ") + returns).c_str());
  m.def(
    "mesh_file",
    [options](const std::string& path, double relative_tolerance, std::optional<double> tolerance,
              std::optional<int> threads, int max_level, int max_sweeps, int repair_rounds, int tolerance_retries,
              double retry_tolerance_factor, int quality_refinement_rounds, double max_work, bool boundary_sliding,
              std::optional<double> size) {
      return mesh_file(path, options(relative_tolerance, tolerance, threads, max_level, max_sweeps, repair_rounds,
                                     tolerance_retries, retry_tolerance_factor, quality_refinement_rounds, max_work,
                                     boundary_sliding, size));
    },
    py::arg("path"), py::arg("relative_tolerance") = M3::defaults::relative_tolerance, py::arg("tolerance") = py::none(),
    py::arg("threads") = py::none(), py::arg("max_level") = M3::defaults::max_level,
    py::arg("max_sweeps") = M3::defaults::max_sweeps, py::arg("repair_rounds") = M3::defaults::repair_rounds,
    py::arg("tolerance_retries") = M3::defaults::tolerance_retries,
    py::arg("retry_tolerance_factor") = M3::defaults::retry_tolerance_factor,
    py::arg("quality_refinement_rounds") = M3::defaults::quality_refinement_rounds, py::arg("max_work") = M3::defaults::max_work,
    py::arg("boundary_sliding") = true, py::arg("size") = py::none(),
    (std::string("Meshes the solid bounded by the surface in the file (OFF, OBJ, STL, PLY, ...). ") + returns).c_str());
  m.def("untangle", &untangle, py::arg("points"), py::arg("tetrahedra"), py::arg("fixed"), py::arg("max_sweeps") = 100,
        "Untangles and smooths a tetrahedral mesh: the points where `fixed` is false move. Returns the new points "
        "(n x 3) and the run's figures (a dict).");
}
