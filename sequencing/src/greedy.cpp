// `greedy`: the basic best-first removal of paper Section 5.2. At each step
// it removes the available object whose next step is cheapest,
// travel*(robot exit, enter) + c, until everything is gone: the shared
// greedy rollout (rollout.hpp) from the start, one expansion per step. It is
// fast (n expansions) and can be far from optimal
// (instances/data/greedy-trap.json, after the paper's Fig. 8;
// docs/heuristics.md).
#include "heuristic_common.hpp"
#include "solvers.hpp"

namespace crp {
namespace {

Result run_greedy(const Problem& p, const kit::GreedyConfig&, const RunOptions& opt) {
  Result r;
  if (!heur::open_result(r, kit::cheapest_bound(p))) return r;
  const int n = p.num_objects();
  heur::Budget budget(opt.limits);
  std::vector<Step> steps;
  steps.reserve(n);
  const kit::RolloutEnd end = kit::greedy_rollout(p, ObjectSet(n), p.start(), steps, &budget);
  r.expanded = budget.expanded();
  if (end == kit::RolloutEnd::stopped) {
    heur::finish_with_rollout(p, r, std::move(steps), budget);
  } else if (end == kit::RolloutEnd::dead_end) {  // no plan exists (Prop. 1)
    heur::set_infeasible(r);
  } else {
    r.stored = 1;
    r.peak_bytes = kit::rollout_bytes(n);
    heur::set_plan(r, std::move(steps));
  }
  return r;
}

}  // namespace

SolverInfo greedy_solver() {
  return kit::make_solver<kit::GreedyConfig>(
      "greedy", false,
      "one-step best-first (paper Sec. 5.2): always remove the cheapest available object next; "
      "ties by object index, then option index",
      kit::greedy_params(), run_greedy);
}

}  // namespace crp
