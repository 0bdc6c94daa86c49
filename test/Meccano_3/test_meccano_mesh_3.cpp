// Copyright (c) 2026 The Meccano_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// meccano_mesh_3 end to end: a valid mesh within the tolerance of the input, boundary facets carrying
// the six patch ids, a valid parameterization with the same connectivity, a consistent C3T3; errors for
// bad input; named parameters and the visitor; determinism.

#include "meccano_test_data.h"
#include "stress_shapes.h"

#include <CGAL/Meccano_3/Tetrahedron_soup.h>
#include <CGAL/Meccano_3/mesh_quality.h>
#include <CGAL/meccano_mesh_3.h>

#include <boost/unordered_map.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

namespace {

using namespace meccano_test;
namespace M3 = CGAL::Meccano_3;
using C3T3 = M3::Default_mesh_complex_3<K>::type;

struct Meshed
{
  M3::Meccano_result result;
  C3T3 c3t3;
  M3::Tetrahedron_soup<Point> soup, cube;
};

template <class NamedParameters>
std::unique_ptr<Meshed> mesh(const Mesh& surface, const NamedParameters& np)
{
  auto m = std::make_unique<Meshed>();
  boost::unordered_map<C3T3::Vertex_handle, Point> cube_of;
  m->result = CGAL::meccano_mesh_3(surface, m->c3t3, np.parameterization_map(boost::make_assoc_property_map(cube_of)));
  if(!m->result.success()) return m;
  boost::unordered_map<C3T3::Vertex_handle, std::uint32_t> index;
  M3::c3t3_to_tetrahedron_soup(m->c3t3, m->soup, &index);
  m->cube = m->soup;
  EXPECT_EQ(cube_of.size(), index.size());
  for(const auto& [v, i] : index) m->cube.points[i] = cube_of.at(v);
  return m;
}
std::unique_ptr<Meshed> mesh(const Mesh& surface, double relative_tolerance)
{
  return mesh(surface, M3::parameters::relative_tolerance(relative_tolerance));
}

// Everything the method promises about a successful run.
void expect_valid(const Meshed& m, const Mesh& surface, const std::string& name, double min_quality)
{
  const M3::Meccano_result& r = m.result;
  ASSERT_TRUE(r.success()) << name << ": " << r.message;
  // The mesh: every tetrahedron positively oriented (exact predicate), quality bounds.
  const M3::Mesh_quality q = M3::measure_mesh_quality(m.soup.points, m.soup.tetrahedra);
  EXPECT_EQ(q.tetrahedra, r.quality.tetrahedra) << name;
  EXPECT_EQ(q.inverted, 0u) << name;
  EXPECT_EQ(q.degenerate, 0u) << name;
  EXPECT_GE(q.min_mean_ratio, min_quality) << name;
  EXPECT_EQ(r.inverted_after_optimization, 0u) << name;
  // The C3T3: a valid data structure, all cells in subdomain 1, the boundary in the complex with the
  // six cube face ids.
  EXPECT_TRUE(m.c3t3.triangulation().tds().is_valid()) << name;
  EXPECT_EQ(m.c3t3.number_of_cells_in_complex(), r.quality.tetrahedra) << name;
  EXPECT_EQ(m.c3t3.number_of_facets_in_complex(), r.boundary.boundary_triangles) << name;
  for(auto c = m.c3t3.cells_in_complex_begin(); c != m.c3t3.cells_in_complex_end(); ++c) EXPECT_EQ(c->subdomain_index(), 1);
  std::set<int> patches(m.soup.boundary_patches.begin(), m.soup.boundary_patches.end());
  EXPECT_EQ(patches, (std::set<int>{1, 2, 3, 4, 5, 6})) << name;
  const M3::Boundary_check b = M3::check_boundary(m.soup.points.size(), m.soup.tetrahedra);
  EXPECT_TRUE(b.closed() && b.manifold()) << name;
  EXPECT_EQ(b.components, 1u) << name;
  EXPECT_EQ(b.boundary_triangles, m.soup.boundary_triangles.size()) << name;
  // The boundary within the tolerance of the input, both ways.
  const double distance = M3::two_sided_Hausdorff_distance(m.soup.points, m.soup.boundary_triangles, surface, 40000);
  EXPECT_LE(distance, r.tolerance) << name;
  // The parameterization: in the unit cube, boundary vertices on its boundary with the right face,
  // same tetrahedra, none inverted.
  const M3::Mesh_quality pq = M3::measure_mesh_quality(m.cube.points, m.cube.tetrahedra);
  EXPECT_EQ(pq.inverted + pq.degenerate, 0u) << name << ": the parameterization is a valid mesh of the cube";
  std::vector<char> on_boundary(m.cube.points.size(), 0);
  for(std::size_t t = 0; t < m.cube.boundary_triangles.size(); ++t) {
    const M3::Cube_face f = M3::cube_face(m.cube.boundary_patches[t]);
    ASSERT_NE(f, M3::Cube_face::NONE) << name << ": patch " << m.cube.boundary_patches[t];
    for(auto v : m.cube.boundary_triangles[t]) {
      on_boundary[v] = 1;
      EXPECT_EQ(CGAL::to_double(m.cube.points[v][M3::normal_axis(f)]), double(M3::face_coordinate(f)))
        << name << ", face " << M3::face_name(f);
    }
  }
  for(std::size_t v = 0; v < m.cube.points.size(); ++v)
    for(int k = 0; k < 3; ++k) {
      const double x = CGAL::to_double(m.cube.points[v][k]);
      if(on_boundary[v]) EXPECT_TRUE(x >= 0 && x <= 1) << name;
      else EXPECT_TRUE(x > 0 && x < 1) << name << ": inner vertices are inside the cube";
    }
}

// The cube faces as the output numbers them: 1 = +X (x = 1) to 6 = -Z (z = 0), as the stages do.
TEST(MeccanoResult, CubeFaceIdsDecodeAsTheStagesNumberThem)
{
  const char* names[] = {"+X", "-X", "+Y", "-Y", "+Z", "-Z"};
  const int axes[] = {0, 0, 1, 1, 2, 2}, coordinates[] = {1, 0, 1, 0, 1, 0};
  for(int id = 1; id <= 6; ++id) {
    const M3::Cube_face f = M3::cube_face(id);
    EXPECT_EQ(int(f), id);
    EXPECT_EQ(M3::normal_axis(f), axes[id - 1]);
    EXPECT_EQ(M3::face_coordinate(f), coordinates[id - 1]);
    EXPECT_EQ(M3::internal::face_id(axes[id - 1], coordinates[id - 1]), id);
    EXPECT_EQ(M3::internal::face_normal(id)[M3::normal_axis(f)], M3::face_coordinate(f) ? 1. : -1.);
    EXPECT_STREQ(M3::face_name(f), names[id - 1]);
  }
  for(int id : {-1, 0, 7, 255}) EXPECT_EQ(M3::cube_face(id), M3::Cube_face::NONE) << id;
  EXPECT_STREQ(M3::face_name(M3::Cube_face::NONE), "none");
  EXPECT_STREQ(M3::face_name(M3::Cube_face(9)), "none");
}

TEST(MeccanoMesh3, GeneratedShapes)
{
  const std::pair<const char*, Soup> shapes[] = {{"sphere", icosphere(3)},
                                                 {"ellipsoid", ellipsoid(3, 2., 1., 0.5)},
                                                 {"star blob", star_blob(4)},
                                                 {"box", box(4)}};
  for(const auto& [name, soup] : shapes) {
    const Mesh surface = accepted(soup);
    const auto m = mesh(surface, 0.003);
    expect_valid(*m, surface, name, 0.2);
  }
}

TEST(MeccanoMesh3, SmallDataModels)
{
  for(const char* name : {"blobby.off", "bear_bis.off", "cube-meshed.off", "octahedron.off"}) {
    const Mesh surface = accepted_file(name);
    const auto m = mesh(surface, 0.002);
    expect_valid(*m, surface, name, 0.15);
  }
}

TEST(MeccanoMesh3, BadInputIsAnErrorAndNothingElse)
{
  C3T3 c3t3;
  const Mesh torus_mesh = [] {
    Mesh m;
    const Soup t = torus(2., 0.5, 24, 12);
    CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(t.points, t.polygons, m);
    return m;
  }();
  const auto r = CGAL::meccano_mesh_3(torus_mesh, c3t3);
  EXPECT_EQ(r.status, M3::Error_code::NONZERO_GENUS);
  EXPECT_FALSE(r.message.empty());
  EXPECT_EQ(c3t3.number_of_cells_in_complex(), 0u);
  EXPECT_EQ(c3t3.triangulation().number_of_vertices(), 0u);
  const Mesh sphere = accepted(icosphere(2));
  EXPECT_EQ(CGAL::meccano_mesh_3(sphere, c3t3, M3::parameters::relative_tolerance(-1.)).status,
            M3::Error_code::INVALID_PARAMETER);
  EXPECT_EQ(CGAL::meccano_mesh_3(sphere, c3t3, M3::parameters::meccano_center(std::array<double, 3>{5., 0., 0.})).status,
            M3::Error_code::PLACEMENT_FAILED);
  EXPECT_EQ(CGAL::meccano_mesh_3(sphere, c3t3, M3::parameters::relative_tolerance(1e-3).max_level(6)).status,
            M3::Error_code::REFINEMENT_LIMIT_REACHED);
  const std::pair<M3::Meccano_result, const char*> refused[] = {
    {CGAL::meccano_mesh_3(sphere, c3t3, M3::parameters::sliding_sweeps(-1)), "sliding_sweeps"},
    {CGAL::meccano_mesh_3(sphere, c3t3, M3::parameters::repair_rounds(-1)), "repair_rounds"},
    {CGAL::meccano_mesh_3(sphere, c3t3, M3::parameters::quality_refinement_rounds(-1)), "quality_refinement_rounds"}};
  for(const auto& [run, option] : refused) {
    EXPECT_EQ(run.status, M3::Error_code::INVALID_PARAMETER);
    EXPECT_NE(run.message.find(option), std::string::npos) << run.message;
  }
  EXPECT_EQ(c3t3.number_of_cells_in_complex(), 0u);
}

TEST(MeccanoMesh3, OptionsVisitorAndDeterminism)
{
  const Mesh surface = accepted(star_blob(3));
  std::vector<M3::Meccano_stage> stages;
  M3::Cube_surface_map<K> map;
  C3T3 a, b;
  const auto visitor = [&](M3::Meccano_stage s, const M3::Meccano_result&) { stages.push_back(s); };
  const auto ra = CGAL::meccano_mesh_3(surface, a,
                                       M3::parameters::tolerance(0.01).visitor(visitor).surface_map_output(&map).max_sweeps(20));
  ASSERT_TRUE(ra.success()) << ra.message;
  EXPECT_DOUBLE_EQ(ra.tolerance, 0.01);
  ASSERT_EQ(stages.size(), std::size_t(M3::Meccano_stage::NUMBER_OF_STAGES));
  for(std::size_t i = 0; i < stages.size(); ++i) EXPECT_EQ(int(stages[i]), int(i));
  EXPECT_FALSE(map.triangles().empty());
  EXPECT_GT(ra.total_seconds, 0.);
  // The same input and options give the same mesh, bit for bit.
  const auto rb = CGAL::meccano_mesh_3(surface, b, M3::parameters::tolerance(0.01).max_sweeps(20));
  M3::Tetrahedron_soup<Point> sa, sb;
  M3::c3t3_to_tetrahedron_soup(a, sa);
  M3::c3t3_to_tetrahedron_soup(b, sb);
  EXPECT_EQ(sa.points, sb.points);
  EXPECT_EQ(sa.tetrahedra, sb.tetrahedra);
  EXPECT_EQ(sa.boundary_patches, sb.boundary_patches);
  // The vertex point map and fixed axes are taken.
  C3T3 c;
  const auto rc = CGAL::meccano_mesh_3(surface, c,
                                       M3::parameters::vertex_point_map(get(CGAL::vertex_point, surface))
                                         .principal_axes(false)
                                         .boundary_sliding(false)
                                         .relative_tolerance(0.004));
  ASSERT_TRUE(rc.success()) << rc.message;
  EXPECT_EQ(rc.placement.axes[0], (std::array<double, 3>{1., 0., 0.}));
  // The runs after the first one start where it ends.
  EXPECT_EQ(rc.sliding.inverted_before, rc.untangling.inverted_after);
  EXPECT_EQ(rc.sliding.min_quality_before, rc.untangling.min_quality_after);
}

// The former spelling of `parameterization_map` (deprecated) fills the map the same.
TEST(MeccanoMesh3, FormerParametrizationSpellingStillFillsTheMap)
{
  const Mesh sphere = accepted(icosphere(3));
  using Map = boost::unordered_map<C3T3::Vertex_handle, K::Point_3>;
  // The cube points in the triangulation's vertex order.
  auto cube_points = [](const C3T3& c3t3, const Map& map) {
    std::vector<K::Point_3> points;
    for(auto v = c3t3.triangulation().finite_vertices_begin(); v != c3t3.triangulation().finite_vertices_end(); ++v)
      points.push_back(map.at(v));
    return points;
  };
  Map now, member, free;
  C3T3 a, b, c;
  const auto np = M3::parameters::relative_tolerance(0.004);
  ASSERT_TRUE(CGAL::meccano_mesh_3(sphere, a, np.parameterization_map(boost::make_assoc_property_map(now))).success());
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wdeprecated-declarations"
  ASSERT_TRUE(CGAL::meccano_mesh_3(sphere, b, np.parametrization_map(boost::make_assoc_property_map(member))).success());
  ASSERT_TRUE(CGAL::meccano_mesh_3(sphere, c,
                                   M3::parameters::parametrization_map(boost::make_assoc_property_map(free))
                                     .relative_tolerance(0.004))
                .success());
#pragma GCC diagnostic pop
  ASSERT_EQ(now.size(), a.triangulation().number_of_vertices());
  EXPECT_EQ(cube_points(b, member), cube_points(a, now));
  EXPECT_EQ(cube_points(c, free), cube_points(a, now));
}

// A caller who has checked the surface passes the diagnosis: the same mesh, the input only copied. A
// diagnosis that is not that of the surface is a parameter error, a refused one its own error.
TEST(MeccanoMesh3, AnAcceptedDiagnosisIsNotCheckedAgain)
{
  const Soup blob = star_blob(3);
  Mesh surface;
  const M3::Surface_diagnosis diagnosis = M3::diagnose_polygon_soup(blob.points, blob.polygons, surface);
  ASSERT_TRUE(diagnosis.accepted()) << diagnosis.message;
  C3T3 checked, copied;
  const auto options = M3::parameters::tolerance(0.01).max_sweeps(20);
  const auto rc = CGAL::meccano_mesh_3(surface, checked, options);
  const auto rd = CGAL::meccano_mesh_3(surface, copied, M3::parameters::input_diagnosis(diagnosis).tolerance(0.01).max_sweeps(20));
  ASSERT_TRUE(rc.success() && rd.success()) << rc.message << rd.message;
  M3::Tetrahedron_soup<Point> sc, sd;
  M3::c3t3_to_tetrahedron_soup(checked, sc);
  M3::c3t3_to_tetrahedron_soup(copied, sd);
  EXPECT_EQ(sc.points, sd.points);
  EXPECT_EQ(sc.tetrahedra, sd.tetrahedra);
  EXPECT_EQ(rd.input.faces, diagnosis.faces);
  EXPECT_EQ(rd.input.self_intersections_checked, true) << "the caller's diagnosis is reported";

  C3T3 c3t3;
  const Mesh sphere = accepted(icosphere(2));
  const auto other = CGAL::meccano_mesh_3(sphere, c3t3, M3::parameters::input_diagnosis(diagnosis));
  EXPECT_EQ(other.status, M3::Error_code::INVALID_PARAMETER);
  EXPECT_NE(other.message.find("not that of this surface"), std::string::npos) << other.message;
  EXPECT_EQ(c3t3.number_of_cells_in_complex(), 0u);
  // A torus with the counts of its own refused diagnosis claimed accepted: its Euler characteristic differs.
  const Soup ring = torus(2., 0.5, 24, 12);
  Mesh torus_mesh;
  M3::Surface_diagnosis refused = M3::diagnose_polygon_soup(ring.points, ring.polygons, torus_mesh);
  ASSERT_EQ(refused.status, M3::Error_code::NONZERO_GENUS);
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(ring.points, ring.polygons, torus_mesh);
  EXPECT_EQ(CGAL::meccano_mesh_3(torus_mesh, c3t3, M3::parameters::input_diagnosis(refused)).status,
            M3::Error_code::NONZERO_GENUS);
  M3::Surface_diagnosis claimed = refused;
  claimed.status = M3::Error_code::SUCCESS;
  EXPECT_EQ(CGAL::meccano_mesh_3(torus_mesh, c3t3, M3::parameters::input_diagnosis(claimed)).status,
            M3::Error_code::INVALID_PARAMETER);
  EXPECT_EQ(c3t3.number_of_cells_in_complex(), 0u);
}

// The method computes every solid in a unit box: copies scaled by 2^60 and 2^-60 get the same mesh,
// scaled, bit for bit, and so does CGAL's sphere in its units and scaled by 2^-38 (where its face maps
// folded when solved in its units). A memory limit stops the refinement before it grows; a caller can
// stop a run.
TEST(MeccanoMesh3, UnitsMemoryLimitAndStop)
{
  const Mesh surface = accepted(star_blob(3));
  auto scaled_by = [](Mesh scaled, int exponent) {
    for(auto v : vertices(scaled)) {
      const Point& p = scaled.point(v);
      scaled.point(v) = Point(std::ldexp(p.x(), exponent), std::ldexp(p.y(), exponent), std::ldexp(p.z(), exponent));
    }
    return scaled;
  };
  auto expect_same_mesh = [&](const Mesh& solid, int small, int large) {
    C3T3 a, b;
    const auto ra = CGAL::meccano_mesh_3(scaled_by(solid, small), a, M3::parameters::relative_tolerance(0.004));
    const auto rb = CGAL::meccano_mesh_3(scaled_by(solid, large), b, M3::parameters::relative_tolerance(0.004));
    ASSERT_TRUE(ra.success()) << "2^" << small << ": " << ra.message;
    ASSERT_TRUE(rb.success()) << "2^" << large << ": " << rb.message;
    M3::Tetrahedron_soup<Point> sa, sb;
    M3::c3t3_to_tetrahedron_soup(a, sa);
    M3::c3t3_to_tetrahedron_soup(b, sb);
    ASSERT_EQ(sa.points.size(), sb.points.size());
    for(std::size_t i = 0; i < sa.points.size(); ++i)
      for(int k = 0; k < 3; ++k) ASSERT_EQ(std::ldexp(sa.points[i][k], large - small), sb.points[i][k]) << i;
    EXPECT_EQ(sa.tetrahedra, sb.tetrahedra);
    EXPECT_EQ(std::ldexp(ra.tolerance, large - small), rb.tolerance);
    EXPECT_EQ(std::ldexp(ra.placement.size, large - small), rb.placement.size);
  };
  expect_same_mesh(surface, -60, 60);
  expect_same_mesh(accepted_file("sphere.off"), -38, 0);

  C3T3 c3t3;
  const auto limited = CGAL::meccano_mesh_3(surface, c3t3, M3::parameters::relative_tolerance(1e-5).max_memory(1e7));
  EXPECT_EQ(limited.status, M3::Error_code::REFINEMENT_LIMIT_REACHED);
  EXPECT_NE(limited.message.find("the memory limit is"), std::string::npos) << limited.message;
  // Checked before each round against its estimate (two leaves a marked one): the closure that keeps
  // the mesh conforming adds a few more.
  EXPECT_LE(limited.refinement.tetrahedra, std::size_t(1.5 * 1e7 / 1000.));

  bool stop = false;
  std::vector<M3::Meccano_stage> stages;
  const auto stopped = CGAL::meccano_mesh_3(
    surface, c3t3,
    M3::parameters::relative_tolerance(0.004)
      .visitor([&](M3::Meccano_stage s, const M3::Meccano_result&) {
        stages.push_back(s);
        stop = stop || s == M3::Meccano_stage::FACE_MAPS;
      })
      .stop_requested([&] { return stop; }));
  EXPECT_EQ(stopped.status, M3::Error_code::INTERRUPTED);
  EXPECT_EQ(stages.back(), M3::Meccano_stage::FACE_MAPS) << "no stage after the request";
  EXPECT_EQ(c3t3.number_of_cells_in_complex(), 0u);
}

// Factors that are not powers of two round every coordinate, so the decisions of a symmetric solid
// (its equally far centres, its equally short borders) must not follow the rounding: CGAL's sphere
// scaled by 1e-100, 1e-9, 1e9 and 1e100, or moved by 1e12 (against that copy moved back, an exact
// subtraction), gets the mesh of the unmoved copy, moved: the same tetrahedra, the points to 1e-9 of
// the size (to two units in the last place near 1e12) and the qualities to 1e-9.
TEST(MeccanoMesh3, SphereMeshedAlikeAtAnyScaleAndOffset)
{
  auto affine = [](const Point& p, double scale, double offset) {
    return Point(p.x() * scale + offset, p.y() * scale + offset, p.z() * scale + offset);
  };
  auto moved = [&](Mesh m, double scale, double offset) {
    for(auto v : vertices(m)) m.point(v) = affine(m.point(v), scale, offset);
    return m;
  };
  const auto options = M3::parameters::relative_tolerance(M3::defaults::relative_tolerance);
  auto expect_alike = [&](const Mesh& a_surface, double scale, double offset, double point_tolerance) {
    const auto a = mesh(a_surface, options), b = mesh(moved(a_surface, scale, offset), options);
    const std::string name = "x " + std::to_string(scale) + " + " + std::to_string(offset);
    ASSERT_TRUE(a->result.success() && b->result.success()) << name << ": " << a->result.message << b->result.message;
    ASSERT_EQ(a->soup.points.size(), b->soup.points.size()) << name;
    EXPECT_TRUE(a->soup.tetrahedra == b->soup.tetrahedra) << name;
    M3::Tetrahedron_soup<Point> a_moved = a->soup;
    double apart = 0;
    for(std::size_t i = 0; i < a->soup.points.size(); ++i) {
      a_moved.points[i] = affine(a->soup.points[i], scale, offset);
      for(int k = 0; k < 3; ++k) apart = std::max(apart, std::abs(b->soup.points[i][k] - a_moved.points[i][k]));
    }
    EXPECT_LE(apart, point_tolerance * scale) << name;
    // Measured where the user gets them, on the output's points: near 1e12 those carry 2^-13.
    const M3::Mesh_quality q = M3::measure_mesh_quality(a_moved.points, a_moved.tetrahedra);
    EXPECT_NEAR(q.min_mean_ratio, b->result.quality.min_mean_ratio, 1e-9) << name;
    EXPECT_NEAR(q.mean_mean_ratio, b->result.quality.mean_mean_ratio, 1e-9) << name;
    EXPECT_NEAR(a->result.quality.min_mean_ratio, q.min_mean_ratio, offset == 0 ? 1e-9 : 1e-3) << name;
    EXPECT_NEAR(a->result.tolerance * scale, b->result.tolerance, 1e-9 * a->result.tolerance * scale) << name;
  };
  const Mesh sphere = accepted_file("sphere.off"); // radius 0.5
  for(double scale : {1e-100, 1e-9, 1e9, 1e100}) expect_alike(sphere, scale, 0., 1e-9);
  const Mesh far = moved(sphere, 1., 1e12);
  expect_alike(moved(far, 1., -1e12), 1., 1e12, std::ldexp(1., -12));
}

// An elongated solid starts on a box meccano; one can be asked for by hand; the meccanos tried are
// listed; the options are checked.
TEST(MeccanoMesh3, BoxMeccanoAndTheMeccanosTried)
{
  const Mesh cigar = accepted(ellipsoid(4, 4., 1., 1.));
  auto m = std::make_unique<Meshed>();
  m->result = CGAL::meccano_mesh_3(cigar, m->c3t3, M3::parameters::relative_tolerance(0.003));
  ASSERT_TRUE(m->result.success()) << m->result.message;
  ASSERT_FALSE(m->result.attempts.empty());
  EXPECT_EQ(m->result.attempts.front().cubes, (std::array<unsigned, 3>{{4, 1, 1}}));
  EXPECT_EQ(m->result.placement.cubes, m->result.attempts.back().cubes);
  const auto boxed = mesh(cigar, 0.003);
  expect_valid(*boxed, cigar, "cigar", 0.15);

  const Mesh sphere = accepted(icosphere(3));
  C3T3 c3t3;
  const auto r = CGAL::meccano_mesh_3(sphere, c3t3,
                                      M3::parameters::relative_tolerance(0.004).meccano_cubes(std::array<int, 3>{2, 1, 3}));
  ASSERT_TRUE(r.success()) << r.message;
  EXPECT_EQ(r.placement.cubes, (std::array<unsigned, 3>{{2, 1, 3}}));
  ASSERT_EQ(r.attempts.size(), 1u) << "a meccano given by hand is the only one tried";
  EXPECT_EQ(r.quality.inverted + r.quality.degenerate, 0u);
  for(const auto& bad : {std::array<int, 3>{0, 1, 1}, std::array<int, 3>{1, 65, 1}, std::array<int, 3>{64, 64, 2}})
    EXPECT_EQ(CGAL::meccano_mesh_3(sphere, c3t3, M3::parameters::meccano_cubes(bad)).status, M3::Error_code::INVALID_PARAMETER);
  EXPECT_EQ(CGAL::meccano_mesh_3(sphere, c3t3, M3::parameters::meccano_attempts(0)).status, M3::Error_code::INVALID_PARAMETER);
  EXPECT_EQ(CGAL::meccano_mesh_3(sphere, c3t3, M3::parameters::box_elongation(0.5)).status, M3::Error_code::INVALID_PARAMETER);
  // The cube's axes must be a frame: skewed, left-handed or NaN axes are refused by name.
  using Axes = std::array<std::array<double, 3>, 3>;
  const double c = std::cos(0.3), s = std::sin(0.3);
  const Axes turned{{{c, s, 0.}, {-s, c, 0.}, {0., 0., 1.}}};
  for(const Axes& bad : {Axes{{{1., 0.01, 0.}, {0., 1., 0.}, {0., 0., 1.}}}, Axes{{{0., 1., 0.}, {1., 0., 0.}, {0., 0., 1.}}},
                         Axes{{{std::nan(""), 0., 0.}, {0., 1., 0.}, {0., 0., 1.}}}}) {
    const auto refused = CGAL::meccano_mesh_3(sphere, c3t3, M3::parameters::meccano_axes(bad));
    EXPECT_EQ(refused.status, M3::Error_code::INVALID_PARAMETER);
    EXPECT_NE(refused.message.find("meccano_axes"), std::string::npos) << refused.message;
  }
  const auto along_turned = CGAL::meccano_mesh_3(sphere, c3t3, M3::parameters::relative_tolerance(0.004).meccano_axes(turned));
  ASSERT_TRUE(along_turned.success()) << along_turned.message;
  EXPECT_EQ(along_turned.placement.axes, turned);
}

// The optimizer's work is bounded by `max_work` vertex visits per vertex: within one sweep of it.
TEST(MeccanoMesh3, OptimizerWorkBounded)
{
  const Mesh sphere = accepted(icosphere(3));
  auto visits = [](const M3::Meccano_result& r) {
    std::size_t v = 0;
    for(const auto* run : {&r.untangling, &r.sliding})
      for(std::size_t moved : run->moved_per_sweep) v += moved;
    return double(v);
  };
  C3T3 c3t3;
  const auto np = M3::parameters::relative_tolerance(0.004).meccano_cubes(std::array<int, 3>{1, 1, 1});
  const auto free_run = CGAL::meccano_mesh_3(sphere, c3t3, np);
  ASSERT_TRUE(free_run.success()) << free_run.message;
  const double vertices = double(free_run.quality.vertices);
  ASSERT_GT(visits(free_run), 2. * vertices) << "the bound below must cut the work short";
  const auto bounded = CGAL::meccano_mesh_3(sphere, c3t3, np.max_work(1.));
  EXPECT_LE(visits(bounded), 2. * vertices);
  EXPECT_GT(visits(bounded), 0.);
  EXPECT_TRUE(bounded.success() || bounded.status == M3::Error_code::INVERTED_TETRAHEDRA) << bounded.message;
  if(!bounded.success()) EXPECT_EQ(c3t3.number_of_cells_in_complex(), 0u);
  for(double bad : {-1., std::nan("")})
    EXPECT_EQ(CGAL::meccano_mesh_3(sphere, c3t3, np.max_work(bad)).status, M3::Error_code::INVALID_PARAMETER);
}

// A meccano that leaves tetrahedra inverted is tried again with the tolerance times 0.8 (or the factor
// asked), as many times as asked; the report names each try's tolerance, and the one kept is a try of
// that meccano.
TEST(MeccanoMesh3, TangledMeccanosRetriedAtATighterTolerance)
{
  // A cigar on the cube, with no optimizer visits: the relocation's tangles stay.
  const Mesh cigar = accepted(ellipsoid(3, 1., 0.2, 0.2));
  C3T3 c3t3;
  const double tolerance = 0.004;
  const auto untangling_off = M3::parameters::tolerance(tolerance).meccano_cubes(std::array<int, 3>{1, 1, 1}).max_work(0.);
  for(int retries : {0, 1, 2}) {
    const auto r = CGAL::meccano_mesh_3(cigar, c3t3, untangling_off.tolerance_retries(retries));
    ASSERT_EQ(r.status, M3::Error_code::INVERTED_TETRAHEDRA) << r.message;
    ASSERT_EQ(r.attempts.size(), std::size_t(retries + 1));
    double scale = 1;
    for(const auto& a : r.attempts) {
      EXPECT_EQ(a.status, M3::Error_code::INVERTED_TETRAHEDRA);
      EXPECT_DOUBLE_EQ(a.tolerance_scale, scale);
      scale *= M3::defaults::retry_tolerance_factor;
    }
    ASSERT_LT(r.kept_attempt, r.attempts.size());
    EXPECT_NEAR(r.tolerance, tolerance * r.attempts[r.kept_attempt].tolerance_scale, 1e-12);
    if(retries > 0) EXPECT_NE(r.message.find("at 0.8 of the tolerance: inverted_tetrahedra"), std::string::npos) << r.message;
    EXPECT_EQ(c3t3.number_of_cells_in_complex(), 0u);
  }
  // The factor is an option: each retry multiplies the tolerance by it.
  const auto halved = CGAL::meccano_mesh_3(cigar, c3t3, untangling_off.tolerance_retries(2).retry_tolerance_factor(0.5));
  ASSERT_EQ(halved.attempts.size(), 3u) << halved.message;
  EXPECT_DOUBLE_EQ(halved.attempts[1].tolerance_scale, 0.5);
  EXPECT_DOUBLE_EQ(halved.attempts[2].tolerance_scale, 0.25);
  EXPECT_NE(halved.message.find("at 0.25 of the tolerance: inverted_tetrahedra"), std::string::npos) << halved.message;
  // A valid mesh is not made again.
  const Mesh sphere = accepted(icosphere(3));
  const auto valid = CGAL::meccano_mesh_3(sphere, c3t3, M3::parameters::tolerance(tolerance).tolerance_retries(3));
  ASSERT_TRUE(valid.success()) << valid.message;
  for(const auto& a : valid.attempts) EXPECT_EQ(a.tolerance_scale, 1.);
  EXPECT_DOUBLE_EQ(valid.tolerance, tolerance);
  for(int bad : {-1, 11})
    EXPECT_EQ(CGAL::meccano_mesh_3(sphere, c3t3, M3::parameters::tolerance_retries(bad)).status, M3::Error_code::INVALID_PARAMETER);
  for(double bad : {0., 1., -0.5, std::nan("")}) {
    const auto r = CGAL::meccano_mesh_3(sphere, c3t3, M3::parameters::retry_tolerance_factor(bad));
    EXPECT_EQ(r.status, M3::Error_code::INVALID_PARAMETER) << bad;
    EXPECT_NE(r.message.find("retry_tolerance_factor"), std::string::npos) << r.message;
  }
}

// A valid mesh whose minimum quality is below `retry_quality` has its worst tetrahedra bisected and
// optimized around while the minimum rises: a star blob left with a poor minimum by a single sweep of
// the optimizer gets it raised, and every promise still holds; a mesh at `retry_quality` is left as it is.
// The single sweep's minimum moves with the rounding (0.12 to 0.19 under other units): the rounds aim
// at a `retry_quality` of 0.3, above it whatever the rounding.
TEST(MeccanoMesh3, WorstTetrahedraRefinedWhileTheMinimumRises)
{
  const Mesh blob = accepted(star_blob(3));
  const auto on_cube = M3::parameters::tolerance(0.01).meccano_cubes(std::array<int, 3>{1, 1, 1});
  const double target = 0.3;
  const auto one_sweep = on_cube.max_sweeps(1).sliding_sweeps(0).retry_quality(target);
  const auto plain = mesh(blob, one_sweep.quality_refinement_rounds(0));
  ASSERT_TRUE(plain->result.success()) << plain->result.message;
  ASSERT_LT(plain->result.quality.min_mean_ratio, target);
  EXPECT_EQ(plain->result.quality_refinement.rounds, 0);
  const auto refined = mesh(blob, one_sweep);
  const M3::Quality_refinement_report& r = refined->result.quality_refinement;
  EXPECT_NEAR(r.min_quality_before, plain->result.quality.min_mean_ratio, 1e-9);
  ASSERT_GE(r.rounds, 1);
  EXPECT_LE(r.rounds, M3::defaults::quality_refinement_rounds);
  EXPECT_GT(r.min_quality_after, r.min_quality_before + 0.02);
  EXPECT_NEAR(refined->result.quality.min_mean_ratio, r.min_quality_after, 1e-9);
  EXPECT_GT(r.refined_tetrahedra, 0u);
  EXPECT_GT(refined->result.quality.tetrahedra, plain->result.quality.tetrahedra);
  expect_valid(*refined, blob, "star blob refined where its quality is poorest", r.min_quality_after - 1e-9);
  // The same mesh again, bit for bit (its rounds undo and redo bisections).
  const auto again = mesh(blob, one_sweep);
  ASSERT_EQ(again->soup.points.size(), refined->soup.points.size());
  EXPECT_TRUE(again->soup.points == refined->soup.points);
  EXPECT_TRUE(again->soup.tetrahedra == refined->soup.tetrahedra);
  EXPECT_EQ(again->result.quality_refinement.rounds, r.rounds);
  // Capped at the levels the mesh already has: the rounds stay within max_level, and the minimum
  // still does not fall.
  const auto capped = mesh(blob, one_sweep.max_level(plain->result.levels));
  expect_valid(*capped, blob, "star blob refined within max_level", plain->result.quality.min_mean_ratio - 1e-9);
  EXPECT_EQ(capped->result.levels, plain->result.levels);
  const auto usual = mesh(blob, on_cube);
  ASSERT_TRUE(usual->result.success()) << usual->result.message;
  const M3::Quality_refinement_report& none = usual->result.quality_refinement;
  EXPECT_GE(usual->result.quality.min_mean_ratio, M3::defaults::retry_quality);
  EXPECT_EQ(none.rounds, 0);
  EXPECT_EQ(none.refined_tetrahedra, 0u);
  EXPECT_EQ(none.min_quality_after, none.min_quality_before);
  EXPECT_NEAR(none.min_quality_before, usual->result.quality.min_mean_ratio, 1e-9);
}

// A CAD solid turned off the coordinate axes (a square spool, sharp concave edges around its shaft):
// meshed first along its faces, with its faces as the patches, valid and within the tolerance.
TEST(MeccanoMesh3, CadSolidMeshedAlongItsFaces)
{
  const std::array<double, 3> k{2. / 3., -1. / 3., 2. / 3.};
  const Mesh spool = accepted(turned(square_spool(), k, 0.9));
  const auto m = mesh(spool, 0.001);
  ASSERT_TRUE(m->result.success()) << m->result.message;
  ASSERT_FALSE(m->result.attempts.empty());
  EXPECT_TRUE(m->result.attempts.front().by_normals);
  EXPECT_TRUE(m->result.partition.by_normals);
  EXPECT_EQ(m->result.placement.aligned_area, 1.);
  const std::array<double, 3> shaft = rotated({1., 0., 0.}, k, 0.9);
  const auto& axis = m->result.placement.axes[0];
  EXPECT_NEAR(std::abs(axis[0] * shaft[0] + axis[1] * shaft[1] + axis[2] * shaft[2]), 1., 1e-9) << "the longest axis along the shaft";
  expect_valid(*m, spool, "turned square spool", 0.15);
}

// The full sweeps with the boundary sliding are what raise the mean quality.
TEST(MeccanoMesh3, SlidingSweepsRaiseTheMeanQuality)
{
  const Mesh surface = accepted_file("bear_bis.off");
  C3T3 none, one, six;
  const auto r0 = CGAL::meccano_mesh_3(surface, none, M3::parameters::relative_tolerance(0.002).sliding_sweeps(0));
  const auto r1 = CGAL::meccano_mesh_3(surface, one, M3::parameters::relative_tolerance(0.002).sliding_sweeps(1));
  const auto r6 = CGAL::meccano_mesh_3(surface, six, M3::parameters::relative_tolerance(0.002));
  ASSERT_TRUE(r0.success() && r1.success() && r6.success()) << r0.message << r1.message << r6.message;
  EXPECT_EQ(r0.quality.tetrahedra, r6.quality.tetrahedra);
  EXPECT_GT(r1.quality.mean_mean_ratio, r0.quality.mean_mean_ratio + 0.005);
  EXPECT_GT(r6.quality.mean_mean_ratio, r1.quality.mean_mean_ratio + 0.005);
}

// The corpus: every closed genus-zero model of CGAL's data set (label `large`).
class GenusZeroModelMesh : public testing::TestWithParam<std::string>
{};

// The models the method does not yet mesh to the full promise at the default tolerance (see the
// README): valid and within the tolerance, with a minimum quality at least the floor measured here.
struct Known_exception
{
  double min_quality_floor;
  const char* reason;
};

const std::map<std::string, Known_exception>& known_exceptions()
{
  static const char* pocket = "a CAD block with a pocket and steps: flattened tetrahedra at its concave edges";
  static const char* bend = "bent and elongated: flat tetrahedra in the bend where the cube's partition puts it, every box "
                            "fails in the partition";
  static const std::map<std::string, Known_exception> exceptions = {
    {"oblong.off", {0.05, pocket}}, {"oblong-shuffled.off", {0.05, pocket}}, {"u.off", {0.05, bend}}};
  return exceptions;
}

TEST_P(GenusZeroModelMesh, MeshedWithinToleranceAndValid)
{
  const Mesh surface = accepted_file(GetParam());
  const auto m = mesh(surface, 0.001);
  const auto exception = known_exceptions().find(GetParam());
  if(exception == known_exceptions().end()) return expect_valid(*m, surface, GetParam(), 0.15);
  expect_valid(*m, surface, GetParam() + " (" + exception->second.reason + ")", exception->second.min_quality_floor);
}

INSTANTIATE_TEST_SUITE_P(CGALData, GenusZeroModelMesh, testing::ValuesIn(genus_zero_models()),
                         [](const testing::TestParamInfo<std::string>& info) { return model_test_name(info.param); });

// The stress family (label `large`): solids far from a cube, each meshed valid and within the
// tolerance with a minimum quality of 0.1.
class StressShapeMesh : public testing::TestWithParam<std::size_t>
{};

const std::vector<Stress_shape>& stress_family()
{
  static const std::vector<Stress_shape> shapes = stress_shapes();
  return shapes;
}

TEST_P(StressShapeMesh, MeshedWithinToleranceAndValid)
{
  const Stress_shape& shape = stress_family()[GetParam()];
  const Mesh surface = accepted(shape.soup);
  const auto m = mesh(surface, 0.001);
  expect_valid(*m, surface, shape.name, 0.1);
}

INSTANTIATE_TEST_SUITE_P(Stress, StressShapeMesh, testing::Range(std::size_t(0), stress_family().size()),
                         [](const testing::TestParamInfo<std::size_t>& info) { return stress_family()[info.param].name; });

} // namespace
