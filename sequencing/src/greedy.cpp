// `greedy`: the basic best-first removal of paper Section 5.2. At each step
// it removes the available object whose next step is cheapest,
// travel*(robot exit, enter) + c, until everything is gone. It is fast
// (n expansions) and can be far from optimal (instances/data/greedy-trap.json,
// after the paper's Fig. 8; docs/heuristics.md).
#include "heuristic_common.hpp"
#include "solvers.hpp"

namespace crp {
namespace {

Result run_greedy(const Problem& p, const ParamValues&, const RunOptions& opt) {
  Result r;
  const auto bounds = heur::object_bounds(p);
  r.lower_bound = bounds.total;
  if (!bounds.all_removable) {
    heur::set_infeasible(r);
    return r;
  }
  const int n = p.num_objects();
  heur::Budget budget(opt.limits);
  ObjectSet removed(n);
  int exit = p.start();
  std::vector<Move> scratch;
  std::vector<heur::Candidate> cand;
  std::vector<Step> steps;
  steps.reserve(n);
  for (int done = 0; done < n; ++done) {
    if (!budget.spend()) {
      r.expanded = budget.expanded();
      heur::set_unknown(r, budget.reason());
      return r;
    }
    heur::candidates(p, removed, exit, scratch, cand);
    if (cand.empty()) {  // dead end: no plan exists (Prop. 1)
      r.expanded = budget.expanded();
      heur::set_infeasible(r);
      return r;
    }
    const auto& best = cand.front();  // `candidates` sorts by the tie-break order
    steps.push_back(heur::to_step(best));
    removed.add(best.move.object);
    exit = best.move.leave;
  }
  r.expanded = budget.expanded();
  r.stored = 1;
  r.peak_bytes = static_cast<std::uint64_t>(n) * sizeof(Step) + removed.words() * 8u;
  heur::set_plan(r, std::move(steps));
  return r;
}

}  // namespace

SolverInfo greedy_solver() {
  return SolverInfo{
      .name = "greedy",
      .exact = false,
      .summary =
          "one-step best-first (paper Sec. 5.2): always remove the cheapest available object next; "
          "ties by object index, then option index",
      .params = {},
      .run = run_greedy,
  };
}

}  // namespace crp
