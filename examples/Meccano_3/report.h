// Copyright (c) 2026 The Meccano_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What the programs (the command, the Python module, the benchmarks) report: the package's reports
// as JSON members, and the command's exit status of a code.

#ifndef MECCANO_3_PROGRAMS_REPORT_H
#define MECCANO_3_PROGRAMS_REPORT_H

#include "Json_writer.h"

#include <CGAL/Meccano_3/Meccano_result.h>
#include <CGAL/Meccano_3/mesh_quality.h>
#include <CGAL/Meccano_3/surface_diagnosis.h>

namespace CGAL {
namespace Meccano_3 {

// The exit status of the command-line program for a code: 0 success, 3 unreadable input,
// 4 input refused, 5 meshing failed (2 is kept for usage errors).
inline int exit_status(Error_code code)
{
  if(code == Error_code::SUCCESS) return 0;
  if(code == Error_code::UNREADABLE_INPUT || code == Error_code::EMPTY_INPUT) return 3;
  if(is_input_error(code)) return 4;
  return 5;
}

namespace IO {

inline void write_json(Json_writer& w, const char* key, const Mesh_quality& m)
{
  w.begin_object(key)
    .value("tetrahedra", m.tetrahedra)
    .value("vertices", m.vertices)
    .value("inverted", m.inverted)
    .value("degenerate", m.degenerate)
    .value("min_mean_ratio", m.min_mean_ratio)
    .value("mean_mean_ratio", m.mean_mean_ratio)
    .value("below_0_1", m.below_0_1)
    .value("below_0_2", m.below_0_2)
    .value("below_0_3", m.below_0_3)
    .values("histogram_0_05", m.histogram)
    .value("min_dihedral_angle_deg", m.min_dihedral_angle)
    .value("max_dihedral_angle_deg", m.max_dihedral_angle)
    .end_object();
}

inline void write_json(Json_writer& w, const char* key, const Boundary_check& b)
{
  w.begin_object(key)
    .value("triangles", b.boundary_triangles)
    .value("vertices", b.boundary_vertices)
    .value("edges", b.boundary_edges)
    .value("closed", b.closed())
    .value("manifold", b.manifold())
    .value("components", b.components)
    .value("overshared_faces", b.overshared_faces)
    .value("border_edges", b.border_edges)
    .value("non_manifold_edges", b.non_manifold_edges)
    .value("non_manifold_vertices", b.non_manifold_vertices)
    .end_object();
}

inline void write_json(Json_writer& w, const char* key, const Surface_diagnosis& d)
{
  w.begin_object(key)
    .value("status", error_name(d.status))
    .value("message", d.message)
    .values("notes", d.notes)
    .value("input_points", d.input_points)
    .value("input_polygons", d.input_polygons)
    .value("vertices", d.vertices)
    .value("edges", d.edges)
    .value("faces", d.faces)
    .value("border_edges", d.border_edges)
    .value("non_manifold_edges", d.non_manifold_edges)
    .value("non_manifold_vertices", d.non_manifold_vertices)
    .value("components", d.components)
    .value("genus", d.genus)
    .value("degenerate_faces", d.degenerate_faces)
    .value("self_intersecting_pairs", d.self_intersecting_pairs)
    .value("reversed_inward_orientation", d.reversed_inward_orientation)
    .end_object();
}

inline void write_json(Json_writer& w, const char* key, const Untangling_report& u)
{
  w.begin_object(key)
    .value("sweeps", u.sweeps)
    .value("colours", u.colours)
    .value("inverted_before", u.inverted_before)
    .value("inverted_after", u.inverted_after)
    .value("min_quality_before", u.min_quality_before)
    .value("min_quality_after", u.min_quality_after)
    .value("mean_quality_after", u.mean_quality_after)
    .values("inverted_per_sweep", u.inverted_per_sweep)
    .values("min_quality_per_sweep", u.min_quality_per_sweep)
    .value("seconds", u.seconds)
    .end_object();
}

// The parts of the report of `meccano_mesh_3()`.
inline void write_meccano_json(Json_writer& w, const Meccano_result& r)
{
  const Meccano_placement& p = r.placement;
  w.begin_object("meccano")
    .values("center", p.center)
    .values("axis_x", p.axes[0])
    .values("axis_y", p.axes[1])
    .values("axis_z", p.axes[2])
    .value("size", p.size)
    .value("clearance", p.clearance)
    .values("cubes", std::array<double, 3>{double(p.cubes[0]), double(p.cubes[1]), double(p.cubes[2])})
    .values("extents", p.extents)
    .value("aligned_area", p.aligned_area)
    .end_object();
  w.begin_array("meccanos_tried");
  for(const Meccano_attempt& a : r.attempts)
    w.begin_object()
      .values("cubes", std::array<double, 3>{double(a.cubes[0]), double(a.cubes[1]), double(a.cubes[2])})
      .value("by_normals", a.by_normals)
      .value("status", error_name(a.status))
      .value("message", a.message)
      .value("min_quality", a.min_quality)
      .value("tolerance_scale", a.tolerance_scale)
      .value("seconds", a.seconds)
      .end_object();
  w.end_array();
}

inline void write_partition_json(Json_writer& w, const Meccano_result& r)
{
  const Partition_report& q = r.partition;
  w.begin_object("partition")
    .value("status", error_name(q.status))
    .value("input_triangles", q.input_triangles)
    .value("triangles", q.triangles)
    .value("by_normals", q.by_normals)
    .value("subdivisions", q.subdivisions)
    .value("split_edges", q.split_edges)
    .value("flow_steps", q.flow_steps)
    .value("star_shaped", q.star_shaped)
    .value("rotations_tried", q.rotations_tried)
    .value("relabelled_triangles", q.relabelled_triangles)
    .value("balance", q.balance)
    .values("stretch", q.stretch)
    .values("patch_triangles", q.check.patch_triangles)
    .end_object();
  const Face_map_report& f = r.face_maps;
  w.begin_object("face_maps")
    .value("status", error_name(f.status))
    .value("border_discrepancy", f.border_discrepancy)
    .value("non_positive_triangles", f.non_positive_triangles)
    .value("min_parameter_area", f.min_parameter_area)
    .end_object();
}

inline void write_global_untangling_json(Json_writer& w, const std::vector<Global_untangling_report>& reports)
{
  w.begin_array("global_untangling");
  for(const Global_untangling_report& g : reports)
    w.begin_object()
      .value("free_vertices", g.free_vertices)
      .value("tetrahedra", g.tetrahedra)
      .value("inverted_before", g.inverted_before)
      .value("inverted_after", g.inverted_after)
      .value("solves", g.solves)
      .value("iterations", g.iterations)
      .value("min_determinant", g.min_determinant)
      .value("seconds", g.seconds)
      .end_object();
  w.end_array();
}

/// Every figure of a run of `meccano_mesh_3()`.
inline void write_json(Json_writer& w, const char* key, const Meccano_result& r)
{
  w.begin_object(key).value("status", error_name(r.status)).value("message", r.message);
  write_json(w, "input", r.input);
  write_meccano_json(w, r);
  write_partition_json(w, r);
  const Surface_refinement_report& s = r.refinement;
  w.begin_object("refinement")
    .value("tolerance", r.tolerance)
    .value("bounding_box_diagonal", r.bounding_box_diagonal)
    .value("rounds", s.rounds)
    .value("max_level", s.max_level)
    .value("max_error", s.max_error)
    .value("max_level_jump", s.max_level_jump)
    .value("tetrahedra", s.tetrahedra)
    .value("boundary_faces", s.boundary_faces)
    .end_object();
  w.value("inverted_after_mapping", r.inverted_after_mapping)
    .value("inverted_after_relocation", r.inverted_after_relocation)
    .value("inverted_after_optimization", r.inverted_after_optimization);
  write_json(w, "untangling_fixed_boundary", r.untangling);
  write_json(w, "optimization_sliding_boundary", r.sliding);
  write_global_untangling_json(w, r.global_untangling);
  w.value("repair_rounds", r.repair_rounds).value("repaired_tetrahedra", r.repaired_tetrahedra);
  const Quality_refinement_report& qr = r.quality_refinement;
  w.begin_object("quality_refinement")
    .value("rounds", qr.rounds)
    .value("refined_tetrahedra", qr.refined_tetrahedra)
    .value("min_quality_before", qr.min_quality_before)
    .value("min_quality_after", qr.min_quality_after)
    .value("seconds", qr.seconds)
    .end_object();
  w.value("tetrahedra", r.quality.tetrahedra)
    .value("vertices", r.quality.vertices)
    .value("boundary_triangles", r.boundary.boundary_triangles)
    .value("boundary_vertices", r.boundary.boundary_vertices)
    .value("levels", r.levels);
  write_json(w, "quality", r.quality);
  write_json(w, "boundary", r.boundary);
  w.begin_object("seconds");
  for(int i = 0; i < static_cast<int>(Meccano_stage::NUMBER_OF_STAGES); ++i)
    w.value(stage_name(static_cast<Meccano_stage>(i)), r.seconds[i]);
  w.value("total", r.total_seconds).end_object();
  w.end_object();
}

} // namespace IO
} // namespace Meccano_3
} // namespace CGAL

#endif // MECCANO_3_PROGRAMS_REPORT_H
