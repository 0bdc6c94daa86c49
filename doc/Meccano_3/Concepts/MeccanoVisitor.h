/*!
\ingroup PkgMeccano3Concepts
\cgalConcept

What the named parameter `visitor` of `CGAL::meccano_mesh_3()` and `Meccano_3::Meccano_mesh_3::build()`
is told: after each stage of the method, which stage ended and the figures of the run so far. A
visitor only observes; to stop a run, pass `stop_requested`.

\cgalHasModel `CGAL::Meccano_3::Default_meccano_visitor` (sees nothing)
*/
class MeccanoVisitor
{
public:
  /// Called once `stage` has ended, with the result so far (its figures for that stage filled in).
  /// When several meccanos are tried, the stages from the placement on are reported for each.
  void operator()(CGAL::Meccano_3::Meccano_stage stage, const CGAL::Meccano_3::Meccano_result& result);
};
