// Internal helpers of the Section 5.2 heuristics (greedy.cpp, lookahead.cpp,
// beam.cpp, mcts.cpp) on top of the solver kit (budget.hpp, bound.hpp,
// rollout.hpp, configs.hpp): the least-excess preference and the ways a
// heuristic's Result ends. Not part of the public interface; see
// docs/heuristics.md.
#pragma once

#include "bound.hpp"
#include "budget.hpp"
#include "configs.hpp"
#include "rollout.hpp"

#include <crp/solver.hpp>

#include <string>
#include <vector>

namespace crp::heur {

using kit::Budget;
using kit::Candidate;
using kit::CheapestBound;

// The remaining-bound ("least excess") preference: the move whose step cost
// exceeds its object's cheapest bound the least, i.e. the smallest
// step + remaining bound afterwards. Ties go to the earlier candidate.
double excess(const Candidate& c, const CheapestBound& b);
std::size_t least_excess(const std::vector<Candidate>& cand, const CheapestBound& b);
// Stable reorder of sorted candidates by excess (ties keep the `before` order).
void sort_by_excess(std::vector<Candidate>& cand, const CheapestBound& b);

// Finishes a result whose plan is complete: status feasible, cost = sum of
// step costs (never `optimal`: these are heuristics).
void set_plan(Result& r, std::vector<Step> steps);

// A dead end: objects remain but nothing is available. By monotonicity this
// proves that no plan exists (paper Prop. 1; docs/heuristics.md).
void set_infeasible(Result& r);

// Stopped by a limit before a complete plan: status unknown, no steps.
void set_unknown(Result& r, const std::string& reason);

// Stopped by a limit: the plan so far (`prefix`, steps from the start) is
// completed by the shared greedy rollout outside the budget (at most n more
// steps, no search), so that a limit still returns a plan (docs/solvers.md,
// "Limits and what they return"): status feasible with `reason` as the
// stop_reason, or infeasible when the rollout meets a dead end (Prop. 1).
// The rollout runs within the budget's completion allowance; past it the
// status is unknown (no plan), with the budget's reason.
void finish_with_rollout(const Problem& p, Result& r, std::vector<Step> prefix, const Budget& budget);

// The common opening: the sum-of-cheapest bound as the proven lower bound,
// and infeasible at once when some object can never be removed. Returns
// false when `r` is already final.
bool open_result(Result& r, const CheapestBound& b);

}  // namespace crp::heur
