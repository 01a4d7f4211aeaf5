// The scene replay checker behind `crp check scene.json plan.json`
// (docs/replay-checker.md; paper Section 3.2 cost model). It replays a crp-plan of a
// crp-scene step by step from the file texts alone: object order, exit
// travel, grasp feasibility, collision-free claimed paths (exact disc test),
// claimed costs = polyline lengths; then it re-plans every leg with a second,
// independent planner (OMPL RRT*) and reports the cost differences.
// It shares no code with geometry/ or sequencing/ (no CGAL, no visibility
// graph). Plain types only; OMPL stays inside verify/scene_check/src.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace crp::scene_check {

struct Options {
  double tolerance = 0.05;          // FAIL when RRT* is longer than the claim by more than this (relative)
  unsigned rrt_iterations = 3000;   // counted RRT* iterations per leg
  std::uint32_t seed = 1;           // OMPL seed (>= 1), stored in the report
  bool footprint = false;           // also plan the rectangular robot.footprint in SE(2)
  bool replan = true;               // false: replay and geometric checks only, no RRT*
};

struct StepRow {
  int index = 0;
  std::string object;
  std::string enter, leave;
  double claimed_cost = 0;     // the step's cost as written (travel included)
  double travel = 0;           // recomputed exit travel before the step
  double claimed_paths = 0;    // claimed cost minus travel: the paths' share
  double replay_length = 0;    // length(path_in) + length(path_out)
  double rrt_in = 0, rrt_out = 0, rrt_cost = -1;  // RRT* (disc of radius r') legs; -1 when not run
  double diff = 0, rel_diff = 0;                  // rrt_cost - replay_length, and / replay_length
  double rrt_radius = 0;       // radius RRT* used (r', or less, see radius_reduced)
  bool radius_reduced = false; // an endpoint is closer than r' to an obstacle: RRT* ran with its clearance
  double rect_cost = -1, rect_rel_diff = 0;       // SE(2) rectangle (--footprint); -1 when not run
  unsigned rrt_iterations = 0;
  std::vector<std::array<double, 2>> rrt_path_in, rrt_path_out;  // the RRT* polylines (disc)
  std::string status = "ok";   // ok | warn | FAIL
  std::string message;         // why (first problem found in this step)
};

struct Report {
  bool readable = true;        // false: malformed scene or plan (exit 3)
  bool ok = false;             // every check passed
  std::string message;         // first failure, or the reason it is unreadable
  std::vector<StepRow> steps;
  double claimed_total = 0;    // the plan's "cost"
  double replay_total = 0;     // sum of travel + replayed path lengths
  double rrt_total = 0;        // sum of travel + RRT* costs (over steps where RRT* ran)
  double radius = 0;           // r: the disc the pipeline plans for
  double rrt_radius = 0;       // r' = r / cos(pi / disc_sides)
  double max_rel_diff = 0;     // largest (rrt - claimed) / claimed over steps
  std::uint32_t seed = 0;      // the OMPL seed used
  Options options;
  double time_s = 0;           // wall time of the whole check (reported, never asserted)
};

// Both arguments are JSON texts. Never throws for bad input: readable=false.
Report check(const std::string& scene_json, const std::string& plan_json, const Options& opt = {});
Report check_files(const std::string& scene_path, const std::string& plan_path, const Options& opt = {});

// The report as JSON text (every per-step row, the seed, the options).
std::string report_json(const Report& r);
// A printed per-step table and a summary line.
std::string report_table(const Report& r);

}  // namespace crp::scene_check
