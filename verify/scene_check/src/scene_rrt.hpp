// The checker's collision model and its second, independent base-motion
// planner (docs/replay-checker.md; the paper's own choice, Section 6: OMPL RRT*). Two robot
// models: a disc in R^2 and the rectangular footprint (the youBot) in SE(2).
// Edge checks are exact against the polygons (disc) or conservative-exact by
// swept convex hulls with bisection (rectangle), never OMPL's discrete
// stepping, which can step over thin obstacles. OMPL stays in scene_rrt.cpp.
#pragma once

#include "scene_model.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace crp::scene_check {

// What is in the way in one state of the replay: static obstacles, walls
// (boundary minus exits), and the shapes of every object not yet removed.
struct World {
  const SScene* scene = nullptr;
  std::vector<const gm::Poly*> obstacles;
  std::vector<std::string> names;  // parallel to obstacles: "object 'a'", "obstacles[0]"
  std::vector<std::array<double, 4>> boxes;  // parallel to obstacles: x0, y0, x1, y1 (a quick reject only)
  double eps = 0;  // 1e-9 x workspace diagonal
};
World make_world(const SScene& s, const std::vector<bool>& removed);

// Relative slack of the exact disc checks: distance >= r (1 - kSlack).
inline constexpr double kSlack = 1e-9;

bool in_room(const World& w, gm::P p);
// Distance from p to the nearest obstacle or wall (0 inside an obstacle).
double clearance(const World& w, gm::P p);
bool disc_ok(const World& w, gm::P p, double r);
// Exact: both ends in the room, no crossing of an exit opening (leaving the
// room), distance >= r (1 - kSlack) to every obstacle polygon and wall piece.
bool disc_segment_ok(const World& w, gm::P a, gm::P b, double r);
// Why a disc segment fails ("" when it is valid): names the first blocker.
std::string disc_segment_problem(const World& w, gm::P a, gm::P b, double r);

// Rectangle footprint (length along theta, width across) at pose (p, theta).
gm::Poly rect_at(gm::P p, double theta, double length, double width);
bool rect_ok(const World& w, gm::P p, double theta, double length, double width);
// Convex polygon containing every placement of the rectangle along the
// motion (p0, t0) -> (p1, t1) (linear in position, shortest turn in angle),
// valid for |turn| <= pi / 8: hull of K + p0 and K + p1, with K the hull of
// the corners at t0 and t1 and of each corner's tangent-intersection point.
gm::Poly swept_hull(gm::P p0, double t0, gm::P p1, double t1, double length, double width);
// Sound motion check: accept only when every piece of a bisection (depth at
// most max_depth) has a clear swept hull; otherwise reject.
bool rect_motion_ok(const World& w, gm::P p0, double t0, gm::P p1, double t1, double length, double width,
                    int max_depth = 10);

struct LegResult {
  bool found = false;
  double length = 0;               // planar path length
  std::vector<gm::P> path;         // positions (SE(2): the orientations are dropped)
  std::vector<double> angles;      // SE(2) only: orientation at each path vertex
  unsigned iterations = 0;         // RRT* iterations run (over every attempt)
  std::vector<unsigned> attempts;  // iterations of each attempt (empty: straight line, or no RRT* run)
  std::vector<std::uint32_t> seeds;  // the OMPL seed of each attempt
  bool exhausted = false;          // no path, and the last attempt used the whole budget
  std::string note;                // why nothing was found
};

// Seeds OMPL's generator of per-instance seeds and silences its logging.
// Every OMPL object is created after this inside each plan_* call, so a call
// after seed_ompl(s) repeats exactly (see docs/replay-checker.md).
void seed_ompl(std::uint32_t seed);

// RRT* (path-length objective) for the disc of radius r from `from` to `to`:
// one fresh tree, `iterations` counted planner iterations, then OMPL's path
// simplification (each shortcut goes through the exact motion check).
// `within` (finite): samples are drawn only in the room's part of the box
// around the ellipse of points x with |from x| + |x to| <= within, which
// holds every path no longer than `within` (docs/replay-checker.md).
LegResult plan_disc(const World& w, gm::P from, gm::P to, double r, unsigned iterations,
                    double within = std::numeric_limits<double>::infinity());
// RRT* in SE(2) for the rectangle; cost = planar length of the positions (the
// turn is free); start and goal orientations free (16 candidates each).
LegResult plan_rect(const World& w, gm::P from, gm::P to, double length, double width, unsigned iterations);

// The growing budget (docs/replay-checker.md, "Budget"): attempt k runs a
// fresh RRT* with min(start x 2^k, max) iterations and the seed
// attempt_seed(seed, k), until one finds a path or an attempt has used max.
struct Budget {
  unsigned start = 3000;
  unsigned max = 96000;
  std::uint32_t seed = 1;  // the leg's seed (attempt 0 uses it as it is)
};
std::uint32_t attempt_seed(std::uint32_t leg_seed, unsigned attempt);
// `plan` is plan_disc or plan_rect with everything but the iterations bound.
template <class Plan>
LegResult plan_growing(const Budget& b, Plan plan) {
  LegResult out;
  std::vector<unsigned> attempts;
  std::vector<std::uint32_t> seeds;
  unsigned used = 0;
  for (unsigned k = 0, n = std::min(b.start, b.max);; ++k, n = n > b.max / 2 ? b.max : 2 * n) {
    seeds.push_back(attempt_seed(b.seed, k));
    seed_ompl(seeds.back());
    out = plan(n);
    if (out.iterations == 0) return out;  // straight line, or the disc does not fit at an end: no RRT* ran
    attempts.push_back(n);
    used += n;
    if (out.found || n >= b.max) break;
  }
  out.iterations = used;
  out.attempts = std::move(attempts);
  out.seeds = std::move(seeds);
  out.exhausted = !out.found;
  if (out.exhausted)
    out.note = "RRT* found no path in " + std::to_string(out.attempts.size()) + " attempts (" + std::to_string(used) +
               " iterations, the last with " + std::to_string(out.attempts.back()) + " = the budget cap)";
  return out;
}

double polyline_length(const std::vector<gm::P>& p);

}  // namespace crp::scene_check
