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
#include <optional>
#include <stdexcept>

namespace crp {
namespace {

using exact::SetTable;

double cost_of(const std::uint64_t* payload, int e) { return std::bit_cast<double>(payload[e]); }
void set_cost(std::uint64_t* payload, int e, double c) { payload[e] = std::bit_cast<std::uint64_t>(c); }

// Recovers the steps reaching (set `key` of size k, exit e) with cost J by
// walking back through layers k-1, ..., 0.
std::vector<Step> backtrack(const Problem& p, const std::vector<SetTable>& layers, ObjectSet cur, int k, int e,
                            double J) {
  const int n = p.num_objects();
  const int E = p.num_exits();
  std::vector<Step> rev;
  std::vector<Move> moves;
  while (k > 0) {
    bool found = false;
    for (int j = 0; j < n && !found; ++j) {
      if (!cur.has(j)) continue;
      ObjectSet prev = cur;
      prev.remove(j);
      const std::int64_t id = layers[k - 1].find(prev);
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

// The layered dynamic program of one run.
class Dp {
 public:
  Dp(const Problem& p, const Limits& lim)
      : p_(p), n_(p.num_objects()), E_(p.num_exits()), budget_(lim, 256), cur_(n_), next_(n_) {}
  Result run();

 private:
  void open_root();
  bool expand_layer(int k, SetTable& next);
  void expand_set(const SetTable& layer, std::uint64_t id, SetTable& next);
  Result finish_optimal(Result r) const;
  Result finish_stopped(Result r, int k, const std::vector<Step>& greedy) const;

  const Problem& p_;
  int n_, E_;
  kit::Budget budget_;
  std::vector<SetTable> layers_;
  ObjectSet cur_, next_;
  std::vector<Move> moves_;
  std::uint64_t stored_ = 1, done_bytes_ = 0, peak_ = 0;
  // Under a time limit the stop's bound model is built first, inside the
  // limit (a scene's option bounds cost n searches per exit).
  std::optional<exact::BoundModel> stop_bounds_;
};

void Dp::open_root() {
  layers_.reserve(n_ + 1);
  layers_.emplace_back(n_, E_);
  bool ins = false;
  const auto id = layers_[0].insert(cur_, &ins);
  std::uint64_t* pay = layers_[0].payload(id);
  for (int e = 0; e < E_; ++e) set_cost(pay, e, kInf);
  set_cost(pay, p_.start(), 0.0);
  done_bytes_ = peak_ = layers_[0].bytes();
}

// Expands every (set, exit) state of record `id` into the next layer.
void Dp::expand_set(const SetTable& layer, std::uint64_t id, SetTable& next) {
  layer.read_key(id, cur_);
  const std::uint64_t* pay = layer.payload(id);
  moves_.clear();
  p_.available(cur_, moves_);
  for (int e = 0; e < E_; ++e) {
    const double J = cost_of(pay, e);
    if (J == kInf) continue;
    const std::uint64_t bytes = done_bytes_ + next.bytes();
    peak_ = std::max(peak_, bytes);
    if (!budget_.spend(stored_, bytes)) return;
    for (const auto& m : moves_) {
      next_ = cur_;
      next_.add(m.object);
      bool ins = false;
      const auto nid = next.insert(next_, &ins);
      std::uint64_t* npay = next.payload(nid);
      if (ins)
        for (int x = 0; x < E_; ++x) set_cost(npay, x, kInf);
      const double c = J + p_.travel(e, m.enter) + m.cost;
      const double old = cost_of(npay, m.leave);
      if (c < old) {
        if (old == kInf) ++stored_;
        set_cost(npay, m.leave, c);
      }
    }
  }
}

// Builds layer k + 1 from layer k; false when the budget stopped it (layer k
// then stays the last complete layer).
bool Dp::expand_layer(int k, SetTable& next) {
  const SetTable& layer = layers_[k];
  for (std::uint64_t id = 0; id < layer.size() && !budget_.stopped(); ++id) expand_set(layer, id, next);
  if (budget_.stopped()) {
    peak_ = std::max(peak_, done_bytes_ + next.bytes());
    return false;
  }
  next.shrink();
  peak_ = std::max(peak_, done_bytes_ + next.bytes());
  return true;
}

// layers[n] holds the full set; the optimum is its best exit.
Result Dp::finish_optimal(Result r) const {
  const SetTable& last = layers_[n_];
  const std::uint64_t* pay = last.payload(0);
  int best_e = -1;
  for (int e = 0; e < E_; ++e)
    if (cost_of(pay, e) != kInf && (best_e < 0 || cost_of(pay, e) < cost_of(pay, best_e))) best_e = e;
  ObjectSet full(n_);
  last.read_key(0, full);
  r.steps = backtrack(p_, layers_, full, n_, best_e, cost_of(pay, best_e));
  r.cost = plan_cost(p_, r.steps);
  r.lower_bound = r.cost;
  r.status = Status::optimal;
  return r;
}

// Stopped while expanding layer k: layer k is complete, so every plan
// passes through one of its states and min (J + bound) is a lower bound.
// The full bound (never below the simple one) is evaluated only where it
// could still lower the minimum and, under a time limit, only while less
// than 5% extra time (and half the completion allowance) has been used;
// elsewhere the simple bound stands in.
Result Dp::finish_stopped(Result r, int k, const std::vector<Step>& greedy) const {
  std::optional<exact::BoundModel> built;
  if (!stop_bounds_) built.emplace(p_, exact::kBoundPotentials);
  const exact::BoundModel& bounds = stop_bounds_ ? *stop_bounds_ : *built;
  const SetTable& layer = layers_[k];
  const double limit = budget_.limits().time_limit_s;
  double lb = kInf, best_f = kInf;
  std::int64_t best_id = -1;
  int best_e = -1;
  bool full = true;
  ObjectSet s(n_);
  for (std::uint64_t id = 0; id < layer.size(); ++id) {
    if (full && limit != kInf && (id & 1023) == 0 &&
        budget_.elapsed() > std::min(1.05 * limit, limit + kit::Budget::kCompletionGrace / 2))
      full = false;
    const std::uint64_t* pay = layer.payload(id);
    layer.read_key(id, s);
    const double h0 = bounds.simple(s);
    for (int e = 0; e < E_; ++e) {
      const double J = cost_of(pay, e);
      if (J == kInf || J + h0 >= lb) continue;
      const double f = full ? J + bounds.lower_bound(s, e) : J + h0;
      lb = std::min(lb, f);
      if (f < best_f) {
        best_f = f;
        best_id = static_cast<std::int64_t>(id);
        best_e = e;
      }
    }
  }
  r.steps = greedy;
  r.cost = kit::steps_cost(greedy);
  if (best_id >= 0 && budget_.can_complete(static_cast<std::uint64_t>(n_ - k))) {
    const auto id = static_cast<std::uint64_t>(best_id);
    layer.read_key(id, s);
    std::vector<Step> steps = backtrack(p_, layers_, s, k, best_e, cost_of(layer.payload(id), best_e));
    if (kit::greedy_rollout(p_, s, best_e, steps, nullptr, &budget_) == kit::RolloutEnd::complete) {
      const double c = plan_cost(p_, steps);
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

Result Dp::run() {
  Result r;
  // Feasibility first: by monotonicity, greedy removal of anything available
  // reaches the full set iff some plan exists (paper Prop. 1).
  std::vector<Step> greedy;
  const kit::RolloutEnd first = kit::greedy_rollout(p_, ObjectSet(n_), p_.start(), greedy, nullptr, &budget_);
  if (first == kit::RolloutEnd::stopped) return kit::no_plan_in_time(n_);
  if (first == kit::RolloutEnd::dead_end) {
    r.status = Status::infeasible;
    r.lower_bound = kInf;
    return r;
  }
  if (n_ == 0) {
    r.status = Status::optimal;
    r.cost = r.lower_bound = 0.0;
    return r;
  }
  if (budget_.limits().time_limit_s != kInf) stop_bounds_.emplace(p_, exact::kBoundPotentials);
  open_root();
  int k = 0;  // layers_[k] is complete
  for (; k < n_; ++k) {
    SetTable next(n_, E_);
    if (!expand_layer(k, next)) break;
    layers_.push_back(std::move(next));
    done_bytes_ += layers_.back().bytes();
    if (layers_.back().size() == 0) {  // cannot happen after a successful greedy run
      r.status = Status::infeasible;
      r.lower_bound = kInf;
      return r;
    }
  }
  r.expanded = budget_.expanded();
  r.stored = stored_;
  r.peak_bytes = peak_;
  r.stop_reason = budget_.reason();
  return budget_.stopped() ? finish_stopped(std::move(r), k, greedy) : finish_optimal(std::move(r));
}

Result run_dp(const Problem& p, const kit::DpConfig&, const RunOptions& opt) { return Dp(p, opt.limits).run(); }

}  // namespace

SolverInfo dp_solver() {
  return kit::make_solver<kit::DpConfig>(
      "dp", true,
      "exact forward dynamic programming over reachable removal sets, paper Eq. (1)/(2); "
      "layers of (set, exit) costs in flat arenas, plan by backtracking",
      kit::dp_params(), run_dp);
}

}  // namespace crp
