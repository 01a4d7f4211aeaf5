// The replay checker's own exact shortest path of a disc among polygons
// (docs/replay-checker.md, "The exact planner"; paper Section 3.2, whose
// cost is the shortest collision-free base path). A shortest path of a disc
// of radius rho is made of straight segments tangent to the circles of
// radius rho around convex obstacle corners, and arcs of those circles. This
// file builds that tangent graph lazily and runs A* on it (Euclidean
// heuristic), validating an edge only when it is popped, with the checker's
// own exact disc tests (scene_rrt.hpp). It shares no code with geometry/,
// whose visibility graph runs on grown polygons instead of circles.
#pragma once

#include "scene_rrt.hpp"

#include <cstdint>
#include <vector>

namespace crp::scene_check {

// A convex corner of what is in the way: a vertex of an obstacle polygon
// where the polygon turns left (counter-clockwise outline), a reflex corner
// of the room between two wall pieces, or the free tip of a wall piece at an
// exit. e[0..ne) are the unit directions from v along its edges: a tangent
// point v + rho n lies on the grown obstacle's arc only if dot(n, e) <= 0
// for each of them (its normal cone); outside it, the point is closer than
// rho to that edge.
struct Corner {
  gm::P v;
  gm::P e[2];
  int ne = 0;
};
std::vector<Corner> convex_corners(const World& w);

struct ExactLeg {
  bool found = false;          // a path of length <= bound exists (and `length` is the shortest);
                               // also when the straight segment is free, whatever its length
  double length = -1;          // the shortest path's length, when found
  double lower_bound = 0;      // no path of the disc is shorter: length, or what the search proved
  bool exhausted = false;      // the expansion budget ran out before the search ended
  std::uint64_t expansions = 0;   // nodes expanded (counted budget)
  std::uint64_t validations = 0;  // segment and arc tests run
  std::vector<gm::P> path;     // with want_path: the path as a polyline, arcs replaced by
                               // circumscribed polygons (never closer to a corner than rho)
};

// Shortest path of the disc of radius rho from `from` to `to` among the
// obstacles and walls of w (the exit openings are not crossed), among the
// paths no longer than `bound`: every tangent point considered lies in the
// ellipse |from x| + |x to| <= bound. Not found means no path is shorter
// than or equal to bound (lower_bound = bound). Budget: max_expansions.
ExactLeg exact_shortest(const World& w, const std::vector<Corner>& corners, gm::P from, gm::P to, double rho,
                        double bound, std::uint64_t max_expansions, bool want_path = false);

// Distance from the circular arc {c + rho rot(n0, s t): t in [0, sweep]}
// (n0 a unit vector, s = +1 counter-clockwise, -1 clockwise) to segment ab.
double dist_arc_segment(gm::P c, double rho, gm::P n0, double sweep, int s, gm::P a, gm::P b);

}  // namespace crp::scene_check
