// The scene replay checker behind `crp check scene.json plan.json`
// (docs/replay-checker.md; paper Section 3.2 cost model). It replays a crp-plan of a
// crp-scene step by step from the file texts alone: object order, exit
// travel, grasp feasibility, collision-free claimed paths (exact disc test),
// claimed costs = polyline lengths; then it re-plans every leg with two
// planners of its own: an exact shortest path of the disc (scene_exact.cpp)
// and OMPL RRT*, and reports the cost differences.
// It shares no code with geometry/ or sequencing/ (no CGAL, no visibility
// graph). Plain types only; OMPL stays inside verify/scene_check/src.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace crp::scene_check {

// Exact geometry alone decides valid or invalid; a step is confirmed when
// the exact planner or RRT* confirms its cost, and where neither does (a
// search out of budget, or switched off; RRT* without a path or outside
// --tolerance, without an exact witness) the verdict is unconfirmed
// (docs/replay-checker.md, "Verdicts"; exit code kExitUnconfirmed).
enum class Verdict { valid, invalid, unconfirmed };
const char* verdict_name(Verdict v);  // "valid" | "invalid" | "unconfirmed"

struct Options {
  double tolerance = 0.05;          // unconfirmed when RRT* and the claim differ by more than this (relative)
  unsigned rrt_iterations = 3000;   // counted RRT* iterations of a leg's first attempt
  unsigned rrt_max_iterations = 0;  // budget cap of one attempt (doubling from rrt_iterations); 0: 32 x rrt_iterations
  std::uint32_t seed = 1;           // OMPL seed (>= 1), stored in the report
  bool footprint = false;           // also plan the rectangular robot.footprint in SE(2)
  bool replan = true;               // false: no RRT* (the replay and, with `exact`, the exact planner only)
  bool exact = true;                // the checker's exact shortest-path planner confirms legs too (docs/replay-checker.md)
  std::uint64_t exact_max_expansions = 1000000;  // counted budget of one exact search
  unsigned max_iterations() const { return rrt_max_iterations ? rrt_max_iterations : 32 * rrt_iterations; }
};

// RRT* attempts of one leg (the growing budget, docs/replay-checker.md "Budget").
struct LegRun {
  unsigned iterations = 0;              // over every attempt; 0: straight line, RRT* not run
  std::vector<unsigned> attempts;       // iterations of each attempt (doubling)
  std::vector<std::uint32_t> seeds;     // OMPL seed of each attempt (derived from --seed, step, leg)
  bool exhausted = false;               // no path, and an attempt used the whole cap
};

struct StepRow {
  int index = 0;
  std::string object;
  std::string enter, leave;
  double claimed_cost = 0;     // the step's cost as written (travel included)
  double travel = 0;           // recomputed exit travel before the step
  double claimed_paths = 0;    // claimed cost minus travel: the paths' share
  double replay_length = 0;    // length(path_in) + length(path_out)
  double rrt_in = 0, rrt_out = 0, rrt_cost = -1;  // RRT* (disc of radius rrt_radius) legs; -1 when not run
  double diff = 0, rel_diff = 0;                  // rrt_cost - replay_length, and / replay_length
  double rrt_radius = 0;       // radius RRT* used: r (1 - kRrtSlack), or less, see radius_reduced
  bool radius_reduced = false; // an endpoint is closer than that to an obstacle (cannot happen after a passed replay)
  double rect_cost = -1, rect_rel_diff = 0;       // SE(2) rectangle (--footprint); -1 when not run
  unsigned rrt_iterations = 0; // both legs, every attempt
  LegRun rrt_leg_in, rrt_leg_out;
  bool rrt_budget_exhausted = false;  // a leg found no path within the whole budget
  std::vector<std::array<double, 2>> rrt_path_in, rrt_path_out;  // the RRT* polylines (disc)
  double exact_in = -1, exact_out = -1;  // exact shortest legs for the disc r; -1 when not run or not found
  double exact_lower = 0;      // a lower bound on both legs of every disc path (= exact_in + exact_out when found)
  std::uint64_t exact_expansions = 0;  // exact searches' expansions (both legs, r and r')
  std::string confirmed_by;    // "exact", "rrt", "both", "none"; "" when neither cross-check ran or the step failed
  std::string status = "ok";   // ok (valid, confirmed) | unconfirmed (RRT* disagrees) | FAIL (invalid)
  std::string message;         // why (first problem found in this step)
};

struct Report {
  bool readable = true;        // false: malformed scene or plan (exit 3)
  Verdict verdict = Verdict::invalid;
  bool ok = false;             // verdict == valid: every exact check passed and RRT* confirmed every step
  std::string message;         // the verdict's reason: first failure (invalid), first unconfirmed reason
                               // (unconfirmed), or why it is unreadable
  std::string unconfirmed_message;  // first unconfirmed reason, also when the verdict is invalid ("" if none)
  int unconfirmed_steps = 0;   // steps with status unconfirmed
  std::string status;          // the plan's status (optimal, feasible, infeasible, unknown)
  std::vector<StepRow> steps;
  double claimed_total = 0;    // the plan's "cost"
  double replay_total = 0;     // sum of travel + replayed path lengths
  double rrt_total = 0;        // sum of travel + RRT* costs (over steps where RRT* ran)
  double radius = 0;           // r: the disc the pipeline plans for
  double rrt_radius = 0;       // the disc RRT* plans for: r (1 - kRrtSlack)
  double witness_radius = 0;   // r' = r / cos(pi / disc_sides): a shorter RRT* path this clear disproves the claim
  double max_rel_diff = 0;     // largest (rrt - claimed) / claimed over steps
  std::string base_model;      // the scene's planner.base_model: "discrete" or "continuous" ("" if not read)
  std::vector<double> base_angles;  // discrete: planner.base_angles (degrees); empty for continuous
  std::uint32_t seed = 0;      // the OMPL seed used
  Options options;
  double time_s = 0;           // wall time of the whole check (reported, never asserted)
};

// RRT*'s radius is r (1 - kRrtSlack): every configuration the exact replay
// accepts is free for RRT* too (docs/replay-checker.md, "Radius for RRT*").
inline constexpr double kRrtSlack = 1e-6;

// Both arguments are JSON texts. Never throws for bad input: readable=false.
Report check(const std::string& scene_json, const std::string& plan_json, const Options& opt = {});
Report check_files(const std::string& scene_path, const std::string& plan_path, const Options& opt = {});

// The report as JSON text (every per-step row, the seed, the options).
std::string report_json(const Report& r);
// A printed per-step table and a summary line.
std::string report_table(const Report& r);

}  // namespace crp::scene_check
