// Copyright (c) 2026 The Meccano_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What a finite element code does with a meccano mesh: mesh a solid, refine five times the
// tetrahedra near a point of its surface (where an error indicator would be large), then coarsen back
// five times. Every step is written as OUT_DIR/step_K.mesh (Medit, boundary triangles referenced by
// cube face id, as meccano_mesh_3 -o writes them) and OUT_DIR/step_K.vtu (with each tetrahedron's
// bisection level and each vertex's cube point, for ParaView), with its counts and quality printed.
// usage: adaptive_refinement [INPUT.off] [OUT_DIR]

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Meccano_3/IO/Output_files.h>
#include <CGAL/Meccano_3/IO/medit.h>
#include <CGAL/Meccano_3/IO/vtu.h>
#include <CGAL/Meccano_3/Meccano_mesh_3.h>
#include <CGAL/Meccano_3/mesh_quality.h>
#include <CGAL/Meccano_3/surface_diagnosis.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Surface_mesh.h>

#include <cstdio>
#include <filesystem>
#include <iostream>

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
namespace M3 = CGAL::Meccano_3;

int main(int argc, char** argv)
{
  const std::string input = argc > 1 ? argv[1] : CGAL::data_file_path("meshes/bunny00.off");
  const std::string out_dir = argc > 2 ? argv[2] : "adaptive_refinement";

  CGAL::Surface_mesh<K::Point_3> surface;
  const M3::Surface_diagnosis diagnosis = M3::diagnose_surface_file(input, surface);
  if(!diagnosis.accepted()) {
    std::cerr << input << ": " << diagnosis.message << "\n";
    return 1;
  }
  M3::Meccano_mesh_3<K> mesh;
  const M3::Meccano_result built = mesh.build(surface, M3::parameters::input_diagnosis(diagnosis));
  if(!built.success()) {
    std::cerr << input << ": " << built.message << "\n";
    return 1;
  }
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);

  // The point: the surface's vertex nearest to the centre of its bounding box; "near" it: within a
  // twentieth of the diagonal.
  const CGAL::Bbox_3 box = CGAL::Polygon_mesh_processing::bbox(surface);
  const K::Point_3 centre((box.xmin() + box.xmax()) / 2, (box.ymin() + box.ymax()) / 2, (box.zmin() + box.zmax()) / 2);
  K::Point_3 target = surface.point(*vertices(surface).begin());
  for(auto v : vertices(surface))
    if(CGAL::squared_distance(surface.point(v), centre) < CGAL::squared_distance(target, centre)) target = surface.point(v);
  const double radius = 0.05 * built.bounding_box_diagonal;
  auto near_target = [&](std::uint32_t t) {
    const auto& q = mesh.tetrahedra()[t];
    const K::Point_3 c = CGAL::centroid(mesh.point(q[0]), mesh.point(q[1]), mesh.point(q[2]), mesh.point(q[3]));
    return CGAL::squared_distance(c, target) < radius * radius;
  };

  // Writes the mesh of step k (atomically) and prints its figures.
  auto step = [&](int k, const char* what, double seconds) {
    const M3::Tetrahedron_soup<K::Point_3> soup = mesh.tetrahedron_soup();
    const M3::Mesh_quality q = M3::measure_mesh_quality(soup.points, soup.tetrahedra);
    const std::string file = out_dir + "/step_" + std::to_string(k);
    M3::IO::Vtu_data level{"level", 1, {}}, cube{"cube_point", 3, {}};
    for(std::uint32_t t = 0; t < mesh.number_of_tetrahedra(); ++t) level.values.push_back(mesh.level(t));
    for(const K::Point_3& c : mesh.cube_points()) cube.values.insert(cube.values.end(), {c.x(), c.y(), c.z()});
    M3::IO::Output_files files;
    if(!files.write(file + ".mesh", [&](std::ostream& os) { return M3::IO::write_medit(os, soup); }) ||
       !files.write(file + ".vtu", [&](std::ostream& os) { return M3::IO::write_vtu(os, soup, {level}, {cube}); }) ||
       !files.commit()) {
      std::cerr << files.error() << "\n";
      return false;
    }
    std::printf("step %2d %-9s %8zu tetrahedra %7zu vertices  min mean ratio %.3f  mean %.3f  %7.4f s  %s.mesh\n", k,
                what, soup.tetrahedra.size(), soup.points.size(), q.min_mean_ratio, q.mean_mean_ratio, seconds, file.c_str());
    return q.valid();
  };
  if(!step(0, "built", built.total_seconds)) return 1;
  for(int k = 1; k <= 5; ++k) {
    const M3::Adaptation_report r = mesh.refine(near_target);
    if(!r.success()) std::cerr << "refinement " << k << ": " << r.message << "\n";
    if(!r.success() || !step(k, "refined", r.seconds)) return 1;
  }
  // Back: the tetrahedra of the last refinement left, each time.
  for(int k = 6; k <= 10; ++k) {
    const std::uint32_t last = 11 - k;
    const M3::Adaptation_report r = mesh.coarsen([&](std::uint32_t t) { return mesh.generation(t) == last; });
    if(!r.success()) std::cerr << "coarsening " << k << ": " << r.message << "\n";
    if(!r.success() || !step(k, "coarsened", r.seconds)) return 1;
  }
  return 0;
}
