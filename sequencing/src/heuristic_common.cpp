// Shared internals of the Section 5.2 heuristics (see heuristic_common.hpp):
// budget accounting, the admissible remaining-bound sum and the move order.
#include "heuristic_common.hpp"

#include <algorithm>

namespace crp::heur {

Budget::Budget(const Limits& lim) : lim_(lim), t0_(std::chrono::steady_clock::now()) {}

bool Budget::spend() {
  if (!reason_.empty()) return false;
  if (expanded_ >= lim_.max_expansions) {
    reason_ = "expansion-limit";
    return false;
  }
  if (lim_.time_limit_s < kInf) {
    const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
    if (el >= lim_.time_limit_s) {
      reason_ = "time-limit";
      return false;
    }
  }
  ++expanded_;
  return true;
}

ObjectBounds object_bounds(const Problem& p) {
  ObjectBounds b;
  const int n = p.num_objects();
  b.min_cost.assign(n, kInf);
  for (int k = 0; k < n; ++k) {
    for (const auto& ob : p.bounds(k)) b.min_cost[k] = std::min(b.min_cost[k], ob.cost);
    if (b.min_cost[k] < kInf) b.total += b.min_cost[k];
    else b.all_removable = false;
  }
  return b;
}

double remaining_bound(const ObjectBounds& b, const ObjectSet& removed) {
  double h = 0.0;
  const int n = static_cast<int>(b.min_cost.size());
  for (int k = 0; k < n; ++k)
    if (!removed.has(k)) h += b.min_cost[k];
  return h;
}

bool before(const Candidate& a, const Candidate& b) {
  if (a.step != b.step) return a.step < b.step;
  if (a.move.object != b.move.object) return a.move.object < b.move.object;
  return a.move.option < b.move.option;
}

void candidates(const Problem& p, const ObjectSet& removed, int exit,
                std::vector<Move>& scratch, std::vector<Candidate>& out) {
  scratch.clear();
  out.clear();
  p.available(removed, scratch);
  for (const auto& m : scratch) {
    if (m.object < 0 || m.object >= removed.size() || removed.has(m.object)) continue;
    out.push_back(Candidate{m, p.travel(exit, m.enter) + m.cost});
  }
  std::sort(out.begin(), out.end(), before);
}

double excess(const Candidate& c, const ObjectBounds& b) {
  return c.step - b.min_cost[c.move.object];
}

std::size_t least_excess(const std::vector<Candidate>& cand, const ObjectBounds& b) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < cand.size(); ++i)
    if (excess(cand[i], b) < excess(cand[best], b)) best = i;
  return best;
}

void sort_by_excess(std::vector<Candidate>& cand, const ObjectBounds& b) {
  std::stable_sort(cand.begin(), cand.end(), [&](const Candidate& x, const Candidate& y) {
    return excess(x, b) < excess(y, b);
  });
}

Step to_step(const Candidate& c) {
  return Step{c.move.object, c.move.option, c.move.enter, c.move.leave, c.step};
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

double param(const ParamValues& v, const std::string& name, double fallback) {
  auto it = v.find(name);
  return it == v.end() ? fallback : it->second;
}

}  // namespace crp::heur
