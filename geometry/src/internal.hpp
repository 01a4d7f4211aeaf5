// Internal declarations shared by the geometry translation units (not part
// of the public header): grasp planning (paper Section 3.2, "Grasp planning")
// and the exact structure behind the grasp windows (docs/scene.md, "Exact
// grasp windows").
#pragma once
#include <crp/geometry.hpp>

#include <optional>
#include <vector>

namespace crp::geo::detail {

// The grasp whose first contact lies at distance u along edge i of `shape`
// (CCW, from vertex i), paired with the first boundary point straight across
// (inward normal); none when that point is a corner, the opposite normal is
// not within `tolerance_deg` of antiparallel or the span exceeds the opening.
// `partner` (if given) receives the opposite contact's edge.
std::optional<Grasp> grasp_at(const Polygon& shape, const Gripper& g, std::size_t i, double u, double tolerance_deg,
                              double eps, std::size_t* partner);

// Antipodal 2-finger grasps on the top face of `shape` (CCW): for each edge,
// `positions` contacts spread along it (grasp_at at len * j / (positions + 1)).
// Duplicates (the same pair found from both sides) are removed.
std::vector<Grasp> sample_grasps(const Polygon& shape, const Gripper& g, int positions, double tolerance_deg,
                                 double eps);

// A maximal open stretch (u0, u1) of edge `edge` on which grasp_at succeeds
// with one partner edge. Along it, everything of the grasp moves by
// translation, linearly in u: the first contact and finger by `t` (the edge's
// unit direction) per unit of u, the second contact and finger by `v2`, the
// grasp centre (and so every base pose) by (t + v2) / 2.
struct PairSpan {
  std::size_t edge = 0, partner = 0;
  double u0 = 0.0, u1 = 0.0;
  double ref = 0.0;  // a parameter inside (u0, u1) where grasp_at is known to succeed
  Point t, v2;
};
// Every such stretch of every edge (a pair of antipodal edges is found from
// both of its edges). Between the breakpoints used (vertex projections, the
// opening limit) the partner and the grasp's validity are constant.
std::vector<PairSpan> pair_spans(const Polygon& shape, const Gripper& g, double tolerance_deg, double eps);

// Appends every tau in (lo, hi) at which polygon F translated by tau * v has
// a vertex on an edge of Q or Q a vertex on an edge of F (F may be a single
// point). Interior overlap of F + tau * v and Q, and containment of one in
// the other, can change only at these parameters.
void translation_events(const Polygon& F, Point v, const Polygon& Q, double lo, double hi, std::vector<double>& out);

}  // namespace crp::geo::detail
