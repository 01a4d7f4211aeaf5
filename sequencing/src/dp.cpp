// The `dp` solver: exact forward dynamic programming over the reachable
// removal sets, the paper's Eq. (1) (Section 5.1) and, with several exits,
// Eq. (2) (Section 5.3). Layer k holds every removed set of size k reachable
// from the empty set, each with |E| best costs J(S, e), one per robot exit.
// Sets are kept in flat arenas (exact_common.hpp) without parent pointers:
// the plan is recovered by backtracking through the stored layers, which
// recomputes the same double expression and so matches exactly.
// Units (docs/solvers.md): expanded = (set, exit) states expanded,
// stored = (set, exit) states with a finite cost held at the end/peak.
#include "exact_common.hpp"
#include "solvers.hpp"

#include <algorithm>
#include <bit>
#include <cstring>
#include <stdexcept>

namespace crp {
namespace {

using exact::SetTable;

double cost_of(const std::uint64_t* payload, int e) { return std::bit_cast<double>(payload[e]); }
void set_cost(std::uint64_t* payload, int e, double c) { payload[e] = std::bit_cast<std::uint64_t>(c); }

// Recovers the steps reaching (set `key` of size k, exit e) with cost J by
// walking back through layers k-1, ..., 0.
std::vector<Step> backtrack(const Problem& p, const std::vector<SetTable>& layers, int words,
                            const std::uint64_t* key, int k, int e, double J) {
  const int n = p.num_objects();
  const int E = p.num_exits();
  std::vector<Step> rev;
  ObjectSet cur(n);
  std::memcpy(cur.data(), key, sizeof(std::uint64_t) * cur.words());
  std::vector<std::uint64_t> prev_key(words, 0);
  std::vector<Move> moves;
  while (k > 0) {
    bool found = false;
    for (int j = 0; j < n && !found; ++j) {
      if (!cur.has(j)) continue;
      ObjectSet prev = cur;
      prev.remove(j);
      std::fill(prev_key.begin(), prev_key.end(), 0);
      std::memcpy(prev_key.data(), prev.data(), sizeof(std::uint64_t) * prev.words());
      const std::int64_t id = layers[k - 1].find(prev_key.data());
      if (id < 0) continue;
      const std::uint64_t* pay = layers[k - 1].payload(static_cast<std::uint64_t>(id));
      moves.clear();
      p.available(prev, moves);
      for (const auto& m : moves) {
        if (m.object != j || m.leave != e) continue;
        for (int ep = 0; ep < E && !found; ++ep) {
          const double Jp = cost_of(pay, ep);
          if (Jp == kInf) continue;
          if (Jp + p.travel(ep, m.enter) + m.cost == J) {
            rev.push_back(Step{j, m.option, m.enter, m.leave, p.travel(ep, m.enter) + m.cost});
            cur = prev;
            e = ep;
            J = Jp;
            found = true;
          }
        }
        if (found) break;
      }
    }
    if (!found) throw std::logic_error("dp: backtracking found no predecessor (internal error)");
    --k;
  }
  std::reverse(rev.begin(), rev.end());
  return rev;
}

Result run_dp(const Problem& p, const ParamValues&, const RunOptions& opt) {
  Result r;
  const int n = p.num_objects();
  const int E = p.num_exits();
  const int W = std::max(1, (n + 63) / 64);
  exact::Budget budget(opt.limits);

  // Feasibility first: by monotonicity, greedy removal of anything available
  // reaches the full set iff some plan exists (paper Prop. 1).
  std::vector<Step> greedy;
  if (!exact::greedy_complete(p, ObjectSet(n), p.start(), greedy)) {
    r.status = Status::infeasible;
    r.lower_bound = kInf;
    return r;
  }
  if (n == 0) {
    r.status = Status::optimal;
    r.cost = r.lower_bound = 0.0;
    return r;
  }
  const exact::BoundModel bounds(p, true);

  std::vector<SetTable> layers;
  layers.reserve(n + 1);
  layers.emplace_back(W, E);
  std::vector<std::uint64_t> key(W, 0), next_key(W, 0);
  {
    bool ins = false;
    const auto id = layers[0].insert(key.data(), &ins);
    std::uint64_t* pay = layers[0].payload(id);
    for (int e = 0; e < E; ++e) set_cost(pay, e, kInf);
    set_cost(pay, p.start(), 0.0);
  }
  std::uint64_t stored = 1, done_bytes = layers[0].bytes(), peak = done_bytes;
  std::string stop;
  ObjectSet cur(n);
  std::vector<Move> moves;
  int k = 0;  // layers[k] is complete
  for (; k < n && stop.empty(); ++k) {
    SetTable next(W, E);
    const SetTable& layer = layers[k];
    for (std::uint64_t id = 0; id < layer.size() && stop.empty(); ++id) {
      const std::uint64_t* rec = layer.record(id);
      std::memcpy(cur.data(), rec, sizeof(std::uint64_t) * cur.words());
      const std::uint64_t* pay = rec + W;
      moves.clear();
      p.available(cur, moves);
      for (int e = 0; e < E; ++e) {
        const double J = cost_of(pay, e);
        if (J == kInf) continue;
        const std::uint64_t bytes = done_bytes + next.bytes();
        peak = std::max(peak, bytes);
        stop = budget.check(r.expanded, stored, bytes);
        if (!stop.empty()) break;
        ++r.expanded;
        for (const auto& m : moves) {
          std::memcpy(next_key.data(), rec, sizeof(std::uint64_t) * W);
          exact::set_bit(next_key.data(), m.object);
          bool ins = false;
          const auto nid = next.insert(next_key.data(), &ins);
          std::uint64_t* npay = next.payload(nid);
          if (ins)
            for (int x = 0; x < E; ++x) set_cost(npay, x, kInf);
          const double c = J + p.travel(e, m.enter) + m.cost;
          const double old = cost_of(npay, m.leave);
          if (c < old) {
            if (old == kInf) ++stored;
            set_cost(npay, m.leave, c);
          }
        }
      }
    }
    if (!stop.empty()) {
      peak = std::max(peak, done_bytes + next.bytes());
      break;  // layers[k] stays the last complete layer
    }
    next.shrink();
    peak = std::max(peak, done_bytes + next.bytes());
    layers.push_back(std::move(next));
    done_bytes += layers.back().bytes();
    if (layers.back().size() == 0) {  // cannot happen after a successful greedy run
      r.status = Status::infeasible;
      r.lower_bound = kInf;
      return r;
    }
  }
  r.stored = stored;
  r.peak_bytes = peak;
  r.stop_reason = stop;

  if (stop.empty()) {
    // layers[n] holds the full set; the optimum is its best exit.
    const SetTable& last = layers[n];
    const std::uint64_t* pay = last.payload(0);
    int best_e = -1;
    for (int e = 0; e < E; ++e)
      if (cost_of(pay, e) != kInf && (best_e < 0 || cost_of(pay, e) < cost_of(pay, best_e))) best_e = e;
    r.steps = backtrack(p, layers, W, last.record(0), n, best_e, cost_of(pay, best_e));
    r.cost = plan_cost(p, r.steps);
    r.lower_bound = r.cost;
    r.status = Status::optimal;
    return r;
  }

  // Stopped while expanding layer k: layer k is complete, so every plan
  // passes through one of its states and min (J + bound) is a lower bound.
  // The full bound (never below the simple one) is evaluated only where it
  // could still lower the minimum and, under a time limit, only while less
  // than 5% extra time has been used; elsewhere the simple bound stands in.
  const SetTable& layer = layers[k];
  const double limit = opt.limits.time_limit_s;
  double lb = kInf, best_f = kInf;
  std::int64_t best_id = -1;
  int best_e = -1;
  bool full = true;
  for (std::uint64_t id = 0; id < layer.size(); ++id) {
    if (full && limit != kInf && (id & 1023) == 0 && budget.elapsed() > 1.05 * limit) full = false;
    const std::uint64_t* pay = layer.payload(id);
    const double h0 = bounds.simple(layer.record(id));
    for (int e = 0; e < E; ++e) {
      const double J = cost_of(pay, e);
      if (J == kInf || J + h0 >= lb) continue;
      const double f = full ? J + bounds.lower_bound(layer.record(id), e) : J + h0;
      lb = std::min(lb, f);
      if (f < best_f) {
        best_f = f;
        best_id = static_cast<std::int64_t>(id);
        best_e = e;
      }
    }
  }
  r.steps = greedy;
  r.cost = plan_cost(p, greedy);
  if (best_id >= 0) {
    const auto id = static_cast<std::uint64_t>(best_id);
    std::vector<Step> steps =
        backtrack(p, layers, W, layer.record(id), k, best_e, cost_of(layer.payload(id), best_e));
    ObjectSet s(n);
    std::memcpy(s.data(), layer.record(id), sizeof(std::uint64_t) * s.words());
    if (exact::greedy_complete(p, s, best_e, steps)) {
      const double c = plan_cost(p, steps);
      if (c < r.cost) {
        r.cost = c;
        r.steps = std::move(steps);
      }
    }
  }
  r.lower_bound = std::min(lb, r.cost);
  r.status = r.lower_bound >= r.cost ? Status::optimal : Status::feasible;
  return r;
}

}  // namespace

SolverInfo dp_solver() {
  return SolverInfo{
      .name = "dp",
      .exact = true,
      .summary =
          "exact forward dynamic programming over reachable removal sets, paper Eq. (1)/(2); "
          "layers of (set, exit) costs in flat arenas, plan by backtracking",
      .run = run_dp,
  };
}

}  // namespace crp
