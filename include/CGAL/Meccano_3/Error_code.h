// Copyright (c) 2026 The Meccano_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The status codes shared by every stage of the meccano method.

#ifndef CGAL_MECCANO_3_ERROR_CODE_H
#define CGAL_MECCANO_3_ERROR_CODE_H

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
  PLACEMENT_FAILED,         ///< no cube centre strictly inside the solid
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

/// The exit status of the command-line program for a code: 0 success, 3 unreadable input,
/// 4 input refused, 5 meshing failed (2 is kept for usage errors).
inline int exit_status(Error_code code)
{
  if(code == Error_code::SUCCESS) return 0;
  if(code == Error_code::UNREADABLE_INPUT || code == Error_code::EMPTY_INPUT) return 3;
  if(is_input_error(code)) return 4;
  return 5;
}

} // namespace Meccano_3
} // namespace CGAL

#endif // CGAL_MECCANO_3_ERROR_CODE_H
