// Copyright (c) 2026 The Meccano_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Named parameters of the package. CGAL 5.5 generates its chainable parameter members from one list
// inside CGAL, so a package outside CGAL cannot add to it: Meccano_3 has its own tags, read with
// CGAL's `choose_parameter(get_parameter(np, tag), default)`, and its own pack type, derived from
// CGAL's, whose members chain both its options and `vertex_point_map`. CGAL's own free functions
// (`CGAL::parameters::vertex_point_map(...)`) can also be extended with ours, as a base pack.

#ifndef CGAL_MECCANO_3_PARAMETERS_H
#define CGAL_MECCANO_3_PARAMETERS_H

#include <CGAL/license/Meccano_3.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <cstddef>

namespace CGAL {
namespace Meccano_3 {
namespace internal_np {

#define CGAL_MECCANO_3_PARAMETERS(X)                                                                  \
  X(tolerance)                                                                                        \
  X(relative_tolerance)                                                                               \
  X(surface_error)                                                                                    \
  X(meccano_center)                                                                                   \
  X(meccano_size)                                                                                     \
  X(meccano_axes)                                                                                     \
  X(meccano_cubes)                                                                                    \
  X(box_elongation)                                                                                   \
  X(meccano_attempts)                                                                                 \
  X(retry_quality)                                                                                    \
  X(principal_axes)                                                                                   \
  X(max_level)                                                                                        \
  X(max_tetrahedra)                                                                                   \
  X(max_memory)                                                                                       \
  X(max_sweeps)                                                                                       \
  X(boundary_sliding)                                                                                 \
  X(sliding_sweeps)                                                                                   \
  X(repair_rounds)                                                                                    \
  X(tolerance_retries)                                                                                \
  X(retry_tolerance_factor)                                                                           \
  X(quality_refinement_rounds)                                                                        \
  X(max_work)                                                                                         \
  X(cell_size)                                                                                        \
  X(parameterization_map)                                                                             \
  X(surface_map_output)                                                                               \
  X(visitor)                                                                                          \
  X(stop_requested)                                                                                   \
  X(input_diagnosis)

#define CGAL_MECCANO_3_TAG(name) enum name##_t { name };
CGAL_MECCANO_3_PARAMETERS(CGAL_MECCANO_3_TAG)
#undef CGAL_MECCANO_3_TAG

} // namespace internal_np

/// \ingroup PkgMeccano3Ref
/// A pack of named parameters: CGAL's `Named_function_parameters` with members for the options of
/// Meccano_3 (and for `vertex_point_map`), so that `parameters::tolerance(0.1).max_level(60)` chains.
template <class T, class Tag, class Base = CGAL::internal_np::No_property>
struct Named_parameters : CGAL::Named_function_parameters<T, Tag, Base>
{
  using CGAL_base = CGAL::Named_function_parameters<T, Tag, Base>;
  using CGAL_base::CGAL_base;
  Named_parameters(const CGAL_base& b) : CGAL_base(b) {}

#define CGAL_MECCANO_3_MEMBER(name)                                                                   \
  template <class V>                                                                                  \
  Named_parameters<V, internal_np::name##_t, CGAL_base> name(const V& v) const                        \
  {                                                                                                   \
    return Named_parameters<V, internal_np::name##_t, CGAL_base>(v, *this);                           \
  }
  CGAL_MECCANO_3_PARAMETERS(CGAL_MECCANO_3_MEMBER)
#undef CGAL_MECCANO_3_MEMBER

  template <class V>
  Named_parameters<V, CGAL::internal_np::vertex_point_t, CGAL_base> vertex_point_map(const V& v) const
  {
    return Named_parameters<V, CGAL::internal_np::vertex_point_t, CGAL_base>(v, *this);
  }

  /// The former spelling of `parameterization_map()`.
  template <class V>
  [[deprecated("use parameterization_map()")]] auto parametrization_map(const V& v) const
  {
    return parameterization_map(v);
  }
};

/// The values the options take when they are not given.
namespace defaults {
constexpr double relative_tolerance = 0.001; ///< of the input's bounding-box diagonal
constexpr int max_level = 150;
constexpr std::size_t max_tetrahedra = 50000000;
constexpr int max_sweeps = 100;
constexpr int sliding_sweeps = 5;
constexpr int repair_rounds = 3;
/// When every meccano leaves tetrahedra inverted, those meccanos are tried again with the tolerance
/// times `retry_tolerance_factor`, up to this many times.
constexpr int tolerance_retries = 2;
constexpr double retry_tolerance_factor = 0.8;
/// A valid mesh whose minimum mean ratio is below `retry_quality` has its worst tetrahedra bisected and
/// optimized around, up to this many rounds, while the minimum rises.
constexpr int quality_refinement_rounds = 8;
/// A solid whose longest extent along the meccano's axes is at least this many times its shortest
/// gets a box meccano (`meccano_cubes_for()`).
constexpr double box_elongation = 3.;
/// A solid with at least this fraction of its area within 10 degrees of three orthogonal directions
/// (most CAD solids) has each meccano tried first along them, its patches labelled by its normals.
constexpr double face_alignment = 0.5;
/// How many meccanos `meccano_mesh_3()` may try (`meccano_candidates()`).
constexpr int meccano_attempts = 6;
/// A valid mesh whose minimum mean ratio is below this is made again on the next meccano.
constexpr double retry_quality = 0.15;
/// The meccanos tried after the first one stop once their optimizer's work (vertex visits) exceeds
/// this many times the first one's.
constexpr double retry_work = 3.;
/// The optimizer's vertex visits in all, repairs included, per vertex of the first mesh optimized: a
/// bound on its work, well above what the corpus takes (see benchmark/Meccano_3/README.md).
constexpr double max_work = 100.;
/// The default memory limit of `meccano_mesh_3()`, as a fraction of the memory the process may use (the
/// machine's physical memory, or a lower address-space or control-group limit).
constexpr double memory_fraction = 0.75;
} // namespace defaults

namespace parameters {

/// \ingroup PkgMeccano3Ref
/// The empty pack.
inline Named_parameters<bool, CGAL::internal_np::all_default_t> default_values() { return {}; }

#define CGAL_MECCANO_3_FREE(name)                                                                     \
  template <class V>                                                                                  \
  Named_parameters<V, internal_np::name##_t> name(const V& v)                                         \
  {                                                                                                   \
    return Named_parameters<V, internal_np::name##_t>(v);                                             \
  }                                                                                                   \
  template <class V, class T, class Tag, class Base>                                                  \
  Named_parameters<V, internal_np::name##_t, CGAL::Named_function_parameters<T, Tag, Base>> name(      \
    const V& v, const CGAL::Named_function_parameters<T, Tag, Base>& base)                            \
  {                                                                                                   \
    return Named_parameters<V, internal_np::name##_t, CGAL::Named_function_parameters<T, Tag, Base>>( \
      v, base);                                                                                       \
  }
CGAL_MECCANO_3_PARAMETERS(CGAL_MECCANO_3_FREE)
#undef CGAL_MECCANO_3_FREE

template <class V>
Named_parameters<V, CGAL::internal_np::vertex_point_t> vertex_point_map(const V& v)
{
  return Named_parameters<V, CGAL::internal_np::vertex_point_t>(v);
}

/// The former spelling of `parameterization_map()`.
template <class V>
[[deprecated("use parameterization_map()")]] Named_parameters<V, internal_np::parameterization_map_t>
parametrization_map(const V& v)
{
  return parameterization_map(v);
}

} // namespace parameters
} // namespace Meccano_3
} // namespace CGAL

#undef CGAL_MECCANO_3_PARAMETERS

#endif // CGAL_MECCANO_3_PARAMETERS_H
