// `lookahead`: the multi-step best-first search of paper Section 5.2. From the
// current state it searches every removal sequence of depth k (fewer when
// fewer objects remain), ranks each by its cost (plus, with estimate=1, the
// admissible remaining bound at its end), commits only the first move of the
// best one and searches again (a receding horizon). The search is depth-first
// with branch and bound, so it returns exactly the best depth-k sequence
// while skipping sequences that cannot beat it. With k >= n it is exact
// (docs/heuristics.md), but it never claims `optimal`.
#include "heuristic_common.hpp"
#include "solvers.hpp"

#include <algorithm>
#include <numeric>

namespace crp {
namespace {

struct Horizon {
  const Problem& p;
  const heur::CheapestBound& b;
  heur::Budget& budget;
  bool use_estimate = false;
  int depth = 1;
  std::vector<int> by_cost;  // objects by increasing cheapest bound
  ObjectSet set;             // removed set at the current node
  std::vector<std::vector<heur::Candidate>> level;
  std::vector<Move> scratch;
  double h_now = 0.0;        // remaining bound at the current node
  double best = kInf;
  int best_first = -1;
  int first = -1;
  std::size_t peak_candidates = 0;
  enum class Out { ok, stopped, dead_end } out = Out::ok;

  Horizon(const Problem& p_, const heur::CheapestBound& b_, heur::Budget& bud)
      : p(p_), b(b_), budget(bud), set(p_.num_objects()) {
    by_cost.resize(p.num_objects());
    std::iota(by_cost.begin(), by_cost.end(), 0);
    std::stable_sort(by_cost.begin(), by_cost.end(),
                     [&](int x, int y) { return b.min_cost[x] < b.min_cost[y]; });
  }

  // Lower bound on the cost of `steps` more removals from `set`: they remove
  // distinct objects, each costing at least its cheapest bound.
  double cheapest_rest(int steps) const {
    double s = 0.0;
    for (int k : by_cost) {
      if (steps == 0) break;
      if (set.has(k)) continue;
      s += b.min_cost[k];
      --steps;
    }
    return s;
  }

  // Candidates held on the levels above depth d, and their bytes.
  std::size_t held_above(int d) const {
    std::size_t held = 0;
    for (int i = 0; i < d; ++i) held += level[i].size();
    return held;
  }
  std::uint64_t bytes_of(std::size_t held) const {
    return held * sizeof(heur::Candidate) + static_cast<std::uint64_t>(p.num_objects()) * sizeof(Step);
  }

  void dfs(int d, int exit, double g) {
    const std::size_t above = held_above(d);
    if (!budget.spend(above, bytes_of(above))) {
      out = Out::stopped;
      return;
    }
    auto& cand = level[d];
    kit::candidates(p, set, exit, scratch, cand);
    peak_candidates = std::max(peak_candidates, above + cand.size());
    if (cand.empty()) {  // objects remain (d < depth) and nothing is available
      out = Out::dead_end;
      return;
    }
    for (std::size_t i = 0; i < cand.size(); ++i) {
      const heur::Candidate c = cand[i];
      if (d == 0) first = static_cast<int>(i);
      const double g2 = g + c.step;
      const double h2 = h_now - b.min_cost[c.move.object];
      set.add(c.move.object);
      const bool leaf = d + 1 == depth;
      // Every completion of this prefix is worth at least `lb`; at a leaf, lb
      // is the sequence's value.
      const double lb = use_estimate ? g2 + h2 : g2 + (leaf ? 0.0 : cheapest_rest(depth - d - 1));
      if (lb < best) {
        if (leaf) {
          best = lb;
          best_first = first;
        } else {
          const double saved = h_now;
          h_now = h2;
          dfs(d + 1, c.move.leave, g2);
          h_now = saved;
        }
      }
      set.remove(c.move.object);
      if (out != Out::ok) return;
    }
  }
};

Result run_lookahead(const Problem& p, const kit::LookaheadConfig& cfg, const RunOptions& opt) {
  Result r;
  const auto bounds = kit::cheapest_bound(p);
  if (!heur::open_result(r, bounds)) return r;
  const int n = p.num_objects();
  const int k = cfg.k;
  heur::Budget budget(opt.limits);
  Horizon hz(p, bounds, budget);
  hz.use_estimate = cfg.estimate;
  hz.level.resize(std::max(1, k));
  hz.h_now = bounds.total;
  int exit = p.start();
  std::vector<Step> steps;
  steps.reserve(n);
  for (int done = 0; done < n; ++done) {
    hz.depth = std::min(k, n - done);
    budget.reserve_steps(static_cast<std::uint64_t>(n - done));  // the fallback completes `steps`
    hz.best = kInf;
    hz.best_first = -1;
    hz.dfs(0, exit, 0.0);
    if (hz.out != Horizon::Out::ok) {
      r.expanded = budget.expanded();
      if (hz.out == Horizon::Out::dead_end) heur::set_infeasible(r);
      else heur::finish_with_rollout(p, r, std::move(steps), budget);
      return r;
    }
    const heur::Candidate c = hz.level[0][hz.best_first];
    steps.push_back(kit::to_step(c));
    hz.set.add(c.move.object);
    hz.h_now -= bounds.min_cost[c.move.object];
    exit = c.move.leave;
  }
  r.expanded = budget.expanded();
  r.stored = hz.peak_candidates;
  r.peak_bytes = hz.bytes_of(hz.peak_candidates);
  heur::set_plan(r, std::move(steps));
  return r;
}

}  // namespace

SolverInfo lookahead_solver() {
  return kit::make_solver<kit::LookaheadConfig>(
      "lookahead", false,
      "multi-step best-first (paper Sec. 5.2): search all k-step sequences, commit the first "
      "move of the best, repeat",
      kit::lookahead_params(), run_lookahead);
}

}  // namespace crp
