// The deterministic move order and the one greedy rollout (paper Section
// 5.2's one-step best-first removal). `greedy` is this rollout from the start;
// dp and astar use it for their first incumbent and to complete stopped
// states; the heuristics rank candidates by the same order. By monotonicity a
// rollout that gets stuck proves that no plan exists from where it started
// (paper Prop. 1; docs/heuristics.md). Not a public header.
#pragma once

#include "budget.hpp"

#include <crp/problem.hpp>

#include <vector>

namespace crp::kit {

// A move together with its full step cost travel*(exit, enter) + cost.
struct Candidate {
  Move move;
  double step = 0.0;
};

// The order every solver breaks ties by: smaller step cost first, then
// smaller object index, then smaller option index.
bool before(const Candidate& a, const Candidate& b);

// Fills `out` with the moves available at (removed, exit), ignoring any that
// would remove an already-removed object, sorted by `before`.
void candidates(const Problem& p, const ObjectSet& removed, int exit, std::vector<Move>& scratch,
                std::vector<Candidate>& out);

Step to_step(const Candidate& c);

enum class RolloutEnd { complete, dead_end, stopped };

// Bytes a rollout holds for an n-object problem: its steps and one set.
std::uint64_t rollout_bytes(int n);

// Greedy rollout from (removed, exit): repeatedly takes the first available
// move in `before` order, appending its step to `steps`, until every object
// is gone (complete) or nothing is available (dead_end). With a budget, each
// step first spends one expansion holding one state of rollout_bytes(n)
// bytes; a refused spend ends the rollout (stopped). With a deadline, a
// completion outside any budget, each step first checks that the
// deadline's completion allowance (Budget::may_complete) has not passed.
RolloutEnd greedy_rollout(const Problem& p, ObjectSet removed, int exit, std::vector<Step>& steps,
                          Budget* budget = nullptr, const Budget* deadline = nullptr);

// The cost of a plan greedy_rollout made from the start: its step costs
// summed in order, the same additions plan_cost() repeats through the oracle
// (which, on a scene, would query every state again).
double steps_cost(const std::vector<Step>& steps);

// The answer of an exact solver whose first rollout did not finish within
// the completion allowance (an oracle too slow for the time limit): status
// unknown, no plan, lower bound 0, stop_reason time-limit.
Result no_plan_in_time(int n);

}  // namespace crp::kit
