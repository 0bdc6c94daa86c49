// Copyright (c) 2026 The Meccano_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The package's reports as JSON members.

#ifndef CGAL_MECCANO_3_IO_REPORT_JSON_H
#define CGAL_MECCANO_3_IO_REPORT_JSON_H

#include <CGAL/Meccano_3/IO/Json_writer.h>
#include <CGAL/Meccano_3/mesh_quality.h>
#include <CGAL/Meccano_3/surface_diagnosis.h>

namespace CGAL {
namespace Meccano_3 {
namespace IO {

/// \ingroup PkgMeccano3IO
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

/// \ingroup PkgMeccano3IO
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

/// \ingroup PkgMeccano3IO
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

} // namespace IO
} // namespace Meccano_3
} // namespace CGAL

#endif // CGAL_MECCANO_3_IO_REPORT_JSON_H
