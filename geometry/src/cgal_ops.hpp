// Internal: the few operations that need CGAL, behind plain types so that
// only cgal_ops.cpp includes CGAL (compile cost; see geometry/CMakeLists.txt).
// Used to validate scene polygons and to grow obstacles into configuration-
// space obstacles for the disc robot (paper Section 3.2, visibility graph).
#pragma once
#include <array>
#include <vector>

namespace crp::geo::cg {

// Plain coordinates, so this header does not depend on crp/geometry.hpp
// (editing that header must not recompile the CGAL translation unit).
using Pt = std::array<double, 2>;
using Pts = std::vector<Pt>;

// True when p (>= 3 vertices) is a simple polygon: no repeated vertex, no
// two edges meeting except consecutive ones at their shared vertex.
bool is_simple(const Pts& p);

// Outer boundary of p (+) Q, where Q is the regular `sides`-gon circumscribing
// the disc of radius r, rotated so that one of Q's edge normals matches the
// outward normal at angle `normal_angle` (rad). The result contains the set of
// points within distance r of p (conservative growth), CCW, no collinear vertices.
Pts grow(const Pts& p, double r, int sides, double normal_angle);

// The same for a segment a-b (a wall piece of the workspace boundary).
Pts grow_segment(Pt a, Pt b, double r, int sides);

// The parts of the simple polygon `room` that no polygon of `cover` (each
// simple) covers, each as its outer boundary followed by its holes (CCW
// outer, CW holes), rounded to double. Empty with `ok` false when CGAL
// rejects an input (a polygon that rounding made non-simple).
std::vector<std::vector<Pts>> uncovered_parts(const Pts& room, const std::vector<Pts>& cover, bool& ok);

}  // namespace crp::geo::cg
