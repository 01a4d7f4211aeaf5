// Internal helpers shared by the heuristic solvers of paper Section 5.2
// (greedy.cpp, lookahead.cpp, beam.cpp, mcts.cpp): the counted budget, the
// admissible "each remaining object costs its cheapest bound" sum, the
// deterministic move order, and the dead-end rule (paper Prop. 1). Not part
// of the public interface; see docs/heuristics.md.
#pragma once
#include <crp/solver.hpp>

#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

namespace crp::heur {

// Counts expansions (one expansion = one call to Problem::available) against
// Limits::max_expansions and checks the wall clock against time_limit_s.
// Tests use only the count; the clock is for users.
class Budget {
 public:
  explicit Budget(const Limits& lim);
  // Records one expansion if the budget allows it. Returns false, and sets
  // reason(), when the expansion count or the time limit is exhausted.
  bool spend();
  std::uint64_t expanded() const { return expanded_; }
  const std::string& reason() const { return reason_; }

 private:
  Limits lim_;
  std::chrono::steady_clock::time_point t0_;
  std::uint64_t expanded_ = 0;
  std::string reason_;
};

// Cheapest bound cost per object (Problem::bounds), and their sum. An object
// with no bound can never be removed, so the instance is infeasible.
struct ObjectBounds {
  std::vector<double> min_cost;  // kInf for an object without bounds
  double total = 0.0;            // sum over objects with bounds (finite)
  bool all_removable = true;
};
ObjectBounds object_bounds(const Problem& p);

// Admissible cost-to-go at `removed`: sum of min_cost over the objects not yet
// removed. Valid because every object still to go costs at least its cheapest
// bound, whatever is removed first (monotonicity, crp-abstract semantics).
double remaining_bound(const ObjectBounds& b, const ObjectSet& removed);

// A move together with its full step cost travel*(exit, enter) + cost.
struct Candidate {
  Move move;
  double step = 0.0;
};

// The deterministic order every heuristic uses: smaller step cost first, then
// smaller object index, then smaller option index.
bool before(const Candidate& a, const Candidate& b);

// Appends the moves available at (removed, exit), ignoring any that would
// remove an already-removed object, sorted by `before`.
void candidates(const Problem& p, const ObjectSet& removed, int exit,
                std::vector<Move>& scratch, std::vector<Candidate>& out);

// The remaining-bound ("least excess") preference: the move whose step cost
// exceeds its object's cheapest bound the least, i.e. the smallest
// step + remaining bound afterwards. Ties go to the earlier candidate.
double excess(const Candidate& c, const ObjectBounds& b);
std::size_t least_excess(const std::vector<Candidate>& cand, const ObjectBounds& b);
// Stable reorder of sorted candidates by excess (ties keep the `before` order).
void sort_by_excess(std::vector<Candidate>& cand, const ObjectBounds& b);

Step to_step(const Candidate& c);

// Finishes a result whose plan is complete: status feasible, cost = sum of
// step costs (never `optimal`: these are heuristics).
void set_plan(Result& r, std::vector<Step> steps);

// A dead end: objects remain but nothing is available. By monotonicity this
// proves that no plan exists (paper Prop. 1; docs/heuristics.md).
void set_infeasible(Result& r);

// Stopped by a limit before a complete plan: status unknown, no steps.
void set_unknown(Result& r, const std::string& reason);

// Reads a declared parameter (the registry fills in every default).
double param(const ParamValues& v, const std::string& name, double fallback);

}  // namespace crp::heur
