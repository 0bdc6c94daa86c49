// Copyright (c) 2026 The Meccano_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The contracts of the package, apart from its algorithms: the status codes, the cube faces that
// number the boundary, the stages, what each stage reports, and what `meccano_mesh_3()` returns.
// Only standard headers: naming the result compiles none of the pipeline.

#ifndef CGAL_MECCANO_3_MECCANO_RESULT_H
#define CGAL_MECCANO_3_MECCANO_RESULT_H

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace CGAL {
namespace Meccano_3 {

/// \ingroup PkgMeccano3Ref
/// What a stage of the method (or the whole method) returned.
/// Codes are grouped: reading the input, refusing the input, and failing to mesh an accepted input.
enum class Error_code
{
  SUCCESS = 0,
  // The input could not be read.
  UNREADABLE_INPUT,    ///< the file does not exist or is not in a format CGAL reads
  EMPTY_INPUT,         ///< no points or no faces
  // The input was read but is not the surface of a genus-zero solid.
  NON_MANIFOLD,        ///< an edge with more than two faces, or a vertex whose faces form several fans
  NOT_CLOSED,          ///< border edges
  SEVERAL_COMPONENTS,  ///< more than one connected component
  NONZERO_GENUS,       ///< handles (the meccano is a single cube)
  DEGENERATE_FACES,    ///< faces of zero area
  SELF_INTERSECTING,   ///< pairs of faces that intersect
  // The input was accepted but a stage failed.
  INVALID_PARAMETER,        ///< an option is out of its range
  PLACEMENT_FAILED,         ///< no cube centre strictly inside the solid, or no polycube of its genus
  PARTITION_FAILED,         ///< no partition into six patches compatible with the cube
  FACE_MAP_FAILED,          ///< a patch could not be mapped one-to-one onto its cube face
  REFINEMENT_LIMIT_REACHED, ///< the tolerance could not be met within the refinement limits
  INVERTED_TETRAHEDRA,      ///< the optimizer left inverted tetrahedra
  OUTPUT_FAILED,            ///< the result could not be stored or written
  OUT_OF_MEMORY,            ///< an allocation failed (the limit `max_memory` is checked before refinement grows)
  INTERRUPTED               ///< the caller asked the run to stop (`stop_requested`)
};

/// Short identifier of a code, as printed in reports (`"not_closed"`, ...).
inline const char* error_name(Error_code code)
{
  switch(code) {
    case Error_code::SUCCESS: return "success";
    case Error_code::UNREADABLE_INPUT: return "unreadable_input";
    case Error_code::EMPTY_INPUT: return "empty_input";
    case Error_code::NON_MANIFOLD: return "non_manifold";
    case Error_code::NOT_CLOSED: return "not_closed";
    case Error_code::SEVERAL_COMPONENTS: return "several_components";
    case Error_code::NONZERO_GENUS: return "nonzero_genus";
    case Error_code::DEGENERATE_FACES: return "degenerate_faces";
    case Error_code::SELF_INTERSECTING: return "self_intersecting";
    case Error_code::INVALID_PARAMETER: return "invalid_parameter";
    case Error_code::PLACEMENT_FAILED: return "placement_failed";
    case Error_code::PARTITION_FAILED: return "partition_failed";
    case Error_code::FACE_MAP_FAILED: return "face_map_failed";
    case Error_code::REFINEMENT_LIMIT_REACHED: return "refinement_limit_reached";
    case Error_code::INVERTED_TETRAHEDRA: return "inverted_tetrahedra";
    case Error_code::OUTPUT_FAILED: return "output_failed";
    case Error_code::OUT_OF_MEMORY: return "out_of_memory";
    case Error_code::INTERRUPTED: return "interrupted";
  }
  return "unknown";
}

/// True for the codes that say the input itself was refused (or could not be read).
inline bool is_input_error(Error_code code)
{
  return code >= Error_code::UNREADABLE_INPUT && code <= Error_code::SELF_INTERSECTING;
}

/// \ingroup PkgMeccano3Ref
/// The faces of the unit cube [0,1]^3, with the ids that number the boundary of a meccano mesh: the
/// surface patch index of its boundary facets, the Medit and MSH boundary references, the TetGen face
/// markers. `NONE` (0) is the id of what lies on no face (an inner vertex).
enum class Cube_face : std::uint8_t
{
  NONE = 0,
  POSITIVE_X = 1, ///< x = 1
  NEGATIVE_X,     ///< x = 0
  POSITIVE_Y,     ///< y = 1
  NEGATIVE_Y,     ///< y = 0
  POSITIVE_Z,     ///< z = 1
  NEGATIVE_Z      ///< z = 0
};

/// \ingroup PkgMeccano3Reports
/// The cube face of id `id` in 1..6, `NONE` for any other id.
inline Cube_face cube_face(int id) { return id >= 1 && id <= 6 ? Cube_face(id) : Cube_face::NONE; }

/// \ingroup PkgMeccano3Reports
/// The axis (0 for x, 1 for y, 2 for z) normal to the face. \pre `f != Cube_face::NONE`
inline int normal_axis(Cube_face f) { return (int(f) - 1) / 2; }

/// \ingroup PkgMeccano3Reports
/// The face's coordinate along its normal axis: 1 for the positive faces, 0 for the negative ones.
/// \pre `f != Cube_face::NONE`
inline int face_coordinate(Cube_face f) { return int(f) % 2; }

/// \ingroup PkgMeccano3Reports
/// The face's short name: "+X", "-X", "+Y", "-Y", "+Z", "-Z", or "none".
inline const char* face_name(Cube_face f)
{
  static const char* names[] = {"none", "+X", "-X", "+Y", "-Y", "+Z", "-Z"};
  return names[std::size_t(f) <= 6 ? std::size_t(f) : 0];
}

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

/// \ingroup PkgMeccano3Reports
inline const char* stage_name(Meccano_stage s)
{
  static const char* names[] = {"input check",        "placement",  "partition",    "face maps", "refinement",
                                "boundary mapping",   "relocation", "optimization", "output"};
  return names[static_cast<int>(s)];
}

/// \ingroup PkgMeccano3Reports
/// The verdict on an input surface and the figures behind it.
struct Surface_diagnosis
{
  Error_code status = Error_code::SUCCESS;
  std::string message;            ///< the verdict in words, with the figures
  std::vector<std::string> notes; ///< what was repaired without refusing the input

  std::size_t input_points = 0, input_polygons = 0;
  std::size_t merged_points = 0;         ///< exact duplicates merged (STL files repeat every vertex)
  std::size_t isolated_points = 0;       ///< points used by no face, dropped
  std::size_t triangulated_polygons = 0; ///< polygons with more than 3 vertices, split into triangles
  std::size_t reoriented_polygons = 0;   ///< faces flipped to agree with their neighbours
  bool reversed_inward_orientation = false; ///< the whole surface faced inward and was reversed

  std::size_t vertices = 0, edges = 0, faces = 0; ///< of the triangulated surface
  std::size_t border_edges = 0, border_cycles = 0;
  std::size_t non_manifold_edges = 0;    ///< edges with more than two faces
  std::size_t non_manifold_vertices = 0; ///< vertices whose faces form more than one fan
  bool orientable = true;
  std::size_t components = 0;
  int genus = -1;                        ///< sum over the components; -1 when not computed
  std::size_t degenerate_faces = 0;      ///< zero area, or fewer than three distinct vertices
  std::size_t non_simple_polygons = 0;   ///< polygons of more than 4 vertices that cannot be triangulated
  std::size_t self_intersecting_pairs = 0;
  bool self_intersections_checked = false;

  bool accepted() const { return status == Error_code::SUCCESS; }
};

/// \ingroup PkgMeccano3Reports
/// A cube or a box in the solid: the meccano. The box is a block of `cubes[0]` x `cubes[1]` x `cubes[2]`
/// cells of edge `size`; its coordinates are those of the unit cube [0,1]^3 scaled to the block, so
/// that u in [0,1]^3 maps to `center + sum_i (u_i - 1/2) size cubes[i] axes[i]`.
struct Meccano_placement
{
  using Vector = std::array<double, 3>;
  Vector center{0., 0., 0.};
  std::array<Vector, 3> axes{{{1., 0., 0.}, {0., 1., 0.}, {0., 0., 1.}}}; ///< orthonormal, right-handed
  double size = 1.;                 ///< edge length of a cell
  double clearance = 0.;            ///< distance from the centre to the surface
  std::array<unsigned, 3> cubes{{1, 1, 1}}; ///< cells along each axis: {1, 1, 1} for the cube
  Vector extents{0., 0., 0.};       ///< the solid's extent along each axis
  /// The fraction of the solid's area whose normal is within 10 degrees of an axis of the frame best
  /// aligned with its faces (1 for a solid whose faces all lie along three directions, as most CAD
  /// solids' do); that frame is the axes when the patches are the solid's faces.
  double aligned_area = 0.;

  /// The point of the solid's space at meccano coordinates `u` in [0,1]^3.
  Vector to_solid(const Vector& u) const
  {
    Vector p = center;
    for(int i = 0; i < 3; ++i)
      for(int k = 0; k < 3; ++k) p[k] += (u[i] - 0.5) * size * cubes[i] * axes[i][k];
    return p;
  }

  /// The area of the meccano's face of axis `axis` in cells (1 for each face of the cube).
  double face_cells(int axis) const { return double(cubes[(axis + 1) % 3]) * cubes[(axis + 2) % 3]; }
};

/// \ingroup PkgMeccano3Reports
/// Whether a polycube can be a meccano (`Polycube::check()`), and its genus.
struct Polycube_check
{
  std::size_t cells = 0, boundary_squares = 0;
  std::size_t components = 0;           ///< of the cells, connected through shared faces
  std::size_t boundary_components = 0;  ///< of the boundary squares, connected through shared edges
  std::size_t nonmanifold_edges = 0;    ///< grid edges where two cells meet along the edge alone
  std::size_t nonmanifold_vertices = 0; ///< grid points where the boundary is not one disk
  long euler_characteristic = 0;        ///< of the boundary: vertices - edges + squares
  int genus = -1;                       ///< of the boundary when valid, -1 otherwise

  /// Cells, all face-connected, whose boundary is one closed 2-manifold surface.
  bool is_valid() const
  {
    return cells > 0 && components == 1 && boundary_components == 1 && nonmanifold_edges == 0 && nonmanifold_vertices == 0;
  }
};

/// \ingroup PkgMeccano3Reports
/// Figures of `voxel_polycube()`.
struct Voxel_polycube_report
{
  Error_code status = Error_code::SUCCESS;
  std::string message;
  int surface_genus = 0;
  int resolution = 0;                  ///< cells along the longest side of the solid's bounding box
  int resolutions_tried = 0;
  double cell_size = 0;
  /// The grid's axes, orthonormal and right-handed (the coordinate axes unless others were given).
  std::array<std::array<double, 3>, 3> axes{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
  /// Grid point (i, j, k) lies at sum_a (origin[a] + (i, j, k)[a] cell_size) axes[a] in the solid's
  /// coordinates: `origin` is in the axes' coordinates.
  std::array<double, 3> origin{};
  std::size_t inside_cells = 0;        ///< cells whose centre is inside the solid
  std::size_t removed_cells = 0;       ///< inside cells not in the largest piece
  std::size_t added_cells = 0;         ///< to fill cavities and to mend non-manifold edges and vertices
  Polycube_check check;
  double seconds = 0;
};

/// \ingroup PkgMeccano3Reports
/// Figures of `partition_surface_onto_polycube()`.
struct Polycube_partition_report
{
  Error_code status = Error_code::SUCCESS;
  std::string message;
  std::size_t input_triangles = 0, triangles = 0; ///< before and after the splits and cuts
  std::size_t pieces = 0;  ///< of the surface cut by the planes through the cell centres
  std::size_t charts = 0;  ///< one per boundary square
  std::size_t borders = 0; ///< one per boundary edge
  int split_rounds = 0;    ///< of edge splits in pieces too small for their spokes
  std::size_t split_edges = 0; ///< edges inside a chart with both ends on one border, split (the map would flatten them)
  double seconds = 0;
};

/// \ingroup PkgMeccano3Reports
/// Whether a labelling of the triangles is compatible with the cube, and why not.
struct Partition_check
{
  bool compatible = false;
  std::string problem;                 ///< empty when compatible
  std::array<std::size_t, 6> patch_triangles{};
  std::array<std::size_t, 6> patch_components{};
  std::size_t corner_vertices = 0;     ///< vertices where three patches meet
  std::size_t bad_vertices = 0;        ///< four or more patches, or a patch pinched at the vertex
  std::size_t opposite_contacts = 0;   ///< edges between patches of opposite faces
};

/// \ingroup PkgMeccano3Reports
/// Figures of `partition_surface()`.
struct Partition_report
{
  Error_code status = Error_code::SUCCESS;
  std::string message;
  std::size_t input_triangles = 0, triangles = 0;
  int subdivisions = 0;              ///< rounds of 1-to-4 subdivision of a coarse input
  std::size_t split_edges = 0;       ///< dividing edges split for the face maps
  int flow_steps = 0;
  bool star_shaped = false;
  double roundness = 0;
  int rotations_tried = 0;
  std::size_t relabelled_triangles = 0; ///< moved to a neighbouring patch by the repairs
  double balance = 0;                ///< smallest over largest patch area, relative to its face's area
  std::array<double, 3> stretch{{1., 1., 1.}}; ///< of the labelling box along each axis (1 for the cube)
  bool by_normals = false;           ///< labelled by the triangles' normals, not by the flowed sphere
  Partition_check check;
  double seconds_flow = 0, seconds_labels = 0;
};

/// \ingroup PkgMeccano3Reports
/// Figures of the face maps and of their checks.
struct Face_map_report
{
  Error_code status = Error_code::SUCCESS;
  std::string message;
  std::array<std::size_t, 6> patch_vertices{}, patch_triangles{}; ///< by face id - 1 (a polycube's: its charts' sums by normal)
  double border_discrepancy = 0;  ///< largest difference between the two patches' points on a shared border
  std::size_t non_positive_triangles = 0; ///< parameter triangles not positively oriented on their face
  double min_parameter_area = 0;  ///< smallest parameter triangle area (the cube face has area 1)
  double max_area_defect = 0;     ///< largest |1 - sum of the parameter areas| over the charts (the cube's six faces)
  double seconds = 0;
};

/// \ingroup PkgMeccano3Reports
/// Figures of `refine_to_surface()`.
struct Surface_refinement_report
{
  Error_code status = Error_code::SUCCESS;
  std::string message;
  int rounds = 0;              ///< marking rounds
  int max_level = 0;           ///< of the leaves
  std::size_t tetrahedra = 0, vertices = 0, boundary_faces = 0, boundary_vertices = 0;
  std::size_t surface_points = 0; ///< surface vertices whose approximation was checked
  double max_error = 0;        ///< largest distance |p - L_F(phi^-1(p))| over the final boundary faces
  int max_level_jump = 0;      ///< largest level difference between face-adjacent leaves
  double seconds = 0;
};

/// \ingroup PkgMeccano3Reports
/// Figures of `harmonic_relocation()`.
struct Relocation_report
{
  Error_code status = Error_code::SUCCESS;
  std::string message;
  std::size_t free_vertices = 0;
  double seconds = 0;
};

/// \ingroup PkgMeccano3Reports
/// Figures of `untangle_and_smooth()`.
struct Untangling_report
{
  std::size_t inverted_before = 0, inverted_after = 0;
  double min_quality_before = 0, mean_quality_before = 0;
  double min_quality_after = 0, mean_quality_after = 0;
  int sweeps = 0;
  int colours = 0;
  std::vector<std::size_t> inverted_per_sweep;
  std::vector<double> min_quality_per_sweep;
  std::vector<std::size_t> moved_per_sweep; ///< vertices the sweep visited
  double seconds = 0;
};

/// \ingroup PkgMeccano3Reports
/// Figures of `untangle_globally()`.
struct Global_untangling_report
{
  std::size_t inverted_before = 0, inverted_after = 0; ///< in the region
  std::size_t free_vertices = 0, tetrahedra = 0;       ///< of the region
  int solves = 0, iterations = 0;
  double min_determinant = 0;  ///< smallest det J after, relative to the reference
  double seconds = 0;
};

/// \ingroup PkgMeccano3Reports
/// Figures of a tetrahedral mesh. Inverted and degenerate tetrahedra are decided with CGAL's exact
/// orientation predicate; the mean ratio statistics are signed (an inverted tetrahedron counts with
/// q < 0); the histogram counts the positive qualities in 20 bins of width 0.05.
struct Mesh_quality
{
  std::size_t tetrahedra = 0, vertices = 0;
  std::size_t inverted = 0, degenerate = 0;
  double min_mean_ratio = 0., mean_mean_ratio = 0.;
  std::size_t below_0_1 = 0, below_0_2 = 0, below_0_3 = 0;
  std::array<std::size_t, 20> histogram{};
  double min_dihedral_angle = 0., max_dihedral_angle = 0.; ///< degrees
  bool valid() const { return tetrahedra > 0 && inverted == 0 && degenerate == 0; }
};

/// \ingroup PkgMeccano3Reports
/// The topology of the boundary of a tetrahedral mesh: the faces of one tetrahedron only, which must
/// form a closed manifold surface, and the faces of more than two tetrahedra, which must not exist.
struct Boundary_check
{
  std::size_t boundary_triangles = 0, boundary_vertices = 0, boundary_edges = 0;
  std::size_t overshared_faces = 0;   ///< faces of more than two tetrahedra
  std::size_t border_edges = 0;       ///< boundary edges of one boundary triangle only
  std::size_t non_manifold_edges = 0, non_manifold_vertices = 0;
  std::size_t components = 0;
  bool closed() const { return boundary_triangles > 0 && border_edges == 0; }
  bool manifold() const { return overshared_faces == 0 && non_manifold_edges == 0 && non_manifold_vertices == 0; }
};

/// \ingroup PkgMeccano3Reports
/// The bisections of the worst tetrahedra of a valid mesh whose minimum quality is below `retry_quality`
/// (`quality_refinement_rounds`), each round optimized around its new vertices.
struct Quality_refinement_report
{
  int rounds = 0;                     ///< rounds kept (the others are undone)
  std::size_t refined_tetrahedra = 0; ///< the tetrahedra bisected in those rounds
  double min_quality_before = 0;      ///< the minimum mean ratio before the first round
  double min_quality_after = 0;
  double seconds = 0;
};

/// \ingroup PkgMeccano3Reports
/// One meccano tried by `meccano_mesh_3()`: its cells, how it ended and the minimum quality reached.
struct Meccano_attempt
{
  std::array<unsigned, 3> cubes{{1, 1, 1}};
  bool by_normals = false; ///< along the solid's faces, the patches labelled by its normals
  Error_code status = Error_code::SUCCESS;
  std::string message;
  double min_quality = 0; ///< of the optimized mesh, 0 when it is not valid
  double tolerance_scale = 1; ///< the tolerance it was tried with over the one asked for (below 1 in a retry)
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
  std::size_t kept_attempt = 0;          ///< the index in `attempts` of the meccano kept
  Partition_report partition;
  Face_map_report face_maps;
  double tolerance = 0;                 ///< absolute, in the surface's units
  double bounding_box_diagonal = 0;
  Surface_refinement_report refinement;
  std::size_t inverted_after_mapping = 0;    ///< boundary on the surface, inner vertices as in the meccano
  std::size_t inverted_after_relocation = 0; ///< inner vertices at the harmonic extension
  std::size_t inverted_after_optimization = 0;
  Relocation_report relocation;
  Untangling_report untangling;        ///< the first run, with the boundary fixed
  /// The runs after it, from where it ends: the boundary sliding on the surface (fixed with
  /// `boundary_sliding(false)`), the runs of a higher power and those after each repair.
  Untangling_report sliding;
  std::vector<Global_untangling_report> global_untangling; ///< each run of the global untangler
  int repair_rounds = 0;               ///< local bisections of tetrahedra left inverted
  std::size_t repaired_tetrahedra = 0;
  Quality_refinement_report quality_refinement;
  Mesh_quality quality;                ///< of the final mesh, with its numbers of tetrahedra and vertices
  Boundary_check boundary;             ///< of the final mesh, with its numbers of boundary triangles and vertices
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
