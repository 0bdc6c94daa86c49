// Copyright (c) 2026 The Meccano_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What `meccano_mesh_3()` returns: the status and the figures of every stage, and the stages a
// visitor is told about.

#ifndef CGAL_MECCANO_3_MECCANO_RESULT_H
#define CGAL_MECCANO_3_MECCANO_RESULT_H

#include <CGAL/Meccano_3/Cube_surface_map.h>
#include <CGAL/Meccano_3/Error_code.h>
#include <CGAL/Meccano_3/Meccano_placement.h>
#include <CGAL/Meccano_3/Surface_partition.h>
#include <CGAL/Meccano_3/mesh_quality.h>
#include <CGAL/Meccano_3/refine_to_surface.h>
#include <CGAL/Meccano_3/surface_diagnosis.h>
#include <CGAL/Meccano_3/untangle_and_smooth.h>
#include <CGAL/Meccano_3/untangle_globally.h>
#include <CGAL/Meccano_3/volume_map.h>

#include <array>
#include <vector>
#include <string>

namespace CGAL {
namespace Meccano_3 {

/// \ingroup PkgMeccano3Ref
/// The stages of the meccano method, in order.
enum class Meccano_stage
{
  INPUT_CHECK = 0,
  PLACEMENT,
  PARTITION,
  FACE_MAPS,
  REFINEMENT,
  BOUNDARY_MAPPING,
  RELOCATION,
  OPTIMIZATION,
  OUTPUT,
  NUMBER_OF_STAGES
};

/// \ingroup PkgMeccano3Ref
inline const char* stage_name(Meccano_stage s)
{
  static const char* names[] = {"input check",        "placement",  "partition",    "face maps", "refinement",
                                "boundary mapping",   "relocation", "optimization", "output"};
  return names[static_cast<int>(s)];
}

/// \ingroup PkgMeccano3Ref
/// One meccano tried by `meccano_mesh_3()`: its cells, how it ended and the minimum quality reached.
struct Meccano_attempt
{
  std::array<unsigned, 3> cubes{{1, 1, 1}};
  bool by_normals = false; ///< along the solid's faces, the patches labelled by its normals
  Error_code status = Error_code::SUCCESS;
  std::string message;
  double min_quality = 0; ///< of the optimized mesh, 0 when it is not valid
  double seconds = 0;
};

/// \ingroup PkgMeccano3Ref
/// The status of a run and the figures of every stage that ran: those of the meccano kept (the first
/// one tried when none gave a valid mesh), with every meccano tried in `attempts`.
struct Meccano_result
{
  Error_code status = Error_code::SUCCESS;
  std::string message;

  Surface_diagnosis input;
  Meccano_placement placement;
  std::vector<Meccano_attempt> attempts; ///< the meccanos tried, in order
  Partition_report partition;
  Face_map_report face_maps;
  double tolerance = 0;                 ///< absolute, in the surface's units
  double bounding_box_diagonal = 0;
  Surface_refinement_report refinement;
  std::size_t inverted_after_mapping = 0;    ///< boundary on the surface, inner vertices as in the meccano
  std::size_t inverted_after_relocation = 0; ///< inner vertices at the harmonic extension
  std::size_t inverted_after_optimization = 0;
  Relocation_report relocation;
  Untangling_report untangling;        ///< with the boundary fixed
  Untangling_report sliding;           ///< with the boundary sliding on the surface
  std::vector<Global_untangling_report> global_untangling; ///< each run of the global untangler
  int repair_rounds = 0;               ///< local bisections of tetrahedra left inverted
  std::size_t repaired_tetrahedra = 0;
  Mesh_quality quality;                ///< of the final mesh
  Boundary_check boundary;
  std::size_t tetrahedra = 0, vertices = 0, boundary_triangles = 0, boundary_vertices = 0;
  int levels = 0;                      ///< the deepest bisection level
  std::array<double, static_cast<std::size_t>(Meccano_stage::NUMBER_OF_STAGES)> seconds{};
  double total_seconds = 0;

  bool success() const { return status == Error_code::SUCCESS; }
  double& seconds_of(Meccano_stage s) { return seconds[static_cast<std::size_t>(s)]; }
  double seconds_of(Meccano_stage s) const { return seconds[static_cast<std::size_t>(s)]; }
};

/// \ingroup PkgMeccano3Ref
/// The visitor that sees nothing. A visitor is called after every stage with the stage and the
/// result so far: `void operator()(Meccano_stage, const Meccano_result&)`.
struct Default_meccano_visitor
{
  void operator()(Meccano_stage, const Meccano_result&) const {}
};

} // namespace Meccano_3
} // namespace CGAL

#endif // CGAL_MECCANO_3_MECCANO_RESULT_H
