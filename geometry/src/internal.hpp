// Internal declarations shared by the geometry translation units (not part
// of the public header): grasp sampling (paper Section 3.2, "Grasp planning").
#pragma once
#include <crp/geometry.hpp>

namespace crp::geo::detail {

// Antipodal 2-finger grasps on the top face of `shape` (CCW): for each edge,
// `positions` contacts spread along it, each paired with the first boundary
// point straight across (inward normal); kept when the opposite normal is
// within `tolerance_deg` of antiparallel and the span fits the opening.
// Duplicates (the same pair found from both sides) are removed.
std::vector<Grasp> sample_grasps(const Polygon& shape, const Gripper& g, int positions, double tolerance_deg,
                                 double eps);

}  // namespace crp::geo::detail
