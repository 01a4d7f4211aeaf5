// Shared internals of the Section 5.2 heuristics (see heuristic_common.hpp).
#include "heuristic_common.hpp"

#include <algorithm>

namespace crp::heur {

double excess(const Candidate& c, const CheapestBound& b) { return c.step - b.min_cost[c.move.object]; }

std::size_t least_excess(const std::vector<Candidate>& cand, const CheapestBound& b) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < cand.size(); ++i)
    if (excess(cand[i], b) < excess(cand[best], b)) best = i;
  return best;
}

void sort_by_excess(std::vector<Candidate>& cand, const CheapestBound& b) {
  std::stable_sort(cand.begin(), cand.end(),
                   [&](const Candidate& x, const Candidate& y) { return excess(x, b) < excess(y, b); });
}

void set_plan(Result& r, std::vector<Step> steps) {
  r.status = Status::feasible;
  r.steps = std::move(steps);
  r.cost = 0.0;
  for (const auto& s : r.steps) r.cost += s.cost;
}

void set_infeasible(Result& r) {
  r.status = Status::infeasible;
  r.steps.clear();
  r.cost = kInf;
}

void set_unknown(Result& r, const std::string& reason) {
  r.status = Status::unknown;
  r.steps.clear();
  r.cost = kInf;
  r.stop_reason = reason;
}

void finish_with_rollout(const Problem& p, Result& r, std::vector<Step> prefix, const Budget& budget) {
  ObjectSet removed(p.num_objects());
  int exit = p.start();
  for (const Step& s : prefix) {
    removed.add(s.object);
    exit = s.leave;
  }
  const kit::RolloutEnd end = kit::greedy_rollout(p, removed, exit, prefix, nullptr, &budget);
  if (end == kit::RolloutEnd::complete) set_plan(r, std::move(prefix));
  else if (end == kit::RolloutEnd::dead_end) set_infeasible(r);
  else set_unknown(r, budget.reason());
  r.stop_reason = budget.reason();
}

bool open_result(Result& r, const CheapestBound& b) {
  r.lower_bound = b.total;
  if (b.all_removable) return true;
  set_infeasible(r);
  return false;
}

}  // namespace crp::heur
