// Copyright (c) 2026 The Meccano_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The stages of the meccano method run one after the other on an accepted surface.

#ifndef CGAL_MECCANO_3_INTERNAL_MECCANO_MESHER_H
#define CGAL_MECCANO_3_INTERNAL_MECCANO_MESHER_H

#include <CGAL/Meccano_3/Cube_surface_map.h>
#include <CGAL/Meccano_3/Cube_surface_sliding.h>
#include <CGAL/Meccano_3/Meccano_placement.h>
#include <CGAL/Meccano_3/Meccano_result.h>
#include <CGAL/Meccano_3/Nested_tetrahedral_mesh.h>
#include <CGAL/Meccano_3/Surface_partition.h>
#include <CGAL/Meccano_3/Tetrahedron_soup.h>
#include <CGAL/Meccano_3/mesh_quality.h>
#include <CGAL/Meccano_3/parameters.h>
#include <CGAL/Meccano_3/refine_to_surface.h>
#include <CGAL/Meccano_3/untangle_and_smooth.h>
#include <CGAL/Meccano_3/untangle_globally.h>
#include <CGAL/Meccano_3/internal/Unit_box.h>
#include <CGAL/Meccano_3/internal/tetrahedron.h>
#include <CGAL/Meccano_3/internal/vec3.h>
#include <CGAL/Meccano_3/volume_map.h>

#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Surface_mesh.h>

#include <boost/optional.hpp>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <functional>
#include <limits>
#include <memory>
#include <sstream>
#include <vector>

#if defined(__unix__) || defined(__APPLE__)
#include <sys/resource.h>
#include <unistd.h>
#endif

namespace CGAL {
namespace Meccano_3 {
namespace internal {

// The meccano mesh as the stages build it and as it is adapted later: the nested mesh with its
// refinement tree, its leaves, their positions in the solid and their points on the cube.
struct Meccano_volume
{
  Nested_tetrahedral_mesh nested;
  Nested_tetrahedral_mesh::Leaf_mesh leaves; // of `nested`
  std::vector<Vec3> positions;               // per vertex of `leaves`, in the solid
  std::vector<Vec3> cube_points;             // per vertex of `leaves` (the sliding moves them on the boundary)
};

// Changes the nested mesh with `change(volume.nested)` (bisections or coarsenings) and carries the
// positions and cube points over to its new leaves. A new vertex gets the midpoint of its edge's
// current cube points, and in the solid the midpoint of its edge inside (bisecting a valid tetrahedron
// at an edge's midpoint keeps it valid) or its point through phi on the boundary. Returns the new
// vertices, as indices of the new leaf mesh in increasing order. The cost follows the change, besides
// a pass over the leaf mesh's arrays.
template <class K, class Change>
std::vector<std::uint32_t> change_volume(Meccano_volume& volume, const Cube_surface_map<K>& map, Change change)
{
  using Index = Nested_tetrahedral_mesh::Index;
  constexpr Index none = Nested_tetrahedral_mesh::none;
  Nested_tetrahedral_mesh& nested = volume.nested;
  const std::vector<Index> old_vertex = volume.leaves.nested_vertex;
  nested.record_changes();
  change(nested);
  nested.update_leaf_mesh(volume.leaves);
  const auto& leaves = volume.leaves;
  // Where every vertex is, by nested index: those kept from before, then the new ones (a slot made
  // again is new), parents first.
  std::vector<Vec3> position(nested.vertex_index_end()), cube(nested.vertex_index_end());
  std::vector<char> known(nested.vertex_index_end(), 0);
  for(std::size_t v = 0; v < old_vertex.size(); ++v) {
    const Index n = old_vertex[v];
    position[n] = volume.positions[v];
    cube[n] = volume.cube_points[v];
    known[n] = 1;
  }
  std::vector<std::array<Index, 2>> parents(nested.vertex_index_end(), {none, none});
  for(const auto& x : nested.recorded_vertices()) {
    known[x.vertex] = 0;
    parents[x.vertex] = {x.a, x.b};
  }
  std::vector<std::uint32_t> fresh;
  for(std::size_t v = 0; v < leaves.points.size(); ++v)
    if(!known[leaves.nested_vertex[v]]) fresh.push_back(std::uint32_t(v));
  if(!fresh.empty()) {
    std::vector<std::uint8_t> face_of(nested.vertex_index_end(), 0);
    for(std::uint32_t v : fresh) face_of[leaves.nested_vertex[v]] = leaves.vertex_face[v];
    // The triangle of phi last found on each face: the new vertices come in bisection order, near
    // each other, so that finding the next one is a short walk.
    std::array<typename Cube_surface_map<K>::Index, 7> hint;
    hint.fill(Cube_surface_map<K>::none);
    std::vector<Index> stack;
    for(std::uint32_t f : fresh) {
      stack.push_back(leaves.nested_vertex[f]);
      while(!stack.empty()) {
        const Index x = stack.back();
        const auto [a, b] = parents[x];
        if(known[x]) stack.pop_back();
        else if(!known[a]) stack.push_back(a);
        else if(!known[b]) stack.push_back(b);
        else {
          cube[x] = 0.5 * (cube[a] + cube[b]);
          position[x] = face_of[x] ? map.to_surface(face_of[x], cube[x], hint[face_of[x]], &hint[face_of[x]])
                                   : 0.5 * (position[a] + position[b]);
          known[x] = 1;
          stack.pop_back();
        }
      }
    }
  }
  volume.positions.resize(leaves.points.size());
  volume.cube_points.resize(leaves.points.size());
  for(std::size_t v = 0; v < leaves.points.size(); ++v) {
    volume.positions[v] = position[leaves.nested_vertex[v]];
    volume.cube_points[v] = cube[leaves.nested_vertex[v]];
  }
  return fresh;
}

// What a leaf of the nested mesh costs at the peak of a run, the tree and the later stages' arrays
// included (measured on the armadillo, see benchmark/Meccano_3/README.md): the memory limit is
// checked against it before the refinement grows.
constexpr double bytes_per_tetrahedron = 1000.;

// The memory this process may use in bytes: the machine's physical memory, or less when an address
// space limit or a Linux control group says so (0 when unknown).
inline double usable_memory()
{
  double bytes = 0;
#if defined(__unix__) || defined(__APPLE__)
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGE_SIZE);
  if(pages > 0 && page > 0) bytes = double(pages) * double(page);
  struct rlimit limit;
  if(getrlimit(RLIMIT_AS, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY && (bytes == 0 || double(limit.rlim_cur) < bytes))
    bytes = double(limit.rlim_cur);
#endif
#if defined(__linux__)
  std::ifstream group("/sys/fs/cgroup/memory.max");
  double group_bytes = 0;
  if(group >> group_bytes && group_bytes > 0 && (bytes == 0 || group_bytes < bytes)) bytes = group_bytes;
#endif
  return bytes;
}

struct Meccano_settings
{
  double tolerance = 0;              // absolute; 0: relative_tolerance times the bounding-box diagonal
  double relative_tolerance = defaults::relative_tolerance;
  Surface_error surface_error = Surface_error::PARAMETRIC;
  boost::optional<std::array<double, 3>> center;
  boost::optional<double> size;
  boost::optional<std::array<std::array<double, 3>, 3>> axes;
  boost::optional<std::array<unsigned, 3>> cubes; // the box meccano's cells; automatic when not given
  double box_elongation = defaults::box_elongation;
  double face_alignment = defaults::face_alignment;
  int meccano_attempts = defaults::meccano_attempts;
  double retry_quality = defaults::retry_quality;
  double retry_work = defaults::retry_work;
  bool principal_axes = true;
  int max_level = defaults::max_level;
  std::size_t max_tetrahedra = defaults::max_tetrahedra;
  double max_memory = 0;             // bytes; 0: no limit but max_tetrahedra
  double max_work = defaults::max_work; // the optimizer's vertex visits, per vertex of the first meccano's mesh
  std::function<bool()> stop_requested; // checked between the stages and in the long ones
  int max_sweeps = defaults::max_sweeps;
  bool boundary_sliding = true;
  int sliding_sweeps = defaults::sliding_sweeps;
  int repair_rounds = defaults::repair_rounds;
  int tolerance_retries = defaults::tolerance_retries;
  int quality_refinement_rounds = defaults::quality_refinement_rounds;
  double retry_tolerance_factor = defaults::retry_tolerance_factor;
  double quality_power = 6.;  // p of the last sweeps, which raise the minimum quality
  // On a valid mesh, last, sweeps with these powers over the tetrahedra of quality below `max_min_band`
  // times the minimum: the objective then nearly the worst inverse mean ratio of each star.
  std::array<double, 3> max_min_powers{{12., 24., 48.}};
  double max_min_band = 1.5;
  double sliding_over_relaxation = 1.4; // of the inner vertices in the sliding's full sweeps
  // With the GEOMETRIC measure, which only bounds heights, the refinement and the sliding aim at this
  // fraction of the tolerance (the PARAMETRIC one bounds the Hausdorff distance itself).
  double geometric_margin = 0.85;
  // Where the surface given to the mesher sits in the input's space (its messages give the input's
  // coordinates).
  Unit_box unit_box;

  double internal_tolerance(double tolerance) const
  {
    return surface_error == Surface_error::GEOMETRIC ? geometric_margin * tolerance : tolerance;
  }

  // The options of a max-min run at the power p on a valid mesh of minimum quality `min_quality`.
  Untangling_options max_min_options(Untangling_options options, double p, double min_quality) const
  {
    options.power = p;
    options.keep_valid = true;
    options.active_quality = std::min(Untangling_options().active_quality, max_min_band * min_quality);
    return options;
  }
};

template <class K, class Visitor>
class Meccano_mesher
{
  using Clock = std::chrono::steady_clock;
  using Surface = CGAL::Surface_mesh<typename K::Point_3>;

public:
  Meccano_mesher(const Meccano_settings& settings, Visitor& visitor) : settings_(settings), visitor_(visitor) {}

  // Meshes the accepted `surface`; fills the volume (on success) and the map. The meccanos of
  // `meccano_candidates()` are tried in turn (only the given one if `settings.cubes` is set) until
  // one gives a valid mesh of minimum quality `settings.retry_quality`; the best one is kept. A solid
  // whose faces lie along three directions (`settings.face_alignment`) has each meccano tried first
  // along those directions with the patches labelled by its normals. When none gives a valid mesh,
  // those that left tetrahedra inverted are tried again with a tighter tolerance
  // (`settings.tolerance_retries` times): where a mesh tangles is sensitive to how the refinement
  // falls on the surface's sharpest features, and a finer one falls differently.
  Error_code run(const Surface& surface, Meccano_result& result, Cube_surface_map<K>& map, Meccano_volume& volume)
  {
    result_ = &result;
    if(!place(surface)) return result.status;
    const Meccano_result placed = result;
    const Meccano_placement along_faces = placement_along_faces(surface, placed.placement);
    auto candidates = meccanos_to_try(placed.placement, along_faces);
    std::vector<Meccano_attempt> attempts;
    // The optimizer's vertex visits of the first meccano optimized for each partition (by the flowed
    // sphere, by the normals): each retry of a partition may take `retry_work` times its first one's,
    // so that the retries cost a bounded multiple of one run (the same for any number of threads). A
    // budget of its own, not one shared, so that a retry that spends it all on repairs leaves the next
    // box its chance; a retry that runs out of it ends as a failure.
    std::array<double, 2> first_work{0., 0.};
    tolerance_scale_ = 1;
    for(int round = 0; round <= settings_.tolerance_retries && !candidates.empty(); ++round) {
      if(round > 0) {
        if(result.status != Error_code::INVERTED_TETRAHEDRA) break;
        tolerance_scale_ *= settings_.retry_tolerance_factor;
        // Only the meccanos that reached the optimization: a partition does not depend on the tolerance.
        std::vector<std::pair<std::array<unsigned, 3>, bool>> tangled;
        for(std::size_t k = attempts.size() - candidates.size(); k < attempts.size(); ++k)
          if(attempts[k].status == Error_code::INVERTED_TETRAHEDRA) tangled.emplace_back(attempts[k].cubes, attempts[k].by_normals);
        candidates = std::move(tangled);
      }
      if(!try_meccanos(surface, placed, along_faces, candidates, first_work, attempts, result, map, volume)) break;
    }
    result.attempts = std::move(attempts);
    result_ = &result;
    if(stopped_) fail(Error_code::INTERRUPTED, "stopped at the caller's request");
    if(result.status != Error_code::SUCCESS && result.attempts.size() > 1)
      result.message += " (" + std::to_string(result.attempts.size()) + " meccanos tried: " +
                        meccanos_tried(result.attempts, result.kept_attempt) + ")";
    return result.status;
  }

private:
  // Tries the `candidates` in turn at the current tolerance, appending to `attempts`; the best so far
  // (the first attempt, then any better) in `result`, `map` and `volume`. False once one needs no retry.
  bool try_meccanos(const Surface& surface, const Meccano_result& placed, const Meccano_placement& along_faces,
                    const std::vector<std::pair<std::array<unsigned, 3>, bool>>& candidates,
                    std::array<double, 2>& first_work, std::vector<Meccano_attempt>& attempts, Meccano_result& result,
                    Cube_surface_map<K>& map, Meccano_volume& volume)
  {
    for(const auto& [cubes, normals] : candidates) {
      visit_budget_ = first_work[normals] == 0 ? std::numeric_limits<double>::infinity()
                                               : settings_.retry_work * first_work[normals];
      Meccano_result attempt = placed;
      Meccano_placement& p = attempt.placement;
      if(normals) p = along_faces;
      p.aligned_area = along_faces.aligned_area;
      p.cubes = cubes;
      // A box is placed across half of the solid's extents (its inner vertices are relocated anyway).
      if(!settings_.size && cubes != std::array<unsigned, 3>{{1, 1, 1}})
        p.size = 0.5 * std::min({p.extents[0] / cubes[0], p.extents[1] / cubes[1], p.extents[2] / cubes[2]});
      Cube_surface_map<K> attempt_map;
      Meccano_volume attempt_volume;
      result_ = &attempt;
      attempt_visits_ = 0;
      const auto start = Clock::now();
      if(partition_and_map(surface, normals, attempt_map) && going_on() && refine(surface, attempt_map, attempt_volume) &&
         going_on()) {
        map_boundary(attempt_map, attempt_volume);
        if(relocate(attempt_volume) && going_on()) optimize(attempt_map, attempt_volume);
        if(attempt.inverted_after_optimization > 0 && attempt.status == Error_code::SUCCESS && going_on()) {
          attempt.status = Error_code::INVERTED_TETRAHEDRA;
          attempt.message = std::to_string(attempt.inverted_after_optimization) +
                            " tetrahedra are left inverted after the optimization (" +
                            std::to_string(attempt.inverted_after_mapping) + " after mapping the boundary, " +
                            std::to_string(attempt.inverted_after_relocation) + " after relocating the inner vertices); " +
                            where_inverted(in_input_units(attempt_volume.positions), attempt_volume.leaves.tetrahedra,
                                           attempt_volume.leaves.vertex_face);
        }
      }
      const bool valid = attempt.status == Error_code::SUCCESS;
      const double quality = valid ? attempt.sliding.min_quality_after : 0.;
      const bool retry = attempt.status == Error_code::PARTITION_FAILED || attempt.status == Error_code::FACE_MAP_FAILED ||
                         attempt.status == Error_code::INVERTED_TETRAHEDRA || (valid && quality < settings_.retry_quality);
      attempts.push_back({cubes, normals, attempt.status, attempt.message, quality, tolerance_scale_,
                          std::chrono::duration<double>(Clock::now() - start).count()});
      if(attempts.size() == 1 || better(attempt, result, retry)) {
        result = std::move(attempt);
        result.kept_attempt = attempts.size() - 1;
        map = std::move(attempt_map);
        volume = std::move(attempt_volume);
      }
      if(first_work[normals] == 0) first_work[normals] = attempt_visits_;
      if(!retry) return false;
    }
    return true;
  }

  // The meccanos to try, each with whether its patches are labelled by the normals: the given box,
  // or `meccano_candidates()` for the flowed sphere's placement and, for a solid whose faces lie
  // along three directions, for the placement `along_faces`, the two interleaved (those first).
  std::vector<std::pair<std::array<unsigned, 3>, bool>> meccanos_to_try(const Meccano_placement& placed,
                                                                        const Meccano_placement& along_faces) const
  {
    auto boxes = [&](const Meccano_placement& p) {
      return settings_.cubes ? std::vector<std::array<unsigned, 3>>{*settings_.cubes}
                             : meccano_candidates(p.extents, settings_.box_elongation, settings_.meccano_attempts);
    };
    const std::vector<std::array<unsigned, 3>> by_flow = boxes(placed),
                                                by_normals = along_faces.aligned_area >= settings_.face_alignment
                                                               ? boxes(along_faces)
                                                               : std::vector<std::array<unsigned, 3>>{};
    std::vector<std::pair<std::array<unsigned, 3>, bool>> candidates;
    for(std::size_t i = 0; i < std::max(by_flow.size(), by_normals.size()); ++i) {
      if(i < by_normals.size()) candidates.emplace_back(by_normals[i], true);
      if(i < by_flow.size()) candidates.emplace_back(by_flow[i], false);
    }
    return candidates;
  }

  // Whether `attempt` replaces the one `kept`: a valid mesh better than it, or while none is valid,
  // the failure that went furthest (a later stage, or fewer tetrahedra left inverted), whose figures
  // are then the report's. `retry`: the attempt's failure or quality calls for another meccano.
  static bool better(const Meccano_result& attempt, const Meccano_result& kept, bool retry)
  {
    if(attempt.status == Error_code::SUCCESS)
      return kept.status != Error_code::SUCCESS || attempt.sliding.min_quality_after > kept.sliding.min_quality_after;
    if(kept.status == Error_code::SUCCESS || !retry) return false;
    if(attempt.status != kept.status) return attempt.status > kept.status;
    return attempt.status == Error_code::INVERTED_TETRAHEDRA &&
           attempt.inverted_after_optimization < kept.inverted_after_optimization;
  }

  template <class F>
  double timed(F f)
  {
    const auto start = Clock::now();
    f();
    return std::chrono::duration<double>(Clock::now() - start).count();
  }

  bool fail(Error_code code, const std::string& message)
  {
    result_->status = code;
    result_->message = message;
    return false;
  }

  void done(Meccano_stage stage) { visitor_(stage, *result_); }

  // False, with the status INTERRUPTED, once the caller has asked to stop.
  bool going_on()
  {
    stopped_ = stopped_ || (settings_.stop_requested && settings_.stop_requested());
    return !stopped_ || fail(Error_code::INTERRUPTED, "stopped at the caller's request");
  }

  std::vector<Vec3> in_input_units(std::vector<Vec3> points) const
  {
    for(Vec3& p : points) p = settings_.unit_box.from_unit(p);
    return points;
  }

  // The options with what is left of the visit budget; the visits of a run taken from it.
  Untangling_options budgeted(Untangling_options o) const
  {
    o.max_visits = visit_budget_;
    return o;
  }
  Untangling_report spend(Untangling_report u)
  {
    for(std::size_t v : u.moved_per_sweep) {
      visit_budget_ -= double(v);
      attempt_visits_ += double(v);
    }
    return u;
  }

  // "1 x 1 x 1 cubes: partition_failed; 2 x 1 x 1 cubes on the solid's faces: inverted_tetrahedra, this
  // one; ...": how each meccano ended, and which one the message is about.
  static std::string meccanos_tried(const std::vector<Meccano_attempt>& attempts, std::size_t reported)
  {
    std::string text;
    auto scale = [](double s) {
      std::ostringstream out;
      out << s;
      return out.str();
    };
    for(std::size_t k = 0; k < attempts.size(); ++k) {
      const auto& n = attempts[k].cubes;
      text += (k > 0 ? "; " : "") + std::to_string(n[0]) + " x " + std::to_string(n[1]) + " x " + std::to_string(n[2]) +
              " cubes" + (attempts[k].by_normals ? " on the solid's faces" : "") +
              (attempts[k].tolerance_scale < 1 ? " at " + scale(attempts[k].tolerance_scale) + " of the tolerance" : "") +
              ": " + error_name(attempts[k].status) +
              (k == reported ? ", this one" : "");
    }
    return text;
  }

  bool place(const Surface& surface)
  {
    Meccano_result& r = *result_;
    r.seconds_of(Meccano_stage::PLACEMENT) = timed([&] {
      Meccano_placement& p = r.placement;
      p = place_meccano<K>(surface, settings_.principal_axes && !settings_.axes, settings_.center ? &*settings_.center : nullptr);
      if(settings_.axes) {
        p.axes = *settings_.axes;
        p.extents = extents_along(surface, p.axes);
      }
      if(settings_.size && p.size > 0) p.size = *settings_.size;
    });
    done(Meccano_stage::PLACEMENT);
    if(!(r.placement.size > 0))
      return fail(Error_code::PLACEMENT_FAILED, settings_.center ? "the given meccano centre is not inside the solid"
                                                                 : "no sampled point of the bounding box lies inside the solid");
    return true;
  }

  // The placement along the frame best aligned with the solid's faces (along the given axes when
  // there are some, or along the coordinate axes without `principal_axes`), and how well aligned.
  Meccano_placement placement_along_faces(const Surface& surface, const Meccano_placement& placed) const
  {
    Meccano_placement p = placed;
    std::vector<Vec3> normals;
    std::vector<double> areas;
    face_normals(surface, normals, areas);
    if(settings_.principal_axes && !settings_.axes) {
      p.axes = by_decreasing_extent(surface, normal_aligned_axes(normals, areas, placed.axes, p.aligned_area));
      p.extents = extents_along(surface, p.axes);
    } else {
      p.aligned_area = aligned_area(normals, areas, p.axes);
    }
    return p;
  }

  bool partition_and_map(const Surface& surface, bool by_normals, Cube_surface_map<K>& map)
  {
    Meccano_result& r = *result_;
    std::vector<Vec3> points;
    std::vector<std::array<std::uint32_t, 3>> triangles;
    triangle_soup(surface, points, triangles);
    Surface_partition partition;
    r.seconds_of(Meccano_stage::PARTITION) = timed([&] {
      Partition_options options;
      options.axes = r.placement.axes;
      for(int a = 0; a < 3; ++a) options.face_areas[a] = r.placement.face_cells(a);
      options.label_by_normals = by_normals;
      r.partition = partition_surface(points, triangles, partition, options);
    });
    done(Meccano_stage::PARTITION);
    if(r.partition.status != Error_code::SUCCESS) return fail(r.partition.status, r.partition.message);
    r.seconds_of(Meccano_stage::FACE_MAPS) = timed([&] { r.face_maps = map.build(partition); });
    done(Meccano_stage::FACE_MAPS);
    if(r.face_maps.status != Error_code::SUCCESS) return fail(r.face_maps.status, r.face_maps.message);
    return true;
  }

  bool refine(const Surface& surface, const Cube_surface_map<K>& map, Meccano_volume& volume)
  {
    Meccano_result& r = *result_;
    const CGAL::Bbox_3 box = CGAL::Polygon_mesh_processing::bbox(surface);
    r.bounding_box_diagonal = box_diagonal(box);
    r.tolerance = tolerance_scale_ * (settings_.tolerance > 0 ? settings_.tolerance
                                                              : settings_.relative_tolerance * r.bounding_box_diagonal);
    r.seconds_of(Meccano_stage::REFINEMENT) = timed([&] {
      Surface_refinement_options options;
      options.tolerance = settings_.internal_tolerance(r.tolerance);
      options.measure = settings_.surface_error;
      options.max_level = settings_.max_level;
      options.max_tetrahedra = settings_.max_tetrahedra;
      options.stop_requested = settings_.stop_requested;
      // The memory limit as a number of leaves (each leaf holds its share of the tree and of the
      // later stages' arrays, see `bytes_per_tetrahedron`).
      const double by_memory = settings_.max_memory / bytes_per_tetrahedron;
      if(settings_.max_memory > 0 && by_memory < double(options.max_tetrahedra)) {
        options.max_tetrahedra = static_cast<std::size_t>(by_memory);
        std::ostringstream reason;
        reason.precision(3);
        reason << " to meet the tolerance (about " << bytes_per_tetrahedron << " bytes each, the memory limit is "
               << settings_.max_memory / double(1u << 30) << " GiB): raise the tolerance or the limit (max_memory)";
        options.max_tetrahedra_reason = reason.str();
      }
      const auto& n = r.placement.cubes;
      volume.nested = Nested_tetrahedral_mesh({1., 1., 1.}, {n[0], n[1], n[2]});
      r.refinement = refine_to_surface(volume.nested, map, options);
      volume.leaves = volume.nested.leaf_mesh();
    });
    r.levels = r.refinement.max_level;
    done(Meccano_stage::REFINEMENT);
    if(r.refinement.status != Error_code::SUCCESS) return fail(r.refinement.status, r.refinement.message);
    return true;
  }

  static std::size_t inverted(const Meccano_volume& volume)
  {
    return count_inverted(volume.positions, volume.leaves.tetrahedra);
  }

  void map_boundary(const Cube_surface_map<K>& map, Meccano_volume& volume)
  {
    Meccano_result& r = *result_;
    r.seconds_of(Meccano_stage::BOUNDARY_MAPPING) = timed([&] {
      const auto& leaves = volume.leaves;
      volume.cube_points = leaves.points;
      volume.positions.resize(leaves.points.size());
      for(std::size_t v = 0; v < leaves.points.size(); ++v) volume.positions[v] = r.placement.to_solid(leaves.points[v]);
      map_boundary_to_surface(map, leaves.points, leaves.boundary_triangles, leaves.boundary_patches, volume.positions);
    });
    r.inverted_after_mapping = inverted(volume);
    done(Meccano_stage::BOUNDARY_MAPPING);
  }

  // False when the harmonic system cannot be solved: the inner vertices are then left where the
  // meccano put them, and the attempt fails with the relocation's status.
  bool relocate(Meccano_volume& volume)
  {
    Meccano_result& r = *result_;
    r.seconds_of(Meccano_stage::RELOCATION) = timed([&] {
      std::vector<char> fixed(volume.positions.size());
      for(std::size_t v = 0; v < fixed.size(); ++v) fixed[v] = volume.leaves.vertex_face[v] != 0;
      // The stiffness weights of the box's own cells (the cube points scale it to [0,1]^3), which are
      // non-negative on its Kuhn tetrahedra.
      std::vector<Vec3> box_points = volume.leaves.points;
      for(Vec3& p : box_points)
        for(int a = 0; a < 3; ++a) p[a] *= r.placement.cubes[a];
      r.relocation = harmonic_relocation(box_points, volume.leaves.tetrahedra, fixed, volume.positions);
    });
    r.inverted_after_relocation = inverted(volume);
    done(Meccano_stage::RELOCATION);
    if(r.relocation.status == Error_code::SUCCESS) return true;
    r.inverted_after_optimization = r.inverted_after_relocation; // what the attempt is left with
    return fail(r.relocation.status, "relocation of the inner vertices: " + r.relocation.message);
  }

  // Untangling and smoothing with the boundary fixed, then sliding on the surface; tetrahedra still
  // inverted are bisected in the nested mesh (new vertices at the midpoints, on the surface through
  // phi on the boundary) and the optimizer runs again around them. Last, sweeps with a high power p
  // over the worst tetrahedra raise the minimum quality, and on a valid mesh, higher powers around the
  // minimum, every star kept valid, raise it further.
  void optimize(const Cube_surface_map<K>& map, Meccano_volume& volume)
  {
    Meccano_result& r = *result_;
    r.seconds_of(Meccano_stage::OPTIMIZATION) = timed([&] {
      Untangling_options options = sweep_options();
      // The first meccano's optimization, repairs included, is bounded in work too.
      if(std::isinf(visit_budget_)) visit_budget_ = settings_.max_work * double(volume.positions.size());
      std::vector<Vertex_freedom> freedom = fixed_boundary(volume);
      r.untangling = spend(untangle_and_smooth(volume.positions, volume.leaves.tetrahedra, freedom, budgeted(options)));
      r.sliding = continued(r.untangling);
      // The sliding constraint lives across the runs (it keeps each vertex's triangle of the map as
      // a hint), until a repair changes the mesh.
      std::unique_ptr<Cube_surface_sliding<K>> sliding;
      auto run = [&](const Untangling_options& o) {
        if(!settings_.boundary_sliding)
          return spend(untangle_and_smooth(volume.positions, volume.leaves.tetrahedra, freedom, budgeted(o)));
        if(!sliding)
          sliding = std::make_unique<Cube_surface_sliding<K>>(
            map, volume.cube_points, volume.leaves.vertex_face, volume.leaves.tetrahedra, volume.positions,
            volume.leaves.boundary_triangles, volume.leaves.boundary_patches, settings_.internal_tolerance(r.tolerance),
            settings_.surface_error);
        return spend(untangle_and_smooth(volume.positions, volume.leaves.tetrahedra, sliding->freedom(), budgeted(o), sliding.get()));
      };
      // Sweeps over every vertex with the boundary sliding, then over the worst only.
      const Untangling_options full = full_sweep_options();
      if(settings_.boundary_sliding) r.sliding = run(full);
      options = quality_sweep_options();
      // Runs with the high power untangle what is left as long as they make progress. When they make
      // none, epsilon is lowered further where a tiny tetrahedron is left inverted; then the inner vertices
      // around the tangles move all at once (the global untangler); a bisection of the inverted
      // tetrahedra only when that fails too, since it also moves the boundary.
      bool global_tried = false, spread_due = false, resliding_tried = false;
      while(r.sliding.inverted_after > 0 && visit_budget_ > 0 && going_on()) {
        const std::size_t before = r.sliding.inverted_after;
        accumulate(r.sliding, run(options));
        if(r.sliding.inverted_after < before) continue;
        if(options.epsilon_lowerings == Untangling_options().epsilon_lowerings) {
          options.epsilon_lowerings *= 2;
          continue;
        }
        // After a repair, its new vertices still where the bisection put them: the sliding's full
        // sweeps spread them as they did the first mesh's.
        if(spread_due) {
          spread_due = false;
          accumulate(r.sliding, run(full));
          continue;
        }
        // Stuck: the sliding's full sweeps once more (the boundary spreads further around the
        // tangles), then the global untangler.
        if(settings_.boundary_sliding && !resliding_tried) {
          resliding_tried = true;
          accumulate(r.sliding, run(full));
          if(r.sliding.inverted_after < before) continue;
        }
        if(!global_tried) {
          global_tried = true;
          if(untangle_globally_once(volume)) continue;
        }
        if(r.repair_rounds == settings_.repair_rounds) break;
        ++r.repair_rounds;
        bisect_inverted(map, volume);
        sliding.reset();
        freedom = fixed_boundary(volume);
        global_tried = false;
        spread_due = settings_.boundary_sliding;
      }
      accumulate(r.sliding, run(options));
      for(double p : settings_.max_min_powers) {
        if(r.sliding.inverted_after > 0 || !(visit_budget_ > 0) || !going_on()) break;
        accumulate(r.sliding, run(settings_.max_min_options(options, p, r.sliding.min_quality_after)));
      }
    });
    r.inverted_after_optimization = inverted(volume);
    done(Meccano_stage::OPTIMIZATION);
  }

  Untangling_options sweep_options() const
  {
    Untangling_options options;
    options.max_sweeps = settings_.max_sweeps;
    options.stop_requested = settings_.stop_requested;
    return options;
  }
  // The full sweeps raise the mean quality: the boundary vertices spread over the surface a little
  // more in each. One Newton step per visit: the neighbours move again in the next sweep anyway. The
  // inner vertices follow the boundary faster over-relaxed, in fewer sweeps.
  Untangling_options full_sweep_options() const
  {
    Untangling_options full = sweep_options();
    full.full_sweeps = settings_.sliding_sweeps;
    full.newton_steps = 1;
    full.over_relaxation = settings_.sliding_over_relaxation;
    return full;
  }
  // Sweeps over the vertices of the worst tetrahedra with a high power, which raise the minimum.
  Untangling_options quality_sweep_options() const
  {
    Untangling_options options = sweep_options();
    options.full_sweeps = 0;
    options.power = settings_.quality_power;
    return options;
  }

  // The global untangler on the inner vertices around the inverted tetrahedra, the references their
  // tetrahedra in the box. True when it removed some.
  bool untangle_globally_once(Meccano_volume& volume)
  {
    Meccano_result& r = *result_;
    std::vector<Vec3> box_points = volume.cube_points;
    for(Vec3& p : box_points)
      for(int a = 0; a < 3; ++a) p[a] *= r.placement.cubes[a];
    const Global_untangling_report g = untangle_globally(volume.positions, volume.leaves.tetrahedra, fixed_boundary(volume), box_points);
    r.global_untangling.push_back(g);
    return g.inverted_after < g.inverted_before;
  }

  // Inner vertices FREE, boundary vertices FIXED.
  static std::vector<Vertex_freedom> fixed_boundary(const Meccano_volume& volume)
  {
    std::vector<Vertex_freedom> freedom(volume.positions.size(), Vertex_freedom::FREE);
    for(std::size_t v = 0; v < freedom.size(); ++v)
      if(volume.leaves.vertex_face[v]) freedom[v] = Vertex_freedom::FIXED;
    return freedom;
  }

  // A report of no sweep that starts where `u` ends.
  static Untangling_report continued(const Untangling_report& u)
  {
    Untangling_report r;
    r.inverted_before = r.inverted_after = u.inverted_after;
    r.min_quality_before = r.min_quality_after = u.min_quality_after;
    r.mean_quality_before = r.mean_quality_after = u.mean_quality_after;
    r.colours = u.colours;
    return r;
  }

  static void accumulate(Untangling_report& total, const Untangling_report& more)
  {
    total.sweeps += more.sweeps;
    total.inverted_after = more.inverted_after;
    total.min_quality_after = more.min_quality_after;
    total.mean_quality_after = more.mean_quality_after;
    total.inverted_per_sweep.insert(total.inverted_per_sweep.end(), more.inverted_per_sweep.begin(), more.inverted_per_sweep.end());
    total.min_quality_per_sweep.insert(total.min_quality_per_sweep.end(), more.min_quality_per_sweep.begin(),
                                       more.min_quality_per_sweep.end());
    total.moved_per_sweep.insert(total.moved_per_sweep.end(), more.moved_per_sweep.begin(), more.moved_per_sweep.end());
    total.seconds += more.seconds;
  }

  void bisect_inverted(const Cube_surface_map<K>& map, Meccano_volume& volume)
  {
    using Index = Nested_tetrahedral_mesh::Index;
    const auto& old = volume.leaves;
    std::vector<Index> marked;
    for(std::size_t t = 0; t < old.tetrahedra.size(); ++t) {
      const auto& q = old.tetrahedra[t];
      const Vec3 &a = volume.positions[q[0]], &b = volume.positions[q[1]], &c = volume.positions[q[2]],
                 &d = volume.positions[q[3]];
      if(!(orientation_determinant(a, b, c, d) > 0)) marked.push_back(old.elements[t]);
    }
    result_->repaired_tetrahedra += marked.size();
    change_volume(volume, map, [&](Nested_tetrahedral_mesh& nested) { nested.refine(marked); });
  }

  const Meccano_settings& settings_;
  Visitor& visitor_;
  Meccano_result* result_ = nullptr;
  double visit_budget_ = std::numeric_limits<double>::infinity(); // of the optimizer's runs
  double attempt_visits_ = 0;                                      // of the current meccano
  double tolerance_scale_ = 1;                                     // of the tolerance asked for
  bool stopped_ = false;                                           // the caller asked to stop
};

} // namespace internal
} // namespace Meccano_3
} // namespace CGAL

#endif // CGAL_MECCANO_3_INTERNAL_MECCANO_MESHER_H
