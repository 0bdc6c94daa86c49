/*!
\ingroup PkgMeccano3Concepts
\cgalConcept

The sliding constraint of `Meccano_3::untangle_and_smooth()` and `Meccano_3::Untangler`: how a vertex
whose freedom is `Vertex_freedom::SLIDING` moves. Such a vertex has one or two local coordinates (a
point of a curve or of a surface); the optimizer takes its Newton step in them, tries positions along
it, and keeps a position only when the constraint accepts it.

A step of vertex `v` goes: `tangent(v, J)` gives the derivatives of its position along its local
coordinates; `move(v, du, dv, x)` proposes the position `x` that the local step (`du`, `dv`) leads to,
or refuses it; `take(v)` makes the last proposed position the vertex's trial one; `commit(v)` accepts
the trial position (true) or refuses it (false: the vertex goes back to where it was). Every call is
for one vertex; calls for vertices of one colour may come from several threads at once, never two for
the same vertex.

\cgalHasModel `CGAL::Meccano_3::No_sliding` (no vertex slides)
\cgalHasModel `CGAL::Meccano_3::Cube_surface_sliding<K>` (a meccano mesh's boundary vertices, on the
surface through the face maps, within the tolerance)
*/
class MeccanoSliding
{
public:
  /// Fills `J[0]` and `J[1]` with the derivatives of vertex `v`'s position along its two local
  /// coordinates at its trial position; `J[1]` is zero for a vertex on a curve.
  void tangent(std::uint32_t v, std::array<double, 3>* J);

  /// The position `x` of vertex `v` after the local step (`du`, `dv`) from its trial position; false
  /// when the step would leave its curve or surface piece (it is then not tried).
  bool move(std::uint32_t v, double du, double dv, std::array<double, 3>& x);

  /// The position last given by `move()` for `v` becomes its trial position.
  void take(std::uint32_t v);

  /// Accepts the trial position of `v` (true), or refuses it (false); true when nothing was tried.
  bool commit(std::uint32_t v);
};
